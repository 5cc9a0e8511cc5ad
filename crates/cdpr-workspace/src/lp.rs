//! The max–min slack LP behind every tension margin:
//! `max s` over `(λ, s)` subject to `a_kᵀλ + b_k ≥ s` for every row `k` and, optionally,
//! `|λ_j| ≤ B`. Rows in opposite pairs without the box (`a_{2i+1} = −a_{2i}`: a cable's
//! lower and upper bound, the margin's form) are solved exactly for `r ≤ 2` by the simplex
//! method of `simplex`, on the stack; other rows with `r = 1` exactly too (the optimum of a
//! concave piecewise-linear function lies where a rising and a falling line cross, or at
//! an end of the box); the rest, and whatever the exact solvers refuse, by clarabel's
//! interior-point method.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};

/// Rows `a_k` (`r` entries each, row-major in `a`) and offsets `b_k`.
#[derive(Debug, Clone)]
pub struct MaxMinSlack<'a> {
    /// Redundancy `r` (variables of λ).
    pub r: usize,
    /// `a` row-major: `rows × r`.
    pub a: &'a [f64],
    /// `b`: one per row.
    pub b: &'a [f64],
    /// `|λ_j| ≤ bound` when given.
    pub bound: Option<f64>,
}

impl MaxMinSlack<'_> {
    /// The optimal `s`, or `None` when the LP is unbounded or the solver fails.
    ///
    /// ```
    /// use cdpr_workspace::lp::MaxMinSlack;
    /// // max over λ of min(λ + 1, −λ + 3) = 2 at λ = 1.
    /// let lp = MaxMinSlack { r: 1, a: &[1.0, -1.0], b: &[1.0, 3.0], bound: None };
    /// assert!((lp.solve().unwrap() - 2.0).abs() < 1e-12);
    /// ```
    pub fn solve(&self) -> Option<f64> {
        if self.bound.is_none() && self.r <= 2 && self.is_paired() {
            if let Some(s) = crate::simplex::paired_max_min_slack(self.r, self.a, self.b) {
                return Some(s);
            }
        }
        if self.r == 1 {
            self.solve_line()
        } else {
            self.solve_clarabel()
        }
    }

    /// Whether the rows come in opposite pairs, `a_{2i+1} = −a_{2i}`.
    fn is_paired(&self) -> bool {
        let r = self.r;
        self.b.len().is_multiple_of(2)
            && self.a.len() == self.b.len() * r
            && self
                .a
                .chunks_exact(2 * r)
                .all(|p| (0..r).all(|j| p[r + j] == -p[j]))
    }

    /// The same optimum by clarabel alone, whatever the rows: the reference the exact
    /// solvers are tested against.
    ///
    /// ```
    /// use cdpr_workspace::lp::MaxMinSlack;
    /// let lp = MaxMinSlack { r: 1, a: &[1.0, -1.0], b: &[1.0, 3.0], bound: None };
    /// assert!((lp.solve_interior_point().unwrap() - 2.0).abs() < 1e-7);
    /// ```
    pub fn solve_interior_point(&self) -> Option<f64> {
        self.solve_clarabel()
    }

    fn value_at(&self, l: f64) -> f64 {
        self.a
            .iter()
            .zip(self.b)
            .map(|(a, b)| a * l + b)
            .fold(f64::INFINITY, f64::min)
    }

    fn solve_line(&self) -> Option<f64> {
        let mut best = f64::NEG_INFINITY;
        let mut rising = false;
        let mut falling = false;
        if let Some(bd) = self.bound {
            best = best.max(self.value_at(bd)).max(self.value_at(-bd));
        }
        for (&ai, &bi) in self.a.iter().zip(self.b) {
            rising |= ai > 0.0;
            falling |= ai < 0.0;
            if ai <= 0.0 {
                continue;
            }
            for (&aj, &bj) in self.a.iter().zip(self.b) {
                if aj >= 0.0 {
                    continue;
                }
                let l = (bj - bi) / (ai - aj);
                if self.bound.is_none_or(|bd| l.abs() <= bd) {
                    best = best.max(self.value_at(l));
                }
            }
        }
        if !rising && !falling {
            return Some(self.value_at(0.0));
        }
        if self.bound.is_none() && !(rising && falling) {
            return None;
        }
        best.is_finite().then_some(best)
    }

    fn solve_clarabel(&self) -> Option<f64> {
        let r = self.r;
        let rows = self.b.len();
        let nb = if self.bound.is_some() { 2 * r } else { 0 };
        let nc = rows + nb;
        // x = (λ, s); constraint s − a_kᵀλ ≤ b_k, and ±λ_j ≤ B.
        let mut colptr = Vec::with_capacity(r + 2);
        let mut rowval = Vec::new();
        let mut nzval = Vec::new();
        for col in 0..r {
            colptr.push(rowval.len());
            for k in 0..rows {
                let v = -self.a[k * r + col];
                if v != 0.0 {
                    rowval.push(k);
                    nzval.push(v);
                }
            }
            if nb > 0 {
                rowval.push(rows + 2 * col);
                nzval.push(1.0);
                rowval.push(rows + 2 * col + 1);
                nzval.push(-1.0);
            }
        }
        colptr.push(rowval.len());
        for k in 0..rows {
            rowval.push(k);
            nzval.push(1.0);
        }
        colptr.push(rowval.len());
        let a = CscMatrix::new(nc, r + 1, colptr, rowval, nzval);
        let mut b: Vec<f64> = self.b.to_vec();
        b.extend(std::iter::repeat_n(self.bound.unwrap_or(0.0), nb));
        let mut c = vec![0.0; r + 1];
        c[r] = -1.0;
        let p = CscMatrix::zeros((r + 1, r + 1));
        let settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .build()
            .ok()?;
        let cones = [SupportedConeT::NonnegativeConeT(nc)];
        let mut solver = DefaultSolver::new(&p, &c, &a, &b, &cones, settings).ok()?;
        solver.solve();
        let ok = matches!(
            solver.solution.status,
            SolverStatus::Solved | SolverStatus::AlmostSolved
        );
        let s = solver.solution.x[r];
        (ok && s.is_finite()).then_some(s)
    }
}
