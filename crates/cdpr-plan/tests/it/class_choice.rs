//! The taut path's homotopy class (`planner.taut_candidates`, `cdpr_plan::class_choice`) on
//! seeded random clutter scenes — 30 boxes each on S4's robot, workspace and task
//! (`success::cluttered`) — against an independent reference: the shortest of
//! `REFERENCE_SEEDS` plain-RRT\* first solutions, seeded apart from the planner's
//! candidates, each pulled taut. The chosen taut path must be
//! (a) no longer than the planner's own taut path (the same run with `taut_candidates` 0,
//!     whose raw path is the same),
//! (b) within `TOLERANCE` of the reference in the median over the scenes (a candidate's
//!     string-pulled length ranks the classes imperfectly: on a few scenes of many the
//!     best of six is missed, by up to 12 % on the bench's), and
//! (c) valid: every point 1 mm apart along it keeps `x_lower` (re-checked with a fresh
//!     checker), and every piece passes the motion check.
//! Without the choice (`taut_candidates` 0) (b) fails on these scenes (the planner's own
//! class is 10 % above the reference in the median), so the test measures what the
//! choice adds.

use cdpr_model::Scene;
use cdpr_model::scene::{parse_section, read_file};
use cdpr_plan::class_choice::{choose_class, pieces_valid};
use cdpr_plan::success::{Clutter, cluttered};
use cdpr_plan::{
    CdprChecker, MotionValidator, Planner, PlannerAlgorithm, PlannerSettings, ShortcutMethod,
    StateValidityChecker, TautSettings, plan_scene, planner_for, shorten, termination_for,
};

/// Independent seeds of the reference.
const REFERENCE_SEEDS: u64 = 12;
/// How much longer than the reference the chosen taut path may be, in the median over
/// the scenes.
const TOLERANCE: f64 = 0.02;
/// The clutter scenes' seeds.
const SCENES: [u64; 5] = [101, 102, 103, 104, 105];

fn s4() -> (Scene, PlannerSettings) {
    let file =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/s4_clutter.json");
    let text = read_file(&file).unwrap();
    let settings: PlannerSettings = parse_section(&text, "planner").unwrap().unwrap();
    (Scene::from_json_str(&text).unwrap(), settings)
}

/// The shortest taut pull of `REFERENCE_SEEDS` plain-RRT* first solutions (seeds
/// 10⁶ + j: none of the planner's candidates).
fn reference(scene: &Scene, settings: &PlannerSettings) -> f64 {
    (0..REFERENCE_SEEDS)
        .filter_map(|j| {
            let cfg = settings
                .clone()
                .with_algorithm(PlannerAlgorithm::RrtStar)
                .with_seed(1_000_000 + j);
            let mut planner = planner_for(scene, &cfg).unwrap();
            planner.solve(&termination_for(&cfg));
            let raw = planner.solution()?;
            Some(
                raw.pull_taut(planner.checker(), &TautSettings::default())
                    .length(),
            )
        })
        .fold(f64::INFINITY, f64::min)
}

