//! The robot and its world as a scene file gives them (docs/scene-format.md; every field is described
//! in `docs/scene-format.md`): the robot, its load, the obstacles, the workspace, a task
//! and named poses, with notes on where the data comes from.
//!
//! A scene file is one JSON document. The settings of the layers above (the planner's,
//! the reconfiguration's) are sections of the same document that this crate does not
//! read: [`Scene::from_json_str`] reads the model's part — strictly inside it, an unknown
//! or missing field in `robot`, `obstacles`, … is an error naming its JSON path
//! (`robot.cables[3].anchor`) — and leaves the other top-level sections to the crates
//! that own them. `cdpr_scene::SceneFile` reads the whole document and rejects a
//! top-level field nobody owns. [`Scene::validate`] checks the values; [`parse_json`] is
//! the one parser with JSON paths that every section uses.

use crate::error::ModelError;
use crate::external::Load;
use crate::limits::{self, check_range_vec};
use crate::obstacle::Obstacle;
use crate::pose::Pose;
use crate::robot::{Aabb, Robot};
use crate::task::{NamedPose, Task};
use serde::de::{DeserializeOwned, DeserializeSeed, Deserializer, IgnoredAny, MapAccess, Visitor};
use serde::{Deserialize, Serialize};
use std::marker::PhantomData;
use std::path::{Path, PathBuf};

