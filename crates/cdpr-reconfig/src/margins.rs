//! Every constraint's margin on one served segment of the walk, reconfigured or not — what
//! `cdpr run --json` reports as `segments[i].margins`.
//!
//! | key | margin | unit |
//! |---|---|---|
//! | `cable_obstacle` | `min_i d(swept triangle_i, obstacles) − D_min` | m |
//! | `cable_cable` | `min_{i<j} d(cable_i, cable_j) − D_cable` at `k` and `k+1` | m |
//! | `cable_platform` | minus the longest cable length inside the platform at `k`, `k+1` | m |
//! | `tension_low` | `min (t_i − t_min,i)` over the samples along the segment | N |
//! | `tension_high` | `min (t_max,i − t_i)` over the samples | N |
//! | `anchor_move` | `min_i d(triangle (a_i, a_i', B_i), obstacles) − D_min` | m |
//! | `platform_obstacle` | the platform's swept body's distance to the obstacles | m |
//!
//! Each is ≥ 0 when its constraint holds; `"unbounded"` where it does not apply (no
//! obstacle, no anchor moved, a single cable). Tensions are the configured policy's at
//! `samples` evenly spaced poses, both ends included; where no tensions within bounds
//! exist the two tension margins are minus the least total bound violation. A tension
//! within `1e-9·(t_max − t_min)` of its bound counts as on it (the solvers' rounding).

use crate::error::ReconfigError;
use crate::problem::{Constraint, SegmentProblem, least_bound_violation, tension_method};
use cdpr_model::{Pose, Robot};
use cdpr_tension::TensionProblem;
use nalgebra::Vector3;
use serde::{Serialize, Serializer};

/// A margin, or `Unbounded` where the constraint does not apply.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bound {
    /// The margin (m or N).
    Value(f64),
    /// The constraint does not apply (serialised as the string `"unbounded"`).
    Unbounded,
}

impl Bound {
    /// `+∞` (no obstacle, nothing to compare) becomes [`Bound::Unbounded`].
    pub fn from_f64(x: f64) -> Self {
        if x == f64::INFINITY {
            Self::Unbounded
        } else {
            Self::Value(x)
        }
    }

    /// Whether the constraint holds (`Unbounded` holds).
    pub fn holds(self) -> bool {
        match self {
            Self::Value(x) => x >= 0.0,
            Self::Unbounded => true,
        }
    }

    /// The margin as a number, `+∞` when unbounded.
    pub fn value(self) -> f64 {
        match self {
            Self::Value(x) => x,
            Self::Unbounded => f64::INFINITY,
        }
    }
}

impl Serialize for Bound {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match *self {
            Self::Value(x) if x.is_finite() => s.serialize_f64(x),
            Self::Value(x) if x < 0.0 => s.serialize_str("-unbounded"),
            _ => s.serialize_str("unbounded"),
        }
    }
}

/// The seven margins of one served segment (see the module's table).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SegmentMargins {
    /// Cable swept triangles vs obstacles, m.
    pub cable_obstacle: Bound,
    /// Cable vs cable at both ends, m.
    pub cable_cable: Bound,
    /// Cable vs platform at both ends, m.
    pub cable_platform: Bound,
    /// Tensions above their lower bounds along the segment, N.
    pub tension_low: Bound,
    /// Tensions below their upper bounds along the segment, N.
    pub tension_high: Bound,
    /// The anchors' moves before the segment vs obstacles, m.
    pub anchor_move: Bound,
    /// The platform's swept body vs obstacles, m.
    pub platform_obstacle: Bound,
}

impl SegmentMargins {
    /// Whether every constraint holds.
    pub fn all_hold(&self) -> bool {
        [
            self.cable_obstacle,
            self.cable_cable,
            self.cable_platform,
            self.tension_low,
            self.tension_high,
            self.anchor_move,
            self.platform_obstacle,
        ]
        .iter()
        .all(|b| b.holds())
    }
}

/// The margins of the segment of `problem` (whose robot holds the anchors before the
/// segment) served with `anchors`; `moved` says whether the anchors moved at point `k`;
/// tensions at `samples ≥ 2` poses.
///
/// # Errors
/// As [`SegmentProblem::assess`].
pub fn segment_margins(
    problem: &SegmentProblem<'_>,
    anchors: &[Vector3<f64>],
    moved: bool,
    samples: usize,
) -> Result<SegmentMargins, ReconfigError> {
    let a = problem.assess(anchors)?;
    let least = |pick: &dyn Fn(&Constraint) -> bool| {
        a.margins
            .iter()
            .filter(|m| pick(&m.constraint))
            .map(|m| m.margin)
            .fold(f64::INFINITY, f64::min)
    };
    let cable_obstacle = least(&|c| matches!(c, Constraint::CableSweep { .. }));
    let cable_cable = least(&|c| matches!(c, Constraint::CablePair { .. }));
    let cable_platform = least(&|c| matches!(c, Constraint::PlatformCrossing { .. }));
    let anchor_move = if moved {
        Bound::from_f64(least(&|c| matches!(c, Constraint::AnchorMove { .. })))
    } else {
        Bound::Unbounded
    };
    let robot = problem.robot.with_anchors(anchors)?;
    let (low, high) = tension_margins(problem, &robot, samples.max(2))?;
    let platform = problem
        .collider
        .platform_motion(&problem.from, &problem.to)?
        .map_or(f64::INFINITY, |n| n.distance());
    Ok(SegmentMargins {
        cable_obstacle: Bound::from_f64(cable_obstacle),
        cable_cable: Bound::from_f64(cable_cable),
        cable_platform: Bound::from_f64(cable_platform),
        tension_low: Bound::from_f64(low),
        tension_high: Bound::from_f64(high),
        anchor_move,
        platform_obstacle: Bound::from_f64(platform),
    })
}

/// The least `t − t_min` and `t_max − t` over `samples` poses along the segment, N.
fn tension_margins(
    problem: &SegmentProblem<'_>,
    robot: &Robot,
    samples: usize,
) -> Result<(f64, f64), ReconfigError> {
    let policy = problem.config.tension_policy;
    let (mut low, mut high) = (f64::INFINITY, f64::INFINITY);
    for j in 0..samples {
        let f = j as f64 / (samples - 1) as f64;
        let pose = Pose::new(
            problem.from.position.lerp(&problem.to.position, f),
            problem.from.euler.lerp(&problem.to.euler, f),
        );
        let ns = TensionProblem::at_pose(robot, &pose, problem.load)?;
        let (t_min, t_max) = (ns.t_min().clone(), ns.t_max().clone());
        if !ns.is_feasible() {
            let v = -least_bound_violation(&ns).max(1e-12);
            low = low.min(v);
            high = high.min(v);
            continue;
        }
        let method = tension_method(policy, ns.redundancy());
        match ns.distribute(method, Some(policy))?.tensions {
            Some(t) => {
                for i in 0..t.len() {
                    // The solvers land on a bound to rounding: within 1e-9 of the range
                    // counts as on it.
                    let snap = |x: f64| {
                        if x.abs() <= 1e-9 * (t_max[i] - t_min[i]).abs().max(1.0) {
                            0.0
                        } else {
                            x
                        }
                    };
                    low = low.min(snap(t[i] - t_min[i]));
                    high = high.min(snap(t_max[i] - t[i]));
                }
            }
            None => {
                low = low.min(-1e-12);
                high = high.min(-1e-12);
            }
        }
    }
    Ok((low, high))
}
