//! The minimum-sum LP for any `r` through **clarabel**'s interior-point method, then moved
//! to a vertex: `min cᵀλ` s.t. `lo ≤ N·λ ≤ hi` as `A·λ + s = b`, `s ≥ 0` with the
//! `2m` unit rows of [`Inequalities`] (`A = −C`, `b = −d`).
//!
//! An interior-point answer `λ̃` is optimal within clarabel's tolerances (1e-8) but lies
//! strictly inside: it is moved to a vertex of the optimal face ("purification"). The
//! bounds nearly tight at `λ̃` start the active set; while fewer than `r` independent
//! bounds are active, `λ` moves along a direction orthogonal to them (so it stays on
//! them and `cᵀλ` does not rise) until the next bound blocks it. The vertex is then
//! solved from its `r` bounds exactly as the enumeration solves a subset, and accepted
//! only if it is feasible and no worse than `λ̃`; otherwise the exact projection of `λ̃`
//! onto the feasible set ([`project`]) is returned (optimal within clarabel's
//! tolerances).
//!
//! Feasibility is decided by the exact dual active-set method first, so the verdict is the
//! one of [`TensionProblem::is_feasible`] whatever clarabel's tolerances; should clarabel
//! find no optimum in a set that is not empty, the vertex enumeration answers (or reports
//! [`TensionError::TooManyVertices`]).

use crate::error::TensionError;
use crate::problem::{Bound, INSIDE_TOLERANCE, TensionProblem};
use crate::qp::{Inequalities, project};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};
use nalgebra::{DMatrix, DVector};

/// Normalised slack (N) below which a bound counts as active at the interior point, times
/// [`TensionProblem::scale`]: clarabel's own tolerances are 1e-8.
const ACTIVE_SLACK: f64 = 1e-6;

impl TensionProblem {
    /// The λ of least `cᵀλ` over the feasible set by clarabel and purification (see the
    /// module docs), `Ok(None)` when the set is empty.
    pub(crate) fn interior_point_min(&self, c: &[f64]) -> Result<Option<Vec<f64>>, TensionError> {
        let ineq = Inequalities::from_problem(self);
        let lambda_mid = self.basis().tr_mul(&self.t_mid());
        let start = match project(&ineq, lambda_mid.as_slice()) {
            Ok(None) => return Ok(None),
            Ok(Some(s)) => s.lambda,
            Err(iterations) => return Err(TensionError::QpStalled { iterations }),
        };
        let Some(tilde) = solve_lp(&ineq, c) else {
            // clarabel gave no optimum although the set is not empty (a sliver thinner
            // than its tolerances; never seen in testing): the exact enumeration decides.
            return self.enumerate_vertices_min(c);
        };
        if let Some(v) = self.purify(&ineq, c, &tilde) {
            return Ok(Some(v));
        }
        match project(&ineq, &tilde) {
            Ok(Some(s)) => Ok(Some(s.lambda.as_slice().to_vec())),
            Ok(None) => Ok(Some(start.as_slice().to_vec())),
            Err(iterations) => Err(TensionError::QpStalled { iterations }),
        }
    }

