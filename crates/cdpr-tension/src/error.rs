//! The one error type of this crate.

use cdpr_model::{ModelError, Pose};

/// What can go wrong when a tension distribution is computed.
///
/// Every variant carries the numbers needed to act on it: the pose at which the wrench
/// matrix loses rank, the sizes that do not match, the cable and bound that a closed-form
/// method violates.
///
/// # Example
/// ```
/// use cdpr_tension::TensionError;
/// let e = TensionError::Dimension { what: "w", expected: 6, found: 3 };
/// assert_eq!(e.to_string(), "w: expected 6 entries, got 3");
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum TensionError {
    /// The wrench matrix `J` (`n × m`) has rank below `n` at this pose: some wrench
    /// directions cannot be produced, `J·Jᵀ` is singular and `J⁺` does not exist.
    #[error(
        "the wrench matrix has rank {rank} < {dof} at pose {pose} (smallest pivot {pivot:e} relative to the largest)"
    )]
    RankDeficient {
        /// Numerical rank found.
        rank: usize,
        /// Rows `n` of `J` (degrees of freedom).
        dof: usize,
        /// The pose at which it happens.
        pose: Pose,
        /// `|R_kk| / |R_00|` of the first pivot that fell below the threshold.
        pivot: f64,
    },
    /// Fewer cables than degrees of freedom.
    #[error("{cables} cables cannot balance {dof} wrench components")]
    TooFewCables {
        /// Number of cables `m`.
        cables: usize,
        /// Degrees of freedom `n`.
        dof: usize,
    },
    /// A vector whose length does not match the robot.
    #[error("{what}: expected {expected} entries, got {found}")]
    Dimension {
        /// Which argument (`"w"`, `"t_min"`, `"lambda"`, …).
        what: &'static str,
        /// Required length.
        expected: usize,
        /// Length given.
        found: usize,
    },
    /// A NaN or infinite input.
    #[error("{what}: entry {index} is not finite ({value})")]
    NonFinite {
        /// Which argument.
        what: &'static str,
        /// Index of the entry.
        index: usize,
        /// The offending value.
        value: f64,
    },
    /// `t_min > t_max` for one cable.
    #[error("cable {}: t_min ({t_min} N) exceeds t_max ({t_max} N)", cable + 1)]
    Bounds {
        /// Zero-based cable index.
        cable: usize,
        /// Lower bound, N.
        t_min: f64,
        /// Upper bound, N.
        t_max: f64,
    },
    /// The method or policy needs a different degree of redundancy `r = m − n`.
    #[error("{what} needs redundancy {needed}, the robot has r = {found}")]
    Redundancy {
        /// The method or policy.
        what: &'static str,
        /// What it needs (`"r = 2"`, `"r ≥ 1"` …).
        needed: &'static str,
        /// The robot's redundancy.
        found: usize,
    },
    /// No tensions within the bounds balance the wrench at this pose.
    #[error("no tension distribution within the bounds balances the wrench at pose {pose}")]
    Infeasible {
        /// The pose.
        pose: Pose,
    },
    /// A closed-form method produced tensions outside the bounds (the set may still be
    /// non-empty: use the QP or the polygon).
    #[error(
        "{method} failed: cable {} needs {value} N, outside [{t_min}, {t_max}] N",
        cable + 1
    )]
    ClosedFormFailed {
        /// `"closed-form"` or `"improved closed-form"`.
        method: &'static str,
        /// Zero-based cable index of the worst violation.
        cable: usize,
        /// The tension it computed, N.
        value: f64,
        /// Lower bound, N.
        t_min: f64,
        /// Upper bound, N.
        t_max: f64,
    },
    /// The linear program by vertex enumeration would visit too many vertices.
    #[error("min-sum by vertex enumeration would try {candidates} vertices (limit {limit})")]
    TooManyVertices {
        /// `C(2m, r)`.
        candidates: u128,
        /// The limit.
        limit: u128,
    },
    /// The dual active-set method reached its iteration limit (a numerical breakdown; the
    /// dual objective rises at every step, so in exact arithmetic it cannot happen).
    #[error("the tension QP made no progress after {iterations} iterations")]
    QpStalled {
        /// Iterations done.
        iterations: usize,
    },
    /// The policy cannot be used with this method.
    #[error("policy {policy} cannot be used with method {method}")]
    Unsupported {
        /// The method.
        method: &'static str,
        /// The policy.
        policy: &'static str,
    },
    /// A method or policy name that is not one of ours.
    #[error("unknown {kind} `{name}` (expected one of: {expected})")]
    UnknownName {
        /// `"method"` or `"policy"`.
        kind: &'static str,
        /// The name given.
        name: String,
        /// The names known, comma-separated.
        expected: String,
    },
    /// The robot could not be evaluated at the pose.
    #[error(transparent)]
    Model(#[from] ModelError),
}
