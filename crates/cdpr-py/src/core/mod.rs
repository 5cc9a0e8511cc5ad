//! Every call the bindings make into the cdpr library crates, as plain Rust functions on
//! Rust types — the PyO3 layer above names no other cdpr item. When a library API moves,
//! this module (with `statics`: tensions and feasibility, `tasks`: clearances,
//! planning, the pipeline, and `workspace`: the workspace maps) is the one to re-point.
//!
//! Conventions (those of the CLI, so that the same input gives the same numbers and the
//! same messages): poses `[x, y, z, roll, pitch, yaw]` in m and rad (or `[x, y, z]`),
//! forces in N, moments in N·m, distances in m. Bad input is a [`BadInput`] with the
//! CLI's message and the JSON path or argument at fault; a well-posed question without
//! an answer (the CLI's exit status 1) is a [`NoSolution`].

mod statics;
mod tasks;
mod workspace;

use nalgebra::{DMatrix, DVector, Vector3};
use rayon::prelude::*;
use serde_json::{Value, json};
use std::path::Path;

pub use cdpr_model::{Load, Pose, Robot};
pub use cdpr_scene::SceneFile;
pub use statics::{static_feasibility, tension, tensions};
pub use tasks::{clearances, plan, run};
pub use workspace::{ConditionMap, WorkspaceMap, WorkspaceQuery, workspace};

/// Input the library rejects (the CLI's exit status 2).
#[derive(Debug, Clone, PartialEq)]
pub struct BadInput {
    /// The message, as the CLI prints it after `error: `.
    pub message: String,
    /// The JSON path (`robot.cables[3].anchor`) or argument (`poses[7]`) at fault.
    pub path: Option<String>,
}

impl BadInput {
    fn at(path: &str, message: impl std::fmt::Display) -> Self {
        Self {
            message: format!("{path}: {message}"),
            path: Some(path.to_owned()),
        }
    }

    fn scene(e: cdpr_model::SceneError, prefix: Option<&Path>) -> Self {
        let message = match (&e, prefix) {
            // Its message names the file already; the CLI adds the OS's reason.
            (cdpr_model::SceneError::Io { source, .. }, _) => format!("{e}: {source}"),
            (_, Some(file)) => format!("{}: {e}", file.display()),
            (_, None) => e.to_string(),
        };
        Self {
            message,
            path: e.path(),
        }
    }
}

/// A well-posed question without an answer (the CLI's exit status 1).
#[derive(Debug, Clone, PartialEq)]
pub struct NoSolution {
    /// Why, as the CLI prints it after `no solution: `.
    pub message: String,
    /// What the CLI prints with `--json`.
    pub result: Value,
}

/// Why a call did not succeed.
#[derive(Debug, Clone, PartialEq)]
pub enum Failure {
    /// Bad input.
    BadInput(BadInput),
    /// No solution.
    NoSolution(NoSolution),
}

impl From<BadInput> for Failure {
    fn from(e: BadInput) -> Self {
        Self::BadInput(e)
    }
}

/// `SceneFile::from_file` with the CLI's messages (`FILE: PATH: message`).
pub fn load_scene(file: &Path) -> Result<SceneFile, BadInput> {
    SceneFile::from_file(file).map_err(|e| BadInput::scene(e, Some(file)))
}

/// `SceneFile::from_json_str`; the message starts with the JSON path.
pub fn scene_from_json(text: &str) -> Result<SceneFile, BadInput> {
    SceneFile::from_json_str(text).map_err(|e| BadInput::scene(e, None))
}

/// The scene file's JSON, settings included (parses back to an equal scene file).
pub fn scene_to_json(file: &SceneFile) -> String {
    file.to_json_string()
}

/// `cdpr.Scene(robot="…", cables=4, motion=translational3, obstacles=1)`.
pub fn scene_repr(file: &SceneFile) -> String {
    let scene = &file.scene;
    let r = &scene.robot;
    let (name, m, motion) = (&r.name, r.cable_count(), r.motion.name());
    let k = scene.obstacles.len();
    format!("cdpr.Scene(robot={name:?}, cables={m}, motion={motion}, obstacles={k})")
}

