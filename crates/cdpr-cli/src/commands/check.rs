//! `cdpr check SCENE`: validate a scene file and summarise it. The validation is the one
//! every subcommand runs when it loads the scene, so a scene `check` accepts is one every
//! subcommand can read; what a subcommand needs beyond that (a task, a workspace box, a
//! pose, every cable's `ea`, the wrench set or orientations `workspace_analysis` asks
//! `cdpr workspace` for) is listed per subcommand under `subcommands`.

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
    let needs = file.lacks();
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
        "subcommands": needs
            .iter()
            .map(|(name, need)| (name.to_string(), json!(need.as_deref().unwrap_or("ok"))))
            .collect::<serde_json::Map<_, _>>(),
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
    let supported: Vec<&str> = needs
        .iter()
        .filter(|(_, need)| need.is_none())
        .map(|(name, _)| *name)
        .collect();
    human.push_str(&format!("  supports    {}\n", supported.join(", ")));
    for (name, need) in &needs {
        if let Some(need) = need {
            human.push_str(&format!("  {name:<11} {need}\n"));
        }
    }
    let (report, section) = super::check_poses::pose_report(&file);
    json["pose_report"] = report;
    human.push_str(&section);
    Ok(Output { json, human })
}
