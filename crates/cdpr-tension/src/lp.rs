//! The minimum-sum tension distribution: the linear program `min Σ_i t_i` s.t.
//! `J·t + w = 0`, `t_min ≤ t ≤ t_max`, in λ-space `min (1ᵀN)·λ` over the feasible set.
//!
//! A linear objective is least at a vertex: the interval's end for `r = 1`, a polygon
//! vertex for `r = 2`, and for `r ≥ 3` the best of the vertices found by enumerating every
//! choice of `r` bounds (`C(2m, r)` small systems; refused beyond [`ENUMERATION_LIMIT`]).

use crate::error::TensionError;
use crate::halfplane::{HalfPlanes, INSIDE_TOLERANCE};
use crate::interval::feasible_interval;
use crate::nullspace::NullSpace;
use crate::polygon::clip;
use nalgebra::{DMatrix, DVector};

/// Most `r`-subsets of bounds that the enumeration for `r ≥ 3` will try.
pub const ENUMERATION_LIMIT: u128 = 2_000_000;

/// The minimum-sum tensions and their null-space coordinates.
#[derive(Debug, Clone, PartialEq)]
pub struct LpSolution {
    /// `t = t_p + N·λ`, N.
    pub tensions: DVector<f64>,
    /// λ, N.
    pub lambda: DVector<f64>,
}

fn binomial(n: u128, k: u128) -> u128 {
    (0..k).fold(1u128, |acc, i| acc.saturating_mul(n - i) / (i + 1))
}

impl NullSpace {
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
    /// use cdpr_tension::NullSpace;
    /// use nalgebra::Matrix3xX;
    /// let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
    ///     1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
    /// ]));
    /// let ns = NullSpace::new(&j, &[0.0, -5.0, -9.81], &[1.0; 4], &[100.0; 4], Pose::from_array([0.0; 6])).unwrap();
    /// let t = ns.min_sum().unwrap().unwrap().tensions;
    /// assert!((t.sum() - (1.0 + 1.0 + 5.0 + 9.81)).abs() < 1e-12);
    /// ```
    pub fn min_sum(&self) -> Result<Option<LpSolution>, TensionError> {
        let r = self.redundancy();
        let m = self.cable_count();
        let c: Vec<f64> = (0..r).map(|k| self.basis.column(k).sum()).collect();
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
            1 => feasible_interval(self)?.map(|iv| vec![if c[0] >= 0.0 { iv.lo } else { iv.hi }]),
            2 => {
                let poly = clip(&HalfPlanes::from_null_space(self)?);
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

    fn enumerate_vertices_min(&self, c: &[f64]) -> Result<Option<Vec<f64>>, TensionError> {
        let r = self.redundancy();
        let m = self.cable_count();
        let k = 2 * m;
        let candidates = binomial(k as u128, r as u128);
        if candidates > ENUMERATION_LIMIT {
            return Err(TensionError::TooManyVertices {
                candidates,
                limit: ENUMERATION_LIMIT,
            });
        }
        let tol = INSIDE_TOLERANCE * self.scale();
        // Constraint k: row N_{k/2}, value lo (even k) or hi (odd k).
        let value = |k: usize| {
            let (lo, hi) = self.row_bounds(k / 2);
            if k % 2 == 0 { lo } else { hi }
        };
        let mut idx: Vec<usize> = (0..r).collect();
        let mut best: Option<(f64, Vec<f64>)> = None;
        let mut a = DMatrix::zeros(r, r);
        let mut b = DVector::zeros(r);
        loop {
            // Two bounds of one cable are parallel: skip such subsets.
            if idx.windows(2).all(|w| w[0] / 2 != w[1] / 2) {
                for (row, &kk) in idx.iter().enumerate() {
                    for col in 0..r {
                        a[(row, col)] = self.basis[(kk / 2, col)];
                    }
                    b[row] = value(kk);
                }
                if let Some(x) = a.clone().lu().solve(&b) {
                    let t_ok = (0..m).all(|i| {
                        let v: f64 = (0..r).map(|col| self.basis[(i, col)] * x[col]).sum();
                        let (lo, hi) = self.row_bounds(i);
                        v >= lo - tol && v <= hi + tol
                    });
                    if t_ok && x.iter().all(|v| v.is_finite()) {
                        let obj: f64 = c.iter().zip(x.iter()).map(|(p, q)| p * q).sum();
                        if best.as_ref().is_none_or(|(o, _)| obj < *o) {
                            best = Some((obj, x.as_slice().to_vec()));
                        }
                    }
                }
            }
            // Next r-subset of 0..k in lexicographic order.
            let mut i = r;
            loop {
                if i == 0 {
                    return Ok(best.map(|(_, x)| x));
                }
                i -= 1;
                if idx[i] < k - r + i {
                    idx[i] += 1;
                    for j in i + 1..r {
                        idx[j] = idx[j - 1] + 1;
                    }
                    break;
                }
            }
        }
    }
}