    /// A vertex of the optimal face near `tilde`, solved from its `r` bounds; `None` when
    /// no vertex is found that is feasible and no worse than `tilde`.
    fn purify(&self, ineq: &Inequalities, c: &[f64], tilde: &[f64]) -> Option<Vec<f64>> {
        let r = self.redundancy();
        let nc = ineq.d.len();
        let scale = self.scale();
        let row = |k: usize| &ineq.rows[k * r..(k + 1) * r];
        let slack = |k: usize, x: &[f64]| dot(row(k), x) - ineq.d[k];
        let mut x = tilde.to_vec();
        // Orthonormal rows of the active bounds (Gram–Schmidt), and the bounds themselves.
        let mut basis: Vec<Vec<f64>> = Vec::with_capacity(r);
        let mut active: Vec<usize> = Vec::with_capacity(r);
        let mut order: Vec<usize> = (0..nc).collect();
        order.sort_by(|&a, &b| slack(a, &x).total_cmp(&slack(b, &x)));
        for &k in &order {
            if active.len() == r || slack(k, &x) > ACTIVE_SLACK * scale {
                break;
            }
            push_if_independent(&mut basis, &mut active, k, row(k));
        }
        while active.len() < r {
            // A direction orthogonal to the active rows: the unit vector with the largest
            // part outside their span, that part.
            let mut d = (0..r)
                .map(|j| {
                    let mut e = vec![0.0; r];
                    e[j] = 1.0;
                    outside_span(&basis, &e)
                })
                .max_by(|a, b| norm(a).total_cmp(&norm(b)))?;
            let dn = norm(&d);
            d.iter_mut().for_each(|v| *v /= dn);
            if dot(c, &d) > 0.0 {
                d.iter_mut().for_each(|v| *v = -*v);
            }
            // Ratio test: the first bound that the move along d would cross.
            let mut best: Option<(f64, usize)> = None;
            for k in 0..nc {
                if active.contains(&k) {
                    continue;
                }
                let rate = dot(row(k), &d);
                if rate < -1e-12 {
                    let step = (slack(k, &x) / -rate).max(0.0);
                    if best.is_none_or(|(s, _)| step < s) {
                        best = Some((step, k));
                    }
                }
            }
            let (step, k) = best?;
            x.iter_mut().zip(&d).for_each(|(xi, di)| *xi += step * di);
            if !push_if_independent(&mut basis, &mut active, k, row(k)) {
                return None;
            }
        }
        let vertex = self.solve_vertex(ineq, &active)?;
        let tol = INSIDE_TOLERANCE * scale;
        let feasible = (0..self.cable_count()).all(|i| {
            let v: f64 = (0..r).map(|col| self.basis()[(i, col)] * vertex[col]).sum();
            let (lo, hi) = self.row_bounds(i);
            v >= lo - tol && v <= hi + tol
        });
        let no_worse = dot(c, &vertex) <= dot(c, tilde) + ACTIVE_SLACK * scale * norm(c);
        (feasible && no_worse).then_some(vertex)
    }

