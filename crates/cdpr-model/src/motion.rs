//! Motion patterns: which components of the platform's twist and wrench a robot controls.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::fmt;

/// How the platform may move, and so the number of rows `n` of the wrench matrix.
///
/// | pattern | `n` | column `i` of `J` |
/// |---|---|---|
/// | [`Spatial6`](Self::Spatial6) | 6 | `[u_i ; r_i × u_i]` |
/// | [`Translational3`](Self::Translational3) | 3 | `u_i` (orientation held fixed, moments ignored) |
/// | [`Planar3`](Self::Planar3) | 3 | `[u_x ; u_y ; (r_i × u_i)_z]` (motion in the XY plane, rotation about Z) |
///
/// In scene files the names are `"spatial6"`, `"translational3"` and `"planar3"`.
///
/// # Example
/// ```
/// use cdpr_model::MotionPattern;
/// assert_eq!(MotionPattern::Planar3.dof(), 3);
/// assert_eq!(MotionPattern::Planar3.spatial_components(), &[0, 1, 5]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum MotionPattern {
    /// Full 6-DOF motion: three translations and three rotations.
    Spatial6,
    /// Three translations at a fixed orientation.
    Translational3,
    /// Translation in the XY plane and rotation about Z.
    Planar3,
}

impl MotionPattern {
    /// Degrees of freedom `n`, the number of rows of the wrench matrix.
    pub fn dof(self) -> usize {
        match self {
            Self::Spatial6 => 6,
            Self::Translational3 | Self::Planar3 => 3,
        }
    }

    /// Which components of the spatial wrench `(f_x, f_y, f_z, μ_x, μ_y, μ_z)` (and of the
    /// spatial twist) this pattern keeps, in order.
    pub fn spatial_components(self) -> &'static [usize] {
        match self {
            Self::Spatial6 => &[0, 1, 2, 3, 4, 5],
            Self::Translational3 => &[0, 1, 2],
            Self::Planar3 => &[0, 1, 5],
        }
    }

    /// The name used in scene files.
    pub fn name(self) -> &'static str {
        match self {
            Self::Spatial6 => "spatial6",
            Self::Translational3 => "translational3",
            Self::Planar3 => "planar3",
        }
    }
}

impl fmt::Display for MotionPattern {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}
