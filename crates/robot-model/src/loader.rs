//! URDF loading and validation: text → [`Model`].
//!
//! The document is read twice: with roxmltree (strict XML, exact attribute text) to catch
//! what urdf-rs silently accepts (xacro, mangled numbers, missing `<inertial>`), and with
//! urdf-rs 0.10 (`read_from_string` only, never its `utils`) for the URDF structure. Then the
//! tree is checked (links exist, one root, one parent per link, no cycle, unique names),
//! joints are classified (moving, fixed, locked), fixed and locked joints are merged into
//! composite bodies and each moving body frame is rotated so that its joint axis is z.

use crate::error::ModelError;
use crate::input::{InputError, read_to_string_limited};
use crate::model::{
    Body, JointInfo, JointKind, JointLimits, LinkEntry, LoadOptions, MAX_GRAVITY, MAX_INERTIA,
    MAX_LENGTH, MAX_MASS, Model, Motion1, ROOT,
};
use crate::spatial::{Inertia, Se3, rpy_to_matrix};
use nalgebra::{Matrix3, Rotation3, Unit, Vector3};
use std::collections::HashMap;
use std::path::Path;

/// What the strict re-scan of the raw XML learns about a link.
#[derive(Debug, Default)]
struct RawLink {
    name: String,
    has_inertial: bool,
}

/// What the strict re-scan of the raw XML learns about a joint.
#[derive(Debug, Default)]
struct RawJoint {
    name: String,
    has_limit: bool,
    lower: Option<f64>,
    upper: Option<f64>,
    velocity: Option<f64>,
    effort: Option<f64>,
}

impl RawJoint {
    /// The position range `[lower, upper]` as URDF reads it: a missing bound is 0.
    fn range(&self) -> (f64, f64) {
        (self.lower.unwrap_or(0.0), self.upper.unwrap_or(0.0))
    }
}

/// Relative tolerance of the triangle-inequality check (`I_a + I_b ≥ I_c (1 − tol)`).
pub(crate) const TRIANGLE_TOL: f64 = 1e-6;

impl Model {
    /// Loads a URDF file.
    ///
    /// Refuses xacro (by extension or content). Errors name the path. The file is read
    /// through [`read_to_string_limited`] with [`LoadOptions::max_file_bytes`], so a huge
    /// file or a device such as `/dev/zero` is refused without being read whole.
    pub fn from_urdf_file(path: impl AsRef<Path>, opts: &LoadOptions) -> Result<Model, ModelError> {
        let path = path.as_ref();
        let file = path.display().to_string();
        if path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("xacro"))
        {
            return Err(ModelError::Xacro {
                file,
                evidence: "the file name ends in .xacro".into(),
            });
        }
        let xml = read_to_string_limited(path, opts.max_file_bytes).map_err(|e| match e {
            InputError::Io { path, error } => ModelError::Io { path, error },
            other => ModelError::Input(other),
        })?;
        load(&xml, &file, opts)
    }

    /// Loads a URDF document held in a string (errors name the source `"<string>"`).
    pub fn from_urdf_str(xml: &str, opts: &LoadOptions) -> Result<Model, ModelError> {
        load(xml, "<string>", opts)
    }
}

fn owner(kind: &str, name: &str) -> String {
    format!("{kind} `{name}`")
}

/// Parses `n` whitespace-separated finite numbers, all tokens must parse.
fn parse_numbers<const N: usize>(s: &str) -> Option<[f64; N]> {
    let mut out = [0.0; N];
    let mut count = 0;
    for tok in s.split_whitespace() {
        let v: f64 = tok.parse().ok()?;
        if !v.is_finite() || count == N {
            return None;
        }
        out[count] = v;
        count += 1;
    }
    (count == N).then_some(out)
}

struct Scanner<'a> {
    file: &'a str,
    doc: &'a roxmltree::Document<'a>,
}

