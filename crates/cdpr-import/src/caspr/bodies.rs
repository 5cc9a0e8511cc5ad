//! CASPR's bodies file: the one rigid link, its joint, `q_initial`, `q_min`/`q_max`, mass,
//! centre of mass, inertia tensor about the centre of mass and parent location.
//!
//! ```text
//! <bodies_system><links>
//!   <link_rigid num="1" name="...">
//!     <joint type="SPATIAL_EULER_XYZ" q_initial="..." q_min="..." q_max="..."/>
//!     <physical><mass>..</mass><com_location>x y z</com_location>
//!       <inertia ref="com"><Ixx>..</Ixx><Iyy>..</Iyy><Izz>..</Izz>
//!         <Ixy>..</Ixy><Ixz>..</Ixz><Iyz>..</Iyz></inertia>...</physical>
//!     <parent><num>0</num><location>x y z</location></parent>
//!   </link_rigid>
//! </links></bodies_system>
//! ```

use super::Warning;
use super::joint::{JointType, UNSUPPORTED_JOINTS};
use super::xml::Xml;
use crate::error::{ImportError, Input, Place};
use nalgebra::{Matrix3, Vector3};
use roxmltree::Node;

/// A coordinate vector `q` as written in the file, with its place.
#[derive(Debug, Clone)]
pub(crate) struct Coordinates {
    pub q: Vec<f64>,
    pub place: Place,
}

/// The link of a single-link model, in CASPR's axes.
#[derive(Debug, Clone)]
pub(crate) struct Body {
    /// The link's `name`.
    pub name: String,
    pub joint: JointType,
    /// Where the `<joint>` element is.
    pub joint_place: Place,
    /// `q_initial`, or `None` when the file gives none.
    pub q_initial: Option<Coordinates>,
    /// `q_min` and `q_max` (may hold infinities), when both are given.
    pub bounds: Option<(Vec<f64>, Vec<f64>)>,
    /// Mass, kg.
    pub mass: f64,
    /// Centre of mass in the joint frame, m.
    pub com: Vector3<f64>,
    /// The `<inertia ref="com">` tensor about the centre of mass in the link (joint)
    /// frame, kg·m², `[[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]]`, with the
    /// element's place; `None` when the file gives none.
    pub inertia: Option<(Matrix3<f64>, Place)>,
    /// The joint's `<parent><location>` in the world frame, m.
    pub parent_location: Vector3<f64>,
    /// Where the `<links>` element is.
    pub place: Place,
}

/// Children of `<physical>` that cdpr does not need.
const PHYSICAL_IGNORED: &[&str] = &["end_location"];

