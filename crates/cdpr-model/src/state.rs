//! The platform's motion state at one instant: its pose, its twist and its acceleration.
//!
//! Both the twist and the acceleration are world-frame quantities of the platform's
//! reference point P (the origin of the platform frame, which a [`Pose`] places):
//!
//! - [`Twist`] `(v, ω)`: `v = ṗ` the linear velocity of P (m/s) and `ω` the angular
//!   velocity (rad/s), with `[ω]× = Ṙ·Rᵀ`;
//! - [`Acceleration`] `(a, α)`: `a = p̈` (m/s²) and `α = ω̇` (rad/s²).
//!
//! The angular velocity is not the rate of the Euler angles: `ω = E(φ)·φ̇`
//! ([`Pose::euler_rate_matrix`], docs/conventions.md), and `α = E(φ)·φ̈ + Ė(φ, φ̇)·φ̇`
//! ([`Acceleration::from_euler_rates`]).
//!
//! A motion pattern restricts the state as it restricts the wrench: its twist and
//! acceleration have zero components outside [`MotionPattern::spatial_components`]
//! (`translational3`: `ω = α = 0`; `planar3`: `v_z = ω_x = ω_y = 0`, likewise for the
//! acceleration), checked by [`MotionState::check_motion`].

use crate::check::check_finite_vec;
use crate::error::ModelError;
use crate::motion::MotionPattern;
use crate::pose::Pose;
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

/// The platform's velocity: `linear` the velocity of its reference point P (m/s) and
/// `angular` its angular velocity ω (rad/s), both in the world frame.
///
/// # Example
/// ```
/// use cdpr_model::{Pose, Twist};
/// use nalgebra::Vector3;
/// // Turning about z at 0.5 rad/s, the yaw rate is ω_z whatever the yaw.
/// let pose = Pose::from_array([0.0, 0.0, 1.0, 0.0, 0.0, 1.2]);
/// let t = Twist::from_euler_rates(&pose, Vector3::zeros(), Vector3::new(0.0, 0.0, 0.5));
/// assert_eq!(t.to_array(), [0.0, 0.0, 0.0, 0.0, 0.0, 0.5]);
/// assert_eq!(t.euler_rates(&pose).unwrap(), Vector3::new(0.0, 0.0, 0.5));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Twist {
    /// Linear velocity `v = ṗ` of the reference point, m/s, world frame.
    pub linear: Vector3<f64>,
    /// Angular velocity `ω`, rad/s, world frame: `[ω]× = Ṙ·Rᵀ`.
    pub angular: Vector3<f64>,
}

impl Twist {
    /// A twist from `v` (m/s) and `ω` (rad/s), world frame.
    pub fn new(linear: Vector3<f64>, angular: Vector3<f64>) -> Self {
        Self { linear, angular }
    }

    /// The zero twist (at rest).
    pub fn zero() -> Self {
        Self::default()
    }

    /// `[v_x, v_y, v_z, ω_x, ω_y, ω_z]` (m/s, rad/s), the order of the spatial wrench.
    pub fn to_array(&self) -> [f64; 6] {
        spatial(&self.linear, &self.angular)
    }

    /// Whether every component is zero.
    pub fn is_zero(&self) -> bool {
        self.to_array().iter().all(|&v| v == 0.0)
    }

    /// The twist at `pose` of a motion with position rate `velocity` (m/s) and Euler-angle
    /// rates `euler_rates = φ̇ = (α̇, β̇, γ̇)` (rad/s): `v = ṗ`, `ω = E(φ)·φ̇`.
    pub fn from_euler_rates(
        pose: &Pose,
        velocity: Vector3<f64>,
        euler_rates: Vector3<f64>,
    ) -> Self {
        Self::new(velocity, pose.euler_rate_matrix() * euler_rates)
    }

