//! The planner's settings (docs/conventions.md, "Path planning"): the scene file's `planner` section, read as it is by
//! serde and handed as it is to the planners ([`RrtStar`](crate::RrtStar),
//! [`RrtConnect`](crate::RrtConnect), chosen by [`AnyPlanner`](crate::AnyPlanner)) and
//! [`plan_scene`](crate::plan_scene); each algorithm's own settings and the keys it reads
//! are [`crate::algorithm`]'s. Every field has a default (docs/scene-format.md's example
//! values); distances in metres. The lengths that must grow with the robot — `step`,
//! `neighbour_radius`, `range` — default to shares of the workspace's diagonal `L`
//! ([`PlannerSettings::resolved_for`]), so that a 15 m frame plans as a 2 m one does.

pub use crate::algorithm::PlannerAlgorithm;
use crate::apf::{ApfMode, ApfParams};
use cdpr_model::ModelError;
use cdpr_model::check::check_share;
use cdpr_model::limits::{self, Limit, check_count_range, check_range};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// How the planner's raw path is shortened before it is used (docs/conventions.md, "Path planning", `cdpr plan`'s
/// `path`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ShortcutMethod {
    /// \[P1\]'s greedy shortcut: from each waypoint to the farthest later one in view.
    /// The default.
    #[default]
    Greedy,
    /// Beyond \[P1\]: the path pulled taut around the obstacles, to the shortest path in
    /// its homotopy class at the band's lower edge ([`crate::taut`]).
    Taut,
}

impl ShortcutMethod {
    /// The name in scene files and reports.
    ///
    /// # Example
    /// ```
    /// assert_eq!(cdpr_plan::ShortcutMethod::Taut.name(), "taut");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Self::Greedy => "greedy",
            Self::Taut => "taut",
        }
    }
}

