//! The wrench (structure) matrix `J` and the external wrench `w` (gravity and load).
//!
//! Equilibrium of the platform is `J·t + w = 0` (\[P2\] eq. 4), where `t` are the cable
//! tensions and `w` the external wrench acting on the platform, gravity included. Called
//! as [`Robot::wrench_matrix`] and [`Robot::external_wrench`] (in `robot.rs`, with the
//! robot's other methods).

use crate::error::ModelError;
use crate::kinematics::Kinematics;
use crate::motion::MotionPattern;
use crate::pose::Pose;
use crate::robot::Robot;
use nalgebra::{DMatrix, DVector, Matrix3xX, Matrix6xX, Vector3};
use serde::{Deserialize, Serialize};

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

/// A wrench `(f, μ)` given in a scene file besides gravity: force (N) at the platform's
/// reference point and moment (N·m), both in the world frame.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Load {
    /// Force, newtons.
    #[serde(default = "Vector3::zeros")]
    pub force: Vector3<f64>,
    /// Moment about the platform's reference point, newton-metres.
    #[serde(default = "Vector3::zeros")]
    pub moment: Vector3<f64>,
}

impl Kinematics {
    /// The spatial wrench matrix `[u_i ; r_i × u_i]` (`6 × m`), whatever the pattern.
    pub fn spatial_wrench_matrix(&self) -> Matrix6xX<f64> {
        let m = self.cable_count();
        let mut j = Matrix6xX::zeros(m);
        for i in 0..m {
            let u = self.unit_vectors.fixed_view::<3, 1>(0, i);
            let r = self.arms.fixed_view::<3, 1>(0, i);
            let moment = r.cross(&u);
            let mut col = j.column_mut(i);
            col[0] = u[0];
            col[1] = u[1];
            col[2] = u[2];
            col[3] = moment[0];
            col[4] = moment[1];
            col[5] = moment[2];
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
                    let u = self.unit_vectors.fixed_view::<3, 1>(0, i);
                    let r = self.arms.fixed_view::<3, 1>(0, i);
                    j[(0, i)] = u[0];
                    j[(1, i)] = u[1];
                    j[(2, i)] = r[0] * u[1] - r[1] * u[0];
                }
                WrenchMatrix::Three(j)
            }
        }
    }
}

/// The spatial external wrench `w = (m·g + f, (R·c) × m·g + μ)` on `robot`'s platform at
/// `pose` ([`Robot::spatial_external_wrench`]).
pub(crate) fn spatial_external_wrench(robot: &Robot, pose: &Pose, load: &Load) -> [f64; 6] {
    let weight = robot.gravity * robot.platform.mass;
    let lever = pose.rotation() * robot.platform.com;
    let f = weight + load.force;
    let mu = lever.cross(&weight) + load.moment;
    [f.x, f.y, f.z, mu.x, mu.y, mu.z]
}

/// The rows of [`spatial_external_wrench`] that `robot`'s motion pattern keeps
/// ([`Robot::external_wrench`]).
pub(crate) fn external_wrench(robot: &Robot, pose: &Pose, load: &Load) -> DVector<f64> {
    let full = spatial_external_wrench(robot, pose, load);
    let rows = robot.motion.spatial_components();
    DVector::from_iterator(rows.len(), rows.iter().map(|&k| full[k]))
}
