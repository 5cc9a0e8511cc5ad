//! The convex bodies whose distance to the obstacles is measured: a point, a cable segment,
//! a swept triangle, the platform's box at a pose, or the convex hull of a few points (the
//! platform's swept body).
//!
//! A [`Body`] is described by its support function `h(n) = max_{x ∈ body} n·x`, which is
//! all GJK needs: the hull of points is never built, so coincident or coplanar points (a
//! zero-length sweep, a flat triangle) are handled exactly.

use crate::convert::{iso, na, vec};
use crate::error::{CollideError, MAX_COORDINATE, check_point, check_positive, usable};
use nalgebra::{Matrix3, Vector3};
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::{Pose as Iso, Vector};
use parry3d_f64::shape::{Cuboid, SupportMap};

/// Most points a [`Body`] stores inline (the 16 vertices of a box at two poses).
pub const INLINE_POINTS: usize = 16;

/// The convex hull of up to [`INLINE_POINTS`] points, stored inline, or of more on the
/// heap; its support function is the largest `n·x` over the points.
// Inline on purpose: the platform's swept hull (16 vertices) is built per query, and a
// heap allocation would cost as much as the GJK query itself.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub(crate) enum PointHull {
    Inline {
        pts: [Vector; INLINE_POINTS],
        len: usize,
    },
    Heap(Vec<Vector>),
}

impl PointHull {
    pub(crate) fn new(points: &[Vector]) -> Self {
        if points.len() <= INLINE_POINTS {
            let mut pts = [Vector::ZERO; INLINE_POINTS];
            pts[..points.len()].copy_from_slice(points);
            Self::Inline {
                pts,
                len: points.len(),
            }
        } else {
            Self::Heap(points.to_vec())
        }
    }

    pub(crate) fn points(&self) -> &[Vector] {
        match self {
            Self::Inline { pts, len } => &pts[..*len],
            Self::Heap(v) => v,
        }
    }

    pub(crate) fn aabb(&self) -> Aabb {
        let pts = self.points();
        let mut mins = pts[0];
        let mut maxs = pts[0];
        for p in &pts[1..] {
            mins = mins.min(*p);
            maxs = maxs.max(*p);
        }
        Aabb::new(mins, maxs)
    }
}

impl SupportMap for PointHull {
    #[inline]
    fn local_support_point(&self, dir: Vector) -> Vector {
        let pts = self.points();
        let mut best = pts[0];
        let mut best_dot = best.dot(dir);
        for p in &pts[1..] {
            let d = p.dot(dir);
            if d > best_dot {
                best_dot = d;
                best = *p;
            }
        }
        best
    }
}

/// The segment `[a, b]` (a point when `a = b`): the core of a sphere or a capsule.
#[derive(Debug, Clone, Copy)]
pub(crate) struct SegmentCore {
    pub(crate) a: Vector,
    pub(crate) b: Vector,
}

impl SupportMap for SegmentCore {
    #[inline]
    fn local_support_point(&self, dir: Vector) -> Vector {
        if self.a.dot(dir) >= self.b.dot(dir) {
            self.a
        } else {
            self.b
        }
    }
}

#[derive(Debug, Clone)]
#[allow(clippy::large_enum_variant)] // inline points, see `PointHull`
enum Kind {
    Cuboid { shape: Cuboid, pose: Iso },
    Hull(PointHull),
}

/// A convex body in the world frame (metres): what the distance queries measure from.
///
/// # Example
/// ```
/// use cdpr_collide::{Body, ObstacleShape};
/// use nalgebra::Vector3;
/// let cable = Body::segment(&Vector3::new(0.0, 0.0, 0.0), &Vector3::new(1.0, 0.0, 0.0)).unwrap();
/// let ball = ObstacleShape::sphere(Vector3::new(0.5, 0.0, 0.3), 0.1).unwrap();
/// assert!((ball.signed_distance(&cable).distance - 0.2).abs() < 1e-12);
/// ```
#[derive(Debug, Clone)]
pub struct Body {
    kind: Kind,
    radius: f64,
}