/// A plausibility bound for a numeric attribute: the limit and its unit.
type Bound = Option<(f64, &'static str)>;

impl Scanner<'_> {
    /// 1-based line of `node` in the document.
    fn line(&self, node: &roxmltree::Node) -> u32 {
        self.doc.text_pos_at(node.range().start).row
    }

    /// Refuses a second child element named `tag` among `node`'s children, naming its line.
    fn unique_children(
        &self,
        own: &str,
        node: &roxmltree::Node,
        tags: &[&str],
    ) -> Result<(), ModelError> {
        for tag in tags {
            if let Some(second) = node.children().filter(|c| c.has_tag_name(*tag)).nth(1) {
                return Err(ModelError::DuplicateElement {
                    file: self.file.to_owned(),
                    owner: own.to_owned(),
                    element: (*tag).to_owned(),
                    line: self.line(&second),
                });
            }
        }
        Ok(())
    }

    fn implausible(
        &self,
        own: &str,
        element: &'static str,
        attribute: &'static str,
        value: f64,
        (limit, unit): (f64, &'static str),
    ) -> ModelError {
        ModelError::Implausible {
            file: self.file.to_owned(),
            owner: own.to_owned(),
            element,
            attribute,
            value,
            limit,
            unit,
        }
    }

    fn malformed(
        &self,
        own: &str,
        element: &'static str,
        attribute: &'static str,
        value: &str,
        expected: &'static str,
    ) -> ModelError {
        ModelError::MalformedNumber {
            file: self.file.to_owned(),
            owner: own.to_owned(),
            element,
            attribute,
            value: value.to_owned(),
            expected,
        }
    }

    /// Checks an optional attribute holding `N` finite numbers, each within `bound`.
    fn check_vec<const N: usize>(
        &self,
        own: &str,
        el: &roxmltree::Node,
        element: &'static str,
        attr: &'static str,
        bound: Bound,
    ) -> Result<(), ModelError> {
        let Some(v) = el.attribute(attr) else {
            return Ok(());
        };
        let Some(xs) = parse_numbers::<N>(v) else {
            let expected = if N == 4 {
                "4 finite numbers separated by spaces"
            } else {
                "3 finite numbers separated by spaces"
            };
            return Err(self.malformed(own, element, attr, v, expected));
        };
        if let Some(b) = bound
            && let Some(x) = xs.iter().find(|x| x.abs() > b.0)
        {
            return Err(self.implausible(own, element, attr, *x, b));
        }
        Ok(())
    }

    /// Reads a required attribute holding one finite number within `bound`.
    fn required_scalar(
        &self,
        own: &str,
        el: &roxmltree::Node,
        element: &'static str,
        attr: &'static str,
        bound: (f64, &'static str),
    ) -> Result<f64, ModelError> {
        match el.attribute(attr) {
            Some(v) => match parse_numbers::<1>(v) {
                Some([x]) if x.abs() > bound.0 => {
                    Err(self.implausible(own, element, attr, x, bound))
                }
                Some([x]) => Ok(x),
                None => Err(self.malformed(own, element, attr, v, "one finite number")),
            },
            None => Err(self.malformed(
                own,
                element,
                attr,
                "",
                "one finite number (the attribute is missing)",
            )),
        }
    }

    /// Reads an optional limit attribute: one number, not NaN (±inf allowed).
    fn limit_scalar(
        &self,
        own: &str,
        el: &roxmltree::Node,
        attr: &'static str,
    ) -> Result<Option<f64>, ModelError> {
        match el.attribute(attr) {
            None => Ok(None),
            Some(v) => match v.trim().parse::<f64>() {
                Ok(x) if !x.is_nan() => Ok(Some(x)),
                _ => Err(self.malformed(own, "limit", attr, v, "one number")),
            },
        }
    }

    /// An `<origin>`: `xyz` within [`MAX_LENGTH`], `rpy` and `quat_xyzw` finite.
    fn check_origin(&self, own: &str, el: &roxmltree::Node) -> Result<(), ModelError> {
        self.check_vec::<3>(own, el, "origin", "xyz", Some((MAX_LENGTH, "m")))?;
        self.check_vec::<3>(own, el, "origin", "rpy", None)?;
        self.check_vec::<4>(own, el, "origin", "quat_xyzw", None)
    }

    /// The `name` attribute of a `<link>` or `<joint>` (`element`).
    fn name<'n>(
        &self,
        node: &roxmltree::Node<'n, '_>,
        element: &str,
    ) -> Result<&'n str, ModelError> {
        node.attribute("name")
            .ok_or_else(|| ModelError::MissingName {
                file: self.file.to_owned(),
                element: element.into(),
            })
    }

    fn link(&self, node: roxmltree::Node) -> Result<RawLink, ModelError> {
        let name = self.name(&node, "link")?;
        let own = owner("link", name);
        let mut has_inertial = false;
        self.unique_children(&own, &node, &["inertial"])?;
        for inertial in node.children().filter(|c| c.has_tag_name("inertial")) {
            has_inertial = true;
            self.unique_children(&own, &inertial, &["origin", "mass", "inertia"])?;
            // the inertial origin is the centre of mass: say so in messages
            let own_com = format!("{own} <inertial> (centre of mass)");
            for el in inertial.children().filter(|c| c.is_element()) {
                match el.tag_name().name() {
                    "origin" => self.check_origin(&own_com, &el)?,
                    "mass" => {
                        self.required_scalar(&own, &el, "mass", "value", (MAX_MASS, "kg"))?;
                    }
                    "inertia" => {
                        for attr in ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"] {
                            let bound = (MAX_INERTIA, "kg·m²");
                            self.required_scalar(&own, &el, "inertia", attr, bound)?;
                        }
                    }
                    _ => {}
                }
            }
        }
        Ok(RawLink {
            name: name.to_owned(),
            has_inertial,
        })
    }

    fn joint(&self, node: roxmltree::Node) -> Result<RawJoint, ModelError> {
        let name = self.name(&node, "joint")?;
        let own = owner("joint", name);
        let mut raw = RawJoint {
            name: name.to_owned(),
            ..RawJoint::default()
        };
        self.unique_children(
            &own,
            &node,
            &[
                "origin",
                "parent",
                "child",
                "axis",
                "limit",
                "mimic",
                "dynamics",
                "calibration",
                "safety_controller",
            ],
        )?;
        for el in node.children().filter(|c| c.is_element()) {
            match el.tag_name().name() {
                "origin" => self.check_origin(&own, &el)?,
                "axis" => self.check_vec::<3>(&own, &el, "axis", "xyz", None)?,
                "limit" => {
                    raw.has_limit = true;
                    raw.lower = self.limit_scalar(&own, &el, "lower")?;
                    raw.upper = self.limit_scalar(&own, &el, "upper")?;
                    raw.velocity = self.limit_scalar(&own, &el, "velocity")?;
                    raw.effort = self.limit_scalar(&own, &el, "effort")?;
                }
                _ => {}
            }
        }
        Ok(raw)
    }
}

