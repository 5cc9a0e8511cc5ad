//! The minimum-sum tension distribution: the linear program `min Σ_i t_i` s.t.
//! `J·t + w = 0`, `t_min ≤ t ≤ t_max`, in λ-space `min (1ᵀN)·λ` over the feasible set.
//!
//! A linear objective is least at a vertex: the interval's end for `r = 1`, a polygon
//! vertex for `r = 2`, and for `r ≥ 3` one of two [`LpSolver`]s: the best of the vertices
//! found by enumerating every choice of `r` bounds (`C(2m, r)` small systems; refused
//! beyond [`ENUMERATION_LIMIT`]), or clarabel's interior-point method moved to a vertex.

mod enumeration;
mod interior_point;

pub use enumeration::ENUMERATION_LIMIT;

use enumeration::binomial;

use crate::error::TensionError;
use crate::problem::{INSIDE_TOLERANCE, TensionProblem};
use nalgebra::DVector;

/// The minimum-sum tensions and their null-space coordinates; see
/// [`TensionProblem::min_sum`] for an example.
#[derive(Debug, Clone, PartialEq)]
pub struct LpSolution {
    /// `t = t_p + N·λ`, N.
    pub tensions: DVector<f64>,
    /// λ, N.
    pub lambda: DVector<f64>,
}

/// How the min-sum LP is solved for `r ≥ 3` (`r ≤ 2` is solved on the interval or the
/// polygon whatever the choice).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LpSolver {
    /// Every choice of `r` of the `2m` bounds as an `r × r` system; exact, `C(2m, r)`
    /// systems, refused beyond [`ENUMERATION_LIMIT`].
    VertexEnumeration,
    /// clarabel's interior-point method, then moved to a vertex of the optimal face (or,
    /// failing that, projected exactly onto the feasible set; should clarabel fail, the
    /// enumeration answers).
    InteriorPoint,
}

/// Most vertex candidates `C(2m, r)` for which [`LpSolver::for_size`] picks the
/// enumeration.
///
/// Measured with criterion (`cargo bench -p cdpr-benches --bench tension -- min_sum`, on
/// the shared 2-core machine; medians, ±20 % noise), enumeration vs clarabel:
///
/// | problem | `C(2m, r)` | enumeration | clarabel |
/// |---|---|---|---|
/// | S1 + 2 cables, 3-DOF, r = 3, m = 6 | 220 | 69 µs | 107 µs |
/// | S2 + 1 cable, 6-DOF, r = 3, m = 9 | 816 | 204 µs | 150 µs |
/// | S2 + 2 cables, r = 4, m = 10 | 4 845 | 1.6 ms | 120 µs |
/// | S2 + 4 cables, r = 6, m = 12 | 134 596 | 39 ms | 198 µs |
///
/// The enumeration costs about 0.3 µs a candidate, clarabel 100–200 µs whatever the size
/// (mostly its set-up): they cross near 500 candidates.
pub const ENUMERATION_UP_TO: u128 = 500;

impl LpSolver {
    /// The faster solver for redundancy `r` with `m` cables: the enumeration up to
    /// [`ENUMERATION_UP_TO`] candidates `C(2m, r)`, clarabel beyond.
    ///
    /// # Example
    /// ```
    /// use cdpr_tension::lp::LpSolver;
    /// assert_eq!(LpSolver::for_size(3, 6), LpSolver::VertexEnumeration);
    /// assert_eq!(LpSolver::for_size(3, 9), LpSolver::InteriorPoint);
    /// assert_eq!(LpSolver::for_size(6, 12), LpSolver::InteriorPoint);
    /// ```
    pub fn for_size(r: usize, m: usize) -> Self {
        if binomial(2 * m as u128, r as u128) <= ENUMERATION_UP_TO {
            Self::VertexEnumeration
        } else {
            Self::InteriorPoint
        }
    }
}

impl TensionProblem {
    /// The tensions of least sum `Σ t_i` (N) that balance the wrench within the bounds,
    /// with their λ; `Ok(None)` when none exist. For `r ≥ 3` by [`LpSolver::for_size`].
    ///
    /// # Errors
    /// [`TensionError::QpStalled`] if the exact feasibility check before clarabel breaks
    /// down, [`TensionError::TooManyVertices`] if clarabel finds no optimum and the
    /// enumeration that then decides is too large (neither seen in testing).
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::TensionProblem;
    /// use nalgebra::Matrix3xX;
    /// let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
    ///     1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
    /// ]));
    /// let p = TensionProblem::new(&j, &[0.0, -5.0, -9.81], &[1.0; 4], &[100.0; 4], Pose::from_array([0.0; 6])).unwrap();
    /// let t = p.min_sum().unwrap().unwrap().tensions;
    /// assert!((t.sum() - (1.0 + 1.0 + 5.0 + 9.81)).abs() < 1e-12);
    /// ```
    pub fn min_sum(&self) -> Result<Option<LpSolution>, TensionError> {
        self.min_sum_with(LpSolver::for_size(self.redundancy(), self.cable_count()))
    }

    /// [`TensionProblem::min_sum`] with the given solver for `r ≥ 3`.
    ///
    /// # Errors
    /// [`TensionError::TooManyVertices`] from [`LpSolver::VertexEnumeration`] when
    /// `C(2m, r)` exceeds [`ENUMERATION_LIMIT`]; from [`LpSolver::InteriorPoint`] as
    /// [`TensionProblem::min_sum`].
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::{lp::LpSolver, TensionProblem};
    /// use nalgebra::Matrix3xX;
    /// // Three opposed pairs along x, y, z: r = 3, and t = 2 N on every cable but the
    /// // one holding 9.81 N more than its partner.
    /// let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
    ///     1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0,
    /// ]));
    /// let p = TensionProblem::new(&j, &[0.0, 0.0, -9.81], &[2.0; 6], &[100.0; 6], Pose::from_array([0.0; 6])).unwrap();
    /// for solver in [LpSolver::VertexEnumeration, LpSolver::InteriorPoint] {
    ///     let t = p.min_sum_with(solver).unwrap().unwrap().tensions;
    ///     assert!((t.sum() - (5.0 * 2.0 + 11.81)).abs() < 1e-9, "{solver:?}: {t}");
    /// }
    /// ```
    pub fn min_sum_with(&self, solver: LpSolver) -> Result<Option<LpSolution>, TensionError> {
        let r = self.redundancy();
        let m = self.cable_count();
        let c: Vec<f64> = (0..r).map(|k| self.basis().column(k).sum()).collect();
        let lambda: Option<Vec<f64>> = match r {
            0 => {
                let tol = INSIDE_TOLERANCE * self.scale();
                (0..m)
                    .all(|i| {
                        let (lo, hi) = self.row_bounds(i);
                        lo <= tol && hi >= -tol
                    })
                    .then(Vec::new)
            }
            1 => self
                .feasible_interval()?
                .map(|iv| vec![if c[0] >= 0.0 { iv.lo } else { iv.hi }]),
            2 => {
                let poly = self.polygon()?;
                poly.vertices
                    .iter()
                    .min_by(|a, b| {
                        (c[0] * a[0] + c[1] * a[1]).total_cmp(&(c[0] * b[0] + c[1] * b[1]))
                    })
                    .map(|v| v.to_vec())
            }
            _ => match solver {
                LpSolver::VertexEnumeration => self.enumerate_vertices_min(&c)?,
                LpSolver::InteriorPoint => self.interior_point_min(&c)?,
            },
        };
        Ok(lambda.map(|l| LpSolution {
            tensions: self.tensions_unchecked(&l),
            lambda: DVector::from_vec(l),
        }))
    }
}
