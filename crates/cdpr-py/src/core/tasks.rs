//! Clearances at many poses, planning (`cdpr plan`) and the whole pipeline (`cdpr run`).

use super::{BadInput, Failure, NoSolution, Pose, SceneFile, parse_name, per_pose};
use cdpr_collide::Collider;
use cdpr_plan::{
    PlannerAlgorithm, PlannerSettings, PlannerStatus, ShortcutMethod, plan_scene, to_arrays,
};
use cdpr_reconfig::walk::HORIZON;
use cdpr_reconfig::{Mode, ReconfigError, RunError, run_scene};
use serde_json::{Value, json};

/// Signed distances at every pose, m (negative = overlapping; `∞` without obstacles):
/// the platform's, and with `cables` each cable's (`m` per pose) instead.
///
/// # Errors
/// A bad obstacle, a pose where a cable has zero length or a coordinate beyond 1e9 m.
///
/// # Example
/// ```
/// use cdpr_py::core;
/// let scene = core::scene_from_json(cdpr_model::examples::S1_PAPER).unwrap();
/// // The 0.1 m box 0.2 m below the cylinder's bottom (z = 0.75): its top 0.2 m away.
/// let d = core::clearances(&scene, &[core::pose(&[1.0, 0.75, 1.0], "p").unwrap()], false).unwrap();
/// assert!((d[0][0] - 0.2).abs() < 1e-12);
/// ```
pub fn clearances(
    file: &SceneFile,
    poses: &[Pose],
    cables: bool,
) -> Result<Vec<Vec<f64>>, BadInput> {
    let scene = &file.scene;
    let collider = Collider::from_scene(scene).map_err(|e| BadInput::at("scene", e))?;
    let d = |n: Option<cdpr_collide::Nearest>| n.map_or(f64::INFINITY, |n| n.distance());
    per_pose(poses, |p| {
        scene.robot.kinematics(p).map_err(|e| e.to_string())?;
        if cables {
            let c = collider
                .cables(&scene.robot, p)
                .map_err(|e| e.to_string())?;
            Ok(c.into_iter().map(d).collect())
        } else {
            Ok(vec![d(collider.platform(p).map_err(|e| e.to_string())?)])
        }
    })
}

/// The scene's planner settings with the planner (one of [`PlannerAlgorithm::ALL`] by its
/// [`PlannerAlgorithm::cli_name`]: `rrt-star-apf`, `rrt-star`, `rrt-connect`) and the seed
/// overridden where given.
fn planner_settings(
    file: &SceneFile,
    name: Option<&str>,
    seed: Option<u64>,
) -> Result<PlannerSettings, BadInput> {
    let mut settings = file.planner_settings();
    if let Some(n) = name {
        settings.algorithm = parse_name(
            n,
            &PlannerAlgorithm::ALL,
            PlannerAlgorithm::cli_name,
            "planner",
        )?;
    }
    if let Some(s) = seed {
        settings.seed = s;
    }
    Ok(settings)
}

