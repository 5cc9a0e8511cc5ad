//! Exact distances between a box body and a box or cylinder obstacle that are *prisms
//! along a common axis*: the planner's axis-aligned platform against boxes rotated about
//! z (S4) or a cylinder along a box axis (S3), without GJK.
//!
//! Let `a` be a unit axis shared by the body box `B` (one of its three axes) and the
//! obstacle `O` (one axis of a box, or a cylinder's axis). In the obstacle's frame
//! `(u, v, a)` both are products `B = B₂ × B₁`, `O = O₂ × O₁` of a rectangle or a disk
//! and an interval, so the configuration-space difference `O ⊖ B = {o − b}` is the
//! product `(O₂ ⊖ B₂) × (O₁ ⊖ B₁)` of a 2-D convex set and an interval. With `sₖ` the
//! signed distance of factor `k` (gap > 0, minus the depth ≤ 0) and `sₖ₊ = max(0, sₖ)`:
//!
//! - **separated** (`s₂ > 0` or `s₁ > 0`): `d = √(s₂₊² + s₁₊²)`; the closest points are
//!   the products of the factors' closest points (a common point of a factor that
//!   overlaps), and the normal is `n = (s₂₊·n₂ + s₁₊·n₁)/d`, so
//!   `body_point − obstacle_point = d·n`;
//! - **overlapping** (both factors overlap): the penetration depth is
//!   `min(−s₂, −s₁)` — the product is left through either factor — along the normal of
//!   the factor giving the min, with `body_point − obstacle_point = s·n`;
//! - **interval** `O₁ = [−h_O, h_O]`, `B₁ = [c − h_B, c + h_B]`: `s₁ = |c| − h_O − h_B`,
//!   `n₁ = sign(c)·a`;
//! - **rectangle vs rectangle** (any relative rotation about `a`): when disjoint, `s₂` is
//!   the least of the 8 vertex-to-other-rectangle distances (the closest pair of two
//!   disjoint convex polygons always has a vertex of one of them), each a clamp of the
//!   vertex in that rectangle's frame; when they overlap, the depth is
//!   `min_n r_O(n) + r_B(n) − |c·n|` over the 4 edge normals (SAT, exact for convex
//!   polygons: `O₂ ⊖ B₂` is the polygon with these edge normals), with
//!   `r(n) = h₁|e₁·n| + h₂|e₂·n|` a rectangle's half width along `n`;
//! - **rectangle vs disk** (a box axis parallel to a cylinder's): with `δ` the distance
//!   from the disk's centre to the rectangle, `s₂ = δ − r` (centre outside), or
//!   `s₂ = −(r + m)` with `m` the centre's distance to the rectangle's boundary (centre
//!   inside).
//!
//! A pair is accepted when the axes are parallel to within `|sin θ| ≤` [`PARALLEL_SIN`]
//! (`|b_i × o_j|`, computed from the small entries of `R_Oᵀ·R_B`, accurate to ~1e-16):
//! the body is then treated as rotated by `θ` about its centre to share the axis exactly,
//! which moves its points by at most `|sin θ|·‖h_B‖` (half diagonal), so the answer is
//! exact to `1e-14·‖h_B‖` m plus rounding. A cylinder built along x by
//! `Rotation::from_rotation_arc` has its axis parallel to x only to ~1e-16, not bit-exactly,
//! which this admits. Any other body or obstacle (`None`) keeps the general path.

use super::Separation;
use crate::convert::na;
use parry3d_f64::math::{Mat3, Pose as Iso, Vec2, Vector};
use parry3d_f64::shape::{Cuboid, Cylinder};

// Clamps to computed bounds are written `x.max(lo).min(hi)`: `f64::clamp` panics on a NaN
// or an inverted bound, and nothing here may panic.

/// The largest `|sin θ|` between the body's and the obstacle's axes taken as parallel.
pub(crate) const PARALLEL_SIN: f64 = 1e-14;