    /// The Euler-angle rates `φ̇` (rad/s) of this twist at `pose`, the inverse of
    /// [`Twist::from_euler_rates`]:
    /// `α̇ = (cγ·ω_x + sγ·ω_y)/cβ`, `β̇ = −sγ·ω_x + cγ·ω_y`, `γ̇ = ω_z + sβ·α̇`;
    /// `None` at gimbal lock (`|cos β| < 1e-12`), where `E(φ)` is singular.
    pub fn euler_rates(&self, pose: &Pose) -> Option<Vector3<f64>> {
        let (sb, cb) = pose.euler.y.sin_cos();
        let (sg, cg) = pose.euler.z.sin_cos();
        if cb.abs() < 1e-12 {
            return None;
        }
        let w = &self.angular;
        let alpha = (cg * w.x + sg * w.y) / cb;
        Some(Vector3::new(alpha, -sg * w.x + cg * w.y, w.z + sb * alpha))
    }
}

/// The platform's acceleration: `linear` the acceleration of its reference point P (m/s²)
/// and `angular` its angular acceleration `α = ω̇` (rad/s²), both in the world frame.
///
/// # Example
/// ```
/// use cdpr_model::{Acceleration, Pose};
/// use nalgebra::Vector3;
/// // At zero angles and rates, the angular acceleration is the Euler-angle acceleration.
/// let pose = Pose::from_array([0.0; 6]);
/// let a = Acceleration::from_euler_rates(&pose, Vector3::zeros(), Vector3::zeros(), Vector3::new(1.0, 2.0, 3.0));
/// assert_eq!(a.angular, Vector3::new(1.0, 2.0, 3.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Acceleration {
    /// Linear acceleration `a = p̈` of the reference point, m/s², world frame.
    pub linear: Vector3<f64>,
    /// Angular acceleration `α = ω̇`, rad/s², world frame.
    pub angular: Vector3<f64>,
}

impl Acceleration {
    /// An acceleration from `a` (m/s²) and `α` (rad/s²), world frame.
    pub fn new(linear: Vector3<f64>, angular: Vector3<f64>) -> Self {
        Self { linear, angular }
    }

    /// The zero acceleration.
    pub fn zero() -> Self {
        Self::default()
    }

    /// `[a_x, a_y, a_z, α_x, α_y, α_z]` (m/s², rad/s²).
    pub fn to_array(&self) -> [f64; 6] {
        spatial(&self.linear, &self.angular)
    }

    /// Whether every component is zero.
    pub fn is_zero(&self) -> bool {
        self.to_array().iter().all(|&v| v == 0.0)
    }

    /// The acceleration at `pose` of a motion with Euler-angle rates `φ̇` (rad/s),
    /// position acceleration `linear` (m/s²) and Euler-angle accelerations `φ̈` (rad/s²):
    /// `a = p̈`, `α = d/dt (E(φ)·φ̇) = E(φ)·φ̈ + Ė·φ̇` with
    ///
    /// ```text
    ///     ⎡ −sβcγ·β̇ − cβsγ·γ̇   −cγ·γ̇   0 ⎤
    /// Ė = ⎢ −sβsγ·β̇ + cβcγ·γ̇   −sγ·γ̇   0 ⎥
    ///     ⎣ −cβ·β̇               0       0 ⎦
    /// ```
    pub fn from_euler_rates(
        pose: &Pose,
        linear: Vector3<f64>,
        euler_rates: Vector3<f64>,
        euler_accelerations: Vector3<f64>,
    ) -> Self {
        let (sb, cb) = pose.euler.y.sin_cos();
        let (sg, cg) = pose.euler.z.sin_cos();
        let (db, dg) = (euler_rates.y, euler_rates.z);
        let e_dot = Matrix3::new(
            -sb * cg * db - cb * sg * dg,
            -cg * dg,
            0.0,
            -sb * sg * db + cb * cg * dg,
            -sg * dg,
            0.0,
            -cb * db,
            0.0,
            0.0,
        );
        let angular = pose.euler_rate_matrix() * euler_accelerations + e_dot * euler_rates;
        Self::new(linear, angular)
    }
}