/// A robot from the JSON of a scene file's `robot` section (paths as in a scene file).
pub fn robot_from_json(text: &str) -> Result<Robot, BadInput> {
    let v: Value = serde_json::from_str(text).map_err(|e| BadInput::at("robot", e))?;
    Ok(scene_from_json(&json!({ "robot": v }).to_string())?
        .scene
        .robot)
}

/// The robot as the JSON of a scene file's `robot` section.
pub fn robot_to_json(robot: &Robot) -> String {
    serde_json::to_string_pretty(robot).unwrap_or_default()
}

/// A validated copy of `file` (settings included) with another robot.
pub fn scene_with_robot(file: &SceneFile, robot: &Robot) -> Result<SceneFile, BadInput> {
    let mut s = file.clone();
    s.scene.robot = robot.clone();
    s.validate().map_err(|e| BadInput::scene(e.into(), None))?;
    Ok(s)
}

/// A scene holding only `robot`, under gravity and the load `force` (N), `moment` (N·m).
pub fn scene_of_robot(
    robot: &Robot,
    force: [f64; 3],
    moment: [f64; 3],
) -> Result<SceneFile, BadInput> {
    let text = json!({ "robot": robot, "load": { "force": force, "moment": moment } });
    scene_from_json(&text.to_string())
}

/// A robot as plain arrays, in and out of [`robot_from_parts`].
#[derive(Debug, Clone, PartialEq)]
pub struct RobotParts {
    /// A name.
    pub name: String,
    /// `spatial6`, `translational3` or `planar3`.
    pub motion: String,
    /// Anchor points `a_i` in the world frame, m.
    pub anchors: Vec<[f64; 3]>,
    /// Attachment points `b_i` in the platform frame, m.
    pub attachments: Vec<[f64; 3]>,
    /// Tension bounds, N.
    pub t_min: Vec<f64>,
    /// Tension bounds, N.
    pub t_max: Vec<f64>,
    /// Axial stiffness `E·A` of each cable, N; NaN where the scene gives none (only the
    /// stiffness needs it).
    pub ea: Vec<f64>,
    /// Platform mass, kg.
    pub mass: f64,
    /// Centre of mass in the platform frame, m.
    pub com: [f64; 3],
    /// The platform box's side lengths, m.
    pub box_size: Option<[f64; 3]>,
    /// The platform box's centre in the platform frame, m.
    pub box_center: [f64; 3],
    /// Gravity, m/s².
    pub gravity: [f64; 3],
}

