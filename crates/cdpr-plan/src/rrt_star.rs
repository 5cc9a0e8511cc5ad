//! RRT\*-APF (\[P1\] §III-A, docs/conventions.md, "Path planning") and the plain RRT\* baseline (Karaman and Frazzoli
//! 2011, as OMPL's `RRTstar.cpp`), one tree and one rewiring procedure for both.
//!
//! **RRT\*-APF**, each iteration:
//! 1. `x_rand` uniform in the ball of radius `r_s` about the goal, clipped to the
//!    workspace;
//! 2. `x_near` the node nearest to `x_rand`;
//! 3. `ρ, ∇ρ` the platform's clearance at `x_near` (cached per node);
//! 4. the field's direction `F` ([`crate::apf`]); `x_new = x_near + v_step·F`; blocked
//!    nodes are not expanded;
//! 5. the cheapest parent among the nodes within `neighbour_radius` whose swept edge is
//!    valid (none: `x_new` dropped), then rewiring of those neighbours through `x_new`;
//! 6. within `r_g` of the goal, the goal joins the tree (by the same step 5).
//!
//! Option `uniform_share` (default 0.1 in the default `dimensionless` mode of the field,
//! 0 — the printed algorithm — in the `paper` mode): that share of iterations
//! are plain RRT\* iterations instead (the goal with probability `goal_bias`, else a
//! uniform sample in the workspace; an extension of at most `range` toward it; RRT\*'s
//! neighbourhood). As
//! printed, the far-field step follows the goal alone, so on a scene whose straight line
//! is blocked the tree can only crawl along the band; see the crate's tests and bench for
//! the success rates.
//!
//! **RRT\***: `x_rand` is the goal with probability `goal_bias`, else uniform in the
//! workspace; `x_new` is `x_rand` pulled to within `range` of `x_near`; the edge
//! `x_near → x_new` must be valid; neighbours within
//! `min(range, γ·(ln n / n)^(1/3))`, `γ = f·(2·(1 + 1/3)·μ/ζ₃)^(1/3)` (μ the workspace's
//! volume, `ζ₃ = 4π/3`, `f` = `planner.rewire_factor`, default OMPL's 1.1).
//!
//! Everything random comes from one `ChaCha8Rng` seeded with the scene's seed, and every
//! tie (nearest node, cheapest parent) goes to the smaller node index: the same seed gives
//! the same tree and path, bit for bit.

use crate::apf::{ApfParams, BandRegime};
use crate::nearest::NearestIndex;
use crate::path::Path;
use crate::planner::{Planner, PlannerStats, PlannerStatus};
use crate::problem::ProblemDefinition;
use crate::settings::{PlannerAlgorithm, PlannerSettings};
use crate::space::StateSpace;
use crate::termination::{Progress, Termination};
use crate::validity::{Clearance, MotionValidator, StateValidityChecker};
use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::cmp::{Ordering, Reverse};
use std::collections::BinaryHeap;
use std::time::{Duration, Instant};

/// New nodes closer than this to an existing node are dropped as duplicates, m.
pub const DUPLICATE_DISTANCE: f64 = 1e-9;

/// A parent candidate `(cost through it, node index)`, ordered by cost (`total_cmp`), then
/// index: a total order in which no two candidates tie.
#[derive(Debug, Clone, Copy)]
struct ParentKey(f64, usize);

impl Ord for ParentKey {
    fn cmp(&self, other: &Self) -> Ordering {
        self.0.total_cmp(&other.0).then(self.1.cmp(&other.1))
    }
}

