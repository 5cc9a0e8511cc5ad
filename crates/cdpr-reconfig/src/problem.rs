//! The reconfiguration problem of one path segment (\[P1\] §IV, eqs. 17–18, in docs/conventions.md, "Reconfiguration"'s
//! reading): anchor positions inside their reach boxes that keep every constraint of the
//! segment `k → k+1`, minimising `F = Σ t_i / ‖K‖` at point `k+1`.
//!
//! Constraints, each with a margin (positive when met):
//!
//! | constraint | margin |
//! |---|---|
//! | tensions within `[t_min, t_max]` exist at point `k`, at `k+1` and at the segment's interior samples ([`crate::walk::TENSION_SAMPLES`]) | 0 when feasible, else minus the least total bound violation (N) |
//! | each cable's swept triangle for the platform's motion `k → k+1` | `d_i − D_min` (m) |
//! | each cable's triangle swept by its own anchor's move, platform at `k` | `d_i − D_min` (m) |
//! | each pair of cables at `k` and `k+1` | `d_ij − D_cable` (m) |
//! | no cable crosses the platform at `k` or `k+1` | minus the length inside (m) |
//!
//! The anchors' moves are listed after the constraints at the path points; the
//! optimiser's evaluation stops before them when an earlier one is violated.
//!
//! Anchors stay inside their boxes because the search space is the boxes. The total
//! violation handed to the optimiser is the sum of the negative margins, tensions
//! divided by the cable's range `t_max − t_min` so that every term is of order one.
//! Pairs of cables tied to the same attachment point are not compared.

use crate::settings::ReconfigSettings;
use cdpr_collide::{Collider, cable};
use cdpr_model::{Load, Pose, Robot, StiffnessMeasure};
use cdpr_tension::{Method, Policy, TensionProblem};
use nalgebra::Vector3;
use serde::Serialize;

use crate::error::ReconfigError;
use crate::pso::{Evaluation, Objective};
pub use crate::tension_margin::least_bound_violation;
use crate::tension_margin::tension_margin;

/// What a constraint is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Constraint {
    /// Feasible tensions at a path point.
    Tension {
        /// Path point index.
        point: usize,
    },
    /// Feasible tensions at an interior sample of a segment (`sample` of
    /// [`crate::walk::TENSION_SAMPLES`] − 1 evenly spaced steps from point `segment`).
    TensionAlong {
        /// Segment index `k`.
        segment: usize,
        /// Sample index, `1 … TENSION_SAMPLES − 2`.
        sample: usize,
    },
    /// A cable's swept triangle while the platform moves along the segment.
    CableSweep {
        /// Zero-based cable index.
        cable: usize,
    },
    /// The triangle a cable sweeps while its anchor moves to the new position.
    AnchorMove {
        /// Zero-based cable index.
        cable: usize,
    },
    /// Two cables' distance at a path point.
    CablePair {
        /// First cable (zero-based).
        i: usize,
        /// Second cable (zero-based).
        j: usize,
        /// Path point index.
        point: usize,
    },
    /// A cable's segment clear of obstacles with the platform resting at a path point
    /// (the walk checks the goal this way before it starts).
    CableAtPoint {
        /// Zero-based cable index.
        cable: usize,
        /// Path point index.
        point: usize,
    },
    /// A cable crossing the platform at a path point.
    PlatformCrossing {
        /// Zero-based cable index.
        cable: usize,
        /// Path point index.
        point: usize,
    },
}

impl std::fmt::Display for Constraint {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            Self::Tension { point } => write!(f, "feasible tensions at point {point}"),
            Self::TensionAlong { segment, sample } => write!(
                f,
                "feasible tensions {sample}/{} of the way along segment {segment}",
                crate::walk::TENSION_SAMPLES - 1
            ),
            Self::CableSweep { cable } => {
                write!(f, "cable {}'s swept triangle clear of obstacles", cable + 1)
            }
            Self::AnchorMove { cable } => {
                write!(f, "cable {}'s anchor move clear of obstacles", cable + 1)
            }
            Self::CablePair { i, j, point } => {
                write!(f, "cables {} and {} apart at point {point}", i + 1, j + 1)
            }
            Self::CableAtPoint { cable, point } => {
                write!(f, "cable {} clear of obstacles at point {point}", cable + 1)
            }
            Self::PlatformCrossing { cable, point } => {
                write!(
                    f,
                    "cable {} outside the platform at point {point}",
                    cable + 1
                )
            }
        }
    }
}

