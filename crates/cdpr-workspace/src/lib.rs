//! Workspace maps of cable-driven parallel robots.
//!
//! A [`Condition`] takes one pose and returns a [`Verdict`]: feasible or not, and a signed
//! margin saying how far inside (positive) or outside (negative) the pose is. The
//! conditions here are [`StaticFeasibility`] and [`WrenchFeasibility`] (margins in N),
//! [`WrenchClosure`] (margin in N for a unit-∞-norm null vector), [`Interference`]
//! (margin in m) and [`StiffnessCondition`] (margin in N/m); [`All`] is their conjunction,
//! and [`TotalOrientation`] holds a condition at every orientation of a set.
//! [`PositionGrid`] maps a condition over a box of positions at a fixed orientation,
//! rayon-parallel in a deterministic order, and measures the feasible volume by bracketing
//! the ends of the feasible intervals along the x lines of the grid (ITP method); [`scan`] maps several conditions
//! at once within a wall-time budget; [`ConditionSet`] builds the conditions from their names. [`WorkspaceSettings`] is the scene file's
//! `workspace_analysis` section.
//! [`ReconfigurableWorkspace`] maps the poses some anchors in the reach boxes make
//! feasible (cdpr-reconfig's search; "proven none" only with a certificate).
#![warn(missing_docs)]

pub mod closure;
pub mod condition;
pub mod condition_set;
pub mod error;
pub mod interference;
pub mod lp;
pub mod map;
pub mod orientation;
pub mod reconfigurable;
pub mod scan;
pub mod settings;
mod simplex;
pub mod static_feasibility;
pub mod stiffness;

pub use closure::WrenchClosure;
pub use condition::{All, Condition, Verdict};
pub use condition_set::{ConditionInputs, ConditionSet};
pub use error::WorkspaceError;
pub use interference::Interference;
pub use map::{LineInterval, MapResult, PositionGrid};
pub use orientation::{OrientationSet, TotalOrientation};
pub use reconfigurable::{
    PoseOutcome, Reconfigurability, ReconfigurableMap, ReconfigurableWorkspace, SearchSettings,
};
pub use scan::{ConditionMap, Scan};
pub use settings::{ConditionName, MapKind, WorkspaceSettings};
pub use static_feasibility::{StaticFeasibility, WrenchFeasibility, WrenchSet};
pub use stiffness::StiffnessCondition;
