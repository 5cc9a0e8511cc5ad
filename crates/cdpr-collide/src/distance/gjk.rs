//! GJK and EPA between two support maps, through parry3d's implementation: the separation
//! of shapes that are apart (GJK alone), whether they come closer than a margin (GJK with
//! that margin, exiting early), or with the penetration depth when they overlap (GJK, then
//! EPA).

use super::Separation;
use crate::body::SegmentCore;
use crate::convert::na;
use parry3d_f64::math::{Pose as Iso, Vector};
use parry3d_f64::query::details::contact_support_map_support_map;
use parry3d_f64::query::gjk::{self, CsoPoint, GJKResult, VoronoiSimplex};
use parry3d_f64::shape::SupportMap;

/// GJK only (no EPA): the separation when the shapes are apart, `None` when they touch or
/// overlap.
pub(super) fn separated(
    g1: &dyn SupportMap,
    pos1: &Iso,
    g2: &dyn SupportMap,
    pos2: &Iso,
) -> Option<Separation> {
    let pos12 = pos1.inv_mul(pos2);
    let dir = pos12.translation.try_normalize().unwrap_or(Vector::X);
    let mut simplex = VoronoiSimplex::new();
    simplex.reset(CsoPoint::from_shapes(&pos12, g1, g2, dir));
    match gjk::closest_points(&pos12, g1, g2, f64::MAX, true, &mut simplex) {
        GJKResult::ClosestPoints(p1, p2, _) => {
            let (p1, p2) = (*pos1 * p1, *pos1 * p2);
            let (normal, distance) = (p1 - p2).normalize_and_length();
            (distance > 0.0 && distance.is_finite()).then(|| Separation {
                distance,
                body_point: na(p1),
                obstacle_point: na(p2),
                normal: na(normal),
            })
        }
        _ => None,
    }
}

/// [`separated`] from the body to the world point `c`: the nearest body point to `c`.
pub(super) fn separated_from_point(
    g1: &dyn SupportMap,
    pos1: &Iso,
    c: Vector,
) -> Option<Separation> {
    separated(g1, pos1, &SegmentCore { a: c, b: c }, &Iso::IDENTITY)
}

/// Whether the shapes' distance is below `margin` (> 0, finite), answered by GJK with that
/// margin: `Some(true)` for an overlap or a pair of points closer than `margin − 10⁻⁹`,
/// `Some(false)` for a gap beyond it, `None` within 10⁻⁹ m of it (undecided).
pub(super) fn closer_than(
    g1: &dyn SupportMap,
    pos1: &Iso,
    g2: &dyn SupportMap,
    pos2: &Iso,
    margin: f64,
) -> Option<bool> {
    let pos12 = pos1.inv_mul(pos2);
    let mut simplex = VoronoiSimplex::new();
    let dir = -pos12.translation;
    simplex.reset(CsoPoint::from_shapes(
        &pos12,
        g1,
        g2,
        dir.try_normalize().unwrap_or(Vector::X),
    ));
    match gjk::closest_points(&pos12, g1, g2, margin + 1e-9, true, &mut simplex) {
        GJKResult::Intersection => Some(true),
        GJKResult::NoIntersection(_) => Some(false),
        // Points on both shapes (in the first shape's frame): their gap bounds the
        // distance from above.
        GJKResult::ClosestPoints(p1, p2, _) if (p2 - p1).length() < margin - 1e-9 => Some(true),
        _ => None,
    }
}

/// GJK, falling back to EPA when the shapes overlap; `None` when EPA fails (flat overlap).
pub(super) fn with_epa(
    g1: &dyn SupportMap,
    pos1: &Iso,
    g2: &dyn SupportMap,
    pos2: &Iso,
) -> Option<Separation> {
    let pos12 = pos1.inv_mul(pos2);
    let c = contact_support_map_support_map(&pos12, g1, g2, f64::MAX)?;
    let p1 = *pos1 * c.point1;
    let p2 = *pos2 * c.point2;
    let n1 = pos1.rotation * c.normal1;
    let gap = p1 - p2;
    let normal = if c.dist > 0.0 {
        gap.try_normalize().unwrap_or(-n1)
    } else {
        -n1
    };
    let normal = normal.try_normalize()?;
    if !c.dist.is_finite() {
        return None;
    }
    Some(Separation {
        distance: c.dist,
        body_point: na(p1),
        obstacle_point: na(p2),
        normal: na(normal),
    })
}
