//! xacro detection: a xacro macro file handed to the URDF loader is refused with a message
//! that says how to expand it.
//!
//! Detection reads the XML parser's view of the document, never the raw text, so
//! `<xacro:…>` written inside a comment (as talos, bolt, b1 or tiago_pro ship it) is not
//! evidence. Evidence is:
//! - an element or attribute with the prefix `xacro:` that no `xmlns:xacro` declares (the
//!   parser refuses the document; [`xacro_parse_error_evidence`] turns that refusal into
//!   xacro evidence with its line);
//! - an element or attribute in a namespace declared by `xmlns:xacro`, or whose namespace
//!   URI names xacro (`http://www.ros.org/wiki/xacro`, …);
//! - a `${…}` or `$(…)` substitution in an attribute value.
//!
//! A bare `xmlns:xacro` declaration that no element uses is *not* evidence: flattened xacro
//! output keeps it on `<robot>`, and manufacturer URDFs ship that way.
//!
//! A leaf of the loader: it uses none of its siblings.

/// xacro evidence in a parse error: an undeclared `xacro:` prefix (`None` for any other
/// error, which stays an XML error).
pub(super) fn xacro_parse_error_evidence(e: &roxmltree::Error) -> Option<String> {
    match e {
        roxmltree::Error::UnknownNamespace(prefix, pos) if prefix == "xacro" => Some(format!(
            "line {}: it uses the prefix xacro: (a <xacro:…> element or attribute) without declaring it",
            pos.row
        )),
        _ => None,
    }
}

/// Whether `ns` is a xacro namespace in the scope of `node`: bound to the prefix `xacro`
/// there, or a URI that names xacro.
fn is_xacro_namespace(node: &roxmltree::Node, ns: &str) -> bool {
    ns.contains("xacro") || node.lookup_namespace_uri(Some("xacro")) == Some(ns)
}

/// Looks for xacro constructs in the parsed document: elements and attributes in a xacro
/// namespace (see the module doc) and `${…}` / `$(…)` substitutions in attribute values.
/// Comments are not elements, so nothing written inside one counts.
pub(super) fn xacro_doc_evidence(doc: &roxmltree::Document) -> Option<String> {
    for node in doc.descendants().filter(|n| n.is_element()) {
        let tag = node.tag_name();
        let line = doc.text_pos_at(node.range().start).row;
        if tag
            .namespace()
            .is_some_and(|ns| is_xacro_namespace(&node, ns))
        {
            return Some(format!(
                "line {line}: it contains a xacro element <xacro:{}>",
                tag.name()
            ));
        }
        for a in node.attributes() {
            if a.namespace()
                .is_some_and(|ns| is_xacro_namespace(&node, ns))
            {
                return Some(format!(
                    "line {line}: <{}> has a xacro attribute xacro:{}",
                    tag.name(),
                    a.name()
                ));
            }
            if a.value().contains("${") || a.value().contains("$(") {
                return Some(format!(
                    "line {line}: attribute {}=\"{}\" of <{}> is a xacro substitution",
                    a.name(),
                    a.value(),
                    tag.name()
                ));
            }
        }
    }
    None
}
