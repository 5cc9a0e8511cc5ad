//! Certified "no anchor exists": a branch-and-bound over a reach box that either finds an
//! anchor position whose clearance reaches `D_min` or proves that none does.
//!
//! The argument: a cable's clearance `d(a)` to the obstacles — of its segment `(a, B)`, of
//! the triangle `(a, B₀, B₁)` it sweeps while the platform moves, or of `(a₀, a, B)` while
//! its anchor moves — is 1-Lipschitz in the anchor position `a`. Every point
//! `λa + μB₀ + νB₁` of such a body moves by `λ‖δ‖ ≤ ‖δ‖` when `a` moves by `δ`, and the
//! distance to a fixed set is 1-Lipschitz in the point. So over a cell of the box with
//! centre `c` and half-diagonal `r`, `d(a) ≤ max(d(c), 0) + r`. A grid of spacing `h`
//! has `r ≤ h·√3/2`: if every cell's bound is below `D_min`, no anchor in the box reaches
//! `D_min`. Cells whose bound does not settle it are split in two along every axis that
//! is not flat, highest bound first, until the bound settles it, a centre reaches
//! `D_min`, or the evaluation budget runs out.

use crate::error::ReconfigError;
use cdpr_model::Aabb;
use nalgebra::Vector3;
use serde::Serialize;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// How the certifier searches.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CertifyOptions {
    /// The first grid's spacing `h`, m (cells at most `h` wide on every axis).
    pub spacing: f64,
    /// The most clearance evaluations before giving up undecided.
    pub max_evaluations: usize,
    /// What the distance code may be off by, m: a bound must be below
    /// `D_min − tolerance` to count as proof.
    pub tolerance: f64,
}

impl Default for CertifyOptions {
    /// `h = 0.05 m`, 200 000 evaluations, tolerance 1e-9 m.
    fn default() -> Self {
        Self {
            spacing: 0.05,
            max_evaluations: 200_000,
            tolerance: 1e-9,
        }
    }
}

/// What the certifier established.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "outcome", rename_all = "snake_case")]
pub enum Certificate {
    /// Proven: every anchor in the box has clearance at most `bound < D_min`.
    NoneExists {
        /// The proven upper bound on the clearance over the whole box, m.
        bound: f64,
        /// The best clearance evaluated (at a cell centre), m.
        best: f64,
        /// Clearance evaluations used.
        evaluations: usize,
        /// The largest half-diagonal among the cells of the proof, m.
        cell_radius: f64,
    },
    /// An anchor position that reaches `D_min`.
    Found {
        /// The anchor position, m.
        anchor: [f64; 3],
        /// Its clearance, m (`≥ D_min`).
        clearance: f64,
        /// Clearance evaluations used.
        evaluations: usize,
    },
    /// The budget ran out before either: nothing is claimed.
    Undecided {
        /// The best upper bound proven so far, m (`≥ D_min − tolerance`).
        bound: f64,
        /// The best clearance evaluated, m.
        best: f64,
        /// Clearance evaluations used.
        evaluations: usize,
    },
}

impl Certificate {
    /// Whether it proves that no anchor reaches `D_min`.
    pub fn is_proof(&self) -> bool {
        matches!(self, Self::NoneExists { .. })
    }

    /// The best clearance evaluated, m.
    pub fn best(&self) -> f64 {
        match *self {
            Self::NoneExists { best, .. } | Self::Undecided { best, .. } => best,
            Self::Found { clearance, .. } => clearance,
        }
    }
}

impl std::fmt::Display for Certificate {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            Self::NoneExists {
                bound,
                evaluations,
                cell_radius,
                ..
            } => write!(
                f,
                "proven: no anchor in the box has clearance above {bound:.4} m \
                 (1-Lipschitz bound over {evaluations} cells, half-diagonal ≤ {cell_radius:.4} m)"
            ),
            Self::Found {
                anchor, clearance, ..
            } => write!(
                f,
                "an anchor at ({:.4}, {:.4}, {:.4}) m reaches {clearance:.4} m",
                anchor[0], anchor[1], anchor[2]
            ),
            Self::Undecided {
                best, evaluations, ..
            } => write!(
                f,
                "none found by the search (best {best:.4} m after {evaluations} evaluations; not proven)"
            ),
        }
    }
}

/// One cell of the branch and bound.
struct Cell {
    centre: Vector3<f64>,
    half: Vector3<f64>,
    upper: f64,
    order: usize,
}