/// One constraint's margin: positive or zero when it holds.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Margin {
    /// The constraint.
    pub constraint: Constraint,
    /// Its margin (m, or N for tensions; `"unbounded"` when no obstacle bounds it).
    #[serde(serialize_with = "cdpr_model::unbounded::serialize")]
    pub margin: f64,
    /// The obstacle involved, where one is (the scene's `obstacles[index]`; absent
    /// otherwise).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub obstacle: Option<usize>,
}

/// How far one cable-obstacle constraint can be met at best, anchor anywhere in its box.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Reachable {
    /// The constraint ([`Constraint::CableSweep`] or [`Constraint::AnchorMove`]).
    pub constraint: Constraint,
    /// The best clearance found over the cable's reach box, m (`"unbounded"` without
    /// obstacles).
    #[serde(serialize_with = "cdpr_model::unbounded::serialize")]
    pub best_clearance: f64,
    /// The clearance required (`D_min`), m.
    pub required: f64,
    /// The nearest obstacle there (the scene's `obstacles[index]`; absent without).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub obstacle: Option<usize>,
    /// That obstacle's shape (`"cylinder"`, …; absent without).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub obstacle_kind: Option<&'static str>,
    /// The certifier's verdict over the cable's box, where it ran
    /// ([`crate::certify::certify_no_anchor`]): a proof with its bound, or undecided
    /// (absent from JSON when it did not run).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub certificate: Option<crate::certify::Certificate>,
}

impl std::fmt::Display for Reachable {
    /// `proven: … (bound …): so no anchor position … exists …` when the certifier proved
    /// it, `none found by the search: no anchor position … was found …` otherwise: a
    /// swarm's failure is never worded as a fact.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let what = match self.constraint {
            Constraint::CableSweep { cable } => format!(
                "anchor position in cable {}'s reach box that keeps its swept triangle",
                cable + 1
            ),
            Constraint::AnchorMove { cable } => format!(
                "anchor position in cable {}'s reach box that keeps its anchor's move",
                cable + 1
            ),
            Constraint::CableAtPoint { cable, point } => format!(
                "anchor position in cable {}'s reach box that keeps the cable, at point {point} (the path's end),",
                cable + 1
            ),
            other => format!("anchor position that meets {other}, keeping it"),
        };
        let to = self
            .obstacle
            .map(|o| {
                format!(
                    ", to obstacles[{o}] ({})",
                    self.obstacle_kind.unwrap_or("obstacle")
                )
            })
            .unwrap_or_default();
        let (d, best) = (self.required, self.best_clearance);
        match &self.certificate {
            Some(c @ crate::certify::Certificate::NoneExists { .. }) => write!(
                f,
                "{c}: so no {what} D_min = {d} m from the obstacles exists (best clearance {best:.4} m{to})"
            ),
            _ => write!(
                f,
                "none found by the search: no {what} D_min = {d} m from the obstacles was found (best clearance {best:.4} m{to}; not proven)"
            ),
        }
    }
}

/// Every margin of one candidate and its objective.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Assessment {
    /// The margins, in a fixed order.
    pub margins: Vec<Margin>,
    /// `Σt / ‖K‖` at point `k+1` (s/m-like: N over N/m), `None` when tensions are infeasible.
    pub objective: Option<f64>,
    /// The tensions chosen at point `k+1` (N), when feasible.
    pub tensions: Option<Vec<f64>>,
}

impl Assessment {
    /// The violated constraints.
    pub fn violated(&self) -> impl Iterator<Item = &Margin> {
        self.margins.iter().filter(|m| m.margin < 0.0)
    }

    /// Whether every constraint holds.
    pub fn is_feasible(&self) -> bool {
        self.violated().next().is_none() && self.objective.is_some()
    }
}

