//! Which planner runs, and what each one reads: [`PlannerAlgorithm`] (the scene's
//! `planner.algorithm`, `cdpr plan --planner`), each algorithm's own settings as a typed
//! struct with the list of `planner` keys it reads ([`RrtStarApfSettings`],
//! [`RrtStarSettings`], [`RrtConnectSettings`], tagged by the algorithm in
//! [`AlgorithmSettings`]), and the keys of a section the configured planner does not read
//! ([`PlannerSettings::unread_keys`], which `cdpr plan`, `cdpr run` and Python report as
//! `unused_settings`).
//!
//! The scene file's `planner` section stays one flat object ([`PlannerSettings`], read as
//! it is, so that every existing scene reads and fingerprints as before and
//! `--planner` can switch the algorithm of a file that configures another): a key such as
//! `range` is read by several algorithms, and a key the chosen one does not read is kept
//! and reported, not dropped. [`PlannerSettings::algorithm_settings`] is the one place
//! where the section becomes the chosen algorithm's own settings, with the lengths that
//! default to shares of the workspace's diagonal filled in.

use crate::apf::ApfMode;
use crate::settings::{PlannerSettings, ShortcutMethod};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The path planner to run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum PlannerAlgorithm {
    /// RRT\* guided by an artificial potential field inside a safe-distance band (\[P1\]):
    /// goal-ball sampling and the potential-field step.
    #[default]
    RrtStarApf,
    /// Plain RRT\* with uniform sampling and goal bias, steering to within `range`: the
    /// baseline.
    RrtStar,
    /// RRT-Connect (Kuffner and LaValle 2000): two trees, from the start and from the
    /// goal, each extended by at most `range` toward a uniform sample and the other
    /// connected to it greedily, in turn; stops at the first solution.
    RrtConnect,
}

impl PlannerAlgorithm {
    /// Every algorithm, in the order the CLI and Python list them.
    pub const ALL: [PlannerAlgorithm; 3] = [Self::RrtStarApf, Self::RrtStar, Self::RrtConnect];

    /// The name in scene files and reports.
    ///
    /// # Example
    /// ```
    /// use cdpr_plan::PlannerAlgorithm;
    /// assert_eq!(PlannerAlgorithm::RrtStarApf.name(), "rrt_star_apf");
    /// assert_eq!(PlannerAlgorithm::RrtStar.name(), "rrt_star");
    /// assert_eq!(PlannerAlgorithm::RrtConnect.name(), "rrt_connect");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Self::RrtStarApf => "rrt_star_apf",
            Self::RrtStar => "rrt_star",
            Self::RrtConnect => "rrt_connect",
        }
    }

    /// The name on the command line (`cdpr plan --planner`) and in Python: [`Self::name`]
    /// with hyphens.
    ///
    /// # Example
    /// ```
    /// use cdpr_plan::PlannerAlgorithm;
    /// let names: Vec<_> = PlannerAlgorithm::ALL.iter().map(|a| a.cli_name()).collect();
    /// assert_eq!(names, ["rrt-star-apf", "rrt-star", "rrt-connect"]);
    /// ```
    pub fn cli_name(self) -> &'static str {
        match self {
            Self::RrtStarApf => "rrt-star-apf",
            Self::RrtStar => "rrt-star",
            Self::RrtConnect => "rrt-connect",
        }
    }

    /// How people write it (`"RRT*-APF"`, `"RRT*"`, `"RRT-Connect"`).
    pub fn label(self) -> &'static str {
        match self {
            Self::RrtStarApf => "RRT*-APF",
            Self::RrtStar => "RRT*",
            Self::RrtConnect => "RRT-Connect",
        }
    }

    /// One line for a command's help.
    pub fn description(self) -> &'static str {
        match self {
            Self::RrtStarApf => "RRT*-APF (P1)",
            Self::RrtStar => "Plain RRT*, the baseline",
            Self::RrtConnect => "RRT-Connect (Kuffner and LaValle 2000), bidirectional",
        }
    }

    /// The `planner` keys this algorithm reads besides [`COMMON_KEYS`] (RRT\*-APF's plain
    /// RRT\* iterations read [`RrtStarSettings::KEYS`] too, when `uniform_share > 0`).
    ///
    /// # Example
    /// ```
    /// use cdpr_plan::PlannerAlgorithm;
    /// assert_eq!(PlannerAlgorithm::RrtConnect.keys(), ["range"]);
    /// assert!(PlannerAlgorithm::RrtStar.keys().contains(&"rewire_factor"));
    /// assert!(!PlannerAlgorithm::RrtStar.keys().contains(&"eta"));
    /// ```
    pub fn keys(self) -> &'static [&'static str] {
        match self {
            Self::RrtStarApf => RrtStarApfSettings::KEYS,
            Self::RrtStar => RrtStarSettings::KEYS,
            Self::RrtConnect => RrtConnectSettings::KEYS,
        }
    }

    /// The algorithm of the class choice's candidates ([`crate::class_choice`]) for a
    /// planner of this algorithm: plain RRT\* for both RRT\* variants (RRT\*-APF's
    /// goal-ball search finds few classes), RRT-Connect for RRT-Connect.
    ///
    /// # Example
    /// ```
    /// use cdpr_plan::PlannerAlgorithm::*;
    /// assert_eq!(RrtStarApf.candidate(), RrtStar);
    /// assert_eq!(RrtConnect.candidate(), RrtConnect);
    /// ```
    pub fn candidate(self) -> PlannerAlgorithm {
        match self {
            Self::RrtStarApf | Self::RrtStar => Self::RrtStar,
            Self::RrtConnect => Self::RrtConnect,
        }
    }
}

