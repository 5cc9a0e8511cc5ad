//! Bodies swept along a motion, and the motion itself.
//!
//! A motion from pose `S₀` to `S₁` is `p(s) = (1 − s)·p₀ + s·p₁` and
//! `R(s) = R₀·exp(s·[θ k]×)` with `R₀ᵀR₁ = exp([θ k]×)`, `θ ∈ [0, π]` (the geodesic, see
//! [`interpolate`]). A point `b` of the platform follows `x(s) = p(s) + R(s)·b`.
//!
//! **Pure translation** (`θ = 0`): every point moves on a segment, and the convex hull of
//! the body at both poses is exactly the swept volume's convex hull — exact.
//!
//! **Rotation**: the motion is cut into `k` equal pieces and each piece is covered by the
//! hull of the body at its two end poses, grown by the margin
//!
//! ```text
//! δ = ρ·(θ/k)²/8
//! ```
//!
//! where `ρ` is the largest distance of a vertex from the platform's origin. Proof: on a
//! piece, `x(t) − [(1 − t)·x(0) + t·x(1)] = −∫ G(t, τ)·x''(τ) dτ` with the linear
//! interpolation's Green function `G ≥ 0`, `∫G = t(1 − t)/2 ≤ 1/8`, and the translation
//! is linear so `‖x''‖ = (θ/k)²·‖k × (k × R₀b)‖ ≤ (θ/k)²·ρ`. Each vertex is therefore within
//! `δ` of the piece's hull, and so is the whole body (the hull of its vertices). Hence
//! `dist(body(s), O) ≥ dist(hull_piece, O) − δ` for every `s`: the swept distance
//! `min_pieces dist − δ` is conservative. `k = ⌈θ·√(ρ / (8·tolerance))⌉` keeps `δ ≤`
//! [`SweepOptions::tolerance`], up to [`SweepOptions::max_pieces`] (then `δ` is larger and
//! still reported by [`SweptBody::margin`]).

use crate::body::Body;
use crate::distance::Separation;
use crate::obstacle::ObstacleShape;
use cdpr_model::Pose;
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

/// How finely a rotating motion is subdivided.
///
/// # Example
/// ```
/// use cdpr_collide::SweepOptions;
/// let o = SweepOptions::default().with_tolerance(1e-5);
/// assert_eq!((o.tolerance, o.max_pieces), (1e-5, 64));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepOptions {
    /// Largest margin `δ` wanted, m. Default `1e-4`.
    pub tolerance: f64,
    /// Most pieces a motion is cut into. Default 64.
    pub max_pieces: usize,
}

impl Default for SweepOptions {
    fn default() -> Self {
        Self {
            tolerance: 1e-4,
            max_pieces: 64,
        }
    }
}

impl SweepOptions {
    /// Sets [`SweepOptions::tolerance`].
    pub fn with_tolerance(mut self, tolerance: f64) -> Self {
        self.tolerance = tolerance;
        self
    }

    /// Sets [`SweepOptions::max_pieces`].
    pub fn with_max_pieces(mut self, max_pieces: usize) -> Self {
        self.max_pieces = max_pieces;
        self
    }
}

/// How a motion rotating by `angle` is cut, for points at most `radius` from the origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Subdivision {
    /// Number of pieces `k ≥ 1`.
    pub pieces: usize,
    /// The margin `δ = radius·(angle/k)²/8`, m (zero for a translation).
    pub margin: f64,
}

/// The subdivision for a rotation by `angle` (rad) of points within `radius` (m) of the
/// origin: `k = ⌈angle·√(radius/(8·tolerance))⌉` clamped to `[1, max_pieces]`,
/// `δ = radius·(angle/k)²/8`.
///
/// # Example
/// ```
/// use cdpr_collide::{subdivision, SweepOptions};
/// let s = subdivision(0.5, 0.15, &SweepOptions::default());
/// assert_eq!(s.pieces, 7);
/// assert!((s.margin - 0.15 * (0.5f64 / 7.0).powi(2) / 8.0).abs() < 1e-18);
/// assert!(s.margin <= 1e-4);
/// assert_eq!(subdivision(0.0, 0.15, &SweepOptions::default()).margin, 0.0);
/// ```
pub fn subdivision(angle: f64, radius: f64, options: &SweepOptions) -> Subdivision {
    let angle = angle.abs();
    if angle == 0.0 || radius == 0.0 {
        return Subdivision {
            pieces: 1,
            margin: 0.0,
        };
    }
    let tol = options.tolerance.max(f64::MIN_POSITIVE);
    let wanted = (angle * (radius / (8.0 * tol)).sqrt()).ceil();
    let max = options.max_pieces.max(1);
    let pieces = if wanted.is_finite() && wanted < max as f64 {
        (wanted as usize).max(1)
    } else {
        max
    };
    let step = angle / pieces as f64;
    Subdivision {
        pieces,
        margin: radius * step * step / 8.0,
    }
}

/// The rotation angle `θ ∈ [0, π]` of `R₀ᵀR₁`, rad.
///
/// # Example
/// ```
/// use cdpr_collide::rotation_angle;
/// use cdpr_model::Pose;
/// let a = Pose::from_array([0.0, 0.0, 0.0, 0.0, 0.0, 0.2]);
/// let b = Pose::from_array([1.0, 0.0, 0.0, 0.0, 0.0, -0.3]);
/// assert!((rotation_angle(&a, &b) - 0.5).abs() < 1e-14);
/// ```
pub fn rotation_angle(from: &Pose, to: &Pose) -> f64 {
    relative(from, to).angle()
}