/// The planners' settings: the scene's `planner` section.
///
/// # Example
/// ```
/// use cdpr_plan::{PlannerAlgorithm, PlannerSettings};
/// let s: PlannerSettings = serde_json::from_str(r#"{"step": 0.05, "band": [0.01, 0.03]}"#).unwrap();
/// assert_eq!((s.step, s.x_lower(), s.algorithm), (Some(0.05), 0.01, PlannerAlgorithm::RrtStarApf));
/// assert_eq!(s.seed, PlannerSettings::default().seed); // the rest are the defaults
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct PlannerSettings {
    /// Which planner.
    pub algorithm: PlannerAlgorithm,
    /// RNG seed.
    pub seed: u64,
    /// RRT\*-APF step length `v_step`, m. Default none: `0.0075·L`, `L` the workspace's
    /// diagonal ([`STEP_SHARE`]; 0.015 m for a 2 m diagonal).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schemars(transform = limits::SIZE.schema_range())]
    pub step: Option<f64>,
    /// Goal threshold `r_g`, m.
    #[schemars(transform = limits::SIZE.schema_range())]
    pub goal_radius: f64,
    /// RRT\*-APF: radius `r_s` of the sampling ball around the goal, m.
    #[schemars(transform = limits::SIZE.schema_range())]
    pub sample_radius: f64,
    /// Safe band `[x_lower, x_upper]` of platform–obstacle distance, m. Its lower edge is
    /// the least platform–obstacle distance `x_lower` every layer keeps
    /// ([`PlannerSettings::x_lower`]).
    #[serde(deserialize_with = "read_band")]
    #[schemars(transform = limits::DISTANCE.schema_range())]
    pub band: [f64; 2],
    /// APF attraction gain η.
    #[schemars(transform = APF_GAIN.schema_range())]
    pub eta: f64,
    /// APF repulsion gain k.
    #[schemars(transform = APF_GAIN.schema_range())]
    pub k: f64,
    /// How the APF forces are scaled ([`crate::apf`]): `dimensionless` (the default,
    /// `F_att = −η·(ρ/v_step)·∇ρ`, `F_rep = k·(w/ρ − w/x_mid)·(w/ρ)²·∇ρ` with the band's
    /// width `w = x_upper − x_lower`) or `paper` (\[P1\]'s eqs. 11–15 as printed,
    /// `F_att = −η·ρ·∇ρ`, `F_rep = k·(1/ρ − 1/x_mid)·∇ρ/ρ²`, in SI units).
    pub apf_mode: ApfMode,
    /// RRT\*-APF neighbourhood radius, m. Default none: `0.025·L`, `L` the workspace's
    /// diagonal ([`NEIGHBOUR_SHARE`]; 0.05 m for a 2 m diagonal).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schemars(transform = limits::SIZE.schema_range())]
    pub neighbour_radius: Option<f64>,
    /// Iteration budget.
    #[schemars(range(min = 1, max = MAX_ITERATIONS))]
    pub max_iterations: u64,
    /// RRT\*-APF only: the share of iterations (0…1) that are plain RRT\* iterations (the
    /// goal with probability `goal_bias`, else a uniform sample in the workspace; an
    /// extension of at most `range` toward it) instead of sampling in the goal ball and
    /// following the potential field. Default (none): [`DEFAULT_UNIFORM_SHARE`] in the
    /// `dimensionless` mode, 0 in the `paper` mode — the algorithm as printed in \[P1\],
    /// which the crate's tests show is not complete on blocked scenes
    /// ([`PlannerSettings::effective_uniform_share`]).
    #[schemars(range(min = 0.0, max = 1.0))]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub uniform_share: Option<f64>,
    /// RRT\* (and RRT\*-APF's uniform iterations): the probability (0…1) of sampling the
    /// goal itself. Default 0.05 (OMPL's).
    #[schemars(range(min = 0.0, max = 1.0))]
    pub goal_bias: f64,
    /// RRT\*: the longest edge, m; also the largest neighbourhood radius. RRT-Connect: the
    /// longest extension of a tree. Default none: 0.2 × the workspace's diagonal (OMPL's
    /// `range`).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schemars(transform = limits::SIZE.schema_range())]
    pub range: Option<f64>,
    /// Keep improving the path until `max_iterations` instead of stopping at the first
    /// solution (\[P1\] stops). Default false.
    pub anytime: bool,
    /// How the raw path is shortened: `greedy` (\[P1\], the default) or `taut`.
    pub shortcut: ShortcutMethod,
    /// RRT\*: the rewiring factor `f` of the neighbourhood radius
    /// `min(range, γ·(ln n / n)^(1/3))`, `γ = f·(2·(1 + 1/3)·μ/ζ₃)^(1/3)` (μ the
    /// workspace's volume, `ζ₃ = 4π/3`); `f > 1` keeps RRT\* asymptotically optimal.
    /// Default 1.1 (OMPL's).
    #[schemars(transform = REWIRE_FACTOR.schema_range())]
    pub rewire_factor: f64,
    /// Wall-time budget of planning (and of a whole `cdpr run`), s, in
    /// `[0.001, 86400]`; planning stops there with no path. Default 10.
    #[schemars(transform = cdpr_model::budget::TIME_LIMIT.schema_range())]
    pub time_limit: f64,
    /// With `shortcut = "taut"`: how many extra first solutions of the candidate algorithm
    /// ([`PlannerAlgorithm::candidate`]: plain RRT\*, or RRT-Connect for RRT-Connect), seeded
    /// from `seed` ([`crate::class_choice::candidate_seed`]), compete with the planner's own
    /// path for the homotopy class the taut path takes ([`crate::class_choice`]); 0: the
    /// planner's path alone. Default 6 ([`DEFAULT_TAUT_CANDIDATES`]).
    /// (Left out of the serialised settings at its default, so the scene fingerprints of
    /// files written before the setting existed stay as they were.)
    #[schemars(range(min = 0, max = MAX_TAUT_CANDIDATES))]
    #[serde(skip_serializing_if = "is_default_candidates")]
    pub taut_candidates: u64,
}

impl Default for PlannerSettings {
    fn default() -> Self {
        Self {
            algorithm: PlannerAlgorithm::RrtStarApf,
            seed: 1,
            step: None,
            goal_radius: 0.02,
            sample_radius: 1.0,
            band: [0.01, 0.02],
            eta: 1.0,
            k: 1.0,
            neighbour_radius: None,
            max_iterations: 20_000,
            uniform_share: None,
            goal_bias: 0.05,
            range: None,
            anytime: false,
            shortcut: ShortcutMethod::Greedy,
            rewire_factor: 1.1,
            time_limit: cdpr_model::budget::DEFAULT_TIME_LIMIT,
            apf_mode: ApfMode::Dimensionless,
            taut_candidates: DEFAULT_TAUT_CANDIDATES,
        }
    }
}

fn is_default_candidates(k: &u64) -> bool {
    *k == DEFAULT_TAUT_CANDIDATES
}

/// The band `[x_lower, x_upper]`, with a message in the user's terms for a wrong count.
fn read_band<'de, D: serde::Deserializer<'de>>(d: D) -> Result<[f64; 2], D::Error> {
    cdpr_model::arrays::read_array(d, "[x_lower, x_upper] in m")
}

