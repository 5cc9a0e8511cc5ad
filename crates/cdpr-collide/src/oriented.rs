//! The platform at one fixed orientation, placed at many positions: what a planner that
//! only translates the platform asks on every query. `R(θ)` (three `sin_cos`), its
//! quaternion for parry and the rotated vertices `R·v` are computed once; a placement is
//! then `p + R·c` and a translation's swept hull the 16 points `p + R·v`, `q + R·v`, the
//! very arithmetic of [`PlatformShape::at`] and [`PlatformShape::swept`], so the bodies
//! are the same to the bit.

use crate::body::Body;
use crate::convert::{rot, vec};
use crate::error::{CollideError, usable};
use crate::platform::PlatformShape;
use crate::swept::{SweepOptions, SweptBody, rotation_angle};
use cdpr_model::Pose;
use nalgebra::{Matrix3, Vector3};
use parry3d_f64::math::{Pose as Iso, Rotation, Vector};

/// [`PlatformShape`] at the fixed orientation `θ` (roll, pitch, yaw, rad).
///
/// # Example
/// ```
/// use cdpr_collide::{OrientedPlatform, PlatformShape};
/// use cdpr_model::Pose;
/// use nalgebra::Vector3;
/// let shape = PlatformShape::cuboid(Vector3::new(0.2, 0.2, 0.1)).unwrap();
/// let theta = Vector3::new(0.0, 0.0, 0.3);
/// let oriented = OrientedPlatform::new(shape, theta);
/// let p = Vector3::new(1.0, 0.75, 1.0);
/// let fast = oriented.at(&p).unwrap();
/// let slow = shape.at(&Pose::new(p, theta)).unwrap();
/// assert_eq!(fast.aabb(), slow.aabb());
/// ```
#[derive(Debug, Clone)]
pub struct OrientedPlatform {
    shape: PlatformShape,
    orientation: Vector3<f64>,
    rotation: Matrix3<f64>,
    /// `R(θ)`'s quaternion, `R·c` and the half extents, when every placement of a usable
    /// position can take the short way (a box whose sizes are usable coordinates).
    boxed: Option<(Rotation, Vector3<f64>, Vector)>,
    /// `R·v` for the shape's vertices `v`, in [`PlatformShape::vertices`]' order.
    turned: Vec<Vector3<f64>>,
    /// Whether [`rotation_angle`] of `θ` to itself is exactly 0, so that a translation's
    /// sweep is one hull without margin (else every sweep takes [`PlatformShape::swept`]).
    still: bool,
}

impl OrientedPlatform {
    /// The shape at orientation `orientation` (rad; [`Pose::rotation`]'s convention).
    pub fn new(shape: PlatformShape, orientation: Vector3<f64>) -> Self {
        let r: Matrix3<f64> = Pose::new(Vector3::zeros(), orientation).rotation();
        let finite = r.iter().all(|x| x.is_finite());
        let boxed = shape
            .half_extents()
            .filter(|h| finite && usable(h))
            .map(|h| (rot(&r), r * shape.center(), vec(&h)));
        let turned = shape.vertices().iter().map(|v| r * v).collect();
        let at_rest = Pose::new(Vector3::zeros(), orientation);
        Self {
            shape,
            orientation,
            rotation: r,
            boxed,
            turned,
            still: rotation_angle(&at_rest, &at_rest) == 0.0,
        }
    }

    /// The orientation, rad.
    pub fn orientation(&self) -> Vector3<f64> {
        self.orientation
    }

    /// `R(θ)`, as [`Pose::rotation`] gives it.
    pub fn rotation(&self) -> &Matrix3<f64> {
        &self.rotation
    }

    /// The shape.
    pub fn shape(&self) -> &PlatformShape {
        &self.shape
    }

    /// The platform with its reference point at `p` (m): `shape.at(&Pose::new(p, θ))`.
    ///
    /// # Errors
    /// As [`PlatformShape::at`].
    pub fn at(&self, p: &Vector3<f64>) -> Result<Body, CollideError> {
        if let Some((rotation, centre, half)) = &self.boxed {
            let c = p + centre;
            if usable(p) && usable(&c) {
                return Ok(Body::cuboid_placed(
                    *half,
                    Iso::from_parts(vec(&c), *rotation),
                ));
            }
        }
        self.shape.at(&Pose::new(*p, self.orientation))
    }

    /// The body swept by the translation from `a` to `b` (m):
    /// `shape.swept(&Pose::new(a, θ), &Pose::new(b, θ), options)`, the hull of the
    /// vertices at both ends.
    ///
    /// # Errors
    /// As [`PlatformShape::swept`].
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{ObstacleShape, OrientedPlatform, PlatformShape, SweepOptions};
    /// use nalgebra::Vector3;
    /// let cyl = ObstacleShape::cylinder(Vector3::new(0.5, 0.75, 0.5), Vector3::new(1.5, 0.75, 0.5), 0.25).unwrap();
    /// let shape = PlatformShape::cuboid(Vector3::new(0.2, 0.2, 0.1)).unwrap();
    /// let oriented = OrientedPlatform::new(shape, Vector3::zeros());
    /// // Sliding along y under the cylinder, 0.1 m below it at y = 0.75.
    /// let (a, b) = (Vector3::new(1.0, 0.2, 0.9), Vector3::new(1.0, 1.3, 0.9));
    /// let swept = oriented.swept(&a, &b, &SweepOptions::default()).unwrap();
    /// assert!((swept.signed_distance(&cyl).distance - 0.1).abs() < 1e-12);
    /// ```
    pub fn swept(
        &self,
        a: &Vector3<f64>,
        b: &Vector3<f64>,
        options: &SweepOptions,
    ) -> Result<SweptBody, CollideError> {
        let moved = (b - a).norm();
        let finite = |p: &Vector3<f64>| usable(p) && self.orientation.iter().all(|x| x.is_finite());
        if !self.still || moved == 0.0 || !(finite(a) && finite(b)) || self.turned.len() > 8 {
            let (from, to) = (
                Pose::new(*a, self.orientation),
                Pose::new(*b, self.orientation),
            );
            return self.shape.swept(&from, &to, options);
        }
        let mut points = [Vector::ZERO; 16];
        let n = self.turned.len();
        for (k, v) in self.turned.iter().enumerate() {
            points[k] = vec(&(a + v));
            points[n + k] = vec(&(b + v));
        }
        Ok(SweptBody::new(
            vec![Body::from_glam_points(&points[..2 * n])],
            0.0,
        ))
    }
}
