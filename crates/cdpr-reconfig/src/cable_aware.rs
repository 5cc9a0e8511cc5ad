//! Cable-aware planning (beyond \[P1\]): a validity checker for `cdpr-plan` that accepts a
//! platform position only when, besides the platform's own clearance, **every cable can
//! still be kept clear of the obstacles by some anchor position in its reach box**.
//!
//! \[P1\] plans the platform alone and reconfigures afterwards. In S1 with the moved goal
//! the shortest way round the cylinder passes where no anchor of a lattice over cable 1's
//! box keeps the cable off the cylinder (the S1 finding, docs/conventions.md reading; `cargo xtask reproduce` shows the map), so
//! the walk must fail there whatever the swarm does. Planning with this checker keeps
//! the path inside the region where a reconfiguration can exist.
//!
//! The robot with those anchors (for each cable the clear one nearest its current
//! anchor) must also be able to hold the platform there (feasible tensions), unless the
//! check is switched off ([`CableAwareChecker::with_tensions`]).
//!
//! A robot without reach boxes has one candidate per cable, its fixed anchor: the test is
//! then exact — the cable's segment at a state, the triangle `(a, B(p), B(q))` it sweeps
//! along a translation — and is what `cdpr plan --cables` plans with.
//!
//! The cable test is a necessary condition checked on a grid: for cable `i` at platform position
//! `p`, some anchor of a `grid × grid` [`lattice`] over its reach box (one point per flat axis)
//! gives the cable segment a clearance `≥ D_min + slack`. Motions are cut into pieces of
//! at most `resolution` metres, and on each piece one anchor per cable must keep the
//! triangle the cable sweeps clear, as the walk's segments need.

use crate::reach::lattice;
use cdpr_collide::Collider;
use cdpr_model::{Load, Pose, Robot};
use cdpr_plan::{
    CdprChecker, CheckCounts, Clearance, MotionValidator, NearMemo, StateValidityChecker,
};
use nalgebra::Vector3;

/// The checker: [`CdprChecker`]'s platform test plus the cables' reachability.
#[derive(Debug, Clone)]
pub struct CableAwareChecker {
    inner: CdprChecker,
    robot: Robot,
    candidates: Vec<Vec<Vector3<f64>>>,
    required: f64,
    resolution: f64,
    orientation: Vector3<f64>,
    load: Load,
    tensions: bool,
}

impl CableAwareChecker {
    /// Wraps `inner`: cables of `robot` (anchors on a `grid × grid` lattice over each reach
    /// box) must keep `required` metres from the obstacles; motions are sampled every
    /// `resolution` metres.
    pub fn new(
        inner: CdprChecker,
        robot: &Robot,
        load: &Load,
        required: f64,
        grid: usize,
        resolution: f64,
    ) -> Self {
        let candidates = robot
            .cables
            .iter()
            .enumerate()
            .map(|(i, c)| match &robot.reach {
                None => vec![c.anchor],
                Some(reach) => {
                    let mut v = lattice(&reach[i], grid);
                    // Nearest to the current anchor first: the anchors move least.
                    v.sort_by(|p, q| (p - c.anchor).norm().total_cmp(&(q - c.anchor).norm()));
                    v.insert(0, c.anchor);
                    v
                }
            })
            .collect();
        let orientation = inner.space().pose(&Vector3::zeros()).euler;
        Self {
            inner,
            robot: robot.clone(),
            candidates,
            required,
            resolution,
            orientation,
            load: *load,
            tensions: true,
        }
    }

    /// With (the default) or without the static-feasibility test of the tensions.
    pub fn with_tensions(mut self, tensions: bool) -> Self {
        self.tensions = tensions;
        self
    }

    fn collider(&self) -> &Collider {
        self.inner.collider()
    }

    /// Whether every cable has some candidate anchor keeping it `required` from the
    /// obstacles with the platform at `p`, and the robot with, for each cable, the clear
    /// candidate nearest to its current anchor can hold the platform there (feasible
    /// tensions).
    pub fn cables_reachable(&self, p: &Vector3<f64>) -> bool {
        self.cables_reachable_along(p, p)
    }

