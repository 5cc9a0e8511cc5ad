//! The state space: the platform's reference point in a box of R³, at one orientation
//! held along the task (OMPL's `RealVectorStateSpace` with bounds, plus the orientation a
//! spatial robot carries).

use cdpr_model::{Aabb, Pose};
use nalgebra::Vector3;
use rand::Rng;

/// Positions in the box `bounds` (m), each paired with the fixed `orientation`
/// (Euler angles `(α, β, γ)`, rad, `R = Rz(γ)·Ry(β)·Rx(α)`) to make a platform pose.
///
/// # Example
/// ```
/// use cdpr_model::Aabb;
/// use cdpr_plan::StateSpace;
/// use nalgebra::Vector3;
/// let space = StateSpace::new(Aabb::new(Vector3::zeros(), Vector3::new(2.0, 1.5, 1.8)), Vector3::zeros());
/// assert!((space.max_extent() - (2.0f64 * 2.0 + 1.5 * 1.5 + 1.8 * 1.8).sqrt()).abs() < 1e-15);
/// assert!((space.volume() - 5.4).abs() < 1e-12);
/// assert!(space.contains(&Vector3::new(2.0, 0.0, 1.8)));
/// assert!(!space.contains(&Vector3::new(2.0 + 1e-9, 0.0, 1.8)));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpace {
    /// The box the reference point stays in, m.
    pub bounds: Aabb,
    /// The orientation held along the task, rad.
    pub orientation: Vector3<f64>,
}

impl StateSpace {
    /// A space over `bounds` at `orientation` (rad).
    pub fn new(bounds: Aabb, orientation: Vector3<f64>) -> Self {
        Self {
            bounds,
            orientation,
        }
    }

    /// The platform pose at position `p`.
    pub fn pose(&self, p: &Vector3<f64>) -> Pose {
        Pose::new(*p, self.orientation)
    }

    /// Euclidean distance `‖b − a‖`, m.
    pub fn distance(&self, a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
        (b - a).norm()
    }

    /// `a + s·(b − a)`.
    pub fn interpolate(&self, a: &Vector3<f64>, b: &Vector3<f64>, s: f64) -> Vector3<f64> {
        a + (b - a) * s
    }

    /// Whether `p` lies in the closed box.
    pub fn contains(&self, p: &Vector3<f64>) -> bool {
        self.bounds.contains(p, 0.0)
    }

    /// The box's diagonal `‖max − min‖`, m (OMPL's `getMaximumExtent`).
    pub fn max_extent(&self) -> f64 {
        (self.bounds.max - self.bounds.min).norm()
    }

    /// The box's volume, m³ (an upper bound on the free space's measure).
    pub fn volume(&self) -> f64 {
        let d = self.bounds.max - self.bounds.min;
        d.x * d.y * d.z
    }

    /// A point uniform in the box.
    pub fn sample_uniform<R: Rng>(&self, rng: &mut R) -> Vector3<f64> {
        let (lo, hi) = (self.bounds.min, self.bounds.max);
        Vector3::from_fn(|k, _| lo[k] + (hi[k] - lo[k]) * rng.random::<f64>())
    }

    /// A point uniform in the ball of radius `r` about `c` (rejection from its cube),
    /// then clamped to the box (docs/conventions.md, "Path planning", step 1: "clipped to the workspace bounds").
    pub fn sample_ball<R: Rng>(&self, c: &Vector3<f64>, r: f64, rng: &mut R) -> Vector3<f64> {
        loop {
            let u = Vector3::from_fn(|_, _| 2.0 * rng.random::<f64>() - 1.0);
            if u.norm_squared() <= 1.0 {
                return self.bounds.clamp(&(c + u * r));
            }
        }
    }
}
