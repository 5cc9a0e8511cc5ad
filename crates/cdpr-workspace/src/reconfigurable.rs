//! The reconfigurable workspace: the poses that *some* anchor configuration inside the
//! reach boxes makes statically feasible (and interference-free when asked).
//!
//! Every grid pose gets one [`Reconfigurability`]:
//!
//! - `fixed`: feasible with the initial anchors;
//! - `after_reconfiguration`: not, but the search found anchors in the reach boxes that
//!   make it feasible (they are returned with the pose, and re-checkable);
//! - `proven_none`: no anchors can, with a proof — either the platform itself is closer than
//!   its clearance to an obstacle (no anchor changes that), or for one cable the
//!   branch-and-bound of [`cdpr_reconfig::certify::certify_no_anchor`] proves that no anchor
//!   in its reach box keeps the cable `D_min` clear (the clearance is 1-Lipschitz in the
//!   anchor: a grid of spacing `h` whose best value is below `D_min − h·√3/2` proves it);
//! - `none_found`: the search found none, and nothing is proven ("none found", not "none
//!   exists": static feasibility is never certified here).
//!
//! **The search** is cdpr-reconfig's [`ParticleSwarm`] over the reach boxes (the same
//! engine as a reconfiguration), started at the initial anchors and the boxes' centres,
//! minimising the total violation by Deb's rules and stopping at the first feasible
//! candidate. Its cost bounds a pose's: at most `particles × (1 + iterations)` checks of
//! one anchor configuration (each: the static-feasibility LP, and with interference the
//! `m` cable–obstacle distances, `m(m−1)/2` cable pairs and `m` platform crossings), plus,
//! for a `none_found` pose with interference, the certifier's budget
//! ([`ReconfigurableWorkspace::certify_evaluations`] distance queries per cable). A
//! `fixed` pose costs one check, as the fixed map.
//!
//! **Determinism**: the swarm runs on the calling thread with its seed
//! ([`SearchSettings::seed`], the same for every pose), the poses run in parallel (rayon)
//! and are collected in grid order, so the map is the same on any number of threads.
//!
//! **Margins** (dimensionless, so that tensions and distances add up): when infeasible,
//! minus the total violation `Σ max(0, −s)/Δt + Σ max(0, −d)` (`s` the static margin in N,
//! `Δt` the least tension range `t_max − t_min`, `d` each geometric margin in m); when
//! feasible, the least of `s/Δt` and the geometric margins.

use crate::condition::{Condition, Verdict};
use crate::error::WorkspaceError;
use crate::map::{MapResult, PositionGrid};
use crate::static_feasibility::StaticFeasibility;
use cdpr_collide::{Clearances, Collider, cable};
use cdpr_model::budget::Budget;
use cdpr_model::{Aabb, Load, Pose, Robot};
use cdpr_reconfig::certify::{CertifyOptions, certify_no_anchor};
use cdpr_reconfig::{Evaluation, Parallelism, ParticleSwarm};
use nalgebra::Vector3;
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};

/// What the reconfigurable workspace says of one pose (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reconfigurability {
    /// Feasible with the initial anchors.
    Fixed,
    /// Feasible with anchors the search found in the reach boxes.
    AfterReconfiguration,
    /// The search found no anchors; nothing is proven.
    NoneFound,
    /// Proven: no anchors in the reach boxes make the pose feasible.
    ProvenNone,
}

impl Reconfigurability {
    /// The name in JSON: `fixed`, `after_reconfiguration`, `none_found`, `proven_none`.
    ///
    /// ```
    /// use cdpr_workspace::Reconfigurability;
    /// assert_eq!(Reconfigurability::AfterReconfiguration.name(), "after_reconfiguration");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Self::Fixed => "fixed",
            Self::AfterReconfiguration => "after_reconfiguration",
            Self::NoneFound => "none_found",
            Self::ProvenNone => "proven_none",
        }
    }

    /// Whether some anchors were found that make the pose feasible.
    pub fn is_feasible(self) -> bool {
        matches!(self, Self::Fixed | Self::AfterReconfiguration)
    }
}

