//! Interference-free poses: cables apart from each other, cables and platform clear of the
//! obstacles, no cable through the platform.
//!
//! At a pose, with the thresholds of the scene ([`Clearances`], each read from its one home
//! in the scene file by `cdpr_scene::SceneFile::clearances`):
//!
//! | part | margin | unit |
//! |---|---|---|
//! | `cable_cable` | `min_{i<j} d(cable_i, cable_j) − cable_pair` (pairs that share an attachment point skipped, as the reconfiguration does) | m |
//! | `cable_obstacle` | `min_i d(cable_i, obstacles) − D_min` | m |
//! | `platform_obstacle` | `d(platform box, obstacles) − x_lower` | m |
//! | `cable_platform` | minus the longest length of a cable inside the platform box | m |
//!
//! The condition's margin is the least of the four (m), feasible when it is ≥ 0. A part
//! that does not apply (no obstacles, fewer than two cables) is `+∞` and drops out; the
//! cable–platform part always applies (0 without a crossing), so the margin is finite.
//! Distances are cdpr-collide's: the segment–segment closed form for cable pairs, GJK and
//! the cylinder closed forms for obstacles.

use crate::condition::{Condition, Verdict};
use cdpr_collide::{Clearances, CollideError, Collider, cable};
use cdpr_model::{Pose, Robot};

/// Attachments closer than this (m) count as one point: their cables always touch there.
const SHARED_ATTACHMENT: f64 = 1e-9;

/// The four parts of the interference margin at one pose, m (`+∞` where a part does not
/// apply).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InterferenceMargins {
    /// `min d(cable_i, cable_j) − cable_pair`.
    pub cable_cable: f64,
    /// `min d(cable_i, obstacles) − D_min`.
    pub cable_obstacle: f64,
    /// `d(platform, obstacles) − x_lower`.
    pub platform_obstacle: f64,
    /// Minus the longest cable length inside the platform.
    pub cable_platform: f64,
}

impl InterferenceMargins {
    /// The least of the four, m.
    ///
    /// ```
    /// use cdpr_workspace::interference::InterferenceMargins;
    /// let m = InterferenceMargins { cable_cable: 0.3, cable_obstacle: f64::INFINITY,
    ///     platform_obstacle: -0.01, cable_platform: 0.0 };
    /// assert_eq!(m.least(), -0.01);
    /// ```
    pub fn least(&self) -> f64 {
        [
            self.cable_cable,
            self.cable_obstacle,
            self.platform_obstacle,
            self.cable_platform,
        ]
        .into_iter()
        .fold(f64::INFINITY, f64::min)
    }
}

/// The interference-free condition (see the module docs).
#[derive(Debug, Clone)]
pub struct Interference<'a> {
    robot: &'a Robot,
    collider: &'a Collider,
    clearances: Clearances,
}

impl<'a> Interference<'a> {
    /// The condition for `robot` among `collider`'s obstacles with the thresholds
    /// `clearances` (m).
    pub fn new(robot: &'a Robot, collider: &'a Collider, clearances: Clearances) -> Self {
        Interference {
            robot,
            collider,
            clearances,
        }
    }

    /// The four margins at `pose`, m.
    ///
    /// # Errors
    /// [`CollideError::NonFinitePose`] for a pose that is not finite.
    ///
    /// ```
    /// use cdpr_collide::{Clearances, Collider};
    /// use cdpr_model::{Pose, Scene};
    /// use cdpr_workspace::Interference;
    /// let scene = Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
    /// let collider = Collider::from_scene(&scene).unwrap();
    /// let c = Clearances { platform: 0.01, cable: 0.02, cable_pair: 0.02 };
    /// let i = Interference::new(&scene.robot, &collider, c);
    /// // Under the cylinder's middle: the platform's top face is 0.2 m below it.
    /// let m = i.margins(&Pose::from_array([1.0, 0.75, 1.0, 0.0, 0.0, 0.0])).unwrap();
    /// assert!((m.platform_obstacle - (0.2 - 0.01)).abs() < 1e-9);
    /// ```
    pub fn margins(&self, pose: &Pose) -> Result<InterferenceMargins, CollideError> {
        let robot = self.robot;
        let c = &self.clearances;
        let b = cable::attachments(robot, pose)?;
        let mut cable_cable = f64::INFINITY;
        for pair in cable::cable_pairs(robot, pose)? {
            if (b[pair.i] - b[pair.j]).norm() < SHARED_ATTACHMENT {
                continue;
            }
            cable_cable = cable_cable.min(pair.segments.distance - c.cable_pair);
        }
        let cable_obstacle = self
            .collider
            .cables(robot, pose)?
            .into_iter()
            .flatten()
            .map(|n| n.distance() - c.cable)
            .fold(f64::INFINITY, f64::min);
        let platform_obstacle = self
            .collider
            .platform(pose)?
            .map_or(f64::INFINITY, |n| n.distance() - c.platform);
        let cable_platform = -self
            .collider
            .cable_platform_interference(robot, pose)?
            .into_iter()
            .fold(0.0, f64::max);
        Ok(InterferenceMargins {
            cable_cable,
            cable_obstacle,
            platform_obstacle,
            cable_platform,
        })
    }
}

impl Condition for Interference<'_> {
    fn name(&self) -> &str {
        "interference"
    }

    /// A pose the collision layer refuses (not finite) is infeasible with margin `−1` m.
    ///
    /// ```
    /// use cdpr_collide::{Clearances, Collider};
    /// use cdpr_model::{Pose, Scene};
    /// use cdpr_workspace::{Condition, Interference};
    /// let scene = Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
    /// let collider = Collider::from_scene(&scene).unwrap();
    /// let c = Clearances { platform: 0.01, cable: 0.02, cable_pair: 0.02 };
    /// let i = Interference::new(&scene.robot, &collider, c);
    /// // The platform inside the cylinder (axis at z = 0.5 … ) is not interference-free.
    /// let v = i.evaluate(&Pose::from_array([1.0, 0.75, 0.5, 0.0, 0.0, 0.0]));
    /// assert!(!v.feasible && v.margin < 0.0);
    /// ```
    fn evaluate(&self, pose: &Pose) -> Verdict {
        match self.margins(pose) {
            Ok(m) => Verdict::from_margin(m.least()),
            Err(_) => Verdict::from_margin(-1.0),
        }
    }
}