/// Why a scene file could not be read.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SceneError {
    /// The file could not be read.
    #[error("cannot read {}", file.display())]
    Io {
        /// The file.
        file: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The JSON is malformed, has an unknown field, lacks a field or has a wrong type.
    #[error("{path}: {message}")]
    Parse {
        /// JSON path of the field at fault (`robot.cables[3].anchor`).
        path: String,
        /// What is wrong.
        message: String,
    },
    /// The document parsed but a value is invalid.
    #[error(transparent)]
    Invalid(#[from] ModelError),
}

impl SceneError {
    /// The JSON path of the field at fault, when there is one.
    pub fn path(&self) -> Option<String> {
        match self {
            Self::Io { .. } => None,
            Self::Parse { path, .. } => Some(path.clone()),
            Self::Invalid(e) => match e {
                ModelError::NonFinite { path, .. }
                | ModelError::NonPositive { path, .. }
                | ModelError::NegativeMinTension { path, .. }
                | ModelError::TensionBounds { path, .. }
                | ModelError::EmptyBox { path, .. }
                | ModelError::Length { path, .. }
                | ModelError::Invalid { path, .. }
                | ModelError::OutOfRange { path, .. } => Some(path.clone()),
                ModelError::TooFewCables { .. } => Some("robot.cables".into()),
                ModelError::ZeroLengthCable { cable, .. } => Some(format!("robot.cables[{cable}]")),
                _ => None,
            },
        }
    }
}

/// The robot and its world: the model's part of a scene file.
///
/// # Example
/// ```
/// use cdpr_model::Scene;
/// let scene = Scene::from_json_str(r#"{
///   "robot": {"name": "one cable", "motion": "translational3", "gravity": [0, 0, -9.81],
///     "platform": {"mass": 1, "com": [0, 0, 0]},
///     "cables": [
///       {"anchor": [0, 0, 2], "attachment": [0, 0, 0], "t_min": 1, "t_max": 100, "ea": 1e4},
///       {"anchor": [1, 0, 2], "attachment": [0, 0, 0], "t_min": 1, "t_max": 100, "ea": 1e4},
///       {"anchor": [0, 1, 2], "attachment": [0, 0, 0], "t_min": 1, "t_max": 100, "ea": 1e4}]},
///   "obstacles": [{"sphere": {"center": [0.5, 0.5, 0.5], "radius": 0.1}}],
///   "planner": {"step": 0.05}
/// }"#).unwrap();
/// assert_eq!(scene.robot.cable_count(), 3);
/// assert_eq!(scene.obstacles[0].kind(), "sphere");
///
/// // A typo is reported with its path.
/// let err = Scene::from_json_str(r#"{"robot": {"nmae": "x"}}"#).unwrap_err();
/// assert!(err.to_string().starts_with("robot.nmae: unknown field `nmae`"), "{err}");
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Scene {
    /// Where the data comes from and every departure from the source.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<String>,
    /// The robot.
    pub robot: Robot,
    /// The load on the platform besides gravity. Default none.
    #[serde(default)]
    pub load: Load,
    /// The obstacles.
    #[serde(default)]
    pub obstacles: Vec<Obstacle>,
    /// The box the platform's reference point must stay in, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub workspace: Option<Aabb>,
    /// A point-to-point task.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub task: Option<Task>,
    /// Named poses for analysis.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub poses: Vec<NamedPose>,
}

/// Parses `text` as a `T` — a scene document or a section of one — naming the field at
/// fault by its JSON path: an unknown field, a missing one (the path names the field
/// itself, not its parent), a wrong type, malformed JSON.
///
/// # Errors
/// [`SceneError::Parse`].
///
/// # Example
/// ```
/// use cdpr_model::{Task, scene::parse_json};
/// let e = parse_json::<Task>(r#"{"start": [0, 0, 0]}"#).unwrap_err();
/// assert_eq!(e.path().as_deref(), Some("goal"));
/// let e = parse_json::<Task>(r#"{"start": [0, 0], "goal": [1, 1, 1]}"#).unwrap_err();
/// assert_eq!(e.path().as_deref(), Some("start"));
/// ```
pub fn parse_json<T: DeserializeOwned>(text: &str) -> Result<T, SceneError> {
    parse_with(text, PhantomData)
}

/// `seed` over `text` with serde's errors turned into [`SceneError::Parse`].
fn parse_with<'de, S: DeserializeSeed<'de>>(
    text: &'de str,
    seed: S,
) -> Result<S::Value, SceneError> {
    let de = &mut serde_json::Deserializer::from_str(text);
    let mut track = serde_path_to_error::Track::new();
    let result = seed
        .deserialize(serde_path_to_error::Deserializer::new(&mut *de, &mut track))
        .and_then(|v| de.end().map(|()| v));
    result.map_err(|inner| {
        let e = serde_path_to_error::Error::new(track.path(), inner);
        let mut path = e.path().to_string();
        if path == "." {
            path = "(the document)".into();
        }
        let message = e.inner().to_string();
        // serde reports a missing field at its parent; name the field itself.
        if let Some(field) = message
            .strip_prefix("missing field `")
            .and_then(|rest| rest.split('`').next())
        {
            path = if path == "(the document)" {
                field.to_owned()
            } else {
                format!("{path}.{field}")
            };
        }
        SceneError::Parse { path, message }
    })
}

/// Parses the top-level section `name` of a scene document as a `T` (`None` when the
/// document has no such section), skipping the others: how a layer reads its own section
/// without knowing the rest of the document. Errors name the field by its JSON path
/// (`planner.step`), as [`parse_json`]'s.
///
/// # Errors
/// [`SceneError::Parse`] for malformed JSON, a document that is not an object, or a bad
/// section.
///
/// # Example
/// ```
/// use cdpr_model::{Task, scene::parse_section};
/// let text = r#"{"robot": {"anything": 1}, "task": {"start": [0, 0, 0], "goal": [1, 0, 0]}}"#;
/// let task: Task = parse_section(text, "task").unwrap().unwrap();
/// assert_eq!(task.goal.x, 1.0);
/// assert!(parse_section::<Task>(text, "poses").unwrap().is_none());
/// let e = parse_section::<Task>(r#"{"task": {"start": [0, 0, 0]}}"#, "task").unwrap_err();
/// assert_eq!(e.path().as_deref(), Some("task.goal"));
/// ```
pub fn parse_section<T: DeserializeOwned>(text: &str, name: &str) -> Result<Option<T>, SceneError> {
    parse_with(
        text,
        Section {
            name,
            found: PhantomData,
        },
    )
}

/// Reads one top-level entry of a document and skips the rest.
struct Section<'a, T> {
    name: &'a str,
    found: PhantomData<T>,
}

impl<'de, T: Deserialize<'de>> DeserializeSeed<'de> for Section<'_, T> {
    type Value = Option<T>;
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Option<T>, D::Error> {
        d.deserialize_map(self)
    }
}

