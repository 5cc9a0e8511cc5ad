//! The penetration depth searched directly on the support functions, for the overlaps EPA
//! misses: when it fails (a flat overlap) or reports a deep overlap as a touch.

use super::Separation;
use crate::convert::{na, vec};
use nalgebra::Vector3;
use parry3d_f64::math::{Pose as Iso, Vector};
use parry3d_f64::shape::SupportMap;

/// GJK/EPA distances within this of zero (m) are checked for a hidden overlap.
pub(super) const AMBIGUOUS: f64 = 1e-9;

/// The depth along `n`, `o(n) = h_obs(n) + h_body(−n)`, is the translation along `n` that
/// separates the shapes, and the depth is `min_{‖n‖=1} o(n)`. Seeds (the axes, the
/// diagonals, the centre-to-centre direction, the hint) are refined by a pattern search on
/// the sphere. The result is the negated depth found (never less deep than the truth).
pub(super) fn search(
    g1: &dyn SupportMap,
    pos1: &Iso,
    g2: &dyn SupportMap,
    pos2: &Iso,
    hint: Option<Vector3<f64>>,
) -> Separation {
    let overlap = |n: Vector| g2.support_point(pos2, n).dot(n) - g1.support_point(pos1, -n).dot(n);
    let c1 = g1.support_point(pos1, Vector::X) + g1.support_point(pos1, -Vector::X);
    let c2 = g2.support_point(pos2, Vector::X) + g2.support_point(pos2, -Vector::X);
    let mut seeds = Vec::with_capacity(30);
    for x in [-1.0, 0.0, 1.0] {
        for y in [-1.0, 0.0, 1.0] {
            for z in [-1.0, 0.0, 1.0] {
                if let Some(n) = Vector::new(x, y, z).try_normalize() {
                    seeds.push(n);
                }
            }
        }
    }
    seeds.extend((c1 - c2).try_normalize());
    if let Some(h) = hint {
        seeds.push(vec(&h));
        seeds.push(-vec(&h));
    }
    let (mut depth, mut n) = seeds
        .iter()
        .map(|&n| (overlap(n), n))
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .unwrap_or((0.0, Vector::Z));
    let mut step = 0.3;
    for _ in 0..60 {
        let (t1, t2) = n.any_orthonormal_pair();
        let mut improved = false;
        for t in [t1, -t1, t2, -t2] {
            if let Some(m) = (n + t * step).try_normalize() {
                let o = overlap(m);
                if o < depth {
                    (depth, n, improved) = (o, m, true);
                }
            }
        }
        if !improved {
            step *= 0.5;
            if step < 1e-10 {
                break;
            }
        }
    }
    Separation {
        distance: -depth,
        body_point: na(g1.support_point(pos1, -n)),
        obstacle_point: na(g2.support_point(pos2, n)),
        normal: na(n),
    }
}

#[cfg(test)]
mod test {
    use super::*;
    use crate::{Body, ObstacleShape};
    use parry3d_f64::shape::Cuboid;

    #[test]
    fn the_search_finds_the_depth_of_two_overlapping_boxes() {
        // Unit cubes 0.9 m apart along x overlap by 0.1 m; along y and z by 1 m.
        let cube = Cuboid::new(Vector::splat(0.5));
        let at = |x: f64| Iso::from_parts(Vector::new(x, 0.0, 0.0), Default::default());
        let s = search(&cube, &at(0.0), &cube, &at(0.9), None);
        assert!((s.distance + 0.1).abs() < 1e-12, "{}", s.distance);
        assert!((s.normal - Vector3::new(-1.0, 0.0, 0.0)).norm() < 1e-12);
    }

    #[test]
    fn flat_overlap_falls_back_to_a_negative_estimate() {
        // A triangle through the centre of a sphere: EPA may fail on the flat overlap, but
        // the answer must be clearly negative either way.
        let s = ObstacleShape::sphere(Vector3::zeros(), 0.5).unwrap();
        let t = Body::triangle(
            &Vector3::new(-1.0, -1.0, 0.0),
            &Vector3::new(1.0, -1.0, 0.0),
            &Vector3::new(0.0, 1.0, 0.0),
        )
        .unwrap();
        assert!(s.signed_distance(&t).distance <= -0.5 + 1e-9);
    }
}
