//! Cables: the segment from anchor to attachment, the triangles a cable sweeps (\[P1\] §IV,
//! Fig. 5), cable–cable distances and cable–platform interference. The geometry is the
//! model's ([`cdpr_model::cable`]: [`Cable::span`], [`Cable::attachment_point`],
//! [`Cable::fixed_exit`]); this module turns it into collision bodies, in
//! [`span_body`] for the span at a pose.
//!
//! - Platform moving, exit point `a` fixed (a point anchor, [`Cable::fixed_exit`]): the
//!   attachment runs from `B(S₀)` to `B(S₁)`; for a translation the cable sweeps exactly
//!   the triangle `(a, B(S₀), B(S₁))`. For a rotation
//!   `B(s)` runs on an arc, and the motion is cut into `k` triangles with the margin
//!   `δ = ‖b‖·(θ/k)²/8` (each cable point `a + λ·(B(s) − a)` is within `λ·δ ≤ δ` of a
//!   triangle, by the bound of [`crate::swept`]).
//! - Anchor moving from `a` to `a'` with the platform still: exactly the triangle
//!   `(a, a', B)`.

use crate::body::Body;
use crate::distance::{SegmentDistance, segment_distance};
use crate::error::{CollideError, check_point, check_pose};
use crate::platform::PlatformShape;
use crate::swept::{SweepOptions, SweptBody, interpolate_rotation, rotation_angle, subdivision};
use cdpr_model::{Cable, Pose, Robot, Span};
use nalgebra::Vector3;

/// The world attachment point `B_i = p + R·b_i` of every cable at `pose`, m.
///
/// # Errors
/// [`CollideError::NonFinitePose`].
///
/// # Example
/// ```
/// use cdpr_collide::cable;
/// use cdpr_model::{Pose, Scene};
/// use nalgebra::Vector3;
/// let scene = Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
/// let b = cable::attachments(&scene.robot, &Pose::from_array([1.0, 0.75, 1.2, 0.0, 0.0, 0.0])).unwrap();
/// assert!((b[2] - Vector3::new(1.1, 0.85, 1.15)).norm() < 1e-15);
/// ```
pub fn attachments(robot: &Robot, pose: &Pose) -> Result<Vec<Vector3<f64>>, CollideError> {
    check_pose(pose)?;
    let r = pose.rotation();
    Ok(robot
        .cables
        .iter()
        .map(|c| c.attachment_point(&pose.position, &r))
        .collect())
}

/// Cable `i`'s segment `[a_i, B_i]` at `pose`.
///
/// # Errors
/// [`CollideError::NonFinitePose`]; [`CollideError::CableIndex`] for a cable index out of
/// range; [`CollideError::NonFiniteInput`] for a NaN anchor.
///
/// # Example
/// ```
/// use cdpr_collide::{cable, ObstacleShape};
/// use cdpr_model::{Pose, Scene};
/// use nalgebra::Vector3;
/// let scene = Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
/// // Platform at (1, 0.75, 1.2): cable 1 runs from (0, 0, 0) to (0.9, 0.65, 1.15).
/// let seg = cable::segment(&scene.robot, 0, &Pose::from_array([1.0, 0.75, 1.2, 0.0, 0.0, 0.0])).unwrap();
/// assert!((seg.support(&Vector3::z()) - Vector3::new(0.9, 0.65, 1.15)).norm() < 1e-15);
/// ```
pub fn segment(robot: &Robot, i: usize, pose: &Pose) -> Result<Body, CollideError> {
    check_pose(pose)?;
    let cable = cable_at(robot, i)?;
    span_body(i, &cable.span(&pose.position, &pose.rotation()))
}

/// The collision body of cable `i`'s free span ([`Cable::span`]): the segment `[e_i, B_i]`
/// of a straight span.
///
/// # Errors
/// [`CollideError::NonFiniteInput`] for a NaN end; [`CollideError::UnsupportedSpan`] for a
/// span this layer does not model (none today).
///
/// # Example
/// ```
/// use cdpr_collide::{cable, ObstacleShape};
/// use cdpr_model::{Pose, Scene};
/// use nalgebra::Vector3;
/// let scene = Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
/// let pose = Pose::from_array([1.0, 0.75, 1.2, 0.0, 0.0, 0.0]);
/// let span = scene.robot.cables[0].span(&pose.position, &pose.rotation());
/// let seg = cable::span_body(0, &span).unwrap();
/// assert!((seg.support(&Vector3::z()) - Vector3::new(0.9, 0.65, 1.15)).norm() < 1e-15);
/// ```
pub fn span_body(i: usize, span: &Span) -> Result<Body, CollideError> {
    let (exit, attachment) = straight(i, span)?;
    Body::segment(&exit, &attachment)
}

/// The ends `(e_i, B_i)` of cable `i`'s span when it is a straight segment: the one place
/// this layer reads the span's shape.
fn straight(i: usize, span: &Span) -> Result<(Vector3<f64>, Vector3<f64>), CollideError> {
    match *span {
        Span::Straight { exit, attachment } => Ok((exit, attachment)),
        _ => Err(CollideError::UnsupportedSpan { cable: i }),
    }
}