    /// The λ where the bounds `active` (indices into `ineq`) hold with equality, solved as
    /// the enumeration solves a subset: rows `N_i` and values `lo_i` / `hi_i` in the
    /// order of the bound index `2i` (min) / `2i + 1` (max), one LU.
    fn solve_vertex(&self, ineq: &Inequalities, active: &[usize]) -> Option<Vec<f64>> {
        let r = self.redundancy();
        let mut bounds: Vec<(usize, Bound)> = active.iter().map(|&k| ineq.tag[k]).collect();
        bounds.sort_by_key(|&(i, b)| 2 * i + usize::from(b == Bound::Max));
        let mut a = DMatrix::zeros(r, r);
        let mut b = DVector::zeros(r);
        for (row, &(i, bound)) in bounds.iter().enumerate() {
            for col in 0..r {
                a[(row, col)] = self.basis()[(i, col)];
            }
            let (lo, hi) = self.row_bounds(i);
            b[row] = if bound == Bound::Min { lo } else { hi };
        }
        let x = a.lu().solve(&b)?;
        x.iter()
            .all(|v| v.is_finite())
            .then(|| x.as_slice().to_vec())
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn norm(v: &[f64]) -> f64 {
    dot(v, v).sqrt()
}

/// The part of `v` outside the span of the orthonormal `basis`.
fn outside_span(basis: &[Vec<f64>], v: &[f64]) -> Vec<f64> {
    let mut u = v.to_vec();
    for q in basis {
        let d = dot(q, &u);
        for (ui, qi) in u.iter_mut().zip(q) {
            *ui -= d * qi;
        }
    }
    u
}

/// Adds bound `k` (unit row `row`) to the active set if it is independent of those there
/// (its part outside their span has norm above 1e-9); whether it was added.
fn push_if_independent(
    basis: &mut Vec<Vec<f64>>,
    active: &mut Vec<usize>,
    k: usize,
    row: &[f64],
) -> bool {
    let mut u = outside_span(basis, row);
    let n = norm(&u);
    if n <= 1e-9 {
        return false;
    }
    u.iter_mut().for_each(|v| *v /= n);
    basis.push(u);
    active.push(k);
    true
}

/// clarabel on `min cᵀλ` s.t. `C·λ ≥ d`: its λ when it reports an optimum (full or
/// reduced accuracy), else `None`.
fn solve_lp(ineq: &Inequalities, c: &[f64]) -> Option<Vec<f64>> {
    let r = ineq.r;
    let nc = ineq.d.len();
    // A = −C in compressed columns (dense: every row has r entries), b = −d.
    let mut colptr = Vec::with_capacity(r + 1);
    let mut rowval = Vec::with_capacity(nc * r);
    let mut nzval = Vec::with_capacity(nc * r);
    for col in 0..r {
        colptr.push(rowval.len());
        for k in 0..nc {
            let v = -ineq.rows[k * r + col];
            if v != 0.0 {
                rowval.push(k);
                nzval.push(v);
            }
        }
    }
    colptr.push(rowval.len());
    let a = CscMatrix::new(nc, r, colptr, rowval, nzval);
    let b: Vec<f64> = ineq.d.iter().map(|d| -d).collect();
    let p = CscMatrix::zeros((r, r));
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .build()
        .ok()?;
    let cones = [SupportedConeT::NonnegativeConeT(nc)];
    let mut solver = DefaultSolver::new(&p, c, &a, &b, &cones, settings).ok()?;
    solver.solve();
    matches!(
        solver.solution.status,
        SolverStatus::Solved | SolverStatus::AlmostSolved
    )
    .then(|| solver.solution.x.clone())
    .filter(|x| x.iter().all(|v| v.is_finite()))
}

#[cfg(test)]
mod test {
    use super::*;
    use cdpr_model::{Pose, WrenchMatrix};
    use nalgebra::Matrix3xX;

    /// Cables along +x, +x, −x, −x, +y, +z holding (0, −5, −9.81) N: r = 3, and the sum is
    /// flat along t₁ − t₂, so the optimum is an edge (t₃ = t₄ = 5 N, t₁ + t₂ = 10 N).
    fn flat_edge() -> TensionProblem {
        let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
            1.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0,
            1.0,
        ]));
        TensionProblem::new(
            &j,
            &[0.0, -5.0, -9.81],
            &[1.0, 1.0, 5.0, 5.0, 1.0, 1.0],
            &[100.0; 6],
            Pose::from_array([0.0; 6]),
        )
        .unwrap()
    }

    fn sum_coefficients(p: &TensionProblem) -> Vec<f64> {
        (0..p.redundancy())
            .map(|k| p.basis().column(k).sum())
            .collect()
    }

    #[test]
    fn an_optimal_edge_is_left_at_one_of_its_ends() {
        let p = flat_edge();
        let c = sum_coefficients(&p);
        let l = p.interior_point_min(&c).unwrap().unwrap();
        let t = p.tensions(&l).unwrap();
        assert!((t.sum() - (10.0 + 10.0 + 5.0 + 9.81)).abs() < 1e-9, "{t}");
        // A vertex: three bounds tight (t₃ = t₄ = 5 N and one of t₁, t₂ at 1 N).
        let tight = (0..6)
            .filter(|&i| (t[i] - p.t_min()[i]).abs() < 1e-9 || (t[i] - p.t_max()[i]).abs() < 1e-9)
            .count();
        assert_eq!(tight, 3, "{t}");
        assert!(
            (t[0] - 1.0).abs() < 1e-9 || (t[1] - 1.0).abs() < 1e-9,
            "{t}"
        );
    }

    #[test]
    fn purification_from_far_outside_gives_a_feasible_vertex_or_nothing() {
        let p = flat_edge();
        let c = sum_coefficients(&p);
        let ineq = Inequalities::from_problem(&p);
        let scale = p.scale();
        for far in [[1e4, 1e4, 1e4], [-1e4, 3e3, 0.0], [0.0, 0.0, -5e3]] {
            if let Some(v) = p.purify(&ineq, &c, &far) {
                let t = p.tensions(&v).unwrap();
                for i in 0..6 {
                    assert!(t[i] >= p.t_min()[i] - 1e-12 * scale, "{t}");
                    assert!(t[i] <= p.t_max()[i] + 1e-12 * scale, "{t}");
                }
            }
        }
    }

    #[test]
    fn clarabel_reports_the_lp_optimum() {
        let p = flat_edge();
        let c = sum_coefficients(&p);
        let l = solve_lp(&Inequalities::from_problem(&p), &c).unwrap();
        let t = p.tensions(&l).unwrap();
        // Interior-point accuracy: within 1e-6 N of the least sum.
        assert!((t.sum() - 34.81).abs() < 1e-6, "{t}");
    }
}
