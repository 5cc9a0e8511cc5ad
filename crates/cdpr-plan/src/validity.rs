//! Validity of states and motions (OMPL's `StateValidityChecker` and `MotionValidator`),
//! and an analytic checker — a ball among spheres — so the planners can be tested without
//! the collision layer.
//!
//! A state is **valid** when the platform's reference point is in the workspace and the
//! platform's signed distance to every obstacle is at least the checker's
//! `min_clearance` (the band's lower limit `x_lower`, docs/conventions.md, "Path planning", step 5). A motion is valid
//! when the body the platform sweeps along it keeps that distance, and both ends are in
//! the (convex) workspace.

use nalgebra::Vector3;
use std::cell::Cell;

/// The platform's signed distance to the nearest obstacle and the direction away from it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clearance {
    /// Signed distance `ρ`, m: negative when the platform penetrates an obstacle;
    /// `+∞` when there are no obstacles.
    pub distance: f64,
    /// Unit vector `∇ρ` pointing away from the nearest obstacle (zero when there is none).
    pub direction: Vector3<f64>,
}

/// Whether single states are valid, and how far they are from the obstacles.
pub trait StateValidityChecker {
    /// The least clearance a valid state needs, m (`x_lower`).
    fn min_clearance(&self) -> f64;
    /// Whether `p` is inside the workspace.
    fn in_workspace(&self, p: &Vector3<f64>) -> bool;
    /// The platform's clearance at `p` (whether `p` is in the workspace or not).
    fn clearance(&self, p: &Vector3<f64>) -> Clearance;
    /// [`clearance`](Self::clearance) at `p`, the same value to rounding (a checker may
    /// measure it by a cheaper exact routine, as [`crate::CdprChecker`] does), helped by what `memo`
    /// remembers of earlier queries near `p` (one memo per point that moves a little,
    /// as a waypoint of the taut pass does). The default ignores the memo; a checker
    /// among many obstacles asks only those that may be the nearest ([`NearMemo`]).
    fn clearance_near(&self, p: &Vector3<f64>, memo: &mut NearMemo) -> Clearance {
        let _ = memo;
        self.clearance(p)
    }
    /// `in_workspace(p) && clearance(p).distance ≥ min_clearance()`.
    fn is_valid(&self, p: &Vector3<f64>) -> bool {
        self.in_workspace(p) && self.clearance(p).distance >= self.min_clearance()
    }
    /// The clearance and motion queries answered so far (zero for a checker that does
    /// not count them).
    fn counts(&self) -> CheckCounts {
        CheckCounts::default()
    }
    /// Adds `extra` to the counts: the queries a clone of this checker answered for it on
    /// another thread ([`crate::run_planner`]'s class choice). The default counts nothing.
    fn add_counts(&self, extra: CheckCounts) {
        let _ = extra;
    }
}

/// What [`StateValidityChecker::clearance_near`] remembers about the obstacles around
/// one point `a`: the obstacles `j` nearer than `reach` there, with their signed
/// distances `ρ_j(a)`, nearest first; every other obstacle was at least `reach` away. A
/// translation changes each `ρ_j` by at most the distance moved (it is 1-Lipschitz), so
/// at `p` with `δ = ‖p − a‖` an obstacle need not be asked when `ρ_j(a) − δ` is not
/// below the least distance found, and the others need not be when `reach − δ` is not.
/// Empty (the default): nothing remembered.
///
/// # Example
/// ```
/// use cdpr_plan::NearMemo;
/// let memo = NearMemo::default();
/// assert!(memo.is_empty() && memo.len() == 0);
/// ```
#[derive(Debug, Clone, Default, PartialEq)]
pub struct NearMemo {
    pub(crate) at: Option<Vector3<f64>>,
    pub(crate) near: Vec<(usize, f64)>,
    pub(crate) reach: f64,
}

impl NearMemo {
    /// Whether it remembers nothing yet.
    pub fn is_empty(&self) -> bool {
        self.at.is_none()
    }

