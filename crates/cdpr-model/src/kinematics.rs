//! Inverse kinematics: attachment points in the world, cable vectors, lengths and unit
//! vectors at a pose (\[P1\] eq. 1), every cable's [`Cable::at`](crate::Cable::at) in
//! matrices. Called as [`Robot::kinematics`] (in `robot.rs`, with the robot's other
//! methods).

use crate::error::ModelError;
use crate::pose::Pose;
use crate::robot::Robot;
use nalgebra::{DVector, Matrix3, Matrix3xX, Vector3};

pub use crate::cable::MIN_CABLE_LENGTH;

/// The geometry of every cable at one pose. Column `i` of each matrix belongs to cable `i`.
///
/// With `r_i = R·b_i` and `B_i = p + r_i`: `L_i = e_i − B_i` (`e_i` the exit point, the
/// anchor `a_i`), `l_i = ‖L_i‖`, `u_i = L_i / l_i` (from the platform towards the anchor:
/// the direction of the pull) — [`crate::cable`]'s formulas, cable by cable.
///
/// # Example
/// ```
/// use cdpr_model::{Pose, Scene};
/// let scene = Scene::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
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

impl Kinematics {
    /// The cable geometry of `robot` at `pose` ([`Robot::kinematics`]).
    pub(crate) fn at_pose(robot: &Robot, pose: &Pose) -> Result<Self, ModelError> {
        if !pose.is_finite() {
            return Err(ModelError::NonFinitePose { pose: *pose });
        }
        Self::with_rotation(robot, &pose.position, &pose.rotation())
    }

    /// The cable geometry of `robot` with the platform at `position` and orientation
    /// `rotation` ([`Robot::kinematics_with_rotation`]).
    pub(crate) fn with_rotation(
        robot: &Robot,
        position: &Vector3<f64>,
        rotation: &Matrix3<f64>,
    ) -> Result<Self, ModelError> {
        let m = robot.cables.len();
        let mut arms = Matrix3xX::zeros(m);
        let mut attachments = Matrix3xX::zeros(m);
        let mut unit_vectors = Matrix3xX::zeros(m);
        let mut lengths = DVector::zeros(m);
        for (i, cable) in robot.cables.iter().enumerate() {
            let g = cable.at(i, position, rotation)?;
            arms.set_column(i, &g.arm);
            attachments.set_column(i, &g.attachment);
            unit_vectors.set_column(i, &g.direction);
            lengths[i] = g.length;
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
