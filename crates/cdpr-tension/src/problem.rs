//! The tension distribution problem: find cable tensions `t` (N) with
//!
//! ```text
//! J·t + w = 0,    t_min ≤ t ≤ t_max
//! ```
//!
//! for a wrench matrix `J` (`n × m`) and an external wrench `w` (N, N·m). A
//! [`TensionProblem`] owns `J`, `w`, the bounds and the [`NullSpace`] `t = t_p + N·λ` of
//! every tension vector that balances `w` (\[P2\] eq. 26); the bounds become
//! `t_min − t_p ≤ N·λ ≤ t_max − t_p` (\[P2\] eq. 29). The solvers are its methods, one
//! module each: [`TensionProblem::feasible_interval`] (`r = 1`),
//! [`TensionProblem::half_planes`] and [`TensionProblem::polygon`] (`r = 2`),
//! [`TensionProblem::qp`], [`TensionProblem::closed_form`] and
//! [`TensionProblem::improved_closed_form`], [`TensionProblem::min_sum`],
//! [`TensionProblem::is_feasible`] and [`TensionProblem::distribute`].

use crate::error::TensionError;
use crate::nullspace::NullSpace;
use crate::num::fmax;
use cdpr_model::{Load, Pose, Robot, WrenchMatrix};
use nalgebra::{DMatrix, DVector, Matrix3xX, Matrix6xX};
use serde::Serialize;

/// Relative tolerance (times [`TensionProblem::scale`]) within which a tension counts as
/// within its bounds, and a point of λ-space as inside a half-plane.
pub const INSIDE_TOLERANCE: f64 = 1e-12;

/// Which bound of a cable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Bound {
    /// `t_i = t_min,i`.
    Min,
    /// `t_i = t_max,i`.
    Max,
}

/// The tensions that balance a wrench within the cables' bounds: `J`, `w`, `t_min`,
/// `t_max` and the null space `t = t_p + N·λ` (see the module docs).
///
/// # Example
/// ```
/// use cdpr_model::{Pose, WrenchMatrix};
/// use cdpr_tension::TensionProblem;
/// use nalgebra::Matrix3xX;
/// // A point mass held by four cables: along +x, −x, +y and +z.
/// let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
///     1.0, 0.0, 0.0, //
///     -1.0, 0.0, 0.0, //
///     0.0, 1.0, 0.0, //
///     0.0, 0.0, 1.0,
/// ]));
/// let w = [0.0, -5.0, -9.81];
/// let p = TensionProblem::new(&j, &w, &[1.0; 4], &[100.0; 4], Pose::from_array([0.0; 6])).unwrap();
/// assert_eq!(p.redundancy(), 1);
/// // Cables 1 and 2 oppose each other: the null space is (1, 1, 0, 0)/√2.
/// let n = p.null_space().basis().column(0);
/// assert!((n[0].abs() - 0.5f64.sqrt()).abs() < 1e-15 && n[2].abs() < 1e-15);
/// assert!((p.null_space().t_particular()[2] - 5.0).abs() < 1e-12);
/// assert!((p.null_space().t_particular()[3] - 9.81).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct TensionProblem {
    pub(crate) wrench_matrix: WrenchMatrix,
    pub(crate) wrench: DVector<f64>,
    pub(crate) t_min: DVector<f64>,
    pub(crate) t_max: DVector<f64>,
    pub(crate) pose: Pose,
    pub(crate) null_space: NullSpace,
}

impl TensionProblem {
    /// Checks the input and factorises `Jᵀ` once for `t_p` and `N`.
    ///
    /// # Arguments
    /// - `j`: the wrench matrix (`n × m`);
    /// - `w`: the external wrench (`n` entries, N and N·m), equilibrium `J·t + w = 0`;
    /// - `t_min`, `t_max`: tension bounds, N (`m` entries each);
    /// - `pose`: named in errors.
    ///
    /// # Errors
    /// [`TensionError::Dimension`], [`TensionError::NonFinite`], [`TensionError::Bounds`]
    /// for bad input, [`TensionError::TooFewCables`] when `m < n`,
    /// [`TensionError::RankDeficient`] when `J` has rank `< n`.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::{TensionError, TensionProblem};
    /// let j = WrenchMatrix::Three(nalgebra::Matrix3xX::identity(3));
    /// let e = TensionProblem::new(&j, &[0.0; 3], &[0.0; 3], &[1.0, -1.0, 1.0], Pose::from_array([0.0; 6]));
    /// assert!(matches!(e, Err(TensionError::Bounds { cable: 1, .. })));
    /// ```
    pub fn new(
        j: &WrenchMatrix,
        w: &[f64],
        t_min: &[f64],
        t_max: &[f64],
        pose: Pose,
    ) -> Result<Self, TensionError> {
        Self::from_matrix(j.clone(), w, t_min, t_max, pose)
    }