/// The segment `k → k+1` to reconfigure for, with everything needed to judge a candidate.
#[derive(Debug, Clone)]
pub struct SegmentProblem<'a> {
    /// The robot with its current (old) anchors.
    pub robot: &'a Robot,
    /// Obstacles and platform shape.
    pub collider: &'a Collider,
    /// The load besides gravity.
    pub load: &'a Load,
    /// Settings (`d_min`, policy, measure…).
    pub config: &'a ReconfigSettings,
    /// Index `k` of the segment's first point (for messages).
    pub index: usize,
    /// Point `k`.
    pub from: Pose,
    /// Point `k+1`.
    pub to: Pose,
}

/// The method that serves `policy` at redundancy `r`: the feasible set by half-plane
/// clipping for `r ≤ 2` (min-sum aside), the QP (or LP) otherwise.
///
/// # Example
/// ```
/// use cdpr_reconfig::problem::tension_method;
/// use cdpr_tension::{Method, Policy};
/// assert_eq!(tension_method(Policy::Centroid, 2), Method::Clip);
/// assert_eq!(tension_method(Policy::MinSum, 1), Method::Qp);
/// assert_eq!(tension_method(Policy::MinNorm, 3), Method::Qp);
/// ```
pub fn tension_method(policy: Policy, r: usize) -> Method {
    if r <= 2 && policy != Policy::MinSum {
        Method::Clip
    } else {
        Method::Qp
    }
}

/// `Σt / ‖K‖` with the configured policy and measure at the problem's pose.
fn objective(
    robot: &Robot,
    ns: TensionProblem,
    policy: Policy,
    measure: StiffnessMeasure,
) -> Option<(f64, Vec<f64>)> {
    let pose = ns.pose();
    let method = tension_method(policy, ns.redundancy());
    let d = ns.distribute(method, Some(policy)).ok()?;
    let t = d.tensions?;
    let k = robot.stiffness(&pose, &t).ok()?.measure(measure);
    (k > 0.0 && k.is_finite()).then(|| (t.sum() / k, t.as_slice().to_vec()))
}

