//! Area and centroid of the tension polygon by the shoelace formulas (\[P2\] eqs. 30–31).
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

use super::Polygon;
use crate::num::fmax;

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
        centroid_of(&self.vertices)
    }
}

/// [`Polygon::centroid`] of the vertices `v`.
pub(crate) fn centroid_of(v: &[[f64; 2]]) -> Option<[f64; 2]> {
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
        extent = fmax(fmax(extent, ax.abs()), ay.abs());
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
    fn segment_centroid_is_its_midpoint() {
        let seg = Polygon {
            vertices: vec![[0.0, 0.0], [2.0, 2.0]],
        };
        assert_eq!(seg.area(), 0.0);
        assert_eq!(seg.centroid(), Some([1.0, 1.0]));
    }
}
