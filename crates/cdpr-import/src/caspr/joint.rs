//! CASPR's joint types and how their coordinates `q` become cdpr poses.
//!
//! CASPR places link 1 by its joint: the joint frame's origin is at `r_parent + r(q)` in
//! the world and its orientation is `R(q)` (world from body). cdpr's platform frame is
//! CASPR's joint frame, so an attachment `b` in that frame sits at `p + R·b` in both tools.
//!
//! | CASPR type | `q` | `r(q)` | `R(q)` | cdpr motion |
//! |---|---|---|---|---|
//! | `SPATIAL_EULER_XYZ` | `(x, y, z, α, β, γ)` | `(x, y, z)` | `Rx(α)·Ry(β)·Rz(γ)` | spatial6 |
//! | `T_XYZ` | `(x, y, z)` | `(x, y, z)` | `I` | translational3 |
//! | `PLANAR_XY` | `(x, y, θ)` | `(x, y, 0)` | `Rz(θ)` | planar3 |
//! | `PLANAR_YZ` | `(y, z, θ)` | `(0, y, z)` | `Rx(θ)` | planar3 |
//! | `PLANAR_XZ` | `(x, z, θ)` | `(x, 0, z)` | `Ry(θ)` | planar3 |
//!
//! cdpr's planar3 moves in its XY plane and turns about its Z axis, so a YZ or XZ model
//! is imported in axes turned by a proper rotation `Q` ([`JointType::axes`]) that takes
//! CASPR's plane onto cdpr's XY plane, its first planar coordinate onto x and its second
//! onto y: every point and vector `v` of the model (anchors, attachments, centre of mass,
//! gravity, positions) becomes `Q·v`, and orientations `Q·R·Qᵀ`.
//!
//! - `PLANAR_YZ`: `(x', y', z') = (y, z, x)`; `Rx(θ)` becomes `Rz(θ)`: the angle is kept.
//! - `PLANAR_XZ`: `(x', y', z') = (x, z, −y)`; `Ry(θ)` becomes `Rz(−θ)`: the angle
//!   changes sign, because a turn about +y is a turn about −z'.
//!
//! In both, CASPR's vertical z becomes y', so gravity `(0, 0, −9.81)` becomes
//! `(0, −9.81, 0)`, in the plane of motion.

use cdpr_model::{MotionPattern, Pose};
use nalgebra::{Matrix3, Vector3};

/// A joint type of CASPR that cdpr imports.
///
/// # Example
/// ```
/// use cdpr_import::caspr::JointType;
/// use cdpr_model::MotionPattern;
/// let joint = JointType::from_name("PLANAR_XZ").unwrap();
/// assert_eq!(joint.motion(), MotionPattern::Planar3);
/// assert_eq!(joint.coordinates(), 3);
/// assert!(JointType::from_name("S_EULER_XYZ").is_none()); // spherical: not imported
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum JointType {
    /// `SPATIAL_EULER_XYZ`: three translations and XYZ Euler angles.
    SpatialEulerXyz,
    /// `T_XYZ`: three translations.
    TranslationalXyz,
    /// `PLANAR_XY`: translation in the XY plane and rotation about z.
    PlanarXy,
    /// `PLANAR_YZ`: translation in the YZ plane and rotation about x.
    PlanarYz,
    /// `PLANAR_XZ`: translation in the XZ plane and rotation about y.
    PlanarXz,
}

/// CASPR's joint type names (from its `JointType` enumeration) that cdpr cannot import,
/// with what they are. Any other unknown name is reported as unknown.
pub(crate) const UNSUPPORTED_JOINTS: &[(&str, &str)] = &[
    (
        "SPHERICAL",
        "a spherical joint (rotation only, quaternion coordinates)",
    ),
    ("S_EULER_XYZ", "a spherical joint (rotation only)"),
    ("S_FIXED_XYZ", "a spherical joint (rotation only)"),
    ("SPATIAL", "a spatial joint with quaternion coordinates"),
    ("R_X", "a revolute joint"),
    ("R_Y", "a revolute joint"),
    ("R_Z", "a revolute joint"),
    ("U_XY", "a universal joint"),
    ("U_XZ", "a universal joint"),
    ("U_YZ", "a universal joint"),
];

impl JointType {
    /// Every supported type.
    pub const ALL: [JointType; 5] = [
        Self::SpatialEulerXyz,
        Self::TranslationalXyz,
        Self::PlanarXy,
        Self::PlanarYz,
        Self::PlanarXz,
    ];

