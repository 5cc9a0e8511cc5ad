//! Platform poses: position and Euler angles, the rotation they define, and the map from
//! Euler-angle rates to angular velocity.

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};
use std::fmt;

/// A platform pose `S = (p, φ)`: position `p` in metres (world frame) and Euler angles
/// `φ = (α, β, γ)` in radians about X, Y and Z.
///
/// The rotation is `R = Rz(γ)·Ry(β)·Rx(α)` (\[P1\] eq. 2), see [`Pose::rotation`].
///
/// # Example
/// ```
/// use cdpr_model::Pose;
/// let pose = Pose::from_array([0.1, 0.2, 0.8, 0.0, 0.0, std::f64::consts::FRAC_PI_2]);
/// let r = pose.rotation();
/// // A quarter turn about Z maps X onto Y.
/// assert!((r * nalgebra::Vector3::x() - nalgebra::Vector3::y()).norm() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    /// Position of the platform's reference point P in the world frame, metres.
    pub position: Vector3<f64>,
    /// Euler angles `(α, β, γ)` about X, Y, Z in radians.
    pub euler: Vector3<f64>,
}

impl Pose {
    /// A pose from a position (m) and Euler angles (rad).
    pub fn new(position: Vector3<f64>, euler: Vector3<f64>) -> Self {
        Self { position, euler }
    }

    /// A pose at `position` with the identity orientation.
    pub fn from_position(position: Vector3<f64>) -> Self {
        Self::new(position, Vector3::zeros())
    }

    /// A pose from `[x, y, z, α, β, γ]` (metres, radians).
    pub fn from_array(a: [f64; 6]) -> Self {
        Self::new(
            Vector3::new(a[0], a[1], a[2]),
            Vector3::new(a[3], a[4], a[5]),
        )
    }

    /// `[x, y, z, α, β, γ]` (metres, radians).
    pub fn to_array(&self) -> [f64; 6] {
        [
            self.position.x,
            self.position.y,
            self.position.z,
            self.euler.x,
            self.euler.y,
            self.euler.z,
        ]
    }

    /// Whether every coordinate is finite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        self.to_array().iter().all(|v| v.is_finite())
    }

    /// The rotation matrix `R = Rz(γ)·Ry(β)·Rx(α)`:
    ///
    /// ```text
    /// ⎡ cβcγ   sαsβcγ − cαsγ   cαsβcγ + sαsγ ⎤
    /// ⎢ cβsγ   sαsβsγ + cαcγ   cαsβsγ − sαcγ ⎥
    /// ⎣ −sβ    sαcβ            cαcβ          ⎦
    /// ```
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Pose;
    /// let r = Pose::from_array([0.0, 0.0, 0.0, 0.3, 0.0, 0.0]).rotation();
    /// assert!((r[(1, 1)] - 0.3f64.cos()).abs() < 1e-15);
    /// assert!((r[(2, 1)] - 0.3f64.sin()).abs() < 1e-15);
    /// ```
    ///
    /// At `(+0, +0, +0)` (a translational robot's every pose) the formula's value is
    /// returned without the three `sin_cos` calls, bit for bit (`−sβ` is `−0`):
    /// ```
    /// use cdpr_model::Pose;
    /// let r = Pose::from_array([1.0, 2.0, 3.0, 0.0, 0.0, 0.0]).rotation();
    /// let (s, c) = 0.0f64.sin_cos();
    /// let formula = [c * c, c * s, -s, s * s * c - c * s, s * s * s + c * c, s * c,
    ///                c * s * c + s * s, c * s * s - s * c, c * c];
    /// assert!(r.iter().zip(formula).all(|(a, b)| a.to_bits() == b.to_bits()));
    /// ```
    #[inline] // small, and called across crates in the tension hot paths
    pub fn rotation(&self) -> Matrix3<f64> {
        if self.euler.iter().all(|a| a.to_bits() == 0) {
            return Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, -0.0, 0.0, 1.0);
        }
        let (sa, ca) = self.euler.x.sin_cos();
        let (sb, cb) = self.euler.y.sin_cos();
        let (sg, cg) = self.euler.z.sin_cos();
        Matrix3::new(
            cb * cg,
            sa * sb * cg - ca * sg,
            ca * sb * cg + sa * sg,
            cb * sg,
            sa * sb * sg + ca * cg,
            ca * sb * sg - sa * cg,
            -sb,
            sa * cb,
            ca * cb,
        )
    }

    /// The matrix `E(φ)` with `ω = E(φ)·φ̇`: world-frame angular velocity from Euler-angle
    /// rates, for `R = Rz(γ)·Ry(β)·Rx(α)`. Its columns are `Rz·Ry·e_x`, `Rz·e_y`, `e_z`:
    ///
    /// ```text
    /// ⎡ cβcγ  −sγ  0 ⎤
    /// ⎢ cβsγ   cγ  0 ⎥
    /// ⎣ −sβ    0   1 ⎦
    /// ```
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Pose;
    /// // At zero angles the Euler rates are the angular velocity.
    /// let e = Pose::from_array([0.0; 6]).euler_rate_matrix();
    /// assert_eq!(e, nalgebra::Matrix3::identity());
    /// ```
    pub fn euler_rate_matrix(&self) -> Matrix3<f64> {
        let (sb, cb) = self.euler.y.sin_cos();
        let (sg, cg) = self.euler.z.sin_cos();
        Matrix3::new(cb * cg, -sg, 0.0, cb * sg, cg, 0.0, -sb, 0.0, 1.0)
    }
}