/// The axis index pair `(body i, obstacle j)` with `|b_i × o_j| ≤ PARALLEL_SIN`, for
/// obstacle axes among `candidates`; `n` = `R_Oᵀ·R_B`, whose row `j` is the obstacle's
/// axis `j` in the body frame, so `|b_i × o_j|² = Σ_{k≠i} n[j][k]²` (the small entries,
/// accurate to ~1e-16; `i` is the row's largest entry).
fn shared_axis(n: &Mat3, candidates: &[usize]) -> Option<(usize, usize)> {
    let limit = PARALLEL_SIN * PARALLEL_SIN;
    for &j in candidates {
        let row = n.row(j);
        let sq = row * row;
        let i = if sq.x >= sq.y && sq.x >= sq.z {
            0
        } else if sq.y >= sq.z {
            1
        } else {
            2
        };
        // The two small squares, added (the row's norm minus the large one would cancel).
        let off = match i {
            0 => sq.y + sq.z,
            1 => sq.x + sq.z,
            _ => sq.x + sq.y,
        };
        if off <= limit {
            return Some((i, j));
        }
    }
    None
}

/// A rectangle in the plane: centre, unit first axis `e1` (the second is `perp(e1)`),
/// half side lengths.
#[derive(Clone, Copy)]
struct Rect {
    c: Vec2,
    e1: Vec2,
    h: Vec2,
}

impl Rect {
    fn e2(&self) -> Vec2 {
        self.e1.perp()
    }

    /// The vertices, counter-clockwise.
    fn vertices(&self) -> [Vec2; 4] {
        let (a, b) = (self.e1 * self.h.x, self.e2() * self.h.y);
        [
            self.c + a + b,
            self.c - a + b,
            self.c - a - b,
            self.c + a - b,
        ]
    }

    /// `w` in the rectangle's frame.
    fn local(&self, w: Vec2) -> Vec2 {
        let d = w - self.c;
        Vec2::new(d.dot(self.e1), d.dot(self.e2()))
    }

    fn world(&self, l: Vec2) -> Vec2 {
        self.c + self.e1 * l.x + self.e2() * l.y
    }

    /// The tangential extent `[lo, hi]` along `t` of the face whose outward normal is `n`
    /// (the vertices within `tol` of the support value) and the support value.
    fn face(&self, n: Vec2, t: Vec2, tol: f64) -> (f64, f64, f64) {
        let v = self.vertices();
        let top = v.iter().map(|p| p.dot(n)).fold(f64::NEG_INFINITY, f64::max);
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for p in v.iter().filter(|p| p.dot(n) >= top - tol) {
            lo = lo.min(p.dot(t));
            hi = hi.max(p.dot(t));
        }
        (top, lo, hi)
    }
}

/// One factor's answer (2-D or the interval): signed distance `s` (gap > 0, minus the
/// depth ≤ 0), unit normal away from the obstacle, the body's and the obstacle's witness
/// (their difference `s·n`), and a point common to both when `s ≤ 0`.
#[derive(Clone, Copy)]
struct Factor<V> {
    s: f64,
    n: V,
    body: V,
    obs: V,
    common: V,
}

/// The interval factor: obstacle `[−ho, ho]`, body `[c − hb, c + hb]`.
fn interval(c: f64, hb: f64, ho: f64) -> Factor<f64> {
    let n = if c >= 0.0 { 1.0 } else { -1.0 };
    let lo = (c - hb).max(-ho);
    let hi = (c + hb).min(ho);
    Factor {
        s: c.abs() - ho - hb,
        n,
        body: c - n * hb,
        obs: n * ho,
        common: 0.5 * (lo + hi),
    }
}