/// Looks for xacro constructs in the raw text (before XML parsing, which would fail on an
/// undeclared `xacro:` prefix).
///
/// A bare `xmlns:xacro` declaration is *not* evidence: flattened xacro output keeps it on
/// `<robot>`, and manufacturer URDFs ship that way.
fn xacro_text_evidence(xml: &str) -> Option<String> {
    xml.contains("<xacro:")
        .then(|| "it contains <xacro:…> elements".to_owned())
}

/// Looks for xacro constructs in the parsed document: elements in the xacro namespace and
/// `${…}` / `$(…)` substitutions in attribute values.
fn xacro_doc_evidence(doc: &roxmltree::Document) -> Option<String> {
    for node in doc.descendants().filter(|n| n.is_element()) {
        let tag = node.tag_name();
        if tag.namespace().is_some_and(|ns| ns.contains("xacro")) {
            return Some(format!("it contains a xacro element <{}>", tag.name()));
        }
        for a in node.attributes() {
            if a.value().contains("${") || a.value().contains("$(") {
                return Some(format!(
                    "attribute {}=\"{}\" of <{}> is a xacro substitution",
                    a.name(),
                    a.value(),
                    tag.name()
                ));
            }
        }
    }
    None
}

fn urdf_type_name(t: &urdf_rs::JointType) -> &'static str {
    match t {
        urdf_rs::JointType::Revolute => "revolute",
        urdf_rs::JointType::Continuous => "continuous",
        urdf_rs::JointType::Prismatic => "prismatic",
        urdf_rs::JointType::Fixed => "fixed",
        urdf_rs::JointType::Floating => "floating",
        urdf_rs::JointType::Planar => "planar",
        urdf_rs::JointType::Spherical => "spherical",
    }
}

/// A rotation whose third column is the unit vector `a` (exact for axis-aligned `a`).
fn frame_with_z(a: &Vector3<f64>) -> Matrix3<f64> {
    // helper: the basis vector least aligned with a (first on ties)
    let abs = a.abs();
    let e = if abs.x <= abs.y && abs.x <= abs.z {
        Vector3::x()
    } else if abs.y <= abs.z {
        Vector3::y()
    } else {
        Vector3::z()
    };
    let u = e.cross(a).normalize();
    let w = a.cross(&u);
    Matrix3::from_columns(&[u, w, *a])
}

/// Principal moments, ascending (NaN if not finite).
fn principal_moments(i: &Matrix3<f64>) -> [f64; 3] {
    if i.iter().any(|x| !x.is_finite()) {
        return [f64::NAN; 3];
    }
    // bounded iterations: absurd magnitudes report NaN moments instead of looping
    let Some(eig) = nalgebra::SymmetricEigen::try_new(*i, f64::EPSILON, 1000) else {
        return [f64::NAN; 3];
    };
    let mut m = [eig.eigenvalues[0], eig.eigenvalues[1], eig.eigenvalues[2]];
    m.sort_by(f64::total_cmp);
    m
}

/// Relative tolerance below zero for the smallest principal moment (rounding in published
/// tables): a moment ≥ −1e-6 · (largest moment) counts as zero.
pub(crate) const PSD_TOL: f64 = 1e-6;

/// Link inertia in the link frame, or `None` if massless. Validates mass and tensor.
///
/// Default policy: no `<inertial>`, or 0 kg with a zero tensor, is massless; a positive mass
/// needs a positive semi-definite tensor obeying the triangle inequality (a zero tensor is a
/// point mass). `strict` (for links on moving joints with [`LoadOptions::strict_inertia`])
/// requires an `<inertial>` with a positive mass and a positive definite tensor.
fn link_inertia(
    file: &str,
    link: &urdf_rs::Link,
    has_inertial: bool,
    strict: bool,
) -> Result<Option<Inertia>, ModelError> {
    if !has_inertial {
        if strict {
            return Err(ModelError::MissingInertial {
                file: file.into(),
                link: link.name.clone(),
            });
        }
        return Ok(None);
    }
    let inl = &link.inertial;
    let t = &inl.inertia;
    let mass = inl.mass.value;
    let tensor = Matrix3::new(
        t.ixx, t.ixy, t.ixz, t.ixy, t.iyy, t.iyz, t.ixz, t.iyz, t.izz,
    );
    let invalid_mass = || ModelError::InvalidMass {
        file: file.into(),
        link: link.name.clone(),
        mass,
    };
    if !(mass.is_finite() && mass >= 0.0) || (strict && mass <= 0.0) {
        return Err(invalid_mass());
    }
    let zero_tensor = tensor.iter().all(|x| *x == 0.0);
    if mass == 0.0 {
        if zero_tensor {
            return Ok(None);
        }
        return Err(ModelError::InertiaWithoutMass {
            file: file.into(),
            link: link.name.clone(),
            moments: principal_moments(&tensor),
        });
    }
    let moments = principal_moments(&tensor);
    let [a, b, c] = moments;
    if strict && !moments.iter().all(|m| m.is_finite() && *m > 0.0) {
        return Err(ModelError::InertiaNotPositiveDefinite {
            file: file.into(),
            link: link.name.clone(),
            moments,
        });
    }
    if !moments.iter().all(|m| m.is_finite()) || a < -PSD_TOL * c.abs() {
        return Err(ModelError::InertiaNotPositiveSemidefinite {
            file: file.into(),
            link: link.name.clone(),
            moments,
        });
    }
    if a + b < c * (1.0 - TRIANGLE_TOL) {
        return Err(ModelError::TriangleInequality {
            file: file.into(),
            link: link.name.clone(),
            moments,
        });
    }
    let r = rpy_to_matrix(inl.origin.rpy.0);
    let com = Vector3::from(inl.origin.xyz.0);
    Ok(Some(Inertia::from_com(
        mass,
        com,
        r * tensor * r.transpose(),
    )))
}

