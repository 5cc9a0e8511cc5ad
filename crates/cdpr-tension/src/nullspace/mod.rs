//! The particular solution `t_p = J⁺·(−w)` and an orthonormal null-space basis `N` of `J`,
//! both from one Householder QR of `Jᵀ` with column pivoting (\[P2\] eq. 26).
//!
//! With `Jᵀ·P = Q·R` (`Q` orthogonal `m × m`, `R` upper triangular `n × n`, `P` a
//! permutation of the wrench components) and `Q = [Q₁ Q₂]`:
//!
//! - `t_p = Q₁·R⁻ᵀ·(−Pᵀ·w)`: the least-norm tensions that balance `w`, equal to
//!   `Jᵀ(JJᵀ)⁻¹·(−w)`;
//! - `N = Q₂` (`m × r`, `r = m − n`): `J·N = 0`, `NᵀN = I`, and `Nᵀ·t_p = 0`.
//!
//! Every tension vector that balances the wrench is `t = t_p + N·λ`, `λ ∈ Rʳ`; the
//! bounds become `t_min − t_p ≤ N·λ ≤ t_max − t_p` (\[P2\] eq. 29).
//!
//! A pivot `|R_kk| ≤ RANK_TOLERANCE·|R_00|` means `J` has lost rank: the result is
//! [`TensionError::RankDeficient`] naming the pose, never a NaN.
//!
//! # Why not nalgebra's `ColPivQR`
//!
//! Measured with criterion (`cargo bench -p cdpr-benches --bench tension --
//! null_space_qr`: from `J` and `w` to `t_p` and `N` with heap outputs; the shared 2-core
//! machine, load 5–9, so the best median of four runs):
//!
//! | | ours | `ColPivQR`, heap matrices | `ColPivQR`, stack `SMatrix` |
//! |---|---|---|---|
//! | S2, 8 cables × 6-DOF | 0.76 µs | 1.34 µs | 1.00 µs |
//! | S1, 4 cables × 3-DOF | 0.20–0.42 µs | 0.58 µs | 0.27–0.54 µs |
//!
//! (Measured before the steps were written out with a literal `k`, which took ours from
//! 4.6k to 2.7k instructions per S2 factorisation under callgrind, the same bits.)
//!
//! Ours is faster on the 8 × 6 of S2 (the hot path of the polygon and the
//! reconfiguration) and level with the stack version at 4 × 3 (within the noise, either
//! wins a run); the stack version needs a copy of the code per size (its dimension bounds
//! do not hold for generic sizes), like ours, but has no rank test (we would read it off
//! `R`'s diagonal), and it pivots on the largest entry rather than the largest remaining
//! column norm, so switching would also change every `N` and every printed λ. Ours stays.

use crate::error::TensionError;
use crate::problem::check_len;
use crate::scratch::Scratch;
use cdpr_model::{Pose, WrenchMatrix};
use nalgebra::{Const, DMatrix, DVector, Dyn, OMatrix};

/// Relative pivot threshold below which `J` counts as rank deficient.
pub const RANK_TOLERANCE: f64 = 1e-10;

/// The null space of the tensions that balance a wrench: `t = t_p + N·λ`, with
/// `t_p = J⁺·(−w)` (N) and an orthonormal `N` (`m × r`) from one pivoted QR of `Jᵀ` (see
/// the module docs). Part of a [`TensionProblem`](crate::TensionProblem), which owns `J`,
/// `w` and the bounds besides.
///
/// # Example
/// ```
/// use cdpr_model::{Pose, WrenchMatrix};
/// use cdpr_tension::NullSpace;
/// use nalgebra::Matrix3xX;
/// // Cables along +x, −x, +y, +z holding w = (0, −5, −9.81) N.
/// let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
///     1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
/// ]));
/// let ns = NullSpace::new(&j, &[0.0, -5.0, -9.81], &Pose::from_array([0.0; 6])).unwrap();
/// assert_eq!((ns.cable_count(), ns.redundancy()), (4, 1));
/// // J·N = 0, NᵀN = I, Nᵀ·t_p = 0.
/// let n = ns.basis();
/// assert!((j.to_dmatrix() * n).norm() < 1e-15);
/// assert!((n.tr_mul(n)[(0, 0)] - 1.0).abs() < 1e-15);
/// assert!(n.tr_mul(ns.t_particular()).norm() < 1e-15);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct NullSpace {
    pub(crate) t_particular: DVector<f64>,
    pub(crate) basis: DMatrix<f64>,
}