    /// As [`CableAwareChecker::cables_reachable`] for the platform moving from `p` to
    /// `q`: each cable needs one candidate anchor whose swept triangle `(a, B(p), B(q))`
    /// keeps `required`, as the walk's segments do; tensions must be feasible at both ends.
    pub fn cables_reachable_along(&self, p: &Vector3<f64>, q: &Vector3<f64>) -> bool {
        let (pp, pq) = (
            Pose::new(*p, self.orientation),
            Pose::new(*q, self.orientation),
        );
        let r = pp.rotation();
        let mut chosen = Vec::with_capacity(self.robot.cables.len());
        for i in 0..self.robot.cables.len() {
            let cable = self.robot.cables[i];
            let (bp, bq) = (cable.attachment_point(p, &r), cable.attachment_point(q, &r));
            let clear = self.candidates[i].iter().find(|a| {
                // The cable with its anchor at the candidate: its segment, or the triangle
                // its fixed exit point spans with the attachment's motion.
                let exit = cable.with_anchor(**a).exit_point(&bp);
                let body = if p == q {
                    cdpr_collide::Body::segment(&exit, &bp)
                } else {
                    cdpr_collide::Body::triangle(&exit, &bp, &bq)
                };
                body.is_ok_and(|body| {
                    !self
                        .collider()
                        .obstacles
                        .any_closer_than(&body, self.required)
                })
            });
            match clear {
                Some(a) => chosen.push(*a),
                None => return false,
            }
        }
        if !self.tensions {
            return true;
        }
        let Ok(robot) = self.robot.with_anchors(&chosen) else {
            return false;
        };
        [pp, pq].iter().all(|pose| {
            let w = robot.external_wrench(pose, &self.load);
            cdpr_tension::is_wrench_feasible(&robot, pose, w.as_slice()).unwrap_or(false)
        })
    }
}

impl StateValidityChecker for CableAwareChecker {
    fn min_clearance(&self) -> f64 {
        self.inner.min_clearance()
    }

    fn counts(&self) -> CheckCounts {
        self.inner.counts()
    }

    fn add_counts(&self, extra: CheckCounts) {
        self.inner.add_counts(extra);
    }

    fn in_workspace(&self, p: &Vector3<f64>) -> bool {
        self.inner.in_workspace(p)
    }

    fn clearance(&self, p: &Vector3<f64>) -> Clearance {
        self.inner.clearance(p)
    }

    /// The platform's, as [`Self::clearance`]: the inner checker's memo and routine.
    fn clearance_near(&self, p: &Vector3<f64>, memo: &mut NearMemo) -> Clearance {
        self.inner.clearance_near(p, memo)
    }

    fn is_valid(&self, p: &Vector3<f64>) -> bool {
        self.inner.is_valid(p) && self.cables_reachable(p)
    }
}

impl MotionValidator for CableAwareChecker {
    fn check_motion(&self, a: &Vector3<f64>, b: &Vector3<f64>) -> bool {
        if !self.inner.check_motion(a, b) {
            return false;
        }
        let n = ((b - a).norm() / self.resolution).ceil().max(1.0) as usize;
        (0..n).all(|s| {
            let (u, v) = (s as f64 / n as f64, (s + 1) as f64 / n as f64);
            self.cables_reachable_along(&a.lerp(b, u), &a.lerp(b, v))
        })
    }

    fn motion_clearance(&self, a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
        self.inner.motion_clearance(a, b)
    }
}

/// The least distance, m, from the obstacles of the triangle each cable sweeps with the
/// robot's own anchors while the platform follows `path` (at the fixed `orientation`,
/// rad): exact for the path's straight, translational segments; `+∞` without obstacles.
///
/// # Errors
/// [`cdpr_collide::CollideError`] for a non-finite waypoint.
///
/// # Example
/// ```
/// use cdpr_collide::Collider;
/// use cdpr_model::Scene;
/// use cdpr_reconfig::cable_aware::least_cable_clearance;
/// use nalgebra::Vector3;
/// let scene = Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
/// let collider = Collider::from_scene(&scene).unwrap();
/// let path = [Vector3::new(1.0, 0.75, 1.2), Vector3::new(1.2, 0.75, 1.2)];
/// let d = least_cable_clearance(&collider, &scene.robot, &path, &Vector3::zeros()).unwrap();
/// let at_start = collider.cables(&scene.robot, &cdpr_model::Pose::new(path[0], Vector3::zeros())).unwrap();
/// assert!(at_start.iter().all(|n| n.unwrap().distance() >= d - 1e-12));
/// ```
pub fn least_cable_clearance(
    collider: &Collider,
    robot: &Robot,
    path: &[Vector3<f64>],
    orientation: &Vector3<f64>,
) -> Result<f64, cdpr_collide::CollideError> {
    let mut least = f64::INFINITY;
    for pair in path.windows(2) {
        let (a, b) = (
            Pose::new(pair[0], *orientation),
            Pose::new(pair[1], *orientation),
        );
        for near in collider.cables_motion(robot, &a, &b)?.into_iter().flatten() {
            least = least.min(near.distance());
        }
    }
    Ok(least)
}