/// Every key of the `planner` section, in the order reports list them.
pub const SECTION_KEYS: [&str; 19] = [
    "algorithm",
    "seed",
    "step",
    "goal_radius",
    "sample_radius",
    "band",
    "eta",
    "k",
    "apf_mode",
    "uniform_share",
    "neighbour_radius",
    "max_iterations",
    "goal_bias",
    "range",
    "anytime",
    "shortcut",
    "rewire_factor",
    "time_limit",
    "taut_candidates",
];

/// The keys every algorithm's run reads: the algorithm and its seed, the band (the
/// checker's `x_lower`), the budget and the shortening (`taut_candidates` with the taut
/// shortcut only).
pub const COMMON_KEYS: [&str; 7] = [
    "algorithm",
    "seed",
    "band",
    "max_iterations",
    "time_limit",
    "shortcut",
    "taut_candidates",
];

/// RRT\*'s own settings (plain RRT\*, and RRT\*-APF's plain iterations), the lengths
/// resolved.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RrtStarSettings {
    /// Goal threshold `r_g`, m.
    pub goal_radius: f64,
    /// The probability of sampling the goal itself.
    pub goal_bias: f64,
    /// The longest edge and largest neighbourhood radius, m.
    pub range: f64,
    /// The rewiring factor `f` of the neighbourhood radius.
    pub rewire_factor: f64,
    /// Keep improving until the budget instead of stopping at the first solution.
    pub anytime: bool,
}

impl RrtStarSettings {
    /// The `planner` keys plain RRT\* reads besides [`COMMON_KEYS`].
    pub const KEYS: &'static [&'static str] = &[
        "goal_radius",
        "goal_bias",
        "range",
        "rewire_factor",
        "anytime",
    ];
}

/// RRT\*-APF's own settings, the lengths resolved.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RrtStarApfSettings {
    /// The step `v_step`, m.
    pub step: f64,
    /// Goal threshold `r_g`, m.
    pub goal_radius: f64,
    /// Radius `r_s` of the sampling ball around the goal, m.
    pub sample_radius: f64,
    /// Attraction gain η.
    pub eta: f64,
    /// Repulsion gain k.
    pub k: f64,
    /// How the field's forces are scaled.
    pub apf_mode: ApfMode,
    /// The neighbourhood radius of a field step, m.
    pub neighbour_radius: f64,
    /// The share of plain RRT\* iterations ([`PlannerSettings::effective_uniform_share`]).
    pub uniform_share: f64,
    /// Keep improving until the budget instead of stopping at the first solution.
    pub anytime: bool,
    /// What its plain RRT\* iterations read (when `uniform_share > 0`).
    pub uniform: RrtStarSettings,
}