    /// [`TensionProblem::new`] taking ownership of `J` (saves a copy).
    ///
    /// # Errors
    /// As [`TensionProblem::new`].
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::TensionProblem;
    /// let j = WrenchMatrix::Three(nalgebra::Matrix3xX::identity(3));
    /// let p = TensionProblem::from_matrix(j, &[-1.0, -2.0, -3.0], &[0.0; 3], &[5.0; 3], Pose::from_array([0.0; 6])).unwrap();
    /// assert_eq!(p.null_space().t_particular().as_slice(), &[1.0, 2.0, 3.0]);
    /// ```
    pub fn from_matrix(
        j: WrenchMatrix,
        w: &[f64],
        t_min: &[f64],
        t_max: &[f64],
        pose: Pose,
    ) -> Result<Self, TensionError> {
        Self::from_parts(
            j,
            DVector::from_column_slice(w),
            DVector::from_column_slice(t_min),
            DVector::from_column_slice(t_max),
            pose,
        )
    }

    fn from_parts(
        j: WrenchMatrix,
        w: DVector<f64>,
        t_min: DVector<f64>,
        t_max: DVector<f64>,
        pose: Pose,
    ) -> Result<Self, TensionError> {
        let m = j.cable_count();
        check_len("w", w.as_slice(), j.dof())?;
        check_len("t_min", t_min.as_slice(), m)?;
        check_len("t_max", t_max.as_slice(), m)?;
        for (c, (&lo, &hi)) in t_min.iter().zip(t_max.iter()).enumerate() {
            if lo > hi {
                return Err(TensionError::Bounds {
                    cable: c,
                    t_min: lo,
                    t_max: hi,
                });
            }
        }
        let null_space = NullSpace::factor(&j, w.as_slice(), &pose)?;
        Ok(Self {
            wrench_matrix: j,
            wrench: w,
            t_min,
            t_max,
            pose,
            null_space,
        })
    }

