//! Planning a scene's task end to end, as `cdpr plan` does: build the exact-box checker,
//! run the configured planner to its termination, shorten the raw path the configured way
//! (\[P1\]'s greedy shortcut, or pulled taut), and measure it.

use crate::any_planner::AnyPlanner;
use crate::checker::{CdprChecker, space_of};
use crate::class_choice::{ClassChoice, pieces_valid, search_and_choose};
use crate::error::PlanError;
use crate::path::Path;
use crate::planner::{Planner, PlannerStats, PlannerStatus};
use crate::problem::ProblemDefinition;
use crate::settings::{PlannerSettings, ShortcutMethod};
use crate::taut::TautSettings;
use crate::termination::Termination;
use crate::validity::{CheckCounts, MotionValidator, StateValidityChecker};
use cdpr_model::Scene;
use std::time::{Duration, Instant};

/// What [`plan_scene`] found.
#[derive(Debug, Clone)]
pub struct PlanReport {
    /// The planner's status.
    pub status: PlannerStatus,
    /// The planner's settings as run.
    pub settings: PlannerSettings,
    /// The tree's path (to the goal, or the approximate one), if any.
    pub raw_path: Option<Path>,
    /// The raw path after shortening ([`PlannerSettings::shortcut`]: greedy or taut).
    pub path: Option<Path>,
    /// How `path` was shortened: [`PlannerSettings::shortcut`], or the greedy shortcut
    /// when a piece of the taut path failed the planner's own motion check (a checker
    /// with conditions the taut pass does not model, such as the cables').
    pub shortcut: ShortcutMethod,
    /// The raw path's length, m (the tree's cost-to-come of its end).
    pub cost: Option<f64>,
    /// The shortcut path's least clearance, m: exact over every segment
    /// ([`Path::min_clearance`]).
    pub min_clearance: Option<f64>,
    /// The planner's counters.
    pub stats: PlannerStats,
    /// Validity and motion queries, planner and shortcutting (and the class choice's
    /// candidates) together.
    pub checks: CheckCounts,
    /// With a taut path that passed the motion check and `taut_candidates > 0`: how its
    /// homotopy class was chosen ([`crate::class_choice`]); `path` is the chosen one.
    pub class_choice: Option<ClassChoice>,
    /// Wall time of planning and shortcutting.
    pub elapsed: Duration,
}

/// The planner for a scene's task with `settings` (the one `settings.algorithm` names,
/// [`AnyPlanner`]), checking states with the scene's
/// exact-box [`CdprChecker`] (valid states keep [`PlannerSettings::x_lower`]) as `wrap`
/// turns it into the checker planned with: the identity for `cdpr plan`, a checker that
/// adds conditions of its own for a layer above (the cable-aware planning of
/// `cdpr-reconfig`).
///
/// # Errors
/// [`PlanError::Missing`] without a `task` or `workspace`; [`PlanError::Collide`] for a
/// bad obstacle or platform.
pub fn planner_with<C: StateValidityChecker + MotionValidator>(
    scene: &Scene,
    settings: &PlannerSettings,
    wrap: impl FnOnce(CdprChecker) -> C,
) -> Result<AnyPlanner<C>, PlanError> {
    let task = scene
        .task
        .as_ref()
        .ok_or(PlanError::Missing { field: "task" })?;
    let checker = wrap(CdprChecker::from_scene(scene, settings.x_lower())?);
    let problem = ProblemDefinition::new(task.start, task.goal, settings.goal_radius);
    Ok(AnyPlanner::new(
        space_of(scene)?,
        checker,
        problem,
        settings.clone(),
    ))
}

/// [`planner_with`] the exact-box checker itself.
///
/// # Errors
/// As [`planner_with`].
pub fn planner_for(
    scene: &Scene,
    settings: &PlannerSettings,
) -> Result<AnyPlanner<CdprChecker>, PlanError> {
    planner_with(scene, settings, |checker| checker)
}

/// `path` shortened by `method`: \[P1\]'s greedy [`Path::shortcut`], or
/// [`Path::pull_taut`] with the default [`TautSettings`].
///
/// # Example
/// ```
/// use cdpr_model::Aabb;
/// use cdpr_plan::{Path, ShortcutMethod, SphereWorld, shorten};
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

/// The termination the settings ask for: `max_iterations` or `time_limit`, and the first
/// solution unless `anytime`.
///
/// # Example
/// ```
/// use cdpr_plan::{PlannerSettings, Termination, termination_for};
/// use std::time::Duration;
/// let s = PlannerSettings { max_iterations: 50, time_limit: 2.0, ..Default::default() };
/// let budget = Termination::Iterations(50).or(Termination::WallTime(Duration::from_secs(2)));
/// assert_eq!(termination_for(&s), budget.or(Termination::FirstSolution));
/// ```
pub fn termination_for(settings: &PlannerSettings) -> Termination {
    let budget = Termination::Iterations(settings.max_iterations).or(Termination::WallTime(
        cdpr_model::budget::Budget::from_secs(settings.time_limit).limit(),
    ));
    if settings.anytime {
        budget
    } else {
        budget.or(Termination::FirstSolution)
    }
}

