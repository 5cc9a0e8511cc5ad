//! The one error type of this crate.

use crate::problem::{Margin, Reachable};
use cdpr_model::Pose;

/// What can go wrong in a reconfiguration.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ReconfigError {
    /// Bad robot or pose.
    #[error(transparent)]
    Model(#[from] cdpr_model::ModelError),
    /// Bad shapes or poses for a distance query.
    #[error(transparent)]
    Collide(#[from] cdpr_collide::CollideError),
    /// A tension distribution failed on bad input.
    #[error(transparent)]
    Tension(#[from] cdpr_tension::TensionError),
    /// The optimiser's settings are out of range.
    #[error(transparent)]
    Pso(#[from] crate::pso::PsoError),
    /// A path with fewer than two points.
    #[error("the path has {points} point(s); a walk needs at least 2")]
    ShortPath {
        /// Points given.
        points: usize,
    },
    /// The search found no anchor positions inside the reach boxes that meet every
    /// constraint of a segment (each cable-obstacle constraint's [`Reachable`] says whether
    /// that part is proven).
    #[error("{0}")]
    Unsolvable(Box<Unsolvable>),
    /// The wall-time budget ran out during the walk (`planner.time_limit`,
    /// `--time-limit`; [`crate::Context::walk_within`]).
    #[error(
        "time limit of {limit} s reached at segment {segment} of {segments} (planner.time_limit)"
    )]
    TimeLimit {
        /// The budget, s.
        limit: f64,
        /// The segment being worked on when it ran out.
        segment: usize,
        /// Segments on the path.
        segments: usize,
    },
    /// A certifier's setting out of range ([`crate::certify::certify_no_anchor`]).
    #[error(
        "certify: {field} = {value} is out of range (finite and positive; a box needs min ≤ max)"
    )]
    Certify {
        /// The setting at fault (`d_min`, `spacing`, `tolerance`, `reach.min/max x`, …).
        field: &'static str,
        /// Its value (for a box, `max − min`).
        value: f64,
    },
}

/// The details of [`ReconfigError::Unsolvable`].
#[derive(Debug, Clone, PartialEq)]
pub struct Unsolvable {
    /// Index `k` of the segment `k → k+1`.
    pub segment: usize,
    /// Point `k`.
    pub from: Pose,
    /// Point `k+1`.
    pub to: Pose,
    /// The constraints the best candidate found still violates.
    pub violated: Vec<Margin>,
    /// For each violated cable-obstacle constraint that no anchor of that cable's own reach
    /// box was found to meet, the best clearance found and the certifier's verdict: proven
    /// impossible (with its bound), or only not found.
    pub reachable: Vec<Reachable>,
    /// The robot has no reach boxes: its anchors are fixed, so nothing was searched and the
    /// message says the fixed anchors fail rather than that a search found nothing.
    pub fixed_anchors: bool,
}

impl std::fmt::Display for Unsolvable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&unsolvable_message(
            self.segment,
            &self.from,
            &self.to,
            &self.violated,
            &self.reachable,
            self.fixed_anchors,
        ))
    }
}

fn unsolvable_message(
    segment: usize,
    from: &Pose,
    to: &Pose,
    violated: &[Margin],
    reachable: &[Reachable],
    fixed_anchors: bool,
) -> String {
    let what = if fixed_anchors {
        "the robot's fixed anchors (it has no reach boxes) do not meet every constraint"
    } else {
        "the search found no anchor positions inside the reach boxes that meet every constraint"
    };
    let mut s = format!(
        "segment {segment} (point {segment} {from} → point {} {to}): {what}",
        segment + 1
    );
    for r in reachable {
        s.push_str(&format!("; {r}"));
    }
    let listed: Vec<String> = violated
        .iter()
        .filter(|m| !reachable.iter().any(|r| r.constraint == m.constraint))
        .map(|m| format!("{} (margin {:.4})", m.constraint, m.margin))
        .collect();
    if !listed.is_empty() {
        s.push_str(&format!(
            "; also violated by the best candidate: {}",
            listed.join(", ")
        ));
    }
    s
}
