//! The closed-form tension distributions: the closed-form method
//! `t = t_m + J⁺·(−w − J·t_m)`, `t_m = (t_min + t_max)/2` (the QP of `crate::qp` with
//! `t_ref = t_m` and without its bounds), and the improved closed-form method of Pott,
//! Bruckmann and Mikelsons (2009), which fixes the worst cable at its bound and repeats
//! with one cable fewer. Both report when they fail, naming the cable.

use crate::error::TensionError;
use crate::nullspace::factor;
use crate::problem::{INSIDE_TOLERANCE, TensionProblem};
use cdpr_model::WrenchMatrix;
use nalgebra::{Const, DVector, Dyn, OMatrix};

impl TensionProblem {
    /// The closed-form tensions `t = t_p + N·Nᵀ·t_m`, `t_m = (t_min + t_max)/2` (equal to
    /// `t_m + J⁺·(−w − J·t_m)`).
    ///
    /// # Errors
    /// [`TensionError::ClosedFormFailed`] naming the cable furthest outside its bounds.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::TensionProblem;
    /// use nalgebra::Matrix3xX;
    /// let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
    ///     1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
    /// ]));
    /// let p = TensionProblem::new(&j, &[0.0, -5.0, -9.81], &[1.0; 4], &[100.0; 4], Pose::from_array([0.0; 6])).unwrap();
    /// let t = p.closed_form().unwrap();
    /// assert!((t[0] - 50.5).abs() < 1e-12 && (t[3] - 9.81).abs() < 1e-12);
    /// ```
    pub fn closed_form(&self) -> Result<DVector<f64>, TensionError> {
        let t_m = self.t_mid();
        let lambda = self.basis().tr_mul(&t_m);
        let t = self.tensions_unchecked(lambda.as_slice());
        check_bounds(&t, &self.t_min, &self.t_max, self.scale(), "closed-form")?;
        Ok(t)
    }

    /// The improved closed-form method (Pott, Bruckmann, Mikelsons 2009): compute the
    /// closed-form tensions (N); while a cable is out of bounds, fix the one furthest from
    /// its `t_m` at the bound it violates, move its pull `J_i·t_i` into the wrench and
    /// repeat with the remaining cables, as long as at least `n` remain.
    ///
    /// # Errors
    /// [`TensionError::ClosedFormFailed`] when the cables run out (the feasible set may
    /// still be non-empty: the QP decides).
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::TensionProblem;
    /// use nalgebra::Matrix3xX;
    /// let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
    ///     1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
    /// ]));
    /// let p = TensionProblem::new(&j, &[0.0, -5.0, -9.81], &[1.0; 4], &[10.0; 4], Pose::from_array([0.0; 6])).unwrap();
    /// // Where the plain closed form succeeds, the improved one returns the same tensions.
    /// let t = p.improved_closed_form().unwrap();
    /// assert!((t[3] - 9.81).abs() < 1e-12 && (t[0] - 5.5).abs() < 1e-12);
    /// assert_eq!(t, p.closed_form().unwrap());
    /// ```
    pub fn improved_closed_form(&self) -> Result<DVector<f64>, TensionError> {
        if let Ok(t) = self.closed_form() {
            return Ok(t);
        }
        let w = self.wrench.as_slice();
        match &self.wrench_matrix {
            WrenchMatrix::Three(j) => icf::<3>(j, w, self),
            WrenchMatrix::Six(j) => icf::<6>(j, w, self),
        }
    }
}

fn check_bounds(
    t: &DVector<f64>,
    t_min: &DVector<f64>,
    t_max: &DVector<f64>,
    scale: f64,
    method: &'static str,
) -> Result<(), TensionError> {
    let tol = INSIDE_TOLERANCE * scale;
    let worst = (0..t.len())
        .map(|i| (i, (t_min[i] - t[i]).max(t[i] - t_max[i])))
        .max_by(|a, b| a.1.total_cmp(&b.1));
    match worst {
        Some((i, v)) if v > tol => Err(TensionError::ClosedFormFailed {
            method,
            cable: i,
            value: t[i],
            t_min: t_min[i],
            t_max: t_max[i],
        }),
        _ => Ok(()),
    }
}

fn icf<const N: usize>(
    j: &OMatrix<f64, Const<N>, Dyn>,
    w: &[f64],
    ns: &TensionProblem,
) -> Result<DVector<f64>, TensionError> {
    let m = j.ncols();
    let scale = ns.scale();
    let tol = INSIDE_TOLERANCE * scale;
    let t_mid: Vec<f64> = (0..m).map(|i| 0.5 * (ns.t_min[i] + ns.t_max[i])).collect();
    let mut t = DVector::from_column_slice(&t_mid);
    let mut free: Vec<usize> = (0..m).collect();
    let mut wr = [0.0; N];
    wr.copy_from_slice(w);
    loop {
        let k = free.len();
        // Closed form over the free cables with the reduced wrench.
        let mut a = vec![0.0; k * N];
        for (ci, &c) in free.iter().enumerate() {
            for row in 0..N {
                a[row * k + ci] = j[(row, c)];
            }
        }
        let mut t_p = vec![0.0; k];
        let mut basis = vec![0.0; k * (k - N)];
        factor::<N>(&mut a, k, &wr, &ns.pose, &mut t_p, &mut basis)?;
        for (ci, &c) in free.iter().enumerate() {
            let mut v = t_p[ci];
            for col in 0..k - N {
                let nb = &basis[col * k..(col + 1) * k];
                let proj: f64 = nb.iter().zip(&free).map(|(x, &f)| x * t_mid[f]).sum();
                v += nb[ci] * proj;
            }
            t[c] = v;
        }
        // The free cable furthest outside its bounds.
        let worst = free
            .iter()
            .enumerate()
            .map(|(ci, &c)| (ci, c, (ns.t_min[c] - t[c]).max(t[c] - ns.t_max[c])))
            .max_by(|a, b| a.2.total_cmp(&b.2));
        let Some((ci, c, viol)) = worst else {
            return Ok(t);
        };
        if viol <= tol {
            return Ok(t);
        }
        if k == N {
            return Err(TensionError::ClosedFormFailed {
                method: "improved closed-form",
                cable: c,
                value: t[c],
                t_min: ns.t_min[c],
                t_max: ns.t_max[c],
            });
        }
        let fixed = if t[c] < ns.t_min[c] {
            ns.t_min[c]
        } else {
            ns.t_max[c]
        };
        t[c] = fixed;
        for (row, wv) in wr.iter_mut().enumerate() {
            *wv += j[(row, c)] * fixed;
        }
        free.remove(ci);
    }
}
