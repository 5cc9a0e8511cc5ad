//! \[P2\]'s polygon method: the pairwise intersections of the boundary lines that lie
//! inside every half-plane, ordered by Graham's scan.

use super::{MERGE_TOLERANCE, Polygon, canonical, cross, dist};
use crate::halfplane::HalfPlanes;

/// \[P2\]'s method: every pairwise intersection of the `2m` lines `normal·λ = offset`, the
/// ones inside every half-plane, ordered by Graham's scan.
///
/// # Example
/// ```
/// use cdpr_tension::{Bound, HalfPlane, HalfPlanes};
/// use cdpr_tension::polygon::pairwise_hull;
/// let h = |nx: f64, ny: f64, b: f64| HalfPlane { normal: [nx, ny], offset: b, cable: 0, bound: Bound::Max };
/// // The unit square 0 ≤ λ₁, λ₂ ≤ 1.
/// let planes = HalfPlanes::new(vec![h(1.0, 0.0, 1.0), h(-1.0, 0.0, 0.0), h(0.0, 1.0, 1.0), h(0.0, -1.0, 0.0)], 2.0);
/// assert_eq!(pairwise_hull(&planes).vertices, vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]);
/// ```
pub fn pairwise_hull(planes: &HalfPlanes) -> Polygon {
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
