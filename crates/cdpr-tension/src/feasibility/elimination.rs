//! The Gauss–Jordan reduction of `[J | −w]` behind [`is_wrench_feasible`] and
//! [`is_feasible_at_pose`]: `n` basic cables chosen by partial pivoting, the free tensions
//! left as the coordinates, then the closed-form point and the dual active-set method.

#[cfg(doc)]
use super::{is_feasible_at_pose, is_wrench_feasible};
use crate::num::fmax;
use crate::problem::INSIDE_TOLERANCE;
use crate::qp::{Inequalities, project};
use crate::scratch::Scratch;

/// The largest `|J_ij|` over the columns added, and whether all were finite, without
/// branches: per row a running max and a sum of `v − v` (+0 while every v is finite, NaN
/// from the first ±∞ or NaN on), so that the loop over the rows vectorises. `fmax` is one
/// `maxsd`; with every `|J_ij|` finite and ≥ +0 the largest is the same number in any
/// order, and so are its bits.
pub(super) struct Largest<const N: usize> {
    max_row: [f64; N],
    nan_row: [f64; N],
}

impl<const N: usize> Largest<N> {
    #[inline(always)]
    pub(super) fn new() -> Self {
        Self {
            max_row: [0.0; N],
            nan_row: [0.0; N],
        }
    }

    #[inline(always)]
    #[allow(clippy::needless_range_loop)] // fixed-length row loops the compiler unrolls
    pub(super) fn add(&mut self, col: &[f64; N]) {
        for k in 0..N {
            self.max_row[k] = fmax(self.max_row[k], col[k].abs());
            #[allow(clippy::eq_op)] // v − v is +0 exactly when v is finite
            {
                self.nan_row[k] += col[k] - col[k];
            }
        }
    }

    /// The largest entry, `None` if any entry added was not finite.
    #[inline(always)]
    pub(super) fn finite(&self) -> Option<f64> {
        if !self.nan_row.iter().all(|&z| z == 0.0) {
            return None;
        }
        Some(self.max_row.iter().fold(0.0f64, |a, &b| fmax(a, b)))
    }
}

/// One Gauss–Jordan step on the columns `cols` of `[J | −w]`: rows `k` and `pr` swapped,
/// then row `k ← row k / pivot` and every other row `← row − f·row k`, so that column `c`
/// becomes the unit vector `e_k`.
#[inline(always)]
pub(crate) fn pivot<const N: usize>(cols: &mut [[f64; N]], k: usize, pr: usize, c: usize) {
    if pr != k {
        for col in cols.iter_mut() {
            col.swap(k, pr);
        }
    }
    let (inv, f) = pivot_row(&cols[c], k);
    for col in cols.iter_mut() {
        reduce_column(col, k, inv, &f);
    }
}

/// [`pivot`] on the columns that are read again after it: those after `c` (the later
/// columns and `−w`) and the earlier ones in `earlier_free` (passed over for want of a
/// pivot); the basic columns, `c` itself and the earlier ones, which no one reads again
/// (`c` would become `e_k`), are not reduced. Each column it reduces gets the same
/// values as from [`pivot`].
#[inline(always)]
fn pivot_from<const N: usize>(
    cols: &mut [[f64; N]],
    k: usize,
    pr: usize,
    c: usize,
    earlier_free: &[usize],
) {
    if pr != k {
        for col in cols[c..].iter_mut() {
            col.swap(k, pr);
        }
        for &j in earlier_free {
            cols[j].swap(k, pr);
        }
    }
    let (inv, f) = pivot_row(&cols[c], k);
    for col in cols[c + 1..].iter_mut() {
        reduce_column(col, k, inv, &f);
    }
    for &j in earlier_free {
        reduce_column(&mut cols[j], k, inv, &f);
    }
}