/// Builds and validates a robot (through the scene file's own parser, so the messages
/// and paths are the file's: `robot.cables[2].t_min: …`; non-finite numbers are named by
/// argument first: `anchors[1][2]: must be finite`).
///
/// # Errors
/// Mismatched lengths, non-finite numbers, and whatever the scene file's validation
/// rejects.
///
/// # Example
/// ```
/// use cdpr_py::core;
/// let scene = core::scene_from_json(cdpr_model::examples::S1_PAPER).unwrap();
/// let mut parts = core::robot_parts(&scene.scene.robot);
/// let mut robot = scene.scene.robot.clone();
/// robot.reach = None; // the parts hold no reach boxes
/// assert_eq!(core::robot_from_parts(&parts).unwrap(), robot);
/// parts.t_min[2] = -1.0;
/// let e = core::robot_from_parts(&parts).unwrap_err();
/// assert_eq!(e.path.as_deref(), Some("robot.cables[2].t_min"));
/// ```
pub fn robot_from_parts(p: &RobotParts) -> Result<Robot, BadInput> {
    let m = p.anchors.len();
    let lists: [(&str, &[f64]); 3] = [("t_min", &p.t_min), ("t_max", &p.t_max), ("ea", &p.ea)];
    for (what, n) in lists
        .iter()
        .map(|(w, l)| (*w, l.len()))
        .chain([("attachments", p.attachments.len())])
    {
        if n != m {
            return Err(BadInput::at(
                what,
                format!("expected {m} entries (one per anchor), got {n}"),
            ));
        }
    }
    let points = [("anchors", &p.anchors), ("attachments", &p.attachments)];
    let mut numbers: Vec<(String, f64)> = vec![("mass".into(), p.mass)];
    for (what, list) in points {
        numbers.extend(
            list.iter()
                .enumerate()
                .flat_map(|(i, a)| (0..3).map(move |k| (format!("{what}[{i}][{k}]"), a[k]))),
        );
    }
    for (what, list) in lists {
        numbers.extend(
            list.iter()
                .enumerate()
                .map(|(i, v)| (format!("{what}[{i}]"), *v)),
        );
    }
    let vectors = [
        ("com", Some(p.com)),
        ("gravity", Some(p.gravity)),
        ("box", p.box_size),
        ("box_center", Some(p.box_center)),
    ];
    for (what, v) in vectors {
        numbers.extend(
            v.iter()
                .flat_map(|v| (0..3).map(move |k| (format!("{what}[{k}]"), v[k]))),
        );
    }
    if let Some((what, v)) = numbers.iter().find(|(_, v)| !v.is_finite()) {
        return Err(BadInput::at(what, format!("must be finite, got {v}")));
    }
    let cables: Vec<Value> = (0..m)
        .map(|i| {
            let mut c = json!({ "anchor": p.anchors[i], "attachment": p.attachments[i],
                    "t_min": p.t_min[i], "t_max": p.t_max[i] });
            if !p.ea[i].is_nan() {
                c["ea"] = json!(p.ea[i]);
            }
            c
        })
        .collect();
    let mut platform = json!({ "mass": p.mass, "com": p.com });
    if let Some(b) = p.box_size {
        platform["box"] = json!(b);
    }
    if p.box_center != [0.0; 3] {
        platform["box_center"] = json!(p.box_center);
    }
    let robot = json!({ "name": p.name, "motion": p.motion, "gravity": p.gravity,
                        "platform": platform, "cables": cables });
    let file = scene_from_json(&json!({ "robot": robot }).to_string())?;
    Ok(file.scene.robot)
}

/// The platform's inertia tensor about its centre of mass, rows, kg·m²
/// ([`cdpr_model::Platform::inertia_about_com`]: the scene's, or the solid box's default).
///
/// # Example
/// ```
/// use cdpr_py::core;
/// let scene = core::scene_from_json(cdpr_model::examples::S1_PAPER).unwrap();
/// // S1: a 1 kg box 0.2 × 0.2 × 0.1 m about its centre.
/// let i = core::platform_inertia(&scene.scene.robot);
/// assert!((i[2][2] - (0.04 + 0.04) / 12.0).abs() < 1e-15);
/// ```
pub fn platform_inertia(r: &Robot) -> [[f64; 3]; 3] {
    let i = r.platform.inertia_about_com();
    [0, 1, 2].map(|k| [i[(k, 0)], i[(k, 1)], i[(k, 2)]])
}

/// The robot's arrays.
pub fn robot_parts(r: &Robot) -> RobotParts {
    let v = |x: &Vector3<f64>| [x[0], x[1], x[2]];
    RobotParts {
        name: r.name.clone(),
        motion: r.motion.name().to_owned(),
        anchors: r.anchors().iter().map(v).collect(),
        attachments: r.cables.iter().map(|c| v(&c.attachment)).collect(),
        t_min: r.cables.iter().map(|c| c.t_min).collect(),
        t_max: r.cables.iter().map(|c| c.t_max).collect(),
        ea: r.cables.iter().map(|c| c.ea.unwrap_or(f64::NAN)).collect(),
        mass: r.platform.mass,
        com: v(&r.platform.com),
        box_size: r.platform.box_size.as_ref().map(v),
        box_center: v(&r.platform.box_center),
        gravity: v(&r.gravity),
    }
}