/// Cable `i`'s exit point when it does not move with the pose ([`Cable::fixed_exit`]): the
/// apex of its swept triangles.
fn fixed_exit(i: usize, cable: &Cable) -> Result<Vector3<f64>, CollideError> {
    cable
        .fixed_exit()
        .ok_or(CollideError::UnsupportedSpan { cable: i })
}

/// Cable `i` of `robot`, or [`CollideError::CableIndex`].
fn cable_at(robot: &Robot, i: usize) -> Result<&Cable, CollideError> {
    robot.cables.get(i).ok_or(CollideError::CableIndex {
        index: i,
        count: robot.cables.len(),
    })
}

/// The surface cable `i` sweeps while the platform moves from `from` to `to` with the
/// anchor fixed: the triangle `(a_i, B_i(S₀), B_i(S₁))` for a translation (exact), `k`
/// triangles with margin `‖b_i‖·(θ/k)²/8` for a rotation.
///
/// # Errors
/// As [`segment`].
///
/// # Example
/// ```
/// use cdpr_collide::{cable, ObstacleShape, SweepOptions};
/// use cdpr_model::{Pose, Scene};
/// use nalgebra::Vector3;
/// let scene = Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
/// let a = Pose::from_array([1.4, 0.75, 1.32, 0.0, 0.0, 0.0]);
/// let b = Pose::from_array([1.4, 1.115, 1.0, 0.0, 0.0, 0.0]);
/// let tri = cable::swept_by_platform(&scene.robot, 0, &a, &b, &SweepOptions::default()).unwrap();
/// assert!(tri.is_exact() && tri.pieces().len() == 1);
/// ```
pub fn swept_by_platform(
    robot: &Robot,
    i: usize,
    from: &Pose,
    to: &Pose,
    options: &SweepOptions,
) -> Result<SweptBody, CollideError> {
    check_pose(from)?;
    check_pose(to)?;
    let cable = cable_at(robot, i)?;
    let exit = fixed_exit(i, cable)?;
    if !crate::error::usable(&exit) {
        check_point(&format!("anchor of cable {i}"), &exit)?;
    }
    let angle = rotation_angle(from, to);
    let sub = subdivision(angle, cable.attachment.norm(), options);
    let mut pieces = Vec::with_capacity(sub.pieces);
    let mut b0 = cable.attachment_point(&from.position, &from.rotation());
    for k in 1..=sub.pieces {
        let b1 = if angle == 0.0 {
            cable.attachment_point(&to.position, &from.rotation())
        } else {
            let (p, r) = interpolate_rotation(from, to, k as f64 / sub.pieces as f64);
            cable.attachment_point(&p, &r)
        };
        pieces.push(Body::triangle(&exit, &b0, &b1)?);
        b0 = b1;
    }
    Ok(SweptBody::new(pieces, sub.margin))
}

/// The triangle `(a, a', B)` cable `i` sweeps while its anchor moves from its current
/// position to `new_anchor` with the platform still at `pose` (exact).
///
/// # Errors
/// As [`segment`], and for a NaN `new_anchor`.
///
/// # Example
/// ```
/// use cdpr_collide::cable;
/// use cdpr_model::{Pose, Scene};
/// use nalgebra::Vector3;
/// let scene = Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
/// let pose = Pose::from_array([1.0, 0.75, 1.2, 0.0, 0.0, 0.0]);
/// // Anchor 1 slides from (0, 0, 0) to (0.5, 0, 0): the triangle spans x ∈ [0, 0.9].
/// let tri = cable::swept_by_anchor(&scene.robot, 0, &pose, &Vector3::new(0.5, 0.0, 0.0)).unwrap();
/// let aabb = tri.aabb();
/// assert!(aabb.min.x == 0.0 && (aabb.max.x - 0.9).abs() < 1e-15);
/// ```
pub fn swept_by_anchor(
    robot: &Robot,
    i: usize,
    pose: &Pose,
    new_anchor: &Vector3<f64>,
) -> Result<Body, CollideError> {
    check_pose(pose)?;
    let cable = cable_at(robot, i)?;
    let (exit, b) = straight(i, &cable.span(&pose.position, &pose.rotation()))?;
    let moved = fixed_exit(i, &cable.with_anchor(*new_anchor))?;
    Body::triangle(&exit, &moved, &b)
}

/// The distance between two cables' segments.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CablePair {
    /// First cable's index.
    pub i: usize,
    /// Second cable's index (`> i`).
    pub j: usize,
    /// Their segments' distance and closest points.
    pub segments: SegmentDistance,
}