impl PlannerSettings {
    /// The least platform–obstacle distance a valid state keeps, m: the band's lower edge
    /// `band[0]` (\[P1\]'s `x_lower`).
    ///
    /// # Example
    /// ```
    /// assert_eq!(cdpr_plan::PlannerSettings::default().x_lower(), 0.01);
    /// ```
    pub fn x_lower(&self) -> f64 {
        self.band[0]
    }

    /// The share of RRT\*-APF's iterations that are plain RRT\* iterations: `uniform_share`
    /// as set, else [`DEFAULT_UNIFORM_SHARE`] in the `dimensionless` mode and 0 (\[P1\] as
    /// printed) in the `paper` mode.
    ///
    /// # Example
    /// ```
    /// use cdpr_plan::{ApfMode, PlannerSettings};
    /// let s = PlannerSettings::default();
    /// assert_eq!(s.effective_uniform_share(), cdpr_plan::settings::DEFAULT_UNIFORM_SHARE);
    /// let paper = PlannerSettings { apf_mode: ApfMode::Paper, ..s };
    /// assert_eq!(paper.effective_uniform_share(), 0.0);
    /// assert_eq!(paper.with_uniform_share(0.3).effective_uniform_share(), 0.3);
    /// ```
    pub fn effective_uniform_share(&self) -> f64 {
        self.uniform_share.unwrap_or(match self.apf_mode {
            ApfMode::Dimensionless => DEFAULT_UNIFORM_SHARE,
            ApfMode::Paper => 0.0,
        })
    }

    /// The potential field's band, gains and mode, with the step `step` (m): the resolved
    /// `step` ([`PlannerSettings::resolved_for`]), which these settings may leave out.
    ///
    /// # Example
    /// ```
    /// let apf = cdpr_plan::PlannerSettings::default().apf(0.015);
    /// assert_eq!((apf.x_lower, apf.x_upper, apf.eta, apf.k, apf.step), (0.01, 0.02, 1.0, 1.0, 0.015));
    /// assert_eq!(apf.mode, cdpr_plan::ApfMode::Dimensionless);
    /// ```
    pub fn apf(&self, step: f64) -> ApfParams {
        ApfParams {
            x_lower: self.band[0],
            x_upper: self.band[1],
            eta: self.eta,
            k: self.k,
            step,
            mode: self.apf_mode,
        }
    }

    /// With planner `algorithm`.
    ///
    /// # Example
    /// ```
    /// use cdpr_plan::{PlannerAlgorithm, PlannerSettings};
    /// let s = PlannerSettings::default().with_algorithm(PlannerAlgorithm::RrtStar).with_seed(7).with_range(0.3);
    /// assert_eq!((s.algorithm, s.seed, s.range), (PlannerAlgorithm::RrtStar, 7, Some(0.3)));
    /// assert_eq!(s.goal_bias, 0.05);
    /// ```
    pub fn with_algorithm(mut self, algorithm: PlannerAlgorithm) -> Self {
        self.algorithm = algorithm;
        self
    }

    /// With RNG seed `seed`.
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// With RRT\*-APF step `v_step` = `step`, m.
    pub fn with_step(mut self, step: f64) -> Self {
        self.step = Some(step);
        self
    }

    /// These settings with every length that defaults to a share of the workspace's
    /// diagonal `L` (m) filled in where they leave it out: `step = 0.0075·L`
    /// ([`STEP_SHARE`]), `neighbour_radius = 0.025·L` ([`NEIGHBOUR_SHARE`]),
    /// `range = 0.2·L` ([`RANGE_SHARE`], OMPL's). Values the settings give are kept.
    /// [`RrtStar::new`](crate::RrtStar::new) plans with these, and its
    /// [`settings`](crate::RrtStar::settings) (and so a [`PlanReport`](crate::PlanReport))
    /// are the resolved ones.
    ///
    /// # Example
    /// ```
    /// use cdpr_plan::PlannerSettings;
    /// let s = PlannerSettings::default().resolved_for(2.0);
    /// assert_eq!((s.step, s.neighbour_radius, s.range), (Some(0.015), Some(0.05), Some(0.4)));
    /// // Ten times the frame, ten times the lengths; a given value stays.
    /// let s = PlannerSettings::default().with_step(0.02).resolved_for(20.0);
    /// assert_eq!((s.step, s.neighbour_radius, s.range), (Some(0.02), Some(0.5), Some(4.0)));
    /// ```
    pub fn resolved_for(mut self, diagonal: f64) -> Self {
        self.step.get_or_insert(STEP_SHARE * diagonal);
        self.neighbour_radius
            .get_or_insert(NEIGHBOUR_SHARE * diagonal);
        self.range.get_or_insert(RANGE_SHARE * diagonal);
        self
    }