impl NullSpace {
    /// Factorises `Jᵀ` once and returns `t_p` and `N` for the wrench `w` (`n` entries, N
    /// and N·m; equilibrium `J·t + w = 0`).
    ///
    /// # Errors
    /// [`TensionError::Dimension`] or [`TensionError::NonFinite`] for a bad `w` or `J`,
    /// [`TensionError::TooFewCables`] when `m < n`, [`TensionError::RankDeficient`]
    /// (naming `pose`) when `J` has rank `< n`.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::{NullSpace, TensionError};
    /// use nalgebra::Matrix3xX;
    /// // Four cables in the plane z = 0 cannot hold a weight.
    /// let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
    ///     1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0,
    /// ]));
    /// let e = NullSpace::new(&j, &[0.0, 0.0, -9.81], &Pose::from_array([0.0; 6]));
    /// assert!(matches!(e, Err(TensionError::RankDeficient { rank: 2, dof: 3, .. })));
    /// ```
    pub fn new(j: &WrenchMatrix, w: &[f64], pose: &Pose) -> Result<Self, TensionError> {
        check_len("w", w, j.dof())?;
        Self::factor(j, w, pose)
    }

    /// [`NullSpace::new`] for a `w` already checked.
    pub(crate) fn factor(j: &WrenchMatrix, w: &[f64], pose: &Pose) -> Result<Self, TensionError> {
        let (t_particular, basis) = match j {
            WrenchMatrix::Three(j) => factor_matrix::<3>(j, w, pose)?,
            WrenchMatrix::Six(j) => factor_matrix::<6>(j, w, pose)?,
        };
        Ok(Self {
            t_particular,
            basis,
        })
    }

    /// `t_p = J⁺·(−w)`, N (`m` entries): the least-norm tensions that balance `w`.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::NullSpace;
    /// let j = WrenchMatrix::Three(nalgebra::Matrix3xX::identity(3));
    /// let ns = NullSpace::new(&j, &[-1.0, -2.0, -3.0], &Pose::from_array([0.0; 6])).unwrap();
    /// assert_eq!(ns.t_particular().as_slice(), &[1.0, 2.0, 3.0]);
    /// ```
    pub fn t_particular(&self) -> &DVector<f64> {
        &self.t_particular
    }

    /// `N`, an orthonormal basis of `null(J)` (`m × r`, dimensionless); see
    /// [`NullSpace`] for an example.
    pub fn basis(&self) -> &DMatrix<f64> {
        &self.basis
    }

    /// Number of cables `m`; see [`NullSpace`] for an example.
    pub fn cable_count(&self) -> usize {
        self.t_particular.len()
    }

    /// Degree of redundancy `r = m − n` (columns of `N`); see [`NullSpace`] for an
    /// example.
    pub fn redundancy(&self) -> usize {
        self.basis.ncols()
    }

