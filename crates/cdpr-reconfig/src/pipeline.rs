//! The whole pipeline of \[P1\]: plan the platform's path, shortcut it, discretise it, walk
//! it and reconfigure the anchors where the trigger fires — `cdpr run`.

use crate::cable_aware::CableAwareChecker;
use crate::error::ReconfigError;
use crate::walk::{Context, Mode, Walk};
use cdpr_collide::Collider;
use cdpr_model::{PlannerAlgorithm, Pose, Scene};
use cdpr_plan::{
    CdprChecker, PlanError, PlanReport, PlannerStatus, ProblemDefinition, RrtStar, RrtStarSettings,
    plan_scene, run_planner, space_of,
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
    #[error("no path: the planner stopped with status {}", status.name())]
    NoPath {
        /// The planner's status.
        status: PlannerStatus,
    },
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

/// Settings of one run besides the scene's own.
#[derive(Debug, Clone, Copy, Default)]
pub struct RunOptions {
    /// How anchors are chosen.
    pub mode: Mode,
    /// Planner override.
    pub algorithm: Option<PlannerAlgorithm>,
    /// Planner seed override.
    pub seed: Option<u64>,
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

/// Plans, shortcuts, discretises and walks the scene's task.
///
/// # Errors
/// [`RunError::NoPath`] when the planner finds none; [`RunError::Reconfig`] with
/// [`ReconfigError::Unsolvable`] naming the segment and constraint that no anchors meet;
/// the other variants for bad input.
///
/// # Example
/// ```no_run
/// use cdpr_model::Scene;
/// use cdpr_reconfig::pipeline::{run_scene, RunOptions};
/// let scene = Scene::from_file("fixtures/s1_reconfigurable.json".as_ref()).unwrap();
/// let run = run_scene(&scene, &RunOptions::default()).unwrap();
/// assert!(run.walk.reconfigurations >= 1);
/// ```
pub fn run_scene(scene: &Scene, options: &RunOptions) -> Result<Run, RunError> {
    let plan = if scene.reconfig_config().cable_aware_planning {
        plan_for_cables(scene, options)?
    } else {
        plan_scene(scene, options.algorithm, options.seed)?
    };
    let path = match (&plan.status, &plan.path) {
        (PlannerStatus::ExactSolution, Some(p)) => p.clone(),
        _ => {
            return Err(RunError::NoPath {
                status: plan.status,
            });
        }
    };
    let config = scene.reconfig_config();
    let orientation = scene
        .task
        .as_ref()
        .map(|t| t.start_pose().euler)
        .unwrap_or_default();
    let points: Vec<Pose> = path
        .discretise(config.segment_length)
        .waypoints
        .iter()
        .map(|p| Pose::new(*p, orientation))
        .collect();
    let collider = Collider::from_scene(scene).map_err(ReconfigError::from)?;
    let context = Context {
        robot: &scene.robot,
        collider: &collider,
        load: &scene.load,
        config: &config,
        mode: options.mode,
    };
    let walk = context.walk(&points)?;
    Ok(Run { plan, points, walk })
}

/// As [`plan_scene`], with the [`CableAwareChecker`]: the platform's path keeps every
/// cable within reach of a clear anchor position.
///
/// # Errors
/// As [`plan_scene`].
pub fn plan_for_cables(scene: &Scene, options: &RunOptions) -> Result<PlanReport, RunError> {
    let mut config = scene.planner_config();
    if let Some(a) = options.algorithm {
        config.algorithm = a;
    }
    if let Some(s) = options.seed {
        config.seed = s;
    }
    let reconfig = scene.reconfig_config();
    let task = scene
        .task
        .as_ref()
        .ok_or(PlanError::Missing { field: "task" })?;
    let t0 = Instant::now();
    let inner = CdprChecker::new(
        Collider::from_scene(scene).map_err(PlanError::from)?,
        space_of(scene)?,
        config.band[0],
    );
    let checker = CableAwareChecker::new(
        inner,
        &scene.robot,
        &scene.load,
        reconfig.d_min + reconfig.cable_slack,
        8,
        reconfig.segment_length,
    );
    let problem = ProblemDefinition::new(task.start, task.goal, config.goal_radius);
    let mut planner = RrtStar::new(
        space_of(scene)?,
        checker,
        problem,
        RrtStarSettings::from_config(&config),
    );
    Ok(run_planner(&mut planner, config, t0))
}
