//! The obstacles' shapes as a scene file gives them (docs/scene-format.md): plain parameters, checked
//! here for finite coordinates and positive sizes; `cdpr-collide` builds the shapes.

use crate::error::ModelError;
use crate::limits::{self, check_range, check_range_vec};
use nalgebra::Vector3;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// An obstacle shape (docs/scene-format.md). In JSON each is an object with one key naming the shape.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Obstacle {
    /// A solid cylinder from the end points of its axis and its radius.
    Cylinder(CylinderSpec),
    /// An oriented box.
    #[serde(rename = "box")]
    Cuboid(CuboidSpec),
    /// A sphere.
    Sphere(SphereSpec),
    /// A capsule: the points within `radius` of the segment `a`–`b`.
    Capsule(CapsuleSpec),
    /// The convex hull of a set of points.
    Convex(ConvexSpec),
}

/// `{ "a": [..], "b": [..], "radius": r }`: a solid cylinder, metres.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CylinderSpec {
    /// One end of the axis.
    #[serde(deserialize_with = "crate::arrays::position")]
    #[schemars(with = "[f64; 3]", transform = limits::COORDINATE.schema_range())]
    pub a: Vector3<f64>,
    /// The other end of the axis.
    #[serde(deserialize_with = "crate::arrays::position")]
    #[schemars(with = "[f64; 3]", transform = limits::COORDINATE.schema_range())]
    pub b: Vector3<f64>,
    /// Radius (> 0).
    #[schemars(transform = limits::SIZE.schema_range())]
    pub radius: f64,
}

/// `{ "center": [..], "half_extents": [..], "euler_deg": [..] }`: an oriented box, metres;
/// orientation `Rz(γ)·Ry(β)·Rx(α)` in degrees.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CuboidSpec {
    /// Centre.
    #[serde(deserialize_with = "crate::arrays::position")]
    #[schemars(with = "[f64; 3]", transform = limits::COORDINATE.schema_range())]
    pub center: Vector3<f64>,
    /// Half side lengths along the box's own axes (each > 0).
    #[serde(deserialize_with = "crate::arrays::position")]
    #[schemars(with = "[f64; 3]", transform = limits::SIZE.schema_range())]
    pub half_extents: Vector3<f64>,
    /// Orientation `(α, β, γ)`, degrees. Default zero.
    #[serde(
        default = "Vector3::<f64>::zeros",
        deserialize_with = "crate::arrays::angles_deg"
    )]
    #[schemars(with = "[f64; 3]", transform = limits::ANGLE_DEG.schema_range())]
    pub euler_deg: Vector3<f64>,
}

/// `{ "center": [..], "radius": r }`, metres.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SphereSpec {
    /// Centre.
    #[serde(deserialize_with = "crate::arrays::position")]
    #[schemars(with = "[f64; 3]", transform = limits::COORDINATE.schema_range())]
    pub center: Vector3<f64>,
    /// Radius (> 0).
    #[schemars(transform = limits::SIZE.schema_range())]
    pub radius: f64,
}

/// `{ "a": [..], "b": [..], "radius": r }`, metres.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CapsuleSpec {
    /// One end of the core segment.
    #[serde(deserialize_with = "crate::arrays::position")]
    #[schemars(with = "[f64; 3]", transform = limits::COORDINATE.schema_range())]
    pub a: Vector3<f64>,
    /// The other end.
    #[serde(deserialize_with = "crate::arrays::position")]
    #[schemars(with = "[f64; 3]", transform = limits::COORDINATE.schema_range())]
    pub b: Vector3<f64>,
    /// Radius (> 0).
    #[schemars(transform = limits::SIZE.schema_range())]
    pub radius: f64,
}

/// `{ "points": [[..], ..] }`: the convex hull of at least four non-coplanar points, metres.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ConvexSpec {
    /// The points.
    #[serde(deserialize_with = "crate::arrays::positions")]
    #[schemars(with = "Vec<[f64; 3]>", transform = limits::COORDINATE.schema_range(), length(min = 4))]
    pub points: Vec<Vector3<f64>>,
}

impl Obstacle {
    /// The shape's name as in scene files.
    pub fn kind(&self) -> &'static str {
        match self {
            Self::Cylinder(_) => "cylinder",
            Self::Cuboid(_) => "box",
            Self::Sphere(_) => "sphere",
            Self::Capsule(_) => "capsule",
            Self::Convex(_) => "convex",
        }
    }

    /// Checks finite coordinates, positive radii and sides, distinct axis end points and
    /// at least four hull points; `path` names the obstacle (`obstacles[2]`). Whether the
    /// hull points are coplanar is checked where the hull is built (`cdpr-collide`).
    pub fn validate(&self, path: &str) -> Result<(), ModelError> {
        let path = format!("{path}.{}", self.kind());
        let axis = |a: &Vector3<f64>, b: &Vector3<f64>, radius: f64| {
            check_range_vec(&format!("{path}.a"), a, limits::COORDINATE)?;
            check_range_vec(&format!("{path}.b"), b, limits::COORDINATE)?;
            check_range(&format!("{path}.radius"), radius, limits::SIZE)?;
            if (a - b).norm() == 0.0 {
                return Err(ModelError::Invalid {
                    path: format!("{path}.b"),
                    reason: "the axis end points coincide".into(),
                });
            }
            Ok(())
        };
        match self {
            Self::Cylinder(c) => axis(&c.a, &c.b, c.radius),
            Self::Capsule(c) => axis(&c.a, &c.b, c.radius),
            Self::Sphere(s) => {
                check_range_vec(&format!("{path}.center"), &s.center, limits::COORDINATE)?;
                check_range(&format!("{path}.radius"), s.radius, limits::SIZE)
            }
            Self::Cuboid(b) => {
                check_range_vec(&format!("{path}.center"), &b.center, limits::COORDINATE)?;
                check_range_vec(
                    &format!("{path}.euler_deg"),
                    &b.euler_deg,
                    limits::ANGLE_DEG,
                )?;
                for k in 0..3 {
                    check_range(
                        &format!("{path}.half_extents[{k}]"),
                        b.half_extents[k],
                        limits::SIZE,
                    )?;
                }
                Ok(())
            }
            Self::Convex(c) => {
                for (i, p) in c.points.iter().enumerate() {
                    check_range_vec(&format!("{path}.points[{i}]"), p, limits::COORDINATE)?;
                }
                if c.points.len() < 4 {
                    return Err(ModelError::Length {
                        path: format!("{path}.points"),
                        expected: 4,
                        found: c.points.len(),
                    });
                }
                Ok(())
            }
        }
    }
}
