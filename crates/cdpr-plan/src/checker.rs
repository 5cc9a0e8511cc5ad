//! The cable robot's validity checker, on `cdpr-collide`: the platform box at a pose must
//! keep an exact signed distance `≥ x_lower` to the obstacle set and its reference point
//! must be in the workspace; a motion is checked with the platform's swept body (the hull
//! of the box at both ends: exact for the translations the planner makes).

use crate::error::PlanError;
use crate::space::StateSpace;
use crate::validity::{CheckCounts, Clearance, MotionValidator, NearMemo, StateValidityChecker};
use cdpr_collide::{CollideError, Collider, DistanceRoutine, Nearest, OrientedPlatform};
use cdpr_model::{Aabb, Scene};
use nalgebra::Vector3;
use std::cell::Cell;

/// The exact-box clearance rule for a scene's platform among its obstacles.
///
/// # Example
/// ```
/// use cdpr_model::Scene;
/// use cdpr_plan::{CdprChecker, MotionValidator, StateValidityChecker};
/// use nalgebra::Vector3;
/// // [P1]'s S1: the platform box among the cylinder, in the workspace box.
/// let scene = Scene::from_json_str(r#"{
///   "robot": {"name": "S1", "motion": "translational3", "gravity": [0, 0, 9.81],
///     "platform": {"mass": 1, "com": [0, 0, 0], "box": [0.2, 0.2, 0.1]},
///     "cables": [
///       {"anchor": [0, 0, 0], "attachment": [-0.1, -0.1, -0.05], "t_min": 1, "t_max": 300, "ea": 1e4},
///       {"anchor": [2, 0, 0], "attachment": [0.1, -0.1, -0.05], "t_min": 1, "t_max": 300, "ea": 1e4},
///       {"anchor": [2, 1.5, 0], "attachment": [0.1, 0.1, -0.05], "t_min": 1, "t_max": 300, "ea": 1e4},
///       {"anchor": [0, 1.5, 0], "attachment": [-0.1, 0.1, -0.05], "t_min": 1, "t_max": 300, "ea": 1e4}]},
///   "obstacles": [{"cylinder": {"a": [0.5, 0.75, 0.5], "b": [1.5, 0.75, 0.5], "radius": 0.25}}],
///   "workspace": {"min": [0, 0, 0], "max": [2, 1.5, 1.8]}
/// }"#).unwrap();
/// let checker = CdprChecker::from_scene(&scene, 0.01).unwrap();
/// // The 0.2 × 0.2 × 0.1 m box 0.2 m below the cylinder (its top at z = 0.95, the
/// // cylinder's bottom at z = 0.75).
/// let c = checker.clearance(&Vector3::new(1.0, 0.75, 1.0));
/// assert!((c.distance - 0.2).abs() < 1e-12);
/// assert!((c.direction - Vector3::z()).norm() < 1e-9);
/// // Straight up through the cylinder: invalid.
/// assert!(!checker.check_motion(&Vector3::new(1.0, 0.75, 0.15), &Vector3::new(1.0, 0.75, 1.0)));
/// // Sliding under the cylinder along y: least clearance 0.2 m, at y = 0.75.
/// let d = checker.motion_clearance(&Vector3::new(1.0, 0.2, 1.0), &Vector3::new(1.0, 1.3, 1.0));
/// assert!((d - 0.2).abs() < 1e-12);
/// ```
#[derive(Debug, Clone)]
pub struct CdprChecker {
    collider: Collider,
    space: StateSpace,
    /// The platform at the space's orientation: its rotation converted once.
    platform: OrientedPlatform,
    min_clearance: f64,
    counts: Cell<CheckCounts>,
}

impl CdprChecker {
    /// From a collider, the space (workspace and orientation) and `x_lower`, m.
    pub fn new(collider: Collider, space: StateSpace, min_clearance: f64) -> Self {
        let platform = OrientedPlatform::new(collider.platform, space.orientation);
        Self {
            collider,
            space,
            platform,
            min_clearance,
            counts: Cell::default(),
        }
    }