/// The interference-free part of the condition: every clearance, m.
#[derive(Debug, Clone, Copy)]
pub struct AnchorClearances<'a> {
    /// The obstacles and the platform's shape.
    pub collider: &'a Collider,
    /// The thresholds, from their one home (`SceneFile::clearances`): `cable` = `D_min`
    /// (cable–obstacle), `cable_pair` (cable–cable; pairs tied to the same attachment
    /// point are not compared), `platform` = `x_lower` (platform–obstacle, independent of
    /// the anchors). The same distances as [`crate::Interference`]'s, but the search sums
    /// every cable's and pair's violation (a graded objective for the swarm) where the
    /// condition keeps only the least margin of each kind.
    pub clearances: Clearances,
}

/// The anchor search's settings.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SearchSettings {
    /// Swarm size.
    pub particles: usize,
    /// Most iterations (the swarm stops at the first feasible candidate).
    pub iterations: usize,
    /// Seed, the same for every pose.
    pub seed: u64,
}

impl Default for SearchSettings {
    /// 20 particles, 40 iterations, seed 1: at most 820 checks per pose.
    fn default() -> Self {
        Self {
            particles: 20,
            iterations: 40,
            seed: 1,
        }
    }
}

/// The reconfigurable-workspace condition of a robot with reach boxes.
#[derive(Debug, Clone)]
pub struct ReconfigurableWorkspace<'a> {
    /// The robot with its initial anchors and reach boxes (without boxes, only its
    /// anchors are tried).
    pub robot: &'a Robot,
    /// The load besides gravity.
    pub load: &'a Load,
    /// Whether (and with which clearances) the pose must also be interference-free.
    pub interference: Option<AnchorClearances<'a>>,
    /// The anchor search.
    pub search: SearchSettings,
    /// Distance queries the certifier may spend per cable on a `none_found` pose.
    pub certify_evaluations: usize,
}

/// One pose's answer: its class, the anchors that make it feasible (the initial ones for
/// `fixed`), the verdict with the initial anchors and the reconfigurable verdict.
#[derive(Debug, Clone, PartialEq)]
pub struct PoseOutcome {
    /// The class.
    pub class: Reconfigurability,
    /// The anchors that make the pose feasible, m; `None` where none were found.
    pub anchors: Option<Vec<Vector3<f64>>>,
    /// The verdict with the initial anchors (margin as in the module docs).
    pub fixed: Verdict,
    /// The verdict with the best anchors found.
    pub reconfigurable: Verdict,
}

/// A reconfigurable map over a grid.
#[derive(Debug, Clone, PartialEq)]
pub struct ReconfigurableMap {
    /// One outcome per grid pose, in grid order.
    pub outcomes: Vec<PoseOutcome>,
    /// The map with the initial anchors (ray-bisected volume).
    pub fixed: MapResult,
    /// The map of the reconfigurable condition (ray-bisected volume).
    pub reconfigurable: MapResult,
}

/// One check of an anchor configuration at a pose.
#[derive(Debug, Clone, Copy)]
struct Check {
    violation: f64,
    margin: f64,
}

impl Check {
    fn verdict(self) -> Verdict {
        if self.violation > 0.0 {
            Verdict {
                feasible: false,
                margin: -self.violation,
            }
        } else {
            Verdict {
                feasible: true,
                margin: self.margin,
            }
        }
    }

    fn add(&mut self, margin: f64) {
        if margin < 0.0 {
            self.violation += -margin;
        }
        self.margin = self.margin.min(margin);
    }
}

impl<'a> ReconfigurableWorkspace<'a> {
    /// The condition for `robot` under `load`, static feasibility only, default search.
    pub fn new(robot: &'a Robot, load: &'a Load) -> Self {
        Self {
            robot,
            load,
            interference: None,
            search: SearchSettings::default(),
            certify_evaluations: 2_000,
        }
    }

