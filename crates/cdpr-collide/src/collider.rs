//! The robot among its obstacles: the clearance queries the planner, the reconfiguration
//! and `cdpr clearance` ask, built once from a scene.

use crate::cable;
use crate::error::CollideError;
use crate::obstacle_set::{Nearest, ObstacleSet};
use crate::platform::PlatformShape;
use crate::swept::SweepOptions;
use cdpr_model::{Pose, Robot, Scene};
use nalgebra::Vector3;

/// The platform's shape, the obstacle set and the sweep options.
///
/// # Example
/// ```
/// use cdpr_collide::Collider;
/// use cdpr_model::{Pose, Scene};
/// let scene = Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
/// let collider = Collider::from_scene(&scene).unwrap();
/// // The platform box 0.2 m below the cylinder's axis plane: its top face is 0.2 m from
/// // the cylinder's bottom (z = 0.75), 1.0 − 0.05 − 0.75.
/// let near = collider.platform(&Pose::from_array([1.0, 0.75, 1.0, 0.0, 0.0, 0.0])).unwrap().unwrap();
/// assert!((near.distance() - 0.2).abs() < 1e-12);
/// ```
#[derive(Debug, Clone)]
pub struct Collider {
    /// The platform's shape.
    pub platform: PlatformShape,
    /// The obstacles.
    pub obstacles: ObstacleSet,
    /// How rotating motions are subdivided.
    pub options: SweepOptions,
}

impl Collider {
    /// From a scene: its platform box (or point) and its obstacles.
    ///
    /// # Errors
    /// The first bad obstacle (`obstacles[i]…`) or platform box.
    pub fn from_scene(scene: &Scene) -> Result<Self, CollideError> {
        Ok(Self {
            platform: PlatformShape::from_robot(&scene.robot)?,
            obstacles: ObstacleSet::from_specs(&scene.obstacles)?,
            options: SweepOptions::default(),
        })
    }

    /// The obstacle nearest to the platform at `pose` (`None` without obstacles).
    ///
    /// # Errors
    /// [`CollideError::NonFinitePose`].
    pub fn platform(&self, pose: &Pose) -> Result<Option<Nearest>, CollideError> {
        Ok(self.obstacles.nearest(&self.platform.at(pose)?))
    }

    /// The obstacle nearest to the platform's swept body from `from` to `to`: a lower bound
    /// on the distance along the whole motion, exact for a translation.
    ///
    /// # Errors
    /// [`CollideError::NonFinitePose`].
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::Collider;
    /// use cdpr_model::{Pose, Scene};
    /// let scene = Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
    /// let c = Collider::from_scene(&scene).unwrap();
    /// // Passing under the cylinder along y, the box top 0.1 m below it at y = 0.75.
    /// let a = Pose::from_array([1.0, 0.2, 0.9, 0.0, 0.0, 0.0]);
    /// let b = Pose::from_array([1.0, 1.3, 0.9, 0.0, 0.0, 0.0]);
    /// assert!((c.platform_motion(&a, &b).unwrap().unwrap().distance() - 0.1).abs() < 1e-12);
    /// ```
    pub fn platform_motion(&self, from: &Pose, to: &Pose) -> Result<Option<Nearest>, CollideError> {
        let swept = self.platform.swept(from, to, &self.options)?;
        Ok(self.obstacles.nearest_swept(&swept))
    }

    /// For every cable, the obstacle nearest to its segment at `pose`.
    ///
    /// # Errors
    /// [`CollideError::NonFinitePose`].
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::Collider;
    /// use cdpr_model::{Pose, Scene};
    /// let scene = Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
    /// let c = Collider::from_scene(&scene).unwrap();
    /// // Directly under the cylinder's middle, every cable passes beside it, symmetrically.
    /// let d: Vec<f64> = c.cables(&scene.robot, &Pose::from_array([1.0, 0.75, 1.2, 0.0, 0.0, 0.0]))
    ///     .unwrap().iter().map(|n| n.unwrap().distance()).collect();
    /// assert!((d[0] - d[1]).abs() < 1e-9 && (d[0] - d[3]).abs() < 1e-9 && d[0] > 0.0);
    /// ```
    pub fn cables(&self, robot: &Robot, pose: &Pose) -> Result<Vec<Option<Nearest>>, CollideError> {
        (0..robot.cables.len())
            .map(|i| Ok(self.obstacles.nearest(&cable::segment(robot, i, pose)?)))
            .collect()
    }

    /// For every cable, the obstacle nearest to the surface it sweeps while the platform
    /// moves from `from` to `to` (a lower bound along the motion, exact for a translation).
    ///
    /// # Errors
    /// [`CollideError::NonFinitePose`].
    pub fn cables_motion(
        &self,
        robot: &Robot,
        from: &Pose,
        to: &Pose,
    ) -> Result<Vec<Option<Nearest>>, CollideError> {
        self.cable_sweeps(robot, from, to, None)
    }