    /// The tensions `t = t_p + N·λ`, N (`λ` in N).
    ///
    /// # Errors
    /// [`TensionError::Dimension`] when `λ` does not have `r` entries.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::NullSpace;
    /// use nalgebra::Matrix3xX;
    /// // Cables along +x, −x, +y, +z holding w = (0, −5, −9.81) N.
    /// let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
    ///     1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
    /// ]));
    /// let ns = NullSpace::new(&j, &[0.0, -5.0, -9.81], &Pose::from_array([0.0; 6])).unwrap();
    /// // λ moves the opposed pair together: t₁ = t₂ = |λ|/√2.
    /// let t = ns.tensions(&[10.0 * 2f64.sqrt()]).unwrap();
    /// assert!((t[0].abs() - 10.0).abs() < 1e-12 && (t[0] - t[1]).abs() < 1e-12);
    /// ```
    pub fn tensions(&self, lambda: &[f64]) -> Result<DVector<f64>, TensionError> {
        check_len("lambda", lambda, self.redundancy())?;
        Ok(self.tensions_unchecked(lambda))
    }

    pub(crate) fn tensions_unchecked(&self, lambda: &[f64]) -> DVector<f64> {
        let mut t = self.t_particular.clone();
        for (k, &l) in lambda.iter().enumerate() {
            t.axpy(l, &self.basis.column(k), 1.0);
        }
        t
    }

    /// `λ = Nᵀ·t`, N: the null-space coordinates of a tension vector (exact for any `t`
    /// that balances the wrench).
    ///
    /// # Errors
    /// [`TensionError::Dimension`] when `t` does not have `m` entries.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::NullSpace;
    /// use nalgebra::Matrix3xX;
    /// let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
    ///     1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
    /// ]));
    /// let ns = NullSpace::new(&j, &[0.0, -5.0, -9.81], &Pose::from_array([0.0; 6])).unwrap();
    /// let t = ns.tensions(&[3.0]).unwrap();
    /// assert!((ns.coordinates(t.as_slice()).unwrap()[0] - 3.0).abs() < 1e-12);
    /// ```
    pub fn coordinates(&self, t: &[f64]) -> Result<DVector<f64>, TensionError> {
        check_len("t", t, self.cable_count())?;
        Ok(self.basis.tr_mul(&DVector::from_column_slice(t)))
    }

    /// Negates each column of `N` whose entries sum below zero (see
    /// [`TensionProblem::with_rising_basis`](crate::TensionProblem::with_rising_basis)).
    pub(crate) fn orient_rising(&mut self) {
        for k in 0..self.basis.ncols() {
            if self.basis.column(k).sum() < 0.0 {
                self.basis.column_mut(k).neg_mut();
            }
        }
    }
}

fn factor_matrix<const N: usize>(
    j: &OMatrix<f64, Const<N>, Dyn>,
    w: &[f64],
    pose: &Pose,
) -> Result<(DVector<f64>, DMatrix<f64>), TensionError> {
    let m = j.ncols();
    if m < N {
        return Err(TensionError::TooFewCables { cables: m, dof: N });
    }
    let js = j.as_slice();
    if !js.iter().all(|x| x.is_finite()) {
        if let Some((index, &value)) = js.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            return Err(TensionError::NonFinite {
                what: "J",
                index,
                value,
            });
        }
    }
    // Jᵀ column-major (m × N): column k of Jᵀ is row k of J; on the stack when small.
    let mut scratch = Scratch::<f64, 96>::new(0.0);
    let a = scratch.slice(m * N);
    for (i, col) in js.chunks_exact(N).enumerate() {
        for (k, &v) in col.iter().enumerate() {
            a[k * m + i] = v;
        }
    }
    let mut wn = [0.0; N];
    wn.copy_from_slice(w);
    let r = m - N;
    let mut t_p = DVector::zeros(m);
    let mut basis = DMatrix::zeros(m, r);
    factor::<N>(a, m, &wn, pose, t_p.as_mut_slice(), basis.as_mut_slice())?;
    Ok((t_p, basis))
}

