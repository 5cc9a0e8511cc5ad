//! The cable tension polygon (CTFR) of a redundancy-2 robot (\[P2\] §IV-A, B): the convex
//! set of λ with `t_min ≤ t_p + N·λ ≤ t_max`, as its vertices in counter-clockwise order.
//!
//! Two algorithms return the same polygon from the [`HalfPlanes`](crate::HalfPlanes):
//!
//! - [`pairwise_hull`] — \[P2\]'s method, faithfully: intersect every pair of the `2m`
//!   boundary lines, keep the points that satisfy all `2m` inequalities (within a
//!   tolerance), order them by **Graham's scan** ([`graham_scan`]). `O(m³)`.
//! - [`clip`] — the fast exact method: start from a polygon that holds the feasible set
//!   (two cables' strips crossing, or a large square) and clip it by each half-plane in
//!   turn (Sutherland–Hodgman), stopping as soon as it is empty. `O(m·k)` for `k`
//!   vertices; what [`TensionProblem::polygon`] uses.
//!
//! Both end with the same clean-up: vertices closer than the merge tolerance are merged
//! and vertices on the line through their neighbours are dropped, so a polygon that is a
//! segment comes out as two vertices and one that is a point as one, never with NaN.
//!
//! The polygon's geometry: membership and nearest points here, area and centroid
//! ([`Polygon::area`], [`Polygon::centroid`]) in `shoelace`, the centroid lines' chords
//! ([`Polygon::chord`]) in `chord`.

mod chord;
mod clip;
mod pairwise;
mod shoelace;
pub(crate) mod vertices;

pub use chord::{Chord, paper_angles};
pub use clip::clip;
pub(crate) use clip::clip_into;
pub use pairwise::{graham_scan, pairwise_hull};
pub(crate) use shoelace::centroid_of;

use crate::error::TensionError;
use crate::problem::TensionProblem;
use serde::Serialize;

/// Relative distance (times [`HalfPlanes::scale`](crate::HalfPlanes::scale)) below which two vertices are one, and a
/// vertex that close to the line through its neighbours is dropped.
pub const MERGE_TOLERANCE: f64 = 1e-10;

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

    /// Whether `p` lies in the polygon or within `tol` (N) of it.
    ///
    /// # Example
    /// ```
    /// use cdpr_tension::Polygon;
    /// let square = Polygon { vertices: vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]] };
    /// assert!(square.contains([0.5, 0.999], 0.0));
    /// assert!(!square.contains([0.5, 1.01], 1e-3));
    /// ```
    pub fn contains(&self, p: [f64; 2], tol: f64) -> bool {
        let v = &self.vertices;
        match v.len() {
            0 => false,
            1 | 2 => {
                let q = nearest_on_segment(v[0], v[v.len() - 1], p);
                (q[0] - p[0]).hypot(q[1] - p[1]) <= tol
            }
            n => (0..n).all(|k| {
                let (a, b) = (v[k], v[(k + 1) % n]);
                let e = [b[0] - a[0], b[1] - a[1]];
                let len = e[0].hypot(e[1]);
                (e[0] * (p[1] - a[1]) - e[1] * (p[0] - a[0])) / len >= -tol
            }),
        }
    }

    /// The point of the polygon nearest to `p` (N): `p` itself when inside, else the
    /// nearest point of the boundary; `None` for an empty polygon. With `p = 0` this is
    /// the minimum 2-norm tension distribution, as `‖t‖² = ‖t_p‖² + ‖λ‖²`.
    ///
    /// # Example
    /// ```
    /// use cdpr_tension::Polygon;
    /// let square = Polygon { vertices: vec![[1.0, 1.0], [2.0, 1.0], [2.0, 2.0], [1.0, 2.0]] };
    /// assert_eq!(square.nearest_point([0.0, 0.0]), Some([1.0, 1.0]));
    /// assert_eq!(square.nearest_point([1.5, 0.0]), Some([1.5, 1.0]));
    /// ```
    pub fn nearest_point(&self, p: [f64; 2]) -> Option<[f64; 2]> {
        let v = &self.vertices;
        if v.is_empty() {
            return None;
        }
        if v.len() >= 3 && self.contains(p, 0.0) {
            return Some(p);
        }
        let n = v.len();
        let mut best = v[0];
        let mut best_d = f64::INFINITY;
        for k in 0..n {
            let q = nearest_on_segment(v[k], v[(k + 1) % n], p);
            let d = (q[0] - p[0]).hypot(q[1] - p[1]);
            if d < best_d {
                best_d = d;
                best = q;
            }
        }
        Some(best)
    }
}

