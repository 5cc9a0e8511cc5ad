//! The cable tension polygon (CTFR) of a redundancy-2 robot (\[P2\] §IV-A, B): the convex
//! set of λ with `t_min ≤ t_p + N·λ ≤ t_max`, as its vertices in counter-clockwise order.
//!
//! Two algorithms return the same polygon:
//!
//! - [`cui`] — \[P2\]'s method, faithfully: intersect every pair of the `2m` boundary lines,
//!   keep the points that satisfy all `2m` inequalities (within a tolerance), order them
//!   by **Graham's scan**. `O(m³)`.
//! - [`clip`] — the fast exact method: start from a polygon that holds the feasible set
//!   (two cables' strips crossing, or a large square) and clip it by each half-plane in
//!   turn (Sutherland–Hodgman), stopping as soon as it is empty. `O(m·k)` for `k`
//!   vertices.
//!
//! Both end with the same clean-up: vertices closer than the merge tolerance are merged
//! and vertices on the line through their neighbours are dropped, so a polygon that is a
//! segment comes out as two vertices and one that is a point as one, never with NaN.

use crate::halfplane::{HalfPlane, HalfPlanes, MERGE_TOLERANCE};
use serde::Serialize;

/// A convex polygon in λ-space (N): vertices counter-clockwise from the lowest one
/// (smallest λ₂, ties within the merge tolerance broken by the smallest λ₁). Empty when the tensions cannot be met; one vertex for a
/// point, two for a segment.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct Polygon {
    /// Vertices `[λ₁, λ₂]`, N.
    pub vertices: Vec<[f64; 2]>,
}

impl Polygon {
    /// Whether the polygon has no vertex (no feasible tensions).
    ///
    /// # Example
    /// ```
    /// assert!(cdpr_tension::Polygon::default().is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.vertices.is_empty()
    }
}

/// Which algorithm builds the polygon.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PolygonMethod {
    /// \[P2\]'s pairwise intersections with Graham's scan ([`cui`]).
    Cui,
    /// Half-plane clipping ([`clip`]).
    #[default]
    Clip,
}

/// Builds the polygon with `method` (both give the same vertices).
///
/// # Example
/// ```
/// use cdpr_tension::halfplane::{Bound, HalfPlane, HalfPlanes};
/// use cdpr_tension::polygon::{polygon, PolygonMethod};
/// let h = |nx: f64, ny: f64, b: f64| HalfPlane { normal: [nx, ny], offset: b, cable: 0, bound: Bound::Max };
/// let planes = HalfPlanes::new(vec![h(1.0, 0.0, 2.0), h(-1.0, 0.0, 0.0), h(0.0, 1.0, 1.0), h(0.0, -1.0, 0.0)], 3.0);
/// let a = polygon(&planes, PolygonMethod::Cui);
/// assert_eq!(a, polygon(&planes, PolygonMethod::Clip));
/// assert_eq!(a.area(), 2.0);
/// ```
pub fn polygon(planes: &HalfPlanes, method: PolygonMethod) -> Polygon {
    match method {
        PolygonMethod::Cui => cui(planes),
        PolygonMethod::Clip => clip(planes),
    }
}

fn cross(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (a[0] - b[0], a[1] - b[1]);
    (dx * dx + dy * dy).sqrt()
}

