//! [`SceneFile`]: the whole scene document, read in one pass with JSON paths.

use cdpr_collide::{Clearances, Collider, ObstacleSet};
use cdpr_model::obstacle::Obstacle;
use cdpr_model::scene::{parse_json, read_file};
use cdpr_model::{Aabb, Load, ModelError, NamedPose, Robot, Scene, SceneError, Task};
use cdpr_plan::PlannerSettings;
use cdpr_reconfig::ReconfigSettings;
use cdpr_workspace::{ConditionInputs, ConditionName, MapKind, WorkspaceSettings, WrenchSet};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// A scene file: the robot and its world, and the settings of the layers that have a
/// section in it.
///
/// # Example
/// ```
/// use cdpr_scene::SceneFile;
/// let file = SceneFile::from_json_str(r#"{
///   "robot": {"name": "three cables", "motion": "translational3", "gravity": [0, 0, -9.81],
///     "platform": {"mass": 1, "com": [0, 0, 0]},
///     "cables": [
///       {"anchor": [0, 0, 2], "attachment": [0, 0, 0], "t_min": 1, "t_max": 100, "ea": 1e4},
///       {"anchor": [1, 0, 2], "attachment": [0, 0, 0], "t_min": 1, "t_max": 100, "ea": 1e4},
///       {"anchor": [0, 1, 2], "attachment": [0, 0, 0], "t_min": 1, "t_max": 100, "ea": 1e4}]},
///   "planner": {"band": [0.01, 0.03]},
///   "reconfig": {"d_min": 0.025}
/// }"#).unwrap();
/// assert_eq!(file.scene.robot.cable_count(), 3);
/// let c = file.clearances();
/// assert_eq!((c.platform, c.cable, c.cable_pair), (0.01, 0.025, 0.025));
///
/// // A section nobody owns is named, as is a typo inside a section.
/// let text = r#"{"plannr": {}, "robot": {"name": "x"}}"#;
/// let e = SceneFile::from_json_str(text).unwrap_err();
/// assert!(e.to_string().starts_with("plannr: unknown field `plannr`"), "{e}");
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(from = "Document", into = "Document")]
pub struct SceneFile {
    /// The scene format's version the file declares (`version`); absent means
    /// [`SCENE_FORMAT_VERSION`]. A file declaring another version is refused.
    pub version: Option<u32>,
    /// The robot and its world (`notes`, `robot`, `load`, `obstacles`, `workspace`,
    /// `task`, `poses`).
    pub scene: Scene,
    /// The planner's settings (`planner`), when the file has them.
    pub planner: Option<PlannerSettings>,
    /// The reconfiguration's settings (`reconfig`), when the file has them.
    pub reconfig: Option<ReconfigSettings>,
    /// The workspace analysis's settings (`workspace_analysis`), when the file has them.
    pub workspace_analysis: Option<WorkspaceSettings>,
}

/// The document as serde reads it: every top-level field listed, so that an unknown one
/// is rejected with its name and the error paths and line numbers are serde's own (a
/// flattened [`Scene`] would lose both). The model's fields carry [`Scene`]'s attributes.
/// Its JSON Schema is the scene file's ([`SceneFile::json_schema`]), so the comments on
/// its fields are the schema's descriptions.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
#[schemars(
    title = "cdpr scene file",
    description = "A cable-driven parallel robot and its world, with the settings of the analyses that read it (docs/scene-format.md)."
)]
struct Document {
    /// The JSON Schema the file follows, for editors (read and ignored; not written back).
    #[serde(rename = "$schema", default, skip_serializing)]
    _schema: Option<String>,
    /// The scene format's version; absent means the current one. Another version is refused.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(range(min = SCENE_FORMAT_VERSION, max = SCENE_FORMAT_VERSION))]
    version: Option<u32>,
    /// Where the data comes from and every departure from the source.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    notes: Vec<String>,
    /// The robot.
    robot: Robot,
    /// The load on the platform besides gravity (N, N·m, world frame). Default none.
    #[serde(default)]
    load: Load,
    /// The obstacles, each an object with one key naming its shape.
    #[serde(default)]
    obstacles: Vec<Obstacle>,
    /// The box the platform's reference point must stay in, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    workspace: Option<Aabb>,
    /// A point-to-point task.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    task: Option<Task>,
    /// Named poses for analysis.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    poses: Vec<NamedPose>,
    /// The planner's settings (`cdpr plan`, `cdpr run`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    planner: Option<PlannerSettings>,
    /// The reconfiguration's settings (`cdpr run`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    reconfig: Option<ReconfigSettings>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    workspace_analysis: Option<WorkspaceSettings>,
}

