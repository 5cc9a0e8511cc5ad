//! Errors of the workspace layer, each naming the field at fault.

use thiserror::Error;

/// Why a workspace query could not be set up.
#[derive(Debug, Error, PartialEq)]
pub enum WorkspaceError {
    /// A grid with zero cells along an axis.
    #[error("{field}: a grid needs at least one cell along each axis, got {value}")]
    EmptyGrid {
        /// The field (e.g. `grid[1]`).
        field: String,
        /// The value given.
        value: usize,
    },
    /// A number that is not finite.
    #[error("{field}: not a finite number")]
    NonFinite {
        /// The field (e.g. `wrench_set.vertices[2][0]`).
        field: String,
    },
    /// An orientation grid's range whose max is below its min (or differs from it for a
    /// count of 1).
    #[error("{field}: max must exceed min along each axis")]
    EmptyBox {
        /// The field.
        field: String,
    },
    /// A wrench of the wrong length.
    #[error("{field}: expected {expected} entries, got {got}")]
    Length {
        /// The field.
        field: String,
        /// Entries expected (the robot's DOF).
        expected: usize,
        /// Entries given.
        got: usize,
    },
    /// A wrench set given as a list of vertices with no vertex (it would make every pose
    /// wrench-feasible: the least margin over no vertex is no constraint at all).
    #[error("{field}: a wrench set needs at least one vertex, got none")]
    NoVertices {
        /// The field (`wrench_set.vertices`).
        field: String,
    },
    /// A number, point or box the model's checks refuse (out of its range, not finite, a
    /// box with `min > max`), as the scene file's own fields are checked; the message
    /// names the field (`box.min[0]`, `orientation[2]`).
    #[error(transparent)]
    Model(#[from] cdpr_model::ModelError),
    /// A condition name that does not exist.
    #[error(
        "{field}: unknown condition `{name}` (known: {known})",
        known = crate::settings::ConditionName::names()
    )]
    UnknownCondition {
        /// The field.
        field: String,
        /// The name given.
        name: String,
    },
    /// A condition asked for without what it is built from.
    #[error("{field}: {condition} needs {what}")]
    ConditionNeeds {
        /// The field naming the condition (e.g. `conditions[1]`).
        field: String,
        /// The condition.
        condition: crate::settings::ConditionName,
        /// What it lacks (`a wrench set`, `` `robot.cables[1].ea` ``).
        what: String,
    },
    /// More poses or orientations than a map may hold.
    #[error("{field}: {count} entries, more than the {max} a map may hold")]
    TooMany {
        /// The field.
        field: String,
        /// Entries asked for.
        count: usize,
        /// The most allowed.
        max: usize,
    },
    /// The wall-time budget ran out before a map was complete (nothing of it is kept).
    #[error(
        "time limit of {seconds} s reached before {part} was complete (--time-limit, workspace_analysis.time_limit); use a coarser grid, fewer orientations or wrench vertices, or a longer limit"
    )]
    TimeLimit {
        /// The budget, s (the whole command's: one budget covers every part of it).
        seconds: f64,
        /// What was cut short: [`TIME_LIMIT_MAP`], [`TIME_LIMIT_VOLUME`] or
        /// [`TIME_LIMIT_RECONFIGURABLE`].
        part: &'static str,
    },
}

/// [`WorkspaceError::TimeLimit`]'s part: the verdicts at the poses of the map.
pub const TIME_LIMIT_MAP: &str = "the map";
/// [`WorkspaceError::TimeLimit`]'s part: the ray bisection of the map's boundaries (its
/// volume), after every pose's verdict.
pub const TIME_LIMIT_VOLUME: &str = "the map's volume (the bisection of its boundaries)";
/// [`WorkspaceError::TimeLimit`]'s part: the reconfigurable map
/// ([`crate::ReconfigurableWorkspace::map`]).
pub const TIME_LIMIT_RECONFIGURABLE: &str = "the reconfigurable map";

/// `count ≤ max`, else [`WorkspaceError::TooMany`] naming `field`.
pub(crate) fn at_most(field: &str, count: usize, max: usize) -> Result<(), WorkspaceError> {
    if count > max {
        return Err(WorkspaceError::TooMany {
            field: field.into(),
            count,
            max,
        });
    }
    Ok(())
}
