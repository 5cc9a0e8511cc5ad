//! CASPR's cables file: the cable sets, and in the chosen one each `<cable_ideal>`'s force
//! limits and its two attachments (link 0 = frame anchor, link 1 = platform attachment).
//!
//! ```text
//! <cables default_cable_set="original">
//!   <cable_set id="original">
//!     <cable_ideal name="cable 1" attachment_reference="joint">
//!       <properties><force_min>0</force_min><force_max>720</force_max></properties>
//!       <attachments>
//!         <attachment><link>0</link><location>x y z</location></attachment>
//!         <attachment><link>1</link><location>x y z</location></attachment>
//!       </attachments>
//!     </cable_ideal>
//! ```
//!
//! With `attachment_reference="com"` a platform attachment is given from the centre of
//! mass; it is moved to the joint frame, cdpr's platform frame: `b = r_G + location`.
//! Frame anchors are world points under either reference.

use super::xml::Xml;
use crate::error::{ImportError, Input, Place};
use nalgebra::Vector3;
use roxmltree::Node;

/// One cable, in CASPR's axes.
#[derive(Debug, Clone)]
pub(crate) struct CableDef {
    /// Anchor on the frame (link 0), world frame, m.
    pub anchor: Vector3<f64>,
    /// Attachment on the platform (link 1), joint frame, m.
    pub attachment: Vector3<f64>,
    /// `force_min`, N.
    pub force_min: f64,
    /// `force_max`, N.
    pub force_max: f64,
    /// Whether the file gave the attachment from the centre of mass.
    pub from_com: bool,
}

/// The chosen cable set.
#[derive(Debug, Clone)]
pub(crate) struct CableSet {
    pub id: String,
    pub cables: Vec<CableDef>,
    /// Where the `<cable_set>` element is.
    pub place: Place,
}

/// Cable models of CASPR that are not ideal, rigid cables.
const SPRING_CABLES: &[&str] = &[
    "cable_linear_spring",
    "cable_passive_linear_spring",
    "cable_vsd_flexure_linear",
    "cable_vsd_torsion_spring",
    "cable_vsd_polynomial",
];

/// Parses the cables file and picks the set `wanted`, else the file's
/// `default_cable_set`, else its only set. `com` is the link's centre of mass (joint
/// frame) for `attachment_reference="com"`.
pub(crate) fn parse(
    text: &str,
    wanted: Option<&str>,
    com: &Vector3<f64>,
) -> Result<CableSet, ImportError> {
    let doc = super::xml::parse(text, Input::Cables)?;
    let xml = Xml {
        doc: &doc,
        input: Input::Cables,
    };
    let root = xml.root("cables")?;
    let sets: Vec<Node<'_, '_>> = Xml::elements(root)
        .filter(|n| n.tag_name().name() == "cable_set")
        .collect();
    let ids: Vec<&str> = sets.iter().filter_map(|s| s.attribute("id")).collect();
    let listing = if ids.is_empty() {
        "the file has none".to_owned()
    } else {
        format!("the file has: {}", ids.join(", "))
    };
    let id = match (wanted, root.attribute("default_cable_set")) {
        (Some(id), _) => id,
        (None, Some(id)) if !id.is_empty() => id,
        (None, _) if sets.len() == 1 => sets[0].attribute("id").unwrap_or(""),
        (None, _) => {
            return Err(xml.invalid(
                root,
                format!("no default_cable_set: choose a cable set ({listing})"),
            ));
        }
    };
    let set = sets
        .iter()
        .find(|s| s.attribute("id") == Some(id))
        .ok_or_else(|| xml.invalid(root, format!("no cable set `{id}` ({listing})")))?;
    let mut cables = Vec::new();
    for node in Xml::elements(*set) {
        cables.push(cable(&xml, node, com)?);
    }
    if cables.is_empty() {
        return Err(xml.invalid(*set, "the cable set has no cables"));
    }
    Ok(CableSet {
        id: id.to_owned(),
        cables,
        place: xml.place(*set),
    })
}

