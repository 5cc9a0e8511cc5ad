//! Planning a scene's task end to end, as `cdpr plan` does: build the exact-box checker,
//! run the configured planner to its termination, shorten the raw path the configured way
//! (\[P1\]'s greedy shortcut, or pulled taut), and measure it.

use crate::checker::{CdprChecker, space_of};
use crate::error::PlanError;
use crate::path::Path;
use crate::planner::{Planner, PlannerStats, PlannerStatus};
use crate::problem::ProblemDefinition;
use crate::rrt_star::{RrtStar, RrtStarSettings};
use crate::taut::TautSettings;
use crate::termination::Termination;
use crate::validity::{CheckCounts, MotionValidator, StateValidityChecker};
use cdpr_collide::Collider;
use cdpr_model::{PlannerAlgorithm, PlannerConfig, Scene, ShortcutMethod};
use std::time::{Duration, Instant};

/// Sampling step of the clearance reported along a path, m (1 mm).
pub const CLEARANCE_RESOLUTION: f64 = 1e-3;

/// What [`plan_scene`] found.
#[derive(Debug, Clone)]
pub struct PlanReport {
    /// The planner's status.
    pub status: PlannerStatus,
    /// The planner's settings as run.
    pub config: PlannerConfig,
    /// The tree's path (to the goal, or the approximate one), if any.
    pub raw_path: Option<Path>,
    /// The raw path after shortening ([`PlannerConfig::shortcut`]: greedy or taut).
    pub path: Option<Path>,
    /// The raw path's length, m (the tree's cost-to-come of its end).
    pub cost: Option<f64>,
    /// The shortcut path's least clearance, sampled every millimetre, m.
    pub min_clearance: Option<f64>,
    /// The planner's counters.
    pub stats: PlannerStats,
    /// Validity and motion queries, planner and shortcutting together.
    pub checks: CheckCounts,
    /// Wall time of planning and shortcutting.
    pub elapsed: Duration,
}

/// The planner for a scene's task, with its settings (`config` overrides the scene's).
///
/// # Errors
/// [`PlanError::Missing`] without a `task` or `workspace`; [`PlanError::Collide`] for a
/// bad obstacle or platform.
pub fn planner_for(
    scene: &Scene,
    config: &PlannerConfig,
) -> Result<RrtStar<CdprChecker>, PlanError> {
    let task = scene
        .task
        .as_ref()
        .ok_or(PlanError::Missing { field: "task" })?;
    let checker = CdprChecker::new(
        Collider::from_scene(scene)?,
        space_of(scene)?,
        config.band[0],
    );
    let problem = ProblemDefinition::new(task.start, task.goal, config.goal_radius);
    Ok(RrtStar::new(
        space_of(scene)?,
        checker,
        problem,
        RrtStarSettings::from_config(config),
    ))
}

/// `path` shortened by `method`: \[P1\]'s greedy [`Path::shortcut`], or
/// [`Path::pull_taut`] with the default [`TautSettings`].
///
/// # Example
/// ```
/// use cdpr_model::{Aabb, ShortcutMethod};
/// use cdpr_plan::{Path, SphereWorld, shorten};
/// use nalgebra::Vector3;
/// // Over a ball of radius 0.5 by way of a far corner.
/// let ws = Aabb::new(Vector3::repeat(-2.0), Vector3::repeat(2.0));
/// let world = SphereWorld::new(ws, vec![(Vector3::zeros(), 0.5)], 0.0, 0.0);
/// let detour = Path::new(vec![Vector3::new(-1.0, 0.0, 0.0), Vector3::new(0.0, 1.5, 0.0), Vector3::new(1.0, 0.0, 0.0)]);
/// let greedy = shorten(&detour, &world, ShortcutMethod::Greedy);
/// let taut = shorten(&detour, &world, ShortcutMethod::Taut);
/// assert_eq!(greedy, detour); // no waypoint can be skipped
/// // Tangents √(1 − 0.25) each and the arc between them: 2·0.8660 + 0.5·π/3 = 2.2556 m.
/// assert!((taut.length() - 2.2556).abs() < 1e-3);
/// ```
pub fn shorten<C: StateValidityChecker + MotionValidator + ?Sized>(
    path: &Path,
    checker: &C,
    method: ShortcutMethod,
) -> Path {
    match method {
        ShortcutMethod::Greedy => path.shortcut(checker),
        ShortcutMethod::Taut => path.pull_taut(checker, &TautSettings::default()),
    }
}

/// The termination a planner section asks for: `max_iterations`, and the first solution
/// unless `anytime`.
pub fn termination_for(config: &PlannerConfig) -> Termination {
    let budget = Termination::Iterations(config.max_iterations);
    if config.anytime {
        budget
    } else {
        budget.or(Termination::FirstSolution)
    }
}

/// Plans the scene's task with its planner section, `algorithm` and `seed` overriding it.
///
/// # Errors
/// As [`planner_for`].
///
/// # Example
/// ```
/// use cdpr_model::Scene;
/// use cdpr_plan::{PlannerStatus, plan_scene};
/// let scene = Scene::from_json_str(include_str!("../../../fixtures/s1_paper.json")).unwrap();
/// let report = plan_scene(&scene, None, None).unwrap();
/// assert_eq!(report.status, PlannerStatus::ExactSolution);
/// // SPEC §6: the straight start → goal segment is free, and shortcutting finds it.
/// assert_eq!(report.path.unwrap().len(), 2);
/// ```
pub fn plan_scene(
    scene: &Scene,
    algorithm: Option<PlannerAlgorithm>,
    seed: Option<u64>,
) -> Result<PlanReport, PlanError> {
    let mut config = scene.planner_config();
    if let Some(a) = algorithm {
        config.algorithm = a;
    }
    if let Some(s) = seed {
        config.seed = s;
    }
    let t0 = Instant::now();
    let mut planner = planner_for(scene, &config)?;
    let mut report = run_planner(&mut planner, config, t0);
    report.checks = planner.checker().counts();
    Ok(report)
}

/// Runs `planner` to the termination `config` asks for ([`termination_for`]), shortens
/// its path with the planner's own checker ([`shorten`]) and measures it; `started` is when the caller
/// began (for [`PlanReport::elapsed`]). `checks` is left at zero for the caller to fill:
/// only it knows its checker's counters. This is [`plan_scene`] for any checker.
pub fn run_planner<C: StateValidityChecker + MotionValidator>(
    planner: &mut RrtStar<C>,
    config: PlannerConfig,
    started: Instant,
) -> PlanReport {
    let status = planner.solve(&termination_for(&config));
    let raw_path = match status {
        PlannerStatus::InvalidStart | PlannerStatus::InvalidGoal => None,
        _ => planner.solution(),
    };
    let path = raw_path
        .as_ref()
        .map(|p| shorten(p, planner.checker(), config.shortcut));
    let elapsed = started.elapsed();
    let cost = raw_path.as_ref().map(Path::length);
    let min_clearance = path
        .as_ref()
        .map(|p| p.min_clearance(planner.checker(), CLEARANCE_RESOLUTION));
    PlanReport {
        status,
        config,
        raw_path,
        path,
        cost,
        min_clearance,
        stats: planner.stats().clone(),
        checks: CheckCounts::default(),
        elapsed,
    }
}