/// A copy of `robot` with the anchors moved (one per cable, m).
pub fn robot_with_anchors(robot: &Robot, anchors: &[[f64; 3]]) -> Result<Robot, BadInput> {
    let a: Vec<Vector3<f64>> = anchors.iter().map(|a| Vector3::from(*a)).collect();
    let r = robot
        .with_anchors(&a)
        .map_err(|e| BadInput::at("anchors", e))?;
    r.validate().map_err(|e| BadInput::scene(e.into(), None))?;
    Ok(r)
}

/// The robot's number of cables `m`.
pub fn cable_count(robot: &Robot) -> usize {
    robot.cable_count()
}

/// The robot's motion pattern's degrees of freedom `n`.
pub fn robot_dof(robot: &Robot) -> usize {
    robot.dof()
}

/// A pose from 3 (`x, y, z`) or 6 numbers (m, rad); `what` names it in errors. The
/// ranges are the CLI's `--pose`'s (and the scene file's): coordinates within
/// [`COORDINATE`](cdpr_model::limits::COORDINATE), angles within ten turns either way.
///
/// # Errors
/// Another count, or a NaN, infinite or out-of-range entry, named by `what`.
///
/// # Example
/// ```
/// use cdpr_py::core;
/// assert_eq!(core::pose(&[1.0, 2.0, 3.0], "pose").unwrap().to_array(), [1.0, 2.0, 3.0, 0.0, 0.0, 0.0]);
/// let e = core::pose(&[1.0, f64::NAN, 3.0], "poses[4]").unwrap_err();
/// assert_eq!((e.message.as_str(), e.path.as_deref()), ("poses[4]: entry 1 is not finite", Some("poses[4]")));
/// // 1e200 m would overflow the cable lengths to infinity.
/// let e = core::pose(&[1e200, 0.0, 0.0], "pose").unwrap_err();
/// assert_eq!(e.message, "pose: entry 0: must be in [-10000, 10000] m, got 1e200");
/// ```
pub fn pose(values: &[f64], what: &str) -> Result<Pose, BadInput> {
    use cdpr_model::limits::{ANGLE_DEG, COORDINATE, Limit, check_range};
    if let Some(i) = values.iter().position(|v| !v.is_finite()) {
        return Err(BadInput::at(what, format!("entry {i} is not finite")));
    }
    let radians = Limit {
        min: ANGLE_DEG.min.to_radians(),
        max: ANGLE_DEG.max.to_radians(),
        unit: "rad",
    };
    for (i, &v) in values.iter().enumerate() {
        let limit = if i < 3 { COORDINATE } else { radians };
        if let Err(e) = check_range(&format!("entry {i}"), v, limit) {
            return Err(BadInput::at(what, e));
        }
    }
    match *values {
        [x, y, z] => Ok(Pose::from_position(Vector3::new(x, y, z))),
        [x, y, z, a, b, c] => Ok(Pose::from_array([x, y, z, a, b, c])),
        _ => Err(BadInput::at(
            what,
            format!(
                "expected 3 or 6 numbers (x, y, z[, roll, pitch, yaw]), got {}",
                values.len()
            ),
        )),
    }
}

/// The scene's default pose (its first named pose, else its task's start).
pub fn default_pose(file: &SceneFile) -> Option<Pose> {
    file.scene.default_pose()
}

/// `J` (`n × m`) at `pose`.
pub fn wrench_matrix(robot: &Robot, pose: &Pose) -> Result<DMatrix<f64>, BadInput> {
    Ok(robot
        .wrench_matrix(pose)
        .map_err(|e| BadInput::at("pose", e))?
        .to_dmatrix())
}

/// The cable lengths at `pose`, m.
pub fn lengths(robot: &Robot, pose: &Pose) -> Result<Vec<f64>, BadInput> {
    let kin = robot
        .kinematics(pose)
        .map_err(|e| BadInput::at("pose", e))?;
    Ok(kin.lengths.iter().copied().collect())
}