/// Rectangle `b` against the axis-aligned rectangle of half sides `ho` at the origin, given
/// the other factor's signed distance `other` (as [`combine`] uses them: when they
/// overlap, only the faces' witnesses are computed if this factor is the shallower (or
/// equal), only the common point otherwise; the fields not needed are the obstacle's
/// witness).
fn rect_rect(b: &Rect, ho: Vec2, other: f64) -> Factor<Vec2> {
    let o = Rect {
        c: Vec2::ZERO,
        e1: Vec2::X,
        h: ho,
    };
    // SAT over the 4 edge normals: the least overlap and its axis. With e₁ = (c, s),
    // e₂ = (−s, c): r_O(x) = P, r_B(x) = p|c| + q|s|, and so on.
    let (c, s) = (b.e1.x.abs(), b.e1.y.abs());
    let (p, q) = (b.h.x, b.h.y);
    let e2 = b.e2();
    let axes = [
        (ho.x + p * c + q * s - b.c.x.abs(), Vec2::X),
        (ho.y + p * s + q * c - b.c.y.abs(), Vec2::Y),
        (ho.x * c + ho.y * s + p - b.c.dot(b.e1).abs(), b.e1),
        (ho.x * s + ho.y * c + q - b.c.dot(e2).abs(), e2),
    ];
    let mut best = axes[0];
    for a in &axes[1..] {
        if a.0 < best.0 {
            best = *a;
        }
    }
    if best.0 < 0.0 {
        // Disjoint: the least vertex-to-rectangle distance. Pairs are (d², body point,
        // obstacle point, body − obstacle).
        let mut pair = (f64::INFINITY, Vec2::ZERO, Vec2::ZERO, Vec2::X);
        for v in b.vertices() {
            let q = v.max(-ho).min(ho);
            let d = v - q;
            let d2 = d.length_squared();
            if d2 < pair.0 {
                pair = (d2, v, q, d);
            }
        }
        // The obstacle's vertices in the body's frame: its centre there, ± its half sides
        // along its axes there, x ↦ (e₁.x, e₂.x) and y ↦ (e₁.y, e₂.y).
        let l0 = b.local(Vec2::ZERO);
        let (ax, ay) = (
            Vec2::new(b.e1.x, e2.x) * ho.x,
            Vec2::new(b.e1.y, e2.y) * ho.y,
        );
        for (l, w) in [
            (l0 + ax + ay, Vec2::new(ho.x, ho.y)),
            (l0 - ax + ay, Vec2::new(-ho.x, ho.y)),
            (l0 - ax - ay, Vec2::new(-ho.x, -ho.y)),
            (l0 + ax - ay, Vec2::new(ho.x, -ho.y)),
        ] {
            let lc = l.max(-b.h).min(b.h);
            let d = lc - l;
            let d2 = d.length_squared();
            if d2 < pair.0 {
                pair = (d2, b.world(lc), w, b.e1 * d.x + e2 * d.y);
            }
        }
        let dist = pair.0.sqrt();
        if dist > 0.0 && dist.is_finite() {
            return Factor {
                s: dist,
                n: pair.3 / dist,
                body: pair.1,
                obs: pair.2,
                common: pair.2,
            };
        }
    }
    // Overlapping (or touching to rounding): leave along the SAT axis, the body's face
    // against the obstacle's at a tangential coordinate both faces share.
    let depth = best.0.max(0.0);
    let n = if b.c.dot(best.1) >= 0.0 {
        best.1
    } else {
        -best.1
    };
    if other > 0.0 || other > -depth {
        // Apart along the other factor, or leaving through it: a common point only.
        let common = common_point(b, ho);
        return Factor {
            s: -depth,
            n,
            body: common,
            obs: common,
            common,
        };
    }
    let t = n.perp();
    let tol = 1e-12 * (ho.x + ho.y + b.h.x + b.h.y);
    let (top, olo, ohi) = o.face(n, t, tol);
    let (bottom, blo, bhi) = b.face(-n, t, tol);
    let tau = 0.5 * (olo.max(blo) + ohi.min(bhi));
    let obs = n * top + t * tau.max(olo).min(ohi);
    let body = n * -bottom + t * tau.max(blo).min(bhi);
    Factor {
        s: -depth,
        n,
        body,
        obs,
        common: obs,
    }
}