impl PartialOrd for ParentKey {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl PartialEq for ParentKey {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}

impl Eq for ParentKey {}

#[derive(Debug, Clone)]
struct Node {
    p: Vector3<f64>,
    parent: Option<usize>,
    cost: f64,
    children: Vec<usize>,
    clearance: Option<Clearance>,
}

/// RRT\* with either sampling and steering rule, over any checker (`settings.algorithm`
/// `rrt_star_apf`, else plain RRT\*).
///
/// # Example
/// ```
/// use cdpr_model::Aabb;
/// use cdpr_plan::*;
/// use nalgebra::Vector3;
/// // A ball of radius 0.05 around a sphere of radius 0.2 in the way.
/// let ws = Aabb::new(Vector3::zeros(), Vector3::repeat(1.0));
/// let world = SphereWorld::new(ws.clone(), vec![(Vector3::repeat(0.5), 0.2)], 0.05, 0.01);
/// let space = StateSpace::new(ws, Vector3::zeros());
/// let problem = ProblemDefinition::new(Vector3::new(0.5, 0.5, 0.1), Vector3::new(0.5, 0.5, 0.9), 0.02);
/// let settings = PlannerSettings::default().with_algorithm(PlannerAlgorithm::RrtStar).with_step(0.05);
/// let mut planner = RrtStar::new(space, world, problem, settings);
/// let status = planner.solve(&Termination::Iterations(5000).or(Termination::FirstSolution));
/// assert_eq!(status, PlannerStatus::ExactSolution);
/// let path = planner.solution().unwrap();
/// assert!(path.length() > 0.8); // the straight line (0.8 m) is blocked
/// ```
#[derive(Debug, Clone)]
pub struct RrtStar<C> {
    space: StateSpace,
    checker: C,
    problem: ProblemDefinition,
    settings: PlannerSettings,
    apf: ApfParams,
    rng: ChaCha8Rng,
    nodes: Vec<Node>,
    index: NearestIndex,
    goal: Option<usize>,
    near_goal: Option<usize>,
    closest: (f64, usize),
    stats: PlannerStats,
    status: Option<PlannerStatus>,
    gamma: f64,
    range: f64,
    step: f64,
    neighbour_radius: f64,
}

impl<C: StateValidityChecker + MotionValidator> RrtStar<C> {
    /// A planner for `problem` in `space` with `checker`.
    pub fn new(
        space: StateSpace,
        checker: C,
        problem: ProblemDefinition,
        settings: PlannerSettings,
    ) -> Self {
        let d = 3.0;
        let zeta = 4.0 / 3.0 * std::f64::consts::PI;
        let gamma =
            settings.rewire_factor * (2.0 * (1.0 + 1.0 / d) * space.volume() / zeta).powf(1.0 / d);
        let settings = settings.resolved_for(space.max_extent());
        let (range, step, neighbour_radius) = (
            settings.range.unwrap_or_default(),
            settings.step.unwrap_or_default(),
            settings.neighbour_radius.unwrap_or_default(),
        );
        Self {
            rng: ChaCha8Rng::seed_from_u64(settings.seed),
            apf: settings.apf(step),
            space,
            checker,
            problem,
            settings,
            nodes: Vec::new(),
            index: NearestIndex::new(),
            goal: None,
            near_goal: None,
            closest: (f64::INFINITY, 0),
            stats: PlannerStats::default(),
            status: None,
            gamma,
            range,
            step,
            neighbour_radius,
        }
    }

    /// The checker.
    pub fn checker(&self) -> &C {
        &self.checker
    }

    /// The state space it samples.
    pub fn space(&self) -> &StateSpace {
        &self.space
    }

    /// The problem.
    pub fn problem(&self) -> &ProblemDefinition {
        &self.problem
    }

    /// The settings planned with: the given ones with the lengths the scene leaves out
    /// filled in from the workspace's diagonal ([`PlannerSettings::resolved_for`]).
    pub fn settings(&self) -> &PlannerSettings {
        &self.settings
    }

    /// The tree's edges `(parent, child)` as positions, m.
    pub fn edges(&self) -> Vec<(Vector3<f64>, Vector3<f64>)> {
        self.nodes
            .iter()
            .filter_map(|n| n.parent.map(|p| (self.nodes[p].p, n.p)))
            .collect()
    }

    /// The RRT\* neighbourhood radius with `n` nodes: `min(range, γ·(ln n / n)^(1/3))`, m.
    pub fn rrt_star_radius(&self, n: usize) -> f64 {
        let n = n.max(2) as f64;
        self.range.min(self.gamma * (n.ln() / n).powf(1.0 / 3.0))
    }

    fn path_to(&self, mut i: usize) -> Path {
        let mut pts = vec![self.nodes[i].p];
        while let Some(p) = self.nodes[i].parent {
            pts.push(self.nodes[p].p);
            i = p;
        }
        pts.reverse();
        Path::new(pts)
    }

    fn clearance_of(&mut self, i: usize) -> Clearance {
        if let Some(c) = self.nodes[i].clearance {
            return c;
        }
        let c = self.checker.clearance(&self.nodes[i].p);
        self.nodes[i].clearance = Some(c);
        c
    }

    fn push_node(&mut self, p: Vector3<f64>, parent: Option<usize>, cost: f64) -> usize {
        let i = self.nodes.len();
        self.nodes.push(Node {
            p,
            parent,
            cost,
            children: Vec::new(),
            clearance: None,
        });
        if let Some(q) = parent {
            self.nodes[q].children.push(i);
        }
        self.index.insert(p);
        let d = (p - self.problem.goal).norm();
        if d < self.closest.0 {
            self.closest = (d, i);
        }
        i
    }

