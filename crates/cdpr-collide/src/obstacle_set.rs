//! A set of obstacles with a broad phase: parry3d's BVH over their bounding boxes, searched
//! best-first with the gap between bounding boxes as a lower bound on the distance, so a
//! query visits few obstacles and its cost grows sub-linearly with their number.

use crate::body::Body;
use crate::convert::vec;
use crate::distance::{DistanceRoutine, Separation};
use crate::error::CollideError;
use crate::obstacle::ObstacleShape;
use crate::swept::SweptBody;
use cdpr_model::Obstacle;
use nalgebra::{Matrix3, Vector3};
use parry3d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry3d_f64::partitioning::{Bvh, BvhBuildStrategy, BvhLeafCost};

/// The obstacle nearest to a body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nearest {
    /// Its index in the set (the scene file's `obstacles[index]`).
    pub obstacle: usize,
    /// The signed distance, points and direction.
    pub separation: Separation,
}

impl Nearest {
    /// The signed distance, m.
    pub fn distance(&self) -> f64 {
        self.separation.distance
    }
}

impl BvhLeafCost for Nearest {
    fn cost(&self) -> f64 {
        self.separation.distance
    }
}

/// Obstacles indexed by a BVH.
///
/// # Example
/// ```
/// use cdpr_collide::{Body, ObstacleSet, ObstacleShape};
/// use nalgebra::Vector3;
/// let set = ObstacleSet::new(vec![
///     ObstacleShape::sphere(Vector3::new(0.0, 0.0, 0.0), 0.5).unwrap(),
///     ObstacleShape::sphere(Vector3::new(3.0, 0.0, 0.0), 0.5).unwrap(),
/// ]);
/// let near = set.nearest(&Body::point(&Vector3::new(2.0, 0.0, 0.0)).unwrap()).unwrap();
/// assert_eq!(near.obstacle, 1);
/// assert!((near.distance() - 0.5).abs() < 1e-12);
/// ```
#[derive(Debug, Clone)]
pub struct ObstacleSet {
    obstacles: Vec<ObstacleShape>,
    bvh: Bvh,
    /// Per obstacle, balls `(centre, radius)` inside it ([`inner_balls`]).
    cores: Vec<Vec<(Vector3<f64>, f64)>>,
}

impl ObstacleSet {
    /// Indexes `obstacles`.
    pub fn new(obstacles: Vec<ObstacleShape>) -> Self {
        let aabbs: Vec<Aabb> = obstacles.iter().map(|o| *o.parry_aabb()).collect();
        let bvh = Bvh::from_leaves(BvhBuildStrategy::Binned, &aabbs);
        let cores = obstacles.iter().map(inner_balls).collect();
        Self {
            obstacles,
            bvh,
            cores,
        }
    }

    /// Whether a box — centre `a` moving straight to `b`, orientation `rotation`, half
    /// extents `half` (m, zero for a point) — surely comes closer than `limit` (m) to some
    /// obstacle: at some instant, the centre `c` of a ball of radius `R` inside an
    /// obstacle (boxes and cylinders hold such balls) lies within `R + limit − 10⁻⁶` of
    /// the box along one of the box's axes (in the box grown by that much along that
    /// axis alone, a slab test on the segment `c` traces in the box's frame). Then the
    /// ball is nearer the box than `limit`, and signed distance only falls when the shapes
    /// grow: the obstacle is nearer than `limit` to the box's swept hull. `false` says
    /// nothing. Cheap: a few slab tests for the obstacles whose bounding boxes come near.
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{ObstacleSet, ObstacleShape};
    /// use nalgebra::{Matrix3, Vector3};
    /// // A cylinder of radius 0.5 along z; a 0.2 m cube passing its axis 0.65 m off.
    /// let cyl = ObstacleShape::cylinder(Vector3::new(0.0, 0.0, -1.0), Vector3::new(0.0, 0.0, 1.0), 0.5).unwrap();
    /// let set = ObstacleSet::new(vec![cyl]);
    /// let (a, b) = (Vector3::new(-1.0, 0.65, 0.0), Vector3::new(1.0, 0.65, 0.0));
    /// let (r, h) = (Matrix3::identity(), Vector3::repeat(0.1));
    /// // Its near face passes 0.05 m from the cylinder: surely nearer than 0.06 m …
    /// assert!(set.surely_closer_along(&a, &b, &r, &h, 0.06));
    /// // … but nothing is sure for 0.04 m.
    /// assert!(!set.surely_closer_along(&a, &b, &r, &h, 0.04));
    /// ```
    pub fn surely_closer_along(
        &self,
        a: &Vector3<f64>,
        b: &Vector3<f64>,
        rotation: &Matrix3<f64>,
        half: &Vector3<f64>,
        limit: f64,
    ) -> bool {
        const SPARE: f64 = 1e-6;
        let reach = limit - SPARE;
        let extent = rotation.abs() * half;
        let (lo, hi) = (a.inf(b) - extent, a.sup(b) + extent);
        let query = Aabb::new(vec(&lo), vec(&hi)).loosened(reach.max(0.0));
        let to_box = rotation.transpose();
        self.bvh.intersect_aabb(&query).any(|leaf| {
            self.cores.get(leaf as usize).is_some_and(|balls| {
                balls.iter().any(|(c, radius)| {
                    let grow = radius + reach;
                    let (p0, p1) = (to_box * (c - a), to_box * (c - b));
                    grow > 0.0
                        && (0..3).any(|k| {
                            let mut e = *half;
                            e[k] += grow;
                            segment_meets_box(&p0, &p1, &e)
                        })
                })
            })
        })
    }