impl PartialEq for Cell {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Cell {}
impl PartialOrd for Cell {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Cell {
    /// Highest bound first; among equal bounds the earlier cell (determinism).
    fn cmp(&self, other: &Self) -> Ordering {
        self.upper
            .total_cmp(&other.upper)
            .then(other.order.cmp(&self.order))
    }
}

/// Decides whether some anchor position in `reach` has `clearance ≥ d_min`, where
/// `clearance` must be 1-Lipschitz in the anchor (as a cable's, its swept triangle's or
/// its anchor move's distance to the obstacles is, see the module's docs). Returns
/// [`Certificate::NoneExists`] with the proven bound `max_cells (max(d(c), 0) + r) <
/// D_min − tolerance`, [`Certificate::Found`] with an anchor, or
/// [`Certificate::Undecided`] when `options.max_evaluations` ran out. A NaN clearance
/// never proves anything (its cell's bound is `+∞`). Deterministic.
///
/// # Errors
/// [`ReconfigError::Certify`] for a `d_min`, spacing or tolerance that is not finite and
/// positive (tolerance: non-negative), or a box that is not finite with `min ≤ max`.
///
/// # Example
/// ```
/// use cdpr_model::Aabb;
/// use cdpr_reconfig::certify::{CertifyOptions, certify_no_anchor};
/// use nalgebra::Vector3;
/// // Distance from the anchor to a wall at x = 2 m, anchors in [0, 1]³: at most 2 m.
/// let reach = Aabb::new(Vector3::zeros(), Vector3::new(1.0, 1.0, 1.0));
/// let wall = |a: &Vector3<f64>| 2.0 - a.x;
/// let c = certify_no_anchor(&reach, 2.5, wall, &CertifyOptions::default()).unwrap();
/// assert!(c.is_proof());
/// let c = certify_no_anchor(&reach, 1.5, wall, &CertifyOptions::default()).unwrap();
/// assert!(!c.is_proof() && c.best() >= 1.5);
/// ```
pub fn certify_no_anchor<F>(
    reach: &Aabb,
    d_min: f64,
    clearance: F,
    options: &CertifyOptions,
) -> Result<Certificate, ReconfigError>
where
    F: Fn(&Vector3<f64>) -> f64,
{
    check(reach, d_min, options)?;
    let extent = reach.max - reach.min;
    let counts = extent.map(|e| ((e / options.spacing).ceil() as usize).max(1));
    let half = Vector3::new(
        extent.x / (2 * counts.x) as f64,
        extent.y / (2 * counts.y) as f64,
        extent.z / (2 * counts.z) as f64,
    );
    let threshold = d_min - options.tolerance;
    let mut bb = Bnb {
        clearance,
        d_min,
        heap: BinaryHeap::new(),
        evaluations: 0,
        best: f64::NEG_INFINITY,
    };
    let start = |j: usize, k: usize| reach.min[k] + (2 * j + 1) as f64 * half[k];
    let mut found = None;
    'grid: for jx in 0..counts.x {
        for jy in 0..counts.y {
            for jz in 0..counts.z {
                let c = Vector3::new(start(jx, 0), start(jy, 1), start(jz, 2));
                found = bb.visit(c, half);
                if found.is_some() {
                    break 'grid;
                }
            }
        }
    }
    while found.is_none() && bb.evaluations < options.max_evaluations {
        match bb.heap.peek() {
            Some(top) if top.upper >= threshold => {}
            _ => break,
        }
        let Some(cell) = bb.heap.pop() else { break };
        let h = cell.half / 2.0;
        let offsets = |k: usize| -> &'static [f64] {
            if cell.half[k] > 0.0 {
                &[-1.0, 1.0]
            } else {
                &[0.0]
            }
        };
        'split: for &ox in offsets(0) {
            for &oy in offsets(1) {
                for &oz in offsets(2) {
                    let c = cell.centre + Vector3::new(ox * h.x, oy * h.y, oz * h.z);
                    found = bb.visit(c, h);
                    if found.is_some() {
                        break 'split;
                    }
                }
            }
        }
    }
    let (evaluations, best) = (bb.evaluations, bb.best);
    if let Some((anchor, value)) = found {
        return Ok(Certificate::Found {
            anchor: [anchor.x, anchor.y, anchor.z],
            clearance: value,
            evaluations,
        });
    }
    let bound = bb.heap.peek().map_or(f64::NEG_INFINITY, |c| c.upper);
    if bound < threshold {
        let cell_radius = bb.heap.iter().map(|c| c.half.norm()).fold(0.0, f64::max);
        Ok(Certificate::NoneExists {
            bound,
            best,
            evaluations,
            cell_radius,
        })
    } else {
        Ok(Certificate::Undecided {
            bound,
            best,
            evaluations,
        })
    }
}

