//! Input limits checked before any parsing: file size (a regular file, a string, `/dev/zero`)
//! and element nesting depth (a 12 000-deep URDF used to overflow the stack inside urdf-rs).

use neurobarrier_robot_model::input::InputError;
use neurobarrier_robot_model::{DEFAULT_MAX_XML_DEPTH, LoadOptions, Model, ModelError};

/// `<robot>` holding one link and `depth - 1` nested `<a>` elements (depth `depth` in all).
fn nested(depth: usize) -> String {
    let inner = depth.saturating_sub(1);
    format!(
        "<robot name=\"deep\"><link name=\"base\"/>\n{}{}</robot>",
        "<a>".repeat(inner),
        "</a>".repeat(inner)
    )
}

#[test]
fn a_12000_deep_document_is_refused_with_depth_line_and_limit() {
    let e = Model::from_urdf_str(&nested(12_000), &LoadOptions::default()).unwrap_err();
    match &e {
        ModelError::TooDeep {
            depth, limit, line, ..
        } => {
            assert_eq!(*limit, DEFAULT_MAX_XML_DEPTH);
            assert_eq!(*depth, DEFAULT_MAX_XML_DEPTH + 1);
            assert_eq!(*line, 2);
        }
        other => panic!("expected TooDeep, got {other}"),
    }
    let msg = e.to_string();
    assert!(
        msg.contains("65 deep") && msg.contains("limit of 64"),
        "{msg}"
    );
}

#[test]
fn depth_counting_matches_the_xml_structure() {
    // exactly at the limit loads (the wrappers are unknown elements, which URDF ignores);
    // one more is refused
    let opts = LoadOptions::default().max_xml_depth(5);
    assert!(Model::from_urdf_str(&nested(5), &opts).is_ok());
    assert!(matches!(
        Model::from_urdf_str(&nested(6), &opts),
        Err(ModelError::TooDeep { depth: 6, .. })
    ));
    // self-closing tags, comments, CDATA, `>` inside quotes and a DTD do not add depth
    let tricky = r#"<?xml version="1.0"?>
<!DOCTYPE robot [ <!ENTITY x "1"> ]>
<robot name="a>b"><!-- <a><a><a> --><a q='>'><![CDATA[<a><a>]]></a><link name="base"/></robot>"#;
    let opts = LoadOptions::default().max_xml_depth(2);
    assert!(Model::from_urdf_str(tricky, &opts).is_ok());
}

#[test]
fn a_string_over_the_size_limit_is_refused_before_parsing() {
    let xml = "<robot name=\"r\"><link name=\"base\"/></robot>";
    let opts = LoadOptions::default().max_file_bytes(10);
    let e = Model::from_urdf_str(xml, &opts).unwrap_err();
    assert!(
        matches!(e, ModelError::TooLarge { bytes, limit: 10, .. } if bytes == xml.len()),
        "{e}"
    );
}

#[test]
fn a_file_over_the_size_limit_is_refused_with_its_size() {
    // A fresh directory of this test's own (removed when `dir` drops).
    let dir = tempfile::Builder::new()
        .prefix("nb-limits-")
        .tempdir()
        .unwrap();
    let path = dir.path().join("big.urdf");
    let xml = format!(
        "<robot name=\"r\">{}<link name=\"base\"/></robot>",
        " ".repeat(2000)
    );
    std::fs::write(&path, &xml).unwrap();
    let opts = LoadOptions::default().max_file_bytes(1000);
    let e = Model::from_urdf_file(&path, &opts).unwrap_err();
    assert!(
        matches!(&e, ModelError::Input(InputError::TooLarge { size: Some(s), limit: 1000, .. }) if *s == xml.len() as u64),
        "{e}"
    );
    assert!(e.to_string().contains("big.urdf"), "{e}");
    assert!(Model::from_urdf_file(&path, &LoadOptions::default()).is_ok());
}

#[test]
fn dev_zero_as_a_urdf_is_refused_unread() {
    if !std::path::Path::new("/dev/zero").exists() {
        eprintln!("skipped: this system has no /dev/zero");
        return;
    }
    // a device is refused from its metadata, before it is opened
    let e = Model::from_urdf_file("/dev/zero", &LoadOptions::default()).unwrap_err();
    assert!(
        matches!(
            e,
            ModelError::Input(InputError::NotAFile {
                kind: "a character device",
                ..
            })
        ),
        "{e}"
    );
    assert!(e.to_string().contains("/dev/zero"), "{e}");
}

/// A serial chain of `n` revolute joints about alternating axes.
fn chain(n: usize) -> String {
    let mut s = String::from("<robot name=\"long\"><link name=\"l0\"/>");
    let inertial = r#"<inertial><origin xyz="0.05 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>"#;
    for i in 1..=n {
        let axis = ["1 0 0", "0 1 0", "0 0 1"][i % 3];
        s.push_str(&format!(
            "<link name=\"l{i}\">{inertial}</link><joint name=\"j{i}\" type=\"continuous\"><parent link=\"l{}\"/><child link=\"l{i}\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"{axis}\"/></joint>",
            i - 1
        ));
    }
    s.push_str("</robot>");
    s
}

#[test]
fn more_moving_joints_than_max_dof_are_refused_before_any_nv_squared_allocation() {
    let xml = chain(20);
    let opts = LoadOptions::default().max_dof(19);
    let e = Model::from_urdf_str(&xml, &opts).unwrap_err();
    assert!(
        matches!(
            e,
            ModelError::TooManyDof {
                dof: 20,
                limit: 19,
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("20 moving joints"), "{e}");
    assert_eq!(
        Model::from_urdf_str(&xml, &LoadOptions::default())
            .unwrap()
            .nv(),
        20
    );
    // a locked joint does not count
    let opts = LoadOptions::default().max_dof(19).lock("j20", 0.0);
    assert_eq!(Model::from_urdf_str(&xml, &opts).unwrap().nv(), 19);
}
