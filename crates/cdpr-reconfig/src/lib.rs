//! # cdpr-reconfig
//!
//! Reconfiguration of a cable robot whose anchors move on rails ([P1] §IV): a
//! [`ParticleSwarm`] optimiser, generic over an [`Objective`] with a constraint
//! violation, deterministic for a seed whatever the number of threads.
#![warn(missing_docs)]

pub mod pso;

pub use pso::{Evaluation, Objective, Parallelism, ParticleSwarm, PsoError, PsoResult, StopReason};