/// How a URDF joint enters the model.
#[derive(Clone, Copy, Debug)]
enum Role {
    /// Welded: constant transform from parent link frame to child link frame.
    Weld(Se3),
    /// Moving with a unit axis in the joint frame; `origin` is the joint frame in the parent
    /// link frame.
    Moving {
        kind: JointKind,
        axis: Vector3<f64>,
        origin: Se3,
    },
}

/// The document as urdf-rs reads it, plus the strict raw scan (same order of links and joints).
struct Parsed {
    robot: urdf_rs::Robot,
    raw_links: Vec<RawLink>,
    raw_joints: Vec<RawJoint>,
}

/// The element nesting depth of `xml`, by a linear scan that needs no stack: `Err((depth,
/// line))` as soon as the depth exceeds `limit`, else `Ok(max depth)`.
///
/// It skips comments, CDATA, processing instructions and declarations (`<!DOCTYPE …>`, with
/// an internal subset), and quoted attribute values, so `>` inside them does not count. On
/// malformed text the count may be off, which is harmless: the XML parser refuses such text
/// right after, and the scan itself never recurses, so it cannot overflow.
pub(crate) fn xml_depth(xml: &str, limit: usize) -> Result<usize, (usize, usize)> {
    let b = xml.as_bytes();
    let (mut i, mut depth, mut max, mut line) = (0usize, 0usize, 0usize, 1usize);
    // index just past the first occurrence of `pat` at or after `from` (counting lines)
    let skip_to = |from: usize, pat: &[u8], line: &mut usize| -> usize {
        let mut k = from;
        while k < b.len() {
            if b[k..].starts_with(pat) {
                return k + pat.len();
            }
            if b[k] == b'\n' {
                *line += 1;
            }
            k += 1;
        }
        b.len()
    };
    while i < b.len() {
        match b[i] {
            b'\n' => {
                line += 1;
                i += 1;
            }
            b'<' if b[i..].starts_with(b"<!--") => i = skip_to(i + 4, b"-->", &mut line),
            b'<' if b[i..].starts_with(b"<![CDATA[") => i = skip_to(i + 9, b"]]>", &mut line),
            b'<' if b[i..].starts_with(b"<?") => i = skip_to(i + 2, b"?>", &mut line),
            b'<' if b[i..].starts_with(b"<!") => {
                // a declaration; an internal DTD subset `[...]` may hold `>`
                let mut k = i + 2;
                let mut bracket = false;
                while k < b.len() && (bracket || b[k] != b'>') {
                    match b[k] {
                        b'[' => bracket = true,
                        b']' => bracket = false,
                        b'\n' => line += 1,
                        _ => {}
                    }
                    k += 1;
                }
                i = k + 1;
            }
            b'<' if b[i..].starts_with(b"</") => {
                depth = depth.saturating_sub(1);
                i = skip_to(i + 2, b">", &mut line);
            }
            b'<' => {
                // a start tag: find its end outside quoted values
                let mut k = i + 1;
                let mut quote = None;
                while k < b.len() {
                    match (b[k], quote) {
                        (b'\n', _) => line += 1,
                        (q @ (b'"' | b'\''), None) => quote = Some(q),
                        (q, Some(open)) if q == open => quote = None,
                        (b'>', None) => break,
                        _ => {}
                    }
                    k += 1;
                }
                let self_closing = k > i + 1 && k < b.len() && b[k - 1] == b'/';
                if !self_closing {
                    depth += 1;
                    if depth > limit {
                        return Err((depth, line));
                    }
                    max = max.max(depth);
                }
                i = k + 1;
            }
            _ => i += 1,
        }
    }
    Ok(max)
}

/// Stage 0: the input limits of [`LoadOptions`], checked before any parser sees the text.
fn check_limits(xml: &str, file: &str, opts: &LoadOptions) -> Result<(), ModelError> {
    if xml.len() as u64 > opts.max_file_bytes {
        return Err(ModelError::TooLarge {
            file: file.to_owned(),
            bytes: xml.len(),
            limit: opts.max_file_bytes,
        });
    }
    xml_depth(xml, opts.max_xml_depth).map_err(|(depth, line)| ModelError::TooDeep {
        file: file.to_owned(),
        depth,
        limit: opts.max_xml_depth,
        line,
    })?;
    Ok(())
}

