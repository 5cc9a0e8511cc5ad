//! The feasibility query: do tensions within the bounds balance the wrench? The inner
//! loop of workspace maps and of the reconfiguration search, so it builds no polygon.
//!
//! First the closed-form point `λ_m = Nᵀ·t_m`, `t_m = (t_min + t_max)/2`, is tried (at a
//! well-inside pose it already satisfies every bound); otherwise the dual active-set
//! method of [`crate::qp`] runs from there, which stops at the first bound system it
//! proves infeasible or at a feasible point. Any redundancy.

use crate::error::TensionError;
use crate::nullspace::NullSpace;
use crate::qp::{Inequalities, project};
use cdpr_model::{Pose, Robot};

impl NullSpace {
    /// Whether some `t` with `t_min ≤ t ≤ t_max` (within `1e-12·scale`) has `J·t + w = 0`.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Scene;
    /// use cdpr_tension::NullSpace;
    /// let scene = Scene::from_json_str(include_str!("../../../fixtures/s2_ipanema1.json")).unwrap();
    /// let pose = scene.default_pose().unwrap();
    /// assert!(NullSpace::at_pose(&scene.robot, &pose, &scene.load).unwrap().is_feasible());
    /// ```
    pub fn is_feasible(&self) -> bool {
        let r = self.redundancy();
        let m = self.cable_count();
        let tol = crate::halfplane::INSIDE_TOLERANCE * self.scale();
        let mut lambda = [0.0f64; 8];
        let mut heap = Vec::new();
        let lambda: &mut [f64] = if r <= lambda.len() {
            &mut lambda[..r]
        } else {
            heap.resize(r, 0.0);
            &mut heap
        };
        for (k, l) in lambda.iter_mut().enumerate() {
            let col = self.basis.column(k);
            *l = (0..m)
                .map(|i| col[i] * 0.5 * (self.t_min[i] + self.t_max[i]))
                .sum();
        }
        let inside = (0..m).all(|i| {
            let v: f64 = (0..r).map(|k| self.basis[(i, k)] * lambda[k]).sum();
            let (lo, hi) = self.row_bounds(i);
            v >= lo - tol && v <= hi + tol
        });
        if inside {
            return true;
        }
        let ineq = Inequalities::from_null_space(self);
        !ineq.violated_constant && project(&ineq, lambda).is_some()
    }
}

/// Whether `robot` at `pose` can balance the wrench `w` (`n` entries, N and N·m, gravity
/// included if wanted: see [`Robot::external_wrench`]) with tensions within its cables'
/// bounds.
///
/// # Errors
/// As [`NullSpace::new`] (a rank-deficient wrench matrix is an error, not `false`).
///
/// # Example
/// ```
/// use cdpr_model::Scene;
/// use cdpr_tension::is_wrench_feasible;
/// let scene = Scene::from_json_str(include_str!("../../../fixtures/s2_ipanema1.json")).unwrap();
/// let pose = scene.default_pose().unwrap();
/// let w = scene.robot.external_wrench(&pose, &scene.load);
/// assert!(is_wrench_feasible(&scene.robot, &pose, w.as_slice()).unwrap());
/// // Ten times [P2]'s load is too much for 1000 N cables.
/// assert!(!is_wrench_feasible(&scene.robot, &pose, (w * 10.0).as_slice()).unwrap());
/// ```
pub fn is_wrench_feasible(robot: &Robot, pose: &Pose, w: &[f64]) -> Result<bool, TensionError> {
    let j = robot.wrench_matrix(pose)?;
    Ok(NullSpace::with_robot_bounds(robot, &j, w, pose)?.is_feasible())
}
