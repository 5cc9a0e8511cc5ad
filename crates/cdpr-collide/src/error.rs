//! The crate's one error type: every failure names the field or the input at fault.

use cdpr_model::{ModelError, Pose};

/// Why a shape or a query could not be built.
///
/// Paths name the obstacle and field as in scene files (`obstacles[2].cylinder.radius`).
///
/// # Example
/// ```
/// use cdpr_collide::{CollideError, ObstacleShape};
/// use nalgebra::Vector3;
/// let err = ObstacleShape::sphere(Vector3::zeros(), 0.0).unwrap_err();
/// assert!(matches!(err, CollideError::NonPositive { ref path, value } if path == "sphere.radius" && value == 0.0));
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum CollideError {
    /// A coordinate or size is NaN or infinite.
    #[error("{path}: must be finite, got {value}")]
    NonFinite {
        /// The field at fault (`obstacles[0].cylinder.a[2]`).
        path: String,
        /// The value found.
        value: f64,
    },
    /// A radius or side length is zero or negative.
    #[error("{path}: must be > 0, got {value}")]
    NonPositive {
        /// The field at fault (`obstacles[0].cylinder.radius`).
        path: String,
        /// The value found.
        value: f64,
    },
    /// A cylinder's or capsule's axis end points coincide.
    #[error("{path}: the axis end points coincide")]
    CoincidentAxis {
        /// The field at fault (`obstacles[0].cylinder.b`).
        path: String,
    },
    /// A convex hull was given fewer than four points.
    #[error("{path}: a convex hull needs at least 4 points, got {found}")]
    TooFewPoints {
        /// The field at fault (`obstacles[4].convex.points`).
        path: String,
        /// The number of points given.
        found: usize,
    },
    /// A convex hull's points are (nearly) coplanar, collinear or coincident: the hull has
    /// no volume.
    #[error("{path}: the points are coplanar (largest height above the best plane {height} m)")]
    DegenerateHull {
        /// The field at fault (`obstacles[4].convex.points`).
        path: String,
        /// The largest distance of a point from the plane through three extreme points, m.
        height: f64,
    },
    /// A pose has a NaN or infinite coordinate.
    #[error("the pose {pose} is not finite")]
    NonFinitePose {
        /// The pose.
        pose: Pose,
    },
    /// A coordinate or size is beyond [`MAX_COORDINATE`] in magnitude: GJK's dot products
    /// would overflow.
    #[error("{path}: |{value:e}| exceeds {limit:e} m")]
    TooLarge {
        /// The field or input at fault.
        path: String,
        /// The value found.
        value: f64,
        /// [`MAX_COORDINATE`].
        limit: f64,
    },
    /// A value handed in is not finite (e.g. a cable anchor or a point of a query).
    #[error("{what}: not finite")]
    NonFiniteInput {
        /// What it is (`anchor of cable 2`).
        what: String,
    },
    /// A cable index beyond the robot's cables.
    #[error("cable index {index} is out of range: the robot has {count} cables")]
    CableIndex {
        /// The index asked for (from 0).
        index: usize,
        /// The number of cables.
        count: usize,
    },
    /// The number of anchors differs from the number of cables.
    #[error("expected {expected} anchors (one per cable), got {found}")]
    AnchorCount {
        /// The number of cables.
        expected: usize,
        /// The number given.
        found: usize,
    },
    /// A cable's free span (or its exit point's motion) has a shape this layer does not
    /// build a body for: every span of today's cable model is a straight segment from a
    /// fixed exit point, so none is refused; a new cable model is taught here
    /// (docs/ARCHITECTURE.md, "A new cable model").
    #[error(
        "cable {cable}: its free span is not a straight segment from a fixed exit point, which the collision layer does not model"
    )]
    UnsupportedSpan {
        /// The cable's index (from 0).
        cable: usize,
    },
    /// The model layer rejected the input (e.g. a zero-length cable).
    #[error(transparent)]
    Model(#[from] ModelError),
}

impl CollideError {
    /// The path of the field at fault, when the error names one.
    ///
    /// # Example
    /// ```
    /// use cdpr_collide::ObstacleShape;
    /// use nalgebra::Vector3;
    /// let err = ObstacleShape::cylinder(Vector3::zeros(), Vector3::x(), -1.0).unwrap_err();
    /// assert_eq!(err.path(), Some("cylinder.radius"));
    /// ```
    pub fn path(&self) -> Option<&str> {
        match self {
            Self::NonFinite { path, .. }
            | Self::NonPositive { path, .. }
            | Self::CoincidentAxis { path }
            | Self::TooFewPoints { path, .. }
            | Self::DegenerateHull { path, .. }
            | Self::TooLarge { path, .. } => Some(path),
            _ => None,
        }
    }
}

/// Largest coordinate or size accepted, m: far beyond any robot, far below where squared
/// distances overflow (parry's GJK asserts finite intermediate values).
pub const MAX_COORDINATE: f64 = 1e9;

pub(crate) fn check_finite(path: &str, value: f64) -> Result<(), CollideError> {
    if !value.is_finite() {
        Err(CollideError::NonFinite {
            path: path.to_owned(),
            value,
        })
    } else if value.abs() > MAX_COORDINATE {
        Err(CollideError::TooLarge {
            path: path.to_owned(),
            value,
            limit: MAX_COORDINATE,
        })
    } else {
        Ok(())
    }
}

pub(crate) fn check_finite_vec(path: &str, v: &nalgebra::Vector3<f64>) -> Result<(), CollideError> {
    for k in 0..3 {
        check_finite(&format!("{path}[{k}]"), v[k])?;
    }
    Ok(())
}

pub(crate) fn check_positive(path: &str, value: f64) -> Result<(), CollideError> {
    check_finite(path, value)?;
    if value > 0.0 {
        Ok(())
    } else {
        Err(CollideError::NonPositive {
            path: path.to_owned(),
            value,
        })
    }
}

pub(crate) fn check_pose(pose: &Pose) -> Result<(), CollideError> {
    if !pose.is_finite() {
        return Err(CollideError::NonFinitePose { pose: *pose });
    }
    if usable(&pose.position) {
        Ok(())
    } else {
        check_finite_vec("pose position", &pose.position)
    }
}

/// Whether every coordinate is finite and within [`MAX_COORDINATE`].
pub(crate) fn usable(v: &nalgebra::Vector3<f64>) -> bool {
    v.iter().all(|x| x.is_finite() && x.abs() <= MAX_COORDINATE)
}

pub(crate) fn check_point(what: &str, v: &nalgebra::Vector3<f64>) -> Result<(), CollideError> {
    if usable(v) {
        Ok(())
    } else if v.iter().all(|x| x.is_finite()) {
        check_finite_vec(what, v)
    } else {
        Err(CollideError::NonFiniteInput { what: what.into() })
    }
}
