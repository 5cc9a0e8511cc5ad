//! The scene file: one JSON document with a robot and, optionally, its load, obstacles,
//! workspace, task, named poses, and the planner's and reconfiguration's settings
//! (SPEC §7; every field is described in `docs/scene-format.md`).
//!
//! Parsing rejects unknown fields by name and reports a missing or wrong field with its
//! JSON path (`robot.cables[3].anchor`); [`Scene::validate`] then checks the values.
//! The sections above the model (obstacles, planner, reconfig) are plain data here: the
//! crates that use them interpret them.

use crate::check::{check_finite, check_finite_vec, check_positive};
use crate::error::ModelError;
use crate::obstacle::Obstacle;
use crate::pose::Pose;
use crate::robot::{Aabb, Robot};
use crate::stiffness::StiffnessMeasure;
use crate::task::{NamedPose, Task};
use crate::wrench::Load;
use serde::{Deserialize, Serialize};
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
                | ModelError::Invalid { path, .. } => Some(path.clone()),
                ModelError::TooFewCables { .. } => Some("robot.cables".into()),
                ModelError::ZeroLengthCable { cable, .. } => Some(format!("robot.cables[{cable}]")),
                _ => None,
            },
        }
    }
}

/// The path planner to run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PlannerAlgorithm {
    /// RRT\* guided by an artificial potential field inside a safe-distance band (\[P1\]).
    #[default]
    RrtStarApf,
    /// Plain RRT\* with uniform sampling: the baseline.
    RrtStar,
}

/// How the planner's raw path is shortened before it is used (SPEC §4, `cdpr plan`'s
/// `path`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ShortcutMethod {
    /// \[P1\]'s greedy shortcut: from each waypoint to the farthest later one in view.
    /// The default.
    #[default]
    Greedy,
    /// Beyond \[P1\]: the path pulled taut around the obstacles, to the shortest path in
    /// its homotopy class at the band's lower edge (`cdpr_plan::taut`).
    Taut,
}

/// The planner's settings (SPEC §4). Every field has a default (the values of SPEC §7's
/// example); distances in metres.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PlannerConfig {
    /// Which planner.
    pub algorithm: PlannerAlgorithm,
    /// RNG seed.
    pub seed: u64,
    /// Step length `v_step`, m.
    pub step: f64,
    /// Goal threshold `r_g`, m.
    pub goal_radius: f64,
    /// Radius `r_s` of the sampling ball around the goal, m.
    pub sample_radius: f64,
    /// Safe band `[x_lower, x_upper]` of platform–obstacle distance, m.
    pub band: [f64; 2],
    /// APF attraction gain η.
    pub eta: f64,
    /// APF repulsion gain k.
    pub k: f64,
    /// Largest RRT\* neighbourhood radius, m.
    pub neighbour_radius: f64,
    /// Iteration budget.
    pub max_iterations: u64,
    /// RRT\*-APF only: the share of iterations (0…1) that are plain RRT\* iterations (the
    /// goal with probability `goal_bias`, else a uniform sample in the workspace; an
    /// extension of at most `range` toward it) instead of sampling in the goal ball and
    /// following the potential field. Default 0: the algorithm as
    /// printed in \[P1\] (`cdpr-plan` shows it is not complete on blocked scenes).
    pub uniform_share: f64,
    /// RRT\* baseline only: the probability (0…1) of sampling the goal itself. Default
    /// 0.05 (OMPL's).
    pub goal_bias: f64,
    /// RRT\* baseline only: the longest edge, m; also the largest neighbourhood radius.
    /// Default none: 0.2 × the workspace's diagonal (OMPL's `range`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub range: Option<f64>,
    /// Keep improving the path until `max_iterations` instead of stopping at the first
    /// solution (\[P1\] stops). Default false.
    pub anytime: bool,
    /// How the raw path is shortened: `greedy` (\[P1\], the default) or `taut`.
    pub shortcut: ShortcutMethod,
}

impl Default for PlannerConfig {
    fn default() -> Self {
        Self {
            algorithm: PlannerAlgorithm::RrtStarApf,
            seed: 1,
            step: 0.015,
            goal_radius: 0.02,
            sample_radius: 1.0,
            band: [0.01, 0.02],
            eta: 1.0,
            k: 1.0,
            neighbour_radius: 0.05,
            max_iterations: 20_000,
            uniform_share: 0.0,
            goal_bias: 0.05,
            range: None,
            anytime: false,
            shortcut: ShortcutMethod::Greedy,
        }
    }
}

