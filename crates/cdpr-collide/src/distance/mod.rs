//! Signed distances between a [`Body`] and an [`ObstacleShape`], with the closest points
//! and the unit direction away from the obstacle (the gradient the APF needs), and the
//! exact segment–segment distance (cable–cable). One module per method:
//!
//! - separated shapes (`gjk`): GJK (parry3d's `contact_support_map_support_map`) gives
//!   the distance and the witness points — exact for polytopes. Spheres and capsules are a
//!   point or a segment grown by a radius, so they are polytope queries too;
//! - overlapping shapes (`gjk`, `penetration`): EPA gives the penetration depth `p`,
//!   reported as `−p`. When GJK or EPA report a deep overlap as a touch (distance 0) or
//!   EPA fails (a flat overlap), the depth `min_{‖n‖=1} h_obs(n) + h_body(−n)` is searched
//!   directly (seeded pattern search; never less deep than the truth). EPA depths on a
//!   cylinder are approximate (1e-6 … 1e-3 m); a point inside a cylinder or a box uses
//!   parry's exact projection (here);
//! - cylinders (`cylinder`, `cylinder_rim`): parry's GJK stops within a relative `4.7e-8`
//!   of the distance on the curved side and slower still at the rim, so the cylinder is
//!   handled first without it: **side** — `dist(body, axis segment) − r` when the offset
//!   is normal to the axis (a lower bound everywhere, attained then; exact); **cap** — the
//!   lowest body point's height above the cap plane when it projects onto the disk
//!   (exact); **rim** — alternate the nearest rim point (closed form) and the nearest body
//!   point until the projections on the offset certify the pair within `1e-10` m,
//!   reporting the lower bound. Only when all three fail does parry's cylinder GJK run,
//!   followed by the same certificate, a cap check on its witness and a secant search
//!   along the rim;
//! - prisms along a shared axis (`prism`): a box body against a box or a cylinder with an
//!   axis parallel to one of the body's (`|sin θ| ≤ 1e-14`; the planner's axis-aligned
//!   platform against boxes turned about z, or a cylinder along x) is a product of a
//!   rectangle–rectangle or rectangle–disk pair in the plane and two intervals along the
//!   axis, so the signed distance is `√(s₂₊² + s₁₊²)` apart and `max(s₂, s₁)` (the
//!   shallower way out) overlapping, with `sₖ` the factors' signed distances: exact, and
//!   tried before GJK and the cylinder's forms by [`DistanceRoutine::PrismFirst`] (the
//!   default, [`DistanceRoutine::General`], keeps the routine every pair took before it,
//!   so the planner's search and the CLI's distances stay the same to the bit);
//! - two segments (`segment`): [`segment_distance`], in closed form.

mod cylinder;
mod cylinder_rim;
mod gjk;
mod penetration;
mod prism;
mod segment;

pub use segment::{SegmentDistance, segment_distance};

use crate::body::Body;
use crate::convert::na;
use crate::obstacle::{Kind, ObstacleShape};
use nalgebra::Vector3;
use parry3d_f64::math::Vector;
use parry3d_f64::query::PointQuery;

/// The result of a distance query between a body and an obstacle (metres).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Separation {
    /// Signed distance: the gap when separated, minus the penetration depth when they
    /// overlap, m.
    pub distance: f64,
    /// The point of the body nearest to the obstacle (deepest when overlapping), world, m.
    pub body_point: Vector3<f64>,
    /// The point of the obstacle nearest to the body, world, m.
    pub obstacle_point: Vector3<f64>,
    /// Unit vector pointing away from the obstacle: translating the body by `ε·normal`
    /// changes the distance by `+ε` to first order (`∇ρ` of \[P1\]'s potential field).
    pub normal: Vector3<f64>,
}

