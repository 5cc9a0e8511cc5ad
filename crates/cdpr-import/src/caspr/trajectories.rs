//! CASPR's trajectories file: the points `q` of one joint-space trajectory.
//!
//! ```text
//! <trajectories><joint_trajectories>
//!   <quintic_spline_trajectory id="traj_1" time_definition="relative" time_step="0.01">
//!     <points>
//!       <point><q>x y z α β γ</q><q_dot>..</q_dot><q_ddot>..</q_ddot></point>
//!       <point time="1.0"><q>..</q>...</point>
//!     </points>
//!   </quintic_spline_trajectory>
//! ```
//!
//! Only the points are read (cdpr plans its own paths between them); velocities,
//! accelerations, times and the spline type are not.

use super::bodies::Coordinates;
use super::xml::Xml;
use crate::error::{ImportError, Input, Place};

/// The points of trajectory `id`, each with `coordinates` entries.
pub(crate) fn parse(
    text: &str,
    id: &str,
    coordinates: usize,
) -> Result<(Vec<Coordinates>, Place), ImportError> {
    let doc = super::xml::parse(text, Input::Trajectories)?;
    let xml = Xml {
        doc: &doc,
        input: Input::Trajectories,
    };
    let root = xml.root("trajectories")?;
    let in_section = |section: &str| {
        Xml::child(root, section)
            .into_iter()
            .flat_map(Xml::elements)
            .collect::<Vec<_>>()
    };
    let joint = in_section("joint_trajectories");
    if let Some(op) = in_section("operational_trajectories")
        .into_iter()
        .find(|t| t.attribute("id") == Some(id))
    {
        return Err(xml.unsupported(
            op,
            "operational-space trajectories: cdpr imports joint-space ones (<joint_trajectories>)",
        ));
    }
    let Some(trajectory) = joint.iter().find(|t| t.attribute("id") == Some(id)) else {
        let ids: Vec<&str> = joint.iter().filter_map(|t| t.attribute("id")).collect();
        let listing = if ids.is_empty() {
            "the file has none".to_owned()
        } else {
            format!("the file has: {}", ids.join(", "))
        };
        return Err(xml.invalid(root, format!("no joint trajectory `{id}` ({listing})")));
    };
    if trajectory.tag_name().name() == "file_trajectory" {
        return Err(xml.unsupported(
            *trajectory,
            "a trajectory read from other files: cdpr imports trajectories given by <points>",
        ));
    }
    let points_node = xml.required_child(*trajectory, "points")?;
    let mut points = Vec::new();
    for point in Xml::elements(points_node) {
        if point.tag_name().name() != "point" {
            return Err(xml.invalid(point, "expected <point>"));
        }
        let q_node = xml.required_child(point, "q")?;
        let q = xml.element_numbers(q_node, coordinates)?;
        points.push(Coordinates {
            q,
            place: xml.place(q_node),
        });
    }
    if points.is_empty() {
        return Err(xml.invalid(points_node, "the trajectory has no points"));
    }
    Ok((points, xml.place(*trajectory)))
}
