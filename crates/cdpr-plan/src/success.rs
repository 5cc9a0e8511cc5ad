//! How often a planner solves a scene: the success rate over seeds ([`success_rate`]), and
//! seeded clutter scenes to measure it on beside the fixtures ([`cluttered`]), so that a
//! test and `cargo xtask bench` measure the same thing.

use crate::apf::ApfMode;
use crate::error::PlanError;
use crate::planner::{Planner, PlannerStatus};
use crate::scene_plan::{planner_for, termination_for};
use crate::settings::PlannerSettings;
use cdpr_collide::Collider;
use cdpr_model::obstacle::{CuboidSpec, CylinderSpec, Obstacle};
use cdpr_model::{Pose, Scene};
use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Solved seeds out of those tried.
#[derive(Debug, Clone, PartialEq)]
pub struct SuccessRate {
    /// Seeds whose run ended in [`PlannerStatus::ExactSolution`].
    pub solved: u64,
    /// Seeds tried.
    pub seeds: u64,
    /// The median iteration count of the solved runs (none solved: none).
    pub median_iterations: Option<u64>,
}

/// Plans `scene`'s task with `settings` once per seed in `seeds` (each run to
/// [`termination_for`] the settings) and counts the exact solutions.
///
/// # Errors
/// As [`planner_for`].
///
/// # Example
/// ```
/// use cdpr_plan::{PlannerSettings, success::success_rate};
/// let scene = cdpr_model::Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
/// let rate = success_rate(&scene, &PlannerSettings::default(), 0..2).unwrap();
/// assert_eq!((rate.solved, rate.seeds), (2, 2));
/// ```
pub fn success_rate(
    scene: &Scene,
    settings: &PlannerSettings,
    seeds: std::ops::Range<u64>,
) -> Result<SuccessRate, PlanError> {
    let mut iterations = Vec::new();
    let mut tried = 0;
    for seed in seeds {
        tried += 1;
        let cfg = settings.clone().with_seed(seed);
        let mut planner = planner_for(scene, &cfg)?;
        if planner.solve(&termination_for(&cfg)) == PlannerStatus::ExactSolution {
            iterations.push(planner.stats().iterations);
        }
    }
    iterations.sort_unstable();
    Ok(SuccessRate {
        solved: iterations.len() as u64,
        seeds: tried,
        median_iterations: iterations.get(iterations.len() / 2).copied(),
    })
}

/// The seed of the two clutter scenes the success rates are measured on
/// ([`clutter_scenes`]).
pub const CLUTTER_SEED: u64 = 13;
/// How many obstacles each of them has.
pub const CLUTTER_COUNT: usize = 25;

/// `settings` in force mode `mode` with that mode's default `uniform_share` (0.1 for
/// [`ApfMode::Dimensionless`], 0 — \[P1\] as printed — for [`ApfMode::Paper`]): the two
/// rows of the success-rate table.
///
/// # Example
/// ```
/// use cdpr_plan::{ApfMode, PlannerSettings, success::in_mode};
/// let fixture = PlannerSettings::default().with_uniform_share(0.3);
/// assert_eq!(in_mode(&fixture, ApfMode::Paper).effective_uniform_share(), 0.0);
/// assert_eq!(in_mode(&fixture, ApfMode::Dimensionless), PlannerSettings::default());
/// ```
pub fn in_mode(settings: &PlannerSettings, mode: ApfMode) -> PlannerSettings {
    PlannerSettings {
        apf_mode: mode,
        uniform_share: None,
        ..settings.clone()
    }
}

