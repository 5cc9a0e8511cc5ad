//! The `Planner` interface (OMPL's `ob::Planner`) and what a run reports.

use crate::path::Path;
use crate::problem::ProblemDefinition;
use crate::settings::PlannerSettings;
use crate::space::StateSpace;
use crate::termination::Termination;
use crate::validity::{MotionValidator, StateValidityChecker};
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
    /// Nodes in the tree (RRT-Connect: in both trees), the roots and the goal included.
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
    /// Iterations whose new node had no valid edge from any neighbour (RRT-Connect: whose
    /// extension toward the sample was trapped).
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

/// A sampling-based planner over a checker (OMPL's `ob::Planner`): what
/// [`crate::run_planner`], the class choice ([`crate::class_choice`]) and the success
/// rate ([`crate::success`]) run, whatever the algorithm. Implementors: [`crate::RrtStar`]
/// (RRT\*-APF and RRT\*), [`crate::RrtConnect`], and [`crate::AnyPlanner`], the one a
/// scene's `planner.algorithm` names.
///
/// # Example
/// ```
/// use cdpr_model::Aabb;
/// use cdpr_plan::*;
/// use nalgebra::Vector3;
/// // Any planner, by the trait alone: solve, then the path's ends.
/// fn ends<P: Planner>(planner: &mut P) -> Option<(Vector3<f64>, Vector3<f64>)> {
///     planner.solve(&Termination::Iterations(5000).or(Termination::FirstSolution));
///     let path = planner.solution()?;
///     Some((path.waypoints[0], *path.waypoints.last()?))
/// }
/// let ws = Aabb::new(Vector3::zeros(), Vector3::repeat(1.0));
/// let world = SphereWorld::new(ws.clone(), vec![(Vector3::repeat(0.5), 0.2)], 0.05, 0.01);
/// let problem = ProblemDefinition::new(Vector3::new(0.5, 0.5, 0.1), Vector3::new(0.5, 0.5, 0.9), 0.02);
/// for algorithm in PlannerAlgorithm::ALL {
///     let settings = PlannerSettings::default().with_algorithm(algorithm).with_step(0.05);
///     let space = StateSpace::new(ws.clone(), Vector3::zeros());
///     let mut planner = AnyPlanner::new(space, world.clone(), problem.clone(), settings);
///     assert_eq!(ends(&mut planner), Some((problem.start, problem.goal)), "{}", algorithm.name());
/// }
/// ```
pub trait Planner {
    /// The validity and motion checker it plans with.
    type Checker: StateValidityChecker + MotionValidator;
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
    /// The planner's name (`"rrt_star_apf"`, `"rrt_star"`, `"rrt_connect"`).
    fn name(&self) -> &'static str;
    /// The checker.
    fn checker(&self) -> &Self::Checker;
    /// The state space it samples.
    fn space(&self) -> &StateSpace;
    /// The problem.
    fn problem(&self) -> &ProblemDefinition;
    /// The settings planned with, the lengths the scene leaves out filled in
    /// ([`PlannerSettings::resolved_for`]): what [`crate::run_planner`] reads for the
    /// termination, the shortening and the class choice.
    fn settings(&self) -> &PlannerSettings;
}
