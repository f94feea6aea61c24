//! xacro detection: a xacro macro file handed to the URDF loader is refused with a message
//! that says how to expand it.
//!
//! A leaf of the loader: it uses none of its siblings.

/// Looks for xacro constructs in the raw text (before XML parsing, which would fail on an
/// undeclared `xacro:` prefix).
///
/// A bare `xmlns:xacro` declaration is *not* evidence: flattened xacro output keeps it on
/// `<robot>`, and manufacturer URDFs ship that way.
pub(super) fn xacro_text_evidence(xml: &str) -> Option<String> {
    xml.contains("<xacro:")
        .then(|| "it contains <xacro:…> elements".to_owned())
}

/// Looks for xacro constructs in the parsed document: elements in the xacro namespace and
/// `${…}` / `$(…)` substitutions in attribute values.
pub(super) fn xacro_doc_evidence(doc: &roxmltree::Document) -> Option<String> {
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