/// Every point 1 mm apart along `path` keeps `x_lower`, every piece passes the motion
/// check (a fresh checker, not the planner's).
fn assert_valid(scene: &Scene, x_lower: f64, path: &cdpr_plan::Path, what: &str) {
    let checker = CdprChecker::from_scene(scene, x_lower).unwrap();
    for p in &path.discretise(1e-3).waypoints {
        let c = checker.clearance(p).distance;
        assert!(
            checker.in_workspace(p) && c >= x_lower,
            "{what}: clearance {c} at {p:?}"
        );
    }
    for w in path.waypoints.windows(2) {
        assert!(checker.check_motion(&w[0], &w[1]), "{what}: piece {w:?}");
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

#[test]
fn the_chosen_class_is_near_the_best_of_many_seeds() {
    let (s4, settings) = s4();
    let (mut chosen_excess, mut own_excess) = (Vec::new(), Vec::new());
    for seed in SCENES {
        let scene = cluttered(&s4, Clutter::Boxes, 30, seed).unwrap();
        let chosen = plan_scene(&scene, &settings).unwrap();
        let own = plan_scene(
            &scene,
            &PlannerSettings {
                taut_candidates: 0,
                ..settings.clone()
            },
        )
        .unwrap();
        assert_eq!(chosen.raw_path, own.raw_path, "scene {seed}: the raw path");
        assert_eq!(chosen.cost, own.cost);
        assert_eq!(chosen.stats.iterations, own.stats.iterations);
        let (path, own_path) = (chosen.path.unwrap(), own.path.unwrap());
        let choice = chosen.class_choice.unwrap();
        assert_eq!(choice.own_taut_length, own_path.length());
        assert_eq!(choice.searched, settings.taut_candidates);
        // (a)
        assert!(
            path.length() <= own_path.length(),
            "scene {seed}: chosen {} m, own {} m",
            path.length(),
            own_path.length()
        );
        // (c)
        assert_valid(&scene, settings.x_lower(), &path, &format!("scene {seed}"));
        let best = reference(&scene, &settings);
        chosen_excess.push(path.length() / best - 1.0);
        own_excess.push(own_path.length() / best - 1.0);
    }
    // (b)
    eprintln!("excess over the reference: chosen {chosen_excess:?}, own {own_excess:?}");
    let (chosen, own) = (median(chosen_excess.clone()), median(own_excess.clone()));
    assert!(
        chosen <= TOLERANCE,
        "chosen: median excess {chosen} over the reference ({chosen_excess:?})"
    );
    assert!(
        own > TOLERANCE,
        "the planner's own class is within {TOLERANCE} of the reference ({own_excess:?}): the test would not see the choice"
    );
}

#[test]
fn the_choice_is_deterministic() {
    let (s4, settings) = s4();
    let a = plan_scene(&s4, &settings).unwrap();
    let b = plan_scene(&s4, &settings).unwrap();
    assert_eq!(a.path, b.path);
    assert_eq!(a.class_choice, b.class_choice);
    // On another thread (the choice runs on the caller's, by count).
    let c = std::thread::spawn(move || plan_scene(&s4, &settings).unwrap())
        .join()
        .unwrap();
    assert_eq!(a.path, c.path);
}

#[test]
fn no_choice_is_made_without_candidates_or_with_the_greedy_shortcut() {
    let (s4, settings) = s4();
    let off = plan_scene(
        &s4,
        &PlannerSettings {
            taut_candidates: 0,
            ..settings.clone()
        },
    )
    .unwrap();
    assert!(off.class_choice.is_none());
    let greedy = plan_scene(
        &s4,
        &PlannerSettings {
            shortcut: cdpr_plan::ShortcutMethod::Greedy,
            ..settings
        },
    )
    .unwrap();
    assert!(greedy.class_choice.is_none());
    assert_eq!(
        greedy.path,
        Some(
            greedy
                .raw_path
                .unwrap()
                .shortcut(&CdprChecker::from_scene(&s4, greedy.settings.x_lower()).unwrap())
        )
    );
}

#[test]
fn the_parallel_choice_is_the_sequential_one() {
    // `plan_scene` searches the candidates on a second thread while it pulls the own path
    // (`pull_and_choose`); the same run on one thread — pull, check, then `choose_class` —
    // gives the same path, choice and query counts. S4's seeds 1–6 take both branches:
    // the candidate pulled and chosen (1, 3), not pulled (2, 4), the own class kept (5).
    let (s4, settings) = s4();
    let mut chosen = 0;
    for seed in 1..=6 {
        let cfg = settings.clone().with_seed(seed);
        let report = plan_scene(&s4, &cfg).unwrap();
        let mut planner = planner_for(&s4, &cfg).unwrap();
        planner.solve(&termination_for(&cfg));
        let raw = planner.solution().unwrap();
        let own = shorten(&raw, planner.checker(), ShortcutMethod::Taut);
        assert!(pieces_valid(&own, planner.checker()));
        let (path, choice) = choose_class(&planner, own, std::time::Instant::now());
        assert_eq!(report.path.as_ref(), Some(&path), "seed {seed}: the path");
        assert_eq!(report.class_choice.as_ref(), Some(&choice), "seed {seed}");
        assert_eq!(
            report.checks,
            planner.checker().counts(),
            "seed {seed}: counts"
        );
        chosen += u64::from(choice.chosen > 0);
    }
    assert!((1..6).contains(&chosen), "{chosen} of 6 chose a candidate");
}
