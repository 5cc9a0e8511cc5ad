//! The feasibility query: do tensions within the bounds balance the wrench? The inner
//! loop of workspace maps and of the reconfiguration search, so it builds no polygon.
//!
//! - [`TensionProblem::is_feasible`] works on a problem already built: the closed-form
//!   point `λ_m = Nᵀ·t_m`, `t_m = (t_min + t_max)/2`, is tried first (at a well-inside
//!   pose it already satisfies every bound); otherwise the dual active-set method of
//!   [`crate::qp`] runs from there and stops at a feasible point or at a proof that there
//!   is none. Any redundancy.
//! - [`is_wrench_feasible`] starts from the robot and skips the orthonormal basis: a
//!   Gauss–Jordan reduction of `[J | −w]` is a fraction of the QR's cost
//!   ([`elimination`]).

use crate::error::TensionError;
use crate::problem::{INSIDE_TOLERANCE, TensionProblem};
use crate::qp::{Inequalities, project};
use crate::scratch::Scratch;
use cdpr_model::{Load, Pose, Robot, WrenchMatrix};
use elimination::{Largest, eliminate};
use nalgebra::{Const, Dyn, OMatrix};

mod elimination;

pub(crate) use elimination::pivot;

impl TensionProblem {
    /// Whether some `t` with `t_min ≤ t ≤ t_max` (within `1e-12·scale`, N) has
    /// `J·t + w = 0`.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::TensionProblem;
    /// use nalgebra::Matrix3xX;
    /// // Cables along +x, −x, +y, +z holding w = (0, −5, −9.81) N.
    /// let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
    ///     1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
    /// ]));
    /// let pose = Pose::from_array([0.0; 6]);
    /// let w = [0.0, -5.0, -9.81];
    /// assert!(TensionProblem::new(&j, &w, &[1.0; 4], &[100.0; 4], pose).unwrap().is_feasible());
    /// // Cable 4 must carry 9.81 N: t_max = 9 N is too little.
    /// assert!(!TensionProblem::new(&j, &w, &[1.0; 4], &[9.0; 4], pose).unwrap().is_feasible());
    /// ```
    pub fn is_feasible(&self) -> bool {
        let r = self.redundancy();
        let m = self.cable_count();
        let tol = INSIDE_TOLERANCE * self.scale();
        let mut scratch = Scratch::<f64, 8>::new(0.0);
        let lambda = scratch.slice(r);
        for (k, l) in lambda.iter_mut().enumerate() {
            let col = self.basis().column(k);
            *l = (0..m)
                .map(|i| col[i] * 0.5 * (self.t_min[i] + self.t_max[i]))
                .sum();
        }
        let inside = (0..m).all(|i| {
            let v: f64 = (0..r).map(|k| self.basis()[(i, k)] * lambda[k]).sum();
            let (lo, hi) = self.row_bounds(i);
            v >= lo - tol && v <= hi + tol
        });
        if inside {
            return true;
        }
        let ineq = Inequalities::from_problem(self);
        // A stalled dual method (never seen) counts as "no tensions found".
        !ineq.violated_constant && matches!(project(&ineq, lambda), Ok(Some(_)))
    }
}

/// Whether `robot` at `pose` can balance the wrench `w` (`n` entries, N and N·m, gravity
/// included if wanted: see [`Robot::external_wrench`]) with tensions within its cables'
/// bounds.
///
/// The fast path needs no orthonormal basis: a Gauss–Jordan reduction of `[J | −w]`
/// picks `n` basic cables `B` (a pivot must exceed `1e-4·max|J|`, else the next cable is
/// tried) and leaves `t_B = c − F·t_F` in terms of the `r` free tensions `t_F`, so the
/// feasible set is the box `t_min,F ≤ t_F ≤ t_max,F` cut by the `2n` bounds of `t_B`. The
/// closed-form point (nearest to the bounds' middle) is tried first, then the dual
/// active-set method decides. When no
/// well-conditioned basis is found it falls back to [`TensionProblem::is_feasible`].
///
/// # Errors
/// As [`TensionProblem::new`] (a rank-deficient wrench matrix is an error, not `false`).
///
/// # Example
/// ```
/// use cdpr_model::{Cable, Load, MotionPattern, Platform, Pose, Robot};
/// use cdpr_tension::is_wrench_feasible;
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
/// let w = robot.external_wrench(&pose, &Load::default());
/// assert!(is_wrench_feasible(&robot, &pose, w.as_slice()).unwrap());
/// // Cables can only pull: an upward push of 20 N cannot be balanced.
/// assert!(!is_wrench_feasible(&robot, &pose, &[0.0, 0.0, 20.0]).unwrap());
/// ```
pub fn is_wrench_feasible(robot: &Robot, pose: &Pose, w: &[f64]) -> Result<bool, TensionError> {
    let j = robot.wrench_matrix(pose)?;
    let m = j.cable_count();
    if w.len() == j.dof() && m >= j.dof() && w.iter().all(|x| x.is_finite()) {
        let bounds = |i: usize| (robot.cables[i].t_min, robot.cables[i].t_max);
        let fast = match &j {
            WrenchMatrix::Three(j) => by_elimination::<3>(j, w, bounds),
            WrenchMatrix::Six(j) => by_elimination::<6>(j, w, bounds),
        };
        if let Some(answer) = fast {
            return Ok(answer);
        }
    }
    Ok(TensionProblem::with_robot_bounds(robot, &j, w, pose)?.is_feasible())
}

