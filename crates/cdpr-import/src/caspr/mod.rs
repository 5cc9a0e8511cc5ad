//! CASPR's XML model files → a cdpr [`Scene`].
//!
//! [CASPR](https://github.com/darwinlau/CASPR) describes a robot in a bodies file (links,
//! joint, mass, centre of mass, `q_initial`, `q_min`/`q_max`), a cables file (cable sets,
//! force limits, attachments) and a trajectories file. [`import`] reads a single-link
//! model into a scene the scene loader accepts:
//!
//! | CASPR | cdpr scene |
//! |---|---|
//! | joint type | `robot.motion` ([`JointType`]: spatial6, translational3, planar3) |
//! | `<mass>`, `<com_location>` | `robot.platform.mass`, `robot.platform.com` |
//! | `<inertia ref="com">` `Ixx` … `Iyz` | `robot.platform.inertia` (about the COM, link frame; turned into cdpr's axes for the YZ and XZ planar joints) |
//! | `<cable_ideal>` link 0 / link 1 `<location>` | `cables[i].anchor` / `cables[i].attachment` (joint frame) |
//! | `force_min`, `force_max` | `cables[i].t_min`, `cables[i].t_max` |
//! | `q_initial` | `poses[0]`, named `q_initial` |
//! | `q_min`, `q_max` (translations) | `workspace` |
//! | a trajectory's points | further named poses, or the `task` (first → last point) |
//! | gravity `(0, 0, −9.81)` | `robot.gravity` |
//!
//! What CASPR does not give cdpr, the import fills with documented defaults and a
//! [`Warning`]: the cables' `ea` ([`DEFAULT_EA`], CASPR's ideal cables are rigid) and the
//! platform box ([`default_platform_box`]). What cdpr does not model — several links,
//! spring or variable-stiffness cables, pulleys with a `cable_entry_vector`, spherical
//! and other joints — is an [`ImportError::Unsupported`] naming the element and its line,
//! never a silently different robot. Angle limits, `end_location`, velocities and times
//! are not needed by statics and are not read.

mod assemble;
mod bodies;
mod cables;
mod joint;
mod trajectories;
mod xml;

pub use assemble::default_platform_box;
pub use joint::{JointType, euler_from_rotation, rx, ry, rz};

use crate::error::{ImportError, Input, Place};
use cdpr_model::Scene;
use nalgebra::Vector3;
use std::fmt;
use std::path::Path;

/// The axial stiffness `E·A` given to every imported cable, N (Dyneema rope of a few
/// millimetres). Only stiffness results depend on it.
pub const DEFAULT_EA: f64 = 1.0e5;

/// The least side of the default platform box, m.
pub const MIN_BOX_SIDE: f64 = 0.01;

/// What to import besides the robot, and values CASPR does not give.
///
/// # Example
/// ```
/// use cdpr_import::caspr::ImportOptions;
/// let options = ImportOptions { cable_set: Some("original"), ea: Some(2.0e5), ..Default::default() };
/// assert!(options.trajectory.is_none());
/// ```
#[derive(Debug, Clone, Copy, Default)]
pub struct ImportOptions<'a> {
    /// The cable set's `id`; default the file's `default_cable_set`, else its only set.
    pub cable_set: Option<&'a str>,
    /// The trajectories file's text, for [`ImportOptions::trajectory`].
    pub trajectories_xml: Option<&'a str>,
    /// The `id` of the joint trajectory whose points to import.
    pub trajectory: Option<&'a str>,
    /// Make the trajectory the scene's `task` (first point → last point) as well as named
    /// poses. Its first and last points must have the same orientation.
    pub trajectory_as_task: bool,
    /// `E·A` of every cable, N (> 0); default [`DEFAULT_EA`] with a warning.
    pub ea: Option<f64>,
    /// The platform box's full sides, m (each > 0); default [`default_platform_box`]
    /// with a warning.
    pub platform_box: Option<Vector3<f64>>,
}

/// Something the import filled in or left out that the user should know about.
#[derive(Debug, Clone, PartialEq)]
pub struct Warning {
    /// Where in the input, when it is about one element.
    pub place: Option<Place>,
    /// What was done; starts with the scene field's JSON path when it is about one.
    pub message: String,
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.place {
            Some(place) => write!(f, "{place}: {}", self.message),
            None => f.write_str(&self.message),
        }
    }
}

/// An imported model: the scene, and the warnings about defaults and unread elements.
#[derive(Debug, Clone)]
pub struct Imported {
    /// The scene (validated by the scene loader).
    pub scene: Scene,
    /// The joint type of the model.
    pub joint: JointType,
    /// The cable set imported.
    pub cable_set: String,
    /// Defaults filled in and elements not read, in file order.
    pub warnings: Vec<Warning>,
}