/// A point of both `b` and the axis-aligned rectangle `[−ho, ho]` (which overlap): a
/// centre inside the other rectangle, the middle of the overlap of aligned rectangles,
/// else the mean of the vertices of `b` clipped to `[−ho, ho]` (Sutherland–Hodgman);
/// the point of `[−ho, ho]` nearest to `b`'s centre if the clip comes out empty (a touch,
/// to rounding).
fn common_point(b: &Rect, ho: Vec2) -> Vec2 {
    if b.c.abs().cmple(ho).all() {
        return b.c;
    }
    if b.local(Vec2::ZERO).abs().cmple(b.h).all() {
        return Vec2::ZERO;
    }
    if b.e1.x == 0.0 || b.e1.y == 0.0 {
        // Aligned: b is the box c ± (its half sides, swapped if e₁ = ±y).
        let hb = if b.e1.y == 0.0 {
            b.h
        } else {
            Vec2::new(b.h.y, b.h.x)
        };
        let lo = (b.c - hb).max(-ho);
        let hi = (b.c + hb).min(ho);
        return (lo + hi) * 0.5;
    }
    clipped_mean(b, ho).unwrap_or_else(|| b.c.max(-ho).min(ho))
}

/// The mean of the vertices of `b` clipped to `[−ho, ho]`; `None` when the clip is empty.
fn clipped_mean(b: &Rect, ho: Vec2) -> Option<Vec2> {
    let mut poly = [Vec2::ZERO; 8];
    let mut len = 4;
    poly[..4].copy_from_slice(&b.vertices());
    // Half-planes `k·p[axis] ≤ bound`.
    for (axis, k, bound) in [
        (0, 1.0, ho.x),
        (0, -1.0, ho.x),
        (1, 1.0, ho.y),
        (1, -1.0, ho.y),
    ] {
        let mut out = [Vec2::ZERO; 8];
        let mut m = 0;
        let inside = |p: Vec2| k * p[axis] <= bound;
        for i in 0..len {
            let (p, q) = (poly[i], poly[(i + 1) % len]);
            let (pin, qin) = (inside(p), inside(q));
            if pin && m < 8 {
                out[m] = p;
                m += 1;
            }
            if pin != qin && m < 8 {
                let t = (bound - k * p[axis]) / (k * (q[axis] - p[axis]));
                out[m] = p + (q - p) * t.clamp(0.0, 1.0);
                m += 1;
            }
        }
        poly = out;
        len = m;
        if len == 0 {
            return None;
        }
    }
    let sum = poly[..len].iter().fold(Vec2::ZERO, |s, p| s + *p);
    Some(sum / len as f64)
}

/// Rectangle `b` against the disk of radius `r` at the origin.
fn rect_disk(b: &Rect, r: f64) -> Factor<Vec2> {
    let l = b.local(Vec2::ZERO);
    let lc = l.max(-b.h).min(b.h);
    let res = lc - l;
    let delta = res.length();
    if delta > 0.0 {
        // The rectangle's point nearest to the centre, q, and the direction centre → q.
        let n = (b.e1 * res.x + b.e2() * res.y) / delta;
        let q = b.world(lc);
        return Factor {
            s: delta - r,
            n,
            body: q,
            obs: n * r,
            common: q,
        };
    }
    // The centre is inside: leave through the nearest side (outward normal m̂), moving the
    // body along −m̂ by r + m.
    let slack = b.h - l.abs();
    let (m, side) = if slack.x <= slack.y {
        (slack.x, b.e1 * if l.x >= 0.0 { 1.0 } else { -1.0 })
    } else {
        (slack.y, b.e2() * if l.y >= 0.0 { 1.0 } else { -1.0 })
    };
    Factor {
        s: -(r + m),
        n: -side,
        body: side * m,
        obs: -side * r,
        common: Vec2::ZERO,
    }
}