    /// Step 5: the cheapest valid parent among the nodes within `radius` of `x`
    /// (`checked`: a node whose edge to `x` is already known valid), then rewiring.
    fn insert(&mut self, x: Vector3<f64>, radius: f64, checked: Option<usize>) -> Option<usize> {
        let mut near = self.index.within(&x, radius);
        if let Some(c) = checked {
            if !near.contains(&c) {
                near.push(c);
            }
        }
        // The cheapest valid parent: candidates in increasing (cost, index) order, the
        // same order a full sort gives (the keys are distinct), but popped from a heap as
        // needed — usually the first is valid, and a sort of the whole neighbourhood (the
        // RRT* radius spans the young tree) cost more than the motion checks.
        let mut candidates: BinaryHeap<Reverse<ParentKey>> = near
            .iter()
            .map(|&i| {
                Reverse(ParentKey(
                    self.nodes[i].cost + (self.nodes[i].p - x).norm(),
                    i,
                ))
            })
            .collect();
        let (cost, parent) = std::iter::from_fn(|| candidates.pop())
            .map(|Reverse(ParentKey(c, i))| (c, i))
            .find(|&(_, i)| {
                Some(i) == checked || self.checker.check_motion(&self.nodes[i].p, &x)
            })?;
        let new = self.push_node(x, Some(parent), cost);
        for &j in &near {
            if j == parent {
                continue;
            }
            let through = cost + (self.nodes[j].p - x).norm();
            if through < self.nodes[j].cost && self.checker.check_motion(&x, &self.nodes[j].p) {
                self.reparent(j, new, through);
            }
        }
        Some(new)
    }

    fn reparent(&mut self, j: usize, new_parent: usize, cost: f64) {
        if let Some(old) = self.nodes[j].parent {
            self.nodes[old].children.retain(|&c| c != j);
        }
        self.nodes[j].parent = Some(new_parent);
        self.nodes[new_parent].children.push(j);
        let delta = cost - self.nodes[j].cost;
        let mut stack = vec![j];
        while let Some(k) = stack.pop() {
            self.nodes[k].cost += delta;
            stack.extend_from_slice(&self.nodes[k].children);
        }
        self.stats.rewires += 1;
    }

    /// One APF iteration: the new node's position, and a node already known to reach it.
    fn apf_step(&mut self) -> Option<(Vector3<f64>, Option<usize>, f64)> {
        let goal = self.problem.goal;
        let share = self.settings.effective_uniform_share();
        let explore = share > 0.0 && self.rng.random::<f64>() < share;
        if explore {
            self.stats.uniform_steps += 1;
            return self.uniform_step();
        }
        let x_rand = self
            .space
            .sample_ball(&goal, self.settings.sample_radius, &mut self.rng);
        let near = self.index.nearest(&x_rand)?;
        let x_near = self.nodes[near].p;
        let x_new = {
            let c = self.clearance_of(near);
            let Some((f, regime)) = self.apf.step_direction(
                c.distance,
                &c.direction,
                &(goal - x_near),
                &(x_rand - x_near),
            ) else {
                self.stats.blocked += 1;
                return None;
            };
            let r = match regime {
                BandRegime::Free => 0,
                BandRegime::Attraction => 1,
                _ => 2,
            };
            self.stats.regimes[r] += 1;
            x_near + f * self.step
        };
        Some((x_new, None, self.neighbour_radius))
    }

    /// One RRT\* iteration.
    fn uniform_step(&mut self) -> Option<(Vector3<f64>, Option<usize>, f64)> {
        let goal = self.problem.goal;
        let x_rand = if self.rng.random::<f64>() < self.settings.goal_bias {
            goal
        } else {
            self.space.sample_uniform(&mut self.rng)
        };
        self.extend_toward(x_rand)
    }

    /// The RRT\* extension toward `x_rand`: from the nearest node, at most `range`, the
    /// edge checked; neighbourhood `min(range, γ·(ln n / n)^(1/3))`.
    fn extend_toward(
        &mut self,
        x_rand: Vector3<f64>,
    ) -> Option<(Vector3<f64>, Option<usize>, f64)> {
        let near = self.index.nearest(&x_rand)?;
        let x_near = self.nodes[near].p;
        let d = (x_rand - x_near).norm();
        if d == 0.0 {
            return None;
        }
        let x_new = if d > self.range {
            x_near + (x_rand - x_near) * (self.range / d)
        } else {
            x_rand
        };
        if !self.checker.check_motion(&x_near, &x_new) {
            self.stats.rejected += 1;
            return None;
        }
        let radius = self.rrt_star_radius(self.nodes.len() + 1);
        Some((x_new, Some(near), radius))
    }

