//! `cdpr import caspr BODIES.xml CABLES.xml [--cable-set ID] [--trajectories FILE
//! --trajectory ID [--as-task]] [--ea N] [--platform-box SX,SY,SZ] [-o SCENE.json]`:
//! a CASPR model as a scene file. Warnings (defaults filled in, elements not read) go to
//! stderr; an unsupported or malformed model exits 2 naming the file and line.

use super::{Failure, Output, parse_numbers};
use anyhow::{Context, anyhow};
use cdpr_import::caspr::{ImportOptions, import_files};
use nalgebra::Vector3;
use serde_json::json;
use std::path::PathBuf;

/// Arguments of `cdpr import`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    format: Format,
}

/// The model formats `cdpr import` reads.
#[derive(Debug, clap::Subcommand)]
enum Format {
    /// CASPR's XML model files (single-link: SPATIAL_EULER_XYZ, T_XYZ, PLANAR_XY/YZ/XZ).
    Caspr(CasprArgs),
}

/// Arguments of `cdpr import caspr`.
#[derive(Debug, clap::Args)]
struct CasprArgs {
    /// The bodies file (`*_bodies.xml`).
    bodies: PathBuf,
    /// The cables file (`*_cables.xml`).
    cables: PathBuf,
    /// The cable set's id (default: the file's default_cable_set).
    #[arg(long, value_name = "ID")]
    cable_set: Option<String>,
    /// The trajectories file (`*_trajectories.xml`).
    #[arg(long, value_name = "FILE", requires = "trajectory")]
    trajectories: Option<PathBuf>,
    /// The trajectory whose points become named poses.
    #[arg(long, value_name = "ID", requires = "trajectories")]
    trajectory: Option<String>,
    /// Also make the trajectory the scene's task (first point to last point).
    #[arg(long, requires = "trajectory")]
    as_task: bool,
    /// The cables' axial stiffness EA, N (default 1e5, with a warning).
    #[arg(long, value_name = "N")]
    ea: Option<f64>,
    /// The platform box's full sides, m (default: the smallest box centred on the
    /// platform frame's origin holding every attachment, with a warning).
    #[arg(long, value_name = "SX,SY,SZ")]
    platform_box: Option<String>,
    /// Write the scene here (default: print it on stdout).
    #[arg(short, long, value_name = "SCENE.json")]
    output: Option<PathBuf>,
}

/// Runs `cdpr import`.
pub fn run(args: &Args) -> Result<Output, Failure> {
    match &args.format {
        Format::Caspr(a) => caspr(a),
    }
}

fn caspr(args: &CasprArgs) -> Result<Output, Failure> {
    let platform_box = match &args.platform_box {
        Some(text) => match parse_numbers(text, "platform-box")?.as_slice() {
            [x, y, z] => Some(Vector3::new(*x, *y, *z)),
            v => {
                return Err(anyhow!(
                    "--platform-box: expected 3 numbers (sx,sy,sz), got {}",
                    v.len()
                )
                .into());
            }
        },
        None => None,
    };
    let options = ImportOptions {
        cable_set: args.cable_set.as_deref(),
        trajectories_xml: None,
        trajectory: args.trajectory.as_deref(),
        trajectory_as_task: args.as_task,
        ea: args.ea,
        platform_box,
    };
    let imported = import_files(
        &args.bodies,
        &args.cables,
        args.trajectories.as_deref(),
        &options,
    )
    .map_err(anyhow::Error::new)?;
    for warning in &imported.warnings {
        eprintln!("warning: {warning}");
    }
    let scene = &imported.scene;
    let text = scene.to_json_string();
    if let Some(out) = &args.output {
        if out.is_dir() {
            return Err(anyhow!("{}: is a folder, not a scene file", out.display()).into());
        }
        std::fs::write(out, format!("{text}\n"))
            .with_context(|| format!("cannot write {}", out.display()))?;
    }
    let robot = &scene.robot;
    let mut json = json!({
        "status": "ok",
        "robot": robot.name,
        "joint": imported.joint.name(),
        "motion": robot.motion.name(),
        "cable_set": imported.cable_set,
        "cables": robot.cable_count(),
        "poses": scene.poses.iter().map(|p| p.name.clone()).collect::<Vec<_>>(),
        "has_task": scene.task.is_some(),
        "warnings": imported.warnings.iter().map(ToString::to_string).collect::<Vec<_>>(),
        "scene": serde_json::to_value(scene).map_err(anyhow::Error::new)?,
    });
    // Absent when the scene went to stdout (no `null` in any output).
    if let Some(out) = &args.output {
        json["output"] = json!(out.display().to_string());
    }
    let human = match &args.output {
        Some(out) => format!(
            "{}: {} ({} from {}, {} cables), {} named pose(s){}\n",
            out.display(),
            robot.name,
            robot.motion,
            imported.joint.name(),
            robot.cable_count(),
            scene.poses.len(),
            if scene.task.is_some() { ", a task" } else { "" },
        ),
        None => format!("{text}\n"),
    };
    Ok(Output { json, human })
}
