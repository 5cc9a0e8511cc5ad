//! Forward kinematics: the pose at which the cables have given lengths.
//!
//! The inverse kinematics `l_i(x) = ‖a_i − p − R(x)·b_i‖` (docs/conventions.md, "Cables
//! and kinematics"; the cable model's [`Cable::at`](crate::Cable::at), through
//! [`Robot::kinematics`]) is closed-form; its inverse is not. [`forward_kinematics`] solves
//! `min_q ½‖l(x(q)) − l*‖²` over the motion pattern's free coordinates `q` (x, y, z for
//! `translational3`; x, y, yaw for `planar3`, z, roll and pitch held at the start pose's;
//! all six for `spatial6`) by damped Gauss–Newton (Levenberg–Marquardt):
//!
//! `(JᵀJ + μ·(diag(JᵀJ) + I))·δ = −Jᵀ·r`,  `r = l(x) − l*`,
//!
//! with the Jacobian `J = ∂l/∂q` by central differences (step 1e-7: of whatever length
//! the cable model gives, so a new cable model needs nothing here; the straight cable's
//! analytic `∂l/∂S` is [`CableGeometry::length_derivative`](crate::CableGeometry::length_derivative)), `μ` divided by 3
//! after a step that lowers `‖r‖` and multiplied by 4 (the step refused) otherwise. It
//! stops when `‖r‖ ≤ tolerance`, when the step or `μ` can no longer change anything, or
//! after `max_iterations`; [`ForwardSolution::converged`] says whether the lengths are met.
//!
//! The method is local. More lengths than coordinates (4 for 3, 8 for 6) can have a local
//! minimum of `‖r‖` other than the pose sought: on one planar robot with attachments
//! near the platform's centre, a start 0.09 rad of yaw from the truth ended at a minimum
//! with `‖r‖` = 0.22 mm, 0.21 rad from it, behind a ridge of 1.2 mm. Such a start is
//! reported as not converged (the returned pose is where `Jᵀr` vanishes). The nearer the
//! start (a controller's last pose), the less room for a ridge between it and the truth.

use crate::{ModelError, MotionPattern, Pose, Robot};
use nalgebra::{DMatrix, DVector};

/// The settings of [`forward_kinematics`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForwardOptions {
    /// The largest `‖l(x) − l*‖₂` accepted as converged, metres. Default 1e-9 m.
    pub tolerance: f64,
    /// The most Gauss–Newton iterations. Default 200.
    pub max_iterations: usize,
}

impl Default for ForwardOptions {
    fn default() -> Self {
        Self {
            tolerance: 1e-9,
            max_iterations: 200,
        }
    }
}

/// What [`forward_kinematics`] found.
#[derive(Debug, Clone, PartialEq)]
pub struct ForwardSolution {
    /// The pose reached (the best one seen).
    pub pose: Pose,
    /// `‖l(pose) − l*‖₂`, metres.
    pub residual: f64,
    /// Whether `residual ≤ tolerance`: the pose has the lengths asked for. When false, the
    /// lengths may be inconsistent (no pose has them) or the start too far away.
    pub converged: bool,
    /// The iterations taken.
    pub iterations: usize,
}

/// The indices into `[x, y, z, roll, pitch, yaw]` that the pattern moves.
fn free_coordinates(motion: MotionPattern) -> &'static [usize] {
    // The pose array and the spatial twist share their index order.
    motion.spatial_components()
}

/// The cable lengths at `pose` minus `target`, or `None` where the pose is degenerate
/// (a zero-length cable).
fn residual(robot: &Robot, pose: &Pose, target: &DVector<f64>) -> Option<DVector<f64>> {
    let k = robot.kinematics(pose).ok()?;
    Some(k.lengths - target)
}

fn with_coordinates(base: &[f64; 6], free: &[usize], q: &DVector<f64>) -> Pose {
    let mut a = *base;
    for (k, &i) in free.iter().enumerate() {
        a[i] = q[k];
    }
    Pose::from_array(a)
}