    /// Checks `robot` (some anchors) at `pose`: static feasibility, and the anchor-dependent
    /// clearances when asked. A pose the collider rejects is infinitely infeasible.
    fn check(&self, robot: &Robot, pose: &Pose) -> Check {
        let range = robot
            .cables
            .iter()
            .map(|c| c.t_max - c.t_min)
            .fold(f64::INFINITY, f64::min)
            .max(f64::MIN_POSITIVE);
        let mut c = Check {
            violation: 0.0,
            margin: f64::INFINITY,
        };
        c.add(
            StaticFeasibility::new(robot, self.load)
                .evaluate(pose)
                .margin
                / range,
        );
        if let Some(i) = &self.interference
            && let Err(()) = Self::clearances(i, robot, pose, &mut c)
        {
            c.violation = f64::INFINITY;
        }
        if !c.margin.is_finite() {
            c.margin = if c.violation > 0.0 { -c.violation } else { 0.0 };
        }
        c
    }

    fn clearances(
        i: &AnchorClearances,
        robot: &Robot,
        pose: &Pose,
        c: &mut Check,
    ) -> Result<(), ()> {
        for near in i.collider.cables(robot, pose).map_err(|_| ())? {
            c.add(near.map_or(f64::INFINITY, |n| n.distance()) - i.clearances.cable);
        }
        for pair in cable::cable_pairs(robot, pose).map_err(|_| ())? {
            let (bi, bj) = (
                robot.cables[pair.i].attachment,
                robot.cables[pair.j].attachment,
            );
            if (bi - bj).norm() >= 1e-9 {
                c.add(pair.segments.distance - i.clearances.cable_pair);
            }
        }
        for inside in i
            .collider
            .cable_platform_interference(robot, pose)
            .map_err(|_| ())?
        {
            c.add(-inside);
        }
        Ok(())
    }

    /// The platform's own clearance margin at `pose` (anchor-independent), m.
    fn platform_margin(i: &AnchorClearances, pose: &Pose) -> f64 {
        match i.collider.platform(pose) {
            Ok(near) => near.map_or(f64::INFINITY, |n| n.distance()) - i.clearances.platform,
            Err(_) => f64::NEG_INFINITY,
        }
    }

    fn reach_box(&self, cable: usize) -> Aabb {
        match &self.robot.reach {
            Some(r) => r[cable],
            None => {
                let a = self.robot.cables[cable].anchor;
                Aabb::new(a, a)
            }
        }
    }

    /// The verdict with the initial anchors, and the platform's margin (m).
    fn fixed_verdict(&self, pose: &Pose) -> (Verdict, f64) {
        let platform = self
            .interference
            .as_ref()
            .map_or(f64::INFINITY, |i| Self::platform_margin(i, pose));
        let mut fixed = self.check(self.robot, pose);
        fixed.add(platform);
        (fixed.verdict(), platform)
    }

    /// The outcome at `pose` (see the module docs).
    ///
    /// ```
    /// use cdpr_model::{Pose, Scene};
    /// use cdpr_workspace::{Reconfigurability, ReconfigurableWorkspace};
    /// use nalgebra::Vector3;
    /// let scene = Scene::from_json_str(cdpr_model::examples::S5_RAILS).unwrap();
    /// let w = ReconfigurableWorkspace::new(&scene.robot, &scene.load);
    /// // Under the frame's corner region, beyond the initial anchors' rectangle.
    /// let out = w.outcome(&Pose::from_position(Vector3::new(0.3, 0.3, 1.0)));
    /// assert_eq!(out.class, Reconfigurability::AfterReconfiguration);
    /// assert!(!out.fixed.feasible && out.reconfigurable.feasible);
    /// let moved = scene.robot.with_anchors(&out.anchors.unwrap()).unwrap();
    /// assert!(moved.cables.iter().zip(scene.robot.reach.as_ref().unwrap()).all(|(c, b)| b.contains(&c.anchor, 1e-12)));
    /// ```
    pub fn outcome(&self, pose: &Pose) -> PoseOutcome {
        let initial: Vec<Vector3<f64>> = self.robot.anchors();
        let (fixed, platform) = self.fixed_verdict(pose);
        if fixed.feasible {
            return PoseOutcome {
                class: Reconfigurability::Fixed,
                anchors: Some(initial),
                fixed,
                reconfigurable: fixed,
            };
        }
        let none = |class, reconfigurable| PoseOutcome {
            class,
            anchors: None,
            fixed,
            reconfigurable,
        };
        if platform < 0.0 {
            return none(Reconfigurability::ProvenNone, fixed);
        }
        if self.robot.reach.is_none() {
            // Fixed anchors: there is nothing to search.
            return none(Reconfigurability::NoneFound, fixed);
        }
        let (found, best) = self.search(pose, &initial);
        if let Some(anchors) = found {
            return PoseOutcome {
                class: Reconfigurability::AfterReconfiguration,
                anchors: Some(anchors),
                fixed,
                reconfigurable: best,
            };
        }
        let class = if self.proven_none(pose) {
            Reconfigurability::ProvenNone
        } else {
            Reconfigurability::NoneFound
        };
        none(class, best)
    }