/// Stage 1: xacro detection, strict XML scan, urdf-rs, and their agreement.
fn parse(xml: &str, file: &str) -> Result<Parsed, ModelError> {
    let err_file = || file.to_owned();
    if let Some(evidence) = xacro_text_evidence(xml) {
        return Err(ModelError::Xacro {
            file: err_file(),
            evidence,
        });
    }
    // --- strict re-scan of the raw XML -----------------------------------------------------
    let doc = roxmltree::Document::parse_with_options(
        xml,
        roxmltree::ParsingOptions {
            allow_dtd: true,
            ..Default::default()
        },
    )
    .map_err(|e| ModelError::Xml {
        file: err_file(),
        message: e.to_string(),
    })?;
    if let Some(evidence) = xacro_doc_evidence(&doc) {
        return Err(ModelError::Xacro {
            file: err_file(),
            evidence,
        });
    }
    let root = doc.root_element();
    if root.tag_name().name() != "robot" {
        return Err(ModelError::NotARobot {
            file: err_file(),
            found: root.tag_name().name().to_owned(),
        });
    }
    let scanner = Scanner { file, doc: &doc };
    let mut raw_links = Vec::new();
    let mut raw_joints = Vec::new();
    for node in root.children().filter(|c| c.is_element()) {
        match node.tag_name().name() {
            "link" => raw_links.push(scanner.link(node)?),
            "joint" => raw_joints.push(scanner.joint(node)?),
            _ => {}
        }
    }

    // --- urdf-rs ------------------------------------------------------------------------------
    let robot = std::panic::catch_unwind(|| urdf_rs::read_from_string(xml))
        .map_err(|_| ModelError::Urdf {
            file: err_file(),
            message: "urdf-rs panicked on this input".into(),
        })?
        .map_err(|e| ModelError::Urdf {
            file: err_file(),
            message: e.to_string(),
        })?;
    if robot.links.len() != raw_links.len()
        || robot.joints.len() != raw_joints.len()
        || robot
            .links
            .iter()
            .zip(&raw_links)
            .any(|(a, b)| a.name != b.name)
        || robot
            .joints
            .iter()
            .zip(&raw_joints)
            .any(|(a, b)| a.name != b.name)
    {
        return Err(ModelError::Urdf {
            file: err_file(),
            message: "urdf-rs and the XML parser disagree on the links and joints of this document"
                .into(),
        });
    }
    if robot.links.is_empty() {
        return Err(ModelError::NoLinks { file: err_file() });
    }

    Ok(Parsed {
        robot,
        raw_links,
        raw_joints,
    })
}

/// The link–joint graph: unique names, existing links, one parent per link, at most one root.
/// (Cycles are found by the traversal in [`load`].)
struct Graph<'a> {
    link_index: HashMap<&'a str, usize>,
    joint_index: HashMap<&'a str, usize>,
    /// Joint whose child each link is.
    parent_joint: Vec<Option<usize>>,
    /// Joints leaving each link, in file order.
    children: Vec<Vec<usize>>,
    /// (parent link, child link) of each joint.
    joint_ends: Vec<(usize, usize)>,
    /// Links without a parent (at most one after this stage).
    roots: Vec<usize>,
}

/// Stage 2: names and tree structure.
fn graph<'a>(file: &str, robot: &'a urdf_rs::Robot) -> Result<Graph<'a>, ModelError> {
    let err_file = || file.to_owned();
    // --- names and tree structure ---------------------------------------------------------
    let mut link_index: HashMap<&str, usize> = HashMap::new();
    for (i, l) in robot.links.iter().enumerate() {
        if link_index.insert(l.name.as_str(), i).is_some() {
            return Err(ModelError::DuplicateLink {
                file: err_file(),
                link: l.name.clone(),
            });
        }
    }
    let mut joint_index: HashMap<&str, usize> = HashMap::new();
    for (i, j) in robot.joints.iter().enumerate() {
        if joint_index.insert(j.name.as_str(), i).is_some() {
            return Err(ModelError::DuplicateJoint {
                file: err_file(),
                joint: j.name.clone(),
            });
        }
    }
    let nl = robot.links.len();
    let mut parent_joint: Vec<Option<usize>> = vec![None; nl];
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); nl];
    let mut joint_ends = Vec::with_capacity(robot.joints.len());
    for (ji, j) in robot.joints.iter().enumerate() {
        let find = |name: &str, role: &str| {
            link_index
                .get(name)
                .copied()
                .ok_or_else(|| ModelError::MissingLink {
                    file: err_file(),
                    joint: j.name.clone(),
                    link: name.to_owned(),
                    role: role.to_owned(),
                })
        };
        let p = find(&j.parent.link, "parent")?;
        let c = find(&j.child.link, "child")?;
        if let Some(first) = parent_joint[c] {
            return Err(ModelError::MultipleParents {
                file: err_file(),
                link: robot.links[c].name.clone(),
                first: robot.joints[first].name.clone(),
                second: j.name.clone(),
            });
        }
        parent_joint[c] = Some(ji);
        children[p].push(ji);
        joint_ends.push((p, c));
    }
    let roots: Vec<usize> = (0..nl).filter(|&l| parent_joint[l].is_none()).collect();
    if roots.len() > 1 {
        return Err(ModelError::MultipleRoots {
            file: err_file(),
            roots: roots.iter().map(|&l| robot.links[l].name.clone()).collect(),
        });
    }

    Ok(Graph {
        link_index,
        joint_index,
        parent_joint,
        children,
        joint_ends,
        roots,
    })
}

