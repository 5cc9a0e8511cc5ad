//! Exact distances to a cylinder where parry's curved GJK is slow or loose (it stops
//! within a relative `4.7e-8` on the side, later still at the rim): the closed forms for
//! the side and the caps before GJK, the certificate that accepts a pair, and the cap
//! check after GJK. The rim has its own solvers in [`super::cylinder_rim`].

use super::{Separation, cylinder_rim, gjk};
use crate::body::SegmentCore;
use crate::convert::{na, vec};
use parry3d_f64::math::{Pose as Iso, Vector};
use parry3d_f64::shape::{Cylinder, SupportMap};

/// A body–cylinder pair is accepted when its certified bounds are this close (m); the
/// lower bound is reported.
pub(super) const CERTIFIED_GAP: f64 = 1e-10;

/// The pair, reported at its certified lower bound, when the gap of both shapes'
/// projections on the pair's direction `u` (body to obstacle),
/// `min_{x ∈ cylinder} u·x − max_{x ∈ body} u·x`, a lower bound on the distance, is within
/// [`CERTIFIED_GAP`] of the pair's length, an upper one.
pub(super) fn certify(
    cyl: &Cylinder,
    pose: &Iso,
    g1: &dyn SupportMap,
    pos1: &Iso,
    pair: &Separation,
) -> Option<Separation> {
    let u = -vec(&pair.normal);
    let lower = cyl.support_point(pose, -u).dot(u) - g1.support_point(pos1, u).dot(u);
    (pair.distance - lower <= CERTIFIED_GAP).then_some(Separation {
        distance: lower.min(pair.distance),
        ..*pair
    })
}

/// The distance to a cylinder without its curved GJK: exact when the closest points lie on
/// its side or (for the body's lowest point) on a cap, certified to [`CERTIFIED_GAP`] at a
/// rim; `None` otherwise.
pub(super) fn side_or_cap(
    cyl: &Cylinder,
    pose: &Iso,
    g1: &dyn SupportMap,
    pos1: &Iso,
) -> Option<Separation> {
    let (h, r) = (cyl.half_height, cyl.radius);
    // Side: the cylinder lies in the capsule of its axis, so dist(body, axis) − r is a lower
    // bound; it is attained when the offset from the nearest axis point is normal to the
    // axis (then the point at radius r along it belongs to the cylinder).
    let axis = SegmentCore {
        a: Vector::new(0.0, -h, 0.0),
        b: Vector::new(0.0, h, 0.0),
    };
    let to_axis = gjk::separated(g1, pos1, &axis, pose);
    if let Some(s) = to_axis {
        // The offset from the axis point must be normal to the axis (an interior axis
        // point, or an end point with a radial offset: then the rim point is the answer).
        let axial = (pose.rotation * Vector::Y).dot(vec(&s.normal));
        let d = s.distance - r;
        if s.distance > r && axial.abs() <= 1e-12 {
            return Some(Separation {
                distance: d,
                body_point: s.body_point,
                obstacle_point: s.obstacle_point + s.normal * r,
                normal: s.normal,
            });
        }
    }
    // Caps: the height above the cap plane is a lower bound (the cylinder lies below it),
    // attained when the body's lowest point projects onto the cap's disk.
    for sign in [1.0, -1.0] {
        let up = pose.rotation * Vector::new(0.0, sign, 0.0);
        let low = g1.support_point(pos1, -up);
        let local = pose.inverse_transform_point(low);
        let d = local.y * sign - h;
        if d > 0.0 && local.x * local.x + local.z * local.z <= r * r {
            return Some(Separation {
                distance: d,
                body_point: na(low),
                obstacle_point: na(*pose * Vector::new(local.x, sign * h, local.z)),
                normal: na(up),
            });
        }
    }
    // Rim: from the body point nearest to the axis.
    let s = to_axis.filter(|s| s.distance > r)?;
    cylinder_rim::from_axis_pair(cyl, pose, g1, pos1, &s)
}

/// After GJK: exact where the closest points lie on a cap (a face parallel to it, judged
/// from GJK's witness) or on the rim; `None` when GJK is already exact or no case applies.
pub(super) fn polish(
    cyl: &Cylinder,
    pose: &Iso,
    g1: &dyn SupportMap,
    pos1: &Iso,
    gjk: &Separation,
) -> Option<Separation> {
    let h = cyl.half_height;
    let r = cyl.radius;
    let tol = 1e-12 * (1.0 + gjk.distance);
    // Already exact? Within 1e-10 m, report the lower bound: conservative, and exact
    // enough for anyone.
    if let Some(certified) = certify(cyl, pose, g1, pos1, gjk) {
        return Some(certified);
    }
    // Which feature GJK's witness (a convex combination of surface points) lies near.
    let w = pose.inverse_transform_point(vec(&gjk.obstacle_point));
    let radial = (w.x * w.x + w.z * w.z).sqrt();
    let near_side = radial >= r * (1.0 - 1e-3);
    let near_cap = w.y.abs() >= h - 1e-3 * r;
    // Caps: the height above the cap plane is a lower bound, attained by a lowest body point
    // whose projection falls on the cap.
    for sign in [1.0, -1.0] {
        if !near_cap || sign * w.y < 0.0 {
            continue;
        }
        let up = pose.rotation * Vector::new(0.0, sign, 0.0);
        let low = g1.support_point(pos1, -up);
        let d = (low - pose.translation).dot(up) - h;
        if d <= 0.0 || d > gjk.distance + tol {
            continue;
        }
        for candidate in [vec(&gjk.body_point), low] {
            let local = pose.inverse_transform_point(candidate);
            let radial = (local.x * local.x + local.z * local.z).sqrt();
            if radial <= r && (local.y * sign - h - d).abs() <= tol {
                let on_cap = Vector::new(local.x, sign * h, local.z);
                return Some(Separation {
                    distance: d,
                    body_point: na(candidate),
                    obstacle_point: na(*pose * on_cap),
                    normal: na(up),
                });
            }
        }
    }
    if near_side && near_cap {
        cylinder_rim::polish(cyl, pose, g1, pos1, gjk)
    } else {
        None
    }
}
