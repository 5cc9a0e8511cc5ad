//! The minimum-sum tension distribution: the linear program `min Σ_i t_i` s.t.
//! `J·t + w = 0`, `t_min ≤ t ≤ t_max`, in λ-space `min (1ᵀN)·λ` over the feasible set.
//!
//! A linear objective is least at a vertex: the interval's end for `r = 1`, a polygon
//! vertex for `r = 2`, and for `r ≥ 3` the best of the vertices found by enumerating every
//! choice of `r` bounds (`C(2m, r)` small systems; refused beyond [`ENUMERATION_LIMIT`]).

mod enumeration;

pub use enumeration::ENUMERATION_LIMIT;

use crate::error::TensionError;
use crate::problem::{INSIDE_TOLERANCE, TensionProblem};
use nalgebra::DVector;

/// The minimum-sum tensions and their null-space coordinates.
#[derive(Debug, Clone, PartialEq)]
pub struct LpSolution {
    /// `t = t_p + N·λ`, N.
    pub tensions: DVector<f64>,
    /// λ, N.
    pub lambda: DVector<f64>,
}

impl TensionProblem {
    /// The tensions of least sum `Σ t_i` (N) that balance the wrench within the bounds,
    /// with their λ; `Ok(None)` when none exist.
    ///
    /// # Errors
    /// [`TensionError::TooManyVertices`] when `r ≥ 3` and `C(2m, r)` exceeds
    /// [`ENUMERATION_LIMIT`].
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
            _ => self.enumerate_vertices_min(&c)?,
        };
        Ok(lambda.map(|l| LpSolution {
            tensions: self.tensions_unchecked(&l),
            lambda: DVector::from_vec(l),
        }))
    }
}