/// A number with at most six decimals and no trailing zeros (`1.4`, `0.000123`, `-2`),
/// or in scientific notation outside `[1e-6, 1e6)` (`1e300`).
fn short(v: f64) -> String {
    if v != 0.0 && !(1e-6..1e6).contains(&v.abs()) {
        return format!("{v:e}");
    }
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_owned()
    } else {
        s.to_owned()
    }
}

/// `(x, y, z m; α, β, γ rad)`, each number with at most six decimals.
impl fmt::Display for Pose {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.to_array().map(short);
        write!(
            f,
            "({}, {}, {} m; {}, {}, {} rad)",
            a[0], a[1], a[2], a[3], a[4], a[5]
        )
    }
}

/// The cross-product matrix `[v]×`, with `[v]×·x = v × x`.
///
/// # Example
/// ```
/// use cdpr_model::pose::skew;
/// use nalgebra::Vector3;
/// let v = Vector3::new(1.0, 2.0, 3.0);
/// let x = Vector3::new(-0.5, 0.25, 4.0);
/// assert_eq!(skew(&v) * x, v.cross(&x));
/// ```
pub fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// The rotation `exp([θ]×)` of angle `‖θ‖` about `θ/‖θ‖` (Rodrigues' formula), used to
/// perturb an orientation by a small world-frame rotation vector: `R ← exp([δθ]×)·R`.
///
/// # Example
/// ```
/// use cdpr_model::pose::exp_so3;
/// use nalgebra::Vector3;
/// let r = exp_so3(&Vector3::new(0.0, 0.0, std::f64::consts::PI));
/// assert!((r * Vector3::x() + Vector3::x()).norm() < 1e-15);
/// ```
pub fn exp_so3(theta: &Vector3<f64>) -> Matrix3<f64> {
    let angle = theta.norm();
    let k = skew(theta);
    if angle < 1e-12 {
        return Matrix3::identity() + k;
    }
    let a = angle.sin() / angle;
    let b = (1.0 - angle.cos()) / (angle * angle);
    Matrix3::identity() + k * a + k * k * b
}

impl Pose {
    /// The pose with position `position` whose Euler angles give `rotation`
    /// (the inverse of [`Pose::rotation`], with `β ∈ [−π/2, π/2]`).
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Pose;
    /// let pose = Pose::from_array([1.0, 2.0, 3.0, 0.1, -0.2, 0.3]);
    /// let back = Pose::from_rotation(pose.position, &pose.rotation());
    /// assert!((back.euler - pose.euler).norm() < 1e-14);
    /// ```
    pub fn from_rotation(position: Vector3<f64>, rotation: &Matrix3<f64>) -> Self {
        let beta = (-rotation[(2, 0)]).clamp(-1.0, 1.0).asin();
        let alpha = rotation[(2, 1)].atan2(rotation[(2, 2)]);
        let gamma = rotation[(1, 0)].atan2(rotation[(0, 0)]);
        Self::new(position, Vector3::new(alpha, beta, gamma))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_is_short_and_exact_enough() {
        let pose = Pose::from_array([1.4016958264380308, -0.0, 2.0, 1e-9, -0.5, 0.1234564]);
        assert_eq!(
            pose.to_string(),
            "(1.401696, 0, 2 m; 1e-9, -0.5, 0.123456 rad)"
        );
        let far = Pose::from_array([1e300, -2.5e7, 0.0, 0.0, 0.0, 0.0]);
        assert_eq!(far.to_string(), "(1e300, -2.5e7, 0 m; 0, 0, 0 rad)");
    }
}