    /// With `uniform_share` (0…1) of plain RRT\* iterations in RRT\*-APF.
    pub fn with_uniform_share(mut self, share: f64) -> Self {
        self.uniform_share = Some(share);
        self
    }

    /// With RRT\*'s longest edge `range`, m.
    pub fn with_range(mut self, range: f64) -> Self {
        self.range = Some(range);
        self
    }

    /// Checks that lengths and gains are positive, the band is `0 ≤ x_lower < x_upper`,
    /// the shares `uniform_share`, `goal_bias` lie in `[0, 1]`, the budget is at least
    /// one iteration, the rewiring factor is positive and `taut_candidates` is at most
    /// [`MAX_TAUT_CANDIDATES`].
    ///
    /// # Errors
    /// The first field at fault, by its JSON path (`planner.step`).
    ///
    /// # Example
    /// ```
    /// use cdpr_plan::PlannerSettings;
    /// assert!(PlannerSettings::default().validate().is_ok());
    /// let bad = PlannerSettings { band: [0.02, 0.01], ..Default::default() };
    /// assert!(bad.validate().unwrap_err().to_string().starts_with("planner.band: need 0 <= x_lower < x_upper"));
    /// ```
    pub fn validate(&self) -> Result<(), ModelError> {
        for (path, value) in [
            ("planner.step", self.step),
            ("planner.goal_radius", Some(self.goal_radius)),
            ("planner.sample_radius", Some(self.sample_radius)),
            ("planner.neighbour_radius", self.neighbour_radius),
            ("planner.range", self.range),
        ] {
            if let Some(value) = value {
                check_range(path, value, limits::SIZE)?;
            }
        }
        check_range("planner.eta", self.eta, APF_GAIN)?;
        check_range("planner.k", self.k, APF_GAIN)?;
        check_range("planner.band[0]", self.band[0], limits::DISTANCE)?;
        check_range("planner.band[1]", self.band[1], limits::DISTANCE)?;
        if self.band[0] >= self.band[1] {
            return Err(ModelError::Invalid {
                path: "planner.band".into(),
                reason: format!(
                    "need 0 <= x_lower < x_upper, got [{}, {}]",
                    self.band[0], self.band[1]
                ),
            });
        }
        if let Some(share) = self.uniform_share {
            check_share("planner.uniform_share", share)?;
        }
        check_share("planner.goal_bias", self.goal_bias)?;
        check_count_range(
            "planner.max_iterations",
            self.max_iterations,
            1,
            MAX_ITERATIONS,
        )?;
        check_range("planner.rewire_factor", self.rewire_factor, REWIRE_FACTOR)?;
        check_count_range(
            "planner.taut_candidates",
            self.taut_candidates,
            0,
            MAX_TAUT_CANDIDATES,
        )?;
        check_range(
            "planner.time_limit",
            self.time_limit,
            cdpr_model::budget::TIME_LIMIT,
        )
    }
}

/// The share of plain RRT\* iterations in RRT\*-APF's `dimensionless` mode when
/// `uniform_share` is not set: 0.1, the share the S3 and S4 fixtures are solved with
/// (`cargo xtask bench` prints the success rates of both modes; the crate's
/// `tests/it/success.rs` holds the default to nearly every seed).
pub const DEFAULT_UNIFORM_SHARE: f64 = 0.1;
/// `step`'s default share of the workspace's diagonal: `v_step = 0.0075·L`.
pub const STEP_SHARE: f64 = 0.0075;
/// `neighbour_radius`'s default share of the workspace's diagonal: `0.025·L`.
pub const NEIGHBOUR_SHARE: f64 = 0.025;
/// `range`'s default share of the workspace's diagonal: `0.2·L` (OMPL's).
pub const RANGE_SHARE: f64 = 0.2;

/// The range of the APF gains `eta` and `k`.
pub const APF_GAIN: Limit = Limit {
    min: 0.0,
    max: 1e6,
    unit: "",
};
/// The range of `rewire_factor`.
pub const REWIRE_FACTOR: Limit = Limit {
    min: 1e-3,
    max: 1e3,
    unit: "",
};
/// `taut_candidates`' default: 6 extra first solutions, about 0.5 ms each on S4 (a plain
/// RRT\* search and its string pulling; `cargo xtask bench`'s class table).
pub const DEFAULT_TAUT_CANDIDATES: u64 = 6;
/// The most candidates `taut_candidates` may ask for.
pub const MAX_TAUT_CANDIDATES: u64 = 1000;
/// The most iterations `max_iterations` may ask for.
pub const MAX_ITERATIONS: u64 = 10_000_000;