impl<'de, T: Deserialize<'de>> Visitor<'de> for Section<'_, T> {
    type Value = Option<T>;
    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("a scene document (a JSON object)")
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Option<T>, A::Error> {
        let mut found = None;
        while let Some(key) = map.next_key::<String>()? {
            if key == self.name {
                found = Some(map.next_value::<T>()?);
            } else {
                map.next_value::<IgnoredAny>()?;
            }
        }
        Ok(found)
    }
}

/// Reads the text of a scene file.
///
/// # Errors
/// [`SceneError::Io`] naming the file.
///
/// # Example
/// ```
/// let e = cdpr_model::scene::read_file("no/such/scene.json".as_ref()).unwrap_err();
/// assert_eq!(e.to_string(), "cannot read no/such/scene.json");
/// ```
pub fn read_file(file: &Path) -> Result<String, SceneError> {
    let io = |source| SceneError::Io {
        file: file.to_owned(),
        source,
    };
    let bytes = std::fs::read(file).map_err(io)?;
    String::from_utf8(bytes).map_err(|e| {
        let offset = e.utf8_error().valid_up_to();
        io(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!("not UTF-8: invalid byte at byte {offset} (0-based)"),
        ))
    })
}

impl Scene {
    /// Parses and validates the model's part of a scene document (other top-level
    /// sections are left to the crates that own them).
    ///
    /// # Errors
    /// [`SceneError::Parse`] with the JSON path for malformed JSON, unknown or missing
    /// fields and wrong types; [`SceneError::Invalid`] for values that fail
    /// [`Scene::validate`].
    pub fn from_json_str(text: &str) -> Result<Scene, SceneError> {
        let scene: Scene = parse_json(text)?;
        scene.validate()?;
        Ok(scene)
    }

    /// Reads, parses and validates the model's part of a scene file.
    ///
    /// # Errors
    /// [`SceneError::Io`] when the file cannot be read, otherwise as
    /// [`Scene::from_json_str`].
    pub fn from_file(file: &Path) -> Result<Scene, SceneError> {
        Self::from_json_str(&read_file(file)?)
    }

    /// The scene as pretty-printed JSON (parses back to an equal scene).
    pub fn to_json_string(&self) -> String {
        serde_json::to_string_pretty(self).expect("a scene always serialises")
    }

    /// Checks every value: the robot ([`Robot::validate`]), the obstacles, the workspace,
    /// the load, the task and named poses (finite, no zero-length cable there).
    ///
    /// # Errors
    /// The first problem found, naming its field or pose.
    pub fn validate(&self) -> Result<(), ModelError> {
        self.robot.validate()?;
        for (i, o) in self.obstacles.iter().enumerate() {
            o.validate(&format!("obstacles[{i}]"))?;
        }
        if let Some(ws) = &self.workspace {
            ws.validate("workspace")?;
        }
        check_range_vec("load.force", &self.load.force, limits::FORCE)?;
        check_range_vec("load.moment", &self.load.moment, limits::MOMENT)?;
        if let Some(task) = &self.task {
            check_range_vec("task.start", &task.start, limits::COORDINATE)?;
            check_range_vec("task.goal", &task.goal, limits::COORDINATE)?;
            check_range_vec("task.euler_deg", &task.euler_deg, limits::ANGLE_DEG)?;
            self.robot.kinematics(&task.start_pose())?;
            self.robot.kinematics(&task.goal_pose())?;
        }
        for (i, p) in self.poses.iter().enumerate() {
            check_range_vec(
                &format!("poses[{i}].position"),
                &p.position,
                limits::COORDINATE,
            )?;
            check_range_vec(
                &format!("poses[{i}].euler_deg"),
                &p.euler_deg,
                limits::ANGLE_DEG,
            )?;
            self.robot.kinematics(&p.pose())?;
        }
        Ok(())
    }

    /// The pose to analyse when the user names none: the first named pose, else the
    /// task's start.
    pub fn default_pose(&self) -> Option<Pose> {
        self.poses
            .first()
            .map(NamedPose::pose)
            .or_else(|| self.task.as_ref().map(Task::start_pose))
    }
}
