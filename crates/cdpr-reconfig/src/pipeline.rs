//! The whole pipeline of \[P1\]: plan the platform's path, shortcut it, discretise it, walk
//! it and reconfigure the anchors where the trigger fires — `cdpr run`.

use crate::cable_aware::CableAwareChecker;
use crate::error::ReconfigError;
use crate::settings::ReconfigSettings;
use crate::walk::{Context, Mode, Walk};
use cdpr_collide::Collider;
use cdpr_model::budget::Budget;
use cdpr_model::{ModelError, Pose, Scene};
use cdpr_plan::{
    AnyPlanner, PlanError, PlanReport, PlannerSettings, PlannerStatus, plan_scene, planner_with,
    run_planner,
};
use std::time::Instant;

/// Why the pipeline stopped.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RunError {
    /// The scene cannot be planned (missing task or workspace, bad shapes).
    #[error(transparent)]
    Plan(#[from] PlanError),
    /// The planner found no path to the goal.
    #[error(
        "no path: the planner stopped with status {}{}",
        status.name(),
        time_limit.map_or(String::new(), |s| format!(" at the time limit of {s} s (planner.time_limit, --time-limit)"))
    )]
    NoPath {
        /// The planner's status.
        status: PlannerStatus,
        /// The run's budget, s, when it was spent by the time the planner stopped (else
        /// the planner ran out of iterations or found the task impossible).
        time_limit: Option<f64>,
    },
    /// The task goes nowhere (`task.goal` = `task.start`): the path has no segment to walk.
    #[error("task.goal: the same point as task.start, so the path has no segment to walk")]
    NoSegment,
    /// The walk failed (no anchors for some segment, or bad input).
    #[error(transparent)]
    Reconfig(#[from] ReconfigError),
}

impl RunError {
    /// Whether the input is fine and the task simply has no solution (exit status 1), as
    /// opposed to bad input (exit status 2).
    pub fn is_no_solution(&self) -> bool {
        matches!(
            self,
            Self::NoPath { .. } | Self::Reconfig(ReconfigError::Unsolvable(_))
        )
    }
}

/// Everything a run produced.
#[derive(Debug, Clone)]
pub struct Run {
    /// The planner's report (raw and shortcut paths).
    pub plan: PlanReport,
    /// The discretised path's points (`reconfig.segment_length` apart at most).
    pub points: Vec<Pose>,
    /// The walk along them.
    pub walk: Walk,
}

/// Plans, shortcuts, discretises and walks the scene's task with the planner's and the
/// reconfiguration's settings; `mode` says how anchors are chosen. The whole run keeps
/// within `planner.time_limit` seconds of wall time ([`Budget`]).
///
/// # Errors
/// [`RunError::NoPath`] when the planner finds none (its status `Timeout` when the
/// budget ran out while planning); [`RunError::Reconfig`] with
/// [`ReconfigError::Unsolvable`] naming the segment and the constraints the search found
/// no anchors for (each proven impossible or only not found, as it says), or with
/// [`ReconfigError::TimeLimit`] when the budget ran out during the walk; the other
/// variants for bad input.
///
/// # Example
/// ```no_run
/// use cdpr_model::Scene;
/// use cdpr_model::scene::{parse_section, read_file};
/// use cdpr_reconfig::{Mode, run_scene};
/// // The robot and its world, and the two sections the run needs (cdpr_scene::SceneFile
/// // reads all three at once).
/// let text = read_file("fixtures/s1_story.json".as_ref()).unwrap();
/// let scene = Scene::from_json_str(&text).unwrap();
/// let planner = parse_section(&text, "planner").unwrap().unwrap_or_default();
/// let reconfig = parse_section(&text, "reconfig").unwrap().unwrap_or_default();
/// let run = run_scene(&scene, &planner, &reconfig, Mode::LookAhead { horizon: 40 }).unwrap();
/// assert!(run.walk.reconfigurations >= 1);
/// ```
pub fn run_scene(
    scene: &Scene,
    planner: &PlannerSettings,
    reconfig: &ReconfigSettings,
    mode: Mode,
) -> Result<Run, RunError> {
    // One budget for the whole run: the planner stops itself at `time_limit`, and the walk
    // gets what is left of the same budget.
    let budget = Budget::from_secs(planner.time_limit);
    // The objective Σt/‖K‖ needs the stiffness, and so every cable's EA: without one, every
    // candidate would score alike and the walk would pick anchors by constraints alone.
    if let Some(cable) = scene.robot.cables.iter().position(|c| c.ea.is_none()) {
        return Err(ReconfigError::Model(ModelError::MissingEa { cable }).into());
    }
    let plan = plan_for_run(scene, planner, reconfig)?;
    let path = match (&plan.status, &plan.path) {
        (PlannerStatus::ExactSolution, Some(p)) => p.clone(),
        _ => {
            return Err(RunError::NoPath {
                status: plan.status,
                time_limit: budget.exceeded().then_some(planner.time_limit),
            });
        }
    };
    let orientation = scene
        .task
        .as_ref()
        .map(|t| t.start_pose().euler)
        .unwrap_or_default();
    let points: Vec<Pose> = path
        .discretise(reconfig.segment_length)
        .waypoints
        .iter()
        .map(|p| Pose::new(*p, orientation))
        .collect();
    if points.len() < 2 {
        return Err(RunError::NoSegment);
    }
    let collider = Collider::from_scene(scene).map_err(ReconfigError::from)?;
    let context = Context {
        robot: &scene.robot,
        collider: &collider,
        load: &scene.load,
        config: reconfig,
        mode,
    };
    let walk = context.walk_within(&points, budget)?;
    Ok(Run { plan, points, walk })
}

