//! Stiffness: the least eigenvalue of `K = K₁ + K₂` at the scene's tension policy above a
//! threshold.
//!
//! At a pose the tensions are those the scene's tension policy chooses
//! (`reconfig.tension_policy`, solved by the method the reconfiguration uses for it,
//! `cdpr_reconfig::problem::tension_method`); `K = K₁ + K₂` is the model's stiffness in
//! twist coordinates ([`cdpr_model::Stiffness`]) and `λ_min` the least eigenvalue of its
//! symmetric part ([`cdpr_model::StiffnessMeasure::MinEigenvalue`]). The **margin** is
//! `λ_min − threshold` (N/m; for 6-DOF robots the eigenvalue mixes the translational N/m
//! with the rotational N·m/rad, as the measure does), feasible when ≥ 0.
//!
//! Where no tensions are feasible or `K` cannot be formed, the pose is infeasible with the
//! stand-in margin `−(threshold + 1)` N/m (the stiffness is not defined there).

use crate::condition::{Condition, Verdict};
use cdpr_model::{Load, Pose, Robot, StiffnessMeasure};
use cdpr_reconfig::problem::tension_method;
use cdpr_tension::{Policy, TensionProblem};

/// The stiffness condition (see the module docs).
#[derive(Debug, Clone)]
pub struct StiffnessCondition<'a> {
    robot: &'a Robot,
    load: Load,
    policy: Policy,
    threshold: f64,
}

impl<'a> StiffnessCondition<'a> {
    /// The condition for `robot` under gravity and `load`, tensions by `policy`, least
    /// eigenvalue at least `threshold` (N/m).
    pub fn new(robot: &'a Robot, load: &Load, policy: Policy, threshold: f64) -> Self {
        StiffnessCondition {
            robot,
            load: *load,
            policy,
            threshold,
        }
    }

    /// `λ_min(K)` at `pose` (N/m), or `None` where the policy finds no feasible tensions
    /// or `K` cannot be formed.
    ///
    /// ```
    /// use cdpr_model::{Scene, StiffnessMeasure};
    /// use cdpr_tension::{Method, Policy, TensionProblem};
    /// use cdpr_workspace::StiffnessCondition;
    /// let scene = Scene::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
    /// let pose = scene.default_pose().unwrap();
    /// let c = StiffnessCondition::new(&scene.robot, &scene.load, Policy::MinNorm, 0.0);
    /// // The same as K's least eigenvalue at the QP's min-norm tensions.
    /// let p = TensionProblem::at_pose(&scene.robot, &pose, &scene.load).unwrap();
    /// let t = p.distribute(Method::Qp, Some(Policy::MinNorm)).unwrap().tensions.unwrap();
    /// let k = scene.robot.stiffness(&pose, &t).unwrap();
    /// let want = k.measure(StiffnessMeasure::MinEigenvalue);
    /// assert!((c.min_eigenvalue(&pose).unwrap() - want).abs() <= 1e-9 * want.abs().max(1.0));
    /// ```
    pub fn min_eigenvalue(&self, pose: &Pose) -> Option<f64> {
        let problem = TensionProblem::at_pose(self.robot, pose, &self.load).ok()?;
        let method = tension_method(self.policy, problem.redundancy());
        let d = problem.distribute(method, Some(self.policy)).ok()?;
        let t = d.tensions.filter(|_| d.feasible)?;
        self.robot
            .stiffness(pose, &t)
            .ok()?
            .try_measure(StiffnessMeasure::MinEigenvalue)
            .ok()
    }
}

impl Condition for StiffnessCondition<'_> {
    fn name(&self) -> &str {
        "stiffness"
    }

    /// ```
    /// use cdpr_tension::Policy;
    /// use cdpr_workspace::{Condition, StiffnessCondition};
    /// let scene = cdpr_model::Scene::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
    /// let pose = scene.default_pose().unwrap();
    /// let loose = StiffnessCondition::new(&scene.robot, &scene.load, Policy::MinNorm, 0.0);
    /// let lambda = loose.min_eigenvalue(&pose).unwrap();
    /// // A threshold just above λ_min fails by exactly the difference.
    /// let strict = StiffnessCondition::new(&scene.robot, &scene.load, Policy::MinNorm, lambda + 5.0);
    /// let v = strict.evaluate(&pose);
    /// assert!(!v.feasible && (v.margin + 5.0).abs() < 1e-6);
    /// ```
    fn evaluate(&self, pose: &Pose) -> Verdict {
        match self.min_eigenvalue(pose) {
            Some(l) => Verdict::from_margin(l - self.threshold),
            None => Verdict {
                feasible: false,
                margin: -(self.threshold + 1.0),
            },
        }
    }
}
