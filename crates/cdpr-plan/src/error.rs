//! Why a plan could not be set up.

use cdpr_collide::CollideError;

/// Errors of `cdpr-plan` (a planner that runs and finds no path is not an error: see
/// [`crate::PlannerStatus`]).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PlanError {
    /// The scene lacks a section planning needs.
    #[error("{field}: absent, and planning needs it")]
    Missing {
        /// The missing top-level field (`workspace`, `task`).
        field: &'static str,
    },
    /// The collision layer rejected an obstacle or the platform.
    #[error(transparent)]
    Collide(#[from] CollideError),
}
