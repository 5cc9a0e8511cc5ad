//! The trigger walk along a discretised path (\[P1\] §IV, docs/conventions.md, "Reconfiguration"): before moving from
//! point `k` to `k+1`, check with the current anchors that tensions are feasible at `k+1`
//! and that every cable's swept triangle keeps `D_min`; if not, reconfigure at `k` with a
//! particle swarm over the reach boxes, then move on.
//!
//! Two modes: [`Mode::Paper`] minimises `Σt / ‖K‖` for the segment at hand;
//! [`Mode::LookAhead`] (beyond the paper) first maximises how many of the following
//! segments the new anchors also serve, so that fewer reconfigurations are needed.

use crate::certify::{Certificate, CertifyOptions, certify_no_anchor};
use crate::error::{ReconfigError, Unsolvable};
use crate::margins::{SegmentMargins, segment_margins};
use crate::problem::{Assessment, Constraint, Margin, Reachable, SegmentProblem};
use crate::pso::{Evaluation, Objective, ParticleSwarm, PsoError, StopReason};
use crate::settings::ReconfigSettings;
use cdpr_collide::Collider;
use cdpr_model::budget::Budget;
use cdpr_model::{Aabb, Load, Pose, Robot};
use nalgebra::Vector3;
use serde::Serialize;

mod mode;
pub use mode::{HORIZON, Mode};

/// What the swarm did at one reconfiguration.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Search {
    /// Iterations run.
    pub iterations: usize,
    /// Objective evaluations.
    pub evaluations: usize,
    /// `Σt / ‖K‖` of the chosen anchors at point `k+1`.
    pub objective: f64,
    /// Following segments the new anchors also serve without a trigger (look-ahead).
    pub valid_ahead: usize,
    /// Every constraint's margin at the chosen anchors.
    pub margins: Vec<Margin>,
}

/// One segment `k → k+1` of the walk.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Segment {
    /// `k`.
    pub index: usize,
    /// Point `k` as `[x, y, z, α, β, γ]` (m, rad).
    pub from: [f64; 6],
    /// Point `k+1`.
    pub to: [f64; 6],
    /// The anchors used along the segment, m.
    pub anchors: Vec<[f64; 3]>,
    /// Tensions at point `k+1` with the configured policy, N.
    pub tensions: Vec<f64>,
    /// Distance of the platform's swept body to the nearest obstacle, m (∞ without;
    /// serialised as `"unbounded"`).
    #[serde(serialize_with = "cdpr_model::unbounded::serialize")]
    pub platform_clearance: f64,
    /// Per cable, distance of its swept triangle to the nearest obstacle, m.
    #[serde(serialize_with = "cdpr_model::unbounded::serialize_all")]
    pub cable_clearance: Vec<f64>,
    /// Whether the anchors were moved at point `k`, before this segment.
    pub reconfigured: bool,
    /// The search, when reconfigured (absent otherwise).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub search: Option<Search>,
    /// Every constraint's margin on this segment with its anchors
    /// ([`crate::margins::SegmentMargins`]): all ≥ 0 (or unbounded) on a served segment.
    pub margins: SegmentMargins,
}

/// The whole walk.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Walk {
    /// One entry per segment.
    pub segments: Vec<Segment>,
    /// How many times the anchors moved.
    pub reconfigurations: usize,
    /// The anchors at the end, m.
    pub final_anchors: Vec<[f64; 3]>,
}

/// The walk's inputs besides the path.
#[derive(Debug, Clone, Copy)]
pub struct Context<'a> {
    /// The robot with its initial anchors and reach boxes.
    pub robot: &'a Robot,
    /// Obstacles and platform.
    pub collider: &'a Collider,
    /// Load besides gravity.
    pub load: &'a Load,
    /// Settings.
    pub config: &'a ReconfigSettings,
    /// The mode.
    pub mode: Mode,
}

/// The walk's wall-time budget, if any, and the path's segment count for the message.
struct Deadline {
    budget: Option<Budget>,
    segments: usize,
}

impl Deadline {
    /// [`ReconfigError::TimeLimit`] at `segment` once the budget is spent.
    fn check(&self, segment: usize) -> Result<(), ReconfigError> {
        match self.budget {
            Some(b) if b.exceeded() => Err(self.spent(segment)),
            _ => Ok(()),
        }
    }

    fn spent(&self, segment: usize) -> ReconfigError {
        ReconfigError::TimeLimit {
            limit: self
                .budget
                .map_or(f64::INFINITY, |b| b.limit().as_secs_f64()),
            segment,
            segments: self.segments,
        }
    }
}

