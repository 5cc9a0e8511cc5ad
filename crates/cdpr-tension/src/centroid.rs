//! Area and centroid of the tension polygon by the shoelace formulas (\[P2\] eqs. 30–31),
//! and the centroid lines with their chords (\[P2\] eq. 32).
//!
//! For vertices `(x_k, y_k)`, `k = 0 … n−1`, with the closing edge `n−1 → 0` included:
//!
//! ```text
//! A   = ½ · Σ_k (x_k·y_{k+1} − x_{k+1}·y_k)
//! λc1 = 1/(6A) · Σ_k (x_k + x_{k+1})·(x_k·y_{k+1} − x_{k+1}·y_k)
//! λc2 = 1/(6A) · Σ_k (y_k + y_{k+1})·(x_k·y_{k+1} − x_{k+1}·y_k)
//! ```
//!
//! (A widely used MATLAB implementation leaves out the closing edge and finds a unit
//! square's area to be 1.5.) The sums run on coordinates relative to the first vertex,
//! which is the same formula with less cancellation. A polygon of zero area (a point or a
//! segment) has as centroid the midpoint of its two extreme vertices.

use crate::polygon::Polygon;
use serde::Serialize;

impl Polygon {
    /// The signed area `A` (N², positive for counter-clockwise vertices), shoelace formula
    /// with the closing edge.
    ///
    /// # Example
    /// ```
    /// use cdpr_tension::Polygon;
    /// let square = Polygon { vertices: vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]] };
    /// assert_eq!(square.area(), 1.0);
    /// ```
    pub fn area(&self) -> f64 {
        let v = &self.vertices;
        if v.len() < 3 {
            return 0.0;
        }
        let o = v[0];
        let mut twice = 0.0;
        let mut a = v[v.len() - 1];
        for &b in v {
            twice += (a[0] - o[0]) * (b[1] - o[1]) - (b[0] - o[0]) * (a[1] - o[1]);
            a = b;
        }
        0.5 * twice
    }

    /// The centroid `(λc1, λc2)` (N) by \[P2\] eqs. 30–31, or `None` for an empty polygon.
    /// Zero area (a point, a segment): the midpoint of the two vertices farthest apart.
    ///
    /// # Example
    /// ```
    /// use cdpr_tension::Polygon;
    /// let triangle = Polygon { vertices: vec![[0.0, 0.0], [3.0, 0.0], [0.0, 3.0]] };
    /// assert_eq!(triangle.area(), 4.5);
    /// assert_eq!(triangle.centroid(), Some([1.0, 1.0]));
    /// ```
    pub fn centroid(&self) -> Option<[f64; 2]> {
        let v = &self.vertices;
        match v.len() {
            0 => return None,
            1 => return Some(v[0]),
            _ => {}
        }
        let o = v[0];
        let (mut twice, mut cx, mut cy) = (0.0, 0.0, 0.0);
        let mut extent = 0.0f64;
        let mut a = v[v.len() - 1];
        for &b in v {
            let (ax, ay, bx, by) = (a[0] - o[0], a[1] - o[1], b[0] - o[0], b[1] - o[1]);
            let c = ax * by - bx * ay;
            twice += c;
            cx += (ax + bx) * c;
            cy += (ay + by) * c;
            extent = crate::nullspace::fmax(crate::nullspace::fmax(extent, ax.abs()), ay.abs());
            a = b;
        }
        if twice.abs() > 1e-14 * extent * extent {
            let a6 = 3.0 * twice;
            return Some([o[0] + cx / a6, o[1] + cy / a6]);
        }
        // Zero area: midpoint of the farthest pair.
        let mut best = (0, 0, -1.0);
        for i in 0..v.len() {
            for j in i + 1..v.len() {
                let d = (v[i][0] - v[j][0]).hypot(v[i][1] - v[j][1]);
                if d > best.2 {
                    best = (i, j, d);
                }
            }
        }
        let (a, b) = (v[best.0], v[best.1]);
        Some([0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])])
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

    /// The chord of the polygon along the centroid line through `center` at angle `alpha`
    /// (rad) from the λ₁ axis (\[P2\] eq. 32: `λ₂ = tan α·(λ₁ − λc1) + λc2`; α = π/2 is
    /// `λ₁ = λc1`), clipped to the polygon (Cyrus–Beck). `None` when the line misses it.
    ///
    /// # Example
    /// ```
    /// use cdpr_tension::Polygon;
    /// let square = Polygon { vertices: vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]] };
    /// let chord = square.chord([1.0, 1.0], std::f64::consts::FRAC_PI_4).unwrap();
    /// assert!((chord.start[0]).abs() < 1e-15 && (chord.end[1] - 2.0).abs() < 1e-15);
    /// assert!((chord.length() - 8f64.sqrt()).abs() < 1e-15);
    /// ```
    pub fn chord(&self, center: [f64; 2], alpha: f64) -> Option<Chord> {
        let v = &self.vertices;
        let d = [alpha.cos(), alpha.sin()];
        let at = |s: f64| [center[0] + s * d[0], center[1] + s * d[1]];
        let scale = v
            .iter()
            .fold(1.0f64, |m, p| m.max(p[0].abs()).max(p[1].abs()));
        let tol = 1e-12 * scale;
        match v.len() {
            0 => None,
            1 => {
                let off = (v[0][0] - center[0]) * d[1] - (v[0][1] - center[1]) * d[0];
                (off.abs() <= tol).then_some(Chord {
                    alpha,
                    start: v[0],
                    end: v[0],
                })
            }
            2 => {
                // Line against segment.
                let (a, b) = (v[0], v[1]);
                let e = [b[0] - a[0], b[1] - a[1]];
                let den = e[0] * d[1] - e[1] * d[0];
                let off_a = (a[0] - center[0]) * d[1] - (a[1] - center[1]) * d[0];
                if den.abs() <= 1e-14 * e[0].hypot(e[1]) {
                    // Parallel: the chord is the whole segment if they are collinear.
                    if off_a.abs() > tol {
                        return None;
                    }
                    let sa = (a[0] - center[0]) * d[0] + (a[1] - center[1]) * d[1];
                    let sb = (b[0] - center[0]) * d[0] + (b[1] - center[1]) * d[1];
                    let (lo, hi) = if sa <= sb { (a, b) } else { (b, a) };
                    return Some(Chord {
                        alpha,
                        start: lo,
                        end: hi,
                    });
                }
                let u = -off_a / den;
                if !(-1e-12..=1.0 + 1e-12).contains(&u) {
                    return None;
                }
                let p = [a[0] + u * e[0], a[1] + u * e[1]];
                Some(Chord {
                    alpha,
                    start: p,
                    end: p,
                })
            }
            n => {
                let (mut s_lo, mut s_hi) = (f64::NEG_INFINITY, f64::INFINITY);
                for k in 0..n {
                    let (a, b) = (v[k], v[(k + 1) % n]);
                    let e = [b[0] - a[0], b[1] - a[1]];
                    let len = e[0].hypot(e[1]);
                    // Inside is to the left: (e × (c + s·d − a)) / |e| ≥ 0.
                    let num = (e[0] * (center[1] - a[1]) - e[1] * (center[0] - a[0])) / len;
                    let den = (e[0] * d[1] - e[1] * d[0]) / len;
                    if den.abs() <= 1e-15 {
                        if num < -tol {
                            return None;
                        }
                        continue;
                    }
                    let s = -num / den;
                    if den > 0.0 {
                        s_lo = s_lo.max(s);
                    } else {
                        s_hi = s_hi.min(s);
                    }
                }
                if s_lo > s_hi + tol {
                    return None;
                }
                let s_hi = s_hi.max(s_lo);
                Some(Chord {
                    alpha,
                    start: at(s_lo),
                    end: at(s_hi),
                })
            }
        }
    }
}