/// Imports a single-link CASPR model from the text of its bodies and cables files.
///
/// # Errors
/// [`ImportError::Malformed`] for XML that does not parse (with line and column),
/// [`ImportError::Invalid`] for a missing element or attribute or a wrong value (such as
/// a count of coordinates), [`ImportError::Unsupported`] for what cdpr does not model,
/// [`ImportError::Option`] for bad options, [`ImportError::Scene`] when the robot fails
/// the scene's validation at a pose of the model (a cable of zero length there).
///
/// # Example
/// ```
/// use cdpr_import::caspr::{import, ImportOptions};
/// let bodies = r#"<bodies_system><links><link_rigid num="1" name="point">
///     <joint type="T_XYZ" q_initial="0 0 1" q_min="-1 -1 0" q_max="1 1 2"/>
///     <physical><mass>2</mass><com_location>0 0 0</com_location></physical>
///     <parent><num>0</num><location>0 0 0</location></parent>
///   </link_rigid></links></bodies_system>"#;
/// let cable = |x: f64, y: f64| format!(
///     r#"<cable_ideal name="c" attachment_reference="joint">
///          <properties><force_min>1</force_min><force_max>100</force_max></properties>
///          <attachments>
///            <attachment><link>0</link><location>{x} {y} 2</location></attachment>
///            <attachment><link>1</link><location>0 0 0</location></attachment>
///          </attachments></cable_ideal>"#);
/// let cables = format!(
///     r#"<cables default_cable_set="a"><cable_set id="a">{}{}{}{}</cable_set></cables>"#,
///     cable(-1.0, -1.0), cable(1.0, -1.0), cable(1.0, 1.0), cable(-1.0, 1.0));
/// let imported = import(bodies, &cables, &ImportOptions::default()).unwrap();
/// let scene = &imported.scene;
/// assert_eq!(scene.robot.cable_count(), 4);
/// assert_eq!(scene.poses[0].name, "q_initial");
/// assert_eq!(scene.poses[0].position, nalgebra::Vector3::new(0.0, 0.0, 1.0));
/// assert_eq!(scene.workspace.unwrap().max.z, 2.0);
/// // EA and the platform box were not in the files: defaults, each with a warning.
/// assert_eq!(scene.robot.cables[0].ea, Some(cdpr_import::caspr::DEFAULT_EA));
/// assert_eq!(imported.warnings.len(), 2);
/// ```
pub fn import(
    bodies_xml: &str,
    cables_xml: &str,
    options: &ImportOptions<'_>,
) -> Result<Imported, ImportError> {
    assemble::import(bodies_xml, cables_xml, options, &Sources::default())
}

/// Imports a model from its files: `bodies` and `cables`, and `trajectories` for
/// [`ImportOptions::trajectory`] (its text replaces [`ImportOptions::trajectories_xml`]).
/// Errors name the file's path; the scene's notes name the files.
///
/// # Errors
/// [`ImportError::Io`] when a file cannot be read, otherwise as [`import`].
pub fn import_files(
    bodies: &Path,
    cables: &Path,
    trajectories: Option<&Path>,
    options: &ImportOptions<'_>,
) -> Result<Imported, ImportError> {
    let read = |file: &Path| {
        std::fs::read_to_string(file).map_err(|source| ImportError::Io {
            file: file.to_owned(),
            source,
        })
    };
    let bodies_xml = read(bodies)?;
    let cables_xml = read(cables)?;
    let trajectories_xml = trajectories.map(read).transpose()?;
    let mut options = *options;
    if let Some(text) = &trajectories_xml {
        options.trajectories_xml = Some(text);
    }
    let name = |file: &Path| {
        file.file_name().map_or_else(
            || file.display().to_string(),
            |n| n.to_string_lossy().into_owned(),
        )
    };
    let sources = Sources {
        bodies: Some(name(bodies)),
        cables: Some(name(cables)),
        trajectories: trajectories.map(name),
    };
    assemble::import(&bodies_xml, &cables_xml, &options, &sources).map_err(|e| {
        let e = e
            .in_file(Input::Bodies, bodies)
            .in_file(Input::Cables, cables);
        match trajectories {
            Some(t) => e.in_file(Input::Trajectories, t),
            None => e,
        }
    })
}

/// The inputs' file names, for the scene's notes.
#[derive(Debug, Clone, Default)]
pub(crate) struct Sources {
    pub bodies: Option<String>,
    pub cables: Option<String>,
    pub trajectories: Option<String>,
}