    /// As [`Collider::cables_motion`], but only the cables whose sweep comes closer than
    /// `limit` (m) to an obstacle get their nearest obstacle; the others are `None`, decided
    /// by the early-exit [`ObstacleSet::any_closer_than`] without computing a distance. For
    /// a constraint `distance ≥ limit` whose satisfied margins are not needed.
    ///
    /// # Errors
    /// [`CollideError::NonFinitePose`].
    pub fn cables_motion_below(
        &self,
        robot: &Robot,
        from: &Pose,
        to: &Pose,
        limit: f64,
    ) -> Result<Vec<Option<Nearest>>, CollideError> {
        self.cable_sweeps(robot, from, to, Some(limit))
    }

    /// The nearest obstacle to each cable's sweep, for every cable or (with `limit`) for
    /// those closer than it.
    fn cable_sweeps(
        &self,
        robot: &Robot,
        from: &Pose,
        to: &Pose,
        limit: Option<f64>,
    ) -> Result<Vec<Option<Nearest>>, CollideError> {
        (0..robot.cables.len())
            .map(|i| {
                let swept = cable::swept_by_platform(robot, i, from, to, &self.options)?;
                let near = limit.is_none_or(|limit| {
                    swept.pieces().iter().any(|piece| {
                        self.obstacles
                            .any_closer_than(piece, limit + swept.margin())
                    })
                });
                Ok(near.then(|| self.obstacles.nearest_swept(&swept)).flatten())
            })
            .collect()
    }

    /// For every cable, the obstacle nearest to the triangle it sweeps while its anchor
    /// moves to `new_anchors[i]` with the platform still at `pose`.
    ///
    /// # Errors
    /// [`CollideError::AnchorCount`] when `new_anchors` has not one entry per cable.
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::{CollideError, Collider};
    /// use cdpr_model::{Pose, Scene};
    /// use nalgebra::Vector3;
    /// let scene = Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
    /// let c = Collider::from_scene(&scene).unwrap();
    /// let pose = Pose::from_array([1.0, 0.75, 1.2, 0.0, 0.0, 0.0]);
    /// let still: Vec<Vector3<f64>> = scene.robot.anchors();
    /// let swept = c.anchors_motion(&scene.robot, &pose, &still).unwrap();
    /// let now = c.cables(&scene.robot, &pose).unwrap();
    /// // Anchors that do not move sweep just the cables.
    /// assert!((swept[0].unwrap().distance() - now[0].unwrap().distance()).abs() < 1e-9);
    /// assert!(matches!(c.anchors_motion(&scene.robot, &pose, &still[..2]), Err(CollideError::AnchorCount { .. })));
    /// ```
    pub fn anchors_motion(
        &self,
        robot: &Robot,
        pose: &Pose,
        new_anchors: &[Vector3<f64>],
    ) -> Result<Vec<Option<Nearest>>, CollideError> {
        self.anchor_sweeps(robot, pose, new_anchors, None)
    }

    /// As [`Collider::anchors_motion`], but `None` for the cables whose anchor sweep stays
    /// at least `limit` (m) from every obstacle, decided without computing a distance.
    ///
    /// # Errors
    /// As [`Collider::anchors_motion`].
    pub fn anchors_motion_below(
        &self,
        robot: &Robot,
        pose: &Pose,
        new_anchors: &[Vector3<f64>],
        limit: f64,
    ) -> Result<Vec<Option<Nearest>>, CollideError> {
        self.anchor_sweeps(robot, pose, new_anchors, Some(limit))
    }

    /// The nearest obstacle to each anchor move's sweep, for every cable or (with `limit`)
    /// for those closer than it.
    fn anchor_sweeps(
        &self,
        robot: &Robot,
        pose: &Pose,
        new_anchors: &[Vector3<f64>],
        limit: Option<f64>,
    ) -> Result<Vec<Option<Nearest>>, CollideError> {
        if new_anchors.len() != robot.cables.len() {
            return Err(CollideError::AnchorCount {
                expected: robot.cables.len(),
                found: new_anchors.len(),
            });
        }
        new_anchors
            .iter()
            .enumerate()
            .map(|(i, a)| {
                let body = cable::swept_by_anchor(robot, i, pose, a)?;
                let near = limit.is_none_or(|limit| self.obstacles.any_closer_than(&body, limit));
                Ok(near.then(|| self.obstacles.nearest(&body)).flatten())
            })
            .collect()
    }

    /// For every cable, the length of it inside the platform at `pose`, m
    /// ([`cable::platform_interference`]); all zero when no cable crosses the platform.
    ///
    /// # Errors
    /// [`CollideError::NonFinitePose`].
    pub fn cable_platform_interference(
        &self,
        robot: &Robot,
        pose: &Pose,
    ) -> Result<Vec<f64>, CollideError> {
        let b = cable::attachments(robot, pose)?;
        robot
            .cables
            .iter()
            .zip(&b)
            .map(|(c, b)| cable::platform_interference(&self.platform, pose, &c.exit_point(b), b))
            .collect()
    }
}