/// The pose at which `robot`'s cables have `lengths` (metres, one per cable), found by
/// damped Gauss–Newton from `from` (see the module docs).
///
/// # Errors
/// [`ModelError::Length`] when `lengths` does not have one entry per cable,
/// [`ModelError::NonFinite`] / [`ModelError::NonPositive`] for a length that is not a
/// finite positive number no longer than the diagonal of the coordinate limits' cube
/// ([`ModelError::OutOfRange`]), and the errors of [`Robot::kinematics`] at `from`.
///
/// # Example
/// ```
/// use cdpr_model::{Robot, Pose, forward::{forward_kinematics, ForwardOptions}};
/// use nalgebra::Vector3;
/// let robot: Robot = serde_json::from_str(r#"{
///   "name": "four-cable crane", "motion": "translational3",
///   "platform": { "mass": 1.0 },
///   "cables": [
///     { "anchor": [0, 0, 2], "attachment": [0, 0, 0], "t_min": 1, "t_max": 100, "ea": 1e5 },
///     { "anchor": [2, 0, 2], "attachment": [0, 0, 0], "t_min": 1, "t_max": 100, "ea": 1e5 },
///     { "anchor": [2, 2, 2], "attachment": [0, 0, 0], "t_min": 1, "t_max": 100, "ea": 1e5 },
///     { "anchor": [0, 2, 2], "attachment": [0, 0, 0], "t_min": 1, "t_max": 100, "ea": 1e5 }
///   ]
/// }"#).unwrap();
/// let truth = Pose::from_position(Vector3::new(0.7, 1.2, 0.5));
/// let lengths: Vec<f64> = robot.kinematics(&truth).unwrap().lengths.iter().copied().collect();
/// let start = Pose::from_position(Vector3::new(1.0, 1.0, 1.0));
/// let s = forward_kinematics(&robot, &lengths, &start, &ForwardOptions::default()).unwrap();
/// assert!(s.converged && s.residual <= 1e-9);
/// assert!((s.pose.position - truth.position).norm() < 1e-7);
/// // Longer than any two points within the coordinate limits can be apart: named.
/// let e = forward_kinematics(&robot, &[1e200, 1.0, 1.0, 1.0], &start, &ForwardOptions::default());
/// assert!(e.unwrap_err().to_string().starts_with("lengths[0]: must be in [0, 34641"));
/// ```
pub fn forward_kinematics(
    robot: &Robot,
    lengths: &[f64],
    from: &Pose,
    options: &ForwardOptions,
) -> Result<ForwardSolution, ModelError> {
    let m = robot.cable_count();
    if lengths.len() != m {
        return Err(ModelError::Length {
            path: "lengths".into(),
            expected: m,
            found: lengths.len(),
        });
    }
    for (i, &l) in lengths.iter().enumerate() {
        let path = format!("lengths[{i}]");
        if !l.is_finite() {
            return Err(ModelError::NonFinite { path, value: l });
        }
        if l <= 0.0 {
            return Err(ModelError::NonPositive { path, value: l });
        }
        // No two points within the coordinate limits are farther apart than the
        // diagonal of their cube (a longer length would overflow the residual).
        let longest = 2.0 * crate::limits::COORDINATE.max * 3f64.sqrt();
        if l > longest {
            return Err(ModelError::OutOfRange {
                path,
                value: l,
                min: 0.0,
                max: longest,
                unit: "m",
            });
        }
    }
    let target = DVector::from_column_slice(lengths);
    let free = free_coordinates(robot.motion);
    let base = from.to_array();
    let mut q = DVector::from_iterator(free.len(), free.iter().map(|&i| base[i]));
    let mut r = robot.kinematics(from)?.lengths - &target;
    let mut mu = 1e-3;
    let mut iterations = 0;
    const H: f64 = 1e-7;
    while r.norm() > options.tolerance && iterations < options.max_iterations {
        iterations += 1;
        let mut jac = DMatrix::zeros(m, free.len());
        let mut degenerate = false;
        for k in 0..free.len() {
            let mut plus = q.clone();
            let mut minus = q.clone();
            plus[k] += H;
            minus[k] -= H;
            match (
                residual(robot, &with_coordinates(&base, free, &plus), &target),
                residual(robot, &with_coordinates(&base, free, &minus), &target),
            ) {
                (Some(a), Some(b)) => jac.set_column(k, &((a - b) / (2.0 * H))),
                _ => degenerate = true,
            }
        }
        if degenerate {
            break;
        }
        let jtj = jac.tr_mul(&jac);
        let g = jac.tr_mul(&r);
        let mut improved = false;
        while mu < 1e12 {
            let mut a = jtj.clone();
            for k in 0..free.len() {
                a[(k, k)] += mu * (jtj[(k, k)] + 1.0);
            }
            let Some(delta) = a.cholesky().map(|c| c.solve(&(-&g))) else {
                mu *= 4.0;
                continue;
            };
            let candidate = &q + &delta;
            match residual(robot, &with_coordinates(&base, free, &candidate), &target) {
                Some(rn) if rn.norm() < r.norm() => {
                    let tiny = delta.norm() <= 1e-15 * (1.0 + q.norm());
                    q = candidate;
                    r = rn;
                    mu = (mu / 3.0).max(1e-12);
                    improved = !tiny;
                    break;
                }
                _ => mu *= 4.0,
            }
        }
        if !improved {
            break;
        }
    }
    let residual = r.norm();
    Ok(ForwardSolution {
        pose: with_coordinates(&base, free, &q),
        residual,
        converged: residual <= options.tolerance,
        iterations,
    })
}
