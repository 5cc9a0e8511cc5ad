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
    /// A box whose max is not above its min.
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
    /// A condition name that does not exist.
    #[error("{field}: unknown condition `{name}` (known: static, wrench-closure)")]
    UnknownCondition {
        /// The field.
        field: String,
        /// The name given.
        name: String,
    },
    /// The wall-time budget ran out before the map was done (no partial map is returned,
    /// so a result never depends on the machine's speed).
    #[error("{field}: the time budget of {limit_s} s ran out before the map was done")]
    Budget {
        /// The field that set the budget (e.g. `--time-limit`).
        field: String,
        /// The budget, s.
        limit_s: f64,
    },
}