/// Partial pivoting down `col` from row `from`: the first row of largest `|col_r|` and
/// that magnitude (`(from, 0)` if every entry is zero).
#[inline(always)]
fn partial_pivot<const N: usize>(col: &[f64; N], from: usize) -> (usize, f64) {
    let (mut pr, mut best) = (from, 0.0f64);
    for (rr, v) in col.iter().enumerate().skip(from) {
        let a = v.abs();
        if a > best {
            best = a;
            pr = rr;
        }
    }
    (pr, best)
}

/// `1/pivot` and the pivot column with its row `k` zeroed, for [`reduce_column`].
#[inline(always)]
fn pivot_row<const N: usize>(col: &[f64; N], k: usize) -> (f64, [f64; N]) {
    let mut f = *col;
    f[k] = 0.0;
    (1.0 / col[k], f)
}

/// One column of a Gauss–Jordan step: `x = col_k/pivot`, `col_r ← col_r − f_r·x` for
/// `r ≠ k`, `col_k ← x`.
#[inline(always)]
#[allow(clippy::needless_range_loop)] // fixed-length row loops the compiler unrolls
fn reduce_column<const N: usize>(col: &mut [f64; N], k: usize, inv: f64, f: &[f64; N]) {
    let x = col[k] * inv;
    for rr in 0..N {
        col[rr] -= f[rr] * x;
    }
    col[k] = x;
}

/// The first steps of [`eliminate`]'s reduction while column `c` has its pivot in row
/// `k = c` (above the threshold): for `[J | −w]` of 8 cables at 6-DOF (9 columns), or of
/// 5 at 3-DOF (6), each step with its row and column ranges known at compile time. The
/// same operations in the same order as the general loop's (partial pivoting down column
/// `c`, rows swapped in the columns from `c` on, every later column reduced); returns
/// the pivots made (0 for other shapes: the general loop makes them all).
#[inline(always)]
fn leading_pivots<const N: usize>(cols: &mut [[f64; N]], threshold: f64) -> usize {
    /// The step `K` of [`leading_pivots`]; `false` (nothing changed) when column `K` has
    /// no pivot above the threshold in rows `K..N`.
    #[inline(always)]
    #[allow(clippy::needless_range_loop)] // fixed-length row loops the compiler unrolls
    fn step<const N: usize, const C: usize, const K: usize>(
        cols: &mut [[f64; N]; C],
        threshold: f64,
    ) -> bool {
        let (pr, best) = partial_pivot(&cols[K], K);
        if best <= threshold {
            return false;
        }
        if pr != K {
            for col in cols[K..].iter_mut() {
                col.swap(K, pr);
            }
        }
        let (inv, f) = pivot_row(&cols[K], K);
        for col in cols[K + 1..].iter_mut() {
            // `reduce_column`'s values, the column written whole (row K chosen at
            // compile time) rather than row K stored over it: the next step's wide loads
            // of a column then come from one wide store, not a narrow one after it, which
            // the store buffer cannot forward.
            let x = col[K] * inv;
            let mut out = [0.0; N];
            for rr in 0..N {
                out[rr] = if rr == K { x } else { col[rr] - f[rr] * x };
            }
            *col = out;
        }
        true
    }
    fn all<const N: usize, const C: usize>(cols: &mut [[f64; N]; C], t: f64) -> usize {
        macro_rules! steps {
            ($($k:literal)*) => {{
                let mut done = 0;
                $(
                    if $k < N {
                        if !step::<N, C, $k>(cols, t) {
                            return done;
                        }
                        done += 1;
                    }
                )*
                done
            }};
        }
        steps!(0 1 2 3 4 5)
    }
    if N == 6 {
        if let Ok(fixed) = <&mut [[f64; N]; 9]>::try_from(&mut *cols) {
            return all::<N, 9>(fixed, threshold);
        }
    } else if N == 3 {
        if let Ok(fixed) = <&mut [[f64; N]; 6]>::try_from(&mut *cols) {
            return all::<N, 6>(fixed, threshold);
        }
    }
    0
}