    /// From a scene: its obstacles and platform box, its workspace (required) and its
    /// task's orientation (zero without a task); valid states keep `x_lower` (m, the
    /// planner's [`PlannerSettings::x_lower`](crate::PlannerSettings::x_lower)).
    ///
    /// # Errors
    /// [`PlanError::Collide`] for a bad obstacle or platform box,
    /// [`PlanError::Missing`] without a workspace.
    pub fn from_scene(scene: &Scene, x_lower: f64) -> Result<Self, PlanError> {
        let collider = Collider::from_scene(scene)?;
        let space = space_of(scene)?;
        Ok(Self::new(collider, space, x_lower))
    }

    /// The space it checks in.
    pub fn space(&self) -> &StateSpace {
        &self.space
    }

    /// The collision layer it asks.
    pub fn collider(&self) -> &Collider {
        &self.collider
    }
}

/// From this length on (m) a motion is first tried against
/// [`ObstacleSet::surely_closer_along`](cdpr_collide::ObstacleSet::surely_closer_along):
/// the long chords of the shortcuts, which mostly cut through an obstacle; the search's
/// steps are shorter, where the certificate would rarely spare the full check.
pub const CERTIFY_FROM: f64 = 0.05;

/// How far above the nearest obstacle [`CdprChecker::clearance_near`] lists the
/// obstacles around a point, m; the list serves while the point stays within half this.
pub const MEMO_REACH: f64 = 0.05;

/// The routine of [`StateValidityChecker::clearance_near`], the taut pass's queries: the
/// prism closed form first. The search's clearances and validity keep
/// [`DistanceRoutine::General`], so its trees are the same to the bit as before the
/// closed form (RRT\*-APF's steering follows the clearance's last bits).
const PRISM_FIRST: DistanceRoutine = DistanceRoutine::PrismFirst;

impl CdprChecker {
    fn count_clearance(&self) {
        let mut n = self.counts.get();
        n.clearance += 1;
        self.counts.set(n);
    }
}

/// The clearance of a nearest-obstacle answer: `+∞` without obstacles, `−∞` for a
/// position that cannot be placed (as far from valid as can be).
fn clearance_of(near: Result<Option<Nearest>, CollideError>) -> Clearance {
    match near {
        Ok(Some(near)) => Clearance {
            distance: near.distance(),
            direction: near.separation.normal,
        },
        Ok(None) => Clearance {
            distance: f64::INFINITY,
            direction: Vector3::zeros(),
        },
        Err(_) => Clearance {
            distance: f64::NEG_INFINITY,
            direction: Vector3::zeros(),
        },
    }
}

/// The scene's state space: its workspace and its task's orientation (rad).
///
/// # Errors
/// [`PlanError::Missing`] when the scene has no workspace.
pub fn space_of(scene: &Scene) -> Result<StateSpace, PlanError> {
    let bounds: Aabb = scene
        .workspace
        .ok_or(PlanError::Missing { field: "workspace" })?;
    let orientation = scene
        .task
        .as_ref()
        .map_or_else(Vector3::zeros, |t| t.euler_deg.map(f64::to_radians));
    Ok(StateSpace::new(bounds, orientation))
}

