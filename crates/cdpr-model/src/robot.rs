//! The robot: its cables, its platform and its motion pattern, with validation; and every
//! method of the robot at a pose (kinematics, wrench matrix, external wrench, stiffness),
//! each delegating to the module of its concept.

pub use crate::cable::Cable;
use crate::error::ModelError;
use crate::external::{self, Load};
use crate::kinematics::Kinematics;
use crate::limits::{self, check_range_vec};
use crate::motion::MotionPattern;
use crate::platform::Platform;
use crate::pose::Pose;
use crate::state::MotionState;
use crate::stiffness::{CableLength, Stiffness};
use crate::wrench::{self, WrenchMatrix};
use nalgebra::{DVector, Matrix3, Vector3};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// An axis-aligned box `[min, max]` in the world frame, metres. A flat side
/// (`min[k] == max[k]`) fixes that axis.
///
/// # Example
/// ```
/// use cdpr_model::Aabb;
/// use nalgebra::Vector3;
/// let b = Aabb::new(Vector3::new(0.0, 0.0, 0.0), Vector3::new(0.95, 0.7, 0.0));
/// assert!(b.contains(&Vector3::new(0.5, 0.5, 0.0), 0.0));
/// assert!(!b.contains(&Vector3::new(0.5, 0.8, 0.0), 1e-9));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Aabb {
    /// Lower corner, metres.
    #[serde(deserialize_with = "crate::arrays::position")]
    #[schemars(with = "[f64; 3]", transform = limits::COORDINATE.schema_range())]
    pub min: Vector3<f64>,
    /// Upper corner, metres.
    #[serde(deserialize_with = "crate::arrays::position")]
    #[schemars(with = "[f64; 3]", transform = limits::COORDINATE.schema_range())]
    pub max: Vector3<f64>,
}

impl Aabb {
    /// A box from its corners.
    pub fn new(min: Vector3<f64>, max: Vector3<f64>) -> Self {
        Self { min, max }
    }

    /// Whether `p` lies in the box grown by `tolerance` on every side.
    pub fn contains(&self, p: &Vector3<f64>, tolerance: f64) -> bool {
        (0..3).all(|k| p[k] >= self.min[k] - tolerance && p[k] <= self.max[k] + tolerance)
    }

    /// The point of the box nearest to `p` (componentwise clamp).
    pub fn clamp(&self, p: &Vector3<f64>) -> Vector3<f64> {
        Vector3::from_fn(|k, _| p[k].clamp(self.min[k], self.max[k]))
    }

    /// The box's centre.
    pub fn center(&self) -> Vector3<f64> {
        (self.min + self.max) * 0.5
    }

    /// Checks that the corners are finite and `min ≤ max` on every axis; `path` names the
    /// box in errors.
    pub fn validate(&self, path: &str) -> Result<(), ModelError> {
        check_range_vec(&format!("{path}.min"), &self.min, limits::COORDINATE)?;
        check_range_vec(&format!("{path}.max"), &self.max, limits::COORDINATE)?;
        for axis in 0..3 {
            if self.min[axis] > self.max[axis] {
                return Err(ModelError::EmptyBox {
                    path: path.to_owned(),
                    axis,
                    min: self.min[axis],
                    max: self.max[axis],
                });
            }
        }
        Ok(())
    }
}

