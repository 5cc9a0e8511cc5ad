//! The tension QP for any redundancy: `min ‖t − t_ref‖²` s.t. `J·t = −w`,
//! `t_min ≤ t ≤ t_max`, solved exactly in λ-space by the dual active-set method of
//! Goldfarb and Idnani (1983) — the algorithm of quadprog — specialised to an identity
//! Hessian.
//!
//! With `t = t_p + N·λ`, `NᵀN = I` and `Nᵀ·t_p = 0`,
//! `‖t − t_ref‖² = const + ‖λ − Nᵀ·t_ref‖²`: the QP is the projection of
//! `λ_ref = Nᵀ·t_ref` onto the polytope `lo ≤ N·λ ≤ hi` (`lo = t_min − t_p`,
//! `hi = t_max − t_p`). The dual method starts at the unconstrained minimum `λ_ref` and
//! adds the most violated bound until none is violated, or proves that none can be met
//! (no phase 1 is needed; infeasibility is detected, not assumed).
//!
//! The closed-form methods (`crate::closed_form`) are this QP without its bounds.

use crate::error::TensionError;
use crate::problem::{Bound, INSIDE_TOLERANCE, TensionProblem, check_len};
use crate::scratch::Scratch;
use nalgebra::DVector;

/// The `2m` bounds as inequalities `c_k·λ ≥ d_k` with unit rows `c_k`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Inequalities {
    pub r: usize,
    /// Row-major `k × r`.
    pub rows: Vec<f64>,
    pub d: Vec<f64>,
    pub tag: Vec<(usize, Bound)>,
    pub violated_constant: bool,
    pub tol: f64,
}

impl Inequalities {
    /// An empty system in `r` unknowns for `m` cables; `tol` in the unit of λ.
    pub fn new(r: usize, m: usize, tol: f64) -> Self {
        Self {
            r,
            rows: Vec::with_capacity(2 * m * r),
            d: Vec::with_capacity(2 * m),
            tag: Vec::with_capacity(2 * m),
            violated_constant: false,
            tol,
        }
    }

    /// Adds cable `i`'s bounds `lo ≤ row·λ ≤ hi`, each divided by `‖row‖`.
    pub fn push_cable(&mut self, i: usize, row: &[f64], lo: f64, hi: f64) {
        let norm = row.iter().map(|x| x * x).sum::<f64>().sqrt();
        if norm <= 1e-12 {
            if lo > self.tol || hi < -self.tol {
                self.violated_constant = true;
            }
            return;
        }
        let inv = 1.0 / norm;
        self.rows.extend(row.iter().map(|x| x * inv));
        self.d.push(lo * inv);
        self.tag.push((i, Bound::Min));
        self.rows.extend(row.iter().map(|x| -x * inv));
        self.d.push(-hi * inv);
        self.tag.push((i, Bound::Max));
    }

    /// The bounds `lo_i ≤ N_i·λ ≤ hi_i` of a problem.
    pub fn from_problem(p: &TensionProblem) -> Self {
        let r = p.redundancy();
        let m = p.cable_count();
        let mut out = Self::new(r, m, INSIDE_TOLERANCE * p.scale());
        let mut row = vec![0.0; r];
        for i in 0..m {
            let (lo, hi) = p.row_bounds(i);
            for (k, x) in row.iter_mut().enumerate() {
                *x = p.basis()[(i, k)];
            }
            out.push_cable(i, &row, lo, hi);
        }
        out
    }

    fn row(&self, k: usize) -> &[f64] {
        &self.rows[k * self.r..(k + 1) * self.r]
    }

