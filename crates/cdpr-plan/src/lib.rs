//! # cdpr-plan
//!
//! Path planning for a cable robot's platform among obstacles (SPEC §4): \[P1\]'s
//! **RRT\*-APF** — RRT\* whose step follows an artificial potential field inside a safe
//! band of platform–obstacle distance — and a plain **RRT\*** baseline, with greedy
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
//! The planners are generic over the checker: [`SphereWorld`] is an analytic one (a ball
//! among spheres) for tests; [`CdprChecker`] is the robot's, on `cdpr-collide`: the
//! platform box's exact signed distance to the obstacle set must be `≥ x_lower` and its
//! reference point inside the workspace. Nearest and radius queries use a k-d forest
//! ([`NearestIndex`]); randomness is one seeded `ChaCha8Rng`, so a seed gives the same path
//! bit for bit.
//!
//! # Example
//! ```
//! use cdpr_model::Scene;
//! use cdpr_plan::{PlannerStatus, plan_scene};
//! let scene = Scene::from_json_str(include_str!("../../../fixtures/s3_blocked.json")).unwrap();
//! let report = plan_scene(&scene, None, None).unwrap();
//! assert_eq!(report.status, PlannerStatus::ExactSolution);
//! let path = report.path.unwrap();
//! // The straight line (0.85 m) runs through the cylinder: the path goes around it.
//! assert!(path.length() > 0.85);
//! assert!(report.min_clearance.unwrap() >= scene.planner_config().band[0] - 1e-9);
//! ```
#![warn(missing_docs)]

pub mod apf;
pub mod checker;
pub mod error;
pub mod nearest;
pub mod path;
pub mod planner;
pub mod problem;
pub mod rrt_star;
pub mod scene_plan;
pub mod space;
pub mod taut;
pub mod termination;
pub mod validity;

pub use apf::{ApfParams, BandRegime};
pub use checker::{CdprChecker, space_of};
pub use error::PlanError;
pub use nearest::NearestIndex;
pub use path::{Path, to_arrays};
pub use planner::{Planner, PlannerStats, PlannerStatus};
pub use problem::ProblemDefinition;
pub use rrt_star::{RrtStar, RrtStarSettings, Variant};
pub use scene_plan::{
    CLEARANCE_RESOLUTION, PlanReport, plan_scene, planner_for, run_planner, shorten,
    termination_for,
};
pub use space::StateSpace;
pub use taut::TautSettings;
pub use termination::{Progress, Termination};
pub use validity::{CheckCounts, Clearance, MotionValidator, SphereWorld, StateValidityChecker};
