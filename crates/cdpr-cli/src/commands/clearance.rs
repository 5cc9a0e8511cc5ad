//! `cdpr clearance SCENE --pose P [--to P2]`: signed distances of the platform and of every
//! cable to the nearest obstacle — at a pose, or swept along the motion to `--to`.

use super::{Failure, Output, PoseArg, SceneArg, load_scene, parse_pose, pose_json};
use anyhow::Context;
use cdpr_collide::{Collider, Nearest, cable};
use serde_json::{Value, json};

/// Arguments of `cdpr clearance`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    scene: SceneArg,
    #[command(flatten)]
    pose: PoseArg,
    /// Measure the motion from --pose to this pose instead: the platform's swept body and
    /// each cable's swept triangle (same format as --pose, --deg applies).
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "X,Y,Z[,ROLL,PITCH,YAW]"
    )]
    to: Option<String>,
}

/// The distance to the nearest obstacle, `"unbounded"` without one.
fn distance(n: &Option<Nearest>) -> Value {
    n.map_or(json!("unbounded"), |n| json!(n.distance()))
}

/// The nearest obstacle's index, `"none"` without one.
fn obstacle(n: &Option<Nearest>) -> Value {
    n.map_or(json!("none"), |n| json!(n.obstacle))
}

fn text(n: &Option<Nearest>) -> String {
    n.map_or("no obstacle".into(), |n| {
        format!("{:+.6} m (obstacles[{}])", n.distance(), n.obstacle)
    })
}

/// Runs `cdpr clearance`.
pub fn run(args: &Args) -> Result<Output, Failure> {
    let file = load_scene(&args.scene.scene)?;
    let scene = &file.scene;
    let (from, source) = args.pose.resolve_described(scene)?;
    let to = args
        .to
        .as_deref()
        .map(|t| parse_pose(t, args.pose.deg).context("--to"))
        .transpose()?;
    let robot = &scene.robot;
    robot.kinematics(&from).with_context(|| args.pose.blame())?;
    if let Some(to) = &to {
        robot.kinematics(to).context("--to")?;
    }
    let collider =
        Collider::from_scene(scene).with_context(|| args.scene.scene.display().to_string())?;
    let (platform, cables, margin) = match &to {
        None => (
            collider
                .platform(&from)
                .with_context(|| args.pose.blame())?,
            collider
                .cables(robot, &from)
                .with_context(|| args.pose.blame())?,
            0.0,
        ),
        Some(to) => {
            let swept = collider
                .platform
                .swept(&from, to, &collider.options)
                .context("--to")?;
            (
                collider.obstacles.nearest_swept(&swept),
                collider.cables_motion(robot, &from, to).context("--to")?,
                swept.margin(),
            )
        }
    };
    let pairs = cable::cable_pairs(robot, &from).with_context(|| args.pose.blame())?;
    let least_pair = pairs
        .iter()
        .min_by(|a, b| a.segments.distance.total_cmp(&b.segments.distance));
    let interference = collider
        .cable_platform_interference(robot, &from)
        .with_context(|| args.pose.blame())?;
    let json = json!({
        "status": "ok",
        "pose": pose_json(&from),
        "to": to.as_ref().map(pose_json),
        "swept": to.is_some(),
        "platform": distance(&platform),
        "platform_obstacle": obstacle(&platform),
        "platform_normal": platform.map(|n| n.separation.normal.as_slice().to_vec()),
        "sweep_margin": margin,
        "cables": cables.iter().map(distance).collect::<Vec<_>>(),
        "cable_obstacles": cables.iter().map(obstacle).collect::<Vec<_>>(),
        "cable_cable": least_pair.map(|p| json!({
            "cables": [p.i, p.j],
            "distance": p.segments.distance,
        })),
        "cable_platform_interference": interference,
        "obstacles": collider.obstacles.len(),
    });
    let json = super::absent_if_null(json, &["to", "platform_normal", "cable_cable"]);
    let what = if to.is_some() {
        format!("swept from {source} {from} to --to")
    } else {
        format!("at {source} {from}")
    };
    let mut human = format!(
        "clearance {what} ({} obstacles; negative = overlapping):\n  platform: {}\n",
        collider.obstacles.len(),
        text(&platform)
    );
    for (i, c) in cables.iter().enumerate() {
        human.push_str(&format!("  cable {}: {}\n", i + 1, text(c)));
    }
    if let Some(p) = least_pair {
        human.push_str(&format!(
            "  closest cables: {} and {}, {:.6} m apart\n",
            p.i + 1,
            p.j + 1,
            p.segments.distance
        ));
    }
    for (i, l) in interference.iter().enumerate() {
        if *l > 0.0 {
            human.push_str(&format!(
                "  cable {} runs {l:.6} m through the platform\n",
                i + 1
            ));
        }
    }
    if margin > 0.0 {
        human.push_str(&format!(
            "  (rotating motion: distances are lower bounds, margin {margin:.2e} m)\n"
        ));
    }
    Ok(Output { json, human })
}
