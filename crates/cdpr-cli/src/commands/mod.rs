//! One module per subcommand, plus what they share: loading the scene, parsing poses and
//! number lists, and the outcome type.

pub mod batch;
pub mod check;
pub mod clearance;
pub mod fingerprint;
pub mod import;
pub mod plan;
pub mod run;
pub mod stiffness;
pub mod tension;
pub mod view;
pub mod workspace;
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
        value_name = "X,Y,Z[,ROLL,PITCH,YAW]"
    )]
    pub pose: Option<String>,
    /// Read the pose's angles in degrees.
    #[arg(long)]
    pub deg: bool,
}

impl PoseArg {
    /// The pose given, or the scene's default pose.
    pub fn resolve(&self, scene: &Scene) -> anyhow::Result<Pose> {
        match &self.pose {
            Some(text) => parse_pose(text, self.deg),
            None => scene.default_pose().ok_or_else(|| {
                anyhow!("--pose: not given, and the scene names no pose (no `poses`, no `task`)")
            }),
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

/// A matrix as aligned text rows.
pub fn format_matrix(m: &DMatrix<f64>) -> String {
    let mut s = String::new();
    for r in m.row_iter() {
        s.push_str("  ");
        for v in r.iter() {
            s.push_str(&format!("{v:>12.5}"));
        }
        s.push('\n');
    }
    s
}

/// The pose as JSON `[x, y, z, roll, pitch, yaw]` (m, rad).
pub fn pose_json(pose: &Pose) -> serde_json::Value {
    serde_json::json!(pose.to_array())
}
