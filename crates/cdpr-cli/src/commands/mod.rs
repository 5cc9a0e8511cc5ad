//! One module per subcommand, plus what they share: loading the scene, parsing poses and
//! number lists, and the outcome type.

pub mod batch;
pub mod check;
pub mod check_poses;
pub mod clearance;
pub mod fingerprint;
pub mod forward;
pub mod import;
pub mod plan;
pub mod progress;
pub mod run;
pub mod stiffness;
pub mod tension;
pub mod time_limit;
pub mod unused;
pub mod view;
pub mod workspace;
pub mod workspace_output;
pub mod workspace_reconfigurable;
pub mod workspace_svg;
pub mod wrench;

use anyhow::{anyhow, bail};
use cdpr_model::{Pose, Scene, SceneError};
use cdpr_scene::SceneFile;
use nalgebra::{DMatrix, Vector3};
use std::path::{Path, PathBuf};

/// What a successful subcommand prints.
#[derive(Debug)]
pub struct Output {
    /// The `--json` object.
    pub json: serde_json::Value,
    /// The human summary (ends with a newline).
    pub human: String,
}

/// Why a subcommand did not succeed.
#[derive(Debug)]
pub enum Failure {
    /// Exit 1: the input is fine but the task has no solution.
    NoSolution {
        /// Why, for stderr.
        reason: String,
        /// The `--json` object, with a `status` naming the failure.
        json: serde_json::Value,
    },
    /// Exit 2: bad input.
    BadInput(anyhow::Error),
}

impl From<anyhow::Error> for Failure {
    fn from(e: anyhow::Error) -> Self {
        Failure::BadInput(e)
    }
}

/// The scene file argument, common to every subcommand.
#[derive(Debug, clap::Args)]
pub struct SceneArg {
    /// The scene file (JSON; see docs/scene-format.md).
    pub scene: PathBuf,
}

/// The pose argument.
#[derive(Debug, clap::Args)]
pub struct PoseArg {
    /// The pose `x,y,z,roll,pitch,yaw` (metres; radians unless --deg) or `x,y,z` (zero
    /// orientation). Default: the scene's first named pose, else its task's start.
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "X,Y,Z[,ROLL,PITCH,YAW]",
        conflicts_with = "pose_name"
    )]
    pub pose: Option<String>,
    /// Use the scene's named pose NAME (`poses[k].name`) instead of --pose.
    #[arg(long, value_name = "NAME")]
    pub pose_name: Option<String>,
    /// Read the pose's angles in degrees.
    #[arg(long)]
    pub deg: bool,
}

impl PoseArg {
    /// What an error at the pose is blamed on: `--pose` when it was given, else the
    /// scene's default pose.
    pub fn blame(&self) -> &'static str {
        if self.pose.is_some() {
            "--pose"
        } else {
            "the scene's default pose (its first `poses` entry, else `task.start`)"
        }
    }

    /// The pose given, or the scene's default pose.
    pub fn resolve(&self, scene: &Scene) -> anyhow::Result<Pose> {
        self.resolve_described(scene).map(|(pose, _)| pose)
    }

    /// The pose given and where it came from, for the human output: `--pose`, the named
    /// pose `NAME`, or the task's start.
    pub fn resolve_described(&self, scene: &Scene) -> anyhow::Result<(Pose, String)> {
        if let Some(text) = &self.pose {
            return Ok((parse_pose(text, self.deg)?, "--pose".into()));
        }
        if let Some(name) = &self.pose_name {
            return match scene.poses.iter().find(|p| &p.name == name) {
                Some(p) => Ok((p.pose(), format!("the named pose `{name}`"))),
                None => {
                    let names: Vec<&str> = scene.poses.iter().map(|p| p.name.as_str()).collect();
                    bail!(
                        "--pose-name: the scene has no pose named `{name}` (its poses: {})",
                        if names.is_empty() {
                            "none".into()
                        } else {
                            names.join(", ")
                        }
                    )
                }
            };
        }
        if let Some(p) = scene.poses.first() {
            return Ok((p.pose(), format!("the named pose `{}` (poses[0])", p.name)));
        }
        match &scene.task {
            Some(task) => Ok((task.start_pose(), "the task's start".into())),
            None => Err(anyhow!(
                "--pose: not given, and the scene names no pose (no `poses`, no `task`)"
            )),
        }
    }
}

