//! The whole `cdpr plan FIXTURE --shortcut taut` run on S3 and S4 over seeds 1..=21, as
//! issue 18 measures it: per seed the taut length (all digits), the whole run's time
//! ([`plan_scene`]: construction, search, taut pass, re-check) and the taut pass alone on
//! the same raw path, then the medians and the taut pass's clearance and motion queries
//! (counted, so comparable on a loaded machine). Each length is compared with
//! `whole_run_before.txt` (the lengths when the work on issue 18 began; `--before FILE`
//! for another): the run fails if an S4 path is longer than it was by more than the
//! taut length's stated tolerance ([`cdpr_plan::taut::LENGTH_TOLERANCE`], 10⁻⁴ of it)
//! or an S3 path by over 0.1 %.
//! `cargo run --release -p cdpr-plan --example whole_run [--before FILE] [--repeat N] [--quiet] [--only SCENE]`;
//! `--repeat` runs it all N times (for a profiler), `--quiet` prints the medians only,
//! `--only s3_blocked` (or `s4_clutter`) runs one scene.

use cdpr_model::Scene;
use cdpr_model::scene::{parse_section, read_file};
use cdpr_plan::taut::LENGTH_TOLERANCE;
use cdpr_plan::{
    Planner, PlannerSettings, ShortcutMethod, StateValidityChecker, TautSettings, plan_scene,
    planner_for, termination_for,
};
use std::collections::HashMap;
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}

/// `scene seed length` rows, `#` comments skipped.
fn read_lengths(file: &std::path::Path) -> HashMap<(String, u64), f64> {
    std::fs::read_to_string(file)
        .unwrap_or_else(|e| panic!("{}: {e}", file.display()))
        .lines()
        .filter(|l| !l.starts_with('#'))
        .filter_map(|l| {
            let v: Vec<&str> = l.split_whitespace().collect();
            let key = (v.first()?.to_string(), v.get(1)?.parse().ok()?);
            Some((key, v.get(2)?.parse().ok()?))
        })
        .collect()
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let flag = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1))
    };
    let quiet = args.iter().any(|a| a == "--quiet");
    let repeat: usize = flag("--repeat").map_or(1, |s| s.parse().expect("a number"));
    let here = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let before = read_lengths(&flag("--before").map_or_else(
        || here.join("examples/whole_run_before.txt"),
        std::path::PathBuf::from,
    ));
    let mut failed = 0;
    for _ in 0..repeat {
        // S4: no longer than before, to the taut length's tolerance; S3: within 0.1 %
        // (of the closed form, which the lengths before were within 0.04 % of).
        for (name, tolerance) in [("s3_blocked", 1e-3), ("s4_clutter", LENGTH_TOLERANCE)] {
            if flag("--only").is_some_and(|only| only != name) {
                continue;
            }
            let text = read_file(&here.join(format!("../../fixtures/{name}.json")))
                .expect("fixture readable");
            let scene = Scene::from_json_str(&text).expect("fixture parses");
            let settings: PlannerSettings = parse_section(&text, "planner")
                .expect("planner section parses")
                .unwrap_or_default();
            let (mut whole, mut pass, mut queries) = (Vec::new(), Vec::new(), Vec::new());
            let mut worst = f64::NEG_INFINITY;
            for seed in 1..=21 {
                let cfg = PlannerSettings {
                    seed,
                    shortcut: ShortcutMethod::Taut,
                    ..settings.clone()
                };
                let report = plan_scene(&scene, &cfg).expect("plannable");
                let mut planner = planner_for(&scene, &cfg).expect("plannable");
                planner.solve(&termination_for(&cfg));
                let raw = planner.solution().expect("a path");
                assert_eq!(Some(&raw), report.raw_path.as_ref(), "the same search");
                let q0 = planner.checker().counts();
                let t0 = Instant::now();
                let taut = raw.pull_taut(planner.checker(), &TautSettings::default());
                pass.push(t0.elapsed().as_secs_f64() * 1e3);
                let q1 = planner.checker().counts();
                queries.push((
                    (q1.clearance - q0.clearance) as f64,
                    (q1.motion - q0.motion) as f64,
                ));
                whole.push(report.elapsed.as_secs_f64() * 1e3);
                let length = report.path.as_ref().map_or(f64::NAN, |p| p.length());
                // The pass alone pulls the raw path's own class; the run may have chosen
                // a shorter class (`planner.taut_candidates`), never a longer one.
                let own = report
                    .class_choice
                    .as_ref()
                    .map_or(length, |c| c.own_taut_length);
                assert_eq!(taut.length(), own, "the same pass");
                assert!(length <= own, "the class choice never lengthens");
                let verdict = match before.get(&(name.to_string(), seed)) {
                    Some(&was) => {
                        worst = worst.max(length / was - 1.0);
                        if length > was * (1.0 + tolerance) {
                            failed += 1;
                            format!("LONGER than {was:.9}")
                        } else {
                            format!("{:+.2e} m", length - was)
                        }
                    }
                    None => "(no length before)".into(),
                };
                if !quiet {
                    println!(
                        "{name} {seed} {length:?} {:.3} ms {:.3} ms {:?} {verdict}",
                        whole[whole.len() - 1],
                        pass[pass.len() - 1],
                        report.shortcut
                    );
                }
            }
            println!(
                "{name}: median whole run {:.3} ms, taut pass {:.3} ms; taut pass queries (medians): clearance {:.0}, motion {:.0}; worst length change {:+.2e} of before",
                median(whole),
                median(pass),
                median(queries.iter().map(|q| q.0).collect()),
                median(queries.iter().map(|q| q.1).collect()),
                worst,
            );
        }
    }
    assert_eq!(failed, 0, "{failed} taut paths longer than allowed");
}
