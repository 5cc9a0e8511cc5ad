//! # cdpr-reconfig
//!
//! Reconfiguration of a cable robot whose anchors move on rails (\[P1\] §IV):
//!
//! - [`pso`]: a [`ParticleSwarm`] optimiser, generic over an [`Objective`] with a
//!   constraint violation, deterministic for a seed whatever the number of threads;
//! - [`problem`]: one segment's constraints and objective `Σt / ‖K‖`
//!   ([`SegmentProblem`]);
//! - [`walk`]: the trigger walk along a discretised path, in \[P1\]'s mode or looking ahead;
//! - [`pipeline`]: plan, shortcut, discretise, walk: [`run_scene`], as `cdpr run`;
//! - [`cable_aware`]: beyond \[P1\], a planner checker that keeps every cable reachable;
//! - [`settings`]: the scene file's `reconfig` section, [`ReconfigSettings`].
//! - [`margins`]: every constraint's margin on a served segment ([`margins::SegmentMargins`]).
//! - [`tension_margin`]: the tension constraint's margin and least bound violation.
//! - [`reach`]: the lattice of candidate anchors over a reach box.
//! - [`certify`]: a proof that no anchor in a reach box keeps one cable `D_min` clear
//!   ([`certify::certify_no_anchor`]), or an anchor that does.
#![warn(missing_docs)]

pub mod cable_aware;
pub mod certify;
pub mod error;
pub mod margins;
pub mod pipeline;
pub mod problem;
pub mod pso;
pub mod reach;
pub mod settings;
pub mod tension_margin;
pub mod walk;

pub use error::{ReconfigError, Unsolvable};
pub use pipeline::{Run, RunError, cable_aware_planner, plan_for_run, plan_with_cables, run_scene};
pub use problem::{Assessment, Constraint, Margin, Reachable, SegmentProblem};
pub use pso::{Evaluation, Objective, Parallelism, ParticleSwarm, PsoError, PsoResult, StopReason};
pub use settings::ReconfigSettings;
pub use walk::{Context, Mode, Search, Segment, Walk};