    fn iterate(&mut self) {
        let step = match self.settings.algorithm {
            PlannerAlgorithm::RrtStarApf => self.apf_step(),
            // [`AnyPlanner`](crate::AnyPlanner) builds an `RrtStar` for the RRT* variants
            // only; one built by hand for another algorithm runs plain RRT*.
            _ => self.uniform_step(),
        };
        let Some((x_new, checked, radius)) = step else {
            return;
        };
        if !self.space.contains(&x_new) {
            self.stats.rejected += 1;
            return;
        }
        // A node already there (the free-field step from a node already expanded toward
        // the goal lands on its child, bit for bit) adds nothing to the tree.
        if let Some(n) = self.index.nearest(&x_new) {
            if (self.nodes[n].p - x_new).norm() <= DUPLICATE_DISTANCE {
                self.stats.duplicates += 1;
                return;
            }
        }
        let Some(new) = self.insert(x_new, radius, checked) else {
            self.stats.rejected += 1;
            return;
        };
        if self.goal.is_none() {
            let d = (x_new - self.problem.goal).norm();
            if d == 0.0 {
                self.goal = Some(new);
            } else if d < self.problem.goal_radius {
                let goal = self.problem.goal;
                match self.insert(goal, radius.max(d), None) {
                    Some(g) => self.goal = Some(g),
                    None => self.near_goal = self.near_goal.or(Some(new)),
                }
            }
            if self.goal.is_some() {
                self.stats.first_solution_iteration = Some(self.stats.iterations + 1);
            }
        }
        if let Some(g) = self.goal {
            let cost = self.nodes[g].cost;
            if self
                .stats
                .cost_history
                .last()
                .is_none_or(|&(_, c)| cost < c)
            {
                self.stats
                    .cost_history
                    .push((self.stats.iterations + 1, cost));
            }
        }
    }

    fn current_status(&self) -> PlannerStatus {
        if self.goal.is_some() {
            PlannerStatus::ExactSolution
        } else if self.near_goal.is_some() {
            PlannerStatus::ApproximateSolution
        } else {
            PlannerStatus::Timeout {
                approximate: self.nodes.len() > 1,
            }
        }
    }
}

impl<C: StateValidityChecker + MotionValidator> Planner for RrtStar<C> {
    type Checker = C;

    fn solve(&mut self, termination: &Termination) -> PlannerStatus {
        let t0 = Instant::now();
        let before = self.stats.elapsed;
        if let Some(s @ (PlannerStatus::InvalidStart | PlannerStatus::InvalidGoal)) = self.status {
            return s;
        }
        if self.nodes.is_empty() {
            let status = if !self.checker.is_valid(&self.problem.start) {
                Some(PlannerStatus::InvalidStart)
            } else if !self.checker.is_valid(&self.problem.goal) {
                Some(PlannerStatus::InvalidGoal)
            } else {
                None
            };
            if let Some(s) = status {
                self.status = Some(s);
                self.stats.elapsed += t0.elapsed();
                return s;
            }
            let start = self.problem.start;
            self.push_node(start, None, 0.0);
            if (start - self.problem.goal).norm() == 0.0 {
                self.goal = Some(0);
                self.stats.first_solution_iteration = Some(0);
                self.stats.first_solution_time = Some(Duration::ZERO);
                self.stats.cost_history.push((0, 0.0));
            }
        }
        loop {
            let progress = Progress {
                iterations: self.stats.iterations,
                elapsed: t0.elapsed(),
                solved: self.goal.is_some(),
            };
            if termination.should_stop(&progress) {
                break;
            }
            let solved = self.goal.is_some();
            self.iterate();
            self.stats.iterations += 1;
            if !solved && self.goal.is_some() {
                self.stats.first_solution_time = Some(before + t0.elapsed());
            }
        }
        self.stats.tree_size = self.nodes.len();
        self.stats.elapsed = before + t0.elapsed();
        let s = self.current_status();
        self.status = Some(s);
        s
    }

    fn solution(&self) -> Option<Path> {
        if let Some(g) = self.goal {
            return Some(self.path_to(g));
        }
        if let Some(n) = self.near_goal {
            return Some(self.path_to(n));
        }
        (self.nodes.len() > 1).then(|| self.path_to(self.closest.1))
    }

    fn stats(&self) -> &PlannerStats {
        &self.stats
    }

    fn name(&self) -> &'static str {
        self.settings.algorithm.name()
    }

    fn checker(&self) -> &C {
        &self.checker
    }

    fn space(&self) -> &StateSpace {
        &self.space
    }

    fn problem(&self) -> &ProblemDefinition {
        &self.problem
    }

    fn settings(&self) -> &PlannerSettings {
        &self.settings
    }
}
