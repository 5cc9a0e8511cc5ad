//! The wrench (structure) matrix `J`.
//!
//! Equilibrium of the platform is `J·t + w = 0` (\[P2\] eq. 4), where `t` are the cable
//! tensions and `w` the external wrench acting on the platform, gravity included
//! ([`crate::external`]). Called as [`Robot::wrench_matrix`] (in `robot.rs`, with the
//! robot's other methods).

use crate::error::ModelError;
use crate::external::Load;
use crate::kinematics::Kinematics;
use crate::motion::MotionPattern;
use crate::pose::Pose;
use crate::robot::Robot;
use nalgebra::{DMatrix, DVector, Matrix3, Matrix3xX, Matrix6xX, Vector3};

/// The wrench matrix `J` (`n × m`): column `i` is the unit wrench that cable `i` applies
/// to the platform per newton of tension.
///
/// Rows are fixed by the motion pattern, columns (cables) are dynamic, so the fast
/// fixed-row nalgebra types are kept: [`WrenchMatrix::Three`] for the 3-DOF patterns,
/// [`WrenchMatrix::Six`] for spatial robots.
///
/// | pattern | column `i` |
/// |---|---|
/// | spatial6 | `[u_i ; r_i × u_i]` |
/// | translational3 | `u_i` |
/// | planar3 | `[u_x ; u_y ; (r_i × u_i)_z]` |
///
/// # Example
/// ```
/// use cdpr_model::{Pose, Scene};
/// let scene = Scene::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
/// let j = scene.robot.wrench_matrix(&Pose::from_array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0])).unwrap();
/// assert_eq!((j.dof(), j.cable_count()), (6, 8));
/// // Each force part is a unit vector.
/// let jd = j.to_dmatrix();
/// assert!((jd.fixed_view::<3, 1>(0, 0).norm() - 1.0).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum WrenchMatrix {
    /// `3 × m`: translational3 or planar3.
    Three(Matrix3xX<f64>),
    /// `6 × m`: spatial6.
    Six(Matrix6xX<f64>),
}

impl WrenchMatrix {
    /// Number of rows `n`.
    pub fn dof(&self) -> usize {
        match self {
            Self::Three(_) => 3,
            Self::Six(_) => 6,
        }
    }

    /// Number of columns `m`.
    pub fn cable_count(&self) -> usize {
        match self {
            Self::Three(j) => j.ncols(),
            Self::Six(j) => j.ncols(),
        }
    }

    /// A dynamically sized copy.
    pub fn to_dmatrix(&self) -> DMatrix<f64> {
        match self {
            Self::Three(j) => DMatrix::from_column_slice(3, j.ncols(), j.as_slice()),
            Self::Six(j) => DMatrix::from_column_slice(6, j.ncols(), j.as_slice()),
        }
    }

    /// The wrench `J·t` (`n` entries) that tensions `t` (N) apply to the platform.
    ///
    /// # Errors
    /// [`ModelError::Length`] when `t` does not have one entry per cable.
    pub fn apply(&self, tensions: &DVector<f64>) -> Result<DVector<f64>, ModelError> {
        if tensions.len() != self.cable_count() {
            return Err(ModelError::Length {
                path: "tensions".into(),
                expected: self.cable_count(),
                found: tensions.len(),
            });
        }
        Ok(match self {
            Self::Three(j) => DVector::from_column_slice((j * tensions).as_slice()),
            Self::Six(j) => DVector::from_column_slice((j * tensions).as_slice()),
        })
    }

    /// The matrix as rows (`n` arrays of `m` numbers), the JSON shape.
    pub fn rows(&self) -> Vec<Vec<f64>> {
        let d = self.to_dmatrix();
        d.row_iter().map(|r| r.iter().copied().collect()).collect()
    }
}

impl Kinematics {
    /// The spatial wrench matrix `[u_i ; r_i × u_i]` (`6 × m`), whatever the pattern.
    pub fn spatial_wrench_matrix(&self) -> Matrix6xX<f64> {
        let m = self.cable_count();
        let mut j = Matrix6xX::zeros(m);
        for i in 0..m {
            let w = crate::cable::unit_wrench(&self.arm(i), &self.unit_vector(i));
            j.column_mut(i).copy_from_slice(&w);
        }
        j
    }

    /// The wrench matrix for `motion` (see [`WrenchMatrix`]).
    pub fn wrench_matrix(&self, motion: MotionPattern) -> WrenchMatrix {
        match motion {
            MotionPattern::Spatial6 => WrenchMatrix::Six(self.spatial_wrench_matrix()),
            MotionPattern::Translational3 => WrenchMatrix::Three(self.unit_vectors.clone()),
            MotionPattern::Planar3 => {
                let m = self.cable_count();
                let mut j = Matrix3xX::zeros(m);
                for i in 0..m {
                    let w = crate::cable::unit_wrench(&self.arm(i), &self.unit_vector(i));
                    j.column_mut(i).copy_from_slice(&[w[0], w[1], w[5]]);
                }
                WrenchMatrix::Three(j)
            }
        }
    }
}

