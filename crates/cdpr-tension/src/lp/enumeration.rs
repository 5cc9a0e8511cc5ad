//! The minimum-sum LP for any `r` by vertex enumeration: every choice of `r` of the `2m`
//! bounds `N_i·λ = lo_i` or `hi_i` is solved (an `r × r` LU), and the feasible solution
//! of least `cᵀλ` kept. `C(2m, r)` systems; refused beyond [`ENUMERATION_LIMIT`].

use crate::error::TensionError;
use crate::problem::{INSIDE_TOLERANCE, TensionProblem};
use nalgebra::{DMatrix, DVector};

/// Most `r`-subsets of bounds that the enumeration for `r ≥ 3` will try.
pub const ENUMERATION_LIMIT: u128 = 2_000_000;

/// `C(n, k)`, saturating.
pub(crate) fn binomial(n: u128, k: u128) -> u128 {
    (0..k).fold(1u128, |acc, i| acc.saturating_mul(n - i) / (i + 1))
}

impl TensionProblem {
    /// The λ of least `cᵀλ` over the vertices of the feasible set, `Ok(None)` when it is
    /// empty.
    pub(crate) fn enumerate_vertices_min(
        &self,
        c: &[f64],
    ) -> Result<Option<Vec<f64>>, TensionError> {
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
            if k.is_multiple_of(2) { lo } else { hi }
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
                        a[(row, col)] = self.basis()[(kk / 2, col)];
                    }
                    b[row] = value(kk);
                }
                if let Some(x) = a.clone().lu().solve(&b) {
                    let t_ok = (0..m).all(|i| {
                        let v: f64 = (0..r).map(|col| self.basis()[(i, col)] * x[col]).sum();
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

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn binomial_counts_subsets_and_saturates() {
        assert_eq!(binomial(16, 3), 560);
        assert_eq!(binomial(24, 6), 134_596);
        assert_eq!(binomial(5, 0), 1);
        assert!(binomial(400, 200) > ENUMERATION_LIMIT);
    }
}
