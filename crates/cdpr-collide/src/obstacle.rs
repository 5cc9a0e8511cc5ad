//! Obstacles as parry3d shapes with their placement, built from the scene file's
//! [`cdpr_model::Obstacle`] specifications (docs/scene-format.md).
//!
//! - cylinder from the end points `a`, `b` of its axis and its radius: parry's cylinder runs
//!   along its local Y axis, so it is placed at `(a + b)/2` with the rotation taking `Y` to
//!   `(b − a)/‖b − a‖`, half-height `‖b − a‖/2`;
//! - box: centre, half extents and `R = Rz(γ)·Ry(β)·Rx(α)` from `euler_deg` (as
//!   [`cdpr_model::Pose::rotation`]);
//! - sphere and capsule: a core (a point, a segment) and a radius — distances are measured
//!   to the core and the radius subtracted, which is exact;
//! - convex: the hull of at least four non-coplanar points.

use crate::body::SegmentCore;
use crate::convert::{na, rot, vec};
use crate::error::{CollideError, check_finite_vec, check_positive};
use cdpr_model::{Obstacle, Pose};
use nalgebra::{Matrix3, Vector3};
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::{Pose as Iso, Rotation, Vector};
use parry3d_f64::shape::{ConvexPolyhedron, Cuboid, Cylinder, SupportMap};

/// Points closer than this to the plane through the hull's three extreme points, relative
/// to the hull's size, count as coplanar.
pub const COPLANAR_TOLERANCE: f64 = 1e-9;

#[derive(Debug, Clone)]
pub(crate) enum Kind {
    Cylinder(Cylinder),
    Cuboid(Cuboid),
    /// The points within `radius` of the core (sphere: one point; capsule: a segment),
    /// in world coordinates.
    Rounded {
        core: SegmentCore,
        radius: f64,
    },
    Convex(ConvexPolyhedron),
}

/// One obstacle: a convex shape at a fixed placement in the world frame (metres).
///
/// # Example
/// ```
/// use cdpr_collide::{Body, ObstacleShape};
/// use nalgebra::Vector3;
/// // The S1 cylinder: axis from (0.5, 0.75, 0.5) to (1.5, 0.75, 0.5), radius 0.25.
/// let cyl = ObstacleShape::cylinder(Vector3::new(0.5, 0.75, 0.5), Vector3::new(1.5, 0.75, 0.5), 0.25).unwrap();
/// let p = Body::point(&Vector3::new(1.0, 0.75, 1.0)).unwrap();
/// assert!((cyl.signed_distance(&p).distance - 0.25).abs() < 1e-12);
/// ```
#[derive(Debug, Clone)]
pub struct ObstacleShape {
    pub(crate) kind: Kind,
    pub(crate) pose: Iso,
    aabb: Aabb,
    name: &'static str,
}

impl ObstacleShape {
    /// A solid cylinder of radius `radius` whose axis runs from `a` to `b` (metres).
    ///
    /// # Errors
    /// [`CollideError::NonFinite`] (`cylinder.a[1]`), [`CollideError::NonPositive`]
    /// (`cylinder.radius`), [`CollideError::CoincidentAxis`] (`cylinder.b`).
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::ObstacleShape;
    /// use nalgebra::Vector3;
    /// let c = ObstacleShape::cylinder(Vector3::zeros(), Vector3::new(0.0, 0.0, 2.0), 0.5).unwrap();
    /// assert!((c.aabb().max - Vector3::new(0.5, 0.5, 2.0)).norm() < 1e-15);
    /// ```
    pub fn cylinder(a: Vector3<f64>, b: Vector3<f64>, radius: f64) -> Result<Self, CollideError> {
        Self::cylinder_at("cylinder", a, b, radius)
    }

