//! The external wrench `w`: everything that acts on the platform besides the cables, as a
//! function of the platform's motion state, with equilibrium `J·t + w = 0`.
//!
//! At rest it is the static wrench, gravity at the centre of mass plus the scene's load,
//! written once in [`static_wrench`]: every caller — [`Robot::external_wrench`],
//! [`Robot::spatial_external_wrench`], the fused column-and-wrench kernel
//! [`Robot::for_each_wrench_column_with_external_wrench`] of the tension hot paths, and
//! [`Robot::external_wrench_at`] at a state at rest — gets its numbers from it.
//!
//! # The dynamics' hook
//!
//! A moving platform also feels its inertial (d'Alembert) wrench: with `ẍ` the
//! acceleration and `ẋ` the twist of the [`MotionState`], the cables must supply
//! `J·t = M·ẍ + C·ẋ − w_static`, that is `w = w_static − (M·ẍ + C·ẋ)` in `J·t + w = 0`.
//! [`spatial_external_wrench_at`] is where that term belongs; until the dynamics is
//! modelled it refuses a moving state with [`ModelError::NotAtRest`] rather than return
//! a static wrench for it.

use crate::error::ModelError;
use crate::pose::Pose;
use crate::robot::Robot;
use crate::state::MotionState;
use nalgebra::{DVector, Matrix3, Vector3};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A wrench `(f, μ)` given in a scene file besides gravity: force (N) at the platform's
/// reference point and moment (N·m), both in the world frame.
///
/// # Example
/// ```
/// use cdpr_model::Load;
/// let load: Load = serde_json::from_str(r#"{"force": [0, 0, -10]}"#).unwrap();
/// assert_eq!((load.force.z, load.moment.norm()), (-10.0, 0.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Load {
    /// Force, newtons.
    #[serde(
        default = "Vector3::<f64>::zeros",
        deserialize_with = "crate::arrays::force"
    )]
    #[schemars(with = "[f64; 3]", transform = crate::limits::FORCE.schema_range())]
    pub force: Vector3<f64>,
    /// Moment about the platform's reference point, newton-metres.
    #[serde(
        default = "Vector3::<f64>::zeros",
        deserialize_with = "crate::arrays::moment"
    )]
    #[schemars(with = "[f64; 3]", transform = crate::limits::MOMENT.schema_range())]
    pub moment: Vector3<f64>,
}

/// The static wrench on `robot`'s platform with orientation `R = rotation`:
/// `w = (m·g + f, (R·c) × m·g + μ)` (N, N·m; `c` the centre of mass in the platform
/// frame, `(f, μ)` the load), the one place it is computed.
#[inline(always)] // inside the tension hot paths' kernel, which other crates instantiate
pub(crate) fn static_wrench(robot: &Robot, rotation: &Matrix3<f64>, load: &Load) -> [f64; 6] {
    let weight = robot.gravity * robot.platform.mass;
    let lever = rotation * robot.platform.com;
    let f = weight + load.force;
    let mu = lever.cross(&weight) + load.moment;
    [f.x, f.y, f.z, mu.x, mu.y, mu.z]
}

/// [`static_wrench`] at `pose` ([`Robot::spatial_external_wrench`]).
pub(crate) fn spatial_external_wrench(robot: &Robot, pose: &Pose, load: &Load) -> [f64; 6] {
    static_wrench(robot, &pose.rotation(), load)
}

/// The rows of [`spatial_external_wrench`] that `robot`'s motion pattern keeps
/// ([`Robot::external_wrench`]).
pub(crate) fn external_wrench(robot: &Robot, pose: &Pose, load: &Load) -> DVector<f64> {
    rows(robot, &spatial_external_wrench(robot, pose, load))
}

/// The external wrench at `state` ([`Robot::spatial_external_wrench_at`]): the static
/// wrench at its pose when it is at rest; the dynamics' hook otherwise (module docs).
pub(crate) fn spatial_external_wrench_at(
    robot: &Robot,
    state: &MotionState,
    load: &Load,
) -> Result<[f64; 6], ModelError> {
    state.check_finite("state")?;
    let w = spatial_external_wrench(robot, &state.pose, load);
    if state.is_at_rest() {
        return Ok(w);
    }
    // The hook: `w − (M·ẍ + C·ẋ)` (the inertial wrench about the reference point, world
    // frame) goes here when the dynamics is modelled.
    Err(ModelError::NotAtRest {
        twist: Box::new(state.twist),
        acceleration: Box::new(state.acceleration),
    })
}

/// The rows of [`spatial_external_wrench_at`] that `robot`'s motion pattern keeps
/// ([`Robot::external_wrench_at`]).
pub(crate) fn external_wrench_at(
    robot: &Robot,
    state: &MotionState,
    load: &Load,
) -> Result<DVector<f64>, ModelError> {
    Ok(rows(
        robot,
        &spatial_external_wrench_at(robot, state, load)?,
    ))
}

/// The components of a spatial wrench that `robot`'s motion pattern keeps.
fn rows(robot: &Robot, full: &[f64; 6]) -> DVector<f64> {
    let rows = robot.motion.spatial_components();
    DVector::from_iterator(rows.len(), rows.iter().map(|&k| full[k]))
}