/// A cable robot: a platform held by `m` cables, moving in one [`MotionPattern`].
///
/// Build one from a scene file with [`Scene::from_json_str`](crate::Scene::from_json_str),
/// or with [`Robot::new`] and the `with_*` methods (the struct is `#[non_exhaustive]`, so
/// a new field does not break its users) and then call [`Robot::validate`].
///
/// # Example
/// ```
/// use cdpr_model::{Cable, MotionPattern, Platform, Robot};
/// use nalgebra::Vector3;
/// let corner = |x: f64, y: f64| {
///     Cable::new(Vector3::new(x, y, 0.0), Vector3::zeros(), 1.0, 300.0).with_ea(1.0e4)
/// };
/// let robot = Robot::new(
///     "point robot",
///     MotionPattern::Translational3,
///     Platform::new(1.0, Vector3::zeros()),
///     vec![corner(0.0, 0.0), corner(2.0, 0.0), corner(2.0, 1.5), corner(0.0, 1.5)],
/// )
/// .with_gravity(Vector3::new(0.0, 0.0, 9.81));
/// robot.validate().unwrap();
/// assert_eq!(robot.redundancy(), 1);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
#[non_exhaustive]
pub struct Robot {
    /// A human-readable name.
    pub name: String,
    /// The motion pattern.
    pub motion: MotionPattern,
    /// Gravitational acceleration in the world frame, m/s². Default `(0, 0, −9.81)` (z up).
    #[serde(
        default = "default_gravity",
        deserialize_with = "crate::arrays::acceleration"
    )]
    #[schemars(with = "[f64; 3]", transform = limits::GRAVITY.schema_range())]
    pub gravity: Vector3<f64>,
    /// The platform.
    pub platform: Platform,
    /// The cables, in order; cable `i` of the papers is `cables[i - 1]`.
    #[schemars(length(min = 3))]
    pub cables: Vec<Cable>,
    /// For a reconfigurable robot: the box each anchor may move in, one per cable.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reach: Option<Vec<Aabb>>,
}

fn default_gravity() -> Vector3<f64> {
    Vector3::new(0.0, 0.0, -9.81)
}

impl Robot {
    /// A robot named `name` moving in `motion`, with `platform` and `cables` (in order),
    /// under the default gravity `(0, 0, −9.81)` m/s² and without reach boxes. Not
    /// validated: see [`Robot::validate`].
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{MotionPattern, Platform, Robot};
    /// use nalgebra::Vector3;
    /// let robot = Robot::new("empty", MotionPattern::Spatial6, Platform::new(1.0, Vector3::zeros()), vec![]);
    /// assert_eq!((robot.gravity.z, robot.cable_count(), robot.reach.is_none()), (-9.81, 0, true));
    /// assert!(robot.validate().is_err()); // no cables
    /// ```
    pub fn new(
        name: impl Into<String>,
        motion: MotionPattern,
        platform: Platform,
        cables: Vec<Cable>,
    ) -> Self {
        Self {
            name: name.into(),
            motion,
            gravity: default_gravity(),
            platform,
            cables,
            reach: None,
        }
    }

    /// This robot under gravity `gravity` (world frame, m/s²).
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{MotionPattern, Platform, Robot};
    /// use nalgebra::Vector3;
    /// let robot = Robot::new("r", MotionPattern::Spatial6, Platform::new(1.0, Vector3::zeros()), vec![])
    ///     .with_gravity(Vector3::new(0.0, -9.81, 0.0));
    /// assert_eq!(robot.gravity.y, -9.81);
    /// ```
    pub fn with_gravity(mut self, gravity: Vector3<f64>) -> Self {
        self.gravity = gravity;
        self
    }

