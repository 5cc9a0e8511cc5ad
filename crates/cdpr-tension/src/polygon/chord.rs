//! The centroid lines of the tension polygon and their chords (\[P2\] eq. 32): the line
//! through the centroid at angle α from the λ₁ axis, clipped to the polygon.

use super::Polygon;
use serde::Serialize;

impl Polygon {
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
/// let a = cdpr_tension::polygon::paper_angles();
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
    /// use cdpr_tension::Chord;
    /// assert_eq!(Chord { alpha: 0.0, start: [0.0, 0.0], end: [3.0, 4.0] }.length(), 5.0);
    /// ```
    pub fn length(&self) -> f64 {
        (self.end[0] - self.start[0]).hypot(self.end[1] - self.start[1])
    }

    /// The point a fraction `s ∈ [0, 1]` of the way from `start` to `end`.
    ///
    /// # Example
    /// ```
    /// use cdpr_tension::Chord;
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

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn segment_chord_is_a_point_across_and_the_segment_along() {
        let seg = Polygon {
            vertices: vec![[0.0, 0.0], [2.0, 2.0]],
        };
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