    /// The problem of `robot` at `pose` under gravity and `load`:
    /// `J = robot.wrench_matrix(pose)`, `w = robot.external_wrench(pose, load)` and the
    /// cables' bounds.
    ///
    /// # Errors
    /// [`TensionError::Model`] when the robot cannot be evaluated at the pose, otherwise
    /// as [`TensionProblem::new`].
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Cable, Load, MotionPattern, Platform, Pose, Robot};
    /// use cdpr_tension::TensionProblem;
    /// use nalgebra::Vector3;
    /// // A 1 kg point hanging from four cables at the top corners of a 2 × 2 × 2 m frame.
    /// let cable = |x: f64, y: f64| {
    ///     Cable::new(Vector3::new(x, y, 2.0), Vector3::zeros(), 1.0, 100.0).with_ea(1e5)
    /// };
    /// let robot = Robot::new(
    ///     "hanging point",
    ///     MotionPattern::Translational3,
    ///     Platform::new(1.0, Vector3::zeros()),
    ///     vec![cable(1.0, 1.0), cable(-1.0, 1.0), cable(-1.0, -1.0), cable(1.0, -1.0)],
    /// );
    /// let pose = Pose::from_position(Vector3::new(0.0, 0.0, 1.0));
    /// let p = TensionProblem::at_pose(&robot, &pose, &Load::default()).unwrap();
    /// assert_eq!((p.cable_count(), p.redundancy()), (4, 1));
    /// // By symmetry t_p shares the weight equally: 4·t·(1/√3) = 9.81 N.
    /// let t_p = p.null_space().t_particular();
    /// assert!(t_p.iter().all(|t| (t - 9.81 * 3f64.sqrt() / 4.0).abs() < 1e-12));
    /// ```
    pub fn at_pose(robot: &Robot, pose: &Pose, load: &Load) -> Result<Self, TensionError> {
        // J and w from one evaluation of R(pose): the values of `robot.wrench_matrix` and
        // `robot.external_wrench`.
        let m = robot.cables.len();
        let mut j = match robot.motion.dof() {
            6 => WrenchMatrix::Six(Matrix6xX::zeros(m)),
            _ => WrenchMatrix::Three(Matrix3xX::zeros(m)),
        };
        let n = j.dof();
        let data = match &mut j {
            WrenchMatrix::Three(j) => j.as_mut_slice(),
            WrenchMatrix::Six(j) => j.as_mut_slice(),
        };
        let full = robot.for_each_wrench_column_with_external_wrench(pose, load, |i, col| {
            data[i * n..(i + 1) * n].copy_from_slice(col)
        })?;
        let rows = robot.motion.spatial_components();
        let w = DVector::from_iterator(rows.len(), rows.iter().map(|&k| full[k]));
        Self::from_parts(j, w, robot.t_min(), robot.t_max(), *pose)
    }

    /// [`TensionProblem::new`] with the bounds of `robot`'s cables.
    ///
    /// # Errors
    /// As [`TensionProblem::new`].
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Cable, MotionPattern, Platform, Pose, Robot};
    /// use cdpr_tension::TensionProblem;
    /// use nalgebra::Vector3;
    /// let cable = |x: f64, y: f64| {
    ///     Cable::new(Vector3::new(x, y, 2.0), Vector3::zeros(), 1.0, 100.0).with_ea(1e5)
    /// };
    /// let robot = Robot::new(
    ///     "hanging point",
    ///     MotionPattern::Translational3,
    ///     Platform::new(1.0, Vector3::zeros()),
    ///     vec![cable(1.0, 1.0), cable(-1.0, 1.0), cable(-1.0, -1.0), cable(1.0, -1.0)],
    /// );
    /// let pose = Pose::from_position(Vector3::new(0.0, 0.0, 1.0));
    /// let j = robot.wrench_matrix(&pose).unwrap();
    /// let p = TensionProblem::with_robot_bounds(&robot, &j, &[0.0, 0.0, -20.0], &pose).unwrap();
    /// assert_eq!((p.t_min()[0], p.t_max()[3]), (1.0, 100.0));
    /// ```
    pub fn with_robot_bounds(
        robot: &Robot,
        j: &WrenchMatrix,
        w: &[f64],
        pose: &Pose,
    ) -> Result<Self, TensionError> {
        Self::from_parts(
            j.clone(),
            DVector::from_column_slice(w),
            robot.t_min(),
            robot.t_max(),
            *pose,
        )
    }

    /// The wrench matrix `J` (`n × m`).
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::TensionProblem;
    /// let j = WrenchMatrix::Three(nalgebra::Matrix3xX::identity(3));
    /// let p = TensionProblem::new(&j, &[-1.0, -2.0, -3.0], &[0.0; 3], &[5.0; 3], Pose::from_array([0.0; 6])).unwrap();
    /// assert_eq!(p.wrench_matrix(), &j);
    /// // Equilibrium J·t_p + w = 0.
    /// let t = p.null_space().t_particular();
    /// assert_eq!(p.wrench_matrix().apply(t).unwrap() + p.wrench(), nalgebra::DVector::zeros(3));
    /// ```
    pub fn wrench_matrix(&self) -> &WrenchMatrix {
        &self.wrench_matrix
    }

    /// The wrench `w` that the tensions balance (`J·t + w = 0`), N and N·m; see
    /// [`TensionProblem::wrench_matrix`] for an example.
    pub fn wrench(&self) -> &DVector<f64> {
        &self.wrench
    }

    /// Lower bounds `t_min`, N (`m` entries).
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::TensionProblem;
    /// let j = WrenchMatrix::Three(nalgebra::Matrix3xX::identity(3));
    /// let p = TensionProblem::new(&j, &[-1.0; 3], &[0.5, 0.0, 0.0], &[5.0; 3], Pose::from_array([0.0; 6])).unwrap();
    /// assert_eq!((p.t_min()[0], p.t_max()[2]), (0.5, 5.0));
    /// ```
    pub fn t_min(&self) -> &DVector<f64> {
        &self.t_min
    }

    /// Upper bounds `t_max`, N (`m` entries); see [`TensionProblem::t_min`] for an example.
    pub fn t_max(&self) -> &DVector<f64> {
        &self.t_max
    }

    /// The pose the problem belongs to (named in errors).
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::TensionProblem;
    /// let j = WrenchMatrix::Three(nalgebra::Matrix3xX::identity(3));
    /// let pose = Pose::from_array([0.1, 0.2, 0.3, 0.0, 0.0, 0.0]);
    /// let p = TensionProblem::new(&j, &[-1.0; 3], &[0.0; 3], &[5.0; 3], pose).unwrap();
    /// assert_eq!(p.pose(), pose);
    /// ```
    pub fn pose(&self) -> Pose {
        self.pose
    }

    /// The null space `t = t_p + N·λ` of the tensions that balance `w`.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::TensionProblem;
    /// let j = WrenchMatrix::Three(nalgebra::Matrix3xX::identity(3));
    /// let p = TensionProblem::new(&j, &[-1.0; 3], &[0.0; 3], &[5.0; 3], Pose::from_array([0.0; 6])).unwrap();
    /// assert_eq!(p.null_space().basis().ncols(), 0);
    /// ```
    pub fn null_space(&self) -> &NullSpace {
        &self.null_space
    }

    /// Number of cables `m`.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::TensionProblem;
    /// use nalgebra::Matrix3xX;
    /// // Cables along +x, −x, +y, +z holding w = (0, −5, −9.81) N; 1 ≤ t ≤ 100 N.
    /// let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
    ///     1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
    /// ]));
    /// let p = TensionProblem::new(&j, &[0.0, -5.0, -9.81], &[1.0; 4], &[100.0; 4], Pose::from_array([0.0; 6])).unwrap();
    /// assert_eq!((p.cable_count(), p.redundancy()), (4, 1));
    /// ```
    pub fn cable_count(&self) -> usize {
        self.null_space.cable_count()
    }

    /// Degree of redundancy `r = m − n` (columns of `N`); see
    /// [`TensionProblem::cable_count`] for an example.
    pub fn redundancy(&self) -> usize {
        self.null_space.redundancy()
    }

    /// The tensions `t = t_p + N·λ`, N (`λ` in N).
    ///
    /// # Errors
    /// [`TensionError::Dimension`] when `λ` does not have `r` entries.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::TensionProblem;
    /// use nalgebra::Matrix3xX;
    /// // Cables along +x, −x, +y, +z holding w = (0, −5, −9.81) N; 1 ≤ t ≤ 100 N.
    /// let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
    ///     1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
    /// ]));
    /// let p = TensionProblem::new(&j, &[0.0, -5.0, -9.81], &[1.0; 4], &[100.0; 4], Pose::from_array([0.0; 6])).unwrap();
    /// // λ moves the opposed pair together: t₁ = t₂ = |λ|/√2.
    /// let t = p.tensions(&[10.0 * 2f64.sqrt()]).unwrap();
    /// assert!((t[0].abs() - 10.0).abs() < 1e-12 && (t[0] - t[1]).abs() < 1e-12);
    /// assert!((t[3] - 9.81).abs() < 1e-12);
    /// ```
    pub fn tensions(&self, lambda: &[f64]) -> Result<DVector<f64>, TensionError> {
        self.null_space.tensions(lambda)
    }

    pub(crate) fn tensions_unchecked(&self, lambda: &[f64]) -> DVector<f64> {
        self.null_space.tensions_unchecked(lambda)
    }

    /// `N` (`m × r`), for the solvers.
    pub(crate) fn basis(&self) -> &DMatrix<f64> {
        &self.null_space.basis
    }

    /// `t_m = (t_min + t_max)/2`, N: the middle of the bounds.
    pub(crate) fn t_mid(&self) -> DVector<f64> {
        (&self.t_min + &self.t_max) * 0.5
    }

    /// Row `i` of the bound system: `lo_i ≤ N_i·λ ≤ hi_i` with `lo_i = t_min,i − t_p,i`,
    /// `hi_i = t_max,i − t_p,i`.
    pub(crate) fn row_bounds(&self, i: usize) -> (f64, f64) {
        let tp = self.null_space.t_particular[i];
        (self.t_min[i] - tp, self.t_max[i] - tp)
    }

    /// The scale of the problem in newtons, `max(1, max_i |lo_i|, |hi_i|)`: tolerances in
    /// λ-space are relative to it.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::TensionProblem;
    /// use nalgebra::Matrix3xX;
    /// // Cables along +x, −x, +y, +z holding w = (0, −5, −9.81) N; 1 ≤ t ≤ 100 N.
    /// let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
    ///     1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
    /// ]));
    /// let p = TensionProblem::new(&j, &[0.0, -5.0, -9.81], &[1.0; 4], &[100.0; 4], Pose::from_array([0.0; 6])).unwrap();
    /// // Cable 4 carries t_p = 9.81 N, so its lower bound is 1 − 9.81 and its upper
    /// // 100 − 9.81; the opposed pair has t_p = 0 and |hi| = 100.
    /// assert!((p.scale() - 100.0).abs() < 1e-12);
    /// ```
    pub fn scale(&self) -> f64 {
        scale_of(self.cable_count(), |i| self.row_bounds(i))
    }

    /// The same problem with each column of `N` negated where its entries sum below
    /// zero: then raising `λ_k` raises the cables' tensions on the whole, the convention
    /// under which \[P2\] reads its Fig. 13. `NᵀN = I`, `J·N = 0` and `Nᵀ·t_p = 0` still
    /// hold.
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
    /// let n = p.with_rising_basis().null_space().basis().clone();
    /// assert!(n.column(0).sum() > 0.0);
    /// ```
    pub fn with_rising_basis(mut self) -> Self {
        self.null_space.orient_rising();
        self
    }
}

