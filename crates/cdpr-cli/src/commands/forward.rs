//! `cdpr forward SCENE --lengths l1,…,lm [--from-pose P | --pose-name NAME]`: forward
//! kinematics, the pose at which the cables have the given lengths, by damped
//! Gauss–Newton from a start pose (`cdpr_model::forward`).

use super::{Failure, Output, PoseArg, SceneArg, load_scene, parse_numbers, pose_json};
use anyhow::anyhow;
use cdpr_model::forward::{ForwardOptions, forward_kinematics};
use serde_json::json;

/// Arguments of `cdpr forward`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    scene: SceneArg,
    /// The cable lengths in metres, one per cable: `l1,…,lm`.
    #[arg(long, allow_hyphen_values = true, value_name = "L1,...,LM")]
    lengths: String,
    /// The start pose `x,y,z[,roll,pitch,yaw]` (default: the scene's first named pose,
    /// else its task's start).
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "X,Y,Z[,ROLL,PITCH,YAW]",
        conflicts_with = "pose_name"
    )]
    from_pose: Option<String>,
    /// Start from the scene's named pose NAME.
    #[arg(long, value_name = "NAME")]
    pose_name: Option<String>,
    /// Read the start pose's angles in degrees.
    #[arg(long)]
    deg: bool,
    /// The residual ‖l(x) − l‖ accepted as converged, metres.
    #[arg(long, default_value_t = 1e-9, allow_hyphen_values = true)]
    tolerance: f64,
}

/// Runs `cdpr forward`.
pub fn run(args: &Args) -> Result<Output, Failure> {
    let file = load_scene(&args.scene.scene)?;
    let scene = &file.scene;
    let start = PoseArg {
        pose: args.from_pose.clone(),
        pose_name: args.pose_name.clone(),
        deg: args.deg,
    };
    let (from, source) = start
        .resolve_described(scene)
        .map_err(|e| anyhow!("--from-pose: {e}"))?;
    let lengths = parse_numbers(&args.lengths, "lengths")?;
    if !(args.tolerance.is_finite() && args.tolerance > 0.0) {
        return Err(Failure::BadInput(anyhow!(
            "--tolerance: must be a finite number > 0, got {}",
            args.tolerance
        )));
    }
    let options = ForwardOptions {
        tolerance: args.tolerance,
        ..ForwardOptions::default()
    };
    let s = forward_kinematics(&scene.robot, &lengths, &from, &options)
        .map_err(|e| anyhow!("--lengths: {e}"))?;
    let json = json!({
        "status": if s.converged { "ok" } else { "not_converged" },
        "pose": pose_json(&s.pose),
        "from_pose": pose_json(&from),
        "converged": s.converged,
        "residual": s.residual,
        "iterations": s.iterations,
        "lengths": lengths,
    });
    if !s.converged {
        return Err(Failure::NoSolution {
            reason: format!(
                "forward kinematics from {source} did not meet the lengths: residual {:.3e} m after {} iterations (best pose {})",
                s.residual, s.iterations, s.pose
            ),
            json,
        });
    }
    let human = format!(
        "forward kinematics from {source} {from}:\n  pose {} (residual {:.3e} m, {} iterations, converged)\n",
        s.pose, s.residual, s.iterations
    );
    Ok(Output { json, human })
}
