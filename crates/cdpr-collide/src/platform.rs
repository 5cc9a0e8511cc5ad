//! The platform's shape at a pose and swept between two poses (\[P1\] §III-B, Fig. 3).
//!
//! The platform is the box of the scene file (`robot.platform.box`, full side lengths,
//! centred at `robot.platform.box_center` in the platform frame, by default its origin), or
//! its reference point when the file gives no box. Its swept body is the convex hull of its
//! vertices at both poses — exact for a translation — and, for a rotation, the subdivision
//! of [`crate::swept`] with margin `δ = ρ·(θ/k)²/8`, `ρ` the largest distance of a vertex
//! from the platform frame's origin (the centre of the rotation).

use crate::body::Body;
use crate::convert::vec;
use crate::error::{CollideError, check_pose, check_positive};
use crate::swept::{SweepOptions, SweptBody, interpolate_rotation, rotation_angle, subdivision};
use cdpr_model::{Pose, Robot};
use nalgebra::{Matrix3, Vector3};
use parry3d_f64::math::Vector;

/// The platform's collision shape: a box aligned with the platform frame and centred at a
/// point of it (by default its origin), or the frame's origin alone.
///
/// # Example
/// ```
/// use cdpr_collide::PlatformShape;
/// use nalgebra::Vector3;
/// let p = PlatformShape::cuboid(Vector3::new(0.2, 0.2, 0.1)).unwrap();
/// assert!((p.circumradius() - 0.15).abs() < 1e-15);
/// assert_eq!(p.vertices().len(), 8);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlatformShape {
    half_extents: Option<Vector3<f64>>,
    center: Vector3<f64>,
}

impl PlatformShape {
    /// A box of full side lengths `size` (m) along the platform's axes.
    ///
    /// # Errors
    /// [`CollideError::NonPositive`] (`robot.platform.box[k]`) for a side ≤ 0 or NaN.
    pub fn cuboid(size: Vector3<f64>) -> Result<Self, CollideError> {
        for k in 0..3 {
            check_positive(&format!("robot.platform.box[{k}]"), size[k])?;
        }
        Ok(Self {
            half_extents: Some(size * 0.5),
            center: Vector3::zeros(),
        })
    }

    /// This box moved to be centred at `center` (m, platform frame); a point stays the
    /// frame's origin.
    ///
    /// # Errors
    /// [`CollideError::NonFiniteInput`] (`robot.platform.box_center`) for a NaN or
    /// infinite coordinate.
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::PlatformShape;
    /// use nalgebra::Vector3;
    /// let p = PlatformShape::cuboid(Vector3::new(0.2, 0.2, 0.1)).unwrap();
    /// let p = p.centered_at(Vector3::new(0.0, 0.0, 0.05)).unwrap();
    /// // The corners now span z ∈ [0, 0.1]; the farthest is √(0.1² + 0.1² + 0.1²) away.
    /// assert!(p.vertices().iter().all(|v| v.z == 0.0 || v.z == 0.1));
    /// assert!((p.circumradius() - 0.03f64.sqrt()).abs() < 1e-15);
    /// ```
    pub fn centered_at(self, center: Vector3<f64>) -> Result<Self, CollideError> {
        if !center.iter().all(|c| c.is_finite()) {
            return Err(CollideError::NonFiniteInput {
                what: "robot.platform.box_center".into(),
            });
        }
        Ok(match self.half_extents {
            Some(_) => Self { center, ..self },
            None => self,
        })
    }

    /// The platform's reference point only.
    pub fn point() -> Self {
        Self {
            half_extents: None,
            center: Vector3::zeros(),
        }
    }

    /// The robot's platform box, or its reference point when it has none.
    ///
    /// # Errors
    /// As [`PlatformShape::cuboid`].
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::PlatformShape;
    /// use cdpr_model::Scene;
    /// use nalgebra::Vector3;
    /// let scene = Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
    /// let p = PlatformShape::from_robot(&scene.robot).unwrap();
    /// assert_eq!(p.half_extents(), Some(Vector3::new(0.1, 0.1, 0.05)));
    /// ```
    pub fn from_robot(robot: &Robot) -> Result<Self, CollideError> {
        match robot.platform.box_size {
            Some(size) => Self::cuboid(size)?.centered_at(robot.platform.box_center),
            None => Ok(Self::point()),
        }
    }

    /// Half side lengths, m (`None` for a point).
    pub fn half_extents(&self) -> Option<Vector3<f64>> {
        self.half_extents
    }

    /// The box's centre `c` in the platform frame, m (the origin for a point).
    pub fn center(&self) -> Vector3<f64> {
        self.center
    }

