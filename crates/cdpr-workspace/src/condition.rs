//! The one trait every workspace condition implements, and the conjunction.

use cdpr_model::Pose;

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
    /// let scene = Scene::from_json_str(include_str!("../../../fixtures/s1_story.json")).unwrap();
    /// let s = StaticFeasibility::new(&scene.robot, &scene.load);
    /// let c = WrenchClosure::new(&scene.robot);
    /// let all = All { conditions: vec![&s, &c] };
    /// let pose = scene.default_pose().unwrap();
    /// let v = all.evaluate(&pose);
    /// assert_eq!(v.feasible, s.evaluate(&pose).feasible && c.evaluate(&pose).feasible);
    /// ```
    fn evaluate(&self, pose: &Pose) -> Verdict {
        let mut feasible = true;
        let mut margin = f64::INFINITY;
        for c in &self.conditions {
            let v = c.evaluate(pose);
            feasible &= v.feasible;
            margin = margin.min(v.margin);
        }
        if !margin.is_finite() {
            margin = 0.0;
        }
        Verdict { feasible, margin }
    }
}
