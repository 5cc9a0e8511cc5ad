//! What the scenarios measure along paths: the platform's and a cable's distance to the
//! nearest obstacle at a pose, and a value sampled by arc length along a polyline.

use cdpr_collide::{Collider, cable};
use cdpr_model::{Pose, Robot};
use nalgebra::Vector3;

/// The platform's exact distance to the nearest obstacle at `pose`, m (`+∞` without
/// obstacles or for a pose that cannot be placed).
pub fn platform_clearance(collider: &Collider, pose: &Pose) -> f64 {
    collider
        .platform(pose)
        .ok()
        .flatten()
        .map_or(f64::INFINITY, |n| n.distance())
}

/// Cable `i`'s distance to the nearest obstacle at `pose`, m (`+∞` without obstacles or
/// for a pose that cannot be placed).
pub fn cable_distance(collider: &Collider, robot: &Robot, i: usize, pose: &Pose) -> f64 {
    cable::segment(robot, i, pose)
        .ok()
        .and_then(|b| collider.obstacles.nearest(&b))
        .map_or(f64::INFINITY, |n| n.distance())
}

/// Arc length and a value sampled every `step` metres along `points` (each piece cut into
/// `⌈length / step⌉` equal parts), the last point included.
pub fn along<F: Fn(&Vector3<f64>) -> f64>(
    points: &[Vector3<f64>],
    step: f64,
    f: F,
) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut s0 = 0.0;
    for w in points.windows(2) {
        let l = (w[1] - w[0]).norm();
        let n = ((l / step).ceil() as usize).max(1);
        for i in 0..n {
            let t = i as f64 / n as f64;
            out.push((s0 + t * l, f(&w[0].lerp(&w[1], t))));
        }
        s0 += l;
    }
    if let Some(last) = points.last() {
        out.push((s0, f(last)));
    }
    out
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
        let s = along(&points, 0.4, |p| p.y);
        let arc: Vec<f64> = s.iter().map(|p| p.0).collect();
        let expected = [0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0, 1.25, 1.5];
        assert_eq!(arc.len(), expected.len());
        assert!(
            arc.iter().zip(expected).all(|(a, e)| (a - e).abs() < 1e-15),
            "{arc:?}"
        );
        assert_eq!(least(&s), 0.0);
        assert_eq!(s.last(), Some(&(1.5, 0.5)));
    }
}
