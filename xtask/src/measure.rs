//! What the scenarios measure along paths: the platform's and a cable's distance to the
//! nearest obstacle at a pose, and a value sampled by arc length along a polyline.

use cdpr_collide::{CollideError, Collider, cable};
use cdpr_model::{Pose, Robot};
use nalgebra::Vector3;

/// The platform's exact distance to the nearest obstacle at `pose`, m (`+∞` without
/// obstacles).
///
/// # Errors
/// A pose that cannot be placed (non-finite): an error, never a distance, so that it
/// cannot read as "clear".
pub fn platform_clearance(collider: &Collider, pose: &Pose) -> Result<f64, CollideError> {
    Ok(collider
        .platform(pose)?
        .map_or(f64::INFINITY, |n| n.distance()))
}

/// Cable `i`'s distance to the nearest obstacle at `pose`, m (`+∞` without obstacles).
///
/// # Errors
/// A pose that cannot be placed, a cable index out of range or a degenerate cable: an
/// error, never a distance.
pub fn cable_distance(
    collider: &Collider,
    robot: &Robot,
    i: usize,
    pose: &Pose,
) -> Result<f64, CollideError> {
    let body = cable::segment(robot, i, pose)?;
    Ok(collider
        .obstacles
        .nearest(&body)
        .map_or(f64::INFINITY, |n| n.distance()))
}

/// Arc length and a value sampled every `step` metres along `points` (each piece cut into
/// `⌈length / step⌉` equal parts), the last point included.
///
/// # Errors
/// The first error of `f`.
pub fn along<F, E>(points: &[Vector3<f64>], step: f64, f: F) -> Result<Vec<(f64, f64)>, E>
where
    F: Fn(&Vector3<f64>) -> Result<f64, E>,
{
    let mut out = Vec::new();
    let mut s0 = 0.0;
    for w in points.windows(2) {
        let l = (w[1] - w[0]).norm();
        let n = ((l / step).ceil() as usize).max(1);
        for i in 0..n {
            let t = i as f64 / n as f64;
            out.push((s0 + t * l, f(&w[0].lerp(&w[1], t))?));
        }
        s0 += l;
    }
    if let Some(last) = points.last() {
        out.push((s0, f(last)?));
    }
    Ok(out)
}

/// The least value of a sampled series (`+∞` when empty).
pub fn least(samples: &[(f64, f64)]) -> f64 {
    samples.iter().map(|p| p.1).fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn along_samples_every_piece_by_arc_length() {
        // Two pieces of 1 m and 0.5 m at a 0.4 m step: 3 + 2 samples, then the end.
        let points = [Vector3::zeros(), Vector3::x(), Vector3::new(1.0, 0.5, 0.0)];
        let s = along(&points, 0.4, |p| Ok::<_, ()>(p.y)).unwrap();
        let arc: Vec<f64> = s.iter().map(|p| p.0).collect();
        let expected = [0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0, 1.25, 1.5];
        assert_eq!(arc.len(), expected.len());
        assert!(
            arc.iter().zip(expected).all(|(a, e)| (a - e).abs() < 1e-15),
            "{arc:?}"
        );
        assert_eq!(least(&s), 0.0);
        assert_eq!(s.last(), Some(&(1.5, 0.5)));
        // The first error stops the sampling and is returned.
        let failing = along(&points, 0.4, |p| if p.x < 0.5 { Ok(p.x) } else { Err(p.x) });
        assert_eq!(failing, Err(2.0 / 3.0));
    }

    #[test]
    fn a_pose_that_cannot_be_placed_is_an_error_not_a_clearance() {
        let root = crate::tidy::repo_root();
        let file = cdpr_scene::SceneFile::from_file(&root.join("fixtures/s1_reconfigurable.json"))
            .unwrap();
        let scene = &file.scene;
        let collider = Collider::from_scene(scene).unwrap();
        let good = Pose::from_array([1.4, 0.75, 1.32, 0.0, 0.0, 0.0]);
        let bad = Pose::from_array([f64::NAN, 0.75, 1.32, 0.0, 0.0, 0.0]);
        let d = platform_clearance(&collider, &good).unwrap();
        assert!(d.is_finite() && d > 0.0, "{d}");
        let c = cable_distance(&collider, &scene.robot, 0, &good).unwrap();
        assert!(c.is_finite(), "{c}");
        assert!(platform_clearance(&collider, &bad).is_err());
        assert!(cable_distance(&collider, &scene.robot, 0, &bad).is_err());
        let cables = scene.robot.cables.len();
        assert!(cable_distance(&collider, &scene.robot, cables, &good).is_err());
    }
}