/// The Gauss–Jordan reduction and the closed-form / dual active-set decision of
/// [`is_wrench_feasible`] on `cols` = the `m` columns of `J` and one more (overwritten
/// with `−w`); `largest` is `J`'s largest `|J_ij|` ([`Largest`]), `None` when `J` is not
/// finite (then `None`: the null-space path decides).
#[allow(clippy::needless_range_loop)] // fixed-length row loops the compiler unrolls
pub(super) fn eliminate<const N: usize>(
    cols: &mut [[f64; N]],
    largest: Option<f64>,
    w: &[f64],
    bounds: impl Fn(usize) -> (f64, f64),
) -> Option<bool> {
    let m = cols.len() - 1;
    let max_abs = largest?;
    for k in 0..N {
        cols[m][k] = -w[k];
    }
    let threshold = 1e-4 * max_abs;
    let mut basic = [usize::MAX; N];
    let mut is_basic_scratch = Scratch::<bool, 16>::new(false);
    let is_basic = is_basic_scratch.slice(m);
    let r = m - N;
    let mut free_scratch = Scratch::<usize, 8>::new(0);
    let free = free_scratch.slice(r);
    let mut passed_over = 0;
    // While every column has its pivot (k = c), with every bound known at compile time.
    let led = leading_pivots::<N>(cols, threshold);
    for c in 0..led {
        basic[c] = c;
        is_basic[c] = true;
    }
    let mut k = led;
    for c in led..m {
        if k == N {
            break;
        }
        let (pr, best) = partial_pivot(&cols[c], k);
        if best <= threshold {
            if passed_over == r {
                // More than r columns without a pivot: fewer than N remain for the basis.
                return None;
            }
            free[passed_over] = c;
            passed_over += 1;
            continue;
        }
        pivot_from(cols, k, pr, c, &free[..passed_over]);
        basic[k] = c;
        is_basic[c] = true;
        k += 1;
    }
    if k < N {
        return None;
    }
    // Row k now reads t_{basic[k]} + Σ_f cols[f][k]·t_f = cols[m][k] over the free cables f.
    let mut q = 0;
    for (c, &b) in is_basic.iter().enumerate() {
        if !b {
            free[q] = c;
            q += 1;
        }
    }
    let mut scale = 1.0f64;
    for i in 0..m {
        let (lo, hi) = bounds(i);
        if lo > hi {
            return Some(false);
        }
        scale = fmax(fmax(scale, lo.abs()), hi.abs());
    }
    for &c in &cols[m] {
        scale = fmax(scale, c.abs());
    }
    let tol = INSIDE_TOLERANCE * scale;
    let (cols, c) = cols.split_at(m);
    let c = &c[0];
    // r known at compile time for the common redundancies: the loops unroll, the free
    // columns are taken by reference once (no bounds checks in the loops) and the work
    // space is a small array; the same arithmetic either way.
    match r {
        1 => {
            let mut buf = [0.0; 4];
            let fc = [&cols[free[0]]];
            decide::<N, 1>(&fc, c, free, &basic, &bounds, tol, &mut buf)
        }
        2 => {
            let mut buf = [0.0; 10];
            let fc = [&cols[free[0]], &cols[free[1]]];
            decide::<N, 2>(&fc, c, free, &basic, &bounds, tol, &mut buf)
        }
        _ => {
            let mut fc_scratch = Scratch::<&[f64; N], 8>::new(c);
            let fc = fc_scratch.slice(r);
            for (d, &f) in fc.iter_mut().zip(free.iter()) {
                *d = &cols[f];
            }
            let mut scratch = Scratch::<f64, 88>::new(0.0);
            let buf = scratch.slice(r * r + 3 * r);
            decide::<N, 0>(fc, c, free, &basic, &bounds, tol, buf)
        }
    }
}