impl RrtStarApfSettings {
    /// The `planner` keys RRT\*-APF reads besides [`COMMON_KEYS`] (and, when
    /// `uniform_share > 0`, [`RrtStarSettings::KEYS`]).
    pub const KEYS: &'static [&'static str] = &[
        "step",
        "goal_radius",
        "sample_radius",
        "eta",
        "k",
        "apf_mode",
        "uniform_share",
        "neighbour_radius",
        "anytime",
    ];
}

/// RRT-Connect's own settings, the length resolved.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RrtConnectSettings {
    /// The longest extension of either tree toward a sample, m (OMPL's `range`).
    pub range: f64,
}

impl RrtConnectSettings {
    /// The `planner` keys RRT-Connect reads besides [`COMMON_KEYS`].
    pub const KEYS: &'static [&'static str] = &["range"];
}

/// The chosen algorithm's own settings, tagged by its name (serialised as
/// `{"algorithm": "rrt_connect", "range": …}`).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "algorithm", rename_all = "snake_case")]
#[non_exhaustive]
pub enum AlgorithmSettings {
    /// RRT\*-APF's.
    RrtStarApf(RrtStarApfSettings),
    /// Plain RRT\*'s.
    RrtStar(RrtStarSettings),
    /// RRT-Connect's.
    RrtConnect(RrtConnectSettings),
}

impl AlgorithmSettings {
    /// The algorithm these settings are for.
    pub fn algorithm(&self) -> PlannerAlgorithm {
        match self {
            Self::RrtStarApf(_) => PlannerAlgorithm::RrtStarApf,
            Self::RrtStar(_) => PlannerAlgorithm::RrtStar,
            Self::RrtConnect(_) => PlannerAlgorithm::RrtConnect,
        }
    }

    /// The `planner` keys the run reads besides [`COMMON_KEYS`]: the algorithm's
    /// [`PlannerAlgorithm::keys`], and RRT\*'s for RRT\*-APF with plain iterations.
    pub fn keys(&self) -> Vec<&'static str> {
        let mut keys = self.algorithm().keys().to_vec();
        if let Self::RrtStarApf(s) = self
            && s.uniform_share > 0.0
        {
            let plain: Vec<&'static str> = RrtStarSettings::KEYS
                .iter()
                .copied()
                .filter(|k| !keys.contains(k))
                .collect();
            keys.extend(plain);
        }
        keys
    }
}

impl PlannerSettings {
    /// The configured algorithm's own settings, with the lengths that default to shares
    /// of the workspace's diagonal `diagonal` (m) filled in ([`Self::resolved_for`]).
    ///
    /// # Example
    /// ```
    /// use cdpr_plan::{AlgorithmSettings, PlannerAlgorithm, PlannerSettings};
    /// let s = PlannerSettings::default().with_algorithm(PlannerAlgorithm::RrtConnect);
    /// let AlgorithmSettings::RrtConnect(own) = s.algorithm_settings(2.0) else { panic!() };
    /// assert_eq!(own.range, 0.4); // 0.2 × the diagonal
    /// let json = serde_json::to_value(s.with_range(0.1).algorithm_settings(2.0)).unwrap();
    /// assert_eq!(json, serde_json::json!({"algorithm": "rrt_connect", "range": 0.1}));
    /// ```
    pub fn algorithm_settings(&self, diagonal: f64) -> AlgorithmSettings {
        let s = self.clone().resolved_for(diagonal);
        let rrt_star = RrtStarSettings {
            goal_radius: s.goal_radius,
            goal_bias: s.goal_bias,
            range: s.range.unwrap_or_default(),
            rewire_factor: s.rewire_factor,
            anytime: s.anytime,
        };
        match s.algorithm {
            PlannerAlgorithm::RrtStarApf => AlgorithmSettings::RrtStarApf(RrtStarApfSettings {
                step: s.step.unwrap_or_default(),
                goal_radius: s.goal_radius,
                sample_radius: s.sample_radius,
                eta: s.eta,
                k: s.k,
                apf_mode: s.apf_mode,
                neighbour_radius: s.neighbour_radius.unwrap_or_default(),
                uniform_share: s.effective_uniform_share(),
                anytime: s.anytime,
                uniform: rrt_star,
            }),
            PlannerAlgorithm::RrtStar => AlgorithmSettings::RrtStar(rrt_star),
            PlannerAlgorithm::RrtConnect => AlgorithmSettings::RrtConnect(RrtConnectSettings {
                range: rrt_star.range,
            }),
        }
    }