/// `max(1, max_i |lo_i|, |hi_i|)` over the `m` rows `row(i) = (lo_i, hi_i)`
/// ([`TensionProblem::scale`]).
#[inline(always)]
pub(crate) fn scale_of(m: usize, row: impl Fn(usize) -> (f64, f64)) -> f64 {
    // A plain loop: the `fold` it replaces stayed a call of its own.
    let mut s = 1.0f64;
    for i in 0..m {
        let (lo, hi) = row(i);
        s = fmax(fmax(s, lo.abs()), hi.abs());
    }
    s
}

/// `v` has `expected` entries, all finite; else the error names `what`.
pub(crate) fn check_len(
    what: &'static str,
    v: &[f64],
    expected: usize,
) -> Result<(), TensionError> {
    if v.len() != expected {
        return Err(TensionError::Dimension {
            what,
            expected,
            found: v.len(),
        });
    }
    if let Some((index, &value)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
        return Err(TensionError::NonFinite { what, index, value });
    }
    Ok(())
}

#[cfg(test)]
mod test {
    use super::*;
    use nalgebra::Matrix3xX;

    #[test]
    fn nan_in_wrench_is_an_error_not_a_nan() {
        let j = WrenchMatrix::Three(Matrix3xX::identity(3));
        let e = TensionProblem::new(
            &j,
            &[f64::NAN, 0.0, 0.0],
            &[0.0; 3],
            &[1.0; 3],
            Pose::from_array([0.0; 6]),
        );
        assert!(matches!(
            e,
            Err(TensionError::NonFinite {
                what: "w",
                index: 0,
                ..
            })
        ));
    }

