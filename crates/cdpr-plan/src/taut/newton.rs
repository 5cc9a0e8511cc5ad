//! The Newton step of the taut pass's barrier continuation: the energy, the barrier merit,
//! the block-tridiagonal solve and the obstacle's curvature by differences.

use crate::validity::{Clearance, NearMemo, StateValidityChecker};
use nalgebra::{Matrix3, Vector3};

/// The energy `E = Σ‖v_{i+1} − v_i‖²`, m².
pub(super) fn energy(w: &[Vector3<f64>]) -> f64 {
    w.windows(2).map(|e| (e[1] - e[0]).norm_squared()).sum()
}

/// The clearance of each of `w`, `memo[i]` remembering the obstacles around `w[i]`.
pub(super) fn clearances<C: StateValidityChecker + ?Sized>(
    checker: &C,
    w: &[Vector3<f64>],
    memo: &mut [NearMemo],
) -> Vec<Clearance> {
    w.iter()
        .zip(memo)
        .map(|(p, m)| checker.clearance_near(p, m))
        .collect()
}

/// A diagonal block of the taut pass's Hessian, `d = a + c·nnᵀ`: the barrier's rank-one
/// term `c·nnᵀ` (`c = μ/s²`, `n = ∇ρ`, unit or zero) kept apart from the rest `a`, for
/// [`solve_tridiagonal`]. `d` is the sum as it has always been formed.
#[derive(Debug, Clone, Copy)]
pub(super) struct Block {
    /// The block, `a + c·nnᵀ`.
    pub d: Matrix3<f64>,
    /// The block without the barrier's rank-one term.
    pub a: Matrix3<f64>,
    /// `n`.
    pub normal: Vector3<f64>,
    /// `c`, ≥ 0.
    pub weight: f64,
}

impl Block {
    /// A block with no rank-one term.
    pub(super) fn plain(d: Matrix3<f64>) -> Self {
        Self {
            d,
            a: d,
            normal: Vector3::zeros(),
            weight: 0.0,
        }
    }
}

/// Above this barrier weight `c` the pivot `p = a' + c·nnᵀ` is inverted by
/// Sherman–Morrison rather than as a whole. The whole (cofactor) inverse loses the
/// directions across `n` as `c` grows: 10⁻⁴ of the solution at `c` = 10⁷ (`s` ≈ 6·10⁻⁷ m
/// at the first weight), nothing at all at 10¹⁹ (`s` = 10⁻¹² m), where it may even find
/// `p` singular or fail Cholesky's test. Below it (`s` above about 2·10⁻⁵ m at the first
/// weight) the whole inverse is exact to rounding.
const RANK_ONE_WEIGHT: f64 = 1e4;

/// Solves the block-tridiagonal system with diagonal blocks `d` and off-diagonal blocks
/// `−2I` for right-hand side `r` (the block Thomas algorithm, a block `LDLᵀ`
/// factorisation of the symmetric matrix). `None` if a pivot block is singular.
pub(super) fn solve_tridiagonal(d: &[Block], r: &[Vector3<f64>]) -> Option<Vec<Vector3<f64>>> {
    let n = d.len();
    let mut c_prime: Vec<Matrix3<f64>> = Vec::with_capacity(n);
    let mut r_prime: Vec<Vector3<f64>> = Vec::with_capacity(n);
    for i in 0..n {
        let rhs = match i {
            0 => r[0],
            _ => r[i] - r_prime[i - 1] * OFF,
        };
        let inv = pivot_inverse(&d[i], c_prime.last())?;
        c_prime.push(inv * OFF);
        r_prime.push(inv * rhs);
    }
    let mut x = r_prime;
    for i in (0..n.saturating_sub(1)).rev() {
        x[i] = x[i] - c_prime[i] * x[i + 1];
    }
    Some(x)
}

/// The off-diagonal blocks' factor: they are `OFF·I`.
const OFF: f64 = -2.0;

/// The inverse of the block `LDLᵀ` factorisation's pivot `p = d − c'·OFF` (`c'` the
/// previous pivot's `p⁻¹·OFF`, none for the first), by Sherman–Morrison,
/// `p⁻¹ = a'⁻¹ − (a'⁻¹n)(a'⁻¹n)ᵀ / (1/c + nᵀa'⁻¹n)` with `a' = a − c'·OFF`, where the
/// barrier weight exceeds [`RANK_ONE_WEIGHT`]. `None` if the pivot is singular.
fn pivot_inverse(block: &Block, c_prime: Option<&Matrix3<f64>>) -> Option<Matrix3<f64>> {
    let less = |m: Matrix3<f64>| match c_prime {
        None => m,
        Some(c) => m - c * OFF,
    };
    if block.weight > RANK_ONE_WEIGHT {
        let a_inv = less(block.a).try_inverse()?;
        let u = a_inv * block.normal;
        let denominator = 1.0 / block.weight + block.normal.dot(&u);
        if !(denominator.is_finite() && denominator != 0.0) {
            return None;
        }
        Some(a_inv - u * u.transpose() / denominator)
    } else {
        less(block.d).try_inverse()
    }
}

