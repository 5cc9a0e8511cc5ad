//! Orientations: a set of them (a grid or a list), the orientation workspace at a fixed
//! position, and the total-orientation condition.
//!
//! - **Orientation workspace**: the poses `(p, φ_k)` for one position `p` and every
//!   orientation `φ_k` of a set; [`orientation_poses`] lists them and
//!   `crate::scan::evaluate` maps conditions over them.
//! - **Total orientation**: a position counts when *every* orientation of the set is
//!   feasible there. [`TotalOrientation`] wraps a condition into that one (feasible ⇔ all
//!   orientations feasible; margin = the least margin over the set), so a position grid
//!   maps it, bisection of the boundaries included, like any other condition.

use crate::condition::{Condition, Conjunction, Verdict, spent_at};
use crate::error::{WorkspaceError, at_most};
use crate::settings::ANGLE;
use cdpr_model::Pose;
use cdpr_model::budget::Budget;
use cdpr_model::limits::check_range_vec;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// The most orientations a set may hold (a total-orientation map evaluates each at every
/// position).
pub const MAX_ORIENTATIONS: usize = 100_000;

/// A set of orientations `(roll, pitch, yaw)`, rad.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum OrientationSet {
    /// `counts[a]` angles evenly from `min[a]` to `max[a]` inclusive along each of roll,
    /// pitch, yaw (a count of 1 needs `min[a] = max[a]`), every combination.
    Grid {
        /// Least roll, pitch, yaw, rad.
        min: [f64; 3],
        /// Largest roll, pitch, yaw, rad.
        max: [f64; 3],
        /// Angles along each axis, ≥ 1.
        counts: [usize; 3],
    },
    /// These orientations.
    List(Vec<[f64; 3]>),
}

impl OrientationSet {
    /// The orientations, roll fastest, then pitch, then yaw; checked, errors naming
    /// `field` (the set's JSON path or flag).
    ///
    /// # Errors
    /// [`WorkspaceError::EmptyGrid`] for a zero count or an empty list,
    /// [`WorkspaceError::NonFinite`], [`WorkspaceError::EmptyBox`] for `min > max` (or a
    /// count of 1 with `min ≠ max`), [`WorkspaceError::TooMany`] beyond
    /// [`MAX_ORIENTATIONS`], [`WorkspaceError::Model`] naming `field[k][a]` for an angle
    /// outside [`crate::settings::ANGLE`].
    ///
    /// ```
    /// use cdpr_workspace::OrientationSet;
    /// let s = OrientationSet::Grid { min: [-0.1, 0.0, 0.0], max: [0.1, 0.0, 0.2], counts: [3, 1, 2] };
    /// let o = s.orientations("orientations").unwrap();
    /// assert_eq!(o.len(), 6);
    /// assert_eq!((o[0].x, o[2].x, o[5].z), (-0.1, 0.1, 0.2));
    /// let bad = OrientationSet::Grid { min: [0.0; 3], max: [0.1, 0.0, 0.0], counts: [1, 1, 1] };
    /// assert!(bad.orientations("orientations").unwrap_err().to_string().contains("orientations.max[0]"));
    /// let far = OrientationSet::List(vec![[0.0; 3], [0.0, 100.0, 0.0]]);
    /// let e = far.orientations("--orientations").unwrap_err().to_string();
    /// assert!(e.starts_with("--orientations[1][1]: must be in"), "{e}");
    /// ```
    pub fn orientations(&self, field: &str) -> Result<Vec<Vector3<f64>>, WorkspaceError> {
        let finite = |v: &[f64; 3], name: &str| match v.iter().position(|x| !x.is_finite()) {
            Some(i) => Err(WorkspaceError::NonFinite {
                field: format!("{field}.{name}[{i}]"),
            }),
            None => Ok(()),
        };
        let out = match self {
            OrientationSet::Grid { min, max, counts } => {
                finite(min, "min")?;
                finite(max, "max")?;
                let mut total = 1usize;
                for a in 0..3 {
                    if counts[a] == 0 {
                        return Err(WorkspaceError::EmptyGrid {
                            field: format!("{field}.counts[{a}]"),
                            value: 0,
                        });
                    }
                    if max[a] < min[a] || (counts[a] == 1 && max[a] != min[a]) {
                        return Err(WorkspaceError::EmptyBox {
                            field: format!("{field}.max[{a}]"),
                        });
                    }
                    total = total.saturating_mul(counts[a]);
                }
                at_most(field, total, MAX_ORIENTATIONS)?;
                let at = |a: usize, i: usize| {
                    if counts[a] == 1 {
                        min[a]
                    } else {
                        min[a] + (max[a] - min[a]) * i as f64 / (counts[a] - 1) as f64
                    }
                };
                let mut out = Vec::with_capacity(total);
                for k in 0..counts[2] {
                    for j in 0..counts[1] {
                        for i in 0..counts[0] {
                            out.push(Vector3::new(at(0, i), at(1, j), at(2, k)));
                        }
                    }
                }
                out
            }
            OrientationSet::List(list) => {
                if list.is_empty() {
                    return Err(WorkspaceError::EmptyGrid {
                        field: format!("{field}.list"),
                        value: 0,
                    });
                }
                at_most(field, list.len(), MAX_ORIENTATIONS)?;
                for (k, v) in list.iter().enumerate() {
                    finite(v, &format!("list[{k}]"))?;
                }
                list.iter().map(|v| Vector3::from(*v)).collect()
            }
        };
        // Every orientation in the range of a map's angles (a scene's, a flag's).
        for (k, o) in out.iter().enumerate() {
            check_range_vec(&format!("{field}[{k}]"), o, ANGLE)?;
        }
        Ok(out)
    }
}

