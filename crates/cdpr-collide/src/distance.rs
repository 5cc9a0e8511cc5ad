//! Signed distances between a [`Body`] and an [`ObstacleShape`], with the closest points
//! and the unit direction away from the obstacle (the gradient the APF needs), and the
//! exact segment–segment distance (cable–cable).
//!
//! - Separated shapes: GJK (parry3d's `contact_support_map_support_map`) gives the
//!   distance and the witness points — exact for polytopes. Spheres and capsules are a
//!   point or a segment grown by a radius, so they are polytope queries too.
//! - Overlapping shapes: EPA gives the penetration depth `p`, reported as `−p`. When GJK
//!   or EPA report a deep overlap as a touch (distance 0) or EPA fails (a flat overlap),
//!   the depth `min_{‖n‖=1} h_obs(n) + h_body(−n)` is searched directly (seeded pattern
//!   search; never less deep than the truth). EPA depths on a cylinder are approximate
//!   (1e-6 … 1e-3 m); a point inside a cylinder or a box uses parry's exact projection.
//! - Cylinders: parry's GJK stops within a relative `4.7e-8` of the distance on the
//!   curved side and slower still at the rim, so the cylinder is handled first without
//!   it: **side** — `dist(body, axis segment) − r` when the offset is normal to the axis
//!   (a lower bound everywhere, attained then; exact); **cap** — the lowest body point's
//!   height above the cap plane when it projects onto the disk (exact); **rim** —
//!   alternate the nearest rim point (closed form) and the nearest body point until the
//!   projections on the offset certify the pair within `1e-10` m, reporting the lower
//!   bound. Only when all three fail does parry's cylinder GJK run, followed by the same
//!   certificate, a cap check on its witness and a secant search along the rim.

use crate::body::{Body, SegmentCore};
use crate::convert::{na, vec};
use crate::obstacle::{Kind, ObstacleShape};
use nalgebra::Vector3;
use parry3d_f64::math::{Pose as Iso, Vector};
use parry3d_f64::query::PointQuery;
use parry3d_f64::query::details::contact_support_map_support_map;
use parry3d_f64::query::gjk::{self, CsoPoint, GJKResult, VoronoiSimplex};
use parry3d_f64::shape::{Cylinder, SupportMap};

/// The result of a distance query between a body and an obstacle (metres).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Separation {
    /// Signed distance: the gap when separated, minus the penetration depth when they
    /// overlap, m.
    pub distance: f64,
    /// The point of the body nearest to the obstacle (deepest when overlapping), world, m.
    pub body_point: Vector3<f64>,
    /// The point of the obstacle nearest to the body, world, m.
    pub obstacle_point: Vector3<f64>,
    /// Unit vector pointing away from the obstacle: translating the body by `ε·normal`
    /// changes the distance by `+ε` to first order (`∇ρ` of \[P1\]'s potential field).
    pub normal: Vector3<f64>,
}