    /// The scene file's obstacles, errors naming `obstacles[i]`.
    ///
    /// # Errors
    /// The first bad obstacle's error ([`ObstacleShape::from_spec`]).
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::ObstacleSet;
    /// use cdpr_model::Scene;
    /// let scene = Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
    /// let set = ObstacleSet::from_specs(&scene.obstacles).unwrap();
    /// assert_eq!((set.len(), set.obstacles()[0].kind()), (1, "cylinder"));
    /// ```
    pub fn from_specs(specs: &[Obstacle]) -> Result<Self, CollideError> {
        let obstacles = specs
            .iter()
            .enumerate()
            .map(|(i, s)| ObstacleShape::from_spec(s, &format!("obstacles[{i}]")))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self::new(obstacles))
    }

    /// Number of obstacles.
    pub fn len(&self) -> usize {
        self.obstacles.len()
    }

    /// Whether there is none.
    pub fn is_empty(&self) -> bool {
        self.obstacles.is_empty()
    }

    /// The obstacles, in order.
    pub fn obstacles(&self) -> &[ObstacleShape] {
        &self.obstacles
    }

    /// The obstacle nearest to `body` (least signed distance), `None` for an empty set.
    /// Best-first BVH search: a subtree is skipped when the gap between its bounding box
    /// and the body's is at least the best distance found.
    pub fn nearest(&self, body: &Body) -> Option<Nearest> {
        self.nearest_below(body, f64::MAX)
    }

    /// As [`ObstacleSet::nearest`], the distances by `routine`
    /// ([`ObstacleShape::signed_distance_by`]).
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{Body, DistanceRoutine, ObstacleSet, ObstacleShape};
    /// use nalgebra::{Matrix3, Vector3};
    /// let set = ObstacleSet::new((0..3).map(|i| ObstacleShape::cuboid(Vector3::x() * f64::from(i), Vector3::repeat(0.1), Matrix3::identity()).unwrap()).collect());
    /// let q = Body::cuboid(&Vector3::new(1.0, 0.5, 0.0), &Vector3::repeat(0.1), &Matrix3::identity()).unwrap();
    /// let n = set.nearest_by(&q, DistanceRoutine::PrismFirst).unwrap();
    /// assert_eq!(n.obstacle, 1);
    /// assert!((n.distance() - 0.3).abs() < 1e-15);
    /// assert!((n.distance() - set.nearest(&q).unwrap().distance()).abs() < 1e-12);
    /// ```
    pub fn nearest_by(&self, body: &Body, routine: DistanceRoutine) -> Option<Nearest> {
        self.nearest_below_by(body, f64::MAX, routine)
    }

    /// As [`ObstacleSet::nearest`], only among obstacles closer than `max_distance`.
    pub fn nearest_below(&self, body: &Body, max_distance: f64) -> Option<Nearest> {
        self.nearest_below_by(body, max_distance, DistanceRoutine::General)
    }

    fn nearest_below_by(
        &self,
        body: &Body,
        max_distance: f64,
        routine: DistanceRoutine,
    ) -> Option<Nearest> {
        if self.obstacles.is_empty() {
            return None;
        }
        let query = body.parry_aabb();
        let (_, best) = self.bvh.find_best(
            max_distance,
            |node, _| aabb_gap(&query, &node.aabb()),
            |leaf, _| {
                let i = leaf as usize;
                let separation = self.obstacles.get(i)?.signed_distance_by(body, routine);
                Some(Nearest {
                    obstacle: i,
                    separation,
                })
            },
        )?;
        Some(best)
    }

    /// Whether some obstacle is closer than `limit` (m) to `body`
    /// ([`ObstacleShape::is_closer_than`]): the obstacles whose bounding boxes come within
    /// `limit` of the body's, until one is. What a motion's validity needs, at a fraction
    /// of [`ObstacleSet::nearest_below`]'s cost when the body overlaps an obstacle.
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{Body, ObstacleSet, ObstacleShape};
    /// use nalgebra::Vector3;
    /// let set = ObstacleSet::new((0..5).map(|i| ObstacleShape::sphere(Vector3::x() * f64::from(i), 0.1).unwrap()).collect());
    /// let q = Body::point(&Vector3::new(2.0, 0.3, 0.0)).unwrap();
    /// assert!(set.any_closer_than(&q, 0.21));
    /// assert!(!set.any_closer_than(&q, 0.19));
    /// ```
    pub fn any_closer_than(&self, body: &Body, limit: f64) -> bool {
        let query = body.parry_aabb().loosened(limit.max(0.0));
        self.bvh.intersect_aabb(&query).any(|leaf| {
            self.obstacles
                .get(leaf as usize)
                .is_some_and(|o| o.is_closer_than(body, limit))
        })
    }

    /// Every obstacle nearer than `bound` (m) to `body`, with its separation, in index
    /// order: the obstacles whose bounding boxes come within `bound` of the body's, those
    /// whose signed distance is below it kept. What a caller that moves the body a little
    /// needs to bound the rest: each obstacle left out is at least `bound` away.
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{Body, ObstacleSet, ObstacleShape};
    /// use nalgebra::Vector3;
    /// let set = ObstacleSet::new((0..5).map(|i| ObstacleShape::sphere(Vector3::x() * f64::from(i), 0.1).unwrap()).collect());
    /// let q = Body::point(&Vector3::new(2.2, 0.0, 0.0)).unwrap();
    /// // 0.1 m from sphere 2, 0.7 m from sphere 3, the others farther.
    /// let near: Vec<usize> = set.within(&q, 0.75).iter().map(|n| n.obstacle).collect();
    /// assert_eq!(near, vec![2, 3]);
    /// assert!((set.within(&q, 0.75)[0].distance() - 0.1).abs() < 1e-12);
    /// ```
    pub fn within(&self, body: &Body, bound: f64) -> Vec<Nearest> {
        self.within_by(body, bound, DistanceRoutine::General)
    }

    /// As [`ObstacleSet::within`], the distances by `routine`
    /// ([`ObstacleShape::signed_distance_by`]).
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{Body, DistanceRoutine, ObstacleSet, ObstacleShape};
    /// use nalgebra::{Matrix3, Vector3};
    /// let set = ObstacleSet::new((0..3).map(|i| ObstacleShape::cuboid(Vector3::x() * f64::from(i), Vector3::repeat(0.1), Matrix3::identity()).unwrap()).collect());
    /// let q = Body::cuboid(&Vector3::new(1.0, 0.5, 0.0), &Vector3::repeat(0.1), &Matrix3::identity()).unwrap();
    /// let near: Vec<usize> = set.within_by(&q, 0.9, DistanceRoutine::PrismFirst).iter().map(|n| n.obstacle).collect();
    /// assert_eq!(near, vec![0, 1, 2]);
    /// ```
    pub fn within_by(&self, body: &Body, bound: f64, routine: DistanceRoutine) -> Vec<Nearest> {
        let query = body.parry_aabb().loosened(bound.max(0.0));
        let mut near: Vec<Nearest> = self
            .bvh
            .intersect_aabb(&query)
            .filter_map(|leaf| {
                let i = leaf as usize;
                let separation = self.obstacles.get(i)?.signed_distance_by(body, routine);
                (separation.distance < bound).then_some(Nearest {
                    obstacle: i,
                    separation,
                })
            })
            .collect();
        near.sort_by_key(|n| n.obstacle);
        near
    }

    /// The nearest obstacle by checking every one (the reference for the BVH search).
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{Body, ObstacleSet, ObstacleShape};
    /// use nalgebra::Vector3;
    /// let set = ObstacleSet::new((0..5).map(|i| ObstacleShape::sphere(Vector3::x() * f64::from(i), 0.1).unwrap()).collect());
    /// let q = Body::point(&Vector3::new(2.9, 0.0, 0.0)).unwrap();
    /// assert_eq!(set.nearest_brute_force(&q).unwrap().obstacle, set.nearest(&q).unwrap().obstacle);
    /// ```
    pub fn nearest_brute_force(&self, body: &Body) -> Option<Nearest> {
        self.obstacles
            .iter()
            .enumerate()
            .map(|(i, o)| Nearest {
                obstacle: i,
                separation: o.signed_distance(body),
            })
            .min_by(|a, b| a.distance().total_cmp(&b.distance()))
    }

    /// The obstacle nearest to a swept body: the least over its pieces, minus its margin
    /// (a lower bound on every intermediate body's distance; exact for a translation).
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{ObstacleSet, ObstacleShape, PlatformShape, SweepOptions};
    /// use cdpr_model::Pose;
    /// use nalgebra::Vector3;
    /// let set = ObstacleSet::new(vec![ObstacleShape::sphere(Vector3::new(1.0, 0.5, 0.0), 0.25).unwrap()]);
    /// let p = PlatformShape::point();
    /// // A point moving along x passes 0.5 m from the sphere's centre: 0.25 m from it.
    /// let swept = p.swept(&Pose::from_array([0.0; 6]), &Pose::from_array([2.0, 0.0, 0.0, 0.0, 0.0, 0.0]), &SweepOptions::default()).unwrap();
    /// assert!((set.nearest_swept(&swept).unwrap().distance() - 0.25).abs() < 1e-12);
    /// ```
    pub fn nearest_swept(&self, swept: &SweptBody) -> Option<Nearest> {
        let mut best: Option<Nearest> = None;
        for piece in swept.pieces() {
            let bound = best.map_or(f64::MAX, |b| b.distance());
            if let Some(n) = self.nearest_below(piece, bound) {
                if best.is_none_or(|b| n.distance() < b.distance()) {
                    best = Some(n);
                }
            }
        }
        best.map(|mut n| {
            n.separation.distance -= swept.margin();
            n
        })
    }
}

