//! The planning problem (OMPL's `ProblemDefinition`): a start, a goal and the goal region's
//! radius; the objective is the path length.

use nalgebra::Vector3;

/// Start and goal positions of the platform's reference point (m) and the goal threshold
/// `r_g` (m): a node closer than `r_g` to the goal is connected to it.
///
/// # Example
/// ```
/// use cdpr_plan::ProblemDefinition;
/// use nalgebra::Vector3;
/// let p = ProblemDefinition::new(Vector3::new(1.0, 0.75, 0.15), Vector3::new(1.0, 0.75, 1.0), 0.02);
/// assert!(p.in_goal_region(&Vector3::new(1.0, 0.76, 1.0)));
/// assert!(!p.in_goal_region(&Vector3::new(1.0, 0.77, 1.0)));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ProblemDefinition {
    /// Start, m.
    pub start: Vector3<f64>,
    /// Goal, m.
    pub goal: Vector3<f64>,
    /// Goal threshold `r_g`, m.
    pub goal_radius: f64,
}

impl ProblemDefinition {
    /// A problem from its parts.
    pub fn new(start: Vector3<f64>, goal: Vector3<f64>, goal_radius: f64) -> Self {
        Self {
            start,
            goal,
            goal_radius,
        }
    }

    /// Whether `p` is within the goal threshold: `‖p − goal‖ < r_g`.
    pub fn in_goal_region(&self, p: &Vector3<f64>) -> bool {
        (p - self.goal).norm() < self.goal_radius
    }
}