    /// The type of CASPR's name (`"SPATIAL_EULER_XYZ"`), if cdpr imports it.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|j| j.name() == name)
    }

    /// CASPR's name of the type.
    pub fn name(self) -> &'static str {
        match self {
            Self::SpatialEulerXyz => "SPATIAL_EULER_XYZ",
            Self::TranslationalXyz => "T_XYZ",
            Self::PlanarXy => "PLANAR_XY",
            Self::PlanarYz => "PLANAR_YZ",
            Self::PlanarXz => "PLANAR_XZ",
        }
    }

    /// The number of coordinates in `q`: 6 for `SPATIAL_EULER_XYZ`, 3 otherwise.
    pub fn coordinates(self) -> usize {
        match self {
            Self::SpatialEulerXyz => 6,
            _ => 3,
        }
    }

    /// The cdpr motion pattern of the imported robot.
    pub fn motion(self) -> MotionPattern {
        match self {
            Self::SpatialEulerXyz => MotionPattern::Spatial6,
            Self::TranslationalXyz => MotionPattern::Translational3,
            Self::PlanarXy | Self::PlanarYz | Self::PlanarXz => MotionPattern::Planar3,
        }
    }

    /// `Q`, the proper rotation from CASPR's axes to the imported scene's: `v' = Q·v`.
    /// The identity except for `PLANAR_YZ` (`(y, z, x)`) and `PLANAR_XZ` (`(x, z, −y)`).
    ///
    /// # Example
    /// ```
    /// use cdpr_import::caspr::JointType;
    /// use nalgebra::Vector3;
    /// let q = JointType::PlanarXz.axes();
    /// assert_eq!(q * Vector3::new(1.0, 2.0, 3.0), Vector3::new(1.0, 3.0, -2.0));
    /// assert_eq!(q.determinant(), 1.0);
    /// ```
    pub fn axes(self) -> Matrix3<f64> {
        match self {
            Self::PlanarYz => Matrix3::new(0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0),
            Self::PlanarXz => Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -1.0, 0.0),
            _ => Matrix3::identity(),
        }
    }

    /// CASPR's joint translation `r(q)` in CASPR's axes, metres (see the module's table).
    /// `q` must have [`JointType::coordinates`] entries.
    pub fn translation(self, q: &[f64]) -> Vector3<f64> {
        match self {
            Self::SpatialEulerXyz | Self::TranslationalXyz => Vector3::new(q[0], q[1], q[2]),
            Self::PlanarXy => Vector3::new(q[0], q[1], 0.0),
            Self::PlanarYz => Vector3::new(0.0, q[0], q[1]),
            Self::PlanarXz => Vector3::new(q[0], 0.0, q[1]),
        }
    }

    /// CASPR's joint rotation `R(q)` (world from body) in CASPR's axes.
    ///
    /// # Example
    /// ```
    /// use cdpr_import::caspr::JointType;
    /// use nalgebra::Vector3;
    /// // Rx(α)·Ry(β)·Rz(γ): with only γ, a quarter turn maps x onto y.
    /// let r = JointType::SpatialEulerXyz.rotation(&[0.0, 0.0, 0.0, 0.0, 0.0, std::f64::consts::FRAC_PI_2]);
    /// assert!((r * Vector3::x() - Vector3::y()).norm() < 1e-15);
    /// ```
    pub fn rotation(self, q: &[f64]) -> Matrix3<f64> {
        match self {
            Self::SpatialEulerXyz => rx(q[3]) * ry(q[4]) * rz(q[5]),
            Self::TranslationalXyz => Matrix3::identity(),
            Self::PlanarXy => rz(q[2]),
            Self::PlanarYz => rx(q[2]),
            Self::PlanarXz => ry(q[2]),
        }
    }

    /// The cdpr pose of CASPR coordinates `q` for a joint at `parent_location` (CASPR's
    /// `<parent><location>`, world frame): position `Q·(r_parent + r(q))`, and Euler angles
    /// `(α, β, γ)` with `Rz(γ)·Ry(β)·Rx(α) = Q·R(q)·Qᵀ` ([`euler_from_rotation`]). For the
    /// planar types the angle is carried over exactly: `(0, 0, θ)`, `(0, 0, −θ)` for XZ.
    ///
    /// # Example
    /// ```
    /// use cdpr_import::caspr::JointType;
    /// use nalgebra::Vector3;
    /// let q = [0.1, 0.2, 1.0, 0.3, -0.2, 0.5];
    /// let pose = JointType::SpatialEulerXyz.pose(&q, &Vector3::zeros());
    /// // The same rotation: an attachment lands at the same world point.
    /// let caspr = JointType::SpatialEulerXyz.rotation(&q);
    /// assert!((pose.rotation() - caspr).norm() < 1e-15);
    /// assert_eq!(pose.position, Vector3::new(0.1, 0.2, 1.0));
    /// ```
    pub fn pose(self, q: &[f64], parent_location: &Vector3<f64>) -> Pose {
        let position = self.axes() * (parent_location + self.translation(q));
        let euler = match self {
            Self::SpatialEulerXyz => euler_from_rotation(&self.rotation(q)),
            Self::TranslationalXyz => Vector3::zeros(),
            Self::PlanarXy | Self::PlanarYz => Vector3::new(0.0, 0.0, q[2]),
            Self::PlanarXz => Vector3::new(0.0, 0.0, -q[2]),
        };
        Pose::new(position, euler)
    }
}

