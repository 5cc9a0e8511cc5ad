//! `--time-limit SECONDS` of `plan` and `run` (default: the scene's `planner.time_limit`,
//! 10 s): the planner stops itself at the limit, and a watchdog ends the whole command
//! shortly after it (exit 1, status `time_limit`) whatever part is running, so that no
//! input makes a command run on. `workspace` takes the same flag (default:
//! `workspace_analysis.time_limit`, 10 s); its scan checks the budget itself.

use std::sync::OnceLock;
use std::time::Duration;

/// Whether `--json` was given, for the watchdog's message.
pub static JSON: OnceLock<bool> = OnceLock::new();

/// Slack after the limit before the watchdog fires, for the work that follows the search
/// (shortcutting, the last check) to finish and report.
const GRACE: Duration = Duration::from_millis(500);

/// The `--time-limit` argument.
#[derive(Debug, clap::Args)]
pub struct TimeLimitArg {
    /// Wall-time budget in seconds, 0.001 to 86400 (default: the scene's
    /// `planner.time_limit`, for `workspace` its `workspace_analysis.time_limit`, 10 s);
    /// the command stops there with exit 1.
    #[arg(long, value_name = "SECONDS", value_parser = parse_time_limit, allow_hyphen_values = true)]
    pub time_limit: Option<f64>,
}

fn parse_time_limit(text: &str) -> Result<f64, String> {
    let v: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("`{text}` is not a number of seconds"))?;
    let limit = cdpr_model::budget::TIME_LIMIT;
    if (limit.min..=limit.max).contains(&v) {
        Ok(v)
    } else {
        Err(format!(
            "must be in [{}, {}] s, got {text}",
            limit.min, limit.max
        ))
    }
}

impl TimeLimitArg {
    /// The limit given, else the scene's.
    pub fn resolve(&self, scene_limit: f64) -> f64 {
        self.time_limit.unwrap_or(scene_limit)
    }
}

/// Starts the watchdog: after `seconds` (plus a short grace) it reports that `what`
/// ran out of time and ends the process with exit 1.
pub fn start_watchdog(seconds: f64, what: &'static str) {
    let limit = cdpr_model::budget::Budget::from_secs(seconds).limit();
    std::thread::spawn(move || {
        std::thread::sleep(limit + GRACE);
        let reason = format!(
            "{what}: time limit of {} s reached (--time-limit, planner.time_limit)",
            limit.as_secs_f64()
        );
        crate::output::write_stderr(&format!("no solution: {reason}\n"));
        if JSON.get().copied().unwrap_or(false) {
            let body = serde_json::json!({ "status": "time_limit", "reason": reason });
            let _ = crate::output::write_stdout(&format!("{body}\n"));
        }
        std::process::exit(1);
    });
}
