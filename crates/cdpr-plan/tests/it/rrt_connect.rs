//! RRT-Connect (`planner.algorithm = "rrt_connect"`) on S3, S4 and the seeded clutter
//! scenes (`success::clutter_scenes`), every path re-checked independently of the
//! planner: its ends are the task's start and goal, every piece passes a fresh exact-box
//! checker's motion check, and the platform box placed every millimetre along it keeps
//! `x_lower` by cdpr-collide's static distance (not the swept body the planner checked);
//! the same seed gives the same path; the keys it does not read change nothing; the taut
//! pass and the class choice run on its paths.

use cdpr_model::Scene;
use cdpr_model::scene::{parse_section, read_file};
use cdpr_plan::class_choice::{choose_class, pieces_valid};
use cdpr_plan::success::{clutter_scenes, success_rate};
use cdpr_plan::*;

/// Seeds per scene.
const SEEDS: u64 = 6;

fn fixture(name: &str) -> (Scene, PlannerSettings) {
    let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures")
        .join(name);
    let text = read_file(&file).unwrap();
    let planner = parse_section(&text, "planner").unwrap().unwrap_or_default();
    (Scene::from_json_str(&text).unwrap(), planner)
}

fn connect(cfg: &PlannerSettings) -> PlannerSettings {
    cfg.clone().with_algorithm(PlannerAlgorithm::RrtConnect)
}

/// S3, S4 and the two clutter scenes, with RRT-Connect in the fixtures' settings.
fn scenes() -> Vec<(&'static str, Scene, PlannerSettings)> {
    let (s3, c3) = fixture("s3_blocked.json");
    let (s4, c4) = fixture("s4_clutter.json");
    let [(_, boxes), (_, cylinders)] = clutter_scenes(&s4).unwrap();
    vec![
        ("s3", s3, connect(&c3)),
        ("s4", s4, connect(&c4)),
        ("boxes", boxes, connect(&c4)),
        ("cylinders", cylinders, connect(&c4)),
    ]
}

/// The independent re-check of a path of `scene`'s task (module docs).
fn verify(name: &str, scene: &Scene, x_lower: f64, path: &Path) {
    let task = scene.task.as_ref().unwrap();
    assert_eq!(path.waypoints.first(), Some(&task.start), "{name}: start");
    assert_eq!(path.waypoints.last(), Some(&task.goal), "{name}: goal");
    let fresh = CdprChecker::from_scene(scene, x_lower).unwrap();
    assert!(
        pieces_valid(path, &fresh),
        "{name}: a piece fails the motion check"
    );
    for w in path.waypoints.windows(2) {
        assert!(
            fresh.motion_clearance(&w[0], &w[1]) >= x_lower - 1e-9,
            "{name}: swept clearance"
        );
    }
    crate::plan::every_millimetre(name, scene, x_lower, path);
}

fn solved(scene: &Scene, cfg: &PlannerSettings) -> AnyPlanner<CdprChecker> {
    solved_with_status(scene, cfg).0
}

fn solved_with_status(
    scene: &Scene,
    cfg: &PlannerSettings,
) -> (AnyPlanner<CdprChecker>, PlannerStatus) {
    let mut planner = planner_for(scene, cfg).unwrap();
    let status = planner.solve(&termination_for(cfg));
    (planner, status)
}

#[test]
fn rrt_connect_solves_s3_s4_and_the_clutter_scenes_and_every_path_checks_out() {
    for (name, scene, cfg) in scenes() {
        for seed in 0..SEEDS {
            let cfg = cfg.clone().with_seed(seed);
            let (planner, status) = solved_with_status(&scene, &cfg);
            assert!(matches!(planner, AnyPlanner::RrtConnect(_)));
            assert_eq!(planner.name(), "rrt_connect");
            let stats = planner.stats();
            assert_eq!(
                status,
                PlannerStatus::ExactSolution,
                "{name} seed {seed}: {stats:?}"
            );
            let path = planner.solution().unwrap();
            verify(&format!("{name} seed {seed}"), &scene, cfg.x_lower(), &path);
            // The reported cost is the path's length, and both trees are counted.
            assert_eq!(stats.cost_history.last().unwrap().1, path.length());
            assert_eq!(stats.first_solution_iteration, Some(stats.iterations));
            let AnyPlanner::RrtConnect(p) = &planner else {
                unreachable!()
            };
            assert_eq!(stats.tree_size, p.tree_sizes().iter().sum::<usize>());
        }
        // The success rate counts the same runs.
        let rate = success_rate(&scene, &cfg, 0..SEEDS).unwrap();
        assert_eq!((rate.solved, rate.seeds), (SEEDS, SEEDS), "{name}");
    }
}

