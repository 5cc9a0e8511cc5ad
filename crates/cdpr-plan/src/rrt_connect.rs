//! RRT-Connect (J. J. Kuffner and S. M. LaValle, "RRT-Connect: An efficient approach to
//! single-query path planning", ICRA 2000, doi:10.1109/ROBOT.2000.844730), as OMPL's
//! `RRTConnect.cpp`.
//!
//! Two trees, one rooted at the start and one at the goal. Each iteration:
//! 1. `x_rand` uniform in the workspace box;
//! 2. **extend** the tree whose turn it is toward it: from its node nearest to `x_rand`, to
//!    `x_rand` itself when it is within `range`, else `range` along the way; the motion is
//!    checked in the direction the path will travel (from the node for the start tree, to
//!    it for the goal tree); an invalid one is *trapped* and the iteration ends;
//! 3. **connect** the other tree to the new node greedily: extend it toward that node
//!    again and again while each extension advances, until one reaches it (the trees
//!    meet: the path is the start tree's branch to the node, then the goal tree's branch
//!    from it to the goal) or is trapped;
//! 4. the trees swap roles.
//!
//! `range` is `planner.range` (default 0.2 × the workspace's diagonal, OMPL's). There is
//! no goal bias and no goal region: the goal is the second tree's root, so a solution
//! ends at the goal exactly. The planner stops at its first solution whatever the
//! termination (it does not improve a path; `anytime` is not read). Without one, the
//! approximate path is the start tree's branch to its node nearest the goal.
//!
//! Everything random comes from one `ChaCha8Rng` seeded with `planner.seed` (three draws
//! per iteration), and nearest-node ties go to the smaller index ([`NearestIndex`]): the
//! same seed gives the same trees and path, bit for bit.

use crate::algorithm::{AlgorithmSettings, PlannerAlgorithm, RrtConnectSettings};
use crate::nearest::NearestIndex;
use crate::path::Path;
use crate::planner::{Planner, PlannerStats, PlannerStatus};
use crate::problem::ProblemDefinition;
use crate::settings::PlannerSettings;
use crate::space::StateSpace;
use crate::termination::{Progress, Termination};
use crate::validity::{MotionValidator, StateValidityChecker};
use nalgebra::Vector3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::time::{Duration, Instant};

/// One tree: positions, parents (toward its root) and the nearest-node index.
#[derive(Debug, Clone, Default)]
struct Tree {
    points: Vec<Vector3<f64>>,
    parents: Vec<Option<usize>>,
    index: NearestIndex,
}

impl Tree {
    fn push(&mut self, p: Vector3<f64>, parent: Option<usize>) -> usize {
        self.points.push(p);
        self.parents.push(parent);
        self.index.insert(p);
        self.points.len() - 1
    }

    /// The positions from node `i` to the root.
    fn branch(&self, mut i: usize) -> Vec<Vector3<f64>> {
        let mut pts = vec![self.points[i]];
        while let Some(p) = self.parents[i] {
            pts.push(self.points[p]);
            i = p;
        }
        pts
    }
}

/// The outcome of one extension (OMPL's `GrowState`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Grow {
    /// No valid motion toward the target.
    Trapped,
    /// A node `range` closer to the target was added.
    Advanced(usize),
    /// The node at the target (added, or already there).
    Reached(usize),
}

/// The start tree (0) and the goal tree (1).
const START: usize = 0;
const GOAL: usize = 1;

/// Bidirectional RRT-Connect over any checker (module docs).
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
/// let settings = PlannerSettings::default().with_algorithm(PlannerAlgorithm::RrtConnect);
/// let mut planner = RrtConnect::new(space, world, problem.clone(), settings);
/// let status = planner.solve(&Termination::Iterations(5000));
/// assert_eq!(status, PlannerStatus::ExactSolution);
/// let path = planner.solution().unwrap();
/// assert_eq!((path.waypoints[0], *path.waypoints.last().unwrap()), (problem.start, problem.goal));
/// assert!(path.length() > 0.8); // the straight line (0.8 m) is blocked
/// // Every piece of it passes the motion check.
/// assert!(path.waypoints.windows(2).all(|w| planner.checker().check_motion(&w[0], &w[1])));
/// ```
#[derive(Debug, Clone)]
pub struct RrtConnect<C> {
    space: StateSpace,
    checker: C,
    problem: ProblemDefinition,
    settings: PlannerSettings,
    own: RrtConnectSettings,
    rng: ChaCha8Rng,
    trees: [Tree; 2],
    /// Which tree is extended next.
    turn: usize,
    /// The nodes where the trees met: (start tree's, goal tree's), the same position.
    connection: Option<(usize, usize)>,
    /// The start tree's node nearest the goal: (distance, node).
    closest: (f64, usize),
    stats: PlannerStats,
    status: Option<PlannerStatus>,
}