    /// The vertices in the platform frame, m: the 8 corners `c + (±hx, ±hy, ±hz)`, or the
    /// origin.
    pub fn vertices(&self) -> Vec<Vector3<f64>> {
        match self.half_extents {
            None => vec![Vector3::zeros()],
            Some(h) => (0..8)
                .map(|i| {
                    let sign = |bit: usize| if i & bit == 0 { -1.0 } else { 1.0 };
                    self.center + Vector3::new(sign(1) * h.x, sign(2) * h.y, sign(4) * h.z)
                })
                .collect(),
        }
    }

    /// `ρ`: the largest distance of a vertex from the platform frame's origin,
    /// `‖(|c_k| + h_k)_k‖`, m.
    pub fn circumradius(&self) -> f64 {
        self.half_extents
            .map_or(0.0, |h| (self.center.abs() + h).norm())
    }

    /// The platform at `pose`: the box `p + R·(c + x)`, `|x_k| ≤ h_k`.
    ///
    /// # Errors
    /// [`CollideError::NonFinitePose`].
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::PlatformShape;
    /// use cdpr_model::Pose;
    /// use nalgebra::Vector3;
    /// let p = PlatformShape::cuboid(Vector3::new(0.2, 0.2, 0.1)).unwrap();
    /// let b = p.at(&Pose::from_array([1.0, 0.75, 1.0, 0.0, 0.0, 0.0])).unwrap();
    /// assert!((b.aabb().min - Vector3::new(0.9, 0.65, 0.95)).norm() < 1e-15);
    /// ```
    pub fn at(&self, pose: &Pose) -> Result<Body, CollideError> {
        check_pose(pose)?;
        Ok(self.at_rotation(&pose.position, &pose.rotation()))
    }

    fn at_rotation(&self, p: &Vector3<f64>, r: &Matrix3<f64>) -> Body {
        match self.half_extents {
            Some(h) => Body::cuboid(&(p + r * self.center), &h, r)
                .unwrap_or_else(|_| Body::from_glam_points(&[vec(p)])),
            None => Body::from_glam_points(&[vec(p)]),
        }
    }

    fn world_vertices(&self, p: &Vector3<f64>, r: &Matrix3<f64>, out: &mut Vec<Vector>) {
        for v in self.vertices() {
            out.push(vec(&(p + r * v)));
        }
    }

    /// The body swept from `from` to `to` (the motion of [`crate::interpolate`]): one hull
    /// of the 16 vertices at both poses for a translation (exact); for a rotation by `θ`,
    /// `k` hulls and the margin `δ = ρ·(θ/k)²/8` ([`crate::swept`]).
    ///
    /// # Errors
    /// [`CollideError::NonFinitePose`].
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{ObstacleShape, PlatformShape, SweepOptions};
    /// use cdpr_model::Pose;
    /// use nalgebra::Vector3;
    /// let cyl = ObstacleShape::cylinder(Vector3::new(0.5, 0.75, 0.5), Vector3::new(1.5, 0.75, 0.5), 0.25).unwrap();
    /// let p = PlatformShape::cuboid(Vector3::new(0.2, 0.2, 0.1)).unwrap();
    /// // Sliding along y under the cylinder, 0.1 m below it at y = 0.75.
    /// let a = Pose::from_array([1.0, 0.2, 0.9, 0.0, 0.0, 0.0]);
    /// let b = Pose::from_array([1.0, 1.3, 0.9, 0.0, 0.0, 0.0]);
    /// let swept = p.swept(&a, &b, &SweepOptions::default()).unwrap();
    /// assert!(swept.is_exact());
    /// assert!((swept.signed_distance(&cyl).distance - 0.1).abs() < 1e-12);
    /// ```
    pub fn swept(
        &self,
        from: &Pose,
        to: &Pose,
        options: &SweepOptions,
    ) -> Result<SweptBody, CollideError> {
        check_pose(from)?;
        check_pose(to)?;
        let angle = rotation_angle(from, to);
        let moved = (to.position - from.position).norm();
        if angle == 0.0 && moved == 0.0 {
            return Ok(SweptBody::new(vec![self.at(from)?], 0.0));
        }
        let sub = subdivision(angle, self.circumradius(), options);
        let mut pieces = Vec::with_capacity(sub.pieces);
        let mut points = Vec::with_capacity(16);
        let (mut p0, mut r0) = (from.position, from.rotation());
        for i in 1..=sub.pieces {
            let (p1, r1) = if i == sub.pieces && angle == 0.0 {
                (to.position, from.rotation())
            } else {
                interpolate_rotation(from, to, i as f64 / sub.pieces as f64)
            };
            points.clear();
            self.world_vertices(&p0, &r0, &mut points);
            self.world_vertices(&p1, &r1, &mut points);
            pieces.push(Body::from_glam_points(&points));
            (p0, r0) = (p1, r1);
        }
        Ok(SweptBody::new(pieces, sub.margin))
    }
}