/// The rotation `Rx(a)` about x.
pub fn rx(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

/// The rotation `Ry(a)` about y.
pub fn ry(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

/// The rotation `Rz(a)` about z.
pub fn rz(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// cdpr's Euler angles `(α, β, γ)` of a rotation `R = Rz(γ)·Ry(β)·Rx(α)`, with
/// `β ∈ [−π/2, π/2]`, accurate to rounding everywhere, gimbal lock (`β = ±π/2`) included.
///
/// `α = atan2(R₂₁, R₂₂)`; then `M = R·Rx(α)ᵀ = Rz(γ)·Ry(β)`, whose entries give
/// `γ = atan2(−M₀₁, M₁₁)` and `β = atan2(−M₂₀, M₂₂)`. Each `atan2` reads entries of size
/// `cos` and `sin` of its own angle, so none divides by a vanishing `cos β` (at gimbal
/// lock `α` comes out 0 and `γ` takes the whole turn about the common axis).
///
/// # Example
/// ```
/// use cdpr_import::caspr::{euler_from_rotation, rx, ry, rz};
/// let e = euler_from_rotation(&(rz(0.3) * ry(-0.2) * rx(0.1)));
/// assert!((e - nalgebra::Vector3::new(0.1, -0.2, 0.3)).norm() < 1e-15);
/// // At gimbal lock the rotation is still reproduced.
/// let r = rz(0.4) * ry(std::f64::consts::FRAC_PI_2) * rx(-0.7);
/// let e = euler_from_rotation(&r);
/// assert!((rz(e.z) * ry(e.y) * rx(e.x) - r).norm() < 1e-15);
/// ```
pub fn euler_from_rotation(r: &Matrix3<f64>) -> Vector3<f64> {
    let alpha = r[(2, 1)].atan2(r[(2, 2)]);
    let (sa, ca) = alpha.sin_cos();
    // Columns of Rx(α)ᵀ: (1, 0, 0), (0, cα, −sα), (0, sα, cα).
    let m01 = r[(0, 1)] * ca - r[(0, 2)] * sa;
    let m11 = r[(1, 1)] * ca - r[(1, 2)] * sa;
    let m20 = r[(2, 0)];
    let m22 = r[(2, 1)] * sa + r[(2, 2)] * ca;
    let gamma = (-m01).atan2(m11);
    let beta = (-m20).atan2(m22);
    // `+ 0.0` turns −0 (from atan2(−0, 1) at the identity) into 0.
    Vector3::new(alpha + 0.0, beta + 0.0, gamma + 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn names_round_trip() {
        for j in JointType::ALL {
            assert_eq!(JointType::from_name(j.name()), Some(j));
            assert!(!UNSUPPORTED_JOINTS.iter().any(|(n, _)| *n == j.name()));
        }
    }

    #[test]
    fn the_planar_axes_map_casprs_rotation_onto_rz() {
        for (joint, sign) in [
            (JointType::PlanarXy, 1.0),
            (JointType::PlanarYz, 1.0),
            (JointType::PlanarXz, -1.0),
        ] {
            let q = joint.axes();
            for theta in [-2.0, 0.3, 1.0] {
                let caspr = joint.rotation(&[0.0, 0.0, theta]);
                let mapped = q * caspr * q.transpose();
                assert!((mapped - rz(sign * theta)).norm() < 1e-15, "{joint:?}");
            }
            // CASPR's first and second planar coordinates become x and y.
            let p = q * joint.translation(&[0.7, -0.4, 0.0]);
            assert_eq!((p.x, p.y, p.z.abs()), (0.7, -0.4, 0.0), "{joint:?}");
        }
    }

    #[test]
    fn euler_angles_reproduce_the_rotation_at_and_near_gimbal_lock() {
        for beta in [FRAC_PI_2, -FRAC_PI_2, FRAC_PI_2 - 1e-9, -FRAC_PI_2 + 1e-12] {
            let r = rz(1.1) * ry(beta) * rx(-2.5);
            let e = euler_from_rotation(&r);
            let back = rz(e.z) * ry(e.y) * rx(e.x);
            assert!(
                (back - r).norm() < 2e-15,
                "β = {beta}: {}",
                (back - r).norm()
            );
            assert!(e.y.abs() <= FRAC_PI_2 + 1e-15);
        }
    }
}