/// Balls `(centre, radius)` inside a box or a cylinder (none for other shapes, whose
/// point depth is not exact), each as deep as its centre is inside (parry's exact
/// projection of a point; for a convex shape the ball of that radius about the point
/// lies inside it): on a cylinder, centres along its bounding box's longest axis a
/// quarter of the radius apart (their union is the cylinder but for a waist of 0.8 % of
/// its radius and the ends); in a box, the ball about its centre alone (more balls
/// cover a box's faces poorly and cost more slab tests than they spare).
fn inner_balls(o: &ObstacleShape) -> Vec<(Vector3<f64>, f64)> {
    if !matches!(o.kind(), "box" | "cylinder") {
        return Vec::new();
    }
    let aabb = o.aabb();
    let (centre, half) = ((aabb.min + aabb.max) * 0.5, (aabb.max - aabb.min) * 0.5);
    let depth = |p: &Vector3<f64>| Body::point(p).map_or(0.0, |b| -o.signed_distance(&b).distance);
    let central = depth(&centre);
    if central.is_nan() || central <= 0.0 {
        return Vec::new();
    }
    let axis = half.imax();
    let span = (half[axis] - central).max(0.0);
    let n = if o.kind() == "cylinder" {
        ((2.0 * span / (central / 4.0)).ceil() as usize).min(32)
    } else {
        0
    };
    (0..=n)
        .filter_map(|i| {
            let mut p = centre;
            if n > 0 {
                p[axis] += -span + 2.0 * span * i as f64 / n as f64;
            }
            let r = depth(&p);
            (r > 0.0 && r.is_finite()).then_some((p, r))
        })
        .collect()
}

