//! Success rate of RRT\*-APF over seeds on S3, S4 and the two seeded clutter scenes
//! ([`cdpr_plan::success::clutter_scenes`] on S4's robot and task), for both force modes
//! with and without the uniform share, and the RRT\* baseline:
//! `cargo run --release -p cdpr-plan --example completeness [SEEDS]` (`cargo xtask bench`
//! prints the two default rows of each mode).

use cdpr_model::Scene;
use cdpr_model::scene::{parse_section, read_file};
use cdpr_plan::success::{clutter_scenes, in_mode, success_rate};
use cdpr_plan::{ApfMode, PlannerAlgorithm, PlannerSettings};

fn main() {
    let seeds: u64 = std::env::args()
        .nth(1)
        .map_or(50, |s| s.parse().expect("a number"));
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures");
    let read = |file: &str| {
        let text = read_file(&root.join(file)).expect("fixture readable");
        let scene = Scene::from_json_str(&text).expect("fixture parses");
        let settings: PlannerSettings = parse_section(&text, "planner")
            .expect("planner section parses")
            .unwrap_or_default();
        (scene, settings)
    };
    let (s3, s3_settings) = read("s3_blocked.json");
    let (s4, s4_settings) = read("s4_clutter.json");
    let [(boxes_name, boxes), (cylinders_name, cylinders)] =
        clutter_scenes(&s4).expect("clutter scenes");
    let scenes = [
        ("s3_blocked", &s3, &s3_settings),
        ("s4_clutter", &s4, &s4_settings),
        (boxes_name, &boxes, &s4_settings),
        (cylinders_name, &cylinders, &s4_settings),
    ];
    println!("| scene | planner | apf_mode | uniform_share | solved | median iterations |");
    println!("|---|---|---|---|---|---|");
    for (name, scene, settings) in scenes {
        for (algorithm, mode, share) in [
            (PlannerAlgorithm::RrtStarApf, ApfMode::Paper, None),
            (PlannerAlgorithm::RrtStarApf, ApfMode::Paper, Some(0.1)),
            (
                PlannerAlgorithm::RrtStarApf,
                ApfMode::Dimensionless,
                Some(0.0),
            ),
            (PlannerAlgorithm::RrtStarApf, ApfMode::Dimensionless, None),
            (PlannerAlgorithm::RrtStar, ApfMode::Dimensionless, None),
        ] {
            let cfg = PlannerSettings {
                algorithm,
                uniform_share: share,
                ..in_mode(settings, mode)
            };
            let rate = success_rate(scene, &cfg, 0..seeds).expect("plannable");
            println!(
                "| {name} | {} | {} | {} | {}/{} | {} |",
                algorithm.name(),
                mode.name(),
                cfg.effective_uniform_share(),
                rate.solved,
                rate.seeds,
                rate.median_iterations.map_or("—".into(), |i| i.to_string())
            );
        }
    }
}
