//! # cdpr-tension
//!
//! Tension distribution of cable-driven parallel robots (docs/conventions.md, "Tension distribution"): every tension vector
//! that balances the external wrench is `t = t_p + N·λ` (\[P2\] eq. 26), and the bounds
//! `t_min ≤ t ≤ t_max` carve a convex set out of λ-space (\[P2\] eq. 29).
//!
//! - [`NullSpace`]: `t_p = J⁺·(−w)` and an orthonormal `N` from one QR of `Jᵀ`;
//! - [`interval`] for `r = 1`, the tension [`polygon`] for `r = 2` (\[P2\]'s pairwise
//!   intersections with Graham's scan, and half-plane clipping), its [`centroid`] and
//!   centroid-line chords;
//! - [`qp`]: `min ‖t − t_ref‖²` for any `r` by an exact dual active-set method, and the
//!   (improved) closed-form methods; [`lp`]: minimum sum;
//! - [`feasibility`]: the cheap yes/no query [`is_wrench_feasible`];
//! - [`policy`]: [`distribute`] with a [`Method`] and a [`Policy`], returning a
//!   [`Distribution`].
//!
//! Forces in newtons, moments in newton-metres; λ has the unit of tension (N) because
//! `N` is orthonormal.
//!
//! # Example
//! ```
//! use cdpr_model::Scene;
//! use cdpr_tension::{distribute_at, Method, Policy};
//! let scene = Scene::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
//! let pose = scene.default_pose().unwrap();
//! let d = distribute_at(&scene.robot, &pose, &scene.load, Method::Clip, Some(Policy::Centroid)).unwrap();
//! let t = d.tensions.unwrap();
//! // Equilibrium J·t + w = 0.
//! let residual = d.null_space.wrench_matrix.apply(&t).unwrap() + &d.null_space.wrench;
//! assert!(residual.norm() < 1e-9);
//! ```
#![warn(missing_docs)]

pub mod centroid;
pub mod error;
pub mod feasibility;
pub mod halfplane;
pub mod interval;
pub mod lp;
pub mod nullspace;
pub mod policy;
pub mod polygon;
pub mod qp;
mod scratch;

pub use centroid::Chord;
pub use error::TensionError;
pub use feasibility::is_wrench_feasible;
pub use halfplane::{Bound, HalfPlane, HalfPlanes};
pub use interval::Interval;
pub use lp::LpSolution;
pub use nullspace::NullSpace;
pub use policy::{ActiveBound, Distribution, Method, Policy, distribute, distribute_at};
pub use polygon::{Polygon, PolygonMethod};
pub use qp::QpSolution;