/// Poses along each segment, both ends included, at which the walk checks the tensions
/// its policy picks against their bounds ([`SegmentMargins::tension_low`], `_high`).
pub const TENSION_SAMPLES: usize = 5;

fn arr3(v: &Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

impl<'a> Context<'a> {
    fn problem<'b>(&'b self, robot: &'b Robot, path: &[Pose], k: usize) -> SegmentProblem<'b> {
        SegmentProblem {
            robot,
            collider: self.collider,
            load: self.load,
            config: self.config,
            index: k,
            from: path[k],
            to: path[k + 1],
        }
    }

    fn kind(&self, obstacle: Option<usize>) -> Option<&'static str> {
        obstacle
            .and_then(|o| self.collider.obstacles.obstacles().get(o))
            .map(|o| o.kind())
    }

    /// How many segments after `k` the robot `moved` serves without a trigger.
    fn valid_ahead(&self, moved: &Robot, path: &[Pose], k: usize, horizon: usize) -> usize {
        let mut count = 0;
        for j in k + 1..(k + 1).saturating_add(horizon).min(path.len() - 1) {
            match self.problem(moved, path, j).triggers() {
                Ok(false) => count += 1,
                _ => break,
            }
        }
        count
    }

    /// Walks `path`, reconfiguring where the trigger fires.
    ///
    /// # Errors
    /// [`ReconfigError::Unsolvable`] naming the segment and the constraints the search
    /// found no anchor positions for (proven impossible where the certifier proved it); [`ReconfigError::ShortPath`]; errors of the layers below for bad
    /// input.
    pub fn walk(&self, path: &[Pose]) -> Result<Walk, ReconfigError> {
        self.walk_bounded(path, None)
    }

    /// [`Context::walk`] within a wall-time budget: the budget is checked before each
    /// segment, between the goal check's searches and between the swarm's iterations, so
    /// the walk stops soon after it runs out — with [`ReconfigError::TimeLimit`], never
    /// with a partial walk (what a walk finds within its budget does not depend on the
    /// machine's speed).
    ///
    /// # Errors
    /// As [`Context::walk`], and [`ReconfigError::TimeLimit`].
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::Collider;
    /// use cdpr_model::{Scene, budget::Budget, examples};
    /// use cdpr_reconfig::{Context, Mode, ReconfigError, ReconfigSettings};
    /// let scene = Scene::from_json_str(examples::S1_PAPER).unwrap();
    /// let collider = Collider::from_scene(&scene).unwrap();
    /// let config = ReconfigSettings::default();
    /// let context = Context { robot: &scene.robot, collider: &collider, load: &scene.load,
    ///     config: &config, mode: Mode::Paper };
    /// let task = scene.task.as_ref().unwrap();
    /// let path = [task.start_pose(), task.goal_pose()];
    /// // A budget already spent: the walk stops before its first segment.
    /// let spent = Budget::new(std::time::Duration::ZERO);
    /// let e = context.walk_within(&path, spent).unwrap_err();
    /// assert!(matches!(e, ReconfigError::TimeLimit { segment: 0, segments: 1, .. }), "{e}");
    /// assert_eq!(e.to_string(), "time limit of 0 s reached at segment 0 of 1 (planner.time_limit)");
    /// ```
    pub fn walk_within(&self, path: &[Pose], budget: Budget) -> Result<Walk, ReconfigError> {
        self.walk_bounded(path, Some(budget))
    }

    fn walk_bounded(&self, path: &[Pose], budget: Option<Budget>) -> Result<Walk, ReconfigError> {
        if path.len() < 2 {
            return Err(ReconfigError::ShortPath { points: path.len() });
        }
        let deadline = Deadline {
            budget,
            segments: path.len() - 1,
        };
        self.check_goal(path, &deadline)?;
        let mut robot = self.robot.clone();
        let mut segments = Vec::with_capacity(path.len() - 1);
        let mut reconfigurations = 0;
        for k in 0..path.len() - 1 {
            deadline.check(k)?;
            let problem = self.problem(&robot, path, k);
            let current: Vec<Vector3<f64>> = robot.anchors();
            let mut margins = segment_margins(&problem, &current, false, TENSION_SAMPLES)?;
            let mut search = None;
            // The trigger, and every other constraint's margin with the current anchors:
            // no segment is served with a negative margin.
            if problem.triggers()? || !margins.all_hold() {
                let (anchors, found) = self.reconfigure(&problem, path, &deadline)?;
                margins = segment_margins(&problem, &anchors, true, TENSION_SAMPLES)?;
                if !margins.all_hold() {
                    let a = problem.assess(&anchors)?;
                    return Err(self.unsolvable(&problem, &anchors, &a));
                }
                robot = robot.with_anchors(&anchors)?;
                reconfigurations += 1;
                search = Some(found);
            }
            segments.push(self.record(&robot, path, k, search, margins)?);
        }
        let final_anchors = robot.anchors().iter().map(arr3).collect();
        Ok(Walk {
            segments,
            reconfigurations,
            final_anchors,
        })
    }

    fn record(
        &self,
        robot: &Robot,
        path: &[Pose],
        k: usize,
        search: Option<Search>,
        margins: SegmentMargins,
    ) -> Result<Segment, ReconfigError> {
        let (from, to) = (&path[k], &path[k + 1]);
        let platform_clearance = self
            .collider
            .platform_motion(from, to)?
            .map_or(f64::INFINITY, |n| n.distance());
        let cable_clearance = self
            .collider
            .cables_motion(robot, from, to)?
            .into_iter()
            .map(|n| n.map_or(f64::INFINITY, |n| n.distance()))
            .collect();
        let ns = cdpr_tension::TensionProblem::at_pose(robot, to, self.load)?;
        let policy = self.config.tension_policy;
        let method = crate::problem::tension_method(policy, ns.redundancy());
        let tensions = ns
            .distribute(method, Some(policy))?
            .tensions
            .map(|t| t.as_slice().to_vec())
            .unwrap_or_default();
        Ok(Segment {
            index: k,
            from: from.to_array(),
            to: to.to_array(),
            anchors: robot.anchors().iter().map(arr3).collect(),
            tensions,
            platform_clearance,
            cable_clearance,
            reconfigured: search.is_some(),
            search,
            margins,
        })
    }

    /// Fails early when, at the path's last point, some cable cannot be kept `D_min` from
    /// the obstacles by any anchor position in its reach box: then no path ending there
    /// can be served, whatever the reconfigurations on the way.
    fn check_goal(&self, path: &[Pose], deadline: &Deadline) -> Result<(), ReconfigError> {
        let last = path.len() - 1;
        let goal = &path[last];
        let problem = self.problem(self.robot, path, last - 1);
        let bounds = problem.bounds();
        let d_min = self.config.d_min;
        let mut reachable = Vec::new();
        for i in 0..self.robot.cables.len() {
            deadline.check(last - 1)?;
            let clearance = |x: &[f64]| -> (f64, Option<usize>) {
                let mut anchors: Vec<Vector3<f64>> = self.robot.anchors();
                anchors[i] = Vector3::new(x[0], x[1], x[2]);
                let near = self
                    .robot
                    .with_anchors(&anchors)
                    .ok()
                    .and_then(|r| cdpr_collide::cable::segment(&r, i, goal).ok())
                    .and_then(|body| self.collider.obstacles.nearest(&body));
                near.map_or((f64::INFINITY, None), |n| (n.distance(), Some(n.obstacle)))
            };
            let current = self.robot.cables[i].anchor;
            if clearance(&[current.x, current.y, current.z]).0 >= d_min {
                continue;
            }
            let (best_clearance, obstacle) =
                self.best_clearance_in_box(&bounds, i, &current, &clearance)?;
            if best_clearance < d_min {
                // The swarm found none: prove it (or find one) over the cable's own box.
                let certificate = certify_no_anchor(
                    &own_box(&bounds, i),
                    d_min,
                    |a: &Vector3<f64>| clearance(&[a.x, a.y, a.z]).0,
                    &CertifyOptions::default(),
                )?;
                if matches!(certificate, Certificate::Found { .. }) {
                    continue;
                }
                reachable.push(Reachable {
                    constraint: Constraint::CableAtPoint {
                        cable: i,
                        point: last,
                    },
                    best_clearance: best_clearance.max(certificate.best()),
                    required: d_min,
                    obstacle,
                    obstacle_kind: self.kind(obstacle),
                    certificate: Some(certificate),
                });
            }
        }
        if reachable.is_empty() {
            return Ok(());
        }
        let violated = reachable
            .iter()
            .map(|r| Margin {
                constraint: r.constraint,
                margin: r.best_clearance - d_min,
                obstacle: r.obstacle,
            })
            .collect();
        Err(ReconfigError::Unsolvable(Box::new(Unsolvable {
            segment: last - 1,
            from: path[last - 1],
            to: *goal,
            violated,
            reachable,
            fixed_anchors: self.robot.reach.is_none(),
        })))
    }

    /// The best `clearance` (m, and the obstacle it is measured to) that cable `cable`'s
    /// anchor alone reaches over its own box in `bounds` (the segment's search box), from
    /// `start`: a 20-particle swarm of 60 iterations maximises `min(clearance, cap)`, `cap
    /// = max(D_min, 1 m)` (clear is clear: the search need not go further), and `clearance`
    /// is evaluated again where it ends.
    fn best_clearance_in_box<C>(
        &self,
        bounds: &[(f64, f64)],
        cable: usize,
        start: &Vector3<f64>,
        clearance: &C,
    ) -> Result<(f64, Option<usize>), PsoError>
    where
        C: Fn(&[f64]) -> (f64, Option<usize>) + Sync,
    {
        let cap = self.config.d_min.max(1.0);
        let own = bounds[3 * cable..3 * cable + 3].to_vec();
        let found = ParticleSwarm::new(own, 20)
            .with_max_iterations(60)
            .with_seed(self.config.seed)
            .with_initial_positions(vec![vec![start.x, start.y, start.z]])
            .minimize(&|x: &[f64]| Evaluation::feasible(-clearance(x).0.min(cap)))?;
        Ok(clearance(&found.position))
    }

    /// Runs the swarm for the segment of `problem`; the chosen anchors and the search.
    fn reconfigure(
        &self,
        problem: &SegmentProblem<'_>,
        path: &[Pose],
        deadline: &Deadline,
    ) -> Result<(Vec<Vector3<f64>>, Search), ReconfigError> {
        let mut swarm = ParticleSwarm::new(problem.bounds(), self.config.particles)
            .with_max_iterations(self.config.iterations)
            .with_seed(self.config.seed.wrapping_add(problem.index as u64))
            .with_initial_positions(vec![problem.current()]);
        if let Some(b) = deadline.budget {
            swarm = swarm.with_budget(b);
        }
        let result = match self.mode {
            Mode::Paper => swarm.minimize(problem)?,
            // No look-ahead reaches past the path's end: clamping there changes the
            // objective by a constant only, and keeps `horizon - ahead` exact in f64.
            Mode::LookAhead { horizon } => swarm.minimize(&LookAhead {
                context: self,
                problem,
                path,
                horizon: horizon.min(path.len()),
            })?,
        };
        if result.stop == StopReason::TimeLimit {
            // What a swarm cut short found depends on the machine's speed: not an answer.
            return Err(deadline.spent(problem.index));
        }
        let anchors = SegmentProblem::anchors(&result.position);
        let assessment = problem.assess(&anchors)?;
        if !assessment.is_feasible() {
            return Err(self.unsolvable(problem, &anchors, &assessment));
        }
        let moved = problem.robot.with_anchors(&anchors)?;
        let valid_ahead = match self.mode {
            Mode::Paper => self.valid_ahead(&moved, path, problem.index, path.len()),
            Mode::LookAhead { horizon } => self.valid_ahead(&moved, path, problem.index, horizon),
        };
        Ok((
            anchors,
            Search {
                iterations: result.iterations,
                evaluations: result.evaluations,
                objective: assessment.objective.unwrap_or(f64::NAN),
                valid_ahead,
                margins: assessment.margins,
            },
        ))
    }

    /// The error for a segment no candidate solves, with the best clearance each
    /// violated cable–obstacle constraint can reach over its own cable's box.
    fn unsolvable(
        &self,
        problem: &SegmentProblem<'_>,
        best: &[Vector3<f64>],
        a: &Assessment,
    ) -> ReconfigError {
        let violated: Vec<Margin> = a.violated().copied().collect();
        let bounds = problem.bounds();
        let mut reachable = Vec::new();
        for m in &violated {
            let cable = match m.constraint {
                Constraint::CableSweep { cable } | Constraint::AnchorMove { cable } => cable,
                _ => continue,
            };
            // The constraint depends on this cable's anchor alone: search its box.
            let clearance = |x: &[f64]| -> (f64, Option<usize>) {
                let mut anchors = best.to_vec();
                anchors[cable] = Vector3::new(x[0], x[1], x[2]);
                let Ok(a) = problem.assess(&anchors) else {
                    return (f64::NEG_INFINITY, None);
                };
                a.margins
                    .iter()
                    .find(|n| n.constraint == m.constraint)
                    .map_or((f64::NEG_INFINITY, None), |n| {
                        (n.margin + self.config.d_min, n.obstacle)
                    })
            };
            let found = self.best_clearance_in_box(&bounds, cable, &best[cable], &clearance);
            let Ok((best_clearance, obstacle)) = found else {
                continue;
            };
            if best_clearance >= self.config.d_min {
                // This cable alone can be cleared; it is the combination that fails.
                continue;
            }
            // The swarm found none: prove it over the cable's box, or find one.
            let certificate = certify_no_anchor(
                &own_box(&bounds, cable),
                self.config.d_min,
                |a: &Vector3<f64>| one_cable_clearance(problem, best, cable, m.constraint, a),
                &CertifyOptions::default(),
            );
            let certificate = match certificate {
                Ok(Certificate::Found { .. }) => continue,
                Ok(c) => Some(c),
                Err(_) => None,
            };
            reachable.push(Reachable {
                constraint: m.constraint,
                best_clearance: certificate
                    .as_ref()
                    .map_or(best_clearance, |c| best_clearance.max(c.best())),
                required: self.config.d_min,
                obstacle,
                obstacle_kind: self.kind(obstacle),
                certificate,
            });
        }
        ReconfigError::Unsolvable(Box::new(Unsolvable {
            segment: problem.index,
            from: problem.from,
            to: problem.to,
            violated,
            reachable,
            fixed_anchors: self.robot.reach.is_none(),
        }))
    }
}