/// Which routine measures a body's distance to an obstacle
/// ([`ObstacleShape::signed_distance_by`], [`crate::ObstacleSet::nearest_by`]). Both are
/// exact to rounding; they differ in the last bits where the prism closed form applies.
///
/// # Example
/// ```
/// use cdpr_collide::DistanceRoutine;
/// assert_eq!(DistanceRoutine::default(), DistanceRoutine::General);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DistanceRoutine {
    /// Closed forms for a point and for a cylinder's side or cap, else GJK/EPA: what
    /// [`ObstacleShape::signed_distance`] and every query of the planner's search use.
    #[default]
    General,
    /// First the prism closed form (a box body sharing an axis with a box, or with a
    /// cylinder's axis, to `|sin θ| ≤ 10⁻¹⁴`: the planner's platform against boxes turned
    /// about z or a cylinder along x), else [`DistanceRoutine::General`]; several times
    /// cheaper than GJK on such pairs (`collide/prism` bench rows). What the taut pass's
    /// clearance queries use.
    PrismFirst,
}

impl ObstacleShape {
    /// The signed distance from `body` to this obstacle, with closest points and the
    /// direction away from the obstacle.
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{Body, ObstacleShape};
    /// use nalgebra::{Matrix3, Vector3};
    /// let cyl = ObstacleShape::cylinder(Vector3::new(0.5, 0.75, 0.5), Vector3::new(1.5, 0.75, 0.5), 0.25).unwrap();
    /// // The S1 platform box, 0.2 × 0.2 × 0.1 m, 0.1 m below the cylinder.
    /// let platform = Body::cuboid(&Vector3::new(1.0, 0.75, 0.9), &Vector3::new(0.1, 0.1, 0.05), &Matrix3::identity()).unwrap();
    /// let s = cyl.signed_distance(&platform);
    /// assert!((s.distance - 0.1).abs() < 1e-12);
    /// assert!((s.normal - Vector3::z()).norm() < 1e-9);
    /// // Pushed 0.03 m into it: −0.03.
    /// let inside = Body::cuboid(&Vector3::new(1.0, 0.75, 0.77), &Vector3::new(0.1, 0.1, 0.05), &Matrix3::identity()).unwrap();
    /// assert!((cyl.signed_distance(&inside).distance + 0.03).abs() < 1e-6);
    /// ```
    pub fn signed_distance(&self, body: &Body) -> Separation {
        self.signed_distance_by(body, DistanceRoutine::General)
    }

    /// [`ObstacleShape::signed_distance`] by the routine `routine`: with
    /// [`DistanceRoutine::PrismFirst`], a box body sharing an axis with this box or this
    /// cylinder's axis is measured by the prism closed form (`distance/prism.rs`), exact
    /// where GJK/EPA is accurate to rounding, so the two differ in the last bits.
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{Body, DistanceRoutine, ObstacleShape};
    /// use nalgebra::{Matrix3, Vector3};
    /// let b = ObstacleShape::cuboid(Vector3::zeros(), Vector3::new(0.5, 0.5, 0.5), Matrix3::identity()).unwrap();
    /// let platform = Body::cuboid(&Vector3::new(2.0, 0.0, 0.0), &Vector3::new(0.5, 0.5, 0.5), &Matrix3::identity()).unwrap();
    /// let exact = b.signed_distance_by(&platform, DistanceRoutine::PrismFirst);
    /// let gjk = b.signed_distance(&platform);
    /// assert!((exact.distance - 1.0).abs() < 1e-15 && (gjk.distance - 1.0).abs() < 1e-9);
    /// ```
    pub fn signed_distance_by(&self, body: &Body, routine: DistanceRoutine) -> Separation {
        self.signed_distance_with(body, routine == DistanceRoutine::PrismFirst)
    }