/// What `cdpr plan --json` prints (its `elapsed_ms` is this run's).
///
/// # Errors
/// [`Failure::NoSolution`] with the CLI's reason when the planner does not reach the goal.
pub fn plan(
    file: &SceneFile,
    seed: Option<u64>,
    planner_name: Option<&str>,
    shortcut: Option<&str>,
) -> Result<Value, Failure> {
    use ShortcutMethod::{Greedy, Taut};
    let mut settings = planner_settings(file, planner_name, seed)?;
    if let Some(s) = shortcut {
        settings.shortcut = parse_name(s, &[Greedy, Taut], ShortcutMethod::name, "shortcut")?;
    }
    // As `cdpr plan`: with the cables when the scene asks (`reconfig.cable_aware_planning`).
    let reconfig = file.reconfig_settings();
    let cables = reconfig.cable_aware_planning;
    let report = if cables {
        cdpr_reconfig::plan_with_cables(&file.scene, &settings, &reconfig, false)
    } else {
        plan_scene(&file.scene, &settings)
    }
    .map_err(|e| BadInput {
        message: e.to_string(),
        path: None,
    })?;
    let (c, s) = (&report.settings, &report.stats);
    let algorithm = c.algorithm.name();
    let x_lower = c.x_lower();
    let bad = |e: &dyn std::fmt::Display| BadInput {
        message: e.to_string(),
        path: None,
    };
    let cable_clearance = match &report.path {
        Some(p) => {
            let collider = cdpr_collide::Collider::from_scene(&file.scene).map_err(|e| bad(&e))?;
            let euler = cdpr_plan::space_of(&file.scene)
                .map_err(|e| bad(&e))?
                .pose(&nalgebra::Vector3::zeros())
                .euler;
            let d = cdpr_reconfig::cable_aware::least_cable_clearance(
                &collider,
                &file.scene.robot,
                &p.waypoints,
                &euler,
            )
            .map_err(|e| bad(&e))?;
            Some(d)
        }
        None => None,
    };
    let json = json!({
        "status": report.status.name(), "planner": algorithm, "seed": c.seed,
        "raw_path": report.raw_path.as_ref().map(to_arrays), "path": report.path.as_ref().map(to_arrays),
        "shortcut": report.shortcut.name(),
        "iterations": s.iterations, "tree_size": s.tree_size, "cost": report.cost,
        "path_length": report.path.as_ref().map(|p| p.length()), "min_clearance": report.min_clearance,
        "x_lower": x_lower, "step": c.step, "neighbour_radius": c.neighbour_radius, "range": c.range, "elapsed_ms": report.elapsed.as_secs_f64() * 1e3,
        "cable_clearance": cable_clearance, "cables_checked": cables, "tensions_checked": false,
        "cable_clearance_required": cables.then_some(reconfig.d_min + reconfig.cable_slack),
        "apf_mode": c.apf_mode.name(), "uniform_share": c.effective_uniform_share(),
        "first_solution_iteration": s.first_solution_iteration, "cost_history": s.cost_history,
        "validity_checks": report.checks.clearance, "motion_checks": report.checks.motion,
        "taut_candidates": c.taut_candidates, "taut_choice": report.class_choice,
    });
    let invalid = |what| {
        format!(
            "the {what} is invalid: the platform is closer than x_lower = {x_lower} m to an obstacle, or outside the workspace"
        )
    };
    let reason = match report.status {
        PlannerStatus::ExactSolution => return Ok(json),
        PlannerStatus::InvalidStart => invalid("start"),
        PlannerStatus::InvalidGoal => invalid("goal"),
        PlannerStatus::ApproximateSolution => {
            "a node came within goal_radius of the goal but no valid edge reaches the goal itself"
                .into()
        }
        PlannerStatus::Timeout { .. } => {
            format!("no path within {} iterations ({algorithm})", s.iterations)
        }
    };
    Err(Failure::NoSolution(NoSolution {
        message: reason,
        result: json,
    }))
}

/// What `cdpr run --json` prints: `mode` is `"paper"` or `"look-ahead"` (with `horizon`
/// segments, in [`cdpr_reconfig::walk::HORIZON`] as `cdpr run --horizon`).
///
/// # Errors
/// [`Failure::NoSolution`] when no path or no anchors are found; bad input naming `mode`
/// or `horizon` (checked whatever the mode, as the CLI checks its flag).
///
/// ```
/// use cdpr_py::core;
/// let scene = core::scene_from_json(cdpr_model::examples::S1_STORY).unwrap();
/// let e = core::run(&scene, "look-ahead", 0, None, None).unwrap_err();
/// assert!(matches!(e, core::Failure::BadInput(e) if e.path.as_deref() == Some("horizon")));
/// ```
pub fn run(
    file: &SceneFile,
    mode: &str,
    horizon: usize,
    planner_name: Option<&str>,
    seed: Option<u64>,
) -> Result<Value, Failure> {
    if !HORIZON.contains(&horizon) {
        let (lo, hi) = (HORIZON.start(), HORIZON.end());
        let msg = format!("must be {lo} to {hi} segments, got {horizon}");
        return Err(BadInput::at("horizon", msg).into());
    }
    let mode = match mode.replace('_', "-").as_str() {
        "paper" => Mode::Paper,
        "look-ahead" => Mode::LookAhead { horizon },
        _ => {
            return Err(BadInput::at(
                "mode",
                format!("unknown `{mode}`; expected one of paper, look-ahead"),
            )
            .into());
        }
    };
    let planner = planner_settings(file, planner_name, seed)?;
    let run = match run_scene(&file.scene, &planner, &file.reconfig_settings(), mode) {
        Ok(run) => run,
        Err(e) if e.is_no_solution() => {
            let failure = match &e {
                RunError::Reconfig(ReconfigError::Unsolvable(u)) => json!({
                    "segment": u.segment, "from": u.from.to_array(), "to": u.to.to_array(),
                    "violated": u.violated, "reachable": u.reachable,
                }),
                _ => Value::Null,
            };
            let status = if matches!(e, RunError::NoPath { .. }) {
                "no_path"
            } else {
                "no_anchors"
            };
            let result = json!({ "status": status, "reason": e.to_string(), "failure": failure });
            return Err(Failure::NoSolution(NoSolution {
                message: e.to_string(),
                result,
            }));
        }
        Err(e) => {
            return Err(BadInput {
                message: e.to_string(),
                path: None,
            }
            .into());
        }
    };
    Ok(json!({
        "status": "ok", "mode": mode,
        "raw_path": run.plan.raw_path.as_ref().map(to_arrays), "path": run.plan.path.as_ref().map(to_arrays),
        "points": run.points.iter().map(|p| p.to_array()).collect::<Vec<_>>(),
        "reconfigurations": run.walk.reconfigurations, "final_anchors": run.walk.final_anchors,
        "segments": run.walk.segments,
    }))
}