/// The end of [`eliminate`] once `[J | −w]` is reduced: the closed-form point, then the
/// dual active-set method. `fc` holds the reduced free columns (those of the cables
/// `free`), `c` the reduced `−w`, `buf` `r² + 3r` numbers to work in; `R` as in
/// [`closed_form_point`].
#[inline(always)]
fn decide<const N: usize, const R: usize>(
    fc: &[&[f64; N]],
    c: &[f64; N],
    free: &[usize],
    basic: &[usize; N],
    bounds: &impl Fn(usize) -> (f64, f64),
    tol: f64,
    buf: &mut [f64],
) -> Option<bool> {
    let (r, m) = (free.len(), free.len() + N);
    let (g, rest) = buf.split_at_mut(r * r);
    let (rhs, rest) = rest.split_at_mut(r);
    let (lambda, row_buf) = rest.split_at_mut(r);
    if closed_form_point::<N, R>(fc, c, free, basic, bounds, tol, g, rhs, lambda) {
        return Some(true);
    }
    let mut ineq = Inequalities::new(r, m, tol);
    for (q, &f) in free.iter().enumerate() {
        row_buf.fill(0.0);
        row_buf[q] = 1.0;
        let (lo, hi) = bounds(f);
        ineq.push_cable(f, row_buf, lo, hi);
    }
    for row in 0..N {
        for (x, cq) in row_buf.iter_mut().zip(fc.iter()) {
            *x = -cq[row];
        }
        let c = c[row];
        let (lo, hi) = bounds(basic[row]);
        ineq.push_cable(basic[row], row_buf, lo - c, hi - c);
    }
    match project(&ineq, lambda) {
        _ if ineq.violated_constant => Some(false),
        Ok(found) => Some(found.is_some()),
        Err(_) => None, // let the null-space path decide
    }
}