    fn cylinder_at(
        path: &str,
        a: Vector3<f64>,
        b: Vector3<f64>,
        radius: f64,
    ) -> Result<Self, CollideError> {
        check_axis(path, &a, &b, radius)?;
        let axis = b - a;
        let length = axis.norm();
        let u = vec(&(axis / length));
        // `from_rotation_arc` loses digits as `u` nears −Y (its quaternion's `w = 1 + Y·u`
        // cancels: 1e-12 rad off for an axis 0.015 rad from −Y), so an axis below the
        // x–z plane turns Y to −Y exactly (half a turn about X) and then −Y to `u`.
        let rotation = if u.y >= 0.0 {
            Rotation::from_rotation_arc(Vector::Y, u)
        } else {
            Rotation::from_rotation_arc(-Vector::Y, u) * Rotation::from_xyzw(1.0, 0.0, 0.0, 0.0)
        };
        let pose = Iso::from_parts(vec(&((a + b) * 0.5)), rotation);
        let shape = Cylinder::new(length * 0.5, radius);
        let aabb = shape.aabb(&pose);
        Ok(Self {
            kind: Kind::Cylinder(shape),
            pose,
            aabb,
            name: "cylinder",
        })
    }

    /// A box centred at `center` with half side lengths `half_extents` along its own axes
    /// and orientation `rotation` (metres).
    ///
    /// # Errors
    /// [`CollideError::NonFinite`] or [`CollideError::NonPositive`] naming
    /// `box.half_extents[k]` or `box.center[k]`.
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{Body, ObstacleShape};
    /// use nalgebra::{Matrix3, Vector3};
    /// let b = ObstacleShape::cuboid(Vector3::zeros(), Vector3::new(1.0, 1.0, 1.0), Matrix3::identity()).unwrap();
    /// let p = Body::point(&Vector3::new(2.0, 2.0, 0.0)).unwrap();
    /// assert!((b.signed_distance(&p).distance - 2f64.sqrt()).abs() < 1e-12);
    /// ```
    pub fn cuboid(
        center: Vector3<f64>,
        half_extents: Vector3<f64>,
        rotation: Matrix3<f64>,
    ) -> Result<Self, CollideError> {
        Self::cuboid_at("box", center, half_extents, rotation)
    }

    fn cuboid_at(
        path: &str,
        center: Vector3<f64>,
        half_extents: Vector3<f64>,
        rotation: Matrix3<f64>,
    ) -> Result<Self, CollideError> {
        check_finite_vec(&format!("{path}.center"), &center)?;
        for k in 0..3 {
            check_positive(&format!("{path}.half_extents[{k}]"), half_extents[k])?;
        }
        if !rotation.iter().all(|x| x.is_finite()) {
            return Err(CollideError::NonFiniteInput {
                what: format!("{path} rotation"),
            });
        }
        let pose = Iso::from_parts(vec(&center), rot(&rotation));
        let shape = Cuboid::new(vec(&half_extents));
        let aabb = shape.aabb(&pose);
        Ok(Self {
            kind: Kind::Cuboid(shape),
            pose,
            aabb,
            name: "box",
        })
    }

    /// A solid sphere (metres).
    ///
    /// # Errors
    /// [`CollideError::NonFinite`] (`sphere.center[k]`), [`CollideError::NonPositive`]
    /// (`sphere.radius`).
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{Body, ObstacleShape};
    /// use nalgebra::Vector3;
    /// let s = ObstacleShape::sphere(Vector3::zeros(), 1.0).unwrap();
    /// // A point inside is at a negative distance: minus its depth.
    /// let p = Body::point(&Vector3::new(0.25, 0.0, 0.0)).unwrap();
    /// assert!((s.signed_distance(&p).distance + 0.75).abs() < 1e-12);
    /// ```
    pub fn sphere(center: Vector3<f64>, radius: f64) -> Result<Self, CollideError> {
        Self::sphere_at("sphere", center, radius)
    }

    fn sphere_at(path: &str, center: Vector3<f64>, radius: f64) -> Result<Self, CollideError> {
        check_finite_vec(&format!("{path}.center"), &center)?;
        check_positive(&format!("{path}.radius"), radius)?;
        let c = vec(&center);
        Ok(Self::rounded(SegmentCore { a: c, b: c }, radius, "sphere"))
    }