/// The platform's path [`run_scene`] walks: [`plan_scene`]'s, or with
/// `reconfig.cable_aware_planning` planned with the [`CableAwareChecker`] around the
/// exact-box one, so that the path keeps every cable within reach of an anchor position
/// `d_min + cable_slack` clear of the obstacles.
///
/// # Errors
/// As [`plan_scene`].
pub fn plan_for_run(
    scene: &Scene,
    planner: &PlannerSettings,
    reconfig: &ReconfigSettings,
) -> Result<PlanReport, PlanError> {
    if !reconfig.cable_aware_planning {
        return plan_scene(scene, planner);
    }
    plan_with_cables(scene, planner, reconfig, true)
}

/// [`plan_scene`] with the [`CableAwareChecker`] around the exact-box checker: every
/// state and motion — the planner's, the shortcut's and the taut pass's — keeps each
/// cable `d_min + cable_slack` from the obstacles with an anchor of its reach box, or with
/// its fixed anchor when the robot has no reach boxes (`cdpr plan --cables`); with
/// `tensions` the robot must also hold the platform (static feasibility) at both ends of
/// every piece of `segment_length`.
///
/// Any algorithm of `planner.algorithm` plans so ([`cable_aware_planner`], run by
/// [`run_planner`], which is generic over the planner).
///
/// # Errors
/// As [`plan_scene`].
pub fn plan_with_cables(
    scene: &Scene,
    planner: &PlannerSettings,
    reconfig: &ReconfigSettings,
    tensions: bool,
) -> Result<PlanReport, PlanError> {
    let started = Instant::now();
    let mut planner = cable_aware_planner(scene, planner, reconfig, tensions)?;
    Ok(run_planner(&mut planner, started))
}

/// The planner `planner.algorithm` names ([`AnyPlanner`]) for the scene's task, checking
/// with the [`CableAwareChecker`] around the exact-box checker as [`plan_with_cables`]
/// describes; a [`cdpr_plan::Planner`] like any other.
///
/// # Errors
/// As [`plan_scene`].
pub fn cable_aware_planner(
    scene: &Scene,
    planner: &PlannerSettings,
    reconfig: &ReconfigSettings,
    tensions: bool,
) -> Result<AnyPlanner<CableAwareChecker>, PlanError> {
    planner_with(scene, planner, |platform| {
        CableAwareChecker::new(
            platform,
            &scene.robot,
            &scene.load,
            reconfig.d_min + reconfig.cable_slack,
            8,
            reconfig.segment_length,
        )
        .with_tensions(tensions)
    })
}
