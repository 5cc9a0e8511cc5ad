//! `cdpr check`'s pose report: for every named pose and the task's start and goal,
//! whether tensions within the bounds balance the wrench there (static feasibility, with
//! the tension margin) and whether the platform and the cables keep the scene's
//! clearances (with the margins). A report only: `check`'s exit status says whether the
//! file is valid, not whether its poses are good.

use cdpr_collide::{Clearances, Collider};
use cdpr_model::Pose;
use cdpr_scene::SceneFile;
use cdpr_tension::{Method, Policy, TensionProblem};
use serde_json::{Map, Value, json};

/// One pose's verdicts, as JSON and as a human line.
fn report_pose(
    file: &SceneFile,
    collider: Option<&Collider>,
    limits: &Clearances,
    name: &str,
    pose: &Pose,
) -> (Value, String) {
    let scene = &file.scene;
    let robot = &scene.robot;
    let mut o = Map::new();
    o.insert("name".into(), json!(name));
    o.insert("pose".into(), json!(pose.to_array()));
    let mut line = format!("  {name} {pose}:");
    // Static feasibility: the tensions nearest the middle of the bounds, and the least
    // distance of any of them to its bound (N; negative when none exist).
    let tensions = TensionProblem::at_pose(robot, pose, &scene.load)
        .and_then(|p| p.distribute(Method::Qp, Some(Policy::NearestMid)));
    match tensions {
        Ok(d) => {
            o.insert("feasible".into(), json!(d.feasible));
            if let Some(t) = &d.tensions {
                let (t_min, t_max) = (d.problem.t_min(), d.problem.t_max());
                let margin = (0..t.len())
                    .map(|i| (t[i] - t_min[i]).min(t_max[i] - t[i]))
                    .fold(f64::INFINITY, f64::min);
                o.insert("tension_margin".into(), json!(margin));
                line.push_str(&format!(" feasible (tension margin {margin:.4} N)"));
            } else {
                line.push_str(" infeasible (no tensions within the bounds)");
            }
        }
        Err(e) => {
            o.insert("feasible".into(), json!(false));
            o.insert("tension_error".into(), json!(e.to_string()));
            line.push_str(&format!(" infeasible ({e})"));
        }
    }
    if let Some(c) = collider {
        let platform = c.platform(pose).ok().flatten().map(|n| n.distance());
        let cable = c.cables(robot, pose).ok().map(|v| {
            v.iter()
                .flatten()
                .map(|n| n.distance())
                .fold(f64::INFINITY, f64::min)
        });
        if let Some(p) = platform {
            o.insert("platform_margin".into(), json!(p - limits.platform));
            line.push_str(&format!(
                ", platform {p:+.4} m (margin {:+.4} m to x_lower)",
                p - limits.platform
            ));
        }
        if let Some(cd) = cable.filter(|d| d.is_finite()) {
            o.insert("cable_margin".into(), json!(cd - limits.cable));
            line.push_str(&format!(
                ", cables {cd:+.4} m (margin {:+.4} m to D_min)",
                cd - limits.cable
            ));
        }
        let clear = platform.is_none_or(|p| p >= limits.platform)
            && cable.is_none_or(|d| !d.is_finite() || d >= limits.cable);
        o.insert("clear".into(), json!(clear));
        line.push_str(if clear { ", clear" } else { ", NOT clear" });
    }
    line.push('\n');
    (Value::Object(o), line)
}

/// The report over the scene's named poses and its task's start and goal: the JSON
/// array (`check`'s `"pose_report"`) and the human section.
pub fn pose_report(file: &SceneFile) -> (Value, String) {
    let scene = &file.scene;
    let mut poses: Vec<(String, Pose)> = scene
        .poses
        .iter()
        .map(|p| (format!("`{}`", p.name), p.pose()))
        .collect();
    if let Some(task) = &scene.task {
        poses.push(("task start".into(), task.start_pose()));
        poses.push(("task goal".into(), task.goal_pose()));
    }
    let collider = (!scene.obstacles.is_empty())
        .then(|| Collider::from_scene(scene).ok())
        .flatten();
    let limits = file.clearances();
    let mut human = String::new();
    if !poses.is_empty() {
        human.push_str("poses (a report; the exit status is the file's validity):\n");
    }
    let entries: Vec<Value> = poses
        .iter()
        .map(|(name, pose)| {
            let (v, line) = report_pose(file, collider.as_ref(), &limits, name, pose);
            human.push_str(&line);
            v
        })
        .collect();
    (json!(entries), human)
}