fn quat(r: &Matrix3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*r))
}

fn relative(from: &Pose, to: &Pose) -> UnitQuaternion<f64> {
    quat(&from.rotation()).inverse() * quat(&to.rotation())
}

/// The pose at `s ∈ [0, 1]` along the motion from `from` to `to`: position
/// `(1 − s)·p₀ + s·p₁`, rotation `R₀·exp(s·θ·[k]×)` (constant angular velocity along the
/// shortest rotation), returned as [`Pose::from_rotation`] of it.
///
/// # Example
/// ```
/// use cdpr_collide::interpolate;
/// use cdpr_model::Pose;
/// let a = Pose::from_array([0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
/// let b = Pose::from_array([1.0, 2.0, 0.0, 0.0, 0.0, 1.0]);
/// let m = interpolate(&a, &b, 0.5);
/// assert!((m.position.y - 1.0).abs() < 1e-15 && (m.euler.z - 0.5).abs() < 1e-14);
/// ```
pub fn interpolate(from: &Pose, to: &Pose, s: f64) -> Pose {
    let (p, r) = interpolate_rotation(from, to, s);
    Pose::from_rotation(p, &r)
}

/// As [`interpolate`], returning the position and the rotation matrix.
///
/// # Example
/// ```
/// use cdpr_collide::interpolate_rotation;
/// use cdpr_model::Pose;
/// let a = Pose::from_array([0.0; 6]);
/// let b = Pose::from_array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0]);
/// let (_, r) = interpolate_rotation(&a, &b, 0.25);
/// // A quarter of the way: 0.25 rad about X.
/// assert!((r[(2, 1)] - 0.25f64.sin()).abs() < 1e-15);
/// ```
pub fn interpolate_rotation(from: &Pose, to: &Pose, s: f64) -> (Vector3<f64>, Matrix3<f64>) {
    let rel = relative(from, to);
    let step = UnitQuaternion::from_scaled_axis(rel.scaled_axis() * s);
    let r = from.rotation() * step.to_rotation_matrix().into_inner();
    (from.position * (1.0 - s) + to.position * s, r)
}

/// A body swept along a motion: pieces (convex bodies) and a margin `δ ≥ 0` such that
/// every intermediate body lies within `δ` of the union of the pieces.
///
/// # Example
/// ```
/// use cdpr_collide::{Body, ObstacleShape, SweptBody};
/// use nalgebra::Vector3;
/// let swept = SweptBody::new(vec![Body::segment(&Vector3::zeros(), &Vector3::x()).unwrap()], 0.01);
/// let ball = ObstacleShape::sphere(Vector3::new(0.5, 1.0, 0.0), 0.5).unwrap();
/// assert!((swept.signed_distance(&ball).distance - 0.49).abs() < 1e-12);
/// ```
#[derive(Debug, Clone)]
pub struct SweptBody {
    pieces: Vec<Body>,
    margin: f64,
}

impl SweptBody {
    /// From its pieces (at least one) and margin, m.
    pub fn new(pieces: Vec<Body>, margin: f64) -> Self {
        Self { pieces, margin }
    }

    /// The pieces.
    pub fn pieces(&self) -> &[Body] {
        &self.pieces
    }

    /// The margin `δ`, m: zero when the sweep is exact (a translation).
    pub fn margin(&self) -> f64 {
        self.margin
    }

    /// Whether the pieces cover the sweep exactly (no margin).
    pub fn is_exact(&self) -> bool {
        self.margin == 0.0
    }

    /// `min_pieces signed_distance − δ`: a lower bound on the signed distance of every
    /// intermediate body, exact for a translation. An empty sweep is infinitely far.
    pub fn signed_distance(&self, obstacle: &ObstacleShape) -> Separation {
        let mut best: Option<Separation> = None;
        for piece in &self.pieces {
            let s = obstacle.signed_distance(piece);
            if best.is_none_or(|b| s.distance < b.distance) {
                best = Some(s);
            }
        }
        let mut s = best.unwrap_or(Separation {
            distance: f64::INFINITY,
            body_point: Vector3::zeros(),
            obstacle_point: Vector3::zeros(),
            normal: Vector3::z(),
        });
        s.distance -= self.margin;
        s
    }
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn interpolation_reaches_both_ends() {
        let a = Pose::from_array([0.1, 0.2, 0.3, 0.4, -0.5, 2.5]);
        let b = Pose::from_array([1.0, -2.0, 0.0, -2.9, 1.2, -2.5]);
        let (p0, r0) = interpolate_rotation(&a, &b, 0.0);
        let (p1, r1) = interpolate_rotation(&a, &b, 1.0);
        assert!((p0 - a.position).norm() < 1e-15 && (r0 - a.rotation()).norm() < 1e-12);
        assert!((p1 - b.position).norm() < 1e-15 && (r1 - b.rotation()).norm() < 1e-12);
        assert!(rotation_angle(&a, &b) <= std::f64::consts::PI);
    }

    #[test]
    fn subdivision_is_capped_and_reports_the_larger_margin() {
        let o = SweepOptions::default().with_max_pieces(2);
        let s = subdivision(3.0, 1.0, &o);
        assert_eq!(s.pieces, 2);
        assert!((s.margin - 1.5f64.powi(2) / 8.0).abs() < 1e-15);
    }
}