/// \[P2\]'s method: every pairwise intersection of the `2m` lines `normal·λ = offset`, the
/// ones inside every half-plane, ordered by Graham's scan.
///
/// # Example
/// ```
/// use cdpr_tension::halfplane::{Bound, HalfPlane, HalfPlanes};
/// use cdpr_tension::polygon::cui;
/// let h = |nx: f64, ny: f64, b: f64| HalfPlane { normal: [nx, ny], offset: b, cable: 0, bound: Bound::Max };
/// // The unit square 0 ≤ λ₁, λ₂ ≤ 1.
/// let planes = HalfPlanes::new(vec![h(1.0, 0.0, 1.0), h(-1.0, 0.0, 0.0), h(0.0, 1.0, 1.0), h(0.0, -1.0, 0.0)], 2.0);
/// assert_eq!(cui(&planes).vertices, vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]);
/// ```
pub fn cui(planes: &HalfPlanes) -> Polygon {
    if planes.violated_constant.is_some() {
        return Polygon::default();
    }
    let hs = &planes.planes;
    if hs.is_empty() {
        return Polygon::default();
    }
    let tol = planes.tolerance();
    let mut points: Vec<[f64; 2]> = Vec::new();
    for i in 0..hs.len() {
        for j in i + 1..hs.len() {
            let (a, b) = (hs[i], hs[j]);
            let det = a.normal[0] * b.normal[1] - a.normal[1] * b.normal[0];
            if det.abs() < 1e-12 {
                continue; // parallel lines do not meet
            }
            let p = [
                (a.offset * b.normal[1] - a.normal[1] * b.offset) / det,
                (a.normal[0] * b.offset - a.offset * b.normal[0]) / det,
            ];
            if hs.iter().all(|h| h.distance(p) <= tol) {
                points.push(p);
            }
        }
    }
    let merge = MERGE_TOLERANCE * planes.scale;
    let mut unique: Vec<[f64; 2]> = Vec::with_capacity(points.len());
    for p in points {
        if unique.iter().all(|q| dist(p, *q) > merge) {
            unique.push(p);
        }
    }
    Polygon {
        vertices: canonical(graham_scan(unique), merge),
    }
}

/// Graham's scan: the convex hull of `points` counter-clockwise, starting at the lowest
/// point (smallest y, then smallest x); points on a hull edge are dropped.
///
/// # Example
/// ```
/// use cdpr_tension::polygon::graham_scan;
/// let hull = graham_scan(vec![[1.0, 1.0], [0.0, 0.0], [2.0, 0.0], [1.0, 0.2], [0.0, 2.0], [1.0, 0.0]]);
/// assert_eq!(hull, vec![[0.0, 0.0], [2.0, 0.0], [0.0, 2.0]]);
/// ```
pub fn graham_scan(mut points: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    if points.len() < 3 {
        points.sort_by(|a, b| a[1].total_cmp(&b[1]).then(a[0].total_cmp(&b[0])));
        return points;
    }
    let lowest = (0..points.len())
        .min_by(|&i, &j| {
            let (a, b) = (points[i], points[j]);
            a[1].total_cmp(&b[1]).then(a[0].total_cmp(&b[0]))
        })
        .unwrap_or(0);
    points.swap(0, lowest);
    let o = points[0];
    // Sort by polar angle about the lowest point, nearer first on ties.
    points[1..].sort_by(|&a, &b| {
        let ta = (a[1] - o[1]).atan2(a[0] - o[0]);
        let tb = (b[1] - o[1]).atan2(b[0] - o[0]);
        ta.total_cmp(&tb).then(dist(o, a).total_cmp(&dist(o, b)))
    });
    let mut hull: Vec<[f64; 2]> = Vec::with_capacity(points.len());
    for p in points {
        while hull.len() >= 2 && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0 {
            hull.pop();
        }
        hull.push(p);
    }
    hull
}