#[test]
fn the_same_seed_gives_the_same_path_and_another_seed_another() {
    let (scene, cfg) = fixture("s4_clutter.json");
    let cfg = connect(&cfg).with_seed(5);
    let (a, b) = (solved(&scene, &cfg), solved(&scene, &cfg));
    assert_eq!(a.solution(), b.solution());
    assert_eq!(
        (
            a.stats().iterations,
            a.stats().tree_size,
            a.checker().counts()
        ),
        (
            b.stats().iterations,
            b.stats().tree_size,
            b.checker().counts()
        )
    );
    let c = solved(&scene, &cfg.clone().with_seed(6));
    assert_ne!(a.solution(), c.solution());
}

#[test]
fn the_keys_rrt_connect_does_not_read_change_nothing_and_range_does() {
    let (scene, cfg) = fixture("s3_blocked.json");
    let cfg = connect(&cfg).with_seed(2);
    let path = |cfg: &PlannerSettings| solved(&scene, cfg).solution().unwrap();
    let base = path(&cfg);
    let unread: Vec<&str> = cfg.unread_keys().into_iter().map(|(k, _)| k).collect();
    assert!(unread.contains(&"step") && unread.contains(&"goal_bias"));
    for key in unread {
        let mut changed = cfg.clone();
        match key {
            "step" => changed.step = Some(0.03),
            "goal_radius" => changed.goal_radius = 0.05,
            "sample_radius" => changed.sample_radius = 0.5,
            "eta" => changed.eta = 3.0,
            "k" => changed.k = 3.0,
            "apf_mode" => changed.apf_mode = ApfMode::Dimensionless,
            "uniform_share" => changed.uniform_share = Some(0.5),
            "neighbour_radius" => changed.neighbour_radius = Some(0.2),
            "goal_bias" => changed.goal_bias = 0.5,
            "anytime" => changed.anytime = true,
            "rewire_factor" => changed.rewire_factor = 3.0,
            other => panic!("no change written for {other}"),
        }
        assert_ne!(changed, cfg, "{key}");
        assert_eq!(path(&changed), base, "{key} changed the path");
    }
    assert_ne!(path(&cfg.clone().with_range(0.1)), base, "range is read");
}

#[test]
fn the_taut_pass_and_the_class_choice_run_on_rrt_connect_paths() {
    for file in ["s3_blocked.json", "s4_clutter.json"] {
        let (scene, cfg) = fixture(file);
        for seed in 1..=3 {
            let cfg = PlannerSettings {
                shortcut: ShortcutMethod::Taut,
                ..connect(&cfg).with_seed(seed)
            };
            let report = plan_scene(&scene, &cfg).unwrap();
            let name = format!("{file} seed {seed}");
            assert_eq!(report.status, PlannerStatus::ExactSolution, "{name}");
            // The taut path passed the motion check (else it would have fallen back).
            assert_eq!(report.shortcut, ShortcutMethod::Taut, "{name}");
            let (raw, path) = (report.raw_path.unwrap(), report.path.unwrap());
            assert!(path.length() <= raw.length() + 1e-9, "{name}");
            verify(&name, &scene, cfg.x_lower(), &path);
            let choice = report.class_choice.expect("a class choice");
            assert!(path.length() <= choice.own_taut_length + 1e-12, "{name}");
            if choice.own_taut_length > 0.0 && choice.searched > 0 {
                // RRT-Connect's candidates find their paths: every one searched solved.
                assert_eq!(choice.searched, cfg.taut_candidates, "{name}");
                assert_eq!(choice.solved, choice.searched, "{name}");
            }
            // The same as the planner's own search and pull, then the choice, in order.
            let planner = solved(&scene, &cfg);
            assert_eq!(planner.solution().as_ref(), Some(&raw), "{name}");
            let own = raw.pull_taut(planner.checker(), &TautSettings::default());
            let (sequential, again) = choose_class(&planner, own, std::time::Instant::now());
            assert_eq!((sequential, again), (path, choice), "{name}");
        }
    }
}