    /// The swarm over the reach boxes: the feasible anchors found (if any) and the best
    /// verdict.
    fn search(
        &self,
        pose: &Pose,
        initial: &[Vector3<f64>],
    ) -> (Option<Vec<Vector3<f64>>>, Verdict) {
        let m = self.robot.cables.len();
        let bounds: Vec<(f64, f64)> = (0..m)
            .flat_map(|i| {
                let b = self.reach_box(i);
                (0..3).map(move |a| (b.min[a], b.max[a]))
            })
            .collect();
        let flat =
            |v: &[Vector3<f64>]| -> Vec<f64> { v.iter().flat_map(|a| [a.x, a.y, a.z]).collect() };
        let centres: Vec<Vector3<f64>> = (0..m)
            .map(|i| {
                let b = self.reach_box(i);
                0.5 * (b.min + b.max)
            })
            .collect();
        let anchors_of = |x: &[f64]| -> Vec<Vector3<f64>> {
            x.chunks(3)
                .map(|c| Vector3::new(c[0], c[1], c[2]))
                .collect()
        };
        let judge = |x: &[f64]| -> Check {
            match self.robot.with_anchors(&anchors_of(x)) {
                Ok(r) => self.check(&r, pose),
                Err(_) => Check {
                    violation: f64::INFINITY,
                    margin: f64::NEG_INFINITY,
                },
            }
        };
        let objective = |x: &[f64]| {
            let c = judge(x);
            Evaluation::new(-c.margin, c.violation)
        };
        let result = ParticleSwarm::new(bounds, self.search.particles.max(1))
            .with_max_iterations(self.search.iterations)
            .with_seed(self.search.seed)
            .with_initial_positions(vec![flat(initial), flat(&centres)])
            .with_parallelism(Parallelism::Never)
            .with_stop_when_feasible(true)
            .minimize(&objective);
        let Ok(result) = result else {
            // Only a reach box that is not finite gets here; nothing is found.
            return (
                None,
                Verdict {
                    feasible: false,
                    margin: f64::MIN,
                },
            );
        };
        let verdict = judge(&result.position).verdict();
        let found = verdict.feasible.then(|| anchors_of(&result.position));
        (found, verdict)
    }

    /// Whether some cable's clearance to the obstacles is proven below `D_min` for every
    /// anchor of its reach box (interference asked only).
    fn proven_none(&self, pose: &Pose) -> bool {
        let Some(i) = &self.interference else {
            return false;
        };
        if cable::attachments(self.robot, pose).is_err() {
            return false;
        }
        let options = CertifyOptions {
            max_evaluations: self.certify_evaluations,
            ..CertifyOptions::default()
        };
        let rotation = pose.rotation();
        self.robot.cables.iter().enumerate().any(|(k, c)| {
            // The cable with its anchor at `a`, the platform still at `pose`.
            let clearance = |a: &Vector3<f64>| {
                let span = c.with_anchor(*a).span(&pose.position, &rotation);
                match cable::span_body(k, &span) {
                    Ok(body) => i
                        .collider
                        .obstacles
                        .nearest(&body)
                        .map_or(f64::INFINITY, |n| n.distance()),
                    Err(_) => f64::NAN,
                }
            };
            certify_no_anchor(&self.reach_box(k), i.clearances.cable, clearance, &options)
                .is_ok_and(|c| c.is_proof())
        })
    }