/// [`NullSpace::new`] into the caller's buffers, for hot loops that must not allocate:
/// from `Jᵀ` in `jt` (`m × N` column-major, so column `k` is row `k` of `J`; overwritten)
/// and the wrench `w` (N, N·m), writes `t_p = J⁺·(−w)` into `t_p` (`m` entries, N) and
/// `N` into `basis` (`m × (m − N)` column-major). The same QR routine as
/// [`NullSpace::new`]'s, so the same values bit for bit.
///
/// # Errors
/// [`TensionError::Dimension`] when `jt` or `basis` does not fit `m = t_p.len()`;
/// otherwise as [`NullSpace::new`].
///
/// # Example
/// ```
/// use cdpr_model::{Pose, WrenchMatrix};
/// use cdpr_tension::{NullSpace, nullspace::factor_into};
/// use nalgebra::Matrix3xX;
/// // Cables along +x, −x, +y, +z holding w = (0, −5, −9.81) N.
/// let j = Matrix3xX::from_column_slice(&[
///     1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
/// ]);
/// let (w, pose) = ([0.0, -5.0, -9.81], Pose::from_array([0.0; 6]));
/// let mut jt = j.transpose();
/// let (mut t_p, mut n) = ([0.0; 4], [0.0; 4]);
/// factor_into::<3>(jt.as_mut_slice(), &w, &pose, &mut t_p, &mut n).unwrap();
/// let ns = NullSpace::new(&WrenchMatrix::Three(j), &w, &pose).unwrap();
/// assert_eq!((&t_p[..], &n[..]), (ns.t_particular().as_slice(), ns.basis().as_slice()));
/// ```
pub fn factor_into<const N: usize>(
    jt: &mut [f64],
    w: &[f64; N],
    pose: &Pose,
    t_p: &mut [f64],
    basis: &mut [f64],
) -> Result<(), TensionError> {
    let m = t_p.len();
    check_len("w", w, N)?;
    if m < N {
        return Err(TensionError::TooFewCables { cables: m, dof: N });
    }
    for (what, found, expected) in [("jt", jt.len(), m * N), ("basis", basis.len(), m * (m - N))] {
        if found != expected {
            return Err(TensionError::Dimension {
                what,
                expected,
                found,
            });
        }
    }
    if let Some((i, &value)) = jt.iter().enumerate().find(|(_, x)| !x.is_finite()) {
        // The index into `J` (column-major `N × m`), as `NullSpace::new` names it.
        let index = (i % m) * N + i / m;
        return Err(TensionError::NonFinite {
            what: "J",
            index,
            value,
        });
    }
    factor::<N>(jt, m, w, pose, t_p, basis)
}

/// Householder QR with column pivoting of `a` (`Jᵀ`, `m × N` column-major, overwritten),
/// then `t_p` and `N` (column-major `m × (m − N)`) written to the output slices.
pub(crate) fn factor<const N: usize>(
    a: &mut [f64],
    m: usize,
    w: &[f64; N],
    pose: &Pose,
    t_p: &mut [f64],
    basis: &mut [f64],
) -> Result<(), TensionError> {
    // The common cable counts get a copy of the code with `m` known at compile time (it
    // spares the bounds checks; the factorisation stays latency-bound; see the module docs
    // for its time against nalgebra's ColPivQR).
    match m {
        4 => factor_m::<N, 4>(a, m, None, w, pose, t_p, basis),
        5 => factor_m::<N, 5>(a, m, None, w, pose, t_p, basis),
        6 => factor_m::<N, 6>(a, m, None, w, pose, t_p, basis),
        7 => factor_m::<N, 7>(a, m, None, w, pose, t_p, basis),
        8 => factor_m::<N, 8>(a, m, None, w, pose, t_p, basis),
        9 => factor_m::<N, 9>(a, m, None, w, pose, t_p, basis),
        10 => factor_m::<N, 10>(a, m, None, w, pose, t_p, basis),
        12 => factor_m::<N, 12>(a, m, None, w, pose, t_p, basis),
        _ => factor_m::<N, 0>(a, m, None, w, pose, t_p, basis),
    }
}

