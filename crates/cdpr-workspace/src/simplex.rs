//! The exact max–min slack LP for one or two variables (`r ≤ 2`), by the simplex method
//! on its dual, on the stack.
//!
//! The primal is `max s` over `π = (s, λ)` subject to `s − a_kᵀλ ≤ b_k` for every row `k`
//! (`K` rows). Its dual is `min Σ_k y_k·b_k` subject to `Σ_k y_k·(1, −a_k) = (1, 0, …)`,
//! `y ≥ 0`: `d = r + 1` equality rows, so a basis is `d` rows of the primal, its vertex
//! `π` is where those rows are tight, and the reduced cost of a row is its primal slack
//! `b_k − s + a_kᵀλ`. The revised simplex method (most negative reduced cost, then
//! Bland's smallest-index rule after `2K` pivots, which cannot cycle) walks from a
//! feasible dual basis to one whose vertex satisfies every row: that vertex is optimal.
//!
//! The rows come in opposite pairs (`a_{2i+1} = −a_{2i}`: the lower and the upper bound
//! of one cable), so the primal is bounded (`s ≤ (b_{2i} + b_{2i+1})/2`) and always
//! feasible, and a first basis is at hand: the pair with the longest `a` (dual weights
//! ½, ½) and, for `r = 2`, the lower row of the cable most nearly orthogonal to it
//! (weight 0). The answer is `min_k (a_kᵀλ + b_k)` at the final `λ`: the least slack of
//! an actual `λ`, equal to the optimum up to rounding.

/// `d = r + 1` at most.
const D: usize = 3;

/// The largest `d × d` system this solver inverts.
type Square = [[f64; D]; D];

/// The LP of the module docs for `r ∈ {1, 2}` and rows `a` (`K × r`, row-major), `b`
/// (`K`) in opposite pairs. `None` when the rows do not span `r` dimensions (the LP is
/// then not the cables' problem: the caller falls back), or when the pivots stall.
pub(crate) fn paired_max_min_slack(r: usize, a: &[f64], b: &[f64]) -> Option<f64> {
    let rows = b.len();
    if !(r == 1 || r == 2) || a.len() != rows * r || rows < 2 || !rows.is_multiple_of(2) {
        return None;
    }
    let d = r + 1;
    let row = |k: usize| -> [f64; 2] {
        if r == 2 {
            [a[2 * k], a[2 * k + 1]]
        } else {
            [a[k], 0.0]
        }
    };
    let column = |k: usize| -> [f64; D] {
        let ak = row(k);
        [1.0, -ak[0], -ak[1]]
    };
    let norm2 = |v: [f64; 2]| v[0] * v[0] + v[1] * v[1];
    let (mut p, mut best) = (0, 0.0);
    for i in 0..rows / 2 {
        let l = norm2(row(2 * i));
        if l > best {
            (p, best) = (i, l);
        }
    }
    if best == 0.0 || !best.is_finite() {
        return None;
    }
    let mut basis = [2 * p, 2 * p + 1, usize::MAX];
    if r == 2 {
        let ap = row(2 * p);
        let (mut q, mut cross) = (usize::MAX, 0.0);
        for i in 0..rows / 2 {
            let ai = row(2 * i);
            let x = ap[0] * ai[1] - ap[1] * ai[0];
            // sin² of the angle between a_p and a_i, times |a_p|².
            let c = x * x / norm2(ai).max(f64::MIN_POSITIVE);
            if c > cross {
                (q, cross) = (i, c);
            }
        }
        if q == usize::MAX || cross <= 1e-24 * best {
            return None;
        }
        basis[2] = 2 * q;
    }
    let scale = b.iter().fold(1.0f64, |s, x| s.max(x.abs()));
    let tol = 1e-13 * scale;
    let max_pivots = 20 * rows + 20;
    for pivot in 0..max_pivots {
        let mut mat: Square = [[0.0; D]; D];
        for (j, &k) in basis[..d].iter().enumerate() {
            let c = column(k);
            for i in 0..d {
                mat[i][j] = c[i];
            }
        }
        let inv = invert(&mat, d)?;
        // π = B⁻ᵀ·b_B: the vertex where the basic rows are tight.
        let mut pi = [0.0; D];
        for (j, pj) in pi[..d].iter_mut().enumerate() {
            *pj = (0..d).map(|i| b[basis[i]] * inv[i][j]).sum();
        }
        let lambda = [pi[1], if r == 2 { pi[2] } else { 0.0 }];
        let slack = |k: usize| {
            let ak = row(k);
            ak[0] * lambda[0] + ak[1] * lambda[1] + b[k]
        };
        let bland = pivot >= 2 * rows;
        let mut entering = usize::MAX;
        let mut most = -tol;
        for k in 0..rows {
            if k == basis[0] || k == basis[1] || (d == 3 && k == basis[2]) {
                continue;
            }
            let reduced = slack(k) - pi[0];
            if reduced < most {
                entering = k;
                most = reduced;
                if bland {
                    break;
                }
            }
        }
        if entering == usize::MAX {
            return Some((0..rows).map(slack).fold(f64::INFINITY, f64::min));
        }
        // Ratio test on x_B = B⁻¹·e₁ along u = B⁻¹·c_entering; ties to the smallest row.
        let c = column(entering);
        let mut leave = usize::MAX;
        let mut ratio = f64::INFINITY;
        for i in 0..d {
            let u: f64 = (0..d).map(|j| inv[i][j] * c[j]).sum();
            if u <= 1e-12 {
                continue;
            }
            let t = inv[i][0].max(0.0) / u;
            if t < ratio || (t == ratio && leave != usize::MAX && basis[i] < basis[leave]) {
                (leave, ratio) = (i, t);
            }
        }
        if leave == usize::MAX {
            return None; // the dual is unbounded: impossible for paired rows
        }
        basis[leave] = entering;
    }
    None
}