/// The two clutter scenes on `base`'s robot, workspace and task: [`CLUTTER_COUNT`] random
/// boxes and as many random cylinders, both drawn with [`CLUTTER_SEED`].
///
/// # Errors
/// As [`cluttered`].
pub fn clutter_scenes(base: &Scene) -> Result<[(&'static str, Scene); 2], PlanError> {
    Ok([
        (
            "random boxes",
            cluttered(base, Clutter::Boxes, CLUTTER_COUNT, CLUTTER_SEED)?,
        ),
        (
            "random cylinders",
            cluttered(base, Clutter::Cylinders, CLUTTER_COUNT, CLUTTER_SEED)?,
        ),
    ])
}

/// The obstacles of a [`cluttered`] scene.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Clutter {
    /// Boxes: half extents uniform in `[0.05, 0.15]` m, yaw uniform in `[0°, 90°)`.
    Boxes,
    /// Cylinders: axis along x, y or z (uniform), radius uniform in `[0.04, 0.12]` m,
    /// half length uniform in `[0.1, 0.4]` m.
    Cylinders,
}

/// `base` with its obstacles replaced by `count` obstacles of kind `clutter`, drawn from
/// `ChaCha8Rng::seed_from_u64(seed)`: centres uniform in the middle 3/4 of the workspace
/// along each axis; an obstacle is redrawn while the platform at the task's start or goal
/// would be closer than 0.05 m to it.
///
/// # Errors
/// [`PlanError::Missing`] without a `task` or `workspace`; [`PlanError::Collide`] when a
/// drawn obstacle cannot be built.
///
/// # Example
/// ```
/// use cdpr_plan::success::{Clutter, cluttered};
/// let s1 = cdpr_model::Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
/// let a = cluttered(&s1, Clutter::Cylinders, 12, 7).unwrap();
/// assert_eq!(a.obstacles.len(), 12);
/// assert_eq!(a, cluttered(&s1, Clutter::Cylinders, 12, 7).unwrap()); // the seed decides
/// ```
pub fn cluttered(
    base: &Scene,
    clutter: Clutter,
    count: usize,
    seed: u64,
) -> Result<Scene, PlanError> {
    let task = base
        .task
        .as_ref()
        .ok_or(PlanError::Missing { field: "task" })?;
    let ws = base
        .workspace
        .as_ref()
        .ok_or(PlanError::Missing { field: "workspace" })?;
    let (start, goal) = (task.start_pose(), task.goal_pose());
    let (lo, size) = (ws.min + (ws.max - ws.min) / 8.0, (ws.max - ws.min) * 0.75);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut scene = base.clone();
    scene.obstacles.clear();
    let mut tries = 0;
    while scene.obstacles.len() < count && tries < 100 * count.max(1) {
        tries += 1;
        let mut u = |a: f64, b: f64| a + (b - a) * rng.random::<f64>();
        let centre = Vector3::new(
            u(lo.x, lo.x + size.x),
            u(lo.y, lo.y + size.y),
            u(lo.z, lo.z + size.z),
        );
        let obstacle = match clutter {
            Clutter::Boxes => Obstacle::Cuboid(CuboidSpec {
                center: centre,
                half_extents: Vector3::new(u(0.05, 0.15), u(0.05, 0.15), u(0.05, 0.15)),
                euler_deg: Vector3::new(0.0, 0.0, u(0.0, 90.0)),
            }),
            Clutter::Cylinders => {
                let axis = Vector3::ith((u(0.0, 3.0) as usize).min(2), 1.0);
                let radius = u(0.04, 0.12);
                let half = axis * u(0.1, 0.4);
                Obstacle::Cylinder(CylinderSpec {
                    a: centre - half,
                    b: centre + half,
                    radius,
                })
            }
        };
        let mut one = base.clone();
        one.obstacles = vec![obstacle.clone()];
        let collider = Collider::from_scene(&one)?;
        let clear = |pose: &Pose| -> Result<bool, PlanError> {
            Ok(collider
                .platform(pose)?
                .is_none_or(|n| n.distance() >= 0.05))
        };
        if clear(&start)? && clear(&goal)? {
            scene.obstacles.push(obstacle);
        }
    }
    Ok(scene)
}