    #[test]
    fn wrong_lengths_name_the_argument() {
        let j = WrenchMatrix::Three(Matrix3xX::identity(3));
        let pose = Pose::from_array([0.0; 6]);
        let e = TensionProblem::new(&j, &[0.0; 3], &[0.0; 2], &[1.0; 3], pose);
        assert!(matches!(
            e,
            Err(TensionError::Dimension {
                what: "t_min",
                expected: 3,
                found: 2
            })
        ));
        let e = TensionProblem::new(&j, &[0.0; 3], &[0.0; 3], &[1.0; 3], pose)
            .unwrap()
            .tensions(&[1.0]);
        assert!(matches!(
            e,
            Err(TensionError::Dimension {
                what: "lambda",
                expected: 0,
                found: 1
            })
        ));
    }

    #[test]
    fn rising_basis_negates_only_columns_that_sum_below_zero() {
        let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
            1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
        ]));
        let p = TensionProblem::new(
            &j,
            &[0.0, -5.0, -9.81],
            &[1.0; 4],
            &[100.0; 4],
            Pose::from_array([0.0; 6]),
        )
        .unwrap();
        let before = p.null_space().basis().clone();
        let after = p.clone().with_rising_basis();
        let n = after.null_space().basis();
        let expected = if before.column(0).sum() < 0.0 {
            -&before
        } else {
            before
        };
        assert_eq!(n, &expected);
        assert_eq!(
            after.null_space().t_particular(),
            p.null_space().t_particular()
        );
    }
}