/// `F_μ(V) = E(V) − μ Σ log(ρ_i − b_i)`; `+∞` if a waypoint is not above its bound.
pub(super) fn barrier_merit(w: &[Vector3<f64>], k: &[Clearance], b: &[f64], mu: f64) -> f64 {
    let mut f = energy(w);
    for (q, bi) in k.iter().zip(b) {
        if q.distance.is_finite() {
            let slack = q.distance - bi;
            if slack.is_nan() || slack <= 0.0 {
                return f64::INFINITY;
            }
            f -= mu * slack.ln();
        }
    }
    f
}

/// The Newton step of `F_μ`: `H Δ = −∇F_μ` with `∇F_μ = ∇E − μ Σ ∇ρ_i/s_i`
/// (`s_i = ρ_i − b_i`) and
/// `H = 2·tridiag(−1, 2, −1) ⊗ I₃ + Σ (μ ∇ρ_i ∇ρ_iᵀ/s_i² − (μ/s_i) ∇²ρ_i)`, where `curv`
/// holds the `∇²ρ_i` known (else zero: the Gauss–Newton Hessian, positive definite);
/// with the slope `∇F_μᵀΔ`.
///
/// Each diagonal block is kept positive definite, but along a whole path the curvature
/// can outweigh the energy's coupling, and `H` be indefinite: a path wrapped round the
/// far side of a ball from `a` to `b` is a saddle of the length (turning it about the line
/// `ab` shortens it). Such steps still descend and are taken (refusing them left an S4
/// path 0.6 % longer); where they stop, [`negative_curvature`] leaves the saddle.
pub(super) fn newton_step(
    w: &[Vector3<f64>],
    k: &[Clearance],
    b: &[f64],
    mu: f64,
    curv: &[Option<Matrix3<f64>>],
) -> Option<(Vec<Vector3<f64>>, f64)> {
    let (d, r) = hessian(w, k, b, mu, curv);
    let step = solve_tridiagonal(&d, &r)?;
    let slope = -r.iter().zip(&step).map(|(g, s)| g.dot(s)).sum::<f64>();
    Some((step, slope))
}

/// The diagonal blocks of [`newton_step`]'s `H` and the right-hand side `−∇F_μ`.
pub(super) fn hessian(
    w: &[Vector3<f64>],
    k: &[Clearance],
    b: &[f64],
    mu: f64,
    curv: &[Option<Matrix3<f64>>],
) -> (Vec<Block>, Vec<Vector3<f64>>) {
    let n = w.len();
    let mut d = Vec::with_capacity(n - 2);
    let mut r = Vec::with_capacity(n - 2);
    for (i, (q, bi)) in k.iter().zip(b).enumerate() {
        let mut block = Matrix3::identity() * 4.0;
        let mut grad = (w[i + 1] * 2.0 - w[i] - w[i + 2]) * 2.0;
        if q.distance.is_finite() {
            let slack = q.distance - bi;
            let weight = mu / (slack * slack);
            grad -= q.direction * (mu / slack);
            block += q.direction * q.direction.transpose() * weight;
            let mut a = Matrix3::identity() * 4.0;
            if let Some(hessian) = curv[i] {
                block -= hessian * (mu / slack);
                a -= hessian * (mu / slack);
            }
            d.push(Block {
                d: block,
                a,
                normal: q.direction,
                weight,
            });
        } else {
            d.push(Block::plain(block));
        }
        r.push(-grad);
    }
    (d, r)
}

/// A direction of negative curvature of [`newton_step`]'s `H`, for leaving a saddle of
/// `F_μ`: `(d, ∇F_μᵀd, dᵀHd)` with `∇F_μᵀd ≤ 0` and `dᵀHd < 0`, or `None` where every
/// pivot of `H`'s block `LDLᵀ` factorisation is positive definite. At the first pivot
/// `P_i` with an eigenvalue `λ < 0` (unit eigenvector `e`), `d` solves `Lᵀd = e_i`:
/// `d_i = e`, `d_j = −P_j⁻¹·(−2)·d_{j+1}` below it, zero above, so that
/// `dᵀHd = eᵀP_i e = λ`.
pub(super) fn negative_curvature(
    w: &[Vector3<f64>],
    k: &[Clearance],
    b: &[f64],
    mu: f64,
    curv: &[Option<Matrix3<f64>>],
) -> Option<(Vec<Vector3<f64>>, f64, f64)> {
    let (blocks, r) = hessian(w, k, b, mu, curv);
    negative_curvature_of(&blocks, &r)
}