/// The external wrench `w` at `pose` (gravity and the load; `J·t + w = 0`), N and N·m.
pub fn external_wrench(robot: &Robot, pose: &Pose, force: [f64; 3], moment: [f64; 3]) -> Vec<f64> {
    let load = Load {
        force: force.into(),
        moment: moment.into(),
    };
    robot.external_wrench(pose, &load).as_slice().to_vec()
}

/// The scene's external wrench at `pose` (gravity and its load).
pub fn scene_wrench(file: &SceneFile, pose: &Pose) -> Vec<f64> {
    let scene = &file.scene;
    scene
        .robot
        .external_wrench(pose, &scene.load)
        .as_slice()
        .to_vec()
}

/// `K₁`, `K₂`, `K` and `K` in Euler coordinates, with the scalar measures.
#[derive(Debug, Clone, PartialEq)]
pub struct StiffnessReport {
    /// `K₁` (N/m, N, N·m/rad blocks), twist coordinates.
    pub k1: DMatrix<f64>,
    /// `K₂`.
    pub k2: DMatrix<f64>,
    /// `K = K₁ + K₂`.
    pub k: DMatrix<f64>,
    /// `K` in Euler-angle coordinates.
    pub k_euler: DMatrix<f64>,
    /// `‖K‖_F`, spectral norm, least eigenvalue of the symmetric part.
    pub measures: [f64; 3],
}

/// The stiffness at `pose` under the tensions `t` (N, one per cable, ≥ 0); `k = EA/l₀`
/// with the unstretched length when `unstretched`.
pub fn stiffness(
    robot: &Robot,
    pose: &Pose,
    t: &[f64],
    unstretched: bool,
) -> Result<StiffnessReport, BadInput> {
    use cdpr_model::{CableLength, StiffnessMeasure as M};
    let m = robot.cable_count();
    if t.len() != m {
        let msg = format!("expected {m} values (one per cable), got {}", t.len());
        return Err(BadInput::at("tensions", msg));
    }
    if let Some(i) = t.iter().position(|v| !v.is_finite() || *v < 0.0) {
        let msg = format!("entry {i} must be finite and >= 0 (cables can only pull)");
        return Err(BadInput::at("tensions", msg));
    }
    let length = if unstretched {
        CableLength::Unstretched
    } else {
        CableLength::Current
    };
    let k = robot
        .stiffness_with(pose, &DVector::from_column_slice(t), length)
        .map_err(|e| BadInput::at("pose", e))?;
    // A measure that does not converge is an error, never a NaN.
    let mut measures = [0.0; 3];
    for (m, x) in measures
        .iter_mut()
        .zip([M::Frobenius, M::Spectral, M::MinEigenvalue])
    {
        *m = k.try_measure(x).map_err(|e| BadInput::at("pose", e))?;
    }
    Ok(StiffnessReport {
        k: k.total(),
        k_euler: k.to_euler().total(),
        measures,
        k1: k.k1,
        k2: k.k2,
    })
}

pub(crate) fn parse_name<T: Copy>(
    text: &str,
    all: &[T],
    name: fn(T) -> &'static str,
    what: &str,
) -> Result<T, BadInput> {
    let wanted = text.replace('_', "-");
    all.iter()
        .copied()
        .find(|&v| name(v) == wanted)
        .ok_or_else(|| {
            let names: Vec<_> = all.iter().map(|&v| name(v)).collect();
            BadInput::at(
                what,
                format!("unknown `{text}`; expected one of {}", names.join(", ")),
            )
        })
}

/// Evaluates `f` at every pose on rayon's pool, in order; the lowest-indexed bad pose's
/// error names it (`poses[7]: …`).
pub(crate) fn per_pose<T: Send>(
    poses: &[Pose],
    f: impl Fn(&Pose) -> Result<T, String> + Sync,
) -> Result<Vec<T>, BadInput> {
    let out: Vec<Result<T, String>> = poses.par_iter().map(&f).collect();
    out.into_iter()
        .enumerate()
        .map(|(i, r)| r.map_err(|e| BadInput::at(&format!("poses[{i}]"), e)))
        .collect()
}