/// The branch and bound's state: the open cells, highest bound first.
struct Bnb<F> {
    clearance: F,
    d_min: f64,
    heap: BinaryHeap<Cell>,
    evaluations: usize,
    best: f64,
}

impl<F: Fn(&Vector3<f64>) -> f64> Bnb<F> {
    /// Evaluates the cell at `centre` with half-sizes `half` and keeps it open; the
    /// centre and its clearance when it reaches `D_min`.
    fn visit(&mut self, centre: Vector3<f64>, half: Vector3<f64>) -> Option<(Vector3<f64>, f64)> {
        let value = (self.clearance)(&centre);
        self.evaluations += 1;
        if value >= self.d_min {
            return Some((centre, value));
        }
        if value > self.best {
            self.best = value;
        }
        let upper = if value.is_nan() {
            f64::INFINITY
        } else {
            value.max(0.0) + half.norm()
        };
        self.heap.push(Cell {
            centre,
            half,
            upper,
            order: self.evaluations,
        });
        None
    }
}

fn check(reach: &Aabb, d_min: f64, options: &CertifyOptions) -> Result<(), ReconfigError> {
    let bad = |field: &'static str, value: f64| Err(ReconfigError::Certify { field, value });
    if !(d_min.is_finite() && d_min > 0.0) {
        return bad("d_min", d_min);
    }
    if !(options.spacing.is_finite() && options.spacing > 0.0) {
        return bad("spacing", options.spacing);
    }
    if !(options.tolerance.is_finite() && options.tolerance >= 0.0) {
        return bad("tolerance", options.tolerance);
    }
    for k in 0..3 {
        let (lo, hi) = (reach.min[k], reach.max[k]);
        if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
            return bad(
                ["reach.min/max x", "reach.min/max y", "reach.min/max z"][k],
                hi - lo,
            );
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_box() -> Aabb {
        Aabb::new(Vector3::zeros(), Vector3::new(1.0, 1.0, 0.0))
    }

    #[test]
    fn a_narrow_pocket_is_found_not_denied() {
        // Clearance 0 everywhere except a cone of height 0.1 m around (0.731, 0.277): the
        // peak reaches 0.1 m only within 0.02 m of it. A coarse grid misses it; the
        // certifier must either find it or refuse to claim "none".
        let peak = Vector3::new(0.731, 0.277, 0.0);
        let f = |a: &Vector3<f64>| (0.1 - (a - peak).norm()).max(0.0);
        let opts = CertifyOptions {
            spacing: 0.25,
            ..CertifyOptions::default()
        };
        let c = certify_no_anchor(&unit_box(), 0.08, f, &opts).unwrap();
        assert!(matches!(c, Certificate::Found { .. }), "{c}");
        assert!(c.best() >= 0.08);
        // Without budget to refine, it must stay undecided, never a proof.
        let tight = CertifyOptions {
            max_evaluations: 4,
            ..opts
        };
        let c = certify_no_anchor(&unit_box(), 0.08, f, &tight).unwrap();
        assert!(matches!(c, Certificate::Undecided { .. }), "{c}");
    }

    #[test]
    fn the_proof_bound_is_above_every_sampled_value() {
        let peak = Vector3::new(0.3, 0.6, 0.0);
        let f = |a: &Vector3<f64>| 0.1 - (a - peak).norm();
        let c = certify_no_anchor(&unit_box(), 0.12, f, &CertifyOptions::default()).unwrap();
        let Certificate::NoneExists { bound, .. } = c else {
            panic!("expected a proof, got {c}")
        };
        assert!(bound < 0.12);
        // Independent dense check: no sample exceeds the proven bound.
        for i in 0..=200 {
            for j in 0..=200 {
                let a = Vector3::new(i as f64 / 200.0, j as f64 / 200.0, 0.0);
                assert!(f(&a) <= bound, "{a:?}");
            }
        }
    }

    #[test]
    fn bad_input_names_the_field() {
        let f = |_: &Vector3<f64>| 0.0;
        let o = CertifyOptions::default();
        let e = certify_no_anchor(&unit_box(), f64::NAN, f, &o).unwrap_err();
        assert!(e.to_string().contains("d_min"), "{e}");
        let zero = CertifyOptions { spacing: 0.0, ..o };
        let e = certify_no_anchor(&unit_box(), 0.1, f, &zero).unwrap_err();
        assert!(e.to_string().contains("spacing"), "{e}");
    }
}