impl<C: StateValidityChecker + MotionValidator> RrtConnect<C> {
    /// A planner for `problem` in `space` with `checker`; it reads `settings.seed`, the
    /// budget and `settings.range` ([`RrtConnectSettings::KEYS`]).
    pub fn new(
        space: StateSpace,
        checker: C,
        problem: ProblemDefinition,
        settings: PlannerSettings,
    ) -> Self {
        let diagonal = space.max_extent();
        let own = match settings.algorithm_settings(diagonal) {
            AlgorithmSettings::RrtConnect(own) => own,
            // Built for another algorithm by hand: its `range` all the same.
            _ => RrtConnectSettings {
                range: settings
                    .clone()
                    .resolved_for(diagonal)
                    .range
                    .unwrap_or_default(),
            },
        };
        let settings = settings.resolved_for(diagonal);
        Self {
            rng: ChaCha8Rng::seed_from_u64(settings.seed),
            space,
            checker,
            problem,
            settings,
            own,
            trees: [Tree::default(), Tree::default()],
            turn: START,
            connection: None,
            closest: (f64::INFINITY, 0),
            stats: PlannerStats::default(),
            status: None,
        }
    }

    /// Its own settings.
    pub fn own_settings(&self) -> &RrtConnectSettings {
        &self.own
    }

    /// Both trees' edges `(parent, child)` as positions, m: the start tree's, then the
    /// goal tree's.
    pub fn edges(&self) -> Vec<(Vector3<f64>, Vector3<f64>)> {
        self.trees
            .iter()
            .flat_map(|t| {
                t.parents
                    .iter()
                    .enumerate()
                    .filter_map(|(i, p)| p.map(|p| (t.points[p], t.points[i])))
            })
            .collect()
    }

    /// Sizes of the start and goal trees.
    pub fn tree_sizes(&self) -> [usize; 2] {
        [
            self.trees[START].points.len(),
            self.trees[GOAL].points.len(),
        ]
    }

    fn push(&mut self, t: usize, p: Vector3<f64>, parent: Option<usize>) -> usize {
        let i = self.trees[t].push(p, parent);
        if t == START {
            let d = (p - self.problem.goal).norm();
            if d < self.closest.0 {
                self.closest = (d, i);
            }
        }
        i
    }

    /// Step 2's extension of tree `t` toward `target`.
    fn grow(&mut self, t: usize, target: &Vector3<f64>) -> Grow {
        let Some(near) = self.trees[t].index.nearest(target) else {
            return Grow::Trapped;
        };
        let x_near = self.trees[t].points[near];
        let d = (target - x_near).norm();
        if d == 0.0 {
            return Grow::Reached(near);
        }
        let (x_new, reached) = if d > self.own.range {
            (x_near + (target - x_near) * (self.own.range / d), false)
        } else {
            (*target, true)
        };
        if x_new == x_near {
            return Grow::Trapped;
        }
        // The direction of travel: away from the start, toward the goal.
        let valid = if t == START {
            self.checker.check_motion(&x_near, &x_new)
        } else {
            self.checker.check_motion(&x_new, &x_near)
        };
        if !valid {
            return Grow::Trapped;
        }
        let i = self.push(t, x_new, Some(near));
        if reached {
            Grow::Reached(i)
        } else {
            Grow::Advanced(i)
        }
    }

    fn iterate(&mut self) {
        let (t, other) = (self.turn, 1 - self.turn);
        self.turn = other;
        let x_rand = self.space.sample_uniform(&mut self.rng);
        let added = match self.grow(t, &x_rand) {
            Grow::Trapped => {
                self.stats.rejected += 1;
                return;
            }
            Grow::Advanced(i) | Grow::Reached(i) => i,
        };
        let target = self.trees[t].points[added];
        loop {
            match self.grow(other, &target) {
                Grow::Advanced(_) => continue,
                Grow::Trapped => return,
                Grow::Reached(j) => {
                    self.connection = Some(if t == START { (added, j) } else { (j, added) });
                    return;
                }
            }
        }
    }

    fn joined(&self, (s, g): (usize, usize)) -> Path {
        let mut pts = self.trees[START].branch(s);
        pts.reverse();
        // The trees meet at one position, held by a node of each: kept once.
        pts.extend(self.trees[GOAL].branch(g).into_iter().skip(1));
        Path::new(pts)
    }

    fn tree_size(&self) -> usize {
        self.trees.iter().map(|t| t.points.len()).sum()
    }
}

impl<C: StateValidityChecker + MotionValidator> Planner for RrtConnect<C> {
    type Checker = C;