/// The fast exact method: clips a polygon that holds the feasible set by every half-plane
/// in turn (Sutherland–Hodgman), returning as soon as it is empty. The start is the
/// parallelogram where two cables' strips `lo_i ≤ N_i·λ ≤ hi_i` cross (the pair of strips
/// furthest from parallel, when `|sin| > 0.1`), otherwise the square `[−R, R]²`,
/// `R = 1.5·radius + 1`.
///
/// # Example
/// ```
/// use cdpr_tension::halfplane::{Bound, HalfPlane, HalfPlanes};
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
    if planes.violated_constant.is_some() || planes.planes.is_empty() {
        return Polygon::default();
    }
    let tol = planes.tolerance();
    let cap = planes.planes.len() + 4;
    let mut poly: Vec<[f64; 2]> = Vec::with_capacity(cap);
    let hs = &planes.planes;
    // Start from the parallelogram of two cables' strips (a cable's Min and Max planes are
    // parallel and adjacent in the list) when two are far from parallel; else from the
    // square [−R, R]², R = 1.5·radius + 1, which holds the feasible set.
    let strip = |k: usize| {
        let ok = 2 * k + 1 < hs.len() && {
            let (p, q) = (hs[2 * k], hs[2 * k + 1]);
            p.cable == q.cable
                && (p.normal[0] + q.normal[0]).abs() < 1e-12
                && (p.normal[1] + q.normal[1]).abs() < 1e-12
        };
        ok.then(|| (hs[2 * k], hs[2 * k + 1]))
    };
    let mut start = None;
    if let (Some(a), Some(_)) = (strip(0), strip(1)) {
        let mut best = (0.0f64, 1usize);
        for k in 1..hs.len() / 2 {
            if let Some(b) = strip(k) {
                let det = (a.1.normal[0] * b.1.normal[1] - a.1.normal[1] * b.1.normal[0]).abs();
                if det > best.0 {
                    best = (det, k);
                }
            }
        }
        if best.0 > 0.1 {
            start = strip(best.1).map(|b| (a, b, best.1));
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
            poly.extend([
                meet(a_lo, b_lo),
                meet(b_lo, a_hi),
                meet(a_hi, b_hi),
                meet(b_hi, a_lo),
            ]);
            // Counter-clockwise order.
            if cross(poly[0], poly[1], poly[2]) + cross(poly[0], poly[2], poly[3]) < 0.0 {
                poly.reverse();
            }
            // A strip whose planes cross (lo > hi) leaves nothing.
            if a_lo.offset + a_hi.offset < -tol || b_lo.offset + b_hi.offset < -tol {
                return Polygon::default();
            }
            [0, 1, 2 * k, 2 * k + 1]
        }
        None => {
            let r = 1.5 * planes.radius + 1.0;
            poly.extend([[-r, -r], [r, -r], [r, r], [-r, r]]);
            [usize::MAX; 4]
        }
    };
    let mut next: Vec<[f64; 2]> = Vec::with_capacity(cap);
    for (idx, h) in hs.iter().enumerate() {
        if skip.contains(&idx) {
            continue;
        }
        // Walk the edges (prev → cur) once, carrying the previous vertex's distance.
        let mut prev = poly[poly.len() - 1];
        let mut d_prev = h.distance(prev);
        let mut all_in = true;
        next.clear();
        for &cur in &poly {
            let d_cur = h.distance(cur);
            let (p_in, q_in) = (d_prev <= tol, d_cur <= tol);
            all_in &= q_in;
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
        if all_in {
            continue;
        }
        std::mem::swap(&mut poly, &mut next);
        if poly.is_empty() {
            return Polygon::default();
        }
    }
    Polygon {
        vertices: canonical(poly, MERGE_TOLERANCE * planes.scale),
    }
}

/// The clean-up both methods share: merge consecutive vertices closer than `merge`, drop
/// vertices within `merge` of the line through their neighbours, and start at the lowest
/// vertex. Input must be a convex polygon's vertices in counter-clockwise order.
fn canonical(mut v: Vec<[f64; 2]>, merge: f64) -> Vec<[f64; 2]> {
    // Merge near-duplicates (cyclically).
    let mut out: Vec<[f64; 2]> = Vec::with_capacity(v.len());
    for p in v.drain(..) {
        if out.last().is_none_or(|q| dist(p, *q) > merge) {
            out.push(p);
        }
    }
    while out.len() > 1 && dist(out[0], out[out.len() - 1]) <= merge {
        out.pop();
    }
    // Drop (near-)collinear vertices.
    let mut changed = true;
    while changed && out.len() > 2 {
        changed = false;
        let k = out.len();
        for i in 0..k {
            let (a, b, c) = (out[(i + k - 1) % k], out[i], out[(i + 1) % k]);
            let base = dist(a, c);
            let off_line = if base > 0.0 {
                cross(a, c, b).abs() / base
            } else {
                dist(a, b)
            };
            // b lies on segment ac (or a and c coincide): it is not a vertex.
            let between = (b[0] - a[0]) * (c[0] - a[0]) + (b[1] - a[1]) * (c[1] - a[1]) >= 0.0
                && (b[0] - c[0]) * (a[0] - c[0]) + (b[1] - c[1]) * (a[1] - c[1]) >= 0.0;
            if off_line <= merge && (between || base <= merge) {
                out.remove(i);
                changed = true;
                break;
            }
        }
    }
    if out.len() == 2 && dist(out[0], out[1]) <= merge {
        out.pop();
    }
    // Start at the lowest vertex; y within `merge` counts as a tie, broken by x.
    let y_min = out.iter().fold(f64::INFINITY, |m, p| m.min(p[1]));
    if let Some(start) = (0..out.len())
        .filter(|&i| out[i][1] <= y_min + merge)
        .min_by(|&i, &j| out[i][0].total_cmp(&out[j][0]))
    {
        out.rotate_left(start);
    }
    out
}

