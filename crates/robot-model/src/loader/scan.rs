//! The strict pre-scan of the raw XML, before and beside urdf-rs.
//!
//! [`check_limits`] bounds the text (bytes, element depth) before any parser runs;
//! [`Scanner`] re-reads every `<link>` and `<joint>` from roxmltree's exact attribute text
//! and refuses what urdf-rs silently accepts (mangled numbers, duplicate elements, absurd
//! magnitudes), recording what urdf-rs does not report (whether `<inertial>` and `<limit>`
//! are present, which limit attributes are given) in [`RawLink`] and [`RawJoint`].
//!
//! A leaf of the loader: it uses none of its siblings.

use crate::error::ModelError;
use crate::model::{LoadOptions, MAX_INERTIA, MAX_LENGTH, MAX_MASS};

/// What the strict re-scan of the raw XML learns about a link.
#[derive(Debug, Default)]
pub(super) struct RawLink {
    pub(super) name: String,
    pub(super) has_inertial: bool,
}

/// What the strict re-scan of the raw XML learns about a joint.
#[derive(Debug, Default)]
pub(super) struct RawJoint {
    pub(super) name: String,
    pub(super) has_limit: bool,
    pub(super) lower: Option<f64>,
    pub(super) upper: Option<f64>,
    pub(super) velocity: Option<f64>,
    pub(super) effort: Option<f64>,
}

impl RawJoint {
    /// The position range `[lower, upper]` as URDF reads it: a missing bound is 0.
    pub(super) fn range(&self) -> (f64, f64) {
        (self.lower.unwrap_or(0.0), self.upper.unwrap_or(0.0))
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

pub(super) struct Scanner<'a> {
    pub(super) file: &'a str,
    pub(super) doc: &'a roxmltree::Document<'a>,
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

    pub(super) fn link(&self, node: roxmltree::Node) -> Result<RawLink, ModelError> {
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

    pub(super) fn joint(&self, node: roxmltree::Node) -> Result<RawJoint, ModelError> {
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

/// The element nesting depth of `xml`, by a linear scan that needs no stack: `Err((depth,
/// line))` as soon as the depth exceeds `limit`, else `Ok(max depth)`.
///
/// It skips comments, CDATA, processing instructions and declarations (`<!DOCTYPE …>`, with
/// an internal subset), and quoted attribute values, so `>` inside them does not count. On
/// malformed text the count may be off, which is harmless: the XML parser refuses such text
/// right after, and the scan itself never recurses, so it cannot overflow.
fn xml_depth(xml: &str, limit: usize) -> Result<usize, (usize, usize)> {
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
pub(super) fn check_limits(xml: &str, file: &str, opts: &LoadOptions) -> Result<(), ModelError> {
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
