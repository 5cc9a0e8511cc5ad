//! The feasible interval of a redundancy-1 robot: all `λ` with
//! `t_min − t_p ≤ n·λ ≤ t_max − t_p`, `n` the single null-space vector.
//!
//! Each cable with `n_i ≠ 0` bounds `λ` on both sides: `[lo_i/n_i, hi_i/n_i]` for
//! `n_i > 0`, swapped for `n_i < 0`; the interval is the intersection of them all.

use crate::error::TensionError;
use crate::problem::{Bound, INSIDE_TOLERANCE, TensionProblem};
use serde::Serialize;

/// A non-empty interval `[lo, hi]` of λ (N), with the cable bound that makes each end;
/// see [`TensionProblem::feasible_interval`] for an example.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Interval {
    /// Lower end, N.
    pub lo: f64,
    /// Upper end, N.
    pub hi: f64,
    /// The (cable, bound) active at `lo`.
    pub lo_active: (usize, Bound),
    /// The (cable, bound) active at `hi`.
    pub hi_active: (usize, Bound),
}

impl Interval {
    /// The midpoint `(lo + hi)/2`, N.
    ///
    /// # Example
    /// ```
    /// use cdpr_tension::{Bound, Interval};
    /// let iv = Interval { lo: 1.0, hi: 3.0, lo_active: (0, Bound::Min), hi_active: (2, Bound::Max) };
    /// assert_eq!(iv.midpoint(), 2.0);
    /// assert_eq!(iv.clamp(7.0), 3.0);
    /// ```
    pub fn midpoint(&self) -> f64 {
        0.5 * (self.lo + self.hi)
    }

    /// The point of the interval nearest to `x` (N), `min(max(x, lo), hi)`; see
    /// [`Interval::midpoint`] for an example.
    pub fn clamp(&self, x: f64) -> f64 {
        x.clamp(self.lo, self.hi)
    }
}

impl TensionProblem {
    /// The feasible interval of λ (N) for `r = 1`: the intersection over the cables with
    /// `n_i ≠ 0` of `[lo_i/n_i, hi_i/n_i]` (swapped for `n_i < 0`); `Ok(None)` when it is
    /// empty.
    ///
    /// # Errors
    /// [`TensionError::Redundancy`] unless `r = 1`.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::TensionProblem;
    /// use nalgebra::Matrix3xX;
    /// // Two opposed cables along x, one along y, one along z; 1 ≤ t ≤ 100 N.
    /// let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
    ///     1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
    /// ]));
    /// let p = TensionProblem::new(&j, &[0.0, -5.0, -9.81], &[1.0; 4], &[100.0; 4], Pose::from_array([0.0; 6])).unwrap();
    /// let iv = p.feasible_interval().unwrap().unwrap();
    /// // t₁ = t₂ = λ/√2 ranges over [1, 100] N.
    /// let s = 2f64.sqrt();
    /// assert!((iv.lo.abs().min(iv.hi.abs()) - s).abs() < 1e-12);
    /// assert!((iv.hi - iv.lo - 99.0 * s).abs() < 1e-12);
    /// ```
    pub fn feasible_interval(&self) -> Result<Option<Interval>, TensionError> {
        if self.redundancy() != 1 {
            return Err(TensionError::Redundancy {
                what: "the feasible interval",
                needed: "r = 1",
                found: self.redundancy(),
            });
        }
        let tol = INSIDE_TOLERANCE * self.scale();
        let mut lo = (f64::NEG_INFINITY, (0, Bound::Min));
        let mut hi = (f64::INFINITY, (0, Bound::Max));
        for i in 0..self.cable_count() {
            let n = self.basis()[(i, 0)];
            let (blo, bhi) = self.row_bounds(i);
            if n.abs() <= 1e-12 {
                if blo > tol || bhi < -tol {
                    return Ok(None);
                }
                continue;
            }
            let (a, b) = if n > 0.0 {
                ((blo / n, (i, Bound::Min)), (bhi / n, (i, Bound::Max)))
            } else {
                ((bhi / n, (i, Bound::Max)), (blo / n, (i, Bound::Min)))
            };
            if a.0 > lo.0 {
                lo = a;
            }
            if b.0 < hi.0 {
                hi = b;
            }
        }
        if !(lo.0.is_finite() && hi.0.is_finite()) || lo.0 > hi.0 + tol {
            return Ok(None);
        }
        if lo.0 > hi.0 {
            let mid = 0.5 * (lo.0 + hi.0);
            lo.0 = mid;
            hi.0 = mid;
        }
        Ok(Some(Interval {
            lo: lo.0,
            hi: hi.0,
            lo_active: lo.1,
            hi_active: hi.1,
        }))
    }
}