impl ObstacleShape {
    /// The signed distance from `body` to this obstacle, with closest points and the
    /// direction away from the obstacle.
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{Body, ObstacleShape};
    /// use nalgebra::{Matrix3, Vector3};
    /// let cyl = ObstacleShape::cylinder(Vector3::new(0.5, 0.75, 0.5), Vector3::new(1.5, 0.75, 0.5), 0.25).unwrap();
    /// // The S1 platform box, 0.2 × 0.2 × 0.1 m, 0.1 m below the cylinder.
    /// let platform = Body::cuboid(&Vector3::new(1.0, 0.75, 0.9), &Vector3::new(0.1, 0.1, 0.05), &Matrix3::identity()).unwrap();
    /// let s = cyl.signed_distance(&platform);
    /// assert!((s.distance - 0.1).abs() < 1e-12);
    /// assert!((s.normal - Vector3::z()).norm() < 1e-9);
    /// // Pushed 0.03 m into it: −0.03.
    /// let inside = Body::cuboid(&Vector3::new(1.0, 0.75, 0.77), &Vector3::new(0.1, 0.1, 0.05), &Matrix3::identity()).unwrap();
    /// assert!((cyl.signed_distance(&inside).distance + 0.03).abs() < 1e-6);
    /// ```
    pub fn signed_distance(&self, body: &Body) -> Separation {
        let (sm_body, pose_body) = body.support_map();
        let (sm_obs, radius) = self.support_map();
        let exact_point = self.analytic(body);
        let measured = exact_point.or_else(|| gjk_epa(sm_body, &pose_body, sm_obs, &self.pose));
        let mut sep = match measured {
            // GJK/EPA sometimes report a deep overlap as a touch (distance 0, e.g. a cable
            // through a cylinder): search the penetration depth directly then.
            Some(s) if s.distance.abs() <= AMBIGUOUS => {
                let e = support_estimate(sm_body, &pose_body, sm_obs, &self.pose, Some(s.normal));
                if e.distance < -AMBIGUOUS { e } else { s }
            }
            Some(s) => s,
            None => support_estimate(sm_body, &pose_body, sm_obs, &self.pose, None),
        };
        if let (Kind::Cylinder(cyl), None) = (&self.kind, exact_point) {
            if sep.distance > 0.0 {
                if let Some(better) = polish_cylinder(cyl, &self.pose, sm_body, &pose_body, &sep) {
                    sep = better;
                }
            }
        }
        if radius > 0.0 {
            sep.distance -= radius;
            sep.obstacle_point += sep.normal * radius;
        }
        let grown = body.radius();
        if grown > 0.0 {
            sep.distance -= grown;
            sep.body_point -= sep.normal * grown;
        }
        sep
    }
}

impl ObstacleShape {
    /// Whether `body` comes closer than `limit` (m) to this obstacle:
    /// `signed_distance(body).distance < limit`, but answered by GJK with a margin where it
    /// can be — an overlap or a gap beyond `limit` ends GJK early, without EPA's
    /// penetration depth or the closest points — so a rejected motion costs about as much
    /// as an accepted one, and so do closest points found nearer than `limit`; a point, or a
    /// cylinder's side or cap, is answered in closed form first. Only a gap within 10⁻⁹ m
    /// of `limit`, or `limit + radii ≤ 0`, goes to [`ObstacleShape::signed_distance`].
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{Body, ObstacleShape};
    /// use nalgebra::{Matrix3, Vector3};
    /// let cyl = ObstacleShape::cylinder(Vector3::new(0.5, 0.75, 0.5), Vector3::new(1.5, 0.75, 0.5), 0.25).unwrap();
    /// // The S1 platform box 0.1 m below the cylinder.
    /// let platform = Body::cuboid(&Vector3::new(1.0, 0.75, 0.9), &Vector3::new(0.1, 0.1, 0.05), &Matrix3::identity()).unwrap();
    /// assert!(cyl.is_closer_than(&platform, 0.11));
    /// assert!(!cyl.is_closer_than(&platform, 0.09));
    /// ```
    pub fn is_closer_than(&self, body: &Body, limit: f64) -> bool {
        let (sm_body, pose_body) = body.support_map();
        let (sm_obs, radius) = self.support_map();
        // The cores' distance is the signed distance plus both radii.
        let margin = limit + radius + body.radius();
        // A point, or a cylinder's side or cap: exact in closed form, and cheaper than GJK
        // on the curved support map near the margin.
        if let Some(core) = self.analytic(body) {
            return core.distance < margin;
        }
        if margin > 0.0 && margin.is_finite() {
            let pos12 = pose_body.inv_mul(&self.pose);
            let mut simplex = VoronoiSimplex::new();
            let dir = -pos12.translation;
            simplex.reset(CsoPoint::from_shapes(
                &pos12,
                sm_body,
                sm_obs,
                dir.try_normalize().unwrap_or(Vector::X),
            ));
            match gjk::closest_points(&pos12, sm_body, sm_obs, margin + 1e-9, true, &mut simplex) {
                GJKResult::Intersection => return true,
                GJKResult::NoIntersection(_) => return false,
                // Points on both shapes (in the body's frame): their gap bounds the
                // distance from above.
                GJKResult::ClosestPoints(p1, p2, _) if (p2 - p1).length() < margin - 1e-9 => {
                    return true;
                }
                _ => {}
            }
        }
        self.signed_distance(body).distance < limit
    }