    /// The keys of the `planner` section the configured planner does not read, each with
    /// why, in [`SECTION_KEYS`] order: those of the other algorithms (RRT\*'s for
    /// RRT\*-APF with `uniform_share` 0), then `taut_candidates` without the taut
    /// shortcut. A caller reports those its file gives (`unused_settings`).
    ///
    /// # Example
    /// ```
    /// use cdpr_plan::{PlannerAlgorithm, PlannerSettings};
    /// let s = PlannerSettings::default().with_algorithm(PlannerAlgorithm::RrtConnect);
    /// let unread = s.unread_keys();
    /// assert_eq!(unread[0], ("step", "RRT*-APF only; the planner is rrt_connect".to_owned()));
    /// assert!(unread.iter().any(|(k, _)| *k == "goal_bias"));
    /// assert!(!unread.iter().any(|(k, _)| *k == "range" || *k == "seed"));
    /// assert_eq!(unread.last().unwrap().0, "taut_candidates"); // the greedy shortcut
    /// ```
    pub fn unread_keys(&self) -> Vec<(&'static str, String)> {
        let read = self.algorithm_settings(1.0).keys();
        let mut unread: Vec<(&'static str, String)> = SECTION_KEYS
            .into_iter()
            .filter(|k| !COMMON_KEYS.contains(k) && !read.contains(k))
            .map(|k| {
                let why = if self.algorithm == PlannerAlgorithm::RrtStarApf {
                    "read by plain RRT* iterations only, and uniform_share is 0".to_owned()
                } else {
                    let readers: Vec<&str> = PlannerAlgorithm::ALL
                        .iter()
                        .filter(|a| a.keys().contains(&k))
                        .map(|a| a.label())
                        .collect();
                    format!(
                        "{} only; the planner is {}",
                        readers.join(" and "),
                        self.algorithm.name()
                    )
                };
                (k, why)
            })
            .collect();
        if self.shortcut != ShortcutMethod::Taut {
            unread.push((
                "taut_candidates",
                "read only with shortcut taut (the class of the taut path)".to_owned(),
            ));
        }
        unread
    }
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn every_key_is_read_by_some_algorithm_and_listed_once() {
        for k in SECTION_KEYS {
            assert!(
                COMMON_KEYS.contains(&k)
                    || PlannerAlgorithm::ALL.iter().any(|a| a.keys().contains(&k)),
                "{k} is read by nothing"
            );
            assert_eq!(SECTION_KEYS.iter().filter(|&&x| x == k).count(), 1);
        }
        // The section's serialised fields are the listed keys.
        let mut s = PlannerSettings {
            step: Some(0.1),
            neighbour_radius: Some(0.1),
            range: Some(0.1),
            uniform_share: Some(0.1),
            taut_candidates: 3,
            ..PlannerSettings::default()
        };
        s.seed = 2;
        let json = serde_json::to_value(&s).unwrap();
        let mut keys: Vec<&str> = json
            .as_object()
            .unwrap()
            .keys()
            .map(String::as_str)
            .collect();
        let mut listed = SECTION_KEYS.to_vec();
        keys.sort_unstable();
        listed.sort_unstable();
        assert_eq!(keys, listed);
    }

    #[test]
    fn the_unread_keys_of_the_rrt_star_variants_are_the_other_variants() {
        let rrt = PlannerSettings {
            shortcut: ShortcutMethod::Taut,
            ..PlannerSettings::default()
        }
        .with_algorithm(PlannerAlgorithm::RrtStar);
        let keys: Vec<&str> = rrt.unread_keys().into_iter().map(|(k, _)| k).collect();
        assert_eq!(
            keys,
            [
                "step",
                "sample_radius",
                "eta",
                "k",
                "apf_mode",
                "uniform_share",
                "neighbour_radius"
            ]
        );
        let apf = PlannerSettings::default().with_uniform_share(0.0);
        let keys: Vec<&str> = apf.unread_keys().into_iter().map(|(k, _)| k).collect();
        assert_eq!(
            keys,
            ["goal_bias", "range", "rewire_factor", "taut_candidates"]
        );
        let apf = PlannerSettings::default().with_uniform_share(0.2);
        assert_eq!(apf.unread_keys().len(), 1);
    }
}