    /// This robot made reconfigurable: anchor `i` may move in `reach[i]` (one box per
    /// cable, checked by [`Robot::validate`]).
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Aabb, MotionPattern, Platform, Robot};
    /// use nalgebra::Vector3;
    /// let reach = vec![Aabb::new(Vector3::zeros(), Vector3::new(1.0, 1.0, 0.0))];
    /// let robot = Robot::new("r", MotionPattern::Spatial6, Platform::new(1.0, Vector3::zeros()), vec![])
    ///     .with_reach(reach.clone());
    /// assert_eq!(robot.reach, Some(reach));
    /// ```
    pub fn with_reach(mut self, reach: Vec<Aabb>) -> Self {
        self.reach = Some(reach);
        self
    }

    /// Number of cables `m`.
    pub fn cable_count(&self) -> usize {
        self.cables.len()
    }

    /// Degrees of freedom `n` of the motion pattern.
    pub fn dof(&self) -> usize {
        self.motion.dof()
    }

    /// Degree of redundancy `r = m − n` (0 when there are too few cables; validation
    /// rejects that case).
    pub fn redundancy(&self) -> usize {
        self.cable_count().saturating_sub(self.dof())
    }

    /// Tension lower bounds `t_min` (N), one per cable.
    pub fn t_min(&self) -> nalgebra::DVector<f64> {
        nalgebra::DVector::from_iterator(self.cables.len(), self.cables.iter().map(|c| c.t_min))
    }

    /// Tension upper bounds `t_max` (N), one per cable.
    pub fn t_max(&self) -> nalgebra::DVector<f64> {
        nalgebra::DVector::from_iterator(self.cables.len(), self.cables.iter().map(|c| c.t_max))
    }

    /// The anchors `a_i` (world, m), one per cable, in order: the reconfiguration's
    /// decision variables. The geometry at a pose is [`Cable::at`].
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Scene;
    /// let scene = Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
    /// let moved = scene.robot.with_anchors(&scene.robot.anchors()).unwrap();
    /// assert_eq!(moved, scene.robot);
    /// ```
    pub fn anchors(&self) -> Vec<Vector3<f64>> {
        self.cables.iter().map(|c| c.anchor).collect()
    }

    /// A copy of this robot with the anchors moved to `anchors` (one per cable).
    ///
    /// # Errors
    /// [`ModelError::Length`] when `anchors.len()` differs from the number of cables.
    pub fn with_anchors(&self, anchors: &[Vector3<f64>]) -> Result<Robot, ModelError> {
        if anchors.len() != self.cables.len() {
            return Err(ModelError::Length {
                path: "anchors".into(),
                expected: self.cables.len(),
                found: anchors.len(),
            });
        }
        let mut robot = self.clone();
        for (cable, anchor) in robot.cables.iter_mut().zip(anchors) {
            *cable = cable.with_anchor(*anchor);
        }
        Ok(robot)
    }

    /// Checks every field: at least `n` cables; finite numbers; `0 ≤ t_min < t_max`;
    /// `ea > 0`; the platform ([`Platform::validate`]: mass, box, inertia); one non-empty
    /// reach box per cable.
    ///
    /// # Errors
    /// The first problem found, with the JSON path of the field (`robot.cables[3].t_min`).
    pub fn validate(&self) -> Result<(), ModelError> {
        check_range_vec("robot.gravity", &self.gravity, limits::GRAVITY)?;
        self.platform.validate(self.motion)?;
        if self.cables.len() < self.dof() {
            return Err(ModelError::TooFewCables {
                cables: self.cables.len(),
                dof: self.dof(),
            });
        }
        for (i, c) in self.cables.iter().enumerate() {
            c.validate(&format!("robot.cables[{i}]"))?;
        }
        if let Some(reach) = &self.reach {
            if reach.len() != self.cables.len() {
                return Err(ModelError::Length {
                    path: "robot.reach".into(),
                    expected: self.cables.len(),
                    found: reach.len(),
                });
            }
            for (i, b) in reach.iter().enumerate() {
                b.validate(&format!("robot.reach[{i}]"))?;
            }
        }
        Ok(())
    }
}

/// # The robot at a pose
///
/// Every quantity of the robot at one pose, in one place. Each method delegates to the
/// module that owns the concept (as nalgebra's `Matrix::qr` calls `QR::new`): the cable
/// geometry to [`crate::kinematics`], the wrench matrix to [`crate::wrench`], the external
/// wrench to [`crate::external`], the stiffness to [`crate::stiffness`].
impl Robot {
    /// The cable geometry at `pose`.
    ///
    /// # Errors
    /// [`ModelError::NonFinitePose`] for a NaN or infinite pose,
    /// [`ModelError::ZeroLengthCable`] when an attachment point coincides with its anchor.
    pub fn kinematics(&self, pose: &Pose) -> Result<Kinematics, ModelError> {
        Kinematics::at_pose(self, pose)
    }

    /// The cable geometry with the platform at `position` and orientation `rotation` (a
    /// rotation matrix; used to perturb an orientation by `exp([δθ]×)` without going
    /// through Euler angles).
    ///
    /// # Errors
    /// As [`Robot::kinematics`].
    pub fn kinematics_with_rotation(
        &self,
        position: &Vector3<f64>,
        rotation: &Matrix3<f64>,
    ) -> Result<Kinematics, ModelError> {
        Kinematics::with_rotation(self, position, rotation)
    }