/// The closed-form point of [`eliminate`] (written to `lambda`) and whether it meets
/// every bound within `tol`: the `λ` nearest to `t_m = (t_min + t_max)/2` in the tension
/// norm. `fc` holds the reduced free columns (those of the cables `free`), `c` the
/// reduced `−w`. `R` is the redundancy `r = free.len()` when known at compile time,
/// else 0.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn closed_form_point<const N: usize, const R: usize>(
    fc: &[&[f64; N]],
    c: &[f64; N],
    free: &[usize],
    basic: &[usize; N],
    bounds: &impl Fn(usize) -> (f64, f64),
    tol: f64,
    g: &mut [f64],
    rhs: &mut [f64],
    lambda: &mut [f64],
) -> bool {
    let r = if R == 0 { free.len() } else { R };
    let (fc, free, g, rhs, lambda) = (
        &fc[..r],
        &free[..r],
        &mut g[..r * r],
        &mut rhs[..r],
        &mut lambda[..r],
    );
    // The closed-form point: the λ nearest to t_m = (t_min + t_max)/2 in the tension
    // norm, λ = (I + FᵀF)⁻¹·(t_m,F + Fᵀ·(c − t_m,B)) — the same point the null-space
    // query tries first.
    let mid = |i: usize| {
        let (lo, hi) = bounds(i);
        0.5 * (lo + hi)
    };
    for (q, &f) in free.iter().enumerate() {
        g[q * r + q] = 1.0;
        rhs[q] = mid(f);
    }
    // G = I + FᵀF is symmetric, and its two triangles are the same sums of the same
    // products (a·b and b·a are the same number) in the same order: the upper one is
    // summed and copied.
    for row in 0..N {
        let resid = c[row] - mid(basic[row]);
        for (q, cq) in fc.iter().enumerate() {
            rhs[q] += cq[row] * resid;
            for (p, cp) in fc.iter().enumerate().skip(q) {
                g[q * r + p] += cq[row] * cp[row];
            }
        }
    }
    for q in 1..r {
        for p in 0..q {
            g[q * r + p] = g[p * r + q];
        }
    }
    // Gaussian elimination on the SPD system (no pivoting needed: diagonal ≥ 1).
    for col in 0..r {
        for rr in col + 1..r {
            let f = g[rr * r + col] / g[col * r + col];
            for cc in col..r {
                g[rr * r + cc] -= f * g[col * r + cc];
            }
            rhs[rr] -= f * rhs[col];
        }
    }
    for col in (0..r).rev() {
        let mut v = rhs[col];
        for cc in col + 1..r {
            v -= g[col * r + cc] * lambda[cc];
        }
        lambda[col] = v / g[col * r + col];
    }
    // Every bound tested, without short cuts: plain loops with no early exit (the
    // `Iterator::all` they replace was a call of its own); the same tests, the same
    // answer.
    let mut inside = true;
    for (&f, &l) in free.iter().zip(lambda.iter()) {
        let (lo, hi) = bounds(f);
        inside &= (l >= lo - tol) & (l <= hi + tol);
    }
    for row in 0..N {
        let mut t = c[row];
        for (cq, &l) in fc.iter().zip(lambda.iter()) {
            t -= cq[row] * l;
        }
        let (lo, hi) = bounds(basic[row]);
        inside &= (t >= lo - tol) & (t <= hi + tol);
    }
    inside
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The general loop of [`eliminate`] while `k = c`: the reference for
    /// [`leading_pivots`].
    #[allow(clippy::needless_range_loop)] // as the loop it copies
    fn general_prefix<const N: usize>(cols: &mut [[f64; N]], threshold: f64) -> usize {
        for c in 0..N {
            let (pr, best) = partial_pivot(&cols[c], c);
            if best <= threshold {
                return c;
            }
            pivot_from(cols, c, pr, c, &[]);
        }
        N
    }

    /// Columns from a fixed linear congruential sequence in (−1, 1), column `tiny` (if
    /// any) scaled by 10⁻⁶ so that it has no pivot.
    fn columns<const N: usize>(m: usize, seed: u64, tiny: Option<usize>) -> Vec<[f64; N]> {
        let mut x = seed;
        let mut next = || {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (x >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        };
        (0..=m)
            .map(|c| {
                let scale = if Some(c) == tiny { 1e-6 } else { 1.0 };
                std::array::from_fn(|_| next() * scale)
            })
            .collect()
    }

    fn same_as_the_general_loop<const N: usize>(m: usize) {
        let (mut whole, mut stopped) = (0, 0);
        for seed in 0..200u64 {
            for tiny in [None, Some(0), Some(1), Some(N / 2), Some(N - 1)] {
                let start = columns::<N>(m, seed, tiny);
                let (mut fast, mut general) = (start.clone(), start);
                let done = leading_pivots::<N>(&mut fast, 1e-4);
                assert_eq!(done, general_prefix::<N>(&mut general, 1e-4), "seed {seed}");
                if tiny == Some(0) {
                    assert_eq!(done, 0, "seed {seed}");
                }
                if done == N {
                    whole += 1
                } else {
                    stopped += 1
                }
                // Bit for bit, every column.
                let bits = |c: &Vec<[f64; N]>| -> Vec<u64> {
                    c.as_flattened().iter().map(|v| v.to_bits()).collect()
                };
                assert_eq!(bits(&fast), bits(&general), "seed {seed}, tiny {tiny:?}");
            }
        }
        // Both ends were compared: all N pivots made, and a stop part-way.
        assert!(
            whole > 100 && stopped > 100,
            "{whole} whole, {stopped} stopped"
        );
    }

    #[test]
    fn leading_pivots_are_the_general_loops_to_the_bit() {
        same_as_the_general_loop::<6>(8);
        same_as_the_general_loop::<3>(5);
        // Other shapes are left to the general loop.
        let mut cols = columns::<6>(9, 1, None);
        assert_eq!(leading_pivots::<6>(&mut cols, 1e-4), 0);
    }
}
