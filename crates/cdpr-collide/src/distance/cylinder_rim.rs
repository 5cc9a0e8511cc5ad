//! The distance to a cylinder's rim circle `c(φ) = (r cos φ, ±h, r sin φ)` (cylinder
//! frame): alternate the nearest rim point to a body point (closed form) and the nearest
//! body point to a rim point (GJK, exact on polytopes) — two rounds for a body vertex —
//! and, for an edge or a face facing the rim, where alternation converges slowly, solve
//! `f'(φ) = 0` for `f(φ) = dist(body, c(φ))` by the secant method. Every `f(φ)` is the
//! length of a body–cylinder pair, so no result undercuts the true distance.

use super::cylinder::certify;
use super::{Separation, gjk};
use crate::convert::vec;
use parry3d_f64::math::{Pose as Iso, Vector};
use parry3d_f64::shape::{Cylinder, SupportMap};

/// The rim point nearest to the world point `p`, on the rim at height `y` (`±h`), and its
/// angle `φ`.
fn nearest_rim_point(cyl: &Cylinder, pose: &Iso, y: f64, p: Vector) -> (f64, Vector) {
    let l = pose.inverse_transform_point(p);
    let phi = l.z.atan2(l.x);
    let r = cyl.radius;
    (phi, *pose * Vector::new(r * phi.cos(), y, r * phi.sin()))
}

/// Before GJK, from `to_axis`, the body's pair with the cylinder's axis segment (longer
/// than the radius): alternation from its body point on the rim at the end its axis point
/// lies nearer, then the secant method; the first pair [`certify`] accepts.
pub(super) fn from_axis_pair(
    cyl: &Cylinder,
    pose: &Iso,
    g1: &dyn SupportMap,
    pos1: &Iso,
    to_axis: &Separation,
) -> Option<Separation> {
    let end = pose.inverse_transform_point(vec(&to_axis.obstacle_point)).y;
    let y = cyl.half_height.copysign(end);
    let mut p = vec(&to_axis.body_point);
    let mut phi = 0.0;
    for _ in 0..3 {
        let (angle, c) = nearest_rim_point(cyl, pose, y, p);
        phi = angle;
        let pair = gjk::separated_from_point(g1, pos1, c)?;
        if pair.distance <= 0.0 {
            return None;
        }
        p = vec(&pair.body_point);
        if let Some(done) = certify(cyl, pose, g1, pos1, &pair) {
            return Some(done);
        }
    }
    // An edge or a face facing the rim: alternation converges slowly; solve for φ.
    secant(cyl, pose, g1, pos1, y, phi).and_then(|pair| certify(cyl, pose, g1, pos1, &pair))
}

/// After GJK, whose witness `gjk` lies near a rim: alternation from GJK's body point until
/// it stops moving, else the secant method from the witness's angle; kept only if it
/// improves on GJK's distance.
pub(super) fn polish(
    cyl: &Cylinder,
    pose: &Iso,
    g1: &dyn SupportMap,
    pos1: &Iso,
    gjk: &Separation,
) -> Option<Separation> {
    let (h, r) = (cyl.half_height, cyl.radius);
    let w = pose.inverse_transform_point(vec(&gjk.obstacle_point));
    let radial = (w.x * w.x + w.z * w.z).sqrt();
    // GJK's witness is a convex combination of rim points: slightly inside the rim.
    if radial < r * (1.0 - 1e-3) || w.y.abs() < h - 1e-3 * r {
        return None;
    }
    let y = h.copysign(w.y);
    let tol = 1e-12 * (1.0 + gjk.distance);
    let mut p = vec(&gjk.body_point);
    for _ in 0..3 {
        let (_, c) = nearest_rim_point(cyl, pose, y, p);
        let s = gjk::separated_from_point(g1, pos1, c)?;
        let moved = (vec(&s.body_point) - p).length();
        p = vec(&s.body_point);
        if moved <= 1e-14 * (1.0 + r) {
            return (s.distance > 0.0 && s.distance <= gjk.distance + tol).then_some(s);
        }
    }
    let best = secant(cyl, pose, g1, pos1, y, w.z.atan2(w.x))?;
    (best.distance <= gjk.distance + tol).then_some(best)
}

/// The secant method on `f'(φ) = u·c'(φ)` (`u` the unit offset from the body) for
/// `min_φ dist(body, c(φ))` over the rim at height `y` (`±h`), from `phi_start`; the best
/// pair seen.
fn secant(
    cyl: &Cylinder,
    pose: &Iso,
    g1: &dyn SupportMap,
    pos1: &Iso,
    y: f64,
    phi_start: f64,
) -> Option<Separation> {
    let r = cyl.radius;
    let rim = |phi: f64| Vector::new(r * phi.cos(), y, r * phi.sin());
    // (f, f', separation) at φ.
    let eval = |phi: f64| -> Option<(f64, f64, Separation)> {
        let s = gjk::separated_from_point(g1, pos1, *pose * rim(phi))?;
        if s.distance <= 0.0 {
            return None;
        }
        let tangent = pose.rotation * Vector::new(-r * phi.sin(), 0.0, r * phi.cos());
        // `s.normal` points from the rim point towards the body; u = −normal.
        Some((s.distance, -vec(&s.normal).dot(tangent), s))
    };
    let mut phi0 = phi_start;
    let (_, mut g0, mut best) = eval(phi0)?;
    let mut phi1 = phi0 + 1e-4;
    for _ in 0..16 {
        let (f1, g1v, s1) = eval(phi1)?;
        if f1 < best.distance {
            best = s1;
        }
        if (g1v - g0).abs() < f64::MIN_POSITIVE {
            break;
        }
        let phi2 = phi1 - g1v * (phi1 - phi0) / (g1v - g0);
        if !phi2.is_finite() || (phi2 - phi1).abs() < 1e-14 {
            break;
        }
        (phi0, g0, phi1) = (phi1, g1v, phi2);
    }
    Some(best)
}