impl StateValidityChecker for CdprChecker {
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
        self.space.contains(p)
    }

    fn clearance(&self, p: &Vector3<f64>) -> Clearance {
        self.count_clearance();
        // `Collider::platform` at the space's pose, the body placed without converting
        // the rotation again (the same body to the bit).
        clearance_of(
            self.platform
                .at(p)
                .map(|body| self.collider.obstacles.nearest(&body)),
        )
    }

    /// The least signed distance over the obstacles, as [`clearance`](Self::clearance)
    /// but measured by [`DistanceRoutine::PrismFirst`] (the platform box against boxes
    /// turned about z or cylinders along a box axis in closed form: the same value to
    /// rounding, ~10⁻¹⁶ m, several times cheaper than GJK), of which only those whose
    /// Lipschitz bound from `memo` could be the least are asked ([`NearMemo`]); the memo is listed anew (every obstacle within
    /// [`MEMO_REACH`] above the nearest) when it is empty, `p` is more than half that from
    /// where it was listed, or the bound of the unlisted obstacles no longer proves them
    /// farther.
    fn clearance_near(&self, p: &Vector3<f64>, memo: &mut NearMemo) -> Clearance {
        // The distances are computed to ~10⁻¹² m; a bound this far below the best still
        // asks the obstacle, so an error in them cannot hide the nearest.
        const SLACK: f64 = 1e-9;
        self.count_clearance();
        let body = match self.platform.at(p) {
            Ok(body) => body,
            Err(e) => return clearance_of(Err(e)),
        };
        let obstacles = self.collider.obstacles.obstacles();
        if let Some(at) = memo.at {
            let moved = (p - at).norm();
            if moved <= 0.5 * MEMO_REACH {
                let mut best: Option<Nearest> = None;
                for &(j, d) in &memo.near {
                    if best.is_some_and(|b| d - moved - SLACK >= b.distance()) {
                        break;
                    }
                    let separation = obstacles[j].signed_distance_by(&body, PRISM_FIRST);
                    if best.is_none_or(|b| separation.distance < b.distance()) {
                        best = Some(Nearest {
                            obstacle: j,
                            separation,
                        });
                    }
                }
                if let Some(b) = best
                    && b.distance() < memo.reach - moved - SLACK
                {
                    return clearance_of(Ok(Some(b)));
                }
            }
        }
        let nearest = self.collider.obstacles.nearest_by(&body, PRISM_FIRST);
        memo.at = Some(*p);
        memo.near.clear();
        memo.reach = f64::INFINITY;
        if let Some(n) = nearest {
            let reach = n.distance() + MEMO_REACH;
            let within = self.collider.obstacles.within_by(&body, reach, PRISM_FIRST);
            if within.len() < obstacles.len() {
                memo.reach = reach;
            }
            memo.near
                .extend(within.iter().map(|w| (w.obstacle, w.distance())));
            memo.near.sort_by(|a, b| a.1.total_cmp(&b.1));
        }
        clearance_of(Ok(nearest))
    }
}

impl MotionValidator for CdprChecker {
    fn check_motion(&self, a: &Vector3<f64>, b: &Vector3<f64>) -> bool {
        let mut n = self.counts.get();
        n.motion += 1;
        self.counts.set(n);
        if !(self.space.contains(a) && self.space.contains(b)) {
            return false;
        }
        // A long translation first meets the certificate: the platform box surely comes
        // too close to a ball inside an obstacle (a chord through it).
        if (b - a).norm() >= CERTIFY_FROM {
            let platform = &self.collider.platform;
            let rotation = *self.platform.rotation();
            let centre = rotation * platform.center();
            let half = platform.half_extents().unwrap_or_else(Vector3::zeros);
            if self.collider.obstacles.surely_closer_along(
                &(a + centre),
                &(b + centre),
                &rotation,
                &half,
                self.min_clearance,
            ) {
                return false;
            }
        }
        let Ok(swept) = self.platform.swept(a, b, &self.collider.options) else {
            return false;
        };
        // Valid when no piece of the sweep comes closer than the threshold (plus the
        // sweep's margin) to any obstacle; the early-exit query skips EPA on overlaps.
        let limit = self.min_clearance + swept.margin();
        swept
            .pieces()
            .iter()
            .all(|piece| !self.collider.obstacles.any_closer_than(piece, limit))
    }

    /// The swept body's distance ([`Collider::platform_motion`]): the hull of the box at
    /// both ends, exact for a translation (the planner's motions); `−∞` for a position
    /// that cannot be placed.
    fn motion_clearance(&self, a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
        let (pa, pb) = (self.space.pose(a), self.space.pose(b));
        match self.collider.platform_motion(&pa, &pb) {
            Ok(near) => near.map_or(f64::INFINITY, |n| n.distance()),
            Err(_) => f64::NEG_INFINITY,
        }
    }
}
