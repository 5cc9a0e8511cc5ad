//! The reconfiguration's settings (docs/conventions.md, "Reconfiguration"): the scene file's `reconfig` section, read as
//! it is by serde. Every field has a default; distances in metres.

use cdpr_model::limits::{self, Limit, check_count_range, check_range};
use cdpr_model::{ModelError, StiffnessMeasure};
use cdpr_tension::Policy;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The reconfiguration's settings: the scene's `reconfig` section.
///
/// # Example
/// ```
/// use cdpr_reconfig::ReconfigSettings;
/// use cdpr_tension::Policy;
/// let s: ReconfigSettings = serde_json::from_str(r#"{"d_min": 0.03, "tension_policy": "min_sum"}"#).unwrap();
/// assert_eq!((s.d_min, s.tension_policy), (0.03, Policy::MinSum));
/// // Without its own value, the cable–cable clearance is D_min.
/// assert_eq!(s.cable_pair_clearance(), 0.03);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct ReconfigSettings {
    /// Least cable–obstacle distance `D_min`, m (\[P1\] gives none; default 0.02 m).
    #[schemars(transform = limits::DISTANCE.schema_range())]
    pub d_min: f64,
    /// PSO swarm size.
    #[schemars(range(min = 1, max = MAX_PARTICLES))]
    pub particles: usize,
    /// PSO iterations.
    #[schemars(range(min = 1, max = MAX_ITERATIONS))]
    pub iterations: usize,
    /// RNG seed.
    pub seed: u64,
    /// How tensions are chosen when the objective is evaluated (default `min_norm`).
    pub tension_policy: Policy,
    /// Which norm of `K` the objective `Σt / ‖K‖` divides by.
    pub stiffness_measure: StiffnessMeasure,
    /// Longest segment of the discretised path, m.
    #[schemars(transform = SEGMENT_LENGTH.schema_range())]
    pub segment_length: f64,
    /// Least cable–cable distance, m; `None` (the default) means `d_min`
    /// ([`ReconfigSettings::cable_pair_clearance`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schemars(transform = limits::DISTANCE.schema_range())]
    pub cable_clearance: Option<f64>,
    /// Beyond \[P1\]: plan only through platform positions where every cable can be kept
    /// `d_min` (plus `cable_slack`) from the obstacles by some anchor in its reach box.
    /// Default `false` (\[P1\] plans the platform alone).
    pub cable_aware_planning: bool,
    /// Extra clearance the cable-aware planner asks of each cable beyond `d_min`, m
    /// (default 0.005), leaving room for the swept triangles and the tension constraints.
    #[schemars(transform = limits::DISTANCE.schema_range())]
    pub cable_slack: f64,
}

impl Default for ReconfigSettings {
    fn default() -> Self {
        Self {
            d_min: 0.02,
            particles: 40,
            iterations: 100,
            seed: 1,
            tension_policy: Policy::MinNorm,
            stiffness_measure: StiffnessMeasure::Frobenius,
            segment_length: 0.05,
            cable_clearance: None,
            cable_aware_planning: false,
            cable_slack: 0.005,
        }
    }
}

impl ReconfigSettings {
    /// The least cable–cable distance, m: `cable_clearance` when the file gives one, else
    /// `d_min`.
    pub fn cable_pair_clearance(&self) -> f64 {
        self.cable_clearance.unwrap_or(self.d_min)
    }

    /// Checks `d_min ≥ 0`, at least one particle and iteration, a positive segment length,
    /// and non-negative cable clearance and slack.
    ///
    /// # Errors
    /// The first field at fault, by its JSON path (`reconfig.d_min`).
    ///
    /// # Example
    /// ```
    /// use cdpr_reconfig::ReconfigSettings;
    /// assert!(ReconfigSettings::default().validate().is_ok());
    /// let bad = ReconfigSettings { particles: 0, ..Default::default() };
    /// assert_eq!(bad.validate().unwrap_err().to_string(), "reconfig.particles: must be in [1, 10000], got 0");
    /// ```
    pub fn validate(&self) -> Result<(), ModelError> {
        check_range("reconfig.d_min", self.d_min, limits::DISTANCE)?;
        check_count_range(
            "reconfig.particles",
            self.particles as u64,
            1,
            MAX_PARTICLES,
        )?;
        check_count_range(
            "reconfig.iterations",
            self.iterations as u64,
            1,
            MAX_ITERATIONS,
        )?;
        if let Some(c) = self.cable_clearance {
            check_range("reconfig.cable_clearance", c, limits::DISTANCE)?;
        }
        check_range("reconfig.cable_slack", self.cable_slack, limits::DISTANCE)?;
        check_range(
            "reconfig.segment_length",
            self.segment_length,
            SEGMENT_LENGTH,
        )
    }
}

/// The most particles `reconfig.particles` may ask for.
pub const MAX_PARTICLES: u64 = 10_000;
/// The most iterations `reconfig.iterations` may ask for.
pub const MAX_ITERATIONS: u64 = 10_000;
/// The range of `reconfig.segment_length`, m (a path is discretised into segments of
/// this length; shorter ones multiply the work without bound).
pub const SEGMENT_LENGTH: Limit = Limit {
    min: 1e-3,
    max: 1e4,
    unit: "m",
};