    /// Whether [`ObstacleShape::signed_distance`] takes the prism closed form for `body`:
    /// a box body sharing an axis with this box, or with this cylinder's axis, to within
    /// `|sin θ| ≤ 1e-14`.
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{Body, ObstacleShape};
    /// use nalgebra::{Matrix3, Rotation3, Vector3};
    /// let about_z = Rotation3::from_euler_angles(0.0, 0.0, 0.4).into_inner();
    /// let b = ObstacleShape::cuboid(Vector3::zeros(), Vector3::new(0.5, 0.5, 0.5), about_z).unwrap();
    /// let platform = Body::cuboid(&Vector3::new(2.0, 0.0, 0.0), &Vector3::new(0.1, 0.1, 0.1), &Matrix3::identity()).unwrap();
    /// assert!(b.takes_prism_form(&platform));
    /// let tilted = Rotation3::from_euler_angles(1e-6, 0.0, 0.4).into_inner();
    /// let t = ObstacleShape::cuboid(Vector3::zeros(), Vector3::new(0.5, 0.5, 0.5), tilted).unwrap();
    /// assert!(!t.takes_prism_form(&platform));
    /// ```
    #[doc(hidden)]
    pub fn takes_prism_form(&self, body: &Body) -> bool {
        self.prism(body).is_some()
    }

    fn signed_distance_with(&self, body: &Body, prism: bool) -> Separation {
        let (sm_body, pose_body) = body.support_map();
        let (sm_obs, radius) = self.support_map();
        let exact_point = self.analytic(body, prism);
        let measured =
            exact_point.or_else(|| gjk::with_epa(sm_body, &pose_body, sm_obs, &self.pose));
        let mut sep = match measured {
            // GJK/EPA sometimes report a deep overlap as a touch (distance 0, e.g. a cable
            // through a cylinder): search the penetration depth directly then. A closed
            // form is exact: nothing is hidden.
            Some(s) if exact_point.is_none() && s.distance.abs() <= penetration::AMBIGUOUS => {
                let hint = Some(s.normal);
                let e = penetration::search(sm_body, &pose_body, sm_obs, &self.pose, hint);
                if e.distance < -penetration::AMBIGUOUS {
                    e
                } else {
                    s
                }
            }
            Some(s) => s,
            None => penetration::search(sm_body, &pose_body, sm_obs, &self.pose, None),
        };
        if let (Kind::Cylinder(cyl), None) = (&self.kind, exact_point) {
            if sep.distance > 0.0 {
                if let Some(better) = cylinder::polish(cyl, &self.pose, sm_body, &pose_body, &sep) {
                    sep = better;
                }
            }
        }
        if radius > 0.0 {
            sep.distance -= radius;
            sep.obstacle_point += sep.normal * radius;
        }
        let grown = body.radius();
        if grown > 0.0 {
            sep.distance -= grown;
            sep.body_point -= sep.normal * grown;
        }
        sep
    }

    /// Whether `body` comes closer than `limit` (m) to this obstacle:
    /// `signed_distance(body).distance < limit`, but answered by GJK with a margin where it
    /// can be — an overlap or a gap beyond `limit` ends GJK early, without EPA's
    /// penetration depth or the closest points — so a rejected motion costs about as much
    /// as an accepted one, and so do closest points found nearer than `limit`; a point, or
    /// a cylinder's side or cap, is answered in closed form first. Only a gap within 10⁻⁹ m
    /// of `limit`, or `limit + radii ≤ 0`, goes to [`ObstacleShape::signed_distance`].
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{Body, ObstacleShape};
    /// use nalgebra::{Matrix3, Vector3};
    /// let cyl = ObstacleShape::cylinder(Vector3::new(0.5, 0.75, 0.5), Vector3::new(1.5, 0.75, 0.5), 0.25).unwrap();
    /// // The S1 platform box 0.1 m below the cylinder.
    /// let platform = Body::cuboid(&Vector3::new(1.0, 0.75, 0.9), &Vector3::new(0.1, 0.1, 0.05), &Matrix3::identity()).unwrap();
    /// assert!(cyl.is_closer_than(&platform, 0.11));
    /// assert!(!cyl.is_closer_than(&platform, 0.09));
    /// ```
    pub fn is_closer_than(&self, body: &Body, limit: f64) -> bool {
        self.is_closer_than_by(body, limit, DistanceRoutine::General)
    }