    /// A capsule: the points within `radius` of the segment `[a, b]` (metres).
    ///
    /// # Errors
    /// As [`ObstacleShape::cylinder`], naming `capsule.…`.
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{Body, ObstacleShape};
    /// use nalgebra::Vector3;
    /// let c = ObstacleShape::capsule(Vector3::zeros(), Vector3::x(), 0.1).unwrap();
    /// let p = Body::point(&Vector3::new(2.0, 0.0, 0.0)).unwrap();
    /// assert!((c.signed_distance(&p).distance - 0.9).abs() < 1e-12);
    /// ```
    pub fn capsule(a: Vector3<f64>, b: Vector3<f64>, radius: f64) -> Result<Self, CollideError> {
        Self::capsule_at("capsule", a, b, radius)
    }

    fn capsule_at(
        path: &str,
        a: Vector3<f64>,
        b: Vector3<f64>,
        radius: f64,
    ) -> Result<Self, CollideError> {
        check_axis(path, &a, &b, radius)?;
        let core = SegmentCore {
            a: vec(&a),
            b: vec(&b),
        };
        Ok(Self::rounded(core, radius, "capsule"))
    }

    fn rounded(core: SegmentCore, radius: f64, name: &'static str) -> Self {
        let aabb = Aabb::new(
            core.a.min(core.b) - Vector::splat(radius),
            core.a.max(core.b) + Vector::splat(radius),
        );
        Self {
            kind: Kind::Rounded { core, radius },
            pose: Iso::IDENTITY,
            aabb,
            name,
        }
    }

    /// The convex hull of `points` (metres).
    ///
    /// # Errors
    /// [`CollideError::NonFinite`] (`convex.points[i][k]`), [`CollideError::TooFewPoints`]
    /// for fewer than 4 points, [`CollideError::DegenerateHull`] when they are coplanar
    /// (height above the plane of three extreme points ≤ [`COPLANAR_TOLERANCE`] × size).
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{Body, CollideError, ObstacleShape};
    /// use nalgebra::Vector3;
    /// let tet = [Vector3::zeros(), Vector3::x(), Vector3::y(), Vector3::z()];
    /// let hull = ObstacleShape::convex(&tet).unwrap();
    /// let p = Body::point(&Vector3::new(-1.0, 0.2, 0.2)).unwrap();
    /// assert!((hull.signed_distance(&p).distance - 1.0).abs() < 1e-12);
    ///
    /// let flat = [Vector3::zeros(), Vector3::x(), Vector3::y(), Vector3::new(1.0, 1.0, 0.0)];
    /// assert!(matches!(ObstacleShape::convex(&flat), Err(CollideError::DegenerateHull { .. })));
    /// ```
    pub fn convex(points: &[Vector3<f64>]) -> Result<Self, CollideError> {
        Self::convex_at("convex", points)
    }

    fn convex_at(path: &str, points: &[Vector3<f64>]) -> Result<Self, CollideError> {
        for (i, p) in points.iter().enumerate() {
            check_finite_vec(&format!("{path}.points[{i}]"), p)?;
        }
        let path = format!("{path}.points");
        if points.len() < 4 {
            return Err(CollideError::TooFewPoints {
                path,
                found: points.len(),
            });
        }
        let height = hull_height(points);
        let size = points
            .iter()
            .map(|p| (p - points[0]).norm())
            .fold(0.0, f64::max);
        if height <= COPLANAR_TOLERANCE * size.max(f64::MIN_POSITIVE) {
            return Err(CollideError::DegenerateHull { path, height });
        }
        let pts: Vec<Vector> = points.iter().map(vec).collect();
        let shape = ConvexPolyhedron::from_convex_hull(&pts)
            .ok_or(CollideError::DegenerateHull { path, height })?;
        let pose = Iso::IDENTITY;
        let aabb = shape.aabb(&pose);
        Ok(Self {
            kind: Kind::Convex(shape),
            pose,
            aabb,
            name: "convex",
        })
    }