/// One `<cable_ideal>`.
fn cable(
    xml: &Xml<'_, '_>,
    node: Node<'_, '_>,
    com: &Vector3<f64>,
) -> Result<CableDef, ImportError> {
    let kind = node.tag_name().name();
    if SPRING_CABLES.contains(&kind) {
        return Err(xml.unsupported(
            node,
            "spring and variable-stiffness cables: cdpr imports rigid <cable_ideal> cables",
        ));
    }
    if kind != "cable_ideal" {
        return Err(xml.unsupported(
            node,
            "unknown cable model: cdpr imports <cable_ideal> cables",
        ));
    }
    let name = node.attribute("name").unwrap_or("").to_owned();
    let from_com = match xml.required_attribute(node, "attachment_reference")?.trim() {
        "joint" => false,
        "com" => true,
        other => {
            return Err(xml.invalid(
                node,
                format!("attachment_reference = `{other}`: expected `joint` or `com`"),
            ));
        }
    };
    for child in Xml::elements(node) {
        if !matches!(child.tag_name().name(), "properties" | "attachments") {
            return Err(xml.unsupported(
                child,
                "a <cable_ideal> holds <properties> and <attachments> only",
            ));
        }
    }
    let properties = xml.required_child(node, "properties")?;
    let force_min = xml.child_number(properties, "force_min")?;
    let force_max = xml.child_number(properties, "force_max")?;
    if force_min < 0.0 {
        let at = xml.required_child(properties, "force_min")?;
        return Err(xml.invalid(
            at,
            format!("a cable can only pull: force_min = {force_min} N < 0"),
        ));
    }
    if force_max <= force_min {
        let at = xml.required_child(properties, "force_max")?;
        return Err(xml.invalid(
            at,
            format!("force_max ({force_max} N) must exceed force_min ({force_min} N)"),
        ));
    }
    for child in Xml::elements(properties) {
        if !matches!(child.tag_name().name(), "force_min" | "force_max") {
            return Err(xml.unsupported(
                child,
                "an ideal cable's properties are force_min and force_max",
            ));
        }
    }
    let attachments_node = xml.required_child(node, "attachments")?;
    let mut attachments = Vec::new();
    for a in Xml::elements(attachments_node) {
        if a.tag_name().name() != "attachment" {
            return Err(xml.unsupported(
                a,
                "pulley attachments (cable_entry_vector, pulley radius): cdpr's cables run \
                 straight from a fixed anchor point; use <attachment>",
            ));
        }
        attachments.push((a, attachment(xml, a)?));
    }
    let (anchor, attachment) = match attachments.as_slice() {
        [(_, first), (at, second)] => match (first.0, second.0) {
            (0, 1) => (first.1, second.1),
            (1, 0) => (second.1, first.1),
            _ => {
                return Err(xml.invalid(
                    *at,
                    format!(
                        "the two attachments are on links {} and {}: one must be on link 0 \
                         (the frame) and one on link 1 (the platform)",
                        first.0, second.0
                    ),
                ));
            }
        },
        [_, _, (third, _), ..] => {
            return Err(xml.unsupported(
                *third,
                format!(
                    "a cable routed through {} attachments: cdpr's cables run straight from \
                     one anchor to one attachment",
                    attachments.len()
                ),
            ));
        }
        _ => {
            return Err(xml.invalid(
                attachments_node,
                format!(
                    "cable `{name}` has {} attachment(s): it needs two, link 0 (the frame) \
                     and link 1 (the platform)",
                    attachments.len()
                ),
            ));
        }
    };
    Ok(CableDef {
        anchor,
        attachment: if from_com {
            com + attachment
        } else {
            attachment
        },
        force_min,
        force_max,
        from_com,
    })
}

/// One `<attachment>`: its link (0 or 1) and location.
fn attachment(xml: &Xml<'_, '_>, node: Node<'_, '_>) -> Result<(u8, Vector3<f64>), ImportError> {
    for child in Xml::elements(node) {
        if !matches!(child.tag_name().name(), "link" | "location") {
            return Err(xml.unsupported(
                child,
                "an <attachment> is a point: <link> and <location> (no cable_entry_vector or pulley)",
            ));
        }
    }
    let link_node = xml.required_child(node, "link")?;
    let link = xml.element_numbers(link_node, 1)?[0];
    let link = if link == 0.0 {
        0
    } else if link == 1.0 {
        1
    } else if link.fract() == 0.0 && link > 1.0 {
        return Err(xml.unsupported(
            link_node,
            format!(
                "link {link}: multi-link bodies (cdpr models link 0, the frame, and link 1, \
                 the platform)"
            ),
        ));
    } else {
        return Err(xml.invalid(link_node, format!("link `{link}` is not a link number")));
    };
    let location = xml.child_vector(node, "location")?;
    Ok((link, location))
}