/// `J` at `pose` filled column by column straight from the cable model ([`Cable::at`](crate::Cable::at),
/// no intermediate kinematics matrices): column `i` is `[u_i ; r_i × u_i]` (spatial6),
/// `u_i` (translational3) or `[u_x, u_y, (r_i × u_i)_z]` (planar3) — the same values as
/// [`Kinematics::wrench_matrix`] ([`Robot::wrench_matrix`]).
pub(crate) fn wrench_matrix_at(robot: &Robot, pose: &Pose) -> Result<WrenchMatrix, ModelError> {
    let m = robot.cables.len();
    let mut j = match robot.motion {
        MotionPattern::Spatial6 => WrenchMatrix::Six(Matrix6xX::zeros(m)),
        MotionPattern::Translational3 | MotionPattern::Planar3 => {
            WrenchMatrix::Three(Matrix3xX::zeros(m))
        }
    };
    fill_wrench_matrix(robot, pose, &mut j)?;
    Ok(j)
}

/// Writes `J` at `pose` into `j` (which must have `robot`'s rows and cable count) without
/// allocating ([`Robot::fill_wrench_matrix`]).
pub(crate) fn fill_wrench_matrix(
    robot: &Robot,
    pose: &Pose,
    j: &mut WrenchMatrix,
) -> Result<(), ModelError> {
    let m = robot.cables.len();
    let rows_match = matches!(
        (robot.motion, &*j),
        (MotionPattern::Spatial6, WrenchMatrix::Six(_))
            | (
                MotionPattern::Translational3 | MotionPattern::Planar3,
                WrenchMatrix::Three(_)
            )
    );
    if !rows_match || j.cable_count() != m {
        return Err(ModelError::Length {
            path: "j (columns of the wrench matrix for this robot's motion pattern)".into(),
            expected: m,
            found: if rows_match { j.cable_count() } else { 0 },
        });
    }
    let data = match j {
        WrenchMatrix::Three(j) => j.as_mut_slice(),
        WrenchMatrix::Six(j) => j.as_mut_slice(),
    };
    let n = robot.motion.dof();
    for_each_wrench_column(robot, pose, |i, col| {
        data[i * n..(i + 1) * n].copy_from_slice(col)
    })
}

/// Calls `f(i, J_i)` for each cable `i` with its wrench column at `pose`
/// ([`Robot::for_each_wrench_column`]): the cable model's unit wrench
/// [`CableGeometry::wrench`](crate::CableGeometry::wrench) `[u_i ; r_i × u_i]` (spatial6),
/// `u_i` (translational3) or `[u_x, u_y, (r_i × u_i)_z]` (planar3).
pub(crate) fn for_each_wrench_column(
    robot: &Robot,
    pose: &Pose,
    f: impl FnMut(usize, &[f64]),
) -> Result<(), ModelError> {
    if !pose.is_finite() {
        return Err(ModelError::NonFinitePose { pose: *pose });
    }
    columns_with_rotation(robot, &pose.position, &pose.rotation(), f)
}

/// [`for_each_wrench_column`] and the static external wrench
/// ([`crate::external::static_wrench`], the one place it is written) from one evaluation
/// of `R(pose)` (its three `sin_cos` are the dearest part of either)
/// ([`Robot::for_each_wrench_column_with_external_wrench`]); the same values as the two
/// calls.
pub(crate) fn for_each_wrench_column_with_external_wrench(
    robot: &Robot,
    pose: &Pose,
    load: &Load,
    f: impl FnMut(usize, &[f64]),
) -> Result<[f64; 6], ModelError> {
    if !pose.is_finite() {
        return Err(ModelError::NonFinitePose { pose: *pose });
    }
    let rotation = pose.rotation();
    columns_with_rotation(robot, &pose.position, &rotation, f)?;
    Ok(crate::external::static_wrench(robot, &rotation, load))
}

/// The loop of [`for_each_wrench_column`] for a finite pose given as `p` and `R`.
#[inline(always)]
fn columns_with_rotation(
    robot: &Robot,
    position: &Vector3<f64>,
    rotation: &Matrix3<f64>,
    mut f: impl FnMut(usize, &[f64]),
) -> Result<(), ModelError> {
    let (position, rotation) = (*position, *rotation);
    for (i, cable) in robot.cables.iter().enumerate() {
        let g = cable.at(i, &position, &rotation)?;
        // One call of `f` (not one per pattern): a single call site lets the compiler
        // inline the caller's callback into the loop. The unit wrench inside each arm, so
        // that the 3-DOF patterns compute only the components they keep.
        let (col, n) = match robot.motion {
            MotionPattern::Spatial6 => (g.wrench(), 6),
            MotionPattern::Translational3 => {
                let u = g.direction;
                ([u[0], u[1], u[2], 0.0, 0.0, 0.0], 3)
            }
            MotionPattern::Planar3 => {
                let w = g.wrench();
                ([w[0], w[1], w[5], 0.0, 0.0, 0.0], 3)
            }
        };
        f(i, &col[..n]);
    }
    Ok(())
}