impl From<Document> for SceneFile {
    fn from(d: Document) -> Self {
        Self {
            version: d.version,
            scene: Scene {
                notes: d.notes,
                robot: d.robot,
                load: d.load,
                obstacles: d.obstacles,
                workspace: d.workspace,
                task: d.task,
                poses: d.poses,
            },
            planner: d.planner,
            reconfig: d.reconfig,
            workspace_analysis: d.workspace_analysis,
        }
    }
}

impl From<SceneFile> for Document {
    fn from(f: SceneFile) -> Self {
        let Scene {
            notes,
            robot,
            load,
            obstacles,
            workspace,
            task,
            poses,
        } = f.scene;
        Self {
            _schema: None,
            version: f.version,
            notes,
            robot,
            load,
            obstacles,
            workspace,
            task,
            poses,
            planner: f.planner,
            reconfig: f.reconfig,
            workspace_analysis: f.workspace_analysis,
        }
    }
}

/// The version of the scene format this crate reads and writes (the file's optional
/// top-level `version`).
///
/// # Example
/// ```
/// use cdpr_scene::{SceneFile, scene_file::SCENE_FORMAT_VERSION};
/// let robot = r#""robot": {"name": "x", "motion": "translational3", "platform": {"mass": 1},
///   "cables": [{"anchor": [0,0,1], "attachment": [0,0,0], "t_min": 1, "t_max": 9},
///              {"anchor": [1,0,1], "attachment": [0,0,0], "t_min": 1, "t_max": 9},
///              {"anchor": [1,1,1], "attachment": [0,0,0], "t_min": 1, "t_max": 9}]}"#;
/// let ok = SceneFile::from_json_str(&format!("{{\"version\": {SCENE_FORMAT_VERSION}, {robot}}}"));
/// assert_eq!(ok.unwrap().version, Some(1));
/// let e = SceneFile::from_json_str(&format!("{{\"version\": 2, {robot}}}")).unwrap_err();
/// assert!(e.to_string().contains("version"), "{e}");
/// ```
pub const SCENE_FORMAT_VERSION: u32 = 1;

impl SceneFile {
    /// The JSON Schema (draft 2020-12) of a scene file: what [`SceneFile::from_json_str`]
    /// parses — every field with its type, unknown fields refused
    /// (`additionalProperties: false`), numbers with the ranges of
    /// [`cdpr_model::limits`] as `minimum` and `maximum`. The checks that relate fields
    /// (`t_min < t_max`, one reach box per cable, no cable of zero length) are
    /// [`SceneFile::validate`]'s alone. `docs/scene.schema.json` is this, pretty-printed
    /// (`cargo xtask schema` writes it).
    ///
    /// # Example
    /// ```
    /// use cdpr_scene::SceneFile;
    /// let schema = SceneFile::json_schema();
    /// assert_eq!(schema["additionalProperties"], false);
    /// assert_eq!(schema["required"], serde_json::json!(["robot"]));
    /// let mass = &schema["$defs"]["Platform"]["properties"]["mass"];
    /// assert_eq!((mass["minimum"].as_f64(), mass["maximum"].as_f64()), (Some(1e-3), Some(1e6)));
    /// ```
    pub fn json_schema() -> serde_json::Value {
        // A type's description is its doc comment up to its example, which is Rust.
        let prose_only = |schema: &mut schemars::Schema| {
            if let Some(serde_json::Value::String(d)) = schema.get_mut("description")
                && let Some(end) = d.find("\n\n# Example")
            {
                d.truncate(end);
            }
        };
        schemars::generate::SchemaSettings::draft2020_12()
            .with_transform(schemars::transform::RecursiveTransform(prose_only))
            .into_generator()
            .into_root_schema_for::<SceneFile>()
            .to_value()
    }