impl PlannerConfig {
    /// Checks that lengths and gains are positive, the band is `0 ≤ x_lower < x_upper` and
    /// the shares `uniform_share`, `goal_bias` lie in `[0, 1]`.
    pub fn validate(&self) -> Result<(), ModelError> {
        check_positive("planner.step", self.step)?;
        check_positive("planner.goal_radius", self.goal_radius)?;
        check_positive("planner.sample_radius", self.sample_radius)?;
        check_positive("planner.neighbour_radius", self.neighbour_radius)?;
        check_finite("planner.eta", self.eta)?;
        check_finite("planner.k", self.k)?;
        check_finite("planner.band[0]", self.band[0])?;
        check_finite("planner.band[1]", self.band[1])?;
        if self.eta < 0.0 || self.k < 0.0 {
            return Err(ModelError::Invalid {
                path: if self.eta < 0.0 {
                    "planner.eta"
                } else {
                    "planner.k"
                }
                .into(),
                reason: "APF gains must be >= 0".into(),
            });
        }
        if !(0.0 <= self.band[0] && self.band[0] < self.band[1]) {
            return Err(ModelError::Invalid {
                path: "planner.band".into(),
                reason: format!(
                    "need 0 <= x_lower < x_upper, got [{}, {}]",
                    self.band[0], self.band[1]
                ),
            });
        }
        for (path, v) in [
            ("planner.uniform_share", self.uniform_share),
            ("planner.goal_bias", self.goal_bias),
        ] {
            check_finite(path, v)?;
            if !(0.0..=1.0).contains(&v) {
                return Err(ModelError::Invalid {
                    path: path.into(),
                    reason: format!("must be in [0, 1], got {v}"),
                });
            }
        }
        if let Some(range) = self.range {
            check_positive("planner.range", range)?;
        }
        if self.max_iterations == 0 {
            return Err(ModelError::Invalid {
                path: "planner.max_iterations".into(),
                reason: "must be >= 1".into(),
            });
        }
        Ok(())
    }
}

/// How a tension distribution is chosen among the feasible ones (SPEC §2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TensionPolicy {
    /// The centroid of the tension polygon (redundancy 2).
    Centroid,
    /// The feasible distribution of least 2-norm. The default.
    #[default]
    MinNorm,
    /// The feasible distribution of least sum (an LP).
    MinSum,
    /// The midpoint of the feasible interval (redundancy 1).
    IntervalMidpoint,
}

/// The reconfiguration's settings (SPEC §5). Every field has a default.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ReconfigConfig {
    /// Least cable–obstacle distance `D_min`, m (\[P1\] gives none; default 0.02 m).
    pub d_min: f64,
    /// PSO swarm size.
    pub particles: usize,
    /// PSO iterations.
    pub iterations: usize,
    /// RNG seed.
    pub seed: u64,
    /// How tensions are chosen when the objective is evaluated.
    pub tension_policy: TensionPolicy,
    /// Which norm of `K` the objective `Σt / ‖K‖` divides by.
    pub stiffness_measure: StiffnessMeasure,
    /// Longest segment of the discretised path, m.
    pub segment_length: f64,
    /// Least cable–cable distance, m; `None` (the default) means `d_min`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cable_clearance: Option<f64>,
    /// Beyond \[P1\]: plan only through platform positions where every cable can be kept
    /// `d_min` (plus `cable_slack`) from the obstacles by some anchor in its reach box.
    /// Default `false` (\[P1\] plans the platform alone).
    pub cable_aware_planning: bool,
    /// Extra clearance the cable-aware planner asks of each cable beyond `d_min`, m
    /// (default 0.005), leaving room for the swept triangles and the tension constraints.
    pub cable_slack: f64,
}

impl Default for ReconfigConfig {
    fn default() -> Self {
        Self {
            d_min: 0.02,
            particles: 40,
            iterations: 100,
            seed: 1,
            tension_policy: TensionPolicy::MinNorm,
            stiffness_measure: StiffnessMeasure::Frobenius,
            segment_length: 0.05,
            cable_clearance: None,
            cable_aware_planning: false,
            cable_slack: 0.005,
        }
    }
}