/// Stage 3: the lock position of each joint (`None` if not locked), validated.
fn lock_positions(
    file: &str,
    robot: &urdf_rs::Robot,
    raw_joints: &[RawJoint],
    joint_index: &HashMap<&str, usize>,
    opts: &LoadOptions,
) -> Result<Vec<Option<f64>>, ModelError> {
    let err_file = || file.to_owned();
    let mut locks: Vec<Option<f64>> = vec![None; robot.joints.len()];
    for (name, pos) in &opts.locks {
        let Some(&ji) = joint_index.get(name.as_str()) else {
            return Err(ModelError::UnknownLockJoint {
                file: err_file(),
                joint: name.clone(),
            });
        };
        let j = &robot.joints[ji];
        let kind = urdf_type_name(&j.joint_type);
        if !matches!(
            j.joint_type,
            urdf_rs::JointType::Revolute
                | urdf_rs::JointType::Continuous
                | urdf_rs::JointType::Prismatic
        ) {
            return Err(ModelError::LockNotMovable {
                file: err_file(),
                joint: name.clone(),
                kind: kind.into(),
            });
        }
        let bad = |reason: String| ModelError::InvalidLock {
            file: err_file(),
            joint: name.clone(),
            position: *pos,
            reason,
        };
        if locks[ji].is_some() {
            return Err(bad("the joint is locked twice".into()));
        }
        if !pos.is_finite() {
            return Err(bad("the position is not finite".into()));
        }
        if j.joint_type == urdf_rs::JointType::Prismatic && pos.abs() > MAX_LENGTH {
            return Err(bad(format!(
                "beyond the plausibility bound ±{MAX_LENGTH:e} m"
            )));
        }
        let raw = &raw_joints[ji];
        if j.joint_type != urdf_rs::JointType::Continuous && raw.has_limit {
            let (lo, hi) = raw.range();
            if *pos < lo || *pos > hi {
                return Err(bad(format!(
                    "outside the joint's position limits [{lo}, {hi}]"
                )));
            }
        }
        locks[ji] = Some(*pos);
    }

    Ok(locks)
}

/// Stage 4: how each joint enters the model (supported types, mimic, axes, limits).
fn roles(
    file: &str,
    robot: &urdf_rs::Robot,
    raw_joints: &[RawJoint],
    locks: &[Option<f64>],
) -> Result<Vec<Role>, ModelError> {
    let err_file = || file.to_owned();
    let mut roles = Vec::with_capacity(robot.joints.len());
    for (ji, j) in robot.joints.iter().enumerate() {
        let kind = match j.joint_type {
            urdf_rs::JointType::Revolute => Some(JointKind::Revolute),
            urdf_rs::JointType::Continuous => Some(JointKind::Continuous),
            urdf_rs::JointType::Prismatic => Some(JointKind::Prismatic),
            urdf_rs::JointType::Fixed => None,
            _ => {
                return Err(ModelError::UnsupportedJoint {
                    file: err_file(),
                    joint: j.name.clone(),
                    kind: urdf_type_name(&j.joint_type).into(),
                });
            }
        };
        let origin = Se3::from_xyz_rpy(j.origin.xyz.0, j.origin.rpy.0);
        let Some(kind) = kind else {
            roles.push(Role::Weld(origin));
            continue;
        };
        if let Some(m) = &j.mimic
            && locks[ji].is_none()
        {
            return Err(ModelError::UnlockedMimic {
                file: err_file(),
                joint: j.name.clone(),
                mimicked: m.joint.clone(),
            });
        }
        // scaled by its largest component first, so huge finite axes normalise too
        let axis_raw = Vector3::from(j.axis.xyz.0);
        let scale = axis_raw.amax();
        let axis_raw = if scale.is_finite() && scale > 0.0 {
            axis_raw / scale
        } else {
            axis_raw
        };
        let norm = axis_raw.norm();
        if !(norm.is_finite() && norm > 1e-12) {
            return Err(ModelError::ZeroAxis {
                file: err_file(),
                joint: j.name.clone(),
                axis: j.axis.xyz.0,
            });
        }
        let axis = axis_raw / norm;
        let raw = &raw_joints[ji];
        let limit_err = |reason: String| ModelError::InvalidLimit {
            file: err_file(),
            joint: j.name.clone(),
            reason,
        };
        if kind != JointKind::Continuous && raw.has_limit {
            let (lo, hi) = raw.range();
            if lo > hi {
                return Err(limit_err(format!("lower {lo} > upper {hi}")));
            }
        }
        if let Some(v) = raw.velocity.filter(|v| *v < 0.0) {
            return Err(limit_err(format!("negative velocity limit {v}")));
        }
        if let Some(e) = raw.effort.filter(|e| *e < 0.0) {
            return Err(limit_err(format!("negative effort limit {e}")));
        }
        match locks[ji] {
            Some(pos) => {
                let motion = match kind {
                    JointKind::Prismatic => Se3::new(Matrix3::identity(), axis * pos),
                    _ => Se3::new(
                        *Rotation3::from_axis_angle(&Unit::new_unchecked(axis), pos).matrix(),
                        Vector3::zeros(),
                    ),
                };
                roles.push(Role::Weld(origin.mul(&motion)));
            }
            None => roles.push(Role::Moving { kind, axis, origin }),
        }
    }

    Ok(roles)
}

