//! Conversions between nalgebra (the API of cdpr) and glam (the math of parry3d-f64 0.31).
//! Only this module and the shape internals touch glam types.

use nalgebra::{Matrix3, Vector3};
use parry3d_f64::math::{Mat3, Pose as Iso, Rotation, Vector};

/// nalgebra → glam vector.
#[inline]
pub(crate) fn vec(v: &Vector3<f64>) -> Vector {
    Vector::new(v.x, v.y, v.z)
}

/// glam → nalgebra vector.
#[inline]
pub(crate) fn na(v: Vector) -> Vector3<f64> {
    Vector3::new(v.x, v.y, v.z)
}

/// A rotation matrix as a glam quaternion.
pub(crate) fn rot(m: &Matrix3<f64>) -> Rotation {
    // nalgebra stores column-major, as glam's `from_cols_slice` expects.
    Rotation::from_mat3(&Mat3::from_cols_slice(m.as_slice())).normalize()
}

/// The isometry `x ↦ R·x + t`.
pub(crate) fn iso(t: &Vector3<f64>, r: &Matrix3<f64>) -> Iso {
    Iso::from_parts(vec(t), rot(r))
}

#[cfg(test)]
mod test {
    use super::*;
    use cdpr_model::Pose;

    #[test]
    fn rotation_matrix_round_trips_through_quaternion() {
        let r = Pose::from_array([0.0, 0.0, 0.0, 0.3, -1.2, 2.9]).rotation();
        let q = rot(&r);
        for v in [Vector3::x(), Vector3::y(), Vector3::new(0.3, -0.7, 2.0)] {
            assert!((na(q * vec(&v)) - r * v).norm() < 1e-14);
        }
    }
}