/// Reads and validates a scene file; errors name the file and the JSON path.
pub fn load_scene(file: &Path) -> anyhow::Result<SceneFile> {
    SceneFile::from_file(file).map_err(|e| match e {
        // Its message names the file already.
        SceneError::Io { .. } => anyhow::Error::new(e),
        e => anyhow::Error::new(e).context(format!("{}", file.display())),
    })
}

/// Parses a comma-separated list of finite numbers given to `--{arg}`.
pub fn parse_numbers(text: &str, arg: &str) -> anyhow::Result<Vec<f64>> {
    text.split(',')
        .enumerate()
        .map(|(i, s)| {
            let v: f64 = s
                .trim()
                .parse()
                .map_err(|_| anyhow!("--{arg}: entry {} `{}` is not a number", i + 1, s.trim()))?;
            if !v.is_finite() {
                bail!("--{arg}: entry {} is not finite", i + 1);
            }
            Ok(v)
        })
        .collect()
}

/// Parses `x,y,z[,roll,pitch,yaw]`; angles in degrees when `deg`.
pub fn parse_pose(text: &str, deg: bool) -> anyhow::Result<Pose> {
    let v = parse_numbers(text, "pose")?;
    for (i, x) in v.iter().enumerate() {
        let limit = if i < 3 {
            cdpr_model::limits::COORDINATE
        } else if deg {
            cdpr_model::limits::ANGLE_DEG
        } else {
            cdpr_model::limits::Limit {
                min: cdpr_model::limits::ANGLE_DEG.min.to_radians(),
                max: cdpr_model::limits::ANGLE_DEG.max.to_radians(),
                unit: "rad",
            }
        };
        cdpr_model::limits::check_range(&format!("--pose: entry {}", i + 1), *x, limit)?;
    }
    let angle = |a: f64| if deg { a.to_radians() } else { a };
    match v.len() {
        3 => Ok(Pose::from_position(Vector3::new(v[0], v[1], v[2]))),
        6 => Ok(Pose::from_array([
            v[0],
            v[1],
            v[2],
            angle(v[3]),
            angle(v[4]),
            angle(v[5]),
        ])),
        n => bail!("--pose: expected 3 or 6 numbers (x,y,z[,roll,pitch,yaw]), got {n}"),
    }
}

/// A matrix as JSON rows.
pub fn rows(m: &DMatrix<f64>) -> serde_json::Value {
    let rows: Vec<Vec<f64>> = m.row_iter().map(|r| r.iter().copied().collect()).collect();
    serde_json::json!(rows)
}

/// A matrix as aligned text rows: fixed point with 5 decimals while every entry is below
/// 1e5 in magnitude, scientific notation (`1.23457e6`) otherwise; every column is as wide
/// as its widest entry and columns are separated by at least two spaces, so no two
/// numbers run together.
pub fn format_matrix(m: &DMatrix<f64>) -> String {
    let scientific = m.iter().any(|v| v.abs() >= 1e5);
    let cell = |v: f64| {
        if scientific {
            format!("{v:.5e}")
        } else {
            format!("{v:.5}")
        }
    };
    let width = m.iter().map(|&v| cell(v).len()).max().unwrap_or(0).max(10);
    let mut s = String::new();
    for r in m.row_iter() {
        for v in r.iter() {
            s.push_str(&format!("  {:>width$}", cell(*v)));
        }
        s.push('\n');
    }
    s
}

/// The pose as JSON `[x, y, z, roll, pitch, yaw]` (m, rad).
pub fn pose_json(pose: &Pose) -> serde_json::Value {
    serde_json::json!(pose.to_array())
}

/// Removes the top-level `keys` of `value` whose value is `null`: they are optional
/// values that do not apply here (documented "absent when …"). Any other `null` is a
/// non-finite number and is refused by the writer.
pub fn absent_if_null(mut value: serde_json::Value, keys: &[&str]) -> serde_json::Value {
    if let Some(o) = value.as_object_mut() {
        for key in keys {
            if o.get(*key).is_some_and(serde_json::Value::is_null) {
                o.remove(*key);
            }
        }
    }
    value
}

/// A distance as JSON: the number, or `"unbounded"` when it is `+∞` (no obstacle).
pub fn distance_json(d: f64) -> serde_json::Value {
    if d == f64::INFINITY {
        serde_json::json!("unbounded")
    } else {
        serde_json::json!(d)
    }
}