/// The poses of the orientation workspace at `position`: one per orientation, in order.
///
/// ```
/// use cdpr_workspace::orientation::orientation_poses;
/// use nalgebra::Vector3;
/// let p = orientation_poses(&Vector3::new(1.0, 2.0, 3.0), &[Vector3::zeros(), Vector3::x()]);
/// assert_eq!(p[1].to_array(), [1.0, 2.0, 3.0, 1.0, 0.0, 0.0]);
/// ```
pub fn orientation_poses(position: &Vector3<f64>, orientations: &[Vector3<f64>]) -> Vec<Pose> {
    orientations
        .iter()
        .map(|o| Pose::new(*position, *o))
        .collect()
}

/// A condition held at every orientation of a set (the total-orientation workspace): the
/// pose's own orientation is ignored, its position taken with each orientation in turn.
pub struct TotalOrientation<'a> {
    inner: &'a dyn Condition,
    orientations: Vec<Vector3<f64>>,
}

impl std::fmt::Debug for TotalOrientation<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TotalOrientation")
            .field("inner", &self.inner.name())
            .field("orientations", &self.orientations.len())
            .finish()
    }
}

impl<'a> TotalOrientation<'a> {
    /// `inner` at every orientation of `orientations` (at least one).
    pub fn new(inner: &'a dyn Condition, orientations: Vec<Vector3<f64>>) -> Self {
        TotalOrientation {
            inner,
            orientations,
        }
    }
}

impl Condition for TotalOrientation<'_> {
    fn name(&self) -> &str {
        self.inner.name()
    }

    /// Feasible when `inner` is at every orientation; margin the least over them (every
    /// orientation is evaluated, so it is the true least).
    ///
    /// ```
    /// use cdpr_model::{Pose, Scene};
    /// use cdpr_workspace::{Condition, StaticFeasibility, TotalOrientation};
    /// use nalgebra::Vector3;
    /// let scene = Scene::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
    /// let s = StaticFeasibility::new(&scene.robot, &scene.load);
    /// let set = vec![Vector3::zeros(), Vector3::new(0.0, 0.0, 0.3)];
    /// let total = TotalOrientation::new(&s, set.clone());
    /// let p = scene.default_pose().unwrap().position;
    /// let each: Vec<f64> = set.iter().map(|o| s.evaluate(&Pose::new(p, *o)).margin).collect();
    /// let v = total.evaluate(&Pose::new(p, Vector3::zeros()));
    /// assert_eq!(v.margin, each[0].min(each[1]));
    /// ```
    fn evaluate(&self, pose: &Pose) -> Verdict {
        let mut all = Conjunction::new(!self.orientations.is_empty());
        for o in &self.orientations {
            all.add(self.inner.evaluate(&Pose::new(pose.position, *o)));
        }
        all.verdict()
    }

    /// As [`TotalOrientation::evaluate`], the budget checked before the first orientation
    /// and every [`crate::condition::INNER_CHECK_EVERY`] after it (and inside `inner`'s
    /// own [`Condition::evaluate_within`]): a set of many orientations stops within a few
    /// of them once the budget is spent (`None`).
    ///
    /// ```
    /// use cdpr_model::{Pose, Scene, budget::Budget};
    /// use cdpr_workspace::{Condition, StaticFeasibility, TotalOrientation};
    /// use nalgebra::Vector3;
    /// use std::time::Duration;
    /// let scene = Scene::from_json_str(cdpr_model::examples::S1_STORY).unwrap();
    /// let s = StaticFeasibility::new(&scene.robot, &scene.load);
    /// let pose = scene.default_pose().unwrap();
    /// // Far more orientations than a millisecond holds: given up part-way, where the
    /// // default (one check before the whole set) would have answered.
    /// let total = TotalOrientation::new(&s, vec![Vector3::zeros(); 200_000]);
    /// assert_eq!(total.evaluate_within(&pose, &Budget::new(Duration::from_millis(1))), None);
    /// let few = TotalOrientation::new(&s, vec![Vector3::zeros(); 3]);
    /// let ample = Budget::new(Duration::from_secs(3600));
    /// assert_eq!(few.evaluate_within(&pose, &ample), Some(few.evaluate(&pose)));
    /// ```
    fn evaluate_within(&self, pose: &Pose, budget: &Budget) -> Option<Verdict> {
        let mut all = Conjunction::new(!self.orientations.is_empty());
        for (i, o) in self.orientations.iter().enumerate() {
            if spent_at(i, budget) {
                return None;
            }
            all.add(
                self.inner
                    .evaluate_within(&Pose::new(pose.position, *o), budget)?,
            );
        }
        Some(all.verdict())
    }
}
