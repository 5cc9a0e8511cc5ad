//! When a planner stops (OMPL's `PlannerTerminationCondition`): an iteration budget, a
//! wall-time budget, the first exact solution, and any or all of several.

use std::time::Duration;

/// How far a run has got, as a termination condition sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// Iterations done.
    pub iterations: u64,
    /// Wall time since `solve` was called.
    pub elapsed: Duration,
    /// Whether an exact solution has been found.
    pub solved: bool,
}

/// A condition to stop planning.
///
/// # Example
/// ```
/// use cdpr_plan::{Progress, Termination};
/// use std::time::Duration;
/// // The paper's rule: stop at the first solution, or after 20 000 iterations.
/// let t = Termination::Iterations(20_000).or(Termination::FirstSolution);
/// let p = Progress { iterations: 10, elapsed: Duration::ZERO, solved: false };
/// assert!(!t.should_stop(&p));
/// assert!(t.should_stop(&Progress { solved: true, ..p }));
/// assert!(t.should_stop(&Progress { iterations: 20_000, ..p }));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum Termination {
    /// Stop once this many iterations are done.
    Iterations(u64),
    /// Stop once this much wall time has passed.
    WallTime(Duration),
    /// Stop at the first exact solution.
    FirstSolution,
    /// Stop when any of these says so.
    Any(Vec<Termination>),
    /// Stop when all of these say so.
    All(Vec<Termination>),
}

impl Termination {
    /// Whether to stop now.
    pub fn should_stop(&self, p: &Progress) -> bool {
        match self {
            Self::Iterations(n) => p.iterations >= *n,
            Self::WallTime(t) => p.elapsed >= *t,
            Self::FirstSolution => p.solved,
            Self::Any(v) => v.iter().any(|t| t.should_stop(p)),
            Self::All(v) => !v.is_empty() && v.iter().all(|t| t.should_stop(p)),
        }
    }

    /// Stop when `self` or `other` says so.
    pub fn or(self, other: Termination) -> Termination {
        match self {
            Self::Any(mut v) => {
                v.push(other);
                Self::Any(v)
            }
            t => Self::Any(vec![t, other]),
        }
    }

    /// Stop when `self` and `other` both say so.
    pub fn and(self, other: Termination) -> Termination {
        match self {
            Self::All(mut v) => {
                v.push(other);
                Self::All(v)
            }
            t => Self::All(vec![t, other]),
        }
    }

    /// Whether the condition reads the clock (then a run is deterministic only up to
    /// where it stops).
    pub fn uses_wall_time(&self) -> bool {
        match self {
            Self::WallTime(_) => true,
            Self::Any(v) | Self::All(v) => v.iter().any(Self::uses_wall_time),
            _ => false,
        }
    }
}

#[cfg(test)]
mod test {
    use super::*;

    fn at(iterations: u64, ms: u64, solved: bool) -> Progress {
        Progress {
            iterations,
            elapsed: Duration::from_millis(ms),
            solved,
        }
    }

    #[test]
    fn combinations_stop_when_they_should() {
        let any = Termination::Iterations(100)
            .or(Termination::WallTime(Duration::from_millis(10)))
            .or(Termination::FirstSolution);
        assert!(matches!(&any, Termination::Any(v) if v.len() == 3));
        assert!(!any.should_stop(&at(99, 9, false)));
        assert!(any.should_stop(&at(100, 0, false)));
        assert!(any.should_stop(&at(0, 10, false)));
        assert!(any.should_stop(&at(0, 0, true)));
        assert!(any.uses_wall_time());

        // At least 50 iterations and a solution.
        let all = Termination::Iterations(50).and(Termination::FirstSolution);
        assert!(!all.should_stop(&at(60, 0, false)));
        assert!(!all.should_stop(&at(10, 0, true)));
        assert!(all.should_stop(&at(50, 0, true)));
        assert!(!all.uses_wall_time());
        // An empty conjunction never stops on its own; an empty disjunction neither.
        assert!(!Termination::All(vec![]).should_stop(&at(u64::MAX, u64::MAX, true)));
        assert!(!Termination::Any(vec![]).should_stop(&at(u64::MAX, u64::MAX, true)));
    }
}
