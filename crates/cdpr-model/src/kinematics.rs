//! Inverse kinematics: attachment points in the world, cable vectors, lengths and unit
//! vectors at a pose (\[P1\] eq. 1).

use crate::error::ModelError;
use crate::pose::Pose;
use crate::robot::Robot;
use nalgebra::{DVector, Matrix3, Matrix3xX, Vector3};

/// Cables shorter than this (metres) count as zero-length: their direction is undefined.
pub const MIN_CABLE_LENGTH: f64 = 1e-9;

/// The geometry of every cable at one pose. Column `i` of each matrix belongs to cable `i`.
///
/// With `r_i = R·b_i` and `B_i = p + r_i`: `L_i = a_i − B_i`, `l_i = ‖L_i‖`,
/// `u_i = L_i / l_i` (from the platform towards the anchor: the direction of the pull).
///
/// # Example
/// ```
/// use cdpr_model::{Pose, Scene};
/// let scene = Scene::from_json_str(include_str!("../../../fixtures/s2_ipanema1.json")).unwrap();
/// let pose = Pose::from_array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
/// let kin = scene.robot.kinematics(&pose).unwrap();
/// // Cable 1 runs from (-0.06, 0.06, 1) to the anchor (-2, 1.5, 2).
/// let expected = (1.94f64.powi(2) + 1.44f64.powi(2) + 1.0).sqrt();
/// assert!((kin.lengths[0] - expected).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Kinematics {
    /// Platform position `p`, metres.
    pub position: Vector3<f64>,
    /// Platform orientation `R`.
    pub rotation: Matrix3<f64>,
    /// Lever arms `r_i = R·b_i` in the world frame, metres.
    pub arms: Matrix3xX<f64>,
    /// Attachment points `B_i = p + r_i` in the world frame, metres.
    pub attachments: Matrix3xX<f64>,
    /// Unit vectors `u_i`, from attachment to anchor.
    pub unit_vectors: Matrix3xX<f64>,
    /// Cable lengths `l_i`, metres.
    pub lengths: DVector<f64>,
}

impl Robot {
    /// The cable geometry at `pose`.
    ///
    /// # Errors
    /// [`ModelError::NonFinitePose`] for a NaN or infinite pose,
    /// [`ModelError::ZeroLengthCable`] when an attachment point coincides with its anchor.
    pub fn kinematics(&self, pose: &Pose) -> Result<Kinematics, ModelError> {
        if !pose.is_finite() {
            return Err(ModelError::NonFinitePose { pose: *pose });
        }
        self.kinematics_with_rotation(&pose.position, &pose.rotation())
    }

    /// The cable geometry with the platform at `position` and orientation `rotation` (a
    /// rotation matrix; used to perturb an orientation by `exp([δθ]×)` without going
    /// through Euler angles).
    ///
    /// # Errors
    /// As [`Robot::kinematics`].
    pub fn kinematics_with_rotation(
        &self,
        position: &Vector3<f64>,
        rotation: &Matrix3<f64>,
    ) -> Result<Kinematics, ModelError> {
        let m = self.cables.len();
        let mut arms = Matrix3xX::zeros(m);
        let mut attachments = Matrix3xX::zeros(m);
        let mut unit_vectors = Matrix3xX::zeros(m);
        let mut lengths = DVector::zeros(m);
        for (i, cable) in self.cables.iter().enumerate() {
            let r = rotation * cable.attachment;
            let b = position + r;
            let l_vec = cable.anchor - b;
            let l = l_vec.norm();
            if l.is_nan() || l < MIN_CABLE_LENGTH {
                return Err(ModelError::ZeroLengthCable {
                    cable: i,
                    pose: Pose::from_rotation(*position, rotation),
                });
            }
            arms.set_column(i, &r);
            attachments.set_column(i, &b);
            unit_vectors.set_column(i, &(l_vec / l));
            lengths[i] = l;
        }
        Ok(Kinematics {
            position: *position,
            rotation: *rotation,
            arms,
            attachments,
            unit_vectors,
            lengths,
        })
    }
}

impl Kinematics {
    /// Number of cables.
    pub fn cable_count(&self) -> usize {
        self.lengths.len()
    }

    /// Lever arm `r_i` of cable `i`.
    pub fn arm(&self, i: usize) -> Vector3<f64> {
        self.arms.column(i).into_owned()
    }

    /// Unit vector `u_i` of cable `i`.
    pub fn unit_vector(&self, i: usize) -> Vector3<f64> {
        self.unit_vectors.column(i).into_owned()
    }

    /// The pose this geometry was computed at (Euler angles recovered from `R`).
    pub fn pose(&self) -> Pose {
        Pose::from_rotation(self.position, &self.rotation)
    }
}