/// `Σ a_i·b_i` with four accumulators, so that the additions do not wait on each other.
#[inline(always)]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [0.0f64; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        for l in 0..4 {
            acc[l] += x[l] * y[l];
        }
    }
    let mut tail = 0.0;
    for (x, y) in ra.iter().zip(rb) {
        tail += x * y;
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// `y ← y − d·x`.
#[inline(always)]
fn axpy(y: &mut [f64], d: f64, x: &[f64]) {
    for (p, q) in y.iter_mut().zip(x) {
        *p -= d * q;
    }
}

/// [`factor`] with `m = M` fixed at compile time, or read from `m_dyn` when `M = 0`.
///
/// Householder QR with column pivoting `Jᵀ·P = Q·R`; then
/// `t_p = Q₁·y = (Jᵀ·P)·R⁻¹·y` with `Rᵀ·y = −Pᵀ·w` (from the original `Jᵀ`, a
/// matrix–vector product rather than `n` reflections), and `N = Q·[0; I]`. The original
/// is `j_cols` (`J`'s `m` columns, `Jᵀ`'s rows) when the caller still has them, else a
/// copy of `a` made first; the same numbers either way.
#[allow(clippy::too_many_arguments)]
pub(crate) fn factor_m<const N: usize, const M: usize>(
    a: &mut [f64],
    m_dyn: usize,
    j_cols: Option<&[[f64; N]]>,
    w: &[f64; N],
    pose: &Pose,
    t_p: &mut [f64],
    basis: &mut [f64],
) -> Result<(), TensionError> {
    let m = if M == 0 { m_dyn } else { M };
    debug_assert_eq!(m, m_dyn);
    let a = &mut a[..m * N];
    let mut orig_scratch;
    let orig: &[f64] = match j_cols {
        Some(cols) => {
            debug_assert_eq!(cols.len(), m);
            &[]
        }
        None => {
            orig_scratch = Scratch::<f64, 96>::new(0.0);
            let orig = orig_scratch.slice(m * N);
            orig.copy_from_slice(a);
            orig
        }
    };
    let mut st = QrState::<N> {
        perm: [0; N],
        diag: [0.0; N],
        beta: [0.0; N],
        norms: [0.0; N],
        first: [0.0; N],
        r00: 0.0,
    };
    for (k, p) in st.perm.iter_mut().enumerate() {
        *p = k;
    }
    for c in 0..N {
        let col = &a[c * m..(c + 1) * m];
        st.norms[c] = dot(col, col);
        st.first[c] = st.norms[c];
    }
    // The steps k = 0 … N − 1 written out with `k` a literal rather than a loop: inlined,
    // every slice length `m − k` is then a constant (for `M > 0`) and the inner loops
    // unroll; the arithmetic, and so every bit of the result, is that of the loop.
    const { assert!(N <= 6) };
    macro_rules! each_k {
        ($f:expr; $($k:literal)*) => { $( if $k < N { $f($k)?; } )* };
    }
    each_k!(|k| reflect::<N>(k, a, m, &mut st, pose); 0 1 2 3 4 5);
    let QrState {
        perm, diag, beta, ..
    } = st;
    // Rᵀ·y = −Pᵀ·w (forward substitution); R_kc (k < c) is a[c*m + k].
    let mut y = [0.0f64; N];
    for c in 0..N {
        let mut s = -w[perm[c]];
        for (k, yk) in y.iter().enumerate().take(c) {
            s -= a[c * m + k] * yk;
        }
        y[c] = s / diag[c];
    }
    // z = R⁻¹·y (back substitution), t_p = Σ_c z_c·(column perm[c] of Jᵀ).
    let mut z = [0.0f64; N];
    for c in (0..N).rev() {
        let mut s = y[c];
        for k in c + 1..N {
            s -= a[k * m + c] * z[k];
        }
        z[c] = s / diag[c];
    }
    t_p.fill(0.0);
    for c in 0..N {
        let (d, pc) = (-z[c], perm[c]);
        match j_cols {
            // Column pc of Jᵀ is entry pc of each column of J: the axpy's operations.
            Some(cols) => {
                for (p, col) in t_p.iter_mut().zip(&cols[..m]) {
                    *p -= d * col[pc];
                }
            }
            None => axpy(t_p, d, &orig[pc * m..(pc + 1) * m]),
        }
    }
    // N = H₀·H₁·…·H_{n−1}·[0; I].
    for (c, col) in basis.chunks_exact_mut(m).enumerate() {
        col.fill(0.0);
        col[N + c] = 1.0;
    }
    each_k!(|k| reflect_basis(k, a, m, beta[k], basis); 5 4 3 2 1 0);
    Ok(())
}

/// `H_k = I − β·v·vᵀ` (`v` below the diagonal of column `k` of `a`) applied to each
/// column of `basis` (`m` rows), in [`factor_m`].
#[inline(always)]
fn reflect_basis(
    k: usize,
    a: &[f64],
    m: usize,
    beta: f64,
    basis: &mut [f64],
) -> Result<(), TensionError> {
    let v = &a[k * m + k..(k + 1) * m];
    for col in basis.chunks_exact_mut(m) {
        let xs = &mut col[k..];
        let d = dot(v, xs) * beta;
        axpy(xs, d, v);
    }
    Ok(())
}

/// The pivoting state of the QR in [`factor_m`]: the permutation, `R`'s diagonal, the
/// reflections' `β = 2/‖v‖²`, the remaining columns' squared norms (and their values
/// when last computed in full), `|R_00|`.
struct QrState<const N: usize> {
    perm: [usize; N],
    diag: [f64; N],
    beta: [f64; N],
    norms: [f64; N],
    first: [f64; N],
    r00: f64,
}

/// Step `k` of the pivoted Householder QR of `a` (`m × N`, column-major) in
/// [`factor_m`]: the column of largest remaining norm is swapped in, the rank is tested
/// on its norm, and its reflection `H_k = I − β·v·vᵀ` is applied to the columns right of
/// it (their norms downdated).
#[inline(always)]
fn reflect<const N: usize>(
    k: usize,
    a: &mut [f64],
    m: usize,
    st: &mut QrState<N>,
    pose: &Pose,
) -> Result<(), TensionError> {
    let mut best = k;
    for c in k + 1..N {
        if st.norms[c] > st.norms[best] {
            best = c;
        }
    }
    if best != k {
        for i in 0..m {
            a.swap(k * m + i, best * m + i);
        }
        st.perm.swap(k, best);
        st.norms.swap(k, best);
        st.first.swap(k, best);
    }
    let col = &a[k * m + k..(k + 1) * m];
    let norm = dot(col, col).sqrt();
    if k == 0 {
        st.r00 = norm;
    }
    let r00 = st.r00;
    if norm.is_nan() || norm <= RANK_TOLERANCE * r00 || r00 == 0.0 {
        return Err(TensionError::RankDeficient {
            rank: k,
            dof: N,
            pose: *pose,
            pivot: if r00 > 0.0 { norm / r00 } else { 0.0 },
        });
    }
    let (head, tail) = a.split_at_mut((k + 1) * m);
    let v = &mut head[k * m + k..];
    let alpha = if v[0] > 0.0 { -norm } else { norm };
    v[0] -= alpha;
    let b = 2.0 / dot(v, v);
    st.beta[k] = b;
    st.diag[k] = alpha;
    for c in 0..N - k - 1 {
        let col = &mut tail[c * m + k..(c + 1) * m];
        let d = dot(v, col) * b;
        axpy(col, d, v);
        let cc = k + 1 + c;
        st.norms[cc] -= col[0] * col[0];
        if st.norms[cc] <= 1e-6 * st.first[cc] {
            let rest = &col[1..];
            st.norms[cc] = dot(rest, rest);
            st.first[cc] = st.norms[cc];
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests;
