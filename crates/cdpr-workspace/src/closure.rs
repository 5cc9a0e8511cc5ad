//! Wrench closure: `J` of full row rank and a strictly positive `t` with `J t = 0`.
//!
//! **Margin** (N per unit): `max_λ min_i (N λ)_i` over `‖λ‖_∞ ≤ 1`, with `N` the
//! orthonormal null-space basis of `J`. It is > 0 exactly when a strictly positive null
//! vector exists (scale it into the box), and it is 0 or negative otherwise. A pose where
//! `J` loses rank gets margin `−1` and is never in closure.

use crate::condition::{Condition, Verdict};
use crate::lp::MaxMinSlack;
use cdpr_model::{Pose, Robot};
use cdpr_tension::NullSpace;

/// The wrench-closure condition (any redundancy `r = m − n ≥ 1`).
#[derive(Debug, Clone)]
pub struct WrenchClosure<'a> {
    robot: &'a Robot,
}

impl<'a> WrenchClosure<'a> {
    /// The condition for `robot`.
    pub fn new(robot: &'a Robot) -> Self {
        WrenchClosure { robot }
    }

    /// The closure margin at `pose` (see the module docs).
    pub fn margin(&self, pose: &Pose) -> f64 {
        let Ok(j) = self.robot.wrench_matrix(pose) else {
            return -1.0;
        };
        let zero = vec![0.0; j.dof()];
        let Ok(ns) = NullSpace::new(&j, &zero, pose) else {
            return -1.0;
        };
        let n = ns.basis();
        let (m, r) = (n.nrows(), n.ncols());
        if r == 0 {
            return -1.0;
        }
        let a: Vec<f64> = (0..m)
            .flat_map(|i| (0..r).map(move |j| n[(i, j)]))
            .collect();
        let b = vec![0.0; m];
        MaxMinSlack {
            r,
            a: &a,
            b: &b,
            bound: Some(1.0),
        }
        .solve()
        .unwrap_or(-1.0)
    }
}

impl Condition for WrenchClosure<'_> {
    fn name(&self) -> &str {
        "wrench-closure"
    }

    /// ```
    /// use cdpr_model::Scene;
    /// use cdpr_workspace::{Condition, WrenchClosure};
    /// let scene = Scene::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
    /// let c = WrenchClosure::new(&scene.robot);
    /// let v = c.evaluate(&scene.default_pose().unwrap());
    /// assert_eq!(v.feasible, v.margin > 1e-12);
    /// ```
    fn evaluate(&self, pose: &Pose) -> Verdict {
        let margin = self.margin(pose);
        Verdict {
            feasible: margin > 1e-12,
            margin,
        }
    }
}
