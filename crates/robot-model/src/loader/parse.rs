//! Parsing: xacro detection, the strict XML pre-scan and urdf-rs, and their agreement.
//!
//! urdf-rs 0.10 is used through `read_from_string` only (never its `utils`); the strict
//! scan ([`super::scan`]) reads the same document with roxmltree, and the two must agree on
//! the links and joints, in order.
//!
//! Uses [`super::scan`] and [`super::xacro`].

use super::scan::{RawJoint, RawLink, Scanner};
use super::xacro::{xacro_doc_evidence, xacro_text_evidence};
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
