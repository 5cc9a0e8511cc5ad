//! The `Planner` interface (OMPL's `ob::Planner`) and what a run reports.

use crate::path::Path;
use crate::termination::Termination;
use std::time::Duration;

/// The outcome of [`Planner::solve`] (OMPL's `PlannerStatus`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlannerStatus {
    /// The start state is invalid (in collision, closer than `x_lower` to an obstacle, or
    /// outside the workspace); nothing was planned.
    InvalidStart,
    /// The goal state is invalid; nothing was planned.
    InvalidGoal,
    /// The termination condition stopped the run before any node came within the goal
    /// threshold. `approximate`: [`Planner::solution`] gives the path to the node nearest
    /// to the goal (false when the tree is only its root).
    Timeout {
        /// Whether an approximate path is available.
        approximate: bool,
    },
    /// A node came within the goal threshold but no valid edge joined the goal itself:
    /// the path ends within `r_g` of the goal.
    ApproximateSolution,
    /// The path ends at the goal.
    ExactSolution,
}

impl PlannerStatus {
    /// The status as a snake-case word (`"exact_solution"`, `"timeout"`, …).
    ///
    /// # Example
    /// ```
    /// use cdpr_plan::PlannerStatus;
    /// assert_eq!(PlannerStatus::Timeout { approximate: true }.name(), "timeout");
    /// assert_eq!(PlannerStatus::ExactSolution.name(), "exact_solution");
    /// ```
    pub fn name(&self) -> &'static str {
        match self {
            Self::InvalidStart => "invalid_start",
            Self::InvalidGoal => "invalid_goal",
            Self::Timeout { .. } => "timeout",
            Self::ApproximateSolution => "approximate_solution",
            Self::ExactSolution => "exact_solution",
        }
    }

    /// Whether the path ends at the goal.
    pub fn is_exact(&self) -> bool {
        matches!(self, Self::ExactSolution)
    }
}

/// Counters of a run.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PlannerStats {
    /// Iterations done (one sample each).
    pub iterations: u64,
    /// Nodes in the tree, the root and the goal included.
    pub tree_size: usize,
    /// The iteration at which the goal was first joined.
    pub first_solution_iteration: Option<u64>,
    /// Wall time to the first solution, summed over `solve` calls.
    pub first_solution_time: Option<Duration>,
    /// `(iteration, cost)` each time the best path to the goal got cheaper (anytime mode
    /// reports cost against iterations with it).
    pub cost_history: Vec<(u64, f64)>,
    /// Iterations whose node was not expanded: the potential field blocked it (`ρ ≤
    /// x_lower`) or its forces cancelled.
    pub blocked: u64,
    /// Iterations whose new node had no valid edge from any neighbour.
    pub rejected: u64,
    /// Iterations whose new node coincided with an existing one (within
    /// [`crate::rrt_star::DUPLICATE_DISTANCE`]) and was dropped.
    pub duplicates: u64,
    /// Iterations that took a plain RRT\* step (`uniform_share`).
    pub uniform_steps: u64,
    /// Field steps in each band regime: free, attraction, repulsion.
    pub regimes: [u64; 3],
    /// Rewirings done.
    pub rewires: u64,
    /// Wall time spent in `solve`, summed over calls.
    pub elapsed: Duration,
}

/// A sampling-based planner.
pub trait Planner {
    /// Plans until `termination` says stop; may be called again to continue (anytime).
    /// The condition is checked before every iteration, so an iteration or wall-time
    /// budget is kept to within one iteration. A condition that never holds
    /// ([`Termination::FirstSolution`] alone on a problem without a solution) runs forever:
    /// combine it with a budget, as [`crate::termination_for`] does.
    fn solve(&mut self, termination: &Termination) -> PlannerStatus;
    /// The best path found: to the goal if reached, else to the node nearest to it;
    /// `None` before `solve` or when the tree is only its root.
    fn solution(&self) -> Option<Path>;
    /// The run's counters.
    fn stats(&self) -> &PlannerStats;
    /// The planner's name (`"rrt_star_apf"`, `"rrt_star"`).
    fn name(&self) -> &'static str;
}
