//! A set of obstacles with a broad phase: parry3d's BVH over their bounding boxes, searched
//! best-first with the gap between bounding boxes as a lower bound on the distance, so a
//! query visits few obstacles and its cost grows sub-linearly with their number.

use crate::body::Body;
use crate::distance::Separation;
use crate::error::CollideError;
use crate::obstacle::ObstacleShape;
use crate::swept::SweptBody;
use cdpr_model::Obstacle;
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
}

impl ObstacleSet {
    /// Indexes `obstacles`.
    pub fn new(obstacles: Vec<ObstacleShape>) -> Self {
        let aabbs: Vec<Aabb> = obstacles.iter().map(|o| *o.parry_aabb()).collect();
        let bvh = Bvh::from_leaves(BvhBuildStrategy::Binned, &aabbs);
        Self { obstacles, bvh }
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

    /// As [`ObstacleSet::nearest`], only among obstacles closer than `max_distance`.
    pub fn nearest_below(&self, body: &Body, max_distance: f64) -> Option<Nearest> {
        if self.obstacles.is_empty() {
            return None;
        }
        let query = body.parry_aabb();
        let (_, best) = self.bvh.find_best(
            max_distance,
            |node, _| aabb_gap(&query, &node.aabb()),
            |leaf, _| {
                let i = leaf as usize;
                let separation = self.obstacles.get(i)?.signed_distance(body);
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
        let query = body.parry_aabb().loosened(bound.max(0.0));
        let mut near: Vec<Nearest> = self
            .bvh
            .intersect_aabb(&query)
            .filter_map(|leaf| {
                let i = leaf as usize;
                let separation = self.obstacles.get(i)?.signed_distance(body);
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
