//! # cdpr-plan
//!
//! Path planning for a cable robot's platform among obstacles (docs/conventions.md, "Path planning"): \[P1\]'s
//! **RRT\*-APF** — RRT\* whose step follows an artificial potential field inside a safe
//! band of platform–obstacle distance — a plain **RRT\*** baseline, and bidirectional
//! **RRT-Connect** (Kuffner and LaValle 2000, as OMPL's `RRTConnect`: two trees, one
//! extended toward a sample, the other connected to it greedily, in turn), with greedy
//! shortcutting, pulling taut (beyond \[P1\]: the shortest path in the homotopy class) and
//! discretisation.
//!
//! The interfaces follow OMPL's:
//! - [`StateSpace`]: the reference point in the workspace box, at a fixed orientation;
//! - [`StateValidityChecker`] (`is_valid`, `clearance`: negative means penetration) and
//!   [`MotionValidator`] (`check_motion` with the platform's swept body);
//! - [`ProblemDefinition`]: start, goal, goal radius;
//! - [`Planner::solve`]`(&`[`Termination`]`) -> `[`PlannerStatus`];
//! - [`Path::shortcut`] (\[P1\]'s greedy pass), [`Path::pull_taut`] and
//!   [`Path::discretise`] (OMPL's `PathSimplifier` and `PathGeometric::interpolate`).
//!
//! Every planner implements [`Planner`] ([`RrtStar`] for both RRT\* variants,
//! [`RrtConnect`]); [`AnyPlanner`] is the one a scene's `planner.algorithm` names, chosen
//! at run time, and [`run_planner`], the class choice and the success rate are generic
//! over [`Planner`]. The planners are generic over the checker: [`SphereWorld`] is an analytic one (a ball
//! among spheres) for tests; [`CdprChecker`] is the robot's, on `cdpr-collide`: the
//! platform box's exact signed distance to the obstacle set must be `≥ x_lower` and its
//! reference point inside the workspace. Nearest and radius queries use a k-d forest
//! ([`NearestIndex`]); randomness is one seeded `ChaCha8Rng`, so a seed gives the same path
//! bit for bit.
//!
//! The planners' settings are the scene file's `planner` section as it is:
//! [`PlannerSettings`] (with [`PlannerAlgorithm`], [`ApfMode`] and [`ShortcutMethod`]);
//! [`algorithm`] gives each algorithm's own settings ([`AlgorithmSettings`]) and the keys
//! it reads, from which the CLI and Python report the keys a run leaves unused.
//! [`class_choice`] chooses the homotopy class the taut path takes among extra seeded
//! first solutions. [`success`] measures a planner's success rate over seeds on a scene and draws seeded
//! clutter scenes to measure it on.
//!
//! # Example
//! ```
//! use cdpr_model::Scene;
//! use cdpr_plan::{PlannerSettings, PlannerStatus, ShortcutMethod, plan_scene};
//! // S3: [P1]'s S1 robot and cylinder, the task straight through the cylinder.
//! let scene = Scene::from_json_str(r#"{
//!   "robot": {"name": "S1", "motion": "translational3", "gravity": [0, 0, 9.81],
//!     "platform": {"mass": 1, "com": [0, 0, 0], "box": [0.2, 0.2, 0.1]},
//!     "cables": [
//!       {"anchor": [0, 0, 0], "attachment": [-0.1, -0.1, -0.05], "t_min": 1, "t_max": 300, "ea": 1e4},
//!       {"anchor": [2, 0, 0], "attachment": [0.1, -0.1, -0.05], "t_min": 1, "t_max": 300, "ea": 1e4},
//!       {"anchor": [2, 1.5, 0], "attachment": [0.1, 0.1, -0.05], "t_min": 1, "t_max": 300, "ea": 1e4},
//!       {"anchor": [0, 1.5, 0], "attachment": [-0.1, 0.1, -0.05], "t_min": 1, "t_max": 300, "ea": 1e4}]},
//!   "obstacles": [{"cylinder": {"a": [0.5, 0.75, 0.5], "b": [1.5, 0.75, 0.5], "radius": 0.25}}],
//!   "workspace": {"min": [0, 0, 0], "max": [2, 1.5, 1.8]},
//!   "task": {"start": [1.0, 0.75, 0.15], "goal": [1.0, 0.75, 1.0]}
//! }"#).unwrap();
//! let settings = PlannerSettings { shortcut: ShortcutMethod::Taut, ..Default::default() };
//! let report = plan_scene(&scene, &settings).unwrap();
//! assert_eq!(report.status, PlannerStatus::ExactSolution);
//! let path = report.path.unwrap();
//! // The straight line (0.85 m) runs through the cylinder: the path goes around it.
//! assert!(path.length() > 0.85);
//! assert!(report.min_clearance.unwrap() >= settings.x_lower() - 1e-9);
//! ```
#![warn(missing_docs)]

pub mod algorithm;
pub mod any_planner;
pub mod apf;
pub mod checker;
pub mod class_choice;
pub mod error;
pub mod nearest;
pub mod path;
pub mod planner;
pub mod problem;
pub mod rrt_connect;
pub mod rrt_star;
pub mod scene_plan;
pub mod settings;
pub mod space;
pub mod success;
pub mod taut;
pub mod termination;
pub mod validity;

pub use algorithm::{AlgorithmSettings, RrtConnectSettings, RrtStarApfSettings, RrtStarSettings};
pub use any_planner::AnyPlanner;
pub use apf::{ApfMode, ApfParams, BandRegime};
pub use checker::{CdprChecker, space_of};
pub use error::PlanError;
pub use nearest::NearestIndex;
pub use path::{Path, to_arrays};
pub use planner::{Planner, PlannerStats, PlannerStatus};
pub use problem::ProblemDefinition;
pub use rrt_connect::RrtConnect;
pub use rrt_star::RrtStar;
pub use scene_plan::{
    PlanReport, plan_scene, plan_scene_with, planner_for, planner_with, run_planner, shorten,
    termination_for,
};
pub use settings::{PlannerAlgorithm, PlannerSettings, ShortcutMethod};
pub use space::StateSpace;
pub use taut::TautSettings;
pub use termination::{Progress, Termination};
pub use validity::{
    CheckCounts, Clearance, MotionValidator, NearMemo, SphereWorld, StateValidityChecker,
};
