//! The one trait every workspace condition implements, and the conjunction.

use cdpr_model::Pose;
use cdpr_model::budget::Budget;

/// A condition's answer at one pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Verdict {
    /// Whether the pose satisfies the condition.
    pub feasible: bool,
    /// How far inside (≥ 0) or outside (< 0) the pose is, in the condition's unit
    /// (N for tension conditions). Always finite.
    pub margin: f64,
}

impl Verdict {
    /// A verdict whose feasibility is `margin ≥ 0`.
    ///
    /// ```
    /// use cdpr_workspace::Verdict;
    /// assert!(Verdict::from_margin(0.0).feasible);
    /// assert!(!Verdict::from_margin(-1e-3).feasible);
    /// ```
    pub fn from_margin(margin: f64) -> Self {
        Verdict {
            feasible: margin >= 0.0,
            margin,
        }
    }
}

/// One pose in, a verdict and a margin out.
pub trait Condition: Sync {
    /// The condition's name as the CLI spells it (`static`, `wrench-closure`, …).
    fn name(&self) -> &str;
    /// The verdict at `pose`.
    fn evaluate(&self, pose: &Pose) -> Verdict;

    /// The verdict at `pose`, or `None` once `budget` (wall time) is spent — never a
    /// verdict computed in part. What a budgeted map calls ([`crate::scan`]), which
    /// checks the budget itself between chunks of poses ([`crate::scan::CHUNK`]); a
    /// condition whose one verdict takes many evaluations ([`crate::TotalOrientation`]
    /// over its orientations, [`crate::WrenchFeasibility`] over its vertices) checks it
    /// every [`INNER_CHECK_EVERY`] of them, and [`All`] hands it to each of its
    /// conditions, so a map stops within a few inner evaluations of its limit however
    /// costly a pose is. A condition
    /// of one evaluation (the default) answers as [`Condition::evaluate`] does: a clock
    /// read per pose would cost more than a cheap verdict is worth (about 40 ns against
    /// a few hundred).
    ///
    /// ```
    /// use cdpr_model::{Scene, budget::Budget};
    /// use cdpr_workspace::{Condition, StaticFeasibility};
    /// use std::time::Duration;
    /// let scene = Scene::from_json_str(cdpr_model::examples::S1_STORY).unwrap();
    /// let c = StaticFeasibility::new(&scene.robot, &scene.load);
    /// let pose = scene.default_pose().unwrap();
    /// let ample = Budget::new(Duration::from_secs(3600));
    /// assert_eq!(c.evaluate_within(&pose, &ample), Some(c.evaluate(&pose)));
    /// // One evaluation is not cut: the scan checks between chunks of poses.
    /// let spent = Budget::new(Duration::ZERO);
    /// assert_eq!(c.evaluate_within(&pose, &spent), Some(c.evaluate(&pose)));
    /// ```
    fn evaluate_within(&self, pose: &Pose, _budget: &Budget) -> Option<Verdict> {
        Some(self.evaluate(pose))
    }
}

/// How many inner evaluations a condition of many ([`crate::TotalOrientation`],
/// [`crate::WrenchFeasibility`]) runs between two reads of the budget's clock in
/// [`Condition::evaluate_within`]: the first is checked before it starts, then every
/// eighth, so the clock costs under 2 % of even the cheapest inner evaluation.
pub const INNER_CHECK_EVERY: usize = 8;

/// Whether inner evaluation `i` of a condition of many is the one to check `budget` at,
/// and it is spent.
pub(crate) fn spent_at(i: usize, budget: &Budget) -> bool {
    i.is_multiple_of(INNER_CHECK_EVERY) && budget.exceeded()
}

/// Folds verdicts into a conjunction's: feasible when every one is, margin the least (0
/// when there is none or it is not finite).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Conjunction {
    feasible: bool,
    margin: f64,
}

impl Conjunction {
    /// An empty conjunction, feasible as `feasible` says until a verdict says otherwise.
    pub(crate) fn new(feasible: bool) -> Self {
        Conjunction {
            feasible,
            margin: f64::INFINITY,
        }
    }

    /// Adds one verdict.
    pub(crate) fn add(&mut self, v: Verdict) {
        self.feasible &= v.feasible;
        self.margin = self.margin.min(v.margin);
    }

    /// The conjunction's verdict.
    pub(crate) fn verdict(self) -> Verdict {
        Verdict {
            feasible: self.feasible,
            margin: if self.margin.is_finite() {
                self.margin
            } else {
                0.0
            },
        }
    }
}

/// The conjunction of conditions: feasible when every one is; its margin is the least
/// margin (meaningful when the conditions share a unit; the CLI reports each separately).
pub struct All<'a> {
    /// The conditions, all of which must hold.
    pub conditions: Vec<&'a dyn Condition>,
}

impl std::fmt::Debug for All<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let names: Vec<&str> = self.conditions.iter().map(|c| c.name()).collect();
        f.debug_struct("All").field("conditions", &names).finish()
    }
}

impl Condition for All<'_> {
    fn name(&self) -> &str {
        "all"
    }

    /// ```
    /// use cdpr_model::{Pose, Scene};
    /// use cdpr_workspace::{All, Condition, StaticFeasibility, WrenchClosure};
    /// let scene = Scene::from_json_str(cdpr_model::examples::S1_STORY).unwrap();
    /// let s = StaticFeasibility::new(&scene.robot, &scene.load);
    /// let c = WrenchClosure::new(&scene.robot);
    /// let all = All { conditions: vec![&s, &c] };
    /// let pose = scene.default_pose().unwrap();
    /// let v = all.evaluate(&pose);
    /// assert_eq!(v.feasible, s.evaluate(&pose).feasible && c.evaluate(&pose).feasible);
    /// ```
    fn evaluate(&self, pose: &Pose) -> Verdict {
        let mut all = Conjunction::new(true);
        for c in &self.conditions {
            all.add(c.evaluate(pose));
        }
        all.verdict()
    }

    /// Each condition's [`Condition::evaluate_within`] in turn: `None` as soon as one
    /// gives up.
    fn evaluate_within(&self, pose: &Pose, budget: &Budget) -> Option<Verdict> {
        let mut all = Conjunction::new(true);
        for c in &self.conditions {
            all.add(c.evaluate_within(pose, budget)?);
        }
        Some(all.verdict())
    }
}