/// Cable `cable`'s own part of a search box of 3 coordinates per cable, as a box.
fn own_box(bounds: &[(f64, f64)], cable: usize) -> Aabb {
    let own = &bounds[3 * cable..3 * cable + 3];
    Aabb::new(
        Vector3::new(own[0].0, own[1].0, own[2].0),
        Vector3::new(own[0].1, own[1].1, own[2].1),
    )
}

/// The clearance of `constraint` (a [`Constraint::CableSweep`] or
/// [`Constraint::AnchorMove`] of `cable`) with `cable`'s anchor at `anchor` and the others
/// at `others`: its swept triangle's distance to the obstacles, 1-Lipschitz in `anchor`
/// ([`crate::certify`]); NaN where it cannot be computed (which proves nothing).
fn one_cable_clearance(
    problem: &SegmentProblem<'_>,
    others: &[Vector3<f64>],
    cable: usize,
    constraint: Constraint,
    anchor: &Vector3<f64>,
) -> f64 {
    let collider = problem.collider;
    let near = match constraint {
        Constraint::CableSweep { .. } => {
            let mut anchors = others.to_vec();
            anchors[cable] = *anchor;
            problem.robot.with_anchors(&anchors).ok().and_then(|robot| {
                cdpr_collide::cable::swept_by_platform(
                    &robot,
                    cable,
                    &problem.from,
                    &problem.to,
                    &collider.options,
                )
                .ok()
                .map(|swept| collider.obstacles.nearest_swept(&swept))
            })
        }
        Constraint::AnchorMove { .. } => {
            cdpr_collide::cable::swept_by_anchor(problem.robot, cable, &problem.from, anchor)
                .ok()
                .map(|body| collider.obstacles.nearest(&body))
        }
        _ => None,
    };
    near.map_or(f64::NAN, |n| n.map_or(f64::INFINITY, |n| n.distance()))
}

/// The look-ahead objective: `(horizon − valid following segments) + F / (1 + F)`, so that
/// serving more segments always wins and `F = Σt/‖K‖` breaks ties; the violation is the
/// segment's own.
struct LookAhead<'c, 'p> {
    context: &'c Context<'c>,
    problem: &'p SegmentProblem<'p>,
    path: &'p [Pose],
    horizon: usize,
}

impl Objective for LookAhead<'_, '_> {
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        let e = self.problem.evaluate(x);
        if !e.is_feasible() {
            return e;
        }
        let Ok(moved) = self.problem.robot.with_anchors(&SegmentProblem::anchors(x)) else {
            return Evaluation::new(f64::INFINITY, f64::INFINITY);
        };
        let ahead = self
            .context
            .valid_ahead(&moved, self.path, self.problem.index, self.horizon);
        Evaluation::feasible((self.horizon - ahead) as f64 + e.objective / (1.0 + e.objective))
    }
}

#[cfg(test)]
mod tests;