    /// How many obstacles it lists (those a query near its point may ask).
    pub fn len(&self) -> usize {
        self.near.len()
    }
}

/// Whether a straight motion is valid.
pub trait MotionValidator {
    /// Whether the platform moving in a straight line from `a` to `b` stays valid: its
    /// swept body keeps `min_clearance` from every obstacle and both ends are in the
    /// workspace.
    fn check_motion(&self, a: &Vector3<f64>, b: &Vector3<f64>) -> bool;
    /// The platform's least signed distance to the obstacles over the whole straight
    /// motion from `a` to `b`, m: `min_{s ∈ [0, 1]} ρ((1 − s)·a + s·b)`, the distance of
    /// the body it sweeps (exact, not sampled); `+∞` without obstacles.
    fn motion_clearance(&self, a: &Vector3<f64>, b: &Vector3<f64>) -> f64;
}

/// A borrowed checker checks as the checker does (and shares its counters): a second
/// planner can search with the first one's checker ([`crate::class_choice`]).
impl<T: StateValidityChecker + ?Sized> StateValidityChecker for &T {
    fn min_clearance(&self) -> f64 {
        (**self).min_clearance()
    }
    fn in_workspace(&self, p: &Vector3<f64>) -> bool {
        (**self).in_workspace(p)
    }
    fn clearance(&self, p: &Vector3<f64>) -> Clearance {
        (**self).clearance(p)
    }
    fn clearance_near(&self, p: &Vector3<f64>, memo: &mut NearMemo) -> Clearance {
        (**self).clearance_near(p, memo)
    }
    fn is_valid(&self, p: &Vector3<f64>) -> bool {
        (**self).is_valid(p)
    }
    fn counts(&self) -> CheckCounts {
        (**self).counts()
    }
    fn add_counts(&self, extra: CheckCounts) {
        (**self).add_counts(extra)
    }
}

impl<T: MotionValidator + ?Sized> MotionValidator for &T {
    fn check_motion(&self, a: &Vector3<f64>, b: &Vector3<f64>) -> bool {
        (**self).check_motion(a, b)
    }
    fn motion_clearance(&self, a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
        (**self).motion_clearance(a, b)
    }
}

/// How many queries a checker has answered.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct CheckCounts {
    /// Calls to [`StateValidityChecker::clearance`].
    pub clearance: u64,
    /// Calls to [`MotionValidator::check_motion`].
    pub motion: u64,
}

impl CheckCounts {
    /// Both counts summed (saturating).
    ///
    /// # Example
    /// ```
    /// use cdpr_plan::CheckCounts;
    /// let a = CheckCounts { clearance: 3, motion: 1 };
    /// assert_eq!(a.plus(a), CheckCounts { clearance: 6, motion: 2 });
    /// assert_eq!(a.plus(a).minus(a), a);
    /// ```
    pub fn plus(self, other: CheckCounts) -> CheckCounts {
        CheckCounts {
            clearance: self.clearance.saturating_add(other.clearance),
            motion: self.motion.saturating_add(other.motion),
        }
    }

    /// The queries answered since `earlier` (saturating at zero).
    pub fn minus(self, earlier: CheckCounts) -> CheckCounts {
        CheckCounts {
            clearance: self.clearance.saturating_sub(earlier.clearance),
            motion: self.motion.saturating_sub(earlier.motion),
        }
    }
}

