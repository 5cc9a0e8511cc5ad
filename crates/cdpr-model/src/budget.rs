//! A wall-time budget: how long a long computation (planning, a run, a workspace scan)
//! may take before it stops with a clear message. Ranges alone do not bound time — a
//! valid scene can still ask for a long search — so every entry point that searches
//! takes one (`planner.time_limit`, `--time-limit`; default [`DEFAULT_TIME_LIMIT`] s).

use crate::limits::Limit;
use std::time::{Duration, Instant};

/// The default budget, s.
pub const DEFAULT_TIME_LIMIT: f64 = 10.0;

/// The valid range of a time limit, s: a millisecond to a day.
pub const TIME_LIMIT: Limit = Limit {
    min: 1e-3,
    max: 86_400.0,
    unit: "s",
};

/// A wall-time budget started at a known instant.
///
/// # Example
/// ```
/// use cdpr_model::budget::Budget;
/// use std::time::Duration;
/// let b = Budget::new(Duration::from_secs(10));
/// assert!(!b.exceeded());
/// assert!(b.remaining() <= Duration::from_secs(10));
/// let spent = Budget::new(Duration::ZERO);
/// assert!(spent.exceeded());
/// assert_eq!(spent.remaining(), Duration::ZERO);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Budget {
    start: Instant,
    limit: Duration,
}

impl Budget {
    /// A budget of `limit` starting now.
    pub fn new(limit: Duration) -> Self {
        Self {
            start: Instant::now(),
            limit,
        }
    }

    /// A budget of `seconds` starting now (a value outside [`TIME_LIMIT`] is clamped to
    /// it; validate it first with [`crate::limits::check_range`] to report it instead).
    ///
    /// # Example
    /// ```
    /// use cdpr_model::budget::Budget;
    /// assert_eq!(Budget::from_secs(2.5).limit().as_millis(), 2500);
    /// ```
    pub fn from_secs(seconds: f64) -> Self {
        let s = if seconds.is_nan() {
            DEFAULT_TIME_LIMIT
        } else {
            seconds.clamp(TIME_LIMIT.min, TIME_LIMIT.max)
        };
        Self::new(Duration::from_secs_f64(s))
    }

    /// The whole budget.
    pub fn limit(&self) -> Duration {
        self.limit
    }

    /// Time spent since the start.
    pub fn elapsed(&self) -> Duration {
        self.start.elapsed()
    }

    /// Time left, zero once spent.
    pub fn remaining(&self) -> Duration {
        self.limit.saturating_sub(self.elapsed())
    }

    /// Whether the budget is spent.
    pub fn exceeded(&self) -> bool {
        self.elapsed() >= self.limit
    }
}