#[cfg(test)]
mod test {
    use super::*;
    use crate::halfplane::{Bound, HalfPlane};

    fn h(nx: f64, ny: f64, b: f64) -> HalfPlane {
        let n = nx.hypot(ny);
        HalfPlane {
            normal: [nx / n, ny / n],
            offset: b / n,
            cable: 0,
            bound: Bound::Max,
        }
    }

    fn both(planes: &HalfPlanes) -> (Polygon, Polygon) {
        (cui(planes), clip(planes))
    }

    #[test]
    fn degenerate_segment_comes_out_as_two_vertices() {
        // 0 ≤ λ₂ ≤ 0 (a flat strip), 0 ≤ λ₁ ≤ 1.
        let planes = HalfPlanes::new(
            vec![
                h(0.0, 1.0, 0.0),
                h(0.0, -1.0, 0.0),
                h(1.0, 0.0, 1.0),
                h(-1.0, 0.0, 0.0),
            ],
            2.0,
        );
        for p in [cui(&planes), clip(&planes)] {
            assert_eq!(p.vertices.len(), 2, "{p:?}");
            assert!(p.vertices.iter().flatten().all(|x| x.is_finite()));
            assert!(dist(p.vertices[0], [0.0, 0.0]) < 1e-12);
            assert!(dist(p.vertices[1], [1.0, 0.0]) < 1e-12);
        }
    }

    #[test]
    fn degenerate_point_comes_out_as_one_vertex() {
        // λ₁ = 0.5 and λ₂ = 0.25 exactly.
        let planes = HalfPlanes::new(
            vec![
                h(1.0, 0.0, 0.5),
                h(-1.0, 0.0, -0.5),
                h(0.0, 1.0, 0.25),
                h(0.0, -1.0, -0.25),
            ],
            2.0,
        );
        let (a, b) = both(&planes);
        for p in [a, b] {
            assert_eq!(p.vertices.len(), 1, "{p:?}");
            assert!(dist(p.vertices[0], [0.5, 0.25]) < 1e-12);
        }
    }

    #[test]
    fn crossing_strips_leave_nothing() {
        let planes = HalfPlanes::new(vec![h(1.0, 0.0, 0.0), h(-1.0, 0.0, -1.0)], 2.0);
        let (a, b) = both(&planes);
        assert!(a.is_empty() && b.is_empty());
    }

    #[test]
    fn redundant_line_through_a_vertex_is_no_extra_vertex() {
        // The unit square plus λ₁ + λ₂ ≤ 2 touching the corner (1, 1).
        let planes = HalfPlanes::new(
            vec![
                h(1.0, 0.0, 1.0),
                h(-1.0, 0.0, 0.0),
                h(0.0, 1.0, 1.0),
                h(0.0, -1.0, 0.0),
                h(1.0, 1.0, 2.0),
            ],
            2.0,
        );
        let (a, b) = both(&planes);
        assert_eq!(a.vertices.len(), 4);
        assert_eq!(b.vertices.len(), 4);
    }
}
