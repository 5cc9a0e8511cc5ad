//! Success rate of RRT\*-APF over seeds on S3, S4 and two seeded clutter scenes (S4's
//! robot and task with 25 random boxes or cylinders, [`cdpr_plan::success::cluttered`]
//! with seed [`CLUTTER_SEED`]), for both force modes with and without the uniform share,
//! and the RRT\* baseline: `cargo run --release -p cdpr-plan --example completeness [SEEDS]`.

use cdpr_model::Scene;
use cdpr_model::scene::{parse_section, read_file};
use cdpr_plan::success::{Clutter, cluttered, success_rate};
use cdpr_plan::{ApfMode, PlannerAlgorithm, PlannerSettings};

/// The seed of the clutter scenes (as the crate's success-rate test).
const CLUTTER_SEED: u64 = 13;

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
    let boxes = cluttered(&s4, Clutter::Boxes, 25, CLUTTER_SEED).expect("boxes");
    let cylinders = cluttered(&s4, Clutter::Cylinders, 25, CLUTTER_SEED).expect("cylinders");
    let scenes = [
        ("s3_blocked", &s3, &s3_settings),
        ("s4_clutter", &s4, &s4_settings),
        ("random boxes", &boxes, &s4_settings),
        ("random cylinders", &cylinders, &s4_settings),
    ];
    println!("| scene | planner | mode | uniform_share | solved | median iterations |");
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
                apf_mode: mode,
                uniform_share: share,
                ..settings.clone()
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