/// Plans the scene's task with `settings` ([`planner_for`], then [`run_planner`]).
///
/// # Errors
/// As [`planner_with`].
///
/// # Example
/// ```
/// use cdpr_model::Scene;
/// use cdpr_plan::{PlannerSettings, PlannerStatus, plan_scene};
/// // [P1]'s S1: a 4-cable robot over a cylinder; the straight start → goal segment is free.
/// let scene = Scene::from_json_str(r#"{
///   "robot": {"name": "S1", "motion": "translational3", "gravity": [0, 0, 9.81],
///     "platform": {"mass": 1, "com": [0, 0, 0], "box": [0.2, 0.2, 0.1]},
///     "cables": [
///       {"anchor": [0, 0, 0], "attachment": [-0.1, -0.1, -0.05], "t_min": 1, "t_max": 300, "ea": 1e4},
///       {"anchor": [2, 0, 0], "attachment": [0.1, -0.1, -0.05], "t_min": 1, "t_max": 300, "ea": 1e4},
///       {"anchor": [2, 1.5, 0], "attachment": [0.1, 0.1, -0.05], "t_min": 1, "t_max": 300, "ea": 1e4},
///       {"anchor": [0, 1.5, 0], "attachment": [-0.1, 0.1, -0.05], "t_min": 1, "t_max": 300, "ea": 1e4}]},
///   "obstacles": [{"cylinder": {"a": [0.5, 0.75, 0.5], "b": [1.5, 0.75, 0.5], "radius": 0.25}}],
///   "workspace": {"min": [0, 0, 0], "max": [2, 1.5, 1.8]},
///   "task": {"start": [1.4, 0.75, 1.32], "goal": [1.4, 1.115, 1.0]}
/// }"#).unwrap();
/// let report = plan_scene(&scene, &PlannerSettings::default()).unwrap();
/// assert_eq!(report.status, PlannerStatus::ExactSolution);
/// // the S1 finding, docs/conventions.md: shortcutting finds the straight segment.
/// assert_eq!(report.path.unwrap().len(), 2);
/// ```
pub fn plan_scene(scene: &Scene, settings: &PlannerSettings) -> Result<PlanReport, PlanError> {
    plan_scene_with(scene, settings, |checker| checker)
}

/// [`plan_scene`] with the checker `wrap` makes of the exact-box one (as
/// [`planner_with`]); the report's time includes building the checker.
///
/// # Errors
/// As [`planner_with`].
pub fn plan_scene_with<C: StateValidityChecker + MotionValidator + Clone + Send>(
    scene: &Scene,
    settings: &PlannerSettings,
    wrap: impl FnOnce(CdprChecker) -> C,
) -> Result<PlanReport, PlanError> {
    let t0 = Instant::now();
    let mut planner = planner_with(scene, settings, wrap)?;
    Ok(run_planner(&mut planner, t0))
}

/// Runs `planner` to the termination its settings ask for ([`termination_for`]), shortens
/// its path with the planner's own checker ([`shorten`]; pulled taut, its class chosen
/// among `taut_candidates` more by [`search_and_choose`], the candidates searched on a
/// second thread with a clone of the checker from the start, while the planner searches
/// and pulls) and measures it; `started` is when the caller began (for
/// [`PlanReport::elapsed`]). This is [`plan_scene`] for any [`Planner`] over any checker
/// that can be cloned to a second thread.
pub fn run_planner<P>(planner: &mut P, started: Instant) -> PlanReport
where
    P: Planner,
    P::Checker: Clone + Send,
{
    let settings = planner.settings().clone();
    let search = |planner: &mut P| {
        let status = planner.solve(&termination_for(&settings));
        let raw = match status {
            PlannerStatus::InvalidStart | PlannerStatus::InvalidGoal => None,
            _ => planner.solution(),
        };
        (status, raw)
    };
    let mut shortcut = settings.shortcut;
    let mut class_choice = None;
    // Every piece of a taut path re-checked with the planner's checker; one that fails is
    // replaced by the greedy one, whose pieces that check accepted. One that passes
    // competes with the candidates' classes (`taut_candidates`), searched meanwhile.
    let (status, raw_path, taut) = match shortcut {
        ShortcutMethod::Taut if settings.taut_candidates > 0 => {
            let (status, raw, chosen) = search_and_choose(planner, search, started);
            let taut = chosen.map(|(path, choice)| {
                class_choice = Some(choice);
                path
            });
            (status, raw, taut)
        }
        ShortcutMethod::Taut => {
            let (status, raw) = search(planner);
            let checker = planner.checker();
            let taut = raw
                .as_ref()
                .map(|raw| shorten(raw, checker, ShortcutMethod::Taut))
                .filter(|p| pieces_valid(p, checker));
            (status, raw, taut)
        }
        ShortcutMethod::Greedy => {
            let (status, raw) = search(planner);
            (status, raw, None)
        }
    };
    let path = raw_path.as_ref().map(|raw| {
        taut.unwrap_or_else(|| {
            shortcut = ShortcutMethod::Greedy;
            raw.shortcut(planner.checker())
        })
    });
    let elapsed = started.elapsed();
    let cost = raw_path.as_ref().map(Path::length);
    let min_clearance = path.as_ref().map(|p| p.min_clearance(planner.checker()));
    PlanReport {
        status,
        settings,
        raw_path,
        path,
        shortcut,
        cost,
        min_clearance,
        stats: planner.stats().clone(),
        checks: planner.checker().counts(),
        class_choice,
        elapsed,
    }
}
