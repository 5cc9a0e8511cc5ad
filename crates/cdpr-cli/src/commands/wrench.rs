//! `cdpr wrench SCENE --pose P`: the wrench matrix, cable lengths and unit vectors.

use super::{Failure, Output, PoseArg, SceneArg, format_matrix, load_scene, pose_json, rows};
use anyhow::Context;
use cdpr_model::Load;
use serde_json::json;

/// Arguments of `cdpr wrench`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    scene: SceneArg,
    #[command(flatten)]
    pose: PoseArg,
}

/// Runs `cdpr wrench`.
pub fn run(args: &Args) -> Result<Output, Failure> {
    let file = load_scene(&args.scene.scene)?;
    let scene = &file.scene;
    let pose = args.pose.resolve(scene)?;
    let robot = &scene.robot;
    let kin = robot.kinematics(&pose).with_context(|| args.pose.blame())?;
    let j = kin.wrench_matrix(robot.motion).to_dmatrix();
    let w = robot.external_wrench(&pose, &scene.load);
    let gravity_only = robot.external_wrench(&pose, &Load::default());
    let lengths: Vec<f64> = kin.lengths.iter().copied().collect();
    let units: Vec<[f64; 3]> = kin
        .unit_vectors
        .column_iter()
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    let attachments: Vec<[f64; 3]> = kin
        .attachments
        .column_iter()
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    let json = json!({
        "status": "ok",
        "pose": pose_json(&pose),
        "motion": robot.motion.name(),
        "j": rows(&j),
        "lengths": lengths,
        "unit_vectors": units,
        "attachments_world": attachments,
        "wrench": w.as_slice(),
        "gravity_wrench": gravity_only.as_slice(),
    });
    let mut human = format!(
        "wrench matrix J ({} x {}, {}) at pose {pose}:\n{}cable lengths (m):",
        j.nrows(),
        j.ncols(),
        robot.motion,
        format_matrix(&j)
    );
    for l in &lengths {
        human.push_str(&format!(" {l:.6}"));
    }
    human.push_str("\nexternal wrench w (gravity and load):");
    for v in w.iter() {
        human.push_str(&format!(" {v:.4}"));
    }
    human.push('\n');
    Ok(Output { json, human })
}
