//! `cdpr check SCENE`: validate a scene file and summarise it.

use super::{Failure, Output, SceneArg, load_scene};
use serde_json::json;

/// Arguments of `cdpr check`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    scene: SceneArg,
}

/// Runs `cdpr check`.
pub fn run(args: &Args) -> Result<Output, Failure> {
    let file = load_scene(&args.scene.scene)?;
    let scene = &file.scene;
    let robot = &scene.robot;
    let kinds: Vec<&str> = scene.obstacles.iter().map(|o| o.kind()).collect();
    let mut json = json!({
        "status": "ok",
        "robot": robot.name,
        "motion": robot.motion.name(),
        "cables": robot.cable_count(),
        "dof": robot.dof(),
        "redundancy": robot.redundancy(),
        "obstacles": scene.obstacles.len(),
        "obstacle_kinds": kinds,
        "reconfigurable": robot.reach.is_some(),
        "has_task": scene.task.is_some(),
        "poses": scene.poses.iter().map(|p| p.name.clone()).collect::<Vec<_>>(),
    });
    let mut human = format!(
        "{}: ok\n  robot       {}\n  motion      {} ({} DOF)\n  cables      {} (redundancy {})\n  obstacles   {}{}\n  reach boxes {}\n  task        {}\n",
        args.scene.scene.display(),
        robot.name,
        robot.motion,
        robot.dof(),
        robot.cable_count(),
        robot.redundancy(),
        scene.obstacles.len(),
        if kinds.is_empty() {
            String::new()
        } else {
            format!(" ({})", kinds.join(", "))
        },
        if robot.reach.is_some() { "yes" } else { "no" },
        if scene.task.is_some() { "yes" } else { "no" },
    );
    let (report, section) = super::check_poses::pose_report(&file);
    json["pose_report"] = report;
    human.push_str(&section);
    Ok(Output { json, human })
}