    /// Parses and validates a scene document.
    ///
    /// # Errors
    /// [`SceneError::Parse`] with the JSON path for malformed JSON, unknown or missing
    /// fields and wrong types; [`SceneError::Invalid`] for values that fail
    /// [`SceneFile::validate`].
    pub fn from_json_str(text: &str) -> Result<SceneFile, SceneError> {
        let file: SceneFile = parse_json(text)?;
        file.validate()?;
        Ok(file)
    }

    /// Reads, parses and validates a scene file.
    ///
    /// # Errors
    /// [`SceneError::Io`] when the file cannot be read, otherwise as
    /// [`SceneFile::from_json_str`].
    pub fn from_file(file: &Path) -> Result<SceneFile, SceneError> {
        Self::from_json_str(&read_file(file)?)
    }

    /// The document as pretty-printed JSON, in the file's field order (parses back to an
    /// equal document).
    pub fn to_json_string(&self) -> String {
        serde_json::to_string_pretty(self).expect("a scene file always serialises")
    }

    /// Checks every value: the robot and its world ([`Scene::validate`]) and its obstacles
    /// as collision shapes ([`ObstacleSet::from_specs`]), then the
    /// planner's ([`PlannerSettings::validate`]), the reconfiguration's
    /// ([`ReconfigSettings::validate`]) and the workspace analysis's
    /// ([`WorkspaceSettings::validate`], for the robot's rows) settings.
    ///
    /// # Errors
    /// The first problem found, naming its field or pose.
    pub fn validate(&self) -> Result<(), ModelError> {
        if let Some(v) = self.version.filter(|&v| v != SCENE_FORMAT_VERSION) {
            return Err(ModelError::Invalid {
                path: "version".into(),
                reason: format!(
                    "this cdpr reads scene format version {SCENE_FORMAT_VERSION}, the file declares version {v}"
                ),
            });
        }
        self.scene.validate()?;
        // The obstacles as the collision layer builds them (a convex hull of coplanar or
        // duplicate points is refused there), so that a scene that validates is one every
        // subcommand can read.
        ObstacleSet::from_specs(&self.scene.obstacles).map_err(|e| {
            let path = e.path().unwrap_or("obstacles").to_owned();
            let message = e.to_string();
            let reason = message
                .strip_prefix(&format!("{path}: "))
                .unwrap_or(&message)
                .to_owned();
            ModelError::Invalid { path, reason }
        })?;
        if let Some(planner) = &self.planner {
            planner.validate()?;
        }
        if let Some(reconfig) = &self.reconfig {
            reconfig.validate()?;
        }
        if let Some(analysis) = &self.workspace_analysis {
            analysis.validate(self.scene.robot.dof())?;
        }
        Ok(())
    }

    /// The planner's settings, or the defaults when the file has none.
    pub fn planner_settings(&self) -> PlannerSettings {
        self.planner.clone().unwrap_or_default()
    }

    /// The reconfiguration's settings, or the defaults when the file has none.
    pub fn reconfig_settings(&self) -> ReconfigSettings {
        self.reconfig.clone().unwrap_or_default()
    }

    /// The workspace analysis's settings, or the defaults when the file has none.
    pub fn workspace_settings(&self) -> WorkspaceSettings {
        self.workspace_analysis.clone().unwrap_or_default()
    }

    /// The clearance thresholds, each from its one home in the file: `x_lower` from
    /// `planner.band[0]` ([`PlannerSettings::x_lower`]), `D_min` from `reconfig.d_min`,
    /// the cable–cable distance from `reconfig.cable_clearance`
    /// ([`ReconfigSettings::cable_pair_clearance`]); defaults where the file has no
    /// section.
    pub fn clearances(&self) -> Clearances {
        let reconfig = self.reconfig_settings();
        Clearances {
            platform: self.planner_settings().x_lower(),
            cable: reconfig.d_min,
            cable_pair: reconfig.cable_pair_clearance(),
        }
    }