impl Body {
    /// The single point `p`.
    ///
    /// # Errors
    /// [`CollideError::NonFiniteInput`] for a NaN or infinite coordinate.
    pub fn point(p: &Vector3<f64>) -> Result<Self, CollideError> {
        Self::hull(&[*p])
    }

    /// The segment `[a, b]` (a cable).
    ///
    /// # Errors
    /// [`CollideError::NonFiniteInput`] for a NaN or infinite coordinate.
    pub fn segment(a: &Vector3<f64>, b: &Vector3<f64>) -> Result<Self, CollideError> {
        Self::hull(&[*a, *b])
    }

    /// The triangle `(a, b, c)` (a cable's swept surface); it may be degenerate.
    ///
    /// # Errors
    /// [`CollideError::NonFiniteInput`] for a NaN or infinite coordinate.
    pub fn triangle(
        a: &Vector3<f64>,
        b: &Vector3<f64>,
        c: &Vector3<f64>,
    ) -> Result<Self, CollideError> {
        Self::hull(&[*a, *b, *c])
    }

    /// The convex hull of `points` (at least one), which may be coplanar or repeated.
    ///
    /// # Errors
    /// [`CollideError::NonFiniteInput`] for a NaN or infinite coordinate or no point.
    pub fn hull(points: &[Vector3<f64>]) -> Result<Self, CollideError> {
        if points.is_empty() {
            return Err(CollideError::NonFiniteInput {
                what: "an empty point set".into(),
            });
        }
        if let Some(i) = points.iter().position(|p| !usable(p)) {
            check_point(&format!("point {i}"), &points[i])?;
        }
        let pts: Vec<Vector> = points.iter().map(vec).collect();
        Ok(Self::from_glam_points(&pts))
    }

    /// The box of half side lengths `half_extents` centred at `center` with orientation
    /// `rotation` (a rotation matrix): the points `center + R·x`, `|x_k| ≤ half_extents_k`.
    ///
    /// # Errors
    /// [`CollideError::NonPositive`] for a side ≤ 0, [`CollideError::NonFinite`] or
    /// [`CollideError::NonFiniteInput`] for NaN input.
    pub fn cuboid(
        center: &Vector3<f64>,
        half_extents: &Vector3<f64>,
        rotation: &Matrix3<f64>,
    ) -> Result<Self, CollideError> {
        // The names are formatted only on failure: this runs on every clearance query.
        if !half_extents
            .iter()
            .all(|x| *x > 0.0 && *x <= MAX_COORDINATE)
        {
            for k in 0..3 {
                check_positive(&format!("half_extents[{k}]"), half_extents[k])?;
            }
        }
        check_point("box centre", center)?;
        if !rotation.iter().all(|x| x.is_finite()) {
            return Err(CollideError::NonFiniteInput {
                what: "box rotation".into(),
            });
        }
        Ok(Self {
            kind: Kind::Cuboid {
                shape: Cuboid::new(vec(half_extents)),
                pose: iso(center, rotation),
            },
            radius: 0.0,
        })
    }

    /// The box of half extents `half_extents` placed by `pose`, both already checked (the
    /// placement of [`crate::OrientedPlatform`], which converts its rotation once).
    pub(crate) fn cuboid_placed(half_extents: Vector, pose: Iso) -> Self {
        Self {
            kind: Kind::Cuboid {
                shape: Cuboid::new(half_extents),
                pose,
            },
            radius: 0.0,
        }
    }

    pub(crate) fn from_glam_points(points: &[Vector]) -> Self {
        Self {
            kind: Kind::Hull(PointHull::new(points)),
            radius: 0.0,
        }
    }