    fn solve(&mut self, termination: &Termination) -> PlannerStatus {
        let t0 = Instant::now();
        let before = self.stats.elapsed;
        if let Some(s @ (PlannerStatus::InvalidStart | PlannerStatus::InvalidGoal)) = self.status {
            return s;
        }
        if self.trees[START].points.is_empty() {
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
            let (start, goal) = (self.problem.start, self.problem.goal);
            self.push(START, start, None);
            self.push(GOAL, goal, None);
            if start == goal {
                self.connection = Some((0, 0));
                self.stats.first_solution_iteration = Some(0);
                self.stats.first_solution_time = Some(Duration::ZERO);
                self.stats.cost_history.push((0, 0.0));
            }
        }
        // Not an anytime planner: a solution ends every `solve`.
        while self.connection.is_none() {
            let progress = Progress {
                iterations: self.stats.iterations,
                elapsed: t0.elapsed(),
                solved: false,
            };
            if termination.should_stop(&progress) {
                break;
            }
            self.iterate();
            self.stats.iterations += 1;
            if let Some(c) = self.connection {
                self.stats.first_solution_iteration = Some(self.stats.iterations);
                self.stats.first_solution_time = Some(before + t0.elapsed());
                let cost = self.joined(c).length();
                self.stats.cost_history.push((self.stats.iterations, cost));
            }
        }
        self.stats.tree_size = self.tree_size();
        self.stats.elapsed = before + t0.elapsed();
        let s = if self.connection.is_some() {
            PlannerStatus::ExactSolution
        } else {
            PlannerStatus::Timeout {
                approximate: self.trees[START].points.len() > 1,
            }
        };
        self.status = Some(s);
        s
    }

    fn solution(&self) -> Option<Path> {
        if let Some(c) = self.connection {
            return Some(self.joined(c));
        }
        (self.trees[START].points.len() > 1).then(|| {
            let mut pts = self.trees[START].branch(self.closest.1);
            pts.reverse();
            Path::new(pts)
        })
    }

    fn stats(&self) -> &PlannerStats {
        &self.stats
    }

    fn name(&self) -> &'static str {
        PlannerAlgorithm::RrtConnect.name()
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

#[cfg(test)]
mod test {
    use super::*;
    use crate::validity::SphereWorld;
    use cdpr_model::Aabb;

    fn world() -> (StateSpace, SphereWorld, ProblemDefinition) {
        let ws = Aabb::new(Vector3::zeros(), Vector3::repeat(1.0));
        let spheres = vec![(Vector3::new(0.5, 0.5, 0.5), 0.25)];
        (
            StateSpace::new(ws, Vector3::zeros()),
            SphereWorld::new(ws, spheres, 0.05, 0.01),
            ProblemDefinition::new(
                Vector3::new(0.5, 0.5, 0.1),
                Vector3::new(0.5, 0.5, 0.9),
                0.02,
            ),
        )
    }

    fn settings(seed: u64, range: f64) -> PlannerSettings {
        PlannerSettings::default()
            .with_algorithm(crate::PlannerAlgorithm::RrtConnect)
            .with_seed(seed)
            .with_range(range)
    }

    #[test]
    fn every_edge_is_at_most_range_long_and_both_trees_grow() {
        let (space, world, problem) = world();
        let mut p = RrtConnect::new(space, world, problem, settings(3, 0.1));
        assert_eq!(
            p.solve(&Termination::Iterations(10_000)),
            PlannerStatus::ExactSolution
        );
        let edges = p.edges();
        assert!(edges.iter().all(|(a, b)| (b - a).norm() <= 0.1 + 1e-12));
        let [s, g] = p.tree_sizes();
        assert!(s > 1 && g > 1, "{s} {g}");
        assert_eq!(p.stats().tree_size, s + g);
        // Every waypoint of the path is a node of one of the trees, and the pieces are
        // edges: no piece longer than `range`.
        let path = p.solution().unwrap();
        assert!(
            path.waypoints
                .windows(2)
                .all(|w| (w[1] - w[0]).norm() <= 0.1 + 1e-12)
        );
        assert_eq!(
            p.stats().cost_history,
            vec![(p.stats().iterations, path.length())]
        );
    }

    #[test]
    fn a_solution_ends_the_search_and_a_second_solve_changes_nothing() {
        let (space, world, problem) = world();
        let mut p = RrtConnect::new(space, world, problem, settings(1, 0.2));
        // No first-solution condition: it stops at the solution anyway.
        assert!(p.solve(&Termination::Iterations(100_000)).is_exact());
        let (iterations, path) = (p.stats().iterations, p.solution());
        assert!(iterations < 100_000);
        assert!(p.solve(&Termination::Iterations(100_000)).is_exact());
        assert_eq!((p.stats().iterations, p.solution()), (iterations, path));
    }

    #[test]
    fn an_invalid_goal_is_reported_and_a_start_at_the_goal_is_solved_at_once() {
        let (space, world, mut problem) = world();
        problem.goal = Vector3::new(0.5, 0.5, 0.5); // inside the sphere
        let mut p = RrtConnect::new(
            space.clone(),
            world.clone(),
            problem.clone(),
            settings(1, 0.2),
        );
        assert_eq!(
            p.solve(&Termination::Iterations(100)),
            PlannerStatus::InvalidGoal
        );
        assert_eq!(p.solution(), None);
        // Start and goal the same point: solved at once, a path of one point.
        problem.goal = problem.start;
        let mut p = RrtConnect::new(space, world, problem.clone(), settings(1, 0.2));
        assert!(p.solve(&Termination::Iterations(0)).is_exact());
        assert_eq!(p.solution().unwrap().waypoints, vec![problem.start]);
    }
}
