//! # cdpr-collide
//!
//! Signed distances between a cable robot and its obstacles (docs/conventions.md, "Distances and swept bodies"), on parry3d-f64:
//!
//! - [`ObstacleShape`]: cylinder (axis end points and radius), oriented box, sphere,
//!   capsule and convex hull, built from the scene file's [`cdpr_model::Obstacle`]s with
//!   errors naming the field (`obstacles[2].cylinder.radius`), with their support points
//!   and the outline of their shadow on a plane;
//! - [`ObstacleSet`]: the obstacles under a BVH broad phase;
//! - [`Body`]: what distances are measured from — a point, a cable segment, a triangle,
//!   the platform box at a pose, a hull of points;
//! - [`Separation`]: the signed distance (negative when overlapping), the closest points
//!   and the unit direction away from the obstacle, one module per method in [`distance`];
//! - [`PlatformShape`] and [`SweptBody`]: the platform at a pose and swept between two
//!   poses (exact for a translation, conservative with a documented margin for a rotation,
//!   see [`swept`]);
//! - [`cable`]: cable segments, their swept triangles, cable–cable distances and
//!   cable–platform interference;
//! - [`Collider`]: all of it for a scene;
//! - [`Clearances`]: the least distances kept (platform–obstacle `x_lower`, cable–obstacle
//!   `D_min`, cable–cable), gathered from the scene file's one home for each.
//!
//! The API speaks nalgebra (`Vector3<f64>`, `Matrix3<f64>`, [`cdpr_model::Pose`]) in
//! metres and radians; parry's glam types stay inside this crate.
//!
//! # Example
//! ```
//! use cdpr_collide::Collider;
//! use cdpr_model::{Pose, Scene};
//! // [P1]'s S1: the 0.2 × 0.2 × 0.1 m platform box above a cylinder (z is depth).
//! let scene = Scene::from_json_str(r#"{
//!   "robot": {"name": "S1", "motion": "translational3", "gravity": [0, 0, 9.81],
//!     "platform": {"mass": 1, "com": [0, 0, 0], "box": [0.2, 0.2, 0.1]},
//!     "cables": [
//!       {"anchor": [0, 0, 0], "attachment": [-0.1, -0.1, -0.05], "t_min": 1, "t_max": 300, "ea": 1e4},
//!       {"anchor": [2, 0, 0], "attachment": [0.1, -0.1, -0.05], "t_min": 1, "t_max": 300, "ea": 1e4},
//!       {"anchor": [2, 1.5, 0], "attachment": [0.1, 0.1, -0.05], "t_min": 1, "t_max": 300, "ea": 1e4},
//!       {"anchor": [0, 1.5, 0], "attachment": [-0.1, 0.1, -0.05], "t_min": 1, "t_max": 300, "ea": 1e4}]},
//!   "obstacles": [{"cylinder": {"a": [0.5, 0.75, 0.5], "b": [1.5, 0.75, 0.5], "radius": 0.25}}],
//!   "task": {"start": [1.4, 0.75, 1.32], "goal": [1.4, 1.115, 1.0]}
//! }"#).unwrap();
//! let collider = Collider::from_scene(&scene).unwrap();
//! let start = scene.task.as_ref().unwrap().start_pose();
//! let goal = scene.task.as_ref().unwrap().goal_pose();
//! // the S1 finding, docs/conventions.md: the straight start → goal motion stays ≥ 0.27 m from the cylinder.
//! let swept = collider.platform_motion(&start, &goal).unwrap().unwrap();
//! assert!(swept.distance() > 0.27);
//! let at_start = collider.platform(&start).unwrap().unwrap();
//! assert!(at_start.distance() >= swept.distance());
//! ```
#![warn(missing_docs)]

pub mod body;
pub mod cable;
pub mod clearances;
pub mod collider;
mod convert;
pub mod distance;
pub mod error;
pub mod obstacle;
pub mod obstacle_set;
pub mod oriented;
pub mod platform;
pub mod swept;

pub use body::Body;
pub use clearances::Clearances;
pub use collider::Collider;
pub use distance::{DistanceRoutine, SegmentDistance, Separation, segment_distance};
pub use error::{CollideError, MAX_COORDINATE};
pub use obstacle::ObstacleShape;
pub use obstacle_set::{Nearest, ObstacleSet};
pub use oriented::OrientedPlatform;
pub use platform::PlatformShape;
pub use swept::{
    Subdivision, SweepOptions, SweptBody, interpolate, interpolate_rotation, rotation_angle,
    subdivision,
};
