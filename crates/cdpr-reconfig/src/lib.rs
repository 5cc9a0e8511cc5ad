//! # cdpr-reconfig
//!
//! Reconfiguration of a cable robot whose anchors move on rails ([P1] §IV):
//!
//! - [`pso`]: a [`ParticleSwarm`] optimiser, generic over an [`Objective`] with a
//!   constraint violation, deterministic for a seed whatever the number of threads;
//! - [`problem`]: one segment's constraints and objective `Σt / ‖K‖`
//!   ([`SegmentProblem`]);
//! - [`walk`]: the trigger walk along a discretised path, in [P1]'s mode or looking ahead.
#![warn(missing_docs)]

pub mod error;
pub mod problem;
pub mod pso;
pub mod walk;

pub use error::{ReconfigError, Unsolvable};
pub use problem::{Assessment, Constraint, Margin, Reachable, SegmentProblem};
pub use pso::{Evaluation, Objective, Parallelism, ParticleSwarm, PsoError, PsoResult, StopReason};
pub use walk::{Context, Mode, Search, Segment, Walk};