/// `mat⁻¹` for the leading `d × d` block (`d` = 2 or 3) by cofactors; `None` when the
/// determinant is below `1e-14` of the product of the column norms (near singular).
fn invert(mat: &Square, d: usize) -> Option<Square> {
    let m = mat;
    let mut inv: Square = [[0.0; D]; D];
    let col_norms: f64 = (0..d)
        .map(|j| (0..d).map(|i| m[i][j] * m[i][j]).sum::<f64>().sqrt())
        .product();
    let det = if d == 2 {
        let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        inv[0] = [m[1][1], -m[0][1], 0.0];
        inv[1] = [-m[1][0], m[0][0], 0.0];
        det
    } else {
        let c = |i: usize, j: usize| {
            let (i1, i2) = ((i + 1) % 3, (i + 2) % 3);
            let (j1, j2) = ((j + 1) % 3, (j + 2) % 3);
            m[i1][j1] * m[i2][j2] - m[i1][j2] * m[i2][j1]
        };
        for (i, row) in inv.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = c(j, i); // the adjugate is the transposed cofactor matrix
            }
        }
        m[0][0] * inv[0][0] + m[0][1] * inv[1][0] + m[0][2] * inv[2][0]
    };
    if det.abs() <= 1e-14 * col_norms || !det.is_finite() {
        return None;
    }
    let f = 1.0 / det;
    for row in inv.iter_mut().take(d) {
        for v in row.iter_mut().take(d) {
            *v *= f;
        }
    }
    Some(inv)
}

#[cfg(test)]
mod test {
    use super::*;

    /// Every triple (pair for r = 1) of rows tight, each feasible vertex's `s`: the
    /// optimum by brute force, an independent method.
    fn brute_force(r: usize, a: &[f64], b: &[f64]) -> f64 {
        let rows = b.len();
        let d = r + 1;
        let mut best = f64::NEG_INFINITY;
        let mut pick = vec![0usize; d];
        let total = rows.pow(d as u32);
        for code in 0..total {
            let mut c = code;
            for p in pick.iter_mut() {
                *p = c % rows;
                c /= rows;
            }
            if (1..d).any(|i| pick[i] <= pick[i - 1]) {
                continue;
            }
            // nalgebra's inverse, not the solver's own.
            let mat = nalgebra::DMatrix::from_fn(d, d, |i, j| {
                if j == 0 { 1.0 } else { -a[pick[i] * r + j - 1] }
            });
            let Some(inv) = mat.try_inverse() else {
                continue;
            };
            let x: Vec<f64> = (0..d)
                .map(|i| (0..d).map(|j| inv[(i, j)] * b[pick[j]]).sum())
                .collect();
            let ok = (0..rows).all(|k| {
                let v: f64 = (0..r).map(|j| a[k * r + j] * x[j + 1]).sum::<f64>() + b[k];
                x[0] <= v + 1e-9 * (1.0 + v.abs())
            });
            if ok {
                best = best.max(x[0]);
            }
        }
        best
    }

    #[test]
    fn agrees_with_vertex_enumeration_on_random_paired_rows() {
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for case in 0..2000 {
            let r = 1 + case % 2;
            let cables = 2 + case % 7;
            let mut a = Vec::new();
            let mut b = Vec::new();
            for _ in 0..cables {
                let ai: Vec<f64> = (0..r).map(|_| next()).collect();
                let (lo, hi) = (10.0 * next(), 10.0 * next() + 5.0);
                a.extend(&ai);
                b.push(lo);
                a.extend(ai.iter().map(|x| -x));
                b.push(hi);
            }
            let Some(ours) = paired_max_min_slack(r, &a, &b) else {
                panic!("case {case}: no answer")
            };
            let reference = brute_force(r, &a, &b);
            assert!(
                (ours - reference).abs() <= 1e-9 * (1.0 + reference.abs()),
                "case {case}: {ours} vs {reference}"
            );
        }
    }

    #[test]
    fn parallel_rows_are_refused_and_one_line_is_solved() {
        // r = 2 but every a along x: not two dimensions.
        let a = [1.0, 0.0, -1.0, 0.0, 2.0, 0.0, -2.0, 0.0];
        assert_eq!(paired_max_min_slack(2, &a, &[0.0, 1.0, 0.0, 1.0]), None);
        // max min(λ + 1, −λ + 3) = 2.
        let s = paired_max_min_slack(1, &[1.0, -1.0], &[1.0, 3.0]).unwrap();
        assert!((s - 2.0).abs() < 1e-15);
    }
}
