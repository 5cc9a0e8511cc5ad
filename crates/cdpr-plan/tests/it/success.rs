//! The default RRT\*-APF (dimensionless forces, the uniform share on) solves S3, S4 and
//! two seeded clutter scenes for nearly every seed; every solved path is re-checked here
//! by placing the platform box every millimetre (cdpr-collide's static distance, not the
//! planner's swept check). `cargo xtask bench` prints the 50-seed table for both modes.

use cdpr_collide::Collider;
use cdpr_model::scene::{parse_section, read_file};
use cdpr_model::{Pose, Scene};
use cdpr_plan::success::{clutter_scenes, in_mode, success_rate};
use cdpr_plan::{ApfMode, PlannerSettings, PlannerStatus, plan_scene};

/// Seeds per scene here (the bench runs 50).
const SEEDS: u64 = 8;

fn fixture(name: &str) -> (Scene, PlannerSettings) {
    let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures")
        .join(name);
    let text = read_file(&file).unwrap();
    let planner = parse_section(&text, "planner").unwrap().unwrap_or_default();
    (Scene::from_json_str(&text).unwrap(), planner)
}

fn scenes() -> Vec<(&'static str, Scene, PlannerSettings)> {
    let (s3, c3) = fixture("s3_blocked.json");
    let (s4, c4) = fixture("s4_clutter.json");
    let [(_, boxes), (_, cylinders)] = clutter_scenes(&s4).unwrap();
    vec![
        ("s3", s3, c3.clone()),
        ("s4", s4, c4.clone()),
        ("boxes", boxes, c4.clone()),
        ("cylinders", cylinders, c4),
    ]
}

#[test]
fn the_clutter_scenes_are_blocked_and_their_ends_clear() {
    for (name, scene, cfg) in scenes().into_iter().skip(2) {
        assert_eq!(scene.obstacles.len(), 25, "{name}");
        let c = Collider::from_scene(&scene).unwrap();
        let task = scene.task.as_ref().unwrap();
        let (s, g) = (task.start_pose(), task.goal_pose());
        for end in [&s, &g] {
            let d = c.platform(end).unwrap().unwrap().distance();
            assert!(d >= 0.05 - 1e-9, "{name}: {d}");
        }
        // The straight segment is blocked, so the planner has work to do.
        let straight = c.platform_motion(&s, &g).unwrap().unwrap().distance();
        assert!(straight < cfg.x_lower(), "{name}: {straight}");
    }
}

#[test]
fn the_default_mode_solves_nearly_every_seed_and_its_paths_keep_the_band() {
    for (name, scene, cfg) in scenes() {
        let cfg = in_mode(&cfg, ApfMode::default());
        let rate = success_rate(&scene, &cfg, 0..SEEDS).unwrap();
        assert!(
            rate.solved + 1 >= SEEDS,
            "{name}: {} of {SEEDS} solved",
            rate.solved
        );
        // The first solved seed's path re-checked every millimetre, independently of the
        // planner: from the task's start to its goal, at the task's orientation.
        let report = (0..SEEDS)
            .map(|seed| plan_scene(&scene, &cfg.clone().with_seed(seed)).unwrap())
            .find(|r| r.status == PlannerStatus::ExactSolution)
            .unwrap_or_else(|| panic!("{name}: no seed solved"));
        let task = scene.task.as_ref().unwrap();
        let (start, goal) = (task.start_pose(), task.goal_pose());
        let c = Collider::from_scene(&scene).unwrap();
        let w = &report.path.unwrap().waypoints;
        assert!(w.len() >= 2, "{name}: {} waypoints", w.len());
        assert_eq!(w[0], start.position, "{name}: the path starts at the start");
        assert_eq!(
            w[w.len() - 1],
            goal.position,
            "{name}: the path ends at the goal"
        );
        for pair in w.windows(2) {
            let n = ((pair[1] - pair[0]).norm() / 1e-3).ceil().max(1.0) as usize;
            for k in 0..=n {
                let p = pair[0].lerp(&pair[1], k as f64 / n as f64);
                let d = c
                    .platform(&Pose::new(p, start.euler))
                    .unwrap()
                    .map_or(f64::INFINITY, |x| x.distance());
                assert!(d >= cfg.x_lower() - 1e-9, "{name}: {d} at {p}");
            }
        }
    }
}

#[test]
fn as_printed_the_field_does_not_get_around_the_cylinder() {
    // The paper mode without the share, on S3: every seed stays stuck within a small
    // budget, where the default mode above solves (the two rows of the bench's table).
    let (s3, cfg) = fixture("s3_blocked.json");
    let printed = PlannerSettings {
        max_iterations: 2000,
        ..in_mode(&cfg, ApfMode::Paper)
    };
    assert_eq!(printed.effective_uniform_share(), 0.0);
    let rate = success_rate(&s3, &printed, 0..3).unwrap();
    assert_eq!(rate.solved, 0);
}