    /// The obstacle described by a scene file entry; `path` names it in errors
    /// (`obstacles[2]` gives `obstacles[2].cylinder.radius`).
    ///
    /// # Errors
    /// As the constructor of its shape.
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{CollideError, ObstacleShape};
    /// use cdpr_model::obstacle::{Obstacle, SphereSpec};
    /// use nalgebra::Vector3;
    /// let spec = Obstacle::Sphere(SphereSpec { center: Vector3::zeros(), radius: -1.0 });
    /// let err = ObstacleShape::from_spec(&spec, "obstacles[2]").unwrap_err();
    /// assert_eq!(err.path(), Some("obstacles[2].sphere.radius"));
    /// ```
    pub fn from_spec(spec: &Obstacle, path: &str) -> Result<Self, CollideError> {
        let path = format!("{path}.{}", spec.kind());
        match spec {
            Obstacle::Cylinder(c) => Self::cylinder_at(&path, c.a, c.b, c.radius),
            Obstacle::Cuboid(b) => {
                check_finite_vec(&format!("{path}.euler_deg"), &b.euler_deg)?;
                let r = Pose::new(b.center, b.euler_deg.map(f64::to_radians)).rotation();
                Self::cuboid_at(&path, b.center, b.half_extents, r)
            }
            Obstacle::Sphere(s) => Self::sphere_at(&path, s.center, s.radius),
            Obstacle::Capsule(c) => Self::capsule_at(&path, c.a, c.b, c.radius),
            Obstacle::Convex(c) => Self::convex_at(&path, &c.points),
        }
    }

    /// The shape's name as in scene files (`"cylinder"`, `"box"`, …).
    pub fn kind(&self) -> &'static str {
        self.name
    }

    /// The world-frame axis-aligned bounding box, metres.
    pub fn aabb(&self) -> cdpr_model::Aabb {
        cdpr_model::Aabb::new(na(self.aabb.mins), na(self.aabb.maxs))
    }

    /// The support point `argmax_{x ∈ obstacle} n·x`, world frame, m.
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::ObstacleShape;
    /// use nalgebra::Vector3;
    /// let s = ObstacleShape::sphere(Vector3::new(1.0, 0.0, 0.0), 0.5).unwrap();
    /// assert!((s.support(&Vector3::y()) - Vector3::new(1.0, 0.5, 0.0)).norm() < 1e-15);
    /// ```
    pub fn support(&self, n: &Vector3<f64>) -> Vector3<f64> {
        let (shape, radius) = self.support_map();
        let p = na(shape.support_point(&self.pose, vec(n)));
        match n.try_normalize(0.0) {
            Some(u) => p + u * radius,
            None => p,
        }
    }

    /// The outline of the obstacle's orthogonal projection on the plane spanned by the
    /// orthonormal `e_u`, `e_v`, in those coordinates (m): for `samples` angles
    /// `θ_k = 2πk / samples` (at least 3), the support point `s_k` in the direction
    /// `cos θ_k·e_u + sin θ_k·e_v` projected, `(e_u·s_k, e_v·s_k)`, counter-clockwise, with
    /// repeated points dropped. The projection of a convex body is convex and its support
    /// function is the body's restricted to the plane, so every point lies on the
    /// projection's boundary: the vertices of a polytope's shadow (those whose normal cone
    /// holds a sampled direction), points on the curve of a round one.
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::ObstacleShape;
    /// use nalgebra::{Matrix3, Vector3};
    /// let (x, y) = (Vector3::x(), Vector3::y());
    /// let b = ObstacleShape::cuboid(Vector3::zeros(), Vector3::new(1.0, 2.0, 3.0), Matrix3::identity()).unwrap();
    /// // Seen from above, the box is its 2 × 4 rectangle, counter-clockwise.
    /// assert_eq!(b.projected_outline(&x, &y, 8), vec![[1.0, 2.0], [-1.0, 2.0], [-1.0, -2.0], [1.0, -2.0]]);
    /// // A sphere's shadow is its great circle.
    /// let s = ObstacleShape::sphere(Vector3::new(1.0, 0.0, 5.0), 0.5).unwrap();
    /// let circle = s.projected_outline(&x, &y, 72);
    /// assert_eq!(circle.len(), 72);
    /// assert!(circle.iter().all(|p| ((p[0] - 1.0).hypot(p[1]) - 0.5).abs() < 1e-15));
    /// ```
    pub fn projected_outline(
        &self,
        e_u: &Vector3<f64>,
        e_v: &Vector3<f64>,
        samples: usize,
    ) -> Vec<[f64; 2]> {
        let n = samples.max(3);
        let mut outline: Vec<[f64; 2]> = Vec::with_capacity(n);
        for k in 0..n {
            let t = k as f64 * std::f64::consts::TAU / n as f64;
            let s = self.support(&(e_u * t.cos() + e_v * t.sin()));
            let p = [e_u.dot(&s), e_v.dot(&s)];
            if outline.last() != Some(&p) {
                outline.push(p);
            }
        }
        if outline.len() > 1 && outline.first() == outline.last() {
            outline.pop();
        }
        outline
    }

    pub(crate) fn parry_aabb(&self) -> &Aabb {
        &self.aabb
    }

    /// The support map, its placement and the radius added around it.
    pub(crate) fn support_map(&self) -> (&dyn SupportMap, f64) {
        match &self.kind {
            Kind::Cylinder(c) => (c, 0.0),
            Kind::Cuboid(c) => (c, 0.0),
            Kind::Rounded { core, radius } => (core, *radius),
            Kind::Convex(c) => (c, 0.0),
        }
    }
}