impl SegmentProblem<'_> {
    /// The anchors a decision vector `x` (3 coordinates per cable) stands for.
    pub fn anchors(x: &[f64]) -> Vec<Vector3<f64>> {
        x.chunks(3)
            .map(|c| Vector3::new(c[0], c[1], c[2]))
            .collect()
    }

    /// Judges the anchors `anchors` for this segment.
    ///
    /// # Errors
    /// [`ReconfigError`] when the anchors are not one per cable or a pose is not finite.
    pub fn assess(&self, anchors: &[Vector3<f64>]) -> Result<Assessment, ReconfigError> {
        self.assess_staged(anchors, false, &mut |_, _| false)
    }

    /// As [`SegmentProblem::assess`]; with `staged`, stops after the constraints at the
    /// two path points and the cable sweeps when one of them is violated, leaving out the
    /// anchors' moves and the objective. The optimiser uses this: an infeasible candidate
    /// is then ranked by the violations found first, and half the distance queries are
    /// saved on most candidates. `stop` sees the margins after each tension margin and
    /// after the sweeps, and (staged) the objective before the anchors' moves, and ends
    /// the assessment there when it says so (the optimiser's candidate that cannot beat
    /// its particle's best; no stop for `|_, _| false`).
    fn assess_staged(
        &self,
        anchors: &[Vector3<f64>],
        staged: bool,
        stop: &mut dyn FnMut(&[Margin], Option<f64>) -> bool,
    ) -> Result<Assessment, ReconfigError> {
        let d_min = self.config.d_min;
        let moved = self.robot.with_anchors(anchors)?;
        let (k, k1) = (self.index, self.index + 1);
        // Tensions at the points and samples; per cable a sweep, a platform crossing at
        // each point and an anchor move; per pair of cables a distance at each point.
        let m = moved.cables.len();
        let mut margins = Vec::with_capacity(crate::walk::TENSION_SAMPLES + 4 * m + m * m);
        let stopped = |margins: Vec<Margin>| Assessment {
            margins,
            objective: None,
            tensions: None,
        };
        for (point, pose) in [(k, &self.from), (k1, &self.to)] {
            margins.push(Margin {
                constraint: Constraint::Tension { point },
                margin: tension_margin(&moved, pose, self.load),
                obstacle: None,
            });
            if stop(&margins, None) {
                return Ok(stopped(margins));
            }
        }
        // Between the ends too: the wrench-feasible set need not be convex along a line.
        let samples = crate::walk::TENSION_SAMPLES;
        for sample in 1..samples - 1 {
            let f = sample as f64 / (samples - 1) as f64;
            let pose = Pose::new(
                self.from.position.lerp(&self.to.position, f),
                self.from.euler.lerp(&self.to.euler, f),
            );
            margins.push(Margin {
                constraint: Constraint::TensionAlong { segment: k, sample },
                margin: tension_margin(&moved, &pose, self.load),
                obstacle: None,
            });
            if stop(&margins, None) {
                return Ok(stopped(margins));
            }
        }
        // Staged (the optimiser), only a violated sweep's distance matters: the others are
        // decided without computing theirs.
        let sweeps = if staged {
            self.collider
                .cables_motion_below(&moved, &self.from, &self.to, d_min)?
        } else {
            self.collider.cables_motion(&moved, &self.from, &self.to)?
        };
        for (i, near) in sweeps.into_iter().enumerate() {
            margins.push(Margin {
                constraint: Constraint::CableSweep { cable: i },
                margin: near.map_or(f64::INFINITY, |n| n.distance() - d_min),
                obstacle: near.map(|n| n.obstacle),
            });
        }
        if stop(&margins, None) {
            return Ok(stopped(margins));
        }
        for (point, pose) in [(k, &self.from), (k1, &self.to)] {
            for pair in cable::cable_pairs(&moved, pose)? {
                let (bi, bj) = (
                    moved.cables[pair.i].attachment,
                    moved.cables[pair.j].attachment,
                );
                if (bi - bj).norm() < 1e-9 {
                    continue;
                }
                margins.push(Margin {
                    constraint: Constraint::CablePair {
                        i: pair.i,
                        j: pair.j,
                        point,
                    },
                    margin: pair.segments.distance - self.config.cable_pair_clearance(),
                    obstacle: None,
                });
            }
            for (i, inside) in self
                .collider
                .cable_platform_interference(&moved, pose)?
                .into_iter()
                .enumerate()
            {
                margins.push(Margin {
                    constraint: Constraint::PlatformCrossing { cable: i, point },
                    margin: -inside,
                    obstacle: None,
                });
            }
        }
        if staged && margins.iter().any(|m| m.margin < 0.0) {
            return Ok(stopped(margins));
        }
        // The objective at k+1, where every margin so far holds (then tensions exist
        // there, m_to = 0). Staged, it is computed before the anchors' moves, so that a
        // candidate whose objective cannot beat the bound skips their distance queries.
        let value = |margins: &[Margin]| {
            margins.iter().all(|m| m.margin >= 0.0).then(|| {
                let ns = TensionProblem::at_pose(&moved, &self.to, self.load).ok()?;
                let (policy, measure) = (self.config.tension_policy, self.config.stiffness_measure);
                objective(&moved, ns, policy, measure)
            })?
        };
        let early = staged.then(|| value(&margins));
        if let Some(v) = &early
            && stop(&margins, Some(v.as_ref().map_or(f64::INFINITY, |v| v.0)))
        {
            return Ok(stopped(margins));
        }
        let moves = if staged {
            self.collider
                .anchors_motion_below(self.robot, &self.from, anchors, d_min)?
        } else {
            self.collider
                .anchors_motion(self.robot, &self.from, anchors)?
        };
        for (i, near) in moves.into_iter().enumerate() {
            margins.push(Margin {
                constraint: Constraint::AnchorMove { cable: i },
                margin: near.map_or(f64::INFINITY, |n| n.distance() - d_min),
                obstacle: near.map(|n| n.obstacle),
            });
        }
        let feasible = margins.iter().all(|m| m.margin >= 0.0);
        let (objective, tensions) = match early.unwrap_or_else(|| value(&margins)) {
            Some((f, t)) if feasible => (Some(f), Some(t)),
            _ => (None, None),
        };
        Ok(Assessment {
            margins,
            objective,
            tensions,
        })
    }

    /// The total violation of an assessment (dimensionless-ish: metres plus tension
    /// violations over the cables' ranges).
    pub fn violation(&self, a: &Assessment) -> f64 {
        let mut v = self.violation_sum(&a.margins);
        if v == 0.0 && a.objective.is_none() {
            // Constraints hold but no tension distribution could be chosen.
            v = 1e-9;
        }
        v
    }

    /// The sum over the violated `margins`, in their order, of [`SegmentProblem::violation`]'s
    /// terms.
    fn violation_sum(&self, margins: &[Margin]) -> f64 {
        let range = self
            .robot
            .cables
            .iter()
            .map(|c| c.t_max - c.t_min)
            .fold(f64::INFINITY, f64::min);
        margins
            .iter()
            .filter(|m| m.margin < 0.0)
            .map(|m| match m.constraint {
                Constraint::Tension { .. } => -m.margin / range,
                _ => -m.margin,
            })
            .sum()
    }

    /// Whether a candidate with `margins` so far, and its `objective` once known (∞ for
    /// none), cannot beat `bound` by Deb's rules, whatever the margins still to come: its
    /// violation only grows with them (a sum of positive terms in a fixed order, then at
    /// least 10⁻⁹ without an objective), and it would need a violation of 0 and an
    /// objective below a feasible bound's, or a violation below an infeasible bound's.
    fn cannot_beat(&self, margins: &[Margin], objective: Option<f64>, bound: &Evaluation) -> bool {
        let v = self.violation_sum(margins);
        if bound.is_feasible() {
            let below = |f: f64| f.partial_cmp(&bound.objective) == Some(std::cmp::Ordering::Less);
            v > 0.0 || objective.is_some_and(|f| !below(f))
        } else {
            v >= bound.violation
        }
    }

    /// The PSO's search box: each anchor's reach box, or its current position when the
    /// robot has none.
    pub fn bounds(&self) -> Vec<(f64, f64)> {
        let mut b = Vec::with_capacity(3 * self.robot.cables.len());
        for (i, c) in self.robot.cables.iter().enumerate() {
            for axis in 0..3 {
                b.push(match &self.robot.reach {
                    Some(reach) => (reach[i].min[axis], reach[i].max[axis]),
                    None => (c.anchor[axis], c.anchor[axis]),
                });
            }
        }
        b
    }

    /// The current anchors as a decision vector.
    pub fn current(&self) -> Vec<f64> {
        self.robot
            .anchors()
            .iter()
            .flat_map(|a| [a.x, a.y, a.z])
            .collect()
    }

    /// Whether the trigger fires for this segment with the current anchors: no feasible
    /// tensions at point `k+1`, or some cable's swept triangle closer than `D_min`
    /// (\[P1\] §IV, docs/conventions.md, "Reconfiguration").
    ///
    /// # Errors
    /// As [`SegmentProblem::assess`].
    pub fn triggers(&self) -> Result<bool, ReconfigError> {
        let m_to = tension_margin(self.robot, &self.to, self.load);
        if m_to < 0.0 {
            return Ok(true);
        }
        let d_min = self.config.d_min;
        Ok(self
            .collider
            .cables_motion_below(self.robot, &self.from, &self.to, d_min)?
            .iter()
            .any(|n| n.is_some_and(|n| n.distance() < d_min)))
    }
}

impl SegmentProblem<'_> {
    /// The staged assessment's value, stopped where `stop` says.
    fn value(&self, x: &[f64], stop: &mut dyn FnMut(&[Margin], Option<f64>) -> bool) -> Evaluation {
        match self.assess_staged(&Self::anchors(x), true, stop) {
            Ok(a) => Evaluation::new(a.objective.unwrap_or(f64::INFINITY), self.violation(&a)),
            Err(_) => Evaluation::new(f64::INFINITY, f64::INFINITY),
        }
    }
}

impl Objective for SegmentProblem<'_> {
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        self.value(x, &mut |_, _| false)
    }

    /// Stops after the first tension margin, the sweeps or the objective from which on
    /// the candidate cannot beat `bound` (see `SegmentProblem::cannot_beat`).
    fn evaluate_unless_worse(&self, x: &[f64], bound: &Evaluation) -> Option<Evaluation> {
        let mut hopeless = false;
        let value = self.value(x, &mut |margins, objective| {
            hopeless = self.cannot_beat(margins, objective, bound);
            hopeless
        });
        (!hopeless).then_some(value)
    }
}