    /// The reconfigurable map over `grid`: every pose's outcome, rayon-parallel, and the
    /// fixed and reconfigurable maps with their ray-bisected volumes (boundaries to
    /// `tolerance`, m).
    ///
    /// # Errors
    /// [`WorkspaceError::TimeLimit`] when `budget` runs out first: no partial map, so the
    /// result never depends on the machine's speed.
    ///
    /// ```
    /// use cdpr_model::{Scene, budget::Budget};
    /// use cdpr_workspace::{PositionGrid, ReconfigurableWorkspace};
    /// let scene = Scene::from_json_str(cdpr_model::examples::S5_RAILS).unwrap();
    /// let ws = scene.workspace.unwrap();
    /// let grid = PositionGrid::new(ws.min, ws.max, [4, 3, 2], Default::default()).unwrap();
    /// let w = ReconfigurableWorkspace::new(&scene.robot, &scene.load);
    /// let map = w.map(&grid, 1e-3, &Budget::from_secs(60.0)).unwrap();
    /// assert!(map.reconfigurable.volume_m3 > 2.0 * map.fixed.volume_m3);
    /// ```
    pub fn map(
        &self,
        grid: &PositionGrid,
        tolerance: f64,
        budget: &Budget,
    ) -> Result<ReconfigurableMap, WorkspaceError> {
        let out_of_time = AtomicBool::new(false);
        let poses = grid.poses();
        let outcomes: Vec<PoseOutcome> = poses
            .par_iter()
            .map(|p| {
                if out_of_time.load(Ordering::Relaxed) || budget.exceeded() {
                    out_of_time.store(true, Ordering::Relaxed);
                    return self.unfinished();
                }
                self.outcome(p)
            })
            .collect();
        let fixed_condition = Budgeted {
            inner: self,
            budget,
            out_of_time: &out_of_time,
            reconfigurable: false,
        };
        let fixed = grid.map_from_verdicts(
            outcomes.iter().map(|o| o.fixed).collect(),
            &fixed_condition,
            tolerance,
        );
        let reconfigurable = grid.map_from_verdicts(
            outcomes.iter().map(|o| o.reconfigurable).collect(),
            &Budgeted {
                reconfigurable: true,
                ..fixed_condition
            },
            tolerance,
        );
        if out_of_time.load(Ordering::Relaxed) {
            return Err(WorkspaceError::TimeLimit {
                seconds: budget.limit().as_secs_f64(),
                part: crate::error::TIME_LIMIT_RECONFIGURABLE,
            });
        }
        Ok(ReconfigurableMap {
            outcomes,
            fixed,
            reconfigurable,
        })
    }

    /// A placeholder once the budget is spent (the map is then discarded).
    fn unfinished(&self) -> PoseOutcome {
        let v = Verdict {
            feasible: false,
            margin: 0.0,
        };
        PoseOutcome {
            class: Reconfigurability::NoneFound,
            anchors: None,
            fixed: v,
            reconfigurable: v,
        }
    }
}

/// The fixed or the reconfigurable verdict as a [`Condition`] (for the ray bisection),
/// stopping work once the budget is spent.
struct Budgeted<'b, 'a> {
    inner: &'b ReconfigurableWorkspace<'a>,
    budget: &'b Budget,
    out_of_time: &'b AtomicBool,
    reconfigurable: bool,
}

impl Condition for Budgeted<'_, '_> {
    fn name(&self) -> &str {
        if self.reconfigurable {
            "reconfigurable"
        } else {
            "fixed"
        }
    }

    fn evaluate(&self, pose: &Pose) -> Verdict {
        if self.out_of_time.load(Ordering::Relaxed) || self.budget.exceeded() {
            self.out_of_time.store(true, Ordering::Relaxed);
            return self.inner.unfinished().fixed;
        }
        if self.reconfigurable {
            self.inner.outcome(pose).reconfigurable
        } else {
            self.inner.fixed_verdict(pose).0
        }
    }
}

impl Condition for ReconfigurableWorkspace<'_> {
    fn name(&self) -> &str {
        "reconfigurable"
    }

    /// The reconfigurable verdict of [`ReconfigurableWorkspace::outcome`].
    fn evaluate(&self, pose: &Pose) -> Verdict {
        self.outcome(pose).reconfigurable
    }
}