/// \[P2\]'s twelve centroid-line angles `α_k = −5π/12 + k·π/12`, `k = 0 … 11` (rad).
///
/// # Example
/// ```
/// let a = cdpr_tension::centroid::paper_angles();
/// assert!((a[0] + 5.0 * std::f64::consts::PI / 12.0).abs() < 1e-15);
/// assert!((a[11] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
/// ```
pub fn paper_angles() -> [f64; 12] {
    std::array::from_fn(|k| (k as f64 - 5.0) * std::f64::consts::PI / 12.0)
}

/// A chord `[B_min, B_max]` of the polygon on a centroid line: `start` is the end with
/// the smaller coordinate along the direction `(cos α, sin α)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Chord {
    /// The line's angle from the λ₁ axis, rad.
    pub alpha: f64,
    /// `B_min`, N.
    pub start: [f64; 2],
    /// `B_max`, N.
    pub end: [f64; 2],
}

impl Chord {
    /// Length of the chord, N.
    ///
    /// # Example
    /// ```
    /// use cdpr_tension::centroid::Chord;
    /// assert_eq!(Chord { alpha: 0.0, start: [0.0, 0.0], end: [3.0, 4.0] }.length(), 5.0);
    /// ```
    pub fn length(&self) -> f64 {
        (self.end[0] - self.start[0]).hypot(self.end[1] - self.start[1])
    }

    /// The point a fraction `s ∈ [0, 1]` of the way from `start` to `end`.
    ///
    /// # Example
    /// ```
    /// use cdpr_tension::centroid::Chord;
    /// let c = Chord { alpha: 0.0, start: [0.0, 1.0], end: [4.0, 1.0] };
    /// assert_eq!(c.point(0.25), [1.0, 1.0]);
    /// ```
    pub fn point(&self, s: f64) -> [f64; 2] {
        [
            self.start[0] + s * (self.end[0] - self.start[0]),
            self.start[1] + s * (self.end[1] - self.start[1]),
        ]
    }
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

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn unit_square_area_is_one_not_one_and_a_half() {
        // The closing edge (0,1) → (0,0) matters when the polygon does not start at 0.
        let sq = Polygon {
            vertices: vec![[1.0, 1.0], [2.0, 1.0], [2.0, 2.0], [1.0, 2.0]],
        };
        assert_eq!(sq.area(), 1.0);
        assert_eq!(sq.centroid(), Some([1.5, 1.5]));
    }

    #[test]
    fn segment_centroid_is_its_midpoint_and_chord_a_point() {
        let seg = Polygon {
            vertices: vec![[0.0, 0.0], [2.0, 2.0]],
        };
        assert_eq!(seg.centroid(), Some([1.0, 1.0]));
        let c = seg.chord([1.0, 1.0], -std::f64::consts::FRAC_PI_4).unwrap();
        assert!((c.start[0] - 1.0).abs() < 1e-15 && c.length() < 1e-15);
        let along = seg.chord([1.0, 1.0], std::f64::consts::FRAC_PI_4).unwrap();
        assert!((along.length() - 8f64.sqrt()).abs() < 1e-15);
    }

    #[test]
    fn vertical_centroid_line_alpha_half_pi() {
        let sq = Polygon {
            vertices: vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
        };
        let c = sq.chord([0.5, 0.5], std::f64::consts::FRAC_PI_2).unwrap();
        assert!((c.start[0] - 0.5).abs() < 1e-15 && c.start[1].abs() < 1e-15);
        assert!((c.end[1] - 1.0).abs() < 1e-15);
    }
}