/// The body box in the obstacle frame, split along the obstacle's axis `j`: its
/// rectangle in the plane of the obstacle's axes `(j+1, j+2) mod 3` and its interval
/// (centre, half length) along axis `j`; `None` unless an axis is shared.
fn split(
    body: &Cuboid,
    pose_b: &Iso,
    pose_o: &Iso,
    r_o: &Mat3,
    candidates: &[usize],
) -> Option<(usize, Rect, f64, f64)> {
    let n = Mat3::from_quat(pose_o.rotation.conjugate() * pose_b.rotation);
    let (i, j) = shared_axis(&n, candidates)?;
    let (u, v) = ((j + 1) % 3, (j + 2) % 3);
    // The body's centre in the obstacle frame, `R_Oᵀ·(t_B − t_O)`, by dot products with
    // the obstacle's axes: an axis that is a world axis (exact 0s and 1 in `R_O`, as for
    // a box turned about z or S3's cylinder) gives the coordinate differences unrounded
    // by a quaternion rotation.
    let d = pose_b.translation - pose_o.translation;
    let c = Vector::new(r_o.x_axis.dot(d), r_o.y_axis.dot(d), r_o.z_axis.dot(d));
    let k1 = (i + 1) % 3;
    let k2 = (i + 2) % 3;
    let e1 = Vec2::new(n.col(k1)[u], n.col(k1)[v]).try_normalize()?;
    let rect = Rect {
        c: Vec2::new(c[u], c[v]),
        e1,
        h: Vec2::new(body.half_extents[k1], body.half_extents[k2]),
    };
    Some((j, rect, c[j], body.half_extents[i]))
}

/// The product of the 2-D factor (in the plane of axes `(j+1, j+2) mod 3`) and the
/// interval factor (along axis `j`), in the obstacle frame, placed in the world.
fn combine(
    f2: Factor<Vec2>,
    f1: Factor<f64>,
    j: usize,
    pose_o: &Iso,
    r: &Mat3,
) -> Option<Separation> {
    // The obstacle's axes u, v, a in the world (the columns of `R_O`): a point (p, a) of
    // the frame is at t + p.x·e_u + p.y·e_v + a·e_a.
    let (eu, ev, ea) = (r.col((j + 1) % 3), r.col((j + 2) % 3), r.col(j));
    let lift = |p: Vec2, a: f64| eu * p.x + ev * p.y + ea * a;
    let (distance, body, obs, normal) = if f2.s > 0.0 || f1.s > 0.0 {
        let (g2, g1) = (f2.s.max(0.0), f1.s.max(0.0));
        // No overflow: coordinates are below 1e9 m (`MAX_COORDINATE`).
        let d = (g2 * g2 + g1 * g1).sqrt();
        let pick2 = |p: Vec2| if f2.s > 0.0 { p } else { f2.common };
        let pick1 = |p: f64| if f1.s > 0.0 { p } else { f1.common };
        (
            d,
            lift(pick2(f2.body), pick1(f1.body)),
            lift(pick2(f2.obs), pick1(f1.obs)),
            lift(f2.n * (g2 / d), f1.n * (g1 / d)),
        )
    } else if f2.s >= f1.s {
        // The 2-D factor is the shallower: leave through it.
        (
            f2.s,
            lift(f2.body, f1.common),
            lift(f2.obs, f1.common),
            lift(f2.n, 0.0),
        )
    } else {
        (
            f1.s,
            lift(f2.common, f1.body),
            lift(f2.common, f1.obs),
            lift(Vec2::ZERO, f1.n),
        )
    };
    let normal = normal.try_normalize()?;
    let t = pose_o.translation;
    distance.is_finite().then(|| Separation {
        distance,
        body_point: na(t + body),
        obstacle_point: na(t + obs),
        normal: na(normal),
    })
}

/// Box body against a box obstacle sharing an axis with it: the exact separation, or
/// `None` when no axis pair is parallel within [`PARALLEL_SIN`].
pub(crate) fn box_box(
    body: &Cuboid,
    pose_b: &Iso,
    obs: &Cuboid,
    pose_o: &Iso,
) -> Option<Separation> {
    let r_o = Mat3::from_quat(pose_o.rotation);
    let (j, rect, c, hb) = split(body, pose_b, pose_o, &r_o, &[0, 1, 2])?;
    let (u, v) = ((j + 1) % 3, (j + 2) % 3);
    let ho = obs.half_extents;
    let f1 = interval(c, hb, ho[j]);
    let f2 = rect_rect(&rect, Vec2::new(ho[u], ho[v]), f1.s);
    combine(f2, f1, j, pose_o, &r_o)
}