    /// [`ObstacleShape::is_closer_than`] by the routine `routine`, as
    /// [`ObstacleShape::signed_distance_by`].
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{Body, DistanceRoutine, ObstacleShape};
    /// use nalgebra::{Matrix3, Vector3};
    /// let b = ObstacleShape::cuboid(Vector3::zeros(), Vector3::new(0.5, 0.5, 0.5), Matrix3::identity()).unwrap();
    /// let platform = Body::cuboid(&Vector3::new(2.0, 0.0, 0.0), &Vector3::new(0.5, 0.5, 0.5), &Matrix3::identity()).unwrap();
    /// assert!(b.is_closer_than_by(&platform, 1.1, DistanceRoutine::PrismFirst));
    /// assert!(!b.is_closer_than_by(&platform, 0.9, DistanceRoutine::PrismFirst));
    /// ```
    pub fn is_closer_than_by(&self, body: &Body, limit: f64, routine: DistanceRoutine) -> bool {
        self.is_closer_than_with(body, limit, routine == DistanceRoutine::PrismFirst)
    }

    fn is_closer_than_with(&self, body: &Body, limit: f64, prism: bool) -> bool {
        let (sm_body, pose_body) = body.support_map();
        let (sm_obs, radius) = self.support_map();
        // The cores' distance is the signed distance plus both radii.
        let margin = limit + radius + body.radius();
        // A point, prisms along a shared axis, or a cylinder's side or cap: exact in closed
        // form, and cheaper than GJK (on the curved support map near the margin).
        if let Some(core) = self.analytic(body, prism) {
            return core.distance < margin;
        }
        if margin > 0.0 && margin.is_finite() {
            if let Some(closer) = gjk::closer_than(sm_body, &pose_body, sm_obs, &self.pose, margin)
            {
                return closer;
            }
        }
        self.signed_distance_with(body, prism).distance < limit
    }

    /// The cores' separation in closed form where there is one (a point against a box or
    /// a cylinder; with `prism`, a box sharing an axis with a box or a cylinder; a body
    /// against a cylinder's side or cap), before the radii.
    fn analytic(&self, body: &Body, prism: bool) -> Option<Separation> {
        body.single_point()
            .and_then(|p| self.point_projection(p))
            .or_else(|| prism.then(|| self.prism(body)).flatten())
            .or_else(|| match &self.kind {
                Kind::Cylinder(c) => {
                    let (sm_body, pose_body) = body.support_map();
                    cylinder::side_or_cap(c, &self.pose, sm_body, &pose_body)
                }
                _ => None,
            })
    }

    /// A box body and a box or a cylinder that are prisms along a shared axis: the closed
    /// form of `distance/prism.rs`.
    fn prism(&self, body: &Body) -> Option<Separation> {
        let (cuboid, pose) = body.as_cuboid()?;
        match &self.kind {
            Kind::Cuboid(c) => prism::box_box(cuboid, pose, c, &self.pose),
            Kind::Cylinder(c) => prism::box_cylinder(cuboid, pose, c, &self.pose),
            _ => None,
        }
    }

    /// A point against a cylinder or a box: parry's exact point projection, inside too.
    fn point_projection(&self, p: Vector) -> Option<Separation> {
        let local = self.pose.inverse_transform_point(p);
        let proj = match &self.kind {
            Kind::Cylinder(c) => c.project_local_point(local, false),
            Kind::Cuboid(c) => c.project_local_point(local, false),
            _ => return None,
        };
        let on_surface = self.pose * proj.point;
        let (dir, len) = (p - on_surface).normalize_and_length();
        if len < 1e-15 {
            return None;
        }
        let (distance, normal) = if proj.is_inside {
            (-len, -dir)
        } else {
            (len, dir)
        };
        Some(Separation {
            distance,
            body_point: na(p),
            obstacle_point: na(on_surface),
            normal: na(normal),
        })
    }
}