fn check_axis(
    path: &str,
    a: &Vector3<f64>,
    b: &Vector3<f64>,
    radius: f64,
) -> Result<(), CollideError> {
    check_finite_vec(&format!("{path}.a"), a)?;
    check_finite_vec(&format!("{path}.b"), b)?;
    check_positive(&format!("{path}.radius"), radius)?;
    if (b - a).norm() == 0.0 {
        return Err(CollideError::CoincidentAxis {
            path: format!("{path}.b"),
        });
    }
    Ok(())
}

/// The largest distance of a point from the plane through three extreme points
/// (`p0`, the point farthest from it, the point farthest from their line): zero iff the
/// points are coplanar.
fn hull_height(points: &[Vector3<f64>]) -> f64 {
    let p0 = points[0];
    let far = |f: &dyn Fn(&Vector3<f64>) -> f64| {
        points
            .iter()
            .copied()
            .max_by(|a, b| f(a).total_cmp(&f(b)))
            .unwrap_or(p0)
    };
    let p1 = far(&|p| (p - p0).norm());
    let e = p1 - p0;
    if e.norm() == 0.0 {
        return 0.0;
    }
    let e = e / e.norm();
    let off_line = |p: &Vector3<f64>| {
        let d = p - p0;
        (d - e * d.dot(&e)).norm()
    };
    let p2 = far(&off_line);
    let n = e.cross(&(p2 - p0));
    if n.norm() == 0.0 {
        return 0.0;
    }
    let n = n / n.norm();
    points
        .iter()
        .map(|p| (p - p0).dot(&n).abs())
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod test {
    use super::*;
    use cdpr_model::obstacle::{CapsuleSpec, ConvexSpec, CuboidSpec, CylinderSpec};

    #[test]
    fn bad_shapes_name_their_field() {
        let cases = [
            (
                Obstacle::Cylinder(CylinderSpec {
                    a: Vector3::zeros(),
                    b: Vector3::x(),
                    radius: 0.0,
                }),
                "obstacles[2].cylinder.radius",
            ),
            (
                Obstacle::Cylinder(CylinderSpec {
                    a: Vector3::x(),
                    b: Vector3::x(),
                    radius: 1.0,
                }),
                "obstacles[2].cylinder.b",
            ),
            (
                Obstacle::Capsule(CapsuleSpec {
                    a: Vector3::new(0.0, f64::NAN, 0.0),
                    b: Vector3::x(),
                    radius: 1.0,
                }),
                "obstacles[2].capsule.a[1]",
            ),
            (
                Obstacle::Cuboid(CuboidSpec {
                    center: Vector3::zeros(),
                    half_extents: Vector3::new(1.0, -1.0, 1.0),
                    euler_deg: Vector3::zeros(),
                }),
                "obstacles[2].box.half_extents[1]",
            ),
            (
                Obstacle::Cuboid(CuboidSpec {
                    center: Vector3::zeros(),
                    half_extents: Vector3::new(1.0, 1.0, 1.0),
                    euler_deg: Vector3::new(0.0, 0.0, f64::INFINITY),
                }),
                "obstacles[2].box.euler_deg[2]",
            ),
            (
                Obstacle::Convex(ConvexSpec {
                    points: vec![Vector3::zeros(), Vector3::x(), Vector3::y()],
                }),
                "obstacles[2].convex.points",
            ),
            (
                Obstacle::Convex(ConvexSpec {
                    points: vec![
                        Vector3::zeros(),
                        Vector3::x(),
                        Vector3::y(),
                        Vector3::new(2.0, 3.0, 0.0),
                        Vector3::new(-1.0, 0.5, 0.0),
                    ],
                }),
                "obstacles[2].convex.points",
            ),
        ];
        for (spec, path) in cases {
            let err = ObstacleShape::from_spec(&spec, "obstacles[2]").unwrap_err();
            assert_eq!(err.path(), Some(path), "{err}");
        }
    }

    #[test]
    fn collinear_and_coincident_hull_points_are_degenerate() {
        let line: Vec<_> = (0..5).map(|i| Vector3::x() * f64::from(i)).collect();
        assert!(matches!(
            ObstacleShape::convex(&line),
            Err(CollideError::DegenerateHull { .. })
        ));
        let same = vec![Vector3::new(1.0, 2.0, 3.0); 6];
        assert!(matches!(
            ObstacleShape::convex(&same),
            Err(CollideError::DegenerateHull { .. })
        ));
    }

    /// The S1 cylinder: along x from 0.5 to 1.5 m at (y, z) = (0.75, 0.5), radius 0.25 m.
    fn s1_cylinder() -> ObstacleShape {
        ObstacleShape::cylinder(
            Vector3::new(0.5, 0.75, 0.5),
            Vector3::new(1.5, 0.75, 0.5),
            0.25,
        )
        .unwrap()
    }

    #[test]
    fn cylinder_is_placed_along_its_axis() {
        let c = s1_cylinder();
        let aabb = c.aabb();
        assert!((aabb.min - Vector3::new(0.5, 0.5, 0.25)).norm() < 1e-12);
        assert!((aabb.max - Vector3::new(1.5, 1.0, 0.75)).norm() < 1e-12);
    }

    #[test]
    fn a_cylinder_projects_to_its_rectangle_and_its_circle() {
        // The S1 cylinder along x: a 1 × 0.5 m rectangle in x–z, a circle in y–z.
        let c = s1_cylinder();
        let side = c.projected_outline(&Vector3::x(), &Vector3::z(), 72);
        let on_edge = |v: f64, lo: f64, hi: f64| (v - lo).abs() < 1e-12 || (v - hi).abs() < 1e-12;
        for p in &side {
            let inside = (0.5 - 1e-12..=1.5 + 1e-12).contains(&p[0])
                && (0.25 - 1e-12..=0.75 + 1e-12).contains(&p[1]);
            assert!(
                inside && (on_edge(p[0], 0.5, 1.5) || on_edge(p[1], 0.25, 0.75)),
                "{p:?}"
            );
        }
        for corner in [[0.5, 0.25], [1.5, 0.25], [1.5, 0.75], [0.5, 0.75]] {
            let near = |p: &[f64; 2]| (p[0] - corner[0]).hypot(p[1] - corner[1]) < 1e-12;
            assert!(side.iter().any(near), "{corner:?} in {side:?}");
        }
        let end = c.projected_outline(&Vector3::y(), &Vector3::z(), 72);
        assert_eq!(end.len(), 72);
        for p in &end {
            assert!(
                ((p[0] - 0.75).hypot(p[1] - 0.5) - 0.25).abs() < 1e-12,
                "{p:?}"
            );
        }
    }
}