impl ReconfigConfig {
    /// Checks `d_min ≥ 0`, at least one particle and iteration, a positive segment length.
    pub fn validate(&self) -> Result<(), ModelError> {
        check_finite("reconfig.d_min", self.d_min)?;
        if self.d_min < 0.0 {
            return Err(ModelError::Invalid {
                path: "reconfig.d_min".into(),
                reason: format!("must be >= 0, got {}", self.d_min),
            });
        }
        for (path, v) in [
            ("reconfig.particles", self.particles),
            ("reconfig.iterations", self.iterations),
        ] {
            if v == 0 {
                return Err(ModelError::Invalid {
                    path: path.into(),
                    reason: "must be >= 1".into(),
                });
            }
        }
        if let Some(c) = self.cable_clearance {
            check_finite("reconfig.cable_clearance", c)?;
            if c < 0.0 {
                return Err(ModelError::Invalid {
                    path: "reconfig.cable_clearance".into(),
                    reason: format!("must be >= 0, got {c}"),
                });
            }
        }
        check_finite("reconfig.cable_slack", self.cable_slack)?;
        if self.cable_slack < 0.0 {
            return Err(ModelError::Invalid {
                path: "reconfig.cable_slack".into(),
                reason: format!("must be >= 0, got {}", self.cable_slack),
            });
        }
        check_positive("reconfig.segment_length", self.segment_length)
    }
}

/// A whole scene file.
///
/// # Example
/// ```
/// use cdpr_model::Scene;
/// let scene = Scene::from_json_str(include_str!("../../../fixtures/s1_paper.json")).unwrap();
/// assert_eq!(scene.robot.cable_count(), 4);
/// assert_eq!(scene.obstacles.len(), 1);
///
/// // A typo is reported with its path.
/// let err = Scene::from_json_str(r#"{"robot": {"nmae": "x"}}"#).unwrap_err();
/// assert!(err.to_string().starts_with("robot.nmae: unknown field `nmae`"), "{err}");
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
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
    /// The planner's settings.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub planner: Option<PlannerConfig>,
    /// The reconfiguration's settings.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reconfig: Option<ReconfigConfig>,
}

impl Scene {
    /// Parses and validates a scene from JSON text.
    ///
    /// # Errors
    /// [`SceneError::Parse`] with the JSON path for malformed JSON, unknown or missing
    /// fields and wrong types; [`SceneError::Invalid`] for values that fail
    /// [`Scene::validate`].
    pub fn from_json_str(text: &str) -> Result<Scene, SceneError> {
        let de = &mut serde_json::Deserializer::from_str(text);
        let scene: Scene = serde_path_to_error::deserialize(de).map_err(|e| {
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
        })?;
        scene.validate()?;
        Ok(scene)
    }

    /// Reads, parses and validates a scene file.
    ///
    /// # Errors
    /// [`SceneError::Io`] when the file cannot be read, otherwise as
    /// [`Scene::from_json_str`].
    pub fn from_file(file: &Path) -> Result<Scene, SceneError> {
        let text = std::fs::read_to_string(file).map_err(|source| SceneError::Io {
            file: file.to_owned(),
            source,
        })?;
        Self::from_json_str(&text)
    }

    /// The scene as pretty-printed JSON (parses back to an equal scene).
    pub fn to_json_string(&self) -> String {
        serde_json::to_string_pretty(self).expect("a scene always serialises")
    }

    /// Checks every value: the robot ([`Robot::validate`]), the obstacles, the workspace,
    /// the task and named poses (finite, no zero-length cable there), the planner's and
    /// the reconfiguration's settings.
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
        check_finite_vec("load.force", &self.load.force)?;
        check_finite_vec("load.moment", &self.load.moment)?;
        if let Some(task) = &self.task {
            check_finite_vec("task.start", &task.start)?;
            check_finite_vec("task.goal", &task.goal)?;
            check_finite_vec("task.euler_deg", &task.euler_deg)?;
            self.robot.kinematics(&task.start_pose())?;
            self.robot.kinematics(&task.goal_pose())?;
        }
        for (i, p) in self.poses.iter().enumerate() {
            check_finite_vec(&format!("poses[{i}].position"), &p.position)?;
            check_finite_vec(&format!("poses[{i}].euler_deg"), &p.euler_deg)?;
            self.robot.kinematics(&p.pose())?;
        }
        if let Some(planner) = &self.planner {
            planner.validate()?;
        }
        if let Some(reconfig) = &self.reconfig {
            reconfig.validate()?;
        }
        Ok(())
    }

    /// The planner's settings, or the defaults when the file has none.
    pub fn planner_config(&self) -> PlannerConfig {
        self.planner.clone().unwrap_or_default()
    }

    /// The reconfiguration's settings, or the defaults when the file has none.
    pub fn reconfig_config(&self) -> ReconfigConfig {
        self.reconfig.clone().unwrap_or_default()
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
