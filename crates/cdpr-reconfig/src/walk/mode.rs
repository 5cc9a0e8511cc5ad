//! How the walk chooses anchors when the trigger fires ([`Mode`]) and the look-ahead's
//! valid horizons ([`HORIZON`]).

use serde::Serialize;

/// How anchors are chosen when the trigger fires.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(tag = "mode", rename_all = "snake_case")]
pub enum Mode {
    /// \[P1\]: the best `Σt / ‖K‖` for the segment that triggered.
    #[default]
    Paper,
    /// Anchors valid for as many following segments as possible (up to `horizon`), then
    /// the best `Σt / ‖K‖`.
    LookAhead {
        /// How many following segments are counted at most.
        horizon: usize,
    },
}

/// The valid look-ahead horizons of [`Mode::LookAhead`], in segments: at least one (a
/// horizon of none would be [`Mode::Paper`] under another name), at most 100 000 (more
/// than any discretised path of a scene holds; a longer horizon counts the same segments).
/// `cdpr run --horizon` and Python's `run(horizon=…)` refuse values outside it.
///
/// ```
/// use cdpr_reconfig::walk::HORIZON;
/// assert!(HORIZON.contains(&40) && !HORIZON.contains(&0) && !HORIZON.contains(&100_001));
/// ```
pub const HORIZON: std::ops::RangeInclusive<usize> = 1..=100_000;