/// [`is_wrench_feasible`] for `robot`'s own wrench `w` at `pose` (gravity and `load`,
/// [`Robot::external_wrench`]), without building `J` or `w` on the heap: the columns are
/// written straight into the elimination's stack buffer and `R(pose)` is evaluated once
/// for both ([`Robot::for_each_wrench_column_with_external_wrench`]). Up to redundancy 8
/// (14 cables at 6-DOF, 11 at 3-DOF) and at a pose where the closed-form point is inside,
/// it allocates nothing; otherwise the same answer as [`is_wrench_feasible`] through its
/// slower paths.
///
/// # Errors
/// As [`is_wrench_feasible`].
///
/// # Example
/// ```
/// use cdpr_model::Scene;
/// use cdpr_tension::{is_feasible_at_pose, is_wrench_feasible};
/// let scene = Scene::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
/// let (robot, load) = (&scene.robot, &scene.load);
/// let pose = scene.default_pose().unwrap();
/// let w = robot.external_wrench(&pose, load);
/// assert!(is_feasible_at_pose(robot, &pose, load).unwrap());
/// assert_eq!(is_feasible_at_pose(robot, &pose, load).unwrap(),
///            is_wrench_feasible(robot, &pose, w.as_slice()).unwrap());
/// ```
pub fn is_feasible_at_pose(robot: &Robot, pose: &Pose, load: &Load) -> Result<bool, TensionError> {
    let rows = robot.motion.spatial_components();
    let bounds = |i: usize| (robot.cables[i].t_min, robot.cables[i].t_max);
    // The columns' stack buffer no larger than needed up to 8 cables (it is zero-filled
    // on every call).
    let (fast, w) = match (rows.len() == 6, robot.cables.len() <= 8) {
        (true, true) => by_columns::<6, 9>(robot, pose, load, bounds)?,
        (true, false) => by_columns::<6, 17>(robot, pose, load, bounds)?,
        (false, true) => by_columns::<3, 9>(robot, pose, load, bounds)?,
        (false, false) => by_columns::<3, 17>(robot, pose, load, bounds)?,
    };
    let w = &w[..rows.len()];
    match fast {
        Some(answer) => Ok(answer),
        None => is_wrench_feasible(robot, pose, w),
    }
}

/// [`eliminate`] on `[J | −w]` written column by column from `robot` at `pose` (`R(pose)`
/// evaluated once for `J` and `w`); also returns `w` in the pattern's rows (the first
/// `N` entries), for the slower paths when the elimination cannot decide. The columns
/// are on the stack up to `C − 1` cables.
fn by_columns<const N: usize, const C: usize>(
    robot: &Robot,
    pose: &Pose,
    load: &Load,
    bounds: impl Fn(usize) -> (f64, f64),
) -> Result<(Option<bool>, [f64; 6]), TensionError> {
    let m = robot.cables.len();
    let mut cols_scratch = Scratch::<[f64; N], C>::new([0.0; N]);
    let cols = cols_scratch.slice(m + 1);
    // |J|'s largest entry taken as the columns are written (while they are at hand).
    let mut largest = Largest::<N>::new();
    let full = robot.for_each_wrench_column_with_external_wrench(pose, load, |i, col| {
        cols[i].copy_from_slice(col);
        largest.add(&cols[i]);
    })?;
    let mut w = [0.0; 6];
    for (wk, &k) in w.iter_mut().zip(robot.motion.spatial_components()) {
        *wk = full[k];
    }
    let fast = if m < N || w[..N].iter().any(|x| !x.is_finite()) {
        None
    } else {
        eliminate::<N>(cols, largest.finite(), &w[..N], bounds)
    };
    Ok((fast, w))
}

/// See [`is_wrench_feasible`]; `None` when no well-conditioned basis exists.
fn by_elimination<const N: usize>(
    j: &OMatrix<f64, Const<N>, Dyn>,
    w: &[f64],
    bounds: impl Fn(usize) -> (f64, f64),
) -> Option<bool> {
    let m = j.ncols();
    // Column-major [J | −w]: one `[f64; N]` per cable (and one for −w), on the stack when
    // small; row operations then run down whole columns.
    let mut cols_scratch = Scratch::<[f64; N], 17>::new([0.0; N]);
    let cols = cols_scratch.slice(m + 1);
    let mut largest = Largest::<N>::new();
    for (col, src) in cols.iter_mut().zip(j.as_slice().chunks_exact(N)) {
        col.copy_from_slice(src);
        largest.add(col);
    }
    eliminate::<N>(cols, largest.finite(), w, bounds)
}