/// Box body against a cylinder (parry's, along its local Y) with a box axis parallel to
/// the cylinder's: the exact separation, or `None` when none is parallel within
/// [`PARALLEL_SIN`].
pub(crate) fn box_cylinder(
    body: &Cuboid,
    pose_b: &Iso,
    cyl: &Cylinder,
    pose_o: &Iso,
) -> Option<Separation> {
    let r_o = Mat3::from_quat(pose_o.rotation);
    let (j, rect, c, hb) = split(body, pose_b, pose_o, &r_o, &[1])?;
    let f2 = rect_disk(&rect, cyl.radius);
    let f1 = interval(c, hb, cyl.half_height);
    combine(f2, f1, j, pose_o, &r_o)
}

#[cfg(test)]
mod test {
    use super::*;
    use parry3d_f64::math::Rotation;

    fn at(x: f64, y: f64, z: f64, rotation: Rotation) -> Iso {
        Iso::from_parts(Vector::new(x, y, z), rotation)
    }

    #[test]
    fn boxes_side_by_side_and_corner_to_corner() {
        let unit = Cuboid::new(Vector::splat(0.5));
        // Along x, 1 m gap.
        let s = box_box(
            &unit,
            &at(2.0, 0.0, 0.0, Rotation::IDENTITY),
            &unit,
            &Iso::IDENTITY,
        )
        .unwrap();
        assert!((s.distance - 1.0).abs() < 1e-15);
        assert!((s.normal - nalgebra::Vector3::x()).norm() < 1e-15);
        // Diagonal in the plane and above: (1, 1, 1) gap.
        let s = box_box(
            &unit,
            &at(2.0, 2.0, 2.0, Rotation::IDENTITY),
            &unit,
            &Iso::IDENTITY,
        )
        .unwrap();
        assert!((s.distance - 3f64.sqrt()).abs() < 1e-15);
        // A diamond (45° about z) beside the unit cube: vertex to face.
        let r = Rotation::from_rotation_z(std::f64::consts::FRAC_PI_4);
        let s = box_box(&unit, &at(2.0, 0.0, 0.0, r), &unit, &Iso::IDENTITY).unwrap();
        assert!((s.distance - (1.5 - 0.5 * 2f64.sqrt())).abs() < 1e-15);
        // Overlap by 0.1 along x.
        let s = box_box(
            &unit,
            &at(0.9, 0.0, 0.0, Rotation::IDENTITY),
            &unit,
            &Iso::IDENTITY,
        )
        .unwrap();
        assert!((s.distance + 0.1).abs() < 1e-15);
    }

    #[test]
    fn a_box_inside_a_cylinder_leaves_through_the_nearer_way() {
        let cyl = Cylinder::new(1.0, 0.5);
        let small = Cuboid::new(Vector::splat(0.1));
        // Centred: out through the side (0.5 + 0.1) rather than a cap (1 + 0.1).
        let s = box_cylinder(&small, &Iso::IDENTITY, &cyl, &Iso::IDENTITY).unwrap();
        assert!((s.distance + 0.6).abs() < 1e-15, "{}", s.distance);
        // Near the top cap: out through it.
        let s = box_cylinder(
            &small,
            &at(0.0, 0.95, 0.0, Rotation::IDENTITY),
            &cyl,
            &Iso::IDENTITY,
        )
        .unwrap();
        assert!((s.distance + 0.15).abs() < 1e-15, "{}", s.distance);
        assert!((s.normal - nalgebra::Vector3::y()).norm() < 1e-15);
    }

    #[test]
    fn tilted_axes_are_refused() {
        let unit = Cuboid::new(Vector::splat(0.5));
        let cyl = Cylinder::new(1.0, 0.5);
        let about_y = at(3.0, 0.0, 0.0, Rotation::from_rotation_y(0.3));
        assert!(box_box(&unit, &Iso::IDENTITY, &unit, &about_y).is_some());
        assert!(box_cylinder(&unit, &Iso::IDENTITY, &cyl, &about_y).is_some());
        // The same, its Y axis 1e-6 rad off the body's.
        let off = at(
            3.0,
            0.0,
            0.0,
            Rotation::from_rotation_x(1e-6) * about_y.rotation,
        );
        assert!(box_box(&unit, &Iso::IDENTITY, &unit, &off).is_none());
        assert!(box_cylinder(&unit, &Iso::IDENTITY, &cyl, &off).is_none());
    }
}