    /// The wrench matrix `J` at `pose`.
    ///
    /// # Errors
    /// As [`Robot::kinematics`].
    pub fn wrench_matrix(&self, pose: &Pose) -> Result<WrenchMatrix, ModelError> {
        wrench::wrench_matrix_at(self, pose)
    }

    /// Writes the wrench matrix `J` at `pose` into `j` without allocating: `j` must have
    /// this robot's rows (6 for spatial6, else 3) and one column per cable, e.g. from an
    /// earlier [`Robot::wrench_matrix`]. Same values as [`Robot::wrench_matrix`].
    ///
    /// # Errors
    /// As [`Robot::kinematics`]; [`ModelError::Length`] when `j` has the wrong shape.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, Scene};
    /// let scene = Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
    /// let (a, b) = (Pose::from_array([1.0, 0.75, 1.0, 0.0, 0.0, 0.0]), Pose::from_array([0.5, 0.5, 0.8, 0.0, 0.0, 0.0]));
    /// let mut j = scene.robot.wrench_matrix(&a).unwrap();
    /// scene.robot.fill_wrench_matrix(&b, &mut j).unwrap();
    /// assert_eq!(j, scene.robot.wrench_matrix(&b).unwrap());
    /// ```
    pub fn fill_wrench_matrix(&self, pose: &Pose, j: &mut WrenchMatrix) -> Result<(), ModelError> {
        wrench::fill_wrench_matrix(self, pose, j)
    }