    /// What the workspace conditions are built from: this file's robot, load, tension
    /// policy and clearances, with the caller's threshold (N/m), wrench set and collider
    /// (what `cdpr workspace` and the Python binding resolve from their own arguments).
    ///
    /// ```
    /// use cdpr_scene::SceneFile;
    /// let file = SceneFile::from_json_str(cdpr_model::examples::S1_STORY).unwrap();
    /// let inputs = file.condition_inputs(5.0, None, None);
    /// assert_eq!(inputs.clearances, file.clearances());
    /// assert_eq!((inputs.stiffness_threshold, inputs.robot), (5.0, &file.scene.robot));
    /// ```
    pub fn condition_inputs<'a>(
        &'a self,
        stiffness_threshold: f64,
        wrench_set: Option<&'a WrenchSet>,
        collider: Option<&'a Collider>,
    ) -> ConditionInputs<'a> {
        ConditionInputs {
            robot: &self.scene.robot,
            load: &self.scene.load,
            tension_policy: self.reconfig_settings().tension_policy,
            stiffness_threshold,
            wrench_set,
            collider,
            clearances: self.clearances(),
        }
    }

    /// Per analysis (the `cdpr` subcommand of the same name), what this scene lacks for
    /// it: `None` when it can run on the scene as it is with its default arguments
    /// (`stiffness` always needs tensions). `cdpr check` lists it; a scene that loads is
    /// one every analysis can read, and an analysis refuses a scene only for what is
    /// listed here.
    ///
    /// # Example
    /// ```
    /// use cdpr_scene::SceneFile;
    /// let file = SceneFile::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
    /// let lacks = file.lacks();
    /// assert_eq!(lacks[0], ("wrench", None));
    /// assert_eq!(lacks[4].0, "plan");
    /// assert!(lacks[4].1.as_deref().unwrap().contains("task"));
    /// assert_eq!(lacks[6], ("workspace", None));
    /// ```
    pub fn lacks(&self) -> Vec<(&'static str, Option<String>)> {
        let scene = &self.scene;
        let pose = scene
            .default_pose()
            .is_none()
            .then(|| "needs --pose (the scene has no `poses` and no `task`)".to_owned());
        let mut planning = Vec::new();
        if scene.task.is_none() {
            planning.push("needs a `task`");
        }
        if scene.workspace.is_none() {
            planning.push("needs a `workspace`");
        }
        // The stiffness (and the reconfiguration's objective Σt/‖K‖) needs every `ea`.
        let missing_ea = scene
            .robot
            .cables
            .iter()
            .position(|c| c.ea.is_none())
            .map(|i| {
                format!("needs `robot.cables[{i}].ea` (the stiffness needs every cable's EA)")
            });
        let mut running = planning.clone();
        // A walk needs two points: a task that goes nowhere has no segment to walk.
        if let Some(task) = &scene.task
            && task.start == task.goal
        {
            running.push("needs `task.start` != `task.goal`");
        }
        if let Some(ea) = &missing_ea {
            running.push(ea);
        }
        let joined = |v: Vec<&str>| (!v.is_empty()).then(|| v.join("; "));
        // `cdpr workspace` with its default flags: the `workspace_analysis` settings.
        let settings = self.workspace_settings();
        let asks = |c| settings.conditions.contains(&c);
        let mut mapping: Vec<String> = Vec::new();
        if scene.workspace.is_none() {
            mapping.push("needs --box (the scene has no `workspace` box)".into());
        }
        if asks(ConditionName::WrenchFeasible) && settings.wrench_set.is_none() {
            mapping.push("needs --wrench-box or --wrench-vertices (workspace_analysis.conditions has wrench-feasible, and there is no workspace_analysis.wrench_set)".into());
        }
        if asks(ConditionName::Stiffness)
            && let Some(ea) = &missing_ea
        {
            mapping.push(ea.clone());
        }
        if settings.map != MapKind::Position && settings.orientations.is_none() {
            mapping.push(format!(
                "needs --orientations (workspace_analysis.map is {}, and there is no workspace_analysis.orientations)",
                settings.map.name()
            ));
        }
        let stiffness = match (&pose, &missing_ea) {
            (Some(p), Some(ea)) => Some(format!("{p}; {ea}")),
            (p, ea) => p.clone().or(ea.clone()),
        };
        vec![
            ("wrench", pose.clone()),
            ("tension", pose.clone()),
            ("stiffness", stiffness),
            ("clearance", pose),
            ("plan", joined(planning)),
            ("run", joined(running)),
            (
                "workspace",
                (!mapping.is_empty()).then(|| mapping.join("; ")),
            ),
        ]
    }
}