    /// This body grown by `radius` (m): the points within `radius` of it. A point grown
    /// by `r` is a sphere, a segment grown by `r` a cable of diameter `2r`. Distances are
    /// measured to the original body and `radius` is subtracted, which is exact.
    ///
    /// # Errors
    /// [`CollideError::NonFinite`] for NaN; a negative radius is
    /// [`CollideError::NonPositive`] (zero is allowed and changes nothing).
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{Body, ObstacleShape};
    /// use nalgebra::Vector3;
    /// let ball = Body::point(&Vector3::new(0.0, 0.0, 1.0)).unwrap().with_radius(0.25).unwrap();
    /// let floor = ObstacleShape::sphere(Vector3::zeros(), 0.5).unwrap();
    /// assert!((floor.signed_distance(&ball).distance - 0.25).abs() < 1e-12);
    /// ```
    pub fn with_radius(mut self, radius: f64) -> Result<Self, CollideError> {
        if radius != 0.0 {
            check_positive("radius", radius)?;
        }
        self.radius = radius;
        Ok(self)
    }

    /// The radius the body is grown by, m (zero unless set by [`Body::with_radius`]).
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The support point `argmax_{x ∈ body} n·x` in the world frame (any maximiser).
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::Body;
    /// use nalgebra::{Matrix3, Vector3};
    /// let b = Body::cuboid(&Vector3::zeros(), &Vector3::new(0.1, 0.2, 0.3), &Matrix3::identity()).unwrap();
    /// assert_eq!(b.support(&Vector3::new(1.0, -1.0, 1.0)), Vector3::new(0.1, -0.2, 0.3));
    /// ```
    pub fn support(&self, n: &Vector3<f64>) -> Vector3<f64> {
        let (shape, pose) = self.support_map();
        let p = na(shape.support_point(&pose, vec(n)));
        match n.try_normalize(0.0) {
            Some(u) if self.radius > 0.0 => p + u * self.radius,
            _ => p,
        }
    }

    /// The axis-aligned bounding box, metres.
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::Body;
    /// use nalgebra::Vector3;
    /// let t = Body::triangle(&Vector3::zeros(), &Vector3::x(), &Vector3::new(0.0, 2.0, -1.0)).unwrap();
    /// let aabb = t.aabb();
    /// assert_eq!((aabb.min, aabb.max), (Vector3::new(0.0, 0.0, -1.0), Vector3::new(1.0, 2.0, 0.0)));
    /// ```
    pub fn aabb(&self) -> cdpr_model::Aabb {
        let a = self.parry_aabb();
        cdpr_model::Aabb::new(na(a.mins), na(a.maxs))
    }

    pub(crate) fn parry_aabb(&self) -> Aabb {
        let mut a = match &self.kind {
            Kind::Cuboid { shape, pose } => shape.aabb(pose),
            Kind::Hull(h) => h.aabb(),
        };
        a.mins -= Vector::splat(self.radius);
        a.maxs += Vector::splat(self.radius);
        a
    }

    /// The point, when the body's core is a single point.
    pub(crate) fn single_point(&self) -> Option<Vector> {
        match &self.kind {
            Kind::Hull(h) if h.points().len() == 1 => Some(h.points()[0]),
            _ => None,
        }
    }

    /// The box and its pose, when the body's core is a box.
    pub(crate) fn as_cuboid(&self) -> Option<(&Cuboid, &Iso)> {
        match &self.kind {
            Kind::Cuboid { shape, pose } => Some((shape, pose)),
            Kind::Hull(_) => None,
        }
    }

    /// The support map of the core (without the radius) and its pose, for GJK.
    pub(crate) fn support_map(&self) -> (&dyn SupportMap, Iso) {
        match &self.kind {
            Kind::Cuboid { shape, pose } => (shape, *pose),
            Kind::Hull(h) => (h, Iso::IDENTITY),
        }
    }
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn hull_rejects_nan_and_empty_input() {
        assert!(matches!(
            Body::segment(&Vector3::zeros(), &Vector3::new(f64::NAN, 0.0, 0.0)),
            Err(CollideError::NonFiniteInput { .. })
        ));
        assert!(Body::hull(&[]).is_err());
    }

    #[test]
    fn large_hulls_go_to_the_heap_and_keep_their_support() {
        let pts: Vec<_> = (0..40)
            .map(|i| Vector3::new(f64::from(i).cos(), f64::from(i).sin(), 0.0))
            .collect();
        let b = Body::hull(&pts).unwrap();
        let s = b.support(&Vector3::x());
        assert_eq!(s, pts[0]);
    }
}
