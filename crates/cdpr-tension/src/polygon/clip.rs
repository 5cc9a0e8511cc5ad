//! The fast exact polygon method: Sutherland–Hodgman clipping of a polygon that holds the
//! feasible set by each half-plane in turn.

use super::vertices::{STACK_VERTICES, Vertices};
use super::{MERGE_TOLERANCE, Polygon, canonical_in_place, cross};
use crate::halfplane::{HalfPlane, HalfPlanes};

/// The fast exact method: clips a polygon that holds the feasible set by every half-plane
/// in turn (Sutherland–Hodgman), returning as soon as it is empty. The start is the
/// parallelogram where two cables' strips `lo_i ≤ N_i·λ ≤ hi_i` cross (the pair of strips
/// furthest from parallel, when `|sin| > 0.1`), otherwise the square `[−R, R]²`,
/// `R = 1.5·radius + 1`.
///
/// # Example
/// ```
/// use cdpr_tension::{Bound, HalfPlane, HalfPlanes};
/// use cdpr_tension::polygon::clip;
/// let h = |nx: f64, ny: f64, b: f64| HalfPlane { normal: [nx, ny], offset: b, cable: 0, bound: Bound::Max };
/// // The triangle λ₁ ≥ 0, λ₂ ≥ 0, λ₁ + λ₂ ≤ 1.
/// let s = 0.5f64.sqrt();
/// let planes = HalfPlanes::new(vec![h(-1.0, 0.0, 0.0), h(0.0, -1.0, 0.0), h(s, s, s)], 2.0);
/// let p = clip(&planes);
/// assert_eq!(p.vertices.len(), 3);
/// assert_eq!(p.vertices[0], [0.0, 0.0]);
/// assert!((p.vertices[1][0] - 1.0).abs() < 1e-15 && (p.vertices[2][1] - 1.0).abs() < 1e-15);
/// ```
pub fn clip(planes: &HalfPlanes) -> Polygon {
    let mut bufs = [Vertices::new(), Vertices::new()];
    let vertices = clip_into(
        &planes.planes,
        planes.radius,
        planes.scale,
        planes.violated_constant.is_some(),
        &mut bufs,
    );
    Polygon {
        vertices: vertices.to_vec(),
    }
}

/// [`clip`] on the half-planes `hs` (radius, scale and "a constant bound is violated" as
/// in [`HalfPlanes`]) in the two vertex buffers `bufs`: the canonical vertices, empty for
/// an empty set.
pub(crate) fn clip_into<'a>(
    hs: &[HalfPlane],
    radius: f64,
    scale: f64,
    violated_constant: bool,
    bufs: &'a mut [Vertices<STACK_VERTICES>; 2],
) -> &'a [[f64; 2]] {
    let [poly, next] = bufs;
    let (mut poly, mut next) = (poly, next);
    poly.clear();
    if violated_constant || hs.is_empty() {
        return &[];
    }
    let tol = crate::problem::INSIDE_TOLERANCE * scale;
    // Start from the parallelogram of two cables' strips (a cable's Min and Max planes are
    // parallel and adjacent in the list) when two are far from parallel; else from the
    // square [−R, R]², R = 1.5·radius + 1, which holds the feasible set.
    // (The planes are looked at in place: copying both of a pair for each test was a
    // tenth of the clip's instructions.)
    let is_strip = |k: usize| {
        2 * k + 1 < hs.len() && {
            let (p, q) = (&hs[2 * k], &hs[2 * k + 1]);
            p.cable == q.cable
                && (p.normal[0] + q.normal[0]).abs() < 1e-12
                && (p.normal[1] + q.normal[1]).abs() < 1e-12
        }
    };
    let pair = |k: usize| (hs[2 * k], hs[2 * k + 1]);
    let mut start = None;
    if is_strip(0) && is_strip(1) {
        let a = &hs[1].normal;
        let mut best = (0.0f64, 1usize);
        for k in 1..hs.len() / 2 {
            if is_strip(k) {
                let b = &hs[2 * k + 1].normal;
                let det = (a[0] * b[1] - a[1] * b[0]).abs();
                if det > best.0 {
                    best = (det, k);
                }
            }
        }
        // best.1 is a strip: it was set by one (a det > 0.1 > 0).
        if best.0 > 0.1 {
            start = Some((pair(0), pair(best.1), best.1));
        }
    }
    let skip = match start {
        Some(((a_lo, a_hi), (b_lo, b_hi), k)) => {
            let meet = |p: HalfPlane, q: HalfPlane| {
                let det = p.normal[0] * q.normal[1] - p.normal[1] * q.normal[0];
                [
                    (p.offset * q.normal[1] - p.normal[1] * q.offset) / det,
                    (p.normal[0] * q.offset - p.offset * q.normal[0]) / det,
                ]
            };
            for p in [
                meet(a_lo, b_lo),
                meet(b_lo, a_hi),
                meet(a_hi, b_hi),
                meet(b_hi, a_lo),
            ] {
                poly.push(p);
            }
            // Counter-clockwise order.
            let v = poly.as_mut_slice();
            if cross(v[0], v[1], v[2]) + cross(v[0], v[2], v[3]) < 0.0 {
                v.reverse();
            }
            // A strip whose planes cross (lo > hi) leaves nothing.
            if a_lo.offset + a_hi.offset < -tol || b_lo.offset + b_hi.offset < -tol {
                return &[];
            }
            [0, 1, 2 * k, 2 * k + 1]
        }
        None => {
            let r = 1.5 * radius + 1.0;
            for p in [[-r, -r], [r, -r], [r, r], [-r, r]] {
                poly.push(p);
            }
            [usize::MAX; 4]
        }
    };
    for (idx, h) in hs.iter().enumerate() {
        if skip.contains(&idx) {
            continue;
        }
        // Most planes do not cut: one pass over the distances settles them.
        if poly.as_slice().iter().all(|&p| h.distance(p) <= tol) {
            continue;
        }
        // Walk the edges (prev → cur) once, carrying the previous vertex's distance.
        let v = poly.as_slice();
        let mut prev = v[v.len() - 1];
        let mut d_prev = h.distance(prev);
        next.clear();
        for &cur in v {
            let d_cur = h.distance(cur);
            let (p_in, q_in) = (d_prev <= tol, d_cur <= tol);
            if p_in != q_in {
                let s = (d_prev / (d_prev - d_cur)).clamp(0.0, 1.0);
                next.push([
                    prev[0] + s * (cur[0] - prev[0]),
                    prev[1] + s * (cur[1] - prev[1]),
                ]);
            }
            if q_in {
                next.push(cur);
            }
            prev = cur;
            d_prev = d_cur;
        }
        std::mem::swap(&mut poly, &mut next);
        if poly.as_slice().is_empty() {
            return &[];
        }
    }
    let n = canonical_in_place(poly.as_mut_slice(), MERGE_TOLERANCE * scale);
    &poly.as_slice()[..n]
}