    /// The cores' separation in closed form where there is one (a point against a box or
    /// a cylinder; a body against a cylinder's side or cap), before the radii.
    fn analytic(&self, body: &Body) -> Option<Separation> {
        body.single_point()
            .and_then(|p| self.point_projection(p))
            .or_else(|| match &self.kind {
                Kind::Cylinder(c) => {
                    let (sm_body, pose_body) = body.support_map();
                    cylinder_side_or_cap(c, &self.pose, sm_body, &pose_body)
                }
                _ => None,
            })
    }

    /// A point against a cylinder or a box: parry's exact point projection, inside too.
    fn point_projection(&self, p: Vector) -> Option<Separation> {
        let local = self.pose.inverse_transform_point(p);
        let proj = match &self.kind {
            Kind::Cylinder(c) => c.project_local_point(local, false),
            Kind::Cuboid(c) => c.project_local_point(local, false),
            _ => return None,
        };
        let on_surface = self.pose * proj.point;
        let (dir, len) = (p - on_surface).normalize_and_length();
        if len < 1e-15 {
            return None;
        }
        let (distance, normal) = if proj.is_inside {
            (-len, -dir)
        } else {
            (len, dir)
        };
        Some(Separation {
            distance,
            body_point: na(p),
            obstacle_point: na(on_surface),
            normal: na(normal),
        })
    }
}