/// Whether the segment `p0 → p1` meets the box `[−e, e]` (slab test).
fn segment_meets_box(p0: &Vector3<f64>, p1: &Vector3<f64>, e: &Vector3<f64>) -> bool {
    let (mut enter, mut leave) = (0.0_f64, 1.0_f64);
    for k in 0..3 {
        let d = p1[k] - p0[k];
        if d == 0.0 {
            if p0[k].abs() > e[k] {
                return false;
            }
            continue;
        }
        let (t0, t1) = ((-e[k] - p0[k]) / d, (e[k] - p0[k]) / d);
        enter = enter.max(t0.min(t1));
        leave = leave.min(t0.max(t1));
        if enter.is_nan() || leave.is_nan() || enter > leave {
            return false;
        }
    }
    true
}

/// A lower bound on the signed distance of anything in `a` to anything in `b`: the
/// Euclidean gap of the boxes, or `−∞` (as `-f64::MAX`) when they overlap.
fn aabb_gap(a: &Aabb, b: &Aabb) -> f64 {
    let lo = (b.mins - a.maxs).max(a.mins - b.maxs);
    let gap = lo.max(parry3d_f64::math::Vector::ZERO);
    if gap == parry3d_f64::math::Vector::ZERO {
        -f64::MAX
    } else {
        gap.length()
    }
}