    fn slack(&self, k: usize, x: &[f64]) -> f64 {
        dot(self.row(k), x) - self.d[k]
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// The QP's answer in λ-space; see [`TensionProblem::qp`] for an example.
#[derive(Debug, Clone, PartialEq)]
pub struct QpSolution {
    /// The minimiser λ*, N.
    pub lambda: DVector<f64>,
    /// The bounds active at λ*, as (cable, bound).
    pub active: Vec<(usize, Bound)>,
    /// Their Lagrange multipliers (≥ 0), same order.
    pub multipliers: Vec<f64>,
    /// Iterations of the dual method.
    pub iterations: usize,
}

/// `min ½‖λ − λ_ref‖²` s.t. `lo ≤ N·λ ≤ hi`: `Ok(None)` when the bounds cannot be met,
/// `Err(iterations)` if the iteration limit is reached (the dual objective rises at every
/// step, so this would take a numerical breakdown; it has not been seen in testing).
pub(crate) fn project(
    ineq: &Inequalities,
    lambda_ref: &[f64],
) -> Result<Option<QpSolution>, usize> {
    if ineq.violated_constant {
        return Ok(None);
    }
    let r = ineq.r;
    let nc = ineq.d.len();
    let mut x = lambda_ref.to_vec();
    if r == 0 {
        return Ok((0..nc)
            .all(|k| ineq.slack(k, &x) >= -ineq.tol)
            .then(|| QpSolution {
                lambda: DVector::zeros(0),
                active: vec![],
                multipliers: vec![],
                iterations: 0,
            }));
    }
    // Scratch on the stack for small r: J (r × r, column-major) starts as the identity,
    // R (upper triangular) empty, and the vectors d, z, r of step 2.
    let need = 2 * r * r + 3 * r;
    let mut scratch = Scratch::<f64, 64>::new(0.0);
    let buf = scratch.slice(need);
    let (jm, rest) = buf.split_at_mut(r * r);
    let (rm, rest) = rest.split_at_mut(r * r);
    let (d, rest) = rest.split_at_mut(r);
    let (z, rv) = rest.split_at_mut(r);
    for k in 0..r {
        jm[k * r + k] = 1.0;
    }
    let mut active: Vec<usize> = Vec::with_capacity(r);
    let mut u: Vec<f64> = Vec::with_capacity(r + 1);
    let max_iter = 10 * (nc + r) + 50;
    let mut iterations = 0;
    loop {
        // Step 1: the most violated constraint.
        let mut p = usize::MAX;
        let mut worst = -ineq.tol;
        for k in 0..nc {
            let s = ineq.slack(k, &x);
            if s < worst && !active.contains(&k) {
                worst = s;
                p = k;
            }
        }
        if p == usize::MAX {
            return Ok(Some(QpSolution {
                lambda: DVector::from_vec(x),
                active: active.iter().map(|&k| ineq.tag[k]).collect(),
                multipliers: u,
                iterations,
            }));
        }
        let mut u_p = 0.0;
        loop {
            iterations += 1;
            if iterations > max_iter {
                return Err(iterations);
            }
            let np = ineq.row(p);
            let q = active.len();
            // d = Jᵀ·n_p; z = J₂·d₂; r = R⁻¹·d₁.
            for (c, dc) in d.iter_mut().enumerate() {
                *dc = dot(&jm[c * r..(c + 1) * r], np);
            }
            z.fill(0.0);
            for c in q..r {
                for (zi, ji) in z.iter_mut().zip(&jm[c * r..(c + 1) * r]) {
                    *zi += d[c] * ji;
                }
            }
            for i in (0..q).rev() {
                let mut s = d[i];
                for c in i + 1..q {
                    s -= rm[c * r + i] * rv[c];
                }
                rv[i] = s / rm[i * r + i];
            }
            // Partial (dual) step length.
            let mut t1 = f64::INFINITY;
            let mut l = usize::MAX;
            for i in 0..q {
                if rv[i] > 1e-14 {
                    let ratio = u[i] / rv[i];
                    if ratio < t1 {
                        t1 = ratio;
                        l = i;
                    }
                }
            }
            // Full (primal) step length.
            let zz = dot(z, np);
            let s_p = ineq.slack(p, &x);
            let t2 = if zz > 1e-13 { -s_p / zz } else { f64::INFINITY };
            if t1.is_infinite() && t2.is_infinite() {
                return Ok(None); // no step can satisfy constraint p: infeasible
            }
            if t2.is_infinite() {
                for i in 0..q {
                    u[i] -= t1 * rv[i];
                }
                u_p += t1;
                drop_constraint(jm, rm, r, &mut active, &mut u, l);
                continue;
            }
            let t = t1.min(t2);
            for (xi, zi) in x.iter_mut().zip(z.iter()) {
                *xi += t * zi;
            }
            for i in 0..q {
                u[i] -= t * rv[i];
            }
            u_p += t;
            if t2 <= t1 {
                // Full step: p joins the active set.
                add_constraint(jm, rm, r, q, d);
                active.push(p);
                u.push(u_p);
                break;
            }
            drop_constraint(jm, rm, r, &mut active, &mut u, l);
        }
    }
}

/// Adds the constraint with `d = Jᵀ·n_p` as the `(q+1)`-th active one: Givens rotations
/// zero `d[q+1..]` (rotating the columns of J alike), then `d[..=q]` becomes R's new
/// column.
fn add_constraint(jm: &mut [f64], rm: &mut [f64], r: usize, q: usize, d: &mut [f64]) {
    for j in (q + 1..r).rev() {
        let (a, b) = (d[j - 1], d[j]);
        let h = a.hypot(b);
        if h == 0.0 {
            continue;
        }
        let (c, s) = (a / h, b / h);
        d[j - 1] = h;
        d[j] = 0.0;
        for k in 0..r {
            let (x, y) = (jm[(j - 1) * r + k], jm[j * r + k]);
            jm[(j - 1) * r + k] = c * x + s * y;
            jm[j * r + k] = -s * x + c * y;
        }
    }
    for i in 0..=q {
        rm[q * r + i] = d[i];
    }
}

/// Removes active constraint `l`: delete its column of R, restore the triangle with
/// Givens rotations (rotating the columns of J alike).
fn drop_constraint(
    jm: &mut [f64],
    rm: &mut [f64],
    r: usize,
    active: &mut Vec<usize>,
    u: &mut Vec<f64>,
    l: usize,
) {
    let q = active.len();
    active.remove(l);
    u.remove(l);
    for c in l..q - 1 {
        for i in 0..r {
            rm[c * r + i] = rm[(c + 1) * r + i];
        }
    }
    for i in 0..r {
        rm[(q - 1) * r + i] = 0.0;
    }
    for j in l..q - 1 {
        let (a, b) = (rm[j * r + j], rm[j * r + j + 1]);
        let h = a.hypot(b);
        if h == 0.0 {
            continue;
        }
        let (c, s) = (a / h, b / h);
        for col in j..q - 1 {
            let (x, y) = (rm[col * r + j], rm[col * r + j + 1]);
            rm[col * r + j] = c * x + s * y;
            rm[col * r + j + 1] = -s * x + c * y;
        }
        rm[j * r + j + 1] = 0.0;
        for k in 0..r {
            let (x, y) = (jm[j * r + k], jm[(j + 1) * r + k]);
            jm[j * r + k] = c * x + s * y;
            jm[(j + 1) * r + k] = -s * x + c * y;
        }
    }
}

impl TensionProblem {
    /// Solves `min ‖t − t_ref‖²` s.t. `J·t + w = 0`, `t_min ≤ t ≤ t_max` exactly (dual
    /// active set, see the module docs). `Ok(None)` when no tensions meet the bounds.
    ///
    /// # Errors
    /// [`TensionError::Dimension`] when `t_ref` does not have `m` entries,
    /// [`TensionError::QpStalled`] if the dual method hits its iteration limit.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::TensionProblem;
    /// use nalgebra::Matrix3xX;
    /// // Opposed cables along x, one along y, one along z.
    /// let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
    ///     1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
    /// ]));
    /// let p = TensionProblem::new(&j, &[0.0, -5.0, -9.81], &[2.0; 4], &[100.0; 4], Pose::from_array([0.0; 6])).unwrap();
    /// // Minimum-norm tensions: the opposed pair sits at its lower bound.
    /// let (t, _) = p.qp(&[0.0; 4]).unwrap().unwrap();
    /// assert!((t[0] - 2.0).abs() < 1e-12 && (t[1] - 2.0).abs() < 1e-12);
    /// assert!((t[2] - 5.0).abs() < 1e-12 && (t[3] - 9.81).abs() < 1e-12);
    /// ```
    pub fn qp(&self, t_ref: &[f64]) -> Result<Option<(DVector<f64>, QpSolution)>, TensionError> {
        check_len("t_ref", t_ref, self.cable_count())?;
        let lambda_ref = self.basis().tr_mul(&DVector::from_column_slice(t_ref));
        let ineq = Inequalities::from_problem(self);
        let sol = project(&ineq, lambda_ref.as_slice())
            .map_err(|iterations| TensionError::QpStalled { iterations })?;
        Ok(sol.map(|sol| {
            let t = self.tensions_unchecked(sol.lambda.as_slice());
            (t, sol)
        }))
    }
}