fn load(xml: &str, file: &str, opts: &LoadOptions) -> Result<Model, ModelError> {
    let err_file = || file.to_owned();
    let g = opts.gravity;
    if !g.iter().all(|x| x.is_finite() && x.abs() <= MAX_GRAVITY) {
        return Err(ModelError::InvalidGravity {
            file: err_file(),
            gravity: [g.x, g.y, g.z],
        });
    }

    check_limits(xml, file, opts)?;
    let Parsed {
        robot,
        raw_links,
        raw_joints,
    } = parse(xml, file)?;
    let Graph {
        link_index,
        joint_index,
        parent_joint,
        children,
        joint_ends,
        roots,
    } = graph(file, &robot)?;
    let locks = lock_positions(file, &robot, &raw_joints, &joint_index, opts)?;
    let roles = roles(file, &robot, &raw_joints, &locks)?;
    let dof = roles
        .iter()
        .filter(|r| matches!(r, Role::Moving { .. }))
        .count();
    if dof > opts.max_dof {
        return Err(ModelError::TooManyDof {
            file: err_file(),
            dof,
            limit: opts.max_dof,
        });
    }
    let nl = robot.links.len();

    // --- cycle detection and depth-first traversal ------------------------------------------
    let Some(&root_link) = roots.first() else {
        // every link has a parent: follow parents from link 0 until one repeats
        return Err(cycle_error(file, &robot, &parent_joint, &joint_ends, 0));
    };
    let mut link_body = vec![ROOT; nl];
    let mut link_offset = vec![Se3::identity(); nl];
    let mut visited = vec![false; nl];
    let mut link_order = Vec::with_capacity(nl);
    let mut bodies: Vec<Body> = Vec::new();
    let mut joints: Vec<JointInfo> = Vec::new();
    let mut body_joint: Vec<usize> = Vec::new();
    // stack of (joint index) to expand; the root link is handled first
    visited[root_link] = true;
    link_order.push(root_link);
    let mut stack: Vec<usize> = children[root_link].iter().rev().copied().collect();
    while let Some(ji) = stack.pop() {
        let (p, c) = joint_ends[ji];
        if visited[c] {
            // unreachable with one parent per link, kept as a guard
            return Err(cycle_error(file, &robot, &parent_joint, &joint_ends, c));
        }
        visited[c] = true;
        link_order.push(c);
        match roles[ji] {
            Role::Weld(x) => {
                link_body[c] = link_body[p];
                link_offset[c] = link_offset[p].mul(&x);
            }
            Role::Moving { kind, axis, origin } => {
                let j = &robot.joints[ji];
                let ra = frame_with_z(&axis);
                let x_tree = link_offset[p]
                    .mul(&origin)
                    .mul(&Se3::new(ra, Vector3::zeros()));
                let b = bodies.len();
                bodies.push(Body {
                    parent: link_body[p],
                    motion: if kind == JointKind::Prismatic {
                        Motion1::PrismaticZ
                    } else {
                        Motion1::RevoluteZ
                    },
                    x_tree,
                    inertia: Inertia::zero(),
                    subtree_end: b + 1,
                });
                let raw = &raw_joints[ji];
                let position = match kind {
                    JointKind::Continuous => None,
                    _ if raw.lower.is_none() && raw.upper.is_none() => None,
                    _ => Some(raw.range()),
                };
                joints.push(JointInfo {
                    name: j.name.clone(),
                    kind,
                    limits: JointLimits {
                        position,
                        velocity: raw.velocity,
                        effort: raw.effort,
                    },
                    index: b,
                });
                body_joint.push(ji);
                link_body[c] = b;
                link_offset[c] = Se3::new(ra.transpose(), Vector3::zeros());
            }
        }
        stack.extend(children[c].iter().rev().copied());
    }
    if let Some(l) = (0..nl).find(|&l| !visited[l]) {
        return Err(cycle_error(file, &robot, &parent_joint, &joint_ends, l));
    }
    for i in (0..bodies.len()).rev() {
        let (p, end) = (bodies[i].parent, bodies[i].subtree_end);
        if p != ROOT {
            bodies[p].subtree_end = bodies[p].subtree_end.max(end);
        }
    }

    // --- inertias ------------------------------------------------------------------------------
    let mut root_inertia = Inertia::zero();
    let mut total_mass = 0.0;
    // adds an inertia given in link `l`'s frame to the body carrying `l` (or the root)
    let mut attach = |l: usize, i: &Inertia| {
        let ib = i.transformed(&link_offset[l]);
        match link_body[l] {
            ROOT => root_inertia.add_assign(&ib),
            b => bodies[b].inertia.add_assign(&ib),
        }
    };
    for l in 0..nl {
        let moving = parent_joint[l].is_some_and(|ji| matches!(roles[ji], Role::Moving { .. }));
        let strict = opts.strict_inertia && moving;
        if let Some(i) = link_inertia(file, &robot.links[l], raw_links[l].has_inertial, strict)? {
            total_mass += i.mass;
            attach(l, &i);
        }
    }
    for p in &opts.payloads {
        let Some(&l) = link_index.get(p.link.as_str()) else {
            return Err(ModelError::UnknownPayloadLink {
                file: err_file(),
                link: p.link.clone(),
            });
        };
        if !(p.mass.is_finite() && (0.0..=MAX_MASS).contains(&p.mass)) {
            return Err(ModelError::InvalidPayload {
                file: err_file(),
                link: p.link.clone(),
                reason: format!(
                    "mass {} kg is negative, not finite or beyond the bound {MAX_MASS:e} kg",
                    p.mass
                ),
            });
        }
        if !p.com.iter().all(|x| x.is_finite() && x.abs() <= MAX_LENGTH) {
            return Err(ModelError::InvalidPayload {
                file: err_file(),
                link: p.link.clone(),
                reason: format!(
                    "centre of mass {:?} m is not finite or beyond the bound ±{MAX_LENGTH:e} m",
                    p.com
                ),
            });
        }
        total_mass += p.mass;
        attach(
            l,
            &Inertia::from_com(p.mass, Vector3::from(p.com), Matrix3::zeros()),
        );
    }

    check_joints_move_mass(file, &robot, &bodies, &body_joint)?;

    let links = link_order
        .iter()
        .map(|&l| LinkEntry {
            name: robot.links[l].name.clone(),
            body: link_body[l],
            offset: link_offset[l],
        })
        .collect();
    let model = Model {
        name: robot.name.clone(),
        bodies,
        joints,
        links,
        root_inertia,
        gravity: g,
        total_mass,
    };
    check_mass_matrix_regular(file, &model)?;
    Ok(model)
}

