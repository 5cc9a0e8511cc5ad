//! The exact distance between two segments (cable–cable), with the closest points and
//! their parameters.

use nalgebra::Vector3;

/// The closest points of the segments `[p0, p1]` and `[q0, q1]` (metres).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentDistance {
    /// Their distance `‖p − q‖`, m.
    pub distance: f64,
    /// Parameter of `p = p0 + s·(p1 − p0)`, `s ∈ [0, 1]`.
    pub s: f64,
    /// Parameter of `q = q0 + t·(q1 − q0)`, `t ∈ [0, 1]`.
    pub t: f64,
    /// The closest point of the first segment, m.
    pub p: Vector3<f64>,
    /// The closest point of the second segment, m.
    pub q: Vector3<f64>,
}

/// The distance between the segments `[p0, p1]` and `[q0, q1]`: the minimum of
/// `‖p0 + s·d1 − q0 − t·d2‖` over `s, t ∈ [0, 1]` (Ericson, *Real-Time Collision
/// Detection*, §5.1.9: the unconstrained minimiser clamped, then re-solved on the edge).
/// Degenerate (zero-length) segments are points.
///
/// # Example
/// ```
/// use cdpr_collide::segment_distance;
/// use nalgebra::Vector3;
/// // Two skew cables: along X at z = 0 and along Y at z = 1.
/// let d = segment_distance(&Vector3::new(-1.0, 0.0, 0.0), &Vector3::new(1.0, 0.0, 0.0),
///                          &Vector3::new(0.5, -1.0, 1.0), &Vector3::new(0.5, 1.0, 1.0));
/// assert!((d.distance - 1.0).abs() < 1e-15);
/// assert!((d.s - 0.75).abs() < 1e-15 && (d.t - 0.5).abs() < 1e-15);
/// ```
pub fn segment_distance(
    p0: &Vector3<f64>,
    p1: &Vector3<f64>,
    q0: &Vector3<f64>,
    q1: &Vector3<f64>,
) -> SegmentDistance {
    let d1 = p1 - p0;
    let d2 = q1 - q0;
    let r = p0 - q0;
    let a = d1.dot(&d1);
    let e = d2.dot(&d2);
    let f = d2.dot(&r);
    let tiny = f64::EPSILON * f64::EPSILON;
    let (s, t) = if a <= tiny && e <= tiny {
        (0.0, 0.0)
    } else if a <= tiny {
        (0.0, (f / e).clamp(0.0, 1.0))
    } else {
        let c = d1.dot(&r);
        if e <= tiny {
            ((-c / a).clamp(0.0, 1.0), 0.0)
        } else {
            let b = d1.dot(&d2);
            let denom = a * e - b * b;
            let mut s = if denom > tiny * a * e {
                ((b * f - c * e) / denom).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let mut t = (b * s + f) / e;
            if t < 0.0 {
                t = 0.0;
                s = (-c / a).clamp(0.0, 1.0);
            } else if t > 1.0 {
                t = 1.0;
                s = ((b - c) / a).clamp(0.0, 1.0);
            }
            (s, t)
        }
    };
    let p = p0 + d1 * s;
    let q = q0 + d2 * t;
    SegmentDistance {
        distance: (p - q).norm(),
        s,
        t,
        p,
        q,
    }
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn parallel_segments_report_their_gap() {
        let d = segment_distance(
            &Vector3::zeros(),
            &Vector3::x(),
            &Vector3::new(0.5, 0.0, 2.0),
            &Vector3::new(3.0, 0.0, 2.0),
        );
        assert!((d.distance - 2.0).abs() < 1e-15);
    }
}