/// [`negative_curvature`] of the system with diagonal blocks `blocks` (their sums `d`),
/// off-diagonal blocks `−2I` and right-hand side `r = −∇F_μ`. The factorisation is
/// [`solve_tridiagonal`]'s (the same [`pivot_inverse`]s); only the eigenvalues are taken
/// of the pivots formed whole.
pub(super) fn negative_curvature_of(
    blocks: &[Block],
    r: &[Vector3<f64>],
) -> Option<(Vec<Vector3<f64>>, f64, f64)> {
    let mut c_prime: Vec<Matrix3<f64>> = Vec::with_capacity(blocks.len());
    for (i, block) in blocks.iter().enumerate() {
        let pivot = match c_prime.last() {
            None => block.d,
            Some(c) => block.d - c * OFF,
        };
        let eigen = pivot.symmetric_eigen();
        let (least, lambda) = eigen
            .eigenvalues
            .iter()
            .copied()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(&b.1))?;
        if lambda < 0.0 {
            let mut d = vec![Vector3::zeros(); blocks.len()];
            d[i] = eigen.eigenvectors.column(least).into_owned();
            for j in (0..i).rev() {
                d[j] = -(c_prime[j] * d[j + 1]);
            }
            let mut slope = -r.iter().zip(&d).map(|(g, s)| g.dot(s)).sum::<f64>();
            if slope > 0.0 {
                d.iter_mut().for_each(|v| *v = -*v);
                slope = -slope;
            }
            return Some((d, slope, lambda));
        }
        c_prime.push(pivot_inverse(block, c_prime.last())? * OFF);
    }
    None
}

/// Where a waypoint's unscaled `∇²ρ` was computed, and what it was (`None`: no finite
/// clearance at a moved point).
pub(super) type CachedCurvature = (Vector3<f64>, Option<Matrix3<f64>>);

/// `∇²ρ` at the waypoints within `near` of their bounds, by forward differences of the
/// checker's gradient (steps of 10⁻⁶ m, symmetrised), scaled down where the barrier's
/// multiplier `μ/s` times it would exceed 2 (half the energy's diagonal): the rest of `H`
/// then stays positive definite block by block. `cache[i]` holds where `w[i + 1]`'s
/// unscaled `∇²ρ` was last computed and what it was; it is reused while the waypoint is
/// within `reuse` of that point. `memo[i]` serves `w[i + 1]`'s clearance queries.
#[allow(clippy::too_many_arguments)]
pub(super) fn curvatures<C: StateValidityChecker + ?Sized>(
    checker: &C,
    w: &[Vector3<f64>],
    k: &[Clearance],
    b: &[f64],
    mu: f64,
    near: f64,
    reuse: f64,
    cache: &mut [Option<CachedCurvature>],
    memo: &mut [NearMemo],
) -> Vec<Option<Matrix3<f64>>> {
    const EPS: f64 = 1e-6;
    k.iter()
        .zip(b)
        .zip(cache.iter_mut().zip(memo))
        .enumerate()
        .map(|(i, ((q, bi), (cached, memo)))| {
            let slack = q.distance - bi;
            if !(q.distance.is_finite() && slack < near) {
                return None;
            }
            let p = w[i + 1];
            let h = match cached {
                Some((at, h)) if reuse > 0.0 && (p - *at).norm() <= reuse => *h,
                _ => {
                    let h = difference_hessian(checker, &p, q, EPS, memo);
                    *cached = Some((p, h));
                    h
                }
            }?;
            let size = h.norm() * mu / slack;
            Some(if size > 2.0 { h * (2.0 / size) } else { h })
        })
        .collect()
}

/// The symmetrised forward-difference `∇²ρ` at `p` (`q` its clearance) with step `eps`;
/// `None` where a moved point has no finite clearance. `memo` serves the queries.
pub(super) fn difference_hessian<C: StateValidityChecker + ?Sized>(
    checker: &C,
    p: &Vector3<f64>,
    q: &Clearance,
    eps: f64,
    memo: &mut NearMemo,
) -> Option<Matrix3<f64>> {
    let mut m = Matrix3::zeros();
    for axis in 0..3 {
        let mut e = Vector3::zeros();
        e[axis] = eps;
        let moved = checker.clearance_near(&(p + e), memo);
        if !moved.distance.is_finite() {
            return None;
        }
        m.set_column(axis, &((moved.direction - q.direction) / eps));
    }
    Some((m + m.transpose()) * 0.5)
}