/// Relative pivot tolerance of [`check_mass_matrix_regular`]: a pivot `d_i ≤ 1e-12 · M_ii`
/// (or ≤ [`MIN_PIVOT`]) counts as zero.
pub(crate) const PIVOT_TOL: f64 = 1e-12;

/// Absolute pivot floor of [`check_mass_matrix_regular`], kg·m² (kg for prismatic joints).
pub(crate) const MIN_PIVOT: f64 = 1e-20;

/// Stage 7: M(0) must be positive definite. Its L D Lᵀ factorisation (dense, in model
/// order) names the first joint whose pivot vanishes; this catches every massless
/// arrangement [`check_joints_move_mass`] cannot see, such as a massless link between two
/// coaxial joints.
fn check_mass_matrix_regular(file: &str, model: &Model) -> Result<(), ModelError> {
    let n = model.nv();
    if n == 0 {
        return Ok(());
    }
    let mut data = crate::Data::new(model);
    let mut l = crate::crba(model, &mut data, &vec![0.0; n]).clone();
    // in place: lower triangle becomes L (unit diagonal implied), diagonal becomes D
    for i in 0..n {
        let diagonal = l[(i, i)];
        for k in 0..i {
            let lik = l[(i, k)];
            l[(i, i)] -= lik * lik * l[(k, k)];
        }
        let d = l[(i, i)];
        if !(d.is_finite() && d > PIVOT_TOL * diagonal && d > MIN_PIVOT) {
            return Err(ModelError::SingularMassMatrix {
                file: file.to_owned(),
                joint: model.joints[i].name.clone(),
                pivot: d,
                diagonal,
            });
        }
        for r in i + 1..n {
            let mut x = l[(r, i)];
            for k in 0..i {
                x -= l[(r, k)] * l[(i, k)] * l[(k, k)];
            }
            l[(r, i)] = x / d;
        }
    }
    Ok(())
}

/// Stage 6: every moving joint must move something with inertia about its axis (mass along
/// it, for a prismatic joint), else M(q) is singular. Composite inertias at q = 0.
fn check_joints_move_mass(
    file: &str,
    robot: &urdf_rs::Robot,
    bodies: &[Body],
    body_joint: &[usize],
) -> Result<(), ModelError> {
    let mut composite: Vec<Inertia> = bodies.iter().map(|b| b.inertia).collect();
    for i in (0..bodies.len()).rev() {
        let resist = match bodies[i].motion {
            Motion1::RevoluteZ => composite[i].i_o[(2, 2)],
            Motion1::PrismaticZ => composite[i].mass,
        };
        if resist.is_nan() || resist <= 0.0 {
            return Err(ModelError::MasslessJoint {
                file: file.to_owned(),
                joint: robot.joints[body_joint[i]].name.clone(),
            });
        }
        let p = bodies[i].parent;
        if p != ROOT {
            let c = composite[i].transformed(&bodies[i].x_tree);
            composite[p].add_assign(&c);
        }
    }

    Ok(())
}

/// Builds a [`ModelError::Cycle`] by following parent joints from `start` until a link repeats.
fn cycle_error(
    file: &str,
    robot: &urdf_rs::Robot,
    parent_joint: &[Option<usize>],
    joint_ends: &[(usize, usize)],
    start: usize,
) -> ModelError {
    let mut seen = vec![false; parent_joint.len()];
    let mut path = Vec::new();
    let mut l = start;
    while !seen[l] {
        seen[l] = true;
        path.push(l);
        match parent_joint[l] {
            Some(j) => l = joint_ends[j].0,
            None => break,
        }
    }
    // keep only the loop part of the path
    let first = path.iter().position(|&x| x == l).unwrap_or(0);
    let mut links: Vec<String> = path[first..]
        .iter()
        .map(|&x| robot.links[x].name.clone())
        .collect();
    links.reverse();
    if let Some(f) = links.first().cloned() {
        links.push(f);
    }
    ModelError::Cycle {
        file: file.to_owned(),
        links,
    }
}
