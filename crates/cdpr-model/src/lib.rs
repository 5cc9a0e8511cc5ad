//! # cdpr-model
//!
//! The foundation of **cdpr**: the geometry and statics of a cable-driven parallel robot.
//!
//! - [`Robot`], [`Cable`], [`Platform`] (mass, centre of mass, inertia tensor, box) and the
//!   three [`MotionPattern`]s;
//! - the cable model [`Cable::at`] → [`CableGeometry`]: exit point, attachment point, free
//!   [`Span`], length, direction and the derivative of the length, written once;
//! - [`Pose`] with Euler angles, `R = Rz(γ)·Ry(β)·Rx(α)`; the [`MotionState`] (pose,
//!   [`Twist`], [`Acceleration`], world frame) and a [`Trajectory`] of states in time;
//! - [`Kinematics`]: attachment points, cable lengths and unit vectors at a pose;
//! - the wrench matrix [`WrenchMatrix`] `J` and the external wrench (gravity and load, a
//!   function of the motion state; [`external`]), with equilibrium `J·t + w = 0`;
//! - the stiffness [`Stiffness`] `K = K₁ + K₂` in twist and Euler coordinates, its scalar
//!   [`StiffnessMeasure`]s and the pose change `δS = K⁻¹·δw`;
//! - the [`Scene`]: the robot and its world (load, obstacles, workspace, task, named
//!   poses) as a scene file gives them, with errors that name the field at fault.
//!
//! Units are SI throughout: metres, newtons, radians (degrees only in scene fields ending
//! in `_deg`).
//!
//! # Example
//! ```
//! use cdpr_model::{Load, Pose, Scene};
//! // [P1]'s S1 robot: four cables from the corners of a 2 × 1.5 m frame (z is depth).
//! let scene = Scene::from_json_str(r#"{
//!   "robot": {"name": "S1", "motion": "translational3", "gravity": [0, 0, 9.81],
//!     "platform": {"mass": 1, "com": [0, 0, 0], "box": [0.2, 0.2, 0.1]},
//!     "cables": [
//!       {"anchor": [0, 0, 0], "attachment": [-0.1, -0.1, -0.05], "t_min": 1, "t_max": 300, "ea": 1e4},
//!       {"anchor": [2, 0, 0], "attachment": [0.1, -0.1, -0.05], "t_min": 1, "t_max": 300, "ea": 1e4},
//!       {"anchor": [2, 1.5, 0], "attachment": [0.1, 0.1, -0.05], "t_min": 1, "t_max": 300, "ea": 1e4},
//!       {"anchor": [0, 1.5, 0], "attachment": [-0.1, 0.1, -0.05], "t_min": 1, "t_max": 300, "ea": 1e4}]}
//! }"#).unwrap();
//! let robot = &scene.robot;
//! let pose = Pose::from_position(nalgebra::Vector3::new(1.0, 0.75, 1.0));
//! let j = robot.wrench_matrix(&pose).unwrap();
//! let w = robot.external_wrench(&pose, &Load::default());
//! // Centred below a symmetric frame, equal tensions hold the weight.
//! let t = nalgebra::DVector::from_element(4, 1.0);
//! let jt = j.apply(&t).unwrap();
//! let scale = -w[2] / jt[2];
//! let residual = j.apply(&(t * scale)).unwrap() + &w;
//! assert!(residual.norm() < 1e-12);
//! ```
#![warn(missing_docs)]

/// The README's Rust example, compiled and run as a doctest so it cannot go stale.
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
pub struct ReadmeDoctest;

pub mod arrays;
pub mod budget;
pub mod cable;
pub mod check;
pub mod error;
pub mod examples;
pub mod external;
pub mod forward;
pub mod kinematics;
pub mod limits;
pub mod motion;
pub mod obstacle;
pub mod platform;
pub mod pose;
pub mod robot;
pub mod scene;
pub mod state;
pub mod stiffness;
pub mod task;
pub mod trajectory;
pub mod unbounded;
pub mod wrench;

pub use cable::{CableGeometry, Span};
pub use error::ModelError;
pub use external::Load;
pub use kinematics::Kinematics;
pub use motion::MotionPattern;
pub use obstacle::{CapsuleSpec, ConvexSpec, CuboidSpec, CylinderSpec, Obstacle, SphereSpec};
pub use platform::Platform;
pub use pose::Pose;
pub use robot::{Aabb, Cable, Robot};
pub use scene::{Scene, SceneError};
pub use state::{Acceleration, MotionState, Twist};
pub use stiffness::{CableLength, Stiffness, StiffnessMeasure};
pub use task::{NamedPose, Task};
pub use trajectory::{Trajectory, TrajectorySample};
pub use wrench::WrenchMatrix;
