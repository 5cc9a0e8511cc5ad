//! What the robot is asked to do and where to look at it: a point-to-point [`Task`] and
//! [`NamedPose`]s for analysis.

use crate::limits;
use crate::pose::Pose;
use nalgebra::Vector3;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A point-to-point task: start and goal positions (m) at one orientation (degrees).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Task {
    /// Start position, metres.
    #[serde(deserialize_with = "crate::arrays::position")]
    #[schemars(with = "[f64; 3]", transform = limits::COORDINATE.schema_range())]
    pub start: Vector3<f64>,
    /// Goal position, metres.
    #[serde(deserialize_with = "crate::arrays::position")]
    #[schemars(with = "[f64; 3]", transform = limits::COORDINATE.schema_range())]
    pub goal: Vector3<f64>,
    /// Platform orientation `(α, β, γ)` held along the task, degrees. Default zero.
    #[serde(
        default = "Vector3::<f64>::zeros",
        deserialize_with = "crate::arrays::angles_deg"
    )]
    #[schemars(with = "[f64; 3]", transform = limits::ANGLE_DEG.schema_range())]
    pub euler_deg: Vector3<f64>,
}

impl Task {
    /// The start pose.
    pub fn start_pose(&self) -> Pose {
        Pose::new(self.start, self.euler_deg.map(f64::to_radians))
    }

    /// The goal pose.
    pub fn goal_pose(&self) -> Pose {
        Pose::new(self.goal, self.euler_deg.map(f64::to_radians))
    }
}

/// A named pose for analysis (e.g. \[P2\]'s pose for the tension polygon).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct NamedPose {
    /// What the pose is.
    pub name: String,
    /// Position, metres.
    #[serde(deserialize_with = "crate::arrays::position")]
    #[schemars(with = "[f64; 3]", transform = limits::COORDINATE.schema_range())]
    pub position: Vector3<f64>,
    /// Orientation `(α, β, γ)`, degrees. Default zero.
    #[serde(
        default = "Vector3::<f64>::zeros",
        deserialize_with = "crate::arrays::angles_deg"
    )]
    #[schemars(with = "[f64; 3]", transform = limits::ANGLE_DEG.schema_range())]
    pub euler_deg: Vector3<f64>,
}

impl NamedPose {
    /// The pose in SI units.
    pub fn pose(&self) -> Pose {
        Pose::new(self.position, self.euler_deg.map(f64::to_radians))
    }
}
