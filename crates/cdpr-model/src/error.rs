//! The one error type of this crate.

use crate::pose::Pose;

/// What can go wrong when a robot is built, validated or evaluated at a pose, or a value
/// of a scene file is checked (the layers above check their settings sections with
/// [`crate::check`], so their errors are of this type too).
///
/// Every variant names the field (as a JSON path such as `robot.cables[3].t_min`) or the
/// pose at fault, so that a message can be acted on without a debugger.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ModelError {
    /// A number that must be finite is NaN or infinite.
    #[error("{path}: must be finite, got {value}")]
    NonFinite {
        /// JSON path of the field.
        path: String,
        /// The offending value.
        value: f64,
    },
    /// A quantity that must be strictly positive is zero or negative.
    #[error("{path}: must be > 0, got {value}")]
    NonPositive {
        /// JSON path of the field.
        path: String,
        /// The offending value.
        value: f64,
    },
    /// A minimum tension below zero: cables can only pull.
    #[error("{path}: a cable can only pull, t_min must be >= 0, got {value} N")]
    NegativeMinTension {
        /// JSON path of the field.
        path: String,
        /// The offending value in newtons.
        value: f64,
    },
    /// `t_min >= t_max` for one cable.
    #[error("{path}: t_min ({t_min} N) must be < t_max ({t_max} N)")]
    TensionBounds {
        /// JSON path of the cable.
        path: String,
        /// Lower bound in newtons.
        t_min: f64,
        /// Upper bound in newtons.
        t_max: f64,
    },
    /// Fewer cables than the motion pattern has degrees of freedom.
    #[error(
        "robot.cables: {cables} cables cannot control {dof} degrees of freedom (need at least {dof})"
    )]
    TooFewCables {
        /// Number of cables given.
        cables: usize,
        /// Degrees of freedom of the motion pattern.
        dof: usize,
    },
    /// A box whose `min` exceeds its `max` on some axis.
    #[error("{path}: min[{axis}] = {min} exceeds max[{axis}] = {max}")]
    EmptyBox {
        /// JSON path of the box.
        path: String,
        /// Axis index 0, 1, 2 (x, y, z).
        axis: usize,
        /// The lower corner's coordinate.
        min: f64,
        /// The upper corner's coordinate.
        max: f64,
    },
    /// A list whose length does not match what it must match.
    #[error("{path}: expected {expected} entries, got {found}")]
    Length {
        /// JSON path (or argument name) of the list.
        path: String,
        /// Required length.
        expected: usize,
        /// Length given.
        found: usize,
    },
    /// A number outside its documented range ([`crate::limits`]).
    #[error(
        "{path}: must be in [{}, {}]{}{unit}, got {}",
        number(*.min),
        number(*.max),
        if .unit.is_empty() { "" } else { " " },
        number(*.value)
    )]
    OutOfRange {
        /// JSON path of the field (or the argument).
        path: String,
        /// The offending value.
        value: f64,
        /// The least valid value.
        min: f64,
        /// The greatest valid value.
        max: f64,
        /// The unit of the range.
        unit: &'static str,
    },
    /// An iterative numerical routine (an SVD, an eigen-decomposition) did not converge
    /// within its iteration cap, or its input was not finite.
    #[error("{what}: did not converge (input not finite or iteration cap reached)")]
    NoConvergence {
        /// What was being computed.
        what: String,
    },
    /// Some other constraint on one field does not hold.
    #[error("{path}: {reason}")]
    Invalid {
        /// JSON path of the field.
        path: String,
        /// What is wrong.
        reason: String,
    },
    /// The anchor and the attachment point of a cable coincide at a pose: its direction,
    /// and so the wrench matrix, is undefined.
    #[error("cable {} (robot.cables[{cable}]) has zero length at pose {pose}", cable + 1)]
    ZeroLengthCable {
        /// Zero-based cable index.
        cable: usize,
        /// The pose at which it happens.
        pose: Pose,
    },
    /// A pose with a NaN or infinite coordinate.
    #[error("pose {pose}: coordinates must be finite")]
    NonFinitePose {
        /// The offending pose.
        pose: Pose,
    },
    /// The stiffness needs a cable's `ea`, and the scene leaves it out.
    #[error(
        "robot.cables[{cable}].ea: the stiffness needs every cable's axial stiffness EA (N); cable {} has none",
        cable + 1
    )]
    MissingEa {
        /// The cable's index (0-based, as in the JSON path).
        cable: usize,
    },
    /// A quantity defined for a platform at rest asked of a moving one: the external wrench
    /// of a state with a non-zero twist or acceleration needs the platform's inertial
    /// wrench, which is not modelled yet ([`crate::external`]).
    #[error(
        "the platform moves (twist {:?}, acceleration {:?}): its inertial wrench is not \
         modelled yet, so the external wrench is defined at rest only",
        twist.to_array(),
        acceleration.to_array()
    )]
    NotAtRest {
        /// The state's twist `(v, ω)`, m/s and rad/s, world frame (boxed: the error stays
        /// small).
        twist: Box<crate::state::Twist>,
        /// The state's acceleration `(a, α)`, m/s² and rad/s², world frame.
        acceleration: Box<crate::state::Acceleration>,
    },
    /// The stiffness matrix cannot be inverted at this pose, so `δS = K⁻¹·δw` is undefined.
    #[error("stiffness matrix is singular at pose {pose}")]
    SingularStiffness {
        /// The pose.
        pose: Pose,
    },
}

/// A number as a message shows it: plain when moderate, in exponent form when very large
/// or very small (`1e308`, not 309 digits).
fn number(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-4..1e6).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}