/// GJK only (no EPA): the separation when the shapes are apart, `None` when they touch or
/// overlap.
fn gjk_separated(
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

/// GJK, falling back to EPA when the shapes overlap; `None` when EPA fails (flat overlap).
fn gjk_epa(g1: &dyn SupportMap, pos1: &Iso, g2: &dyn SupportMap, pos2: &Iso) -> Option<Separation> {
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

/// GJK/EPA distances within this of zero (m) are checked for a hidden overlap.
const AMBIGUOUS: f64 = 1e-9;

/// The penetration depth searched directly, for when EPA fails or reports a touch: the
/// depth along `n`, `o(n) = h_obs(n) + h_body(−n)`, is the translation along `n` that
/// separates the shapes, and the depth is `min_{‖n‖=1} o(n)`. Seeds (the axes, the
/// diagonals, the centre-to-centre direction, the hint) are refined by a pattern search on
/// the sphere. The result is the negated depth found (never less deep than the truth).
fn support_estimate(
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

/// The distance to a cylinder without its curved GJK: exact when the closest points lie on
/// its side or (for the body's lowest point) on a cap, certified to `CERTIFIED_GAP` at a
/// rim; `None` otherwise.
fn cylinder_side_or_cap(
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
    let to_axis = gjk_separated(g1, pos1, &axis, pose);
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
    // Rim: from the body point nearest to the axis, alternate the nearest rim point (closed
    // form) and the nearest body point (polytope GJK), then if need be solve for the rim
    // angle by the secant method; accept when the projections on the offset direction
    // certify the pair (lower bound within CERTIFIED_GAP of its length).
    let s = to_axis.filter(|s| s.distance > r)?;
    let end = pose.inverse_transform_point(vec(&s.obstacle_point)).y;
    let y = h.copysign(end);
    let certify = |pair: Separation| {
        let u = -vec(&pair.normal);
        let lower = cyl.support_point(pose, -u).dot(u) - g1.support_point(pos1, u).dot(u);
        (pair.distance - lower <= CERTIFIED_GAP).then_some(Separation {
            distance: lower.min(pair.distance),
            ..pair
        })
    };
    let mut p = vec(&s.body_point);
    let mut phi = 0.0;
    for _ in 0..3 {
        let l = pose.inverse_transform_point(p);
        phi = l.z.atan2(l.x);
        let c = *pose * Vector::new(r * phi.cos(), y, r * phi.sin());
        let pair = gjk_separated(g1, pos1, &SegmentCore { a: c, b: c }, &Iso::IDENTITY)?;
        if pair.distance <= 0.0 {
            return None;
        }
        p = vec(&pair.body_point);
        if let Some(done) = certify(pair) {
            return Some(done);
        }
    }
    // An edge or a face facing the rim: alternation converges slowly; solve for φ.
    rim_secant(cyl, pose, g1, pos1, y, phi).and_then(certify)
}

/// GJK's result on a cylinder is kept when its certified bounds are this close (m); the
/// lower bound is reported.
const CERTIFIED_GAP: f64 = 1e-10;

/// After GJK: exact where the closest points lie on a cap (a face parallel to it, judged
/// from GJK's witness) or on the rim; `None` when GJK is already exact or no case applies.
fn polish_cylinder(
    cyl: &Cylinder,
    pose: &Iso,
    g1: &dyn SupportMap,
    pos1: &Iso,
    gjk: &Separation,
) -> Option<Separation> {
    let h = cyl.half_height;
    let r = cyl.radius;
    let tol = 1e-12 * (1.0 + gjk.distance);
    // Already exact? The gap of the projections on u (from body to obstacle) is a certified
    // lower bound; GJK's witness pair an upper one.
    // Within 1e-10 m, report the lower bound: conservative, and exact enough for anyone.
    let u = -vec(&gjk.normal);
    let lower = cyl.support_point(pose, -u).dot(u) - g1.support_point(pos1, u).dot(u);
    if gjk.distance - lower <= CERTIFIED_GAP {
        return Some(Separation {
            distance: lower.min(gjk.distance),
            ..*gjk
        });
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
        polish_rim(cyl, pose, g1, pos1, gjk)
    } else {
        None
    }
}

/// Rim: minimise `f(φ) = dist(body, c(φ))` over the rim circle `c(φ) = (r cos φ, ±h, r sin φ)`
/// by the secant method on `f'(φ) = u·c'(φ)` (`u` the unit offset from the body), started
/// at GJK's witness. Every `f(φ)` is the length of a body–cylinder pair, so the result
/// never undercuts the true distance; it is kept only if it improves on GJK's.
fn polish_rim(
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
    let rim = |phi: f64| Vector::new(r * phi.cos(), y, r * phi.sin());
    // A body vertex facing the rim: alternate "nearest rim point to the body point" (closed
    // form) and "nearest body point to the rim point" (GJK, exact on polytopes) until the
    // body point stops moving — two rounds for a vertex.
    let mut p = vec(&gjk.body_point);
    for _ in 0..3 {
        let l = pose.inverse_transform_point(p);
        let c = *pose * rim(l.z.atan2(l.x));
        let s = gjk_separated(g1, pos1, &SegmentCore { a: c, b: c }, &Iso::IDENTITY)?;
        let moved = (vec(&s.body_point) - p).length();
        p = vec(&s.body_point);
        if moved <= 1e-14 * (1.0 + r) {
            let tol = 1e-12 * (1.0 + gjk.distance);
            return (s.distance > 0.0 && s.distance <= gjk.distance + tol).then_some(s);
        }
    }
    let best = rim_secant(cyl, pose, g1, pos1, y, w.z.atan2(w.x))?;
    let tol = 1e-12 * (1.0 + gjk.distance);
    (best.distance <= gjk.distance + tol).then_some(best)
}

/// The secant method on `f'(φ) = u·c'(φ)` for `min_φ dist(body, c(φ))` over the rim
/// circle `c(φ) = (r cos φ, y, r sin φ)` (`y = ±h`), from `phi_start`; the best pair seen.
fn rim_secant(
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
        let c = *pose * rim(phi);
        let point = SegmentCore { a: c, b: c };
        let s = gjk_separated(g1, pos1, &point, &Iso::IDENTITY)?;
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