/// The distance between every pair of cables at `pose` (`i < j`, in order), m: the
/// segment–segment distance of [`segment_distance`].
///
/// # Errors
/// [`CollideError::NonFinitePose`].
///
/// # Example
/// ```
/// use cdpr_collide::cable;
/// use cdpr_model::{Pose, Scene};
/// let scene = Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
/// let pairs = cable::cable_pairs(&scene.robot, &Pose::from_array([1.0, 0.75, 1.0, 0.0, 0.0, 0.0])).unwrap();
/// assert_eq!(pairs.len(), 6);
/// // Cables 1 and 2 leave neighbouring corners 0.2 m apart and diverge.
/// assert!((pairs[0].segments.distance - 0.2).abs() < 1e-12);
/// ```
pub fn cable_pairs(robot: &Robot, pose: &Pose) -> Result<Vec<CablePair>, CollideError> {
    check_pose(pose)?;
    let rotation = pose.rotation();
    let ends = robot
        .cables
        .iter()
        .enumerate()
        .map(|(i, c)| straight(i, &c.span(&pose.position, &rotation)))
        .collect::<Result<Vec<_>, _>>()?;
    let m = robot.cables.len();
    let mut out = Vec::with_capacity(m * m.saturating_sub(1) / 2);
    for i in 0..m {
        for j in i + 1..m {
            let ((ei, bi), (ej, bj)) = (&ends[i], &ends[j]);
            let segments = segment_distance(ei, bi, ej, bj);
            out.push(CablePair { i, j, segments });
        }
    }
    Ok(out)
}

/// How much of the segment `[anchor, attachment]` runs through the platform's interior
/// at `pose`, m: the length of its part inside the box shrunk by `1e-9` m (slab clipping in
/// the platform frame). Zero means no interference: a cable tied to a corner and leaving
/// outward, or one grazing a face, gives 0.
///
/// # Errors
/// [`CollideError::NonFinitePose`], [`CollideError::NonFiniteInput`].
///
/// # Example
/// ```
/// use cdpr_collide::{cable, PlatformShape};
/// use cdpr_model::Pose;
/// use nalgebra::Vector3;
/// let p = PlatformShape::cuboid(Vector3::new(0.2, 0.2, 0.1)).unwrap();
/// let pose = Pose::from_array([0.0; 6]);
/// // Leaving the top corner upward and outward: no interference.
/// let corner = Vector3::new(0.1, 0.1, 0.05);
/// assert_eq!(cable::platform_interference(&p, &pose, &Vector3::new(1.0, 1.0, 1.0), &corner).unwrap(), 0.0);
/// // To an anchor below the far corner: it crosses the box along its diagonal.
/// let through = cable::platform_interference(&p, &pose, &Vector3::new(-0.9, -0.9, -0.45), &corner).unwrap();
/// assert!((through - (0.2f64 * 0.2 + 0.2 * 0.2 + 0.1 * 0.1).sqrt()).abs() < 1e-7);
/// ```
pub fn platform_interference(
    platform: &PlatformShape,
    pose: &Pose,
    anchor: &Vector3<f64>,
    attachment: &Vector3<f64>,
) -> Result<f64, CollideError> {
    check_pose(pose)?;
    check_point("anchor", anchor)?;
    check_point("attachment", attachment)?;
    let Some(h) = platform.half_extents() else {
        return Ok(0.0);
    };
    // In the frame of the box: the platform frame moved to the box's centre.
    let rt = pose.rotation().transpose();
    let a = rt * (attachment - pose.position) - platform.center();
    let b = rt * (anchor - pose.position) - platform.center();
    let d = b - a;
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for k in 0..3 {
        let lo = -h[k] + 1e-9;
        let hi = h[k] - 1e-9;
        if d[k].abs() < f64::MIN_POSITIVE {
            if a[k] <= lo || a[k] >= hi {
                return Ok(0.0);
            }
        } else {
            let (mut u, mut v) = ((lo - a[k]) / d[k], (hi - a[k]) / d[k]);
            if u > v {
                std::mem::swap(&mut u, &mut v);
            }
            t0 = t0.max(u);
            t1 = t1.min(v);
        }
    }
    Ok(if t1 > t0 { (t1 - t0) * d.norm() } else { 0.0 })
}

#[cfg(test)]
mod test {
    use super::*;
    use cdpr_model::Scene;

    #[test]
    fn a_cable_index_out_of_range_names_the_index_and_the_count() {
        let scene = Scene::from_json_str(include_str!("../../../fixtures/s1_paper.json")).unwrap();
        let (robot, pose) = (
            &scene.robot,
            Pose::from_array([1.0, 0.75, 1.2, 0.0, 0.0, 0.0]),
        );
        let out_of_range = CollideError::CableIndex { index: 4, count: 4 };
        assert_eq!(segment(robot, 4, &pose).unwrap_err(), out_of_range);
        let options = SweepOptions::default();
        assert_eq!(
            swept_by_platform(robot, 4, &pose, &pose, &options).unwrap_err(),
            out_of_range
        );
        let anchor = Vector3::zeros();
        let err = swept_by_anchor(robot, 4, &pose, &anchor).unwrap_err();
        assert_eq!(err, out_of_range);
        assert_eq!(
            err.to_string(),
            "cable index 4 is out of range: the robot has 4 cables"
        );
        // The last cable is in range.
        assert!(segment(robot, 3, &pose).is_ok());
    }
}
