//! # cdpr-tension
//!
//! Tension distribution of cable-driven parallel robots (docs/conventions.md, "Tension distribution"): every tension vector
//! that balances the external wrench is `t = t_p + N·λ` (\[P2\] eq. 26), and the bounds
//! `t_min ≤ t ≤ t_max` carve a convex set out of λ-space (\[P2\] eq. 29).
//!
//! - [`TensionProblem`]: `J`, `w`, the bounds and the [`NullSpace`] (`t_p = J⁺·(−w)` and
//!   an orthonormal `N` from one QR of `Jᵀ`); the solvers are its methods, one module
//!   each:
//! - [`interval`] for `r = 1`; the [`halfplane`]s and the tension [`polygon`] for `r = 2`
//!   (\[P2\]'s pairwise intersections with Graham's scan, and half-plane clipping), with
//!   its area, centroid and centroid-line chords;
//! - [`qp`]: `min ‖t − t_ref‖²` for any `r` by an exact dual active-set method;
//!   [`closed_form`]: the (improved) closed-form methods; [`lp`]: minimum sum;
//! - [`feasibility`]: the cheap yes/no queries [`TensionProblem::is_feasible`] and
//!   [`is_wrench_feasible`]; [`free_tensions`]: the balancing tensions as an affine
//!   function of `r` free ones, on the stack ([`FreeTensions`], for margin LPs);
//! - [`policy`]: the [`Method`]s and [`Policy`]s; [`distribution`]:
//!   [`TensionProblem::distribute`], returning a [`Distribution`]; [`pose_centroid`]:
//!   the centroid distribution straight from a pose, on the stack
//!   ([`centroid_tensions_at_pose`], the same numbers without building the problem).
//!
//! Forces in newtons, moments in newton-metres; λ has the unit of tension (N) because
//! `N` is orthonormal.
//!
//! # Example
//! ```
//! use cdpr_model::{Cable, Load, MotionPattern, Platform, Pose, Robot};
//! use cdpr_tension::{Method, Policy, TensionProblem};
//! use nalgebra::Vector3;
//! // An IPAnema-like robot: eight cables from the corners of a 4 × 3 × 2 m frame to a
//! // 12 cm platform, tensions 10 … 1000 N, under [P2]'s load at [P2]'s pose.
//! let corner = |k: usize| ([-1.0, 1.0, 1.0, -1.0][k % 4], [1.0, 1.0, -1.0, -1.0][k % 4]);
//! let cables = (0..8)
//!     .map(|k| {
//!         let (x, y) = corner(k);
//!         Cable::new(
//!             Vector3::new(2.0 * x, 1.5 * y, if k < 4 { 2.0 } else { 0.0 }),
//!             Vector3::new(0.06 * x, 0.06 * y, 0.0),
//!             10.0,
//!             1000.0,
//!         )
//!         .with_ea(1e5)
//!     })
//!     .collect();
//! let robot = Robot::new(
//!     "IPAnema-like",
//!     MotionPattern::Spatial6,
//!     Platform::new(1.0, Vector3::zeros()),
//!     cables,
//! );
//! let load = Load { force: Vector3::new(300.0, 300.0, 300.0), moment: Vector3::new(10.0, 10.0, 10.0) };
//! let d5 = 5f64.to_radians();
//! let pose = Pose::from_array([0.1, 0.1, 0.8, d5, d5, d5]);
//! let problem = TensionProblem::at_pose(&robot, &pose, &load).unwrap();
//! assert_eq!(problem.redundancy(), 2);
//! let d = problem.distribute(Method::Clip, Some(Policy::Centroid)).unwrap();
//! assert!(d.polygon.as_ref().unwrap().vertices.len() >= 3);
//! let t = d.tensions.unwrap();
//! // Equilibrium J·t + w = 0, within the bounds.
//! let residual = d.problem.wrench_matrix().apply(&t).unwrap() + d.problem.wrench();
//! assert!(residual.norm() < 1e-9);
//! assert!(t.iter().all(|&ti| (10.0..=1000.0).contains(&ti)));
//! ```
#![warn(missing_docs)]

pub mod closed_form;
pub mod distribution;
pub mod error;
pub mod feasibility;
pub mod free_tensions;
pub mod halfplane;
pub mod interval;
pub mod lp;
pub mod nullspace;
mod num;
pub mod policy;
pub mod polygon;
pub mod pose_centroid;
pub mod problem;
pub mod qp;
mod scratch;

pub use distribution::{ACTIVE_TOLERANCE, ActiveBound, Distribution};
pub use error::TensionError;
pub use feasibility::{is_feasible_at_pose, is_wrench_feasible};
pub use free_tensions::FreeTensions;
pub use halfplane::{HalfPlane, HalfPlanes};
pub use interval::Interval;
pub use lp::{LpSolution, LpSolver};
pub use nullspace::NullSpace;
pub use policy::{Method, Policy};
pub use polygon::{Chord, Polygon};
pub use pose_centroid::centroid_tensions_at_pose;
pub use problem::{Bound, INSIDE_TOLERANCE, TensionProblem};
pub use qp::QpSolution;