impl TensionProblem {
    /// The tension polygon for `r = 2`, by half-plane clipping ([`clip`] of
    /// [`TensionProblem::half_planes`]); empty when no tensions meet the bounds.
    ///
    /// # Errors
    /// [`TensionError::Redundancy`] unless `r = 2`.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::TensionProblem;
    /// use nalgebra::Matrix3xX;
    /// // Cables along +x, −x, +y, −y and +z holding 9.81 N; 1 ≤ t ≤ 100 N.
    /// let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
    ///     1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0,
    /// ]));
    /// let p = TensionProblem::new(&j, &[0.0, 0.0, -9.81], &[1.0; 5], &[100.0; 5], Pose::from_array([0.0; 6])).unwrap();
    /// let poly = p.polygon().unwrap();
    /// // Each opposed pair moves along one axis of λ: t = |λ_k|/√2 ∈ [1, 100] N, a square
    /// // of side 99·√2 N.
    /// assert_eq!(poly.vertices.len(), 4);
    /// assert!((poly.area() - 2.0 * 99.0f64.powi(2)).abs() < 1e-9);
    /// ```
    pub fn polygon(&self) -> Result<Polygon, TensionError> {
        Ok(clip(&self.half_planes()?))
    }
}

pub(crate) fn cross(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

pub(crate) fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (a[0] - b[0], a[1] - b[1]);
    (dx * dx + dy * dy).sqrt()
}

fn nearest_on_segment(a: [f64; 2], b: [f64; 2], p: [f64; 2]) -> [f64; 2] {
    let e = [b[0] - a[0], b[1] - a[1]];
    let ee = e[0] * e[0] + e[1] * e[1];
    if ee == 0.0 {
        return a;
    }
    let s = (((p[0] - a[0]) * e[0] + (p[1] - a[1]) * e[1]) / ee).clamp(0.0, 1.0);
    [a[0] + s * e[0], a[1] + s * e[1]]
}

/// The clean-up both methods share: merge consecutive vertices closer than `merge`, drop
/// vertices within `merge` of the line through their neighbours, and start at the lowest
/// vertex. Input must be a convex polygon's vertices in counter-clockwise order.
pub(crate) fn canonical(mut v: Vec<[f64; 2]>, merge: f64) -> Vec<[f64; 2]> {
    let n = canonical_in_place(&mut v, merge);
    v.truncate(n);
    v
}

/// [`canonical`] in place: the clean polygon is `v[..n]` for the `n` returned.
pub(crate) fn canonical_in_place(v: &mut [[f64; 2]], merge: f64) -> usize {
    // Merge near-duplicates (cyclically); `v[..n]` holds the vertices kept so far.
    let mut n = 0;
    for k in 0..v.len() {
        let p = v[k];
        if n == 0 || dist(p, v[n - 1]) > merge {
            v[n] = p;
            n += 1;
        }
    }
    while n > 1 && dist(v[0], v[n - 1]) <= merge {
        n -= 1;
    }
    // Drop (near-)collinear vertices.
    while n > 2 {
        let on_a_neighbours_line = |i: usize| {
            // The cyclic neighbours without `%` (an integer division each).
            let prev = if i == 0 { n - 1 } else { i - 1 };
            let next = if i + 1 == n { 0 } else { i + 1 };
            let (a, b, c) = (v[prev], v[i], v[next]);
            let base = dist(a, c);
            let off_line = if base > 0.0 {
                cross(a, c, b).abs() / base
            } else {
                dist(a, b)
            };
            // b lies on segment ac (or a and c coincide): it is not a vertex.
            let between = (b[0] - a[0]) * (c[0] - a[0]) + (b[1] - a[1]) * (c[1] - a[1]) >= 0.0
                && (b[0] - c[0]) * (a[0] - c[0]) + (b[1] - c[1]) * (a[1] - c[1]) >= 0.0;
            off_line <= merge && (between || base <= merge)
        };
        let Some(i) = (0..n).find(|&i| on_a_neighbours_line(i)) else {
            break;
        };
        v.copy_within(i + 1..n, i);
        n -= 1;
    }
    if n == 2 && dist(v[0], v[1]) <= merge {
        n = 1;
    }
    // Start at the lowest vertex; y within `merge` counts as a tie, broken by x.
    let out = &mut v[..n];
    let y_min = out.iter().fold(f64::INFINITY, |m, p| m.min(p[1]));
    if let Some(start) = (0..n)
        .filter(|&i| out[i][1] <= y_min + merge)
        .min_by(|&i, &j| out[i][0].total_cmp(&out[j][0]))
    {
        out.rotate_left(start);
    }
    n
}

#[cfg(test)]
mod test {
    use super::*;
    use crate::halfplane::{HalfPlane, HalfPlanes};
    use crate::problem::Bound;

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
        (pairwise_hull(planes), clip(planes))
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
        for p in [pairwise_hull(&planes), clip(&planes)] {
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