/// `[x, y, z, a, b, c]` from two 3-vectors.
fn spatial(linear: &Vector3<f64>, angular: &Vector3<f64>) -> [f64; 6] {
    [
        linear.x, linear.y, linear.z, angular.x, angular.y, angular.z,
    ]
}

/// The platform's state at one instant: pose, twist and acceleration (module docs for the
/// frames).
///
/// # Example
/// ```
/// use cdpr_model::{Acceleration, MotionPattern, MotionState, Pose, Twist};
/// use nalgebra::Vector3;
/// let rest = MotionState::at_rest(Pose::from_array([0.5, 0.5, 1.0, 0.0, 0.0, 0.0]));
/// assert!(rest.is_at_rest());
/// let spinning = MotionState::new(rest.pose, Twist::new(Vector3::zeros(), Vector3::z()), Acceleration::zero());
/// assert!(!spinning.is_at_rest());
/// // A translational robot does not turn.
/// let e = spinning.check_motion(MotionPattern::Translational3, "state").unwrap_err();
/// assert_eq!(e.to_string(), "state.twist.angular[2]: a translational3 platform cannot have this component (must be 0), got 1");
/// assert!(spinning.check_motion(MotionPattern::Planar3, "state").is_ok());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MotionState {
    /// Where the platform is.
    pub pose: Pose,
    /// How fast it moves.
    pub twist: Twist,
    /// How its twist changes.
    pub acceleration: Acceleration,
}

impl MotionState {
    /// A state from its parts.
    pub fn new(pose: Pose, twist: Twist, acceleration: Acceleration) -> Self {
        Self {
            pose,
            twist,
            acceleration,
        }
    }

    /// The platform at rest at `pose`: zero twist and acceleration.
    pub fn at_rest(pose: Pose) -> Self {
        Self::new(pose, Twist::zero(), Acceleration::zero())
    }

    /// Whether the twist and the acceleration are zero (statics applies).
    pub fn is_at_rest(&self) -> bool {
        self.twist.is_zero() && self.acceleration.is_zero()
    }

    /// Every number finite; `path` names the state in errors (`path.twist.linear[0]`).
    ///
    /// # Errors
    /// [`ModelError::NonFinitePose`] for the pose, [`ModelError::NonFinite`] naming the
    /// component otherwise.
    pub fn check_finite(&self, path: &str) -> Result<(), ModelError> {
        if !self.pose.is_finite() {
            return Err(ModelError::NonFinitePose { pose: self.pose });
        }
        check_finite_vec(&format!("{path}.twist.linear"), &self.twist.linear)?;
        check_finite_vec(&format!("{path}.twist.angular"), &self.twist.angular)?;
        check_finite_vec(
            &format!("{path}.acceleration.linear"),
            &self.acceleration.linear,
        )?;
        check_finite_vec(
            &format!("{path}.acceleration.angular"),
            &self.acceleration.angular,
        )
    }

    /// The state is finite ([`MotionState::check_finite`]) and moves as `motion` allows:
    /// every component of the twist and of the acceleration outside
    /// [`MotionPattern::spatial_components`] is zero.
    ///
    /// # Errors
    /// As [`MotionState::check_finite`]; [`ModelError::Invalid`] naming the first
    /// component that must be zero (`state.twist.angular[0]`).
    pub fn check_motion(&self, motion: MotionPattern, path: &str) -> Result<(), ModelError> {
        self.check_finite(path)?;
        let kept = motion.spatial_components();
        let parts = [
            ("twist", self.twist.to_array()),
            ("acceleration", self.acceleration.to_array()),
        ];
        for (name, values) in parts {
            for (k, &v) in values.iter().enumerate() {
                if v != 0.0 && !kept.contains(&k) {
                    let (half, index) = if k < 3 {
                        ("linear", k)
                    } else {
                        ("angular", k - 3)
                    };
                    return Err(ModelError::Invalid {
                        path: format!("{path}.{name}.{half}[{index}]"),
                        reason: format!(
                            "a {motion} platform cannot have this component (must be 0), got {v}"
                        ),
                    });
                }
            }
        }
        Ok(())
    }
}