    /// Calls `f(i, J_i)` with each cable's column of the wrench matrix at `pose` (`n`
    /// entries, on the stack): the allocation-free form of [`Robot::wrench_matrix`].
    ///
    /// # Errors
    /// As [`Robot::kinematics`].
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, Scene};
    /// let scene = Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
    /// let pose = Pose::from_array([1.0, 0.75, 1.0, 0.0, 0.0, 0.0]);
    /// let j = scene.robot.wrench_matrix(&pose).unwrap().to_dmatrix();
    /// scene.robot.for_each_wrench_column(&pose, |i, col| {
    ///     assert_eq!(col, j.column(i).as_slice());
    /// }).unwrap();
    /// ```
    pub fn for_each_wrench_column(
        &self,
        pose: &Pose,
        f: impl FnMut(usize, &[f64]),
    ) -> Result<(), ModelError> {
        wrench::for_each_wrench_column(self, pose, f)
    }

    /// [`Robot::for_each_wrench_column`] and [`Robot::spatial_external_wrench`] in one
    /// call that evaluates the orientation `R(pose)` once: calls `f(i, J_i)` for each
    /// cable and returns the spatial `w = (m·g + f, (R·c) × m·g + μ)` (N, N·m), the same
    /// values as the two calls.
    ///
    /// # Errors
    /// As [`Robot::kinematics`].
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Scene;
    /// let scene = Scene::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
    /// let (robot, pose) = (&scene.robot, scene.default_pose().unwrap());
    /// let j = robot.wrench_matrix(&pose).unwrap().to_dmatrix();
    /// let w = robot
    ///     .for_each_wrench_column_with_external_wrench(&pose, &scene.load, |i, col| {
    ///         assert_eq!(col, j.column(i).as_slice());
    ///     })
    ///     .unwrap();
    /// assert_eq!(w, robot.spatial_external_wrench(&pose, &scene.load));
    /// ```
    pub fn for_each_wrench_column_with_external_wrench(
        &self,
        pose: &Pose,
        load: &Load,
        f: impl FnMut(usize, &[f64]),
    ) -> Result<[f64; 6], ModelError> {
        wrench::for_each_wrench_column_with_external_wrench(self, pose, load, f)
    }

    /// The spatial external wrench `w = (m·g + f, (R·c) × m·g + μ)` (6 entries, N and N·m)
    /// acting on the platform at rest at `pose`: gravity at the centre of mass `c` plus
    /// `load` ([`crate::external`]).
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Load, Pose, Scene};
    /// let scene = Scene::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
    /// let w = scene.robot.spatial_external_wrench(&Pose::from_array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0]), &Load::default());
    /// assert_eq!(w[2], scene.robot.platform.mass * scene.robot.gravity.z);
    /// ```
    pub fn spatial_external_wrench(&self, pose: &Pose, load: &Load) -> [f64; 6] {
        external::spatial_external_wrench(self, pose, load)
    }

    /// The external wrench `w` (`n` entries) in the rows of this robot's motion pattern
    /// (see [`MotionPattern::spatial_components`]), the platform at rest at `pose`.
    /// Equilibrium is `J·t + w = 0`.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Load, Pose, Scene};
    /// let scene = Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
    /// let w = scene.robot.external_wrench(&Pose::from_array([1.0, 0.75, 1.0, 0.0, 0.0, 0.0]), &Load::default());
    /// // S1: 1 kg, gravity along +z (z measures depth).
    /// assert_eq!(w.as_slice(), &[0.0, 0.0, 9.81]);
    /// ```
    pub fn external_wrench(&self, pose: &Pose, load: &Load) -> DVector<f64> {
        external::external_wrench(self, pose, load)
    }

    /// The spatial external wrench at a motion state (6 entries, N and N·m): the wrench
    /// that acts on the platform besides the cables, so that `J·t + w = 0` holds at the
    /// state. At rest it is [`Robot::spatial_external_wrench`] at the state's pose, bit
    /// for bit; the inertial (d'Alembert) part of a moving state is the dynamics' hook
    /// ([`crate::external`]).
    ///
    /// # Errors
    /// [`ModelError::NonFinitePose`] or [`ModelError::NonFinite`] for a NaN or infinite
    /// state; [`ModelError::NotAtRest`] for a state that moves (its inertial wrench is not
    /// modelled yet).
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Load, MotionState, Pose, Scene};
    /// let scene = Scene::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
    /// let pose = Pose::from_array([0.1, 0.1, 0.8, 0.05, 0.05, 0.05]);
    /// let w = scene.robot.spatial_external_wrench_at(&MotionState::at_rest(pose), &scene.load).unwrap();
    /// assert_eq!(w, scene.robot.spatial_external_wrench(&pose, &scene.load));
    /// ```
    pub fn spatial_external_wrench_at(
        &self,
        state: &MotionState,
        load: &Load,
    ) -> Result<[f64; 6], ModelError> {
        external::spatial_external_wrench_at(self, state, load)
    }

    /// [`Robot::spatial_external_wrench_at`] in the rows of this robot's motion pattern
    /// (`n` entries): at rest, [`Robot::external_wrench`] at the state's pose, bit for bit.
    ///
    /// # Errors
    /// As [`Robot::spatial_external_wrench_at`].
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Load, MotionState, Pose, Scene};
    /// let scene = Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
    /// let pose = Pose::from_array([1.0, 0.75, 1.0, 0.0, 0.0, 0.0]);
    /// let w = scene.robot.external_wrench_at(&MotionState::at_rest(pose), &Load::default()).unwrap();
    /// assert_eq!(w.as_slice(), &[0.0, 0.0, 9.81]);
    /// ```
    pub fn external_wrench_at(
        &self,
        state: &MotionState,
        load: &Load,
    ) -> Result<DVector<f64>, ModelError> {
        external::external_wrench_at(self, state, load)
    }

    /// The stiffness at `pose` under tensions `t` (N, one per cable), with
    /// `k_i = EA_i / l_i` ([`CableLength::Current`]).
    ///
    /// # Errors
    /// As [`Robot::kinematics`]; [`ModelError::Length`] or [`ModelError::NonFinite`] for
    /// bad tensions.
    pub fn stiffness(&self, pose: &Pose, t: &DVector<f64>) -> Result<Stiffness, ModelError> {
        self.stiffness_with(pose, t, CableLength::Current)
    }

    /// The stiffness at `pose` under tensions `t`, with the spring constants of `length`.
    ///
    /// # Errors
    /// As [`Robot::stiffness`].
    pub fn stiffness_with(
        &self,
        pose: &Pose,
        t: &DVector<f64>,
        length: CableLength,
    ) -> Result<Stiffness, ModelError> {
        Stiffness::new(self, pose, t, length)
    }
}
