//! Success rate of the planners over seeds on S1, S3 and S4 (the figures behind the
//! `uniform_share` option): `cargo run --release -p cdpr-plan --example completeness [SEEDS]`.

use cdpr_model::Scene;
use cdpr_model::scene::{parse_section, read_file};
use cdpr_plan::{
    Planner, PlannerAlgorithm, PlannerSettings, PlannerStatus, planner_for, termination_for,
};

fn main() {
    let seeds: u64 = std::env::args()
        .nth(1)
        .map_or(50, |s| s.parse().expect("a number"));
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures");
    for file in ["s1_paper.json", "s3_blocked.json", "s4_clutter.json"] {
        let text = read_file(&root.join(file)).expect("fixture readable");
        let scene = Scene::from_json_str(&text).expect("fixture parses");
        let settings: PlannerSettings = parse_section(&text, "planner")
            .expect("planner section parses")
            .unwrap_or_default();
        for (label, algorithm, share) in [
            (
                "rrt_star_apf printed (uniform_share 0)",
                PlannerAlgorithm::RrtStarApf,
                0.0,
            ),
            (
                "rrt_star_apf uniform_share 0.05",
                PlannerAlgorithm::RrtStarApf,
                0.05,
            ),
            (
                "rrt_star_apf uniform_share 0.1",
                PlannerAlgorithm::RrtStarApf,
                0.1,
            ),
            (
                "rrt_star_apf uniform_share 0.3",
                PlannerAlgorithm::RrtStarApf,
                0.3,
            ),
            ("rrt_star", PlannerAlgorithm::RrtStar, 0.0),
        ] {
            let mut ok = 0;
            let mut iters = Vec::new();
            let mut times = Vec::new();
            for seed in 0..seeds {
                let mut cfg = settings.clone();
                cfg.algorithm = algorithm;
                cfg.uniform_share = share;
                cfg.seed = seed;
                let mut planner = planner_for(&scene, &cfg).expect("plannable");
                let status = planner.solve(&termination_for(&cfg));
                if status == PlannerStatus::ExactSolution {
                    ok += 1;
                    iters.push(planner.stats().iterations);
                    times.push(planner.stats().elapsed.as_secs_f64() * 1e3);
                }
            }
            iters.sort_unstable();
            times.sort_by(f64::total_cmp);
            let med_i = iters.get(iters.len() / 2).copied().unwrap_or(0);
            let med_t = times.get(times.len() / 2).copied().unwrap_or(f64::NAN);
            println!(
                "{file:18} {label:40} solved {ok:3}/{seeds} within {} iterations; median {med_i} iterations, {med_t:.2} ms",
                settings.max_iterations
            );
        }
    }
}
