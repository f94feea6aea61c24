//! Parsing: xacro detection, the strict XML pre-scan and urdf-rs, and their agreement.
//!
//! urdf-rs 0.10 is used through `read_from_string` only (never its `utils`); the strict
//! scan ([`super::scan`]) reads the same document with roxmltree, and the two must agree on
//! the links and joints, in order.
//!
//! urdf-rs deserialises `<visual>`, `<collision>` and `<material>` strictly (a `<mesh>` or
//! `<texture>` without `filename` is refused), although the dynamics never read geometry or
//! appearance. So urdf-rs gets the document with those elements blanked out
//! ([`without_geometry`]): each is replaced by spaces, newlines kept, so every line and
//! column urdf-rs reports is still the line and column of the file.
//!
//! Uses [`super::scan`] and [`super::xacro`].

use super::scan::{RawJoint, RawLink, Scanner};
use super::xacro::{xacro_doc_evidence, xacro_parse_error_evidence};
use crate::error::ModelError;

/// The document as urdf-rs reads it, plus the strict raw scan (same order of links and joints).
pub(super) struct Parsed {
    pub(super) robot: urdf_rs::Robot,
    pub(super) raw_links: Vec<RawLink>,
    pub(super) raw_joints: Vec<RawJoint>,
}

/// Stage 1: xacro detection, strict XML scan, urdf-rs, and their agreement.
pub(super) fn parse(xml: &str, file: &str) -> Result<Parsed, ModelError> {
    let err_file = || file.to_owned();
    // --- strict re-scan of the raw XML -----------------------------------------------------
    let doc = roxmltree::Document::parse_with_options(
        xml,
        roxmltree::ParsingOptions {
            allow_dtd: true,
            ..Default::default()
        },
    )
    .map_err(|e| match xacro_parse_error_evidence(&e) {
        Some(evidence) => ModelError::Xacro {
            file: err_file(),
            evidence,
        },
        None => ModelError::Xml {
            file: err_file(),
            message: e.to_string(),
        },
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

    // --- urdf-rs, on the document without geometry ---------------------------------------------
    let kinematic = without_geometry(xml, &root);
    let robot = std::panic::catch_unwind(|| urdf_rs::read_from_string(&kinematic))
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

/// `xml` with every `<visual>` and `<collision>` of a `<link>` and every `<material>` of
/// the `<robot>` (`root`, of `xml`'s document) replaced by spaces, newlines kept, so that
/// positions in the result are positions in `xml`.
fn without_geometry(xml: &str, root: &roxmltree::Node) -> String {
    let mut bytes = xml.as_bytes().to_vec();
    let links = root.children().filter(|c| c.has_tag_name("link"));
    let geometry = links.flat_map(|link| {
        link.children()
            .filter(|c| c.has_tag_name("visual") || c.has_tag_name("collision"))
    });
    let materials = root.children().filter(|c| c.has_tag_name("material"));
    for element in geometry.chain(materials) {
        for b in &mut bytes[element.range()] {
            if *b != b'\n' && *b != b'\r' {
                *b = b' ';
            }
        }
    }
    // whole elements were blanked, so every multi-byte character was replaced entirely and
    // the text is still UTF-8; fall back to the original text should it ever not be
    String::from_utf8(bytes).unwrap_or_else(|_| xml.to_owned())
}

/// The URDF name of a joint type (`"revolute"`, …), for messages.
pub(super) fn urdf_type_name(t: &urdf_rs::JointType) -> &'static str {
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