/// Parses the bodies file.
pub(crate) fn parse(text: &str, warnings: &mut Vec<Warning>) -> Result<Body, ImportError> {
    let doc = super::xml::parse(text, Input::Bodies)?;
    let xml = Xml {
        doc: &doc,
        input: Input::Bodies,
    };
    let root = xml.root("bodies_system")?;
    let links = xml.required_child(root, "links")?;
    let mut rigid = Vec::new();
    for link in Xml::elements(links) {
        if link.tag_name().name() == "link_rigid" {
            rigid.push(link);
        } else {
            return Err(xml.unsupported(link, "cdpr models one rigid platform (<link_rigid>)"));
        }
    }
    let link = match rigid.as_slice() {
        [] => return Err(xml.invalid(links, "no <link_rigid>: the model has no platform")),
        [one] => *one,
        [_, second, ..] => {
            return Err(xml.unsupported(
                *second,
                format!(
                    "multi-link bodies: cdpr models one rigid platform, this file has {} links",
                    rigid.len()
                ),
            ));
        }
    };
    let num = xml.required_attribute(link, "num")?;
    if num.trim() != "1" {
        return Err(xml.invalid(
            link,
            format!("num = `{num}`: the one link must be num=\"1\""),
        ));
    }
    let joint_node = xml.required_child(link, "joint")?;
    let joint = joint_type(&xml, joint_node)?;
    let n = joint.coordinates();
    let coordinates =
        |name: &str, infinity_allowed: bool| -> Result<Option<Coordinates>, ImportError> {
            let Some(text) = joint_node.attribute(name) else {
                return Ok(None);
            };
            let place = xml.attribute_place(joint_node, name);
            let what = format!("attribute {name} of a {} joint", joint.name());
            let q = xml.numbers(
                text,
                Some(n),
                (&what, infinity_allowed),
                joint_node,
                place.clone(),
            )?;
            Ok(Some(Coordinates { q, place }))
        };
    let q_initial = coordinates("q_initial", false)?;
    if q_initial.is_none() {
        warnings.push(Warning {
            place: Some(xml.place(joint_node)),
            message: "<joint> has no q_initial: no named pose for it".into(),
        });
    }
    let bounds = match (coordinates("q_min", true)?, coordinates("q_max", true)?) {
        (Some(lo), Some(hi)) => {
            if let Some(k) = (0..n).find(|&k| lo.q[k] > hi.q[k]) {
                return Err(ImportError::Invalid {
                    place: hi.place,
                    element: "joint".into(),
                    message: format!(
                        "q_max entry {} ({}) is below q_min's ({})",
                        k + 1,
                        hi.q[k],
                        lo.q[k]
                    ),
                });
            }
            Some((lo.q, hi.q))
        }
        _ => None,
    };
    let physical = xml.required_child(link, "physical")?;
    let mass_node = xml.required_child(physical, "mass")?;
    let mass = xml.element_numbers(mass_node, 1)?[0];
    if mass <= 0.0 {
        return Err(xml.invalid(mass_node, format!("the mass must be > 0 kg, got {mass}")));
    }
    let com = xml.child_vector(physical, "com_location")?;
    let inertia = match Xml::child(physical, "inertia") {
        Some(node) => Some((inertia(&xml, node)?, xml.place(node))),
        None => None,
    };
    for child in Xml::elements(physical) {
        let name = child.tag_name().name();
        if !matches!(name, "mass" | "com_location" | "inertia") && !PHYSICAL_IGNORED.contains(&name)
        {
            warnings.push(ignored(&xml, child));
        }
    }
    let parent = xml.required_child(link, "parent")?;
    let parent_num = xml.required_child(parent, "num")?;
    if xml.element_numbers(parent_num, 1)?[0] != 0.0 {
        return Err(xml.unsupported(
            parent_num,
            "the platform's parent must be link 0, the frame (multi-link bodies)",
        ));
    }
    let parent_location = match Xml::child(parent, "location") {
        Some(_) => xml.child_vector(parent, "location")?,
        None => Vector3::zeros(),
    };
    for child in Xml::elements(link) {
        if !matches!(child.tag_name().name(), "joint" | "physical" | "parent") {
            warnings.push(ignored(&xml, child));
        }
    }
    Ok(Body {
        name: link.attribute("name").unwrap_or("CASPR model").to_owned(),
        joint,
        joint_place: xml.place(joint_node),
        q_initial,
        bounds,
        mass,
        com,
        inertia,
        parent_location,
        place: xml.place(links),
    })
}

/// The tensor of `<inertia ref="com">`: its six entries `Ixx, Iyy, Izz, Ixy, Ixz, Iyz`
/// (each required, one number each) as `[[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]]`.
/// Another `ref` (or none) is refused: cdpr's tensor is the one about the centre of mass.
fn inertia(xml: &Xml<'_, '_>, node: Node<'_, '_>) -> Result<Matrix3<f64>, ImportError> {
    let reference = xml.required_attribute(node, "ref")?.trim();
    if reference != "com" {
        return Err(xml.unsupported(
            node,
            format!(
                "ref = `{reference}`: cdpr imports the inertia about the centre of mass \
                 (ref=\"com\")"
            ),
        ));
    }
    let entry = |name: &str| xml.child_number(node, name);
    let (ixx, iyy, izz) = (entry("Ixx")?, entry("Iyy")?, entry("Izz")?);
    let (ixy, ixz, iyz) = (entry("Ixy")?, entry("Ixz")?, entry("Iyz")?);
    for child in Xml::elements(node) {
        let name = child.tag_name().name();
        if !matches!(name, "Ixx" | "Iyy" | "Izz" | "Ixy" | "Ixz" | "Iyz") {
            return Err(xml.invalid(
                child,
                format!("<{name}> in <inertia>: expected Ixx, Iyy, Izz, Ixy, Ixz, Iyz"),
            ));
        }
    }
    Ok(Matrix3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz))
}

/// The `type` of `<joint>`, if cdpr imports it.
fn joint_type(xml: &Xml<'_, '_>, joint: Node<'_, '_>) -> Result<JointType, ImportError> {
    let name = xml.required_attribute(joint, "type")?.trim();
    if let Some(j) = JointType::from_name(name) {
        return Ok(j);
    }
    let supported = JointType::ALL.map(JointType::name).join(", ");
    match UNSUPPORTED_JOINTS.iter().find(|(n, _)| *n == name) {
        Some((_, what)) => Err(xml.unsupported(
            joint,
            format!("type {name} is {what}; cdpr imports {supported}"),
        )),
        None => Err(xml.invalid(
            joint,
            format!("unknown joint type `{name}` (cdpr imports {supported})"),
        )),
    }
}

/// The warning that an element was not read.
fn ignored(xml: &Xml<'_, '_>, node: Node<'_, '_>) -> Warning {
    Warning {
        place: Some(xml.place(node)),
        message: format!("<{}> is not read by the importer", node.tag_name().name()),
    }
}
