//! Settings a subcommand does not use: each one the scene file gives is reported — in
//! the JSON as `unused_settings` (`[{"setting": JSON path, "reason": …}]`, empty when all
//! are used) and as a `warning:` line on stderr — instead of being silently ignored.

use cdpr_plan::PlannerSettings;
use serde_json::{Value, json};
use std::path::Path;

/// The settings given but not used, each with why.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct Unused(pub Vec<(String, String)>);

impl Unused {
    /// `[{"setting": path, "reason": why}, …]`.
    pub fn json(&self) -> Value {
        json!(
            self.0
                .iter()
                .map(|(s, r)| json!({"setting": s, "reason": r}))
                .collect::<Vec<_>>()
        )
    }

    /// Writes one `warning: PATH is not used: WHY` line per setting to stderr.
    pub fn warn(&self) {
        for (s, r) in &self.0 {
            crate::output::write_stderr(&format!("warning: {s} is not used: {r}\n"));
        }
    }
}

/// The keys `file` gives in its top-level `section` (none when the section is absent).
fn given(file: &Path, section: &str) -> anyhow::Result<Vec<String>> {
    let text = cdpr_model::scene::read_file(file)?;
    let doc: Value = serde_json::from_str(&text)?;
    Ok(doc
        .get(section)
        .and_then(Value::as_object)
        .map(|o| o.keys().cloned().collect())
        .unwrap_or_default())
}

/// The `planner` keys the configured planner does not read, each with why: cdpr-plan's
/// list ([`PlannerSettings::unread_keys`], from each algorithm's own keys).
fn planner_unused(settings: &PlannerSettings) -> Vec<(&'static str, String)> {
    settings.unread_keys()
}

/// The `reconfig` keys a plan (not a run) reads: with the cables, the clearance they
/// keep and the pieces motions are checked in.
const PLAN_RECONFIG_KEYS: &[&str] = &[
    "d_min",
    "cable_slack",
    "segment_length",
    "cable_aware_planning",
];

/// What `cdpr plan` with `settings` (after the command line) leaves unused in `file`;
/// `cables` when it plans with the cables.
///
/// # Errors
/// When the file cannot be read again.
pub fn for_plan(file: &Path, settings: &PlannerSettings, cables: bool) -> anyhow::Result<Unused> {
    let mut unused = planner_keys(file, settings)?;
    let reconfig = given(file, "reconfig")?;
    if !cables {
        if !reconfig.is_empty() {
            unused.0.push((
                "reconfig".into(),
                "cdpr plan reads it only with --cables or reconfig.cable_aware_planning".into(),
            ));
        }
    } else {
        for key in reconfig
            .iter()
            .filter(|k| !PLAN_RECONFIG_KEYS.contains(&k.as_str()))
        {
            unused.0.push((
                format!("reconfig.{key}"),
                "cdpr plan --cables reads only d_min, cable_slack, segment_length".into(),
            ));
        }
    }
    unused.warn();
    Ok(unused)
}

/// What `cdpr run` with `settings` leaves unused in `file`.
///
/// # Errors
/// When the file cannot be read again.
pub fn for_run(
    file: &Path,
    settings: &PlannerSettings,
    reconfig: &cdpr_reconfig::ReconfigSettings,
) -> anyhow::Result<Unused> {
    let mut unused = planner_keys(file, settings)?;
    if !reconfig.cable_aware_planning && given(file, "reconfig")?.iter().any(|k| k == "cable_slack")
    {
        unused.0.push((
            "reconfig.cable_slack".into(),
            "read only with reconfig.cable_aware_planning".into(),
        ));
    }
    unused.warn();
    Ok(unused)
}

/// The given `planner` keys [`planner_unused`] names.
fn planner_keys(file: &Path, settings: &PlannerSettings) -> anyhow::Result<Unused> {
    let keys = given(file, "planner")?;
    Ok(Unused(
        planner_unused(settings)
            .into_iter()
            .filter(|(k, _)| keys.iter().any(|g| g == k))
            .map(|(k, why)| (format!("planner.{k}"), why))
            .collect(),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use cdpr_plan::{PlannerAlgorithm, ShortcutMethod};

    #[test]
    fn taut_candidates_is_read_with_the_taut_shortcut_only() {
        let names = |s: &PlannerSettings| -> Vec<&str> {
            planner_unused(s).into_iter().map(|(k, _)| k).collect()
        };
        let greedy = PlannerSettings::default();
        assert!(names(&greedy).contains(&"taut_candidates"));
        let taut = PlannerSettings {
            shortcut: ShortcutMethod::Taut,
            ..greedy
        };
        assert!(!names(&taut).contains(&"taut_candidates"));
        let rrt = taut.with_algorithm(PlannerAlgorithm::RrtStar);
        assert!(names(&rrt).contains(&"eta") && !names(&rrt).contains(&"taut_candidates"));
        let connect = rrt.with_algorithm(PlannerAlgorithm::RrtConnect);
        assert!(names(&connect).contains(&"goal_bias") && !names(&connect).contains(&"range"));
    }
}