/// A ball of radius `body_radius` (the platform) among solid spheres in a box workspace:
/// clearance `ρ(p) = min_i ‖p − c_i‖ − r_i − body_radius`, gradient `(p − c_i)/‖p − c_i‖`
/// of the nearest sphere; a motion is checked exactly by the distance from each centre to
/// the segment.
///
/// # Example
/// ```
/// use cdpr_model::Aabb;
/// use cdpr_plan::{MotionValidator, SphereWorld, StateValidityChecker};
/// use nalgebra::Vector3;
/// let ws = Aabb::new(Vector3::repeat(-2.0), Vector3::repeat(2.0));
/// let world = SphereWorld::new(ws, vec![(Vector3::zeros(), 0.5)], 0.1, 0.01);
/// let c = world.clearance(&Vector3::new(1.0, 0.0, 0.0));
/// assert!((c.distance - 0.4).abs() < 1e-15);
/// assert_eq!(c.direction, Vector3::x());
/// // The segment passes 0.3 from the centre: the ball penetrates by 0.3.
/// assert!(!world.check_motion(&Vector3::new(-1.0, 0.3, 0.0), &Vector3::new(1.0, 0.3, 0.0)));
/// assert!(world.check_motion(&Vector3::new(-1.0, 0.7, 0.0), &Vector3::new(1.0, 0.7, 0.0)));
/// // The least clearance along that motion: 0.7 − 0.5 − 0.1 at x = 0.
/// let d = world.motion_clearance(&Vector3::new(-1.0, 0.7, 0.0), &Vector3::new(1.0, 0.7, 0.0));
/// assert!((d - 0.1).abs() < 1e-15);
/// ```
#[derive(Debug, Clone)]
pub struct SphereWorld {
    /// The workspace box.
    pub workspace: cdpr_model::Aabb,
    /// Obstacle spheres `(centre, radius)`, m.
    pub spheres: Vec<(Vector3<f64>, f64)>,
    /// The platform's radius, m.
    pub body_radius: f64,
    /// Least clearance of a valid state, m.
    pub min_clearance: f64,
    counts: Cell<CheckCounts>,
}

impl SphereWorld {
    /// A world from its parts.
    pub fn new(
        workspace: cdpr_model::Aabb,
        spheres: Vec<(Vector3<f64>, f64)>,
        body_radius: f64,
        min_clearance: f64,
    ) -> Self {
        Self {
            workspace,
            spheres,
            body_radius,
            min_clearance,
            counts: Cell::default(),
        }
    }

    /// The least clearance of the ball along the segment `[a, b]`, m.
    pub fn segment_clearance(&self, a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
        let d = b - a;
        let len2 = d.norm_squared();
        self.spheres
            .iter()
            .map(|(c, r)| {
                let s = if len2 > 0.0 {
                    ((c - a).dot(&d) / len2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                (a + d * s - c).norm() - r - self.body_radius
            })
            .fold(f64::INFINITY, f64::min)
    }
}

impl StateValidityChecker for SphereWorld {
    fn min_clearance(&self) -> f64 {
        self.min_clearance
    }

    fn counts(&self) -> CheckCounts {
        self.counts.get()
    }

    fn add_counts(&self, extra: CheckCounts) {
        self.counts.set(self.counts.get().plus(extra));
    }

    fn in_workspace(&self, p: &Vector3<f64>) -> bool {
        self.workspace.contains(p, 0.0)
    }

    fn clearance(&self, p: &Vector3<f64>) -> Clearance {
        let mut n = self.counts.get();
        n.clearance += 1;
        self.counts.set(n);
        let mut best = Clearance {
            distance: f64::INFINITY,
            direction: Vector3::zeros(),
        };
        for (c, r) in &self.spheres {
            let v = p - c;
            let d = v.norm() - r - self.body_radius;
            if d < best.distance {
                best = Clearance {
                    distance: d,
                    direction: v.try_normalize(0.0).unwrap_or_else(Vector3::z),
                };
            }
        }
        best
    }
}

impl MotionValidator for SphereWorld {
    fn check_motion(&self, a: &Vector3<f64>, b: &Vector3<f64>) -> bool {
        let mut n = self.counts.get();
        n.motion += 1;
        self.counts.set(n);
        self.in_workspace(a)
            && self.in_workspace(b)
            && self.segment_clearance(a, b) >= self.min_clearance
    }

    fn motion_clearance(&self, a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
        self.segment_clearance(a, b)
    }
}
