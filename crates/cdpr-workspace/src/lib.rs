//! Workspace maps of cable-driven parallel robots.
//!
//! A [`Condition`] takes one pose and returns a [`Verdict`]: feasible or not, and a signed
//! margin saying how far inside (positive) or outside (negative) the pose is. The
//! conditions here are [`StaticFeasibility`] and [`WrenchFeasibility`] (margins in N) and
//! [`WrenchClosure`] (margin in N for a unit-∞-norm null vector); [`All`] is their
//! conjunction. [`PositionGrid`] maps a condition over a box of positions at a fixed
//! orientation, rayon-parallel in a deterministic order, and measures the feasible volume
//! by bisecting the feasible intervals along the x lines of the grid.
//! [`ReconfigurableWorkspace`] maps the poses some anchors in the reach boxes make
//! feasible (cdpr-reconfig's search; "proven none" only with a certificate).
#![warn(missing_docs)]

pub mod closure;
pub mod condition;
pub mod error;
pub mod lp;
pub mod map;
pub mod reconfigurable;
pub mod static_feasibility;

pub use closure::WrenchClosure;
pub use condition::{All, Condition, Verdict};
pub use error::WorkspaceError;
pub use map::{LineInterval, MapResult, PositionGrid};
pub use reconfigurable::{
    Interference, PoseOutcome, Reconfigurability, ReconfigurableMap, ReconfigurableWorkspace,
    SearchSettings,
};
pub use static_feasibility::{StaticFeasibility, WrenchFeasibility, WrenchSet};
