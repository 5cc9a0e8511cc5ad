//! The taut pass on S3 and S4 over seeds, the default [`TautSettings`] against
//! [`TautSettings::precise`]: per seed both taut lengths, then the medians of the lengths
//! and of the clearance and motion queries each pass made — the work a change to
//! `cdpr_plan::taut` saves, counted rather than timed (the machine may be loaded):
//! `cargo run --release -p cdpr-plan --example taut_quality [SEEDS]`.

use cdpr_model::Scene;
use cdpr_model::scene::{parse_section, read_file};
use cdpr_plan::{
    Planner, PlannerSettings, StateValidityChecker, TautSettings, planner_for, termination_for,
};

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}

fn env(name: &str) -> Option<f64> {
    std::env::var(name)
        .ok()
        .map(|v| v.parse().expect("a number"))
}

fn main() {
    let seeds: u64 = std::env::args()
        .nth(1)
        .map_or(21, |s| s.parse().expect("a number"));
    let mut fast = TautSettings::default();
    fast.curvature_reuse = env("TAUT_REUSE").unwrap_or(fast.curvature_reuse);
    fast.far = env("TAUT_FAR").unwrap_or(fast.far);
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures");
    for file in ["s3_blocked.json", "s4_clutter.json"] {
        let text = read_file(&root.join(file)).expect("fixture readable");
        let scene = Scene::from_json_str(&text).expect("fixture parses");
        let settings: PlannerSettings = parse_section(&text, "planner")
            .expect("planner section parses")
            .unwrap_or_default();
        let mut rows = Vec::new();
        println!("{file}: seed, precise m, default m, difference");
        for seed in 0..seeds {
            let cfg = PlannerSettings {
                seed,
                ..settings.clone()
            };
            let mut planner = planner_for(&scene, &cfg).expect("plannable");
            planner.solve(&termination_for(&cfg));
            let Some(raw) = planner.solution() else {
                println!("  {seed}: no path");
                continue;
            };
            let checker = planner.checker();
            let queries = || {
                let c = checker.counts();
                (c.clearance + c.motion) as f64
            };
            let q0 = queries();
            let precise = if std::env::var_os("TAUT_SKIP_PRECISE").is_some() {
                f64::NAN
            } else {
                raw.pull_taut(checker, &TautSettings::precise()).length()
            };
            let q1 = queries();
            let default = raw.pull_taut(checker, &fast).length();
            let q2 = queries();
            println!(
                "  {seed:2} {precise:.5} {default:.5} {:+.2e}",
                default - precise
            );
            rows.push((precise, default, q1 - q0, q2 - q1));
        }
        println!(
            "  medians: precise {:.5} m ({:.0} queries), default {:.5} m ({:.0} queries); worst excess {:+.2e} m",
            median(rows.iter().map(|r| r.0).collect()),
            median(rows.iter().map(|r| r.2).collect()),
            median(rows.iter().map(|r| r.1).collect()),
            median(rows.iter().map(|r| r.3).collect()),
            rows.iter()
                .map(|r| r.1 - r.0)
                .fold(f64::NEG_INFINITY, f64::max),
        );
    }
}
