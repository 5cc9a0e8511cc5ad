//! Planning on the reproduction scenes, every path re-verified independently of the
//! planner: the platform box is placed every millimetre along every segment and its exact
//! static distance (cdpr-collide's `Collider::platform`, not the swept body the planner
//! checked) must be ≥ x_lower − 1e-9, with the reference point inside the workspace.

use cdpr_collide::Collider;
use cdpr_model::obstacle::{CuboidSpec, Obstacle};
use cdpr_model::scene::{parse_section, read_file};
use cdpr_model::{Aabb, Pose, Scene};
use cdpr_plan::*;
use nalgebra::Vector3;
use std::time::Duration;

/// A fixture's robot and world, and its `planner` section (each read as
/// `cdpr_scene::SceneFile` reads them; that crate sits above this one).
fn fixture(name: &str) -> (Scene, PlannerSettings) {
    let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures")
        .join(name);
    let text = read_file(&file).unwrap();
    let planner = parse_section(&text, "planner").unwrap().unwrap_or_default();
    (Scene::from_json_str(&text).unwrap(), planner)
}

/// [`plan_scene`] with `cfg`, the planner and the seed overridden where given.
fn plan(
    scene: &Scene,
    cfg: &PlannerSettings,
    algorithm: Option<PlannerAlgorithm>,
    seed: Option<u64>,
) -> PlanReport {
    let mut cfg = cfg.clone();
    cfg.algorithm = algorithm.unwrap_or(cfg.algorithm);
    cfg.seed = seed.unwrap_or(cfg.seed);
    plan_scene(scene, &cfg).unwrap()
}

/// The independent check: every millimetre along every segment.
fn verify(scene: &Scene, cfg: &PlannerSettings, path: &Path) {
    let task = scene.task.as_ref().unwrap();
    assert_eq!(
        path.waypoints.first(),
        Some(&task.start),
        "path starts at the start"
    );
    let worst = every_millimetre("plan", scene, cfg.x_lower(), path);
    assert!(worst.is_finite() || scene.obstacles.is_empty());
}

/// Every millimetre along every segment of `path` (labelled `name` in the messages): the
/// point inside the workspace box and the platform box at the task's orientation at least
/// `x_lower` from the obstacles, by the collider's static distance. The least distance seen.
pub(crate) fn every_millimetre(name: &str, scene: &Scene, x_lower: f64, path: &Path) -> f64 {
    let collider = Collider::from_scene(scene).unwrap();
    let ws = scene.workspace.unwrap();
    let task = scene.task.as_ref().unwrap();
    let orientation = task.euler_deg.map(f64::to_radians);
    let mut worst = f64::INFINITY;
    for w in path.waypoints.windows(2) {
        let n = (((w[1] - w[0]).norm() / 1e-3).ceil() as usize).max(1);
        for i in 0..=n {
            let p = w[0] + (w[1] - w[0]) * (i as f64 / n as f64);
            assert!(ws.contains(&p, 0.0), "{name}: {p:?} outside the workspace");
            let d = collider
                .platform(&Pose::new(p, orientation))
                .unwrap()
                .map_or(f64::INFINITY, |n| n.distance());
            worst = worst.min(d);
            assert!(
                d >= x_lower - 1e-9,
                "{name}: clearance {d} < x_lower {x_lower} at {p:?}"
            );
        }
    }
    worst
}

fn run(
    scene: &Scene,
    cfg: &PlannerSettings,
    termination: &Termination,
) -> (PlannerStatus, Option<Path>, PlannerStats) {
    let mut planner = planner_for(scene, cfg).unwrap();
    let status = planner.solve(termination);
    (status, planner.solution(), planner.stats().clone())
}

fn first(cfg: &PlannerSettings) -> Termination {
    termination_for(cfg)
}

#[test]
fn s1_as_printed_reaches_the_goal_and_shortcuts_to_the_straight_line() {
    let (scene, cfg) = fixture("s1_paper.json");
    let report = plan(&scene, &cfg, None, None);
    assert_eq!(report.status, PlannerStatus::ExactSolution);
    let raw = report.raw_path.unwrap();
    let path = report.path.unwrap();
    verify(&scene, &cfg, &raw);
    verify(&scene, &cfg, &path);
    let task = scene.task.as_ref().unwrap();
    assert_eq!(path.waypoints, vec![task.start, task.goal]);
    assert!(path.length() <= raw.length() + 1e-12);
    assert!(report.min_clearance.unwrap() > 0.27);
}

#[test]
fn s3_and_s4_are_solved_with_the_uniform_share_and_every_path_verified() {
    for name in ["s3_blocked.json", "s4_clutter.json"] {
        let (scene, cfg) = fixture(name);
        for seed in [1, 2] {
            for algorithm in [PlannerAlgorithm::RrtStarApf, PlannerAlgorithm::RrtStar] {
                let report = plan(&scene, &cfg, Some(algorithm), Some(seed));
                assert_eq!(
                    report.status,
                    PlannerStatus::ExactSolution,
                    "{name} {algorithm:?} seed {seed}"
                );
                let raw = report.raw_path.unwrap();
                let path = report.path.unwrap();
                verify(&scene, &cfg, &raw);
                verify(&scene, &cfg, &path);
                assert_eq!(
                    path.waypoints.last(),
                    Some(&scene.task.as_ref().unwrap().goal)
                );
                assert!(path.length() <= raw.length() + 1e-12);
                let straight =
                    (scene.task.as_ref().unwrap().goal - scene.task.as_ref().unwrap().start).norm();
                assert!(
                    path.length() > straight,
                    "{name}: the straight line is blocked"
                );
                assert!(report.min_clearance.unwrap() >= cfg.band[0] - 1e-9);
            }
        }
    }
}

#[test]
fn rrt_star_apf_as_printed_does_not_get_around_the_cylinder() {
    // docs/conventions.md, "Path planning" verbatim (uniform_share 0): the free-field step follows the goal alone, so
    // the tree heads straight into the cylinder.
    let (scene, cfg) = fixture("s3_blocked.json");
    let mut cfg = cfg.clone();
    cfg.uniform_share = Some(0.0);
    cfg.max_iterations = 1500;
    for seed in 0..3 {
        cfg.seed = seed;
        let (status, path, stats) = run(&scene, &cfg, &first(&cfg));
        assert_eq!(
            status,
            PlannerStatus::Timeout { approximate: true },
            "seed {seed}"
        );
        assert_eq!(stats.iterations, 1500);
        // The approximate path is still valid.
        let path = path.unwrap();
        verify(&scene, &cfg, &path);
        // Head-on, the step (0.015 m) is longer than the band is wide (0.01 m): from the
        // node at ρ = 0.02 (free regime) the goal-ward step lands at ρ = 0.005 < x_lower
        // and is rejected, every time. The tree never grows past three nodes.
        assert_eq!(stats.tree_size, 3, "{stats:?}");
        assert_eq!(stats.regimes[1] + stats.regimes[2], 0, "{stats:?}");
    }
}

#[test]
fn the_same_seed_gives_the_same_path_bit_for_bit() {
    let (scene, cfg) = fixture("s4_clutter.json");
    let bits = |p: &Path| -> Vec<[u64; 3]> {
        p.waypoints
            .iter()
            .map(|w| [w.x.to_bits(), w.y.to_bits(), w.z.to_bits()])
            .collect()
    };
    for algorithm in [PlannerAlgorithm::RrtStarApf, PlannerAlgorithm::RrtStar] {
        let a = plan(&scene, &cfg, Some(algorithm), Some(7));
        let b = plan(&scene, &cfg, Some(algorithm), Some(7));
        let c = plan(&scene, &cfg, Some(algorithm), Some(8));
        assert_eq!(
            bits(a.raw_path.as_ref().unwrap()),
            bits(b.raw_path.as_ref().unwrap())
        );
        assert_eq!(
            bits(a.path.as_ref().unwrap()),
            bits(b.path.as_ref().unwrap())
        );
        assert_eq!(a.stats.iterations, b.stats.iterations);
        assert_eq!(a.stats.tree_size, b.stats.tree_size);
        assert_ne!(
            bits(a.raw_path.as_ref().unwrap()),
            bits(c.raw_path.as_ref().unwrap())
        );
    }
}

fn with_task(scene: &Scene, start: Vector3<f64>, goal: Vector3<f64>) -> Scene {
    let mut s = scene.clone();
    let task = s.task.as_mut().unwrap();
    task.start = start;
    task.goal = goal;
    s
}

#[test]
fn start_or_goal_in_collision_or_outside_is_reported_before_planning() {
    let (s3, cfg) = fixture("s3_blocked.json");
    let inside = Vector3::new(1.0, 0.75, 0.5); // the cylinder's axis
    let grazing = Vector3::new(1.0, 0.75, 0.205); // box top 0.045 m above the cylinder: 0.005 < x_lower
    let free = Vector3::new(1.0, 0.75, 1.0);
    let outside = Vector3::new(2.1, 0.75, 1.0);
    for (start, goal, expect) in [
        (inside, free, PlannerStatus::InvalidStart),
        (grazing, free, PlannerStatus::InvalidStart),
        (outside, free, PlannerStatus::InvalidStart),
        (free, inside, PlannerStatus::InvalidGoal),
        (free, grazing, PlannerStatus::InvalidGoal),
        (free, outside, PlannerStatus::InvalidGoal),
    ] {
        let scene = with_task(&s3, start, goal);
        for algorithm in PlannerAlgorithm::ALL {
            let report = plan(&scene, &cfg, Some(algorithm), None);
            assert_eq!(report.status, expect);
            assert_eq!(report.stats.iterations, 0);
            assert!(report.path.is_none());
        }
    }
}

/// Six walls 0.02 m thick leaving a hollow 0.4 m cube around `c`.
fn sealed_around(scene: &Scene, c: Vector3<f64>) -> Scene {
    let mut s = scene.clone();
    let (inner, t) = (0.2, 0.01);
    for k in 0..3 {
        for sign in [-1.0, 1.0] {
            let mut center = c;
            center[k] += sign * (inner + t);
            let mut half = Vector3::repeat(inner + 2.0 * t);
            half[k] = t;
            s.obstacles.push(Obstacle::Cuboid(CuboidSpec {
                center,
                half_extents: half,
                euler_deg: Vector3::zeros(),
            }));
        }
    }
    s
}

#[test]
fn a_sealed_goal_gives_no_path_within_the_budget_and_no_panic() {
    let (s1, cfg) = fixture("s1_paper.json");
    let goal = Vector3::new(1.4, 0.75, 1.4);
    let scene = sealed_around(&with_task(&s1, Vector3::new(0.3, 0.3, 0.2), goal), goal);
    for algorithm in PlannerAlgorithm::ALL {
        let mut cfg = cfg.clone();
        cfg.algorithm = algorithm;
        cfg.uniform_share = Some(0.1);
        cfg.max_iterations = 1000;
        let (status, path, stats) = run(&scene, &cfg, &first(&cfg));
        assert_eq!(
            status,
            PlannerStatus::Timeout { approximate: true },
            "{algorithm:?}"
        );
        assert_eq!(stats.iterations, 1000);
        verify(&scene, &cfg, &path.unwrap());
        // A wall-time budget is respected too.
        let mut planner = planner_for(&scene, &cfg).unwrap();
        let budget = Duration::from_millis(100);
        let status = planner.solve(&Termination::WallTime(budget).or(Termination::FirstSolution));
        assert!(matches!(status, PlannerStatus::Timeout { .. }));
        assert!(
            planner.stats().elapsed < budget + Duration::from_millis(500),
            "{:?}",
            planner.stats().elapsed
        );
    }
}

#[test]
fn anytime_mode_reports_a_falling_cost_and_keeps_the_path_valid() {
    let (scene, cfg) = fixture("s3_blocked.json");
    let mut cfg = cfg.clone();
    cfg.algorithm = PlannerAlgorithm::RrtStar;
    cfg.anytime = true;
    cfg.max_iterations = 1500;
    let (status, path, stats) = run(&scene, &cfg, &first(&cfg));
    assert_eq!(status, PlannerStatus::ExactSolution);
    assert_eq!(stats.iterations, 1500);
    let h = &stats.cost_history;
    assert!(h.len() >= 2, "the cost improved at least once: {h:?}");
    assert!(h.windows(2).all(|w| w[1].0 > w[0].0 && w[1].1 < w[0].1));
    let path = path.unwrap();
    assert!((path.length() - h.last().unwrap().1).abs() < 1e-9);
    verify(&scene, &cfg, &path);
}

#[test]
fn shortcutting_never_lengthens_and_keeps_paths_valid() {
    let (scene, cfg) = fixture("s4_clutter.json");
    let checker = CdprChecker::from_scene(&scene, cfg.x_lower()).unwrap();
    for seed in 0..3 {
        let report = plan(&scene, &cfg, None, Some(seed));
        let raw = report.raw_path.unwrap();
        let short = raw.shortcut(&checker);
        assert!(short.length() <= raw.length() + 1e-12);
        assert!(short.len() <= raw.len());
        verify(&scene, &cfg, &short);
        // Shortcutting again changes nothing that matters: no longer, still valid.
        let again = short.shortcut(&checker);
        assert!(again.length() <= short.length() + 1e-12);
        // And the discretised path is the same curve.
        let d = short.discretise(0.05);
        assert!((d.length() - short.length()).abs() < 1e-9);
        assert!(
            d.waypoints
                .windows(2)
                .all(|w| (w[1] - w[0]).norm() <= 0.05 + 1e-12)
        );
        verify(&scene, &cfg, &d);
    }
}

#[test]
fn sphere_world_paths_verify_against_the_analytic_distance() {
    // Independent of cdpr-collide: a ball of radius 0.1 among spheres, checked every
    // millimetre with the closed-form distance.
    let ws = Aabb::new(Vector3::zeros(), Vector3::repeat(1.0));
    let spheres = vec![
        (Vector3::new(0.5, 0.5, 0.5), 0.2),
        (Vector3::new(0.2, 0.7, 0.5), 0.1),
        (Vector3::new(0.8, 0.3, 0.4), 0.12),
    ];
    let world = SphereWorld::new(ws, spheres.clone(), 0.1, 0.01);
    let space = StateSpace::new(ws, Vector3::zeros());
    let problem = ProblemDefinition::new(
        Vector3::new(0.5, 0.5, 0.05),
        Vector3::new(0.5, 0.5, 0.95),
        0.02,
    );
    for (algorithm, share) in [
        (PlannerAlgorithm::RrtStarApf, 0.1),
        (PlannerAlgorithm::RrtStar, 0.0),
    ] {
        for seed in 0..4 {
            let cfg = PlannerSettings {
                algorithm,
                seed,
                uniform_share: Some(share),
                step: Some(0.02),
                ..Default::default()
            };
            let mut planner =
                RrtStar::new(space.clone(), world.clone(), problem.clone(), cfg.clone());
            let status =
                planner.solve(&Termination::Iterations(20_000).or(Termination::FirstSolution));
            assert_eq!(
                status,
                PlannerStatus::ExactSolution,
                "{algorithm:?} seed {seed}"
            );
            let raw = planner.solution().unwrap();
            let short = raw.shortcut(&world);
            let taut = raw.pull_taut(&world, &TautSettings::default());
            assert!(short.length() <= raw.length() + 1e-12);
            assert!(taut.length() <= short.length() + 1e-12);
            for path in [&raw, &short, &taut] {
                for w in path.waypoints.windows(2) {
                    let n = (((w[1] - w[0]).norm() / 1e-3).ceil() as usize).max(1);
                    for i in 0..=n {
                        let p = w[0] + (w[1] - w[0]) * (i as f64 / n as f64);
                        let d = spheres
                            .iter()
                            .map(|(c, r)| (p - c).norm() - r - 0.1)
                            .fold(f64::INFINITY, f64::min);
                        assert!(d >= 0.01 - 1e-9, "{d} at {p:?}");
                        assert!(ws.contains(&p, 0.0));
                    }
                }
            }
        }
    }
}

/// S3's shortest path, computed independently of the planner: in the plane x = 1 the
/// cylinder (axis along x, centre (y, z) = (0.75, 0.5), radius 0.25) and the platform
/// (0.2 × 0.1 in y × z) at clearance x_lower = 0.01 bound a rounded rectangle: corner
/// circles of radius 0.26 centred (±0.1, ±0.05) from the axis. The path goes from the start
/// along a tangent to the corner circle C1 = (0.1, −0.05), around it to the side
/// u = 0.36, down the side (0.1 m), around C2 = (0.1, 0.05), and along a tangent to the
/// goal. Any path from start to goal projects onto this plane outside the rectangle (the
/// platform overlaps the cylinder's x-extent all the way), so none is shorter.
fn s3_shortest_length() -> f64 {
    let r = 0.26_f64;
    let tangent_and_arc = |p: (f64, f64), c: (f64, f64), side_angle: f64| {
        // From point p to the tangent point on circle c on the +u side, then along the arc
        // to the direction side_angle (0 = +u).
        let (du, dv) = (p.0 - c.0, p.1 - c.1);
        let d = du.hypot(dv);
        let phi = dv.atan2(du);
        let toward = if phi < 0.0 { 1.0 } else { -1.0 };
        let touch = phi + toward * (r / d).acos();
        ((d * d - r * r).sqrt(), r * (side_angle - touch).abs())
    };
    let (t1, a1) = tangent_and_arc((0.0, 0.15 - 0.5), (0.1, -0.05), 0.0);
    let (t2, a2) = tangent_and_arc((0.0, 1.0 - 0.5), (0.1, 0.05), 0.0);
    t1 + a1 + 0.1 + a2 + t2
}

#[test]
fn the_s3_shortest_length_is_the_hand_computed_one() {
    // By hand: tangents √(0.1 − 0.26²) = 0.18 and √(0.2125 − 0.26²) = 0.38066, arcs
    // 0.26 × 1.28686 and 0.26 × 0.81803 rad, and the 0.1 m side.
    let by_hand = 0.18 + 0.26 * 1.28686 + 0.1 + 0.26 * 0.81803 + 0.1449_f64.sqrt();
    assert!(
        (s3_shortest_length() - by_hand).abs() < 1e-5,
        "{}",
        s3_shortest_length()
    );
}

#[test]
fn s3_pulled_taut_is_the_shortest_path_to_a_thousandth() {
    let (scene, cfg) = fixture("s3_blocked.json");
    assert_eq!(cfg.shortcut, ShortcutMethod::Taut);
    let checker = CdprChecker::from_scene(&scene, cfg.x_lower()).unwrap();
    let shortest = s3_shortest_length();
    let mut side = 0;
    for seed in 0..6 {
        let report = plan(&scene, &cfg, None, Some(seed));
        let raw = report.raw_path.unwrap();
        let taut = report.path.unwrap();
        verify(&scene, &cfg, &taut);
        let greedy = raw.shortcut(&checker);
        assert!(taut.length() <= greedy.length() + 1e-12, "seed {seed}");
        // Valid, so never shorter than the shortest path (up to the 1e-9 of verify).
        assert!(
            taut.length() >= shortest - 1e-6,
            "seed {seed}: {}",
            taut.length()
        );
        // The paths past the cylinder's side (not round its ends) reach it to 0.1 %.
        if taut.waypoints.iter().all(|p| (p.x - 1.0).abs() < 0.3) {
            side += 1;
            assert!(
                taut.length() <= shortest * 1.001,
                "seed {seed}: {} vs {shortest}",
                taut.length()
            );
        }
        // Never longer than the raw path's own taut pull (the class choice keeps it
        // among its candidates); deterministic: the same input, the same path bit for bit.
        let own = raw.pull_taut(&checker, &TautSettings::default());
        assert!(taut.length() <= own.length(), "seed {seed}");
        assert_eq!(plan(&scene, &cfg, None, Some(seed)).path.unwrap(), taut);
    }
    assert!(side >= 4, "{side} of 6 seeds pass the side");
}

#[test]
fn s4_pulled_taut_is_valid_and_never_longer() {
    let (scene, cfg) = fixture("s4_clutter.json");
    let checker = CdprChecker::from_scene(&scene, cfg.x_lower()).unwrap();
    let mut gains = Vec::new();
    for seed in 0..4 {
        let report = plan(&scene, &cfg, None, Some(seed));
        let taut = report.path.unwrap();
        let greedy = report.raw_path.unwrap().shortcut(&checker);
        verify(&scene, &cfg, &taut);
        assert!(taut.length() <= greedy.length() + 1e-12, "seed {seed}");
        gains.push(greedy.length() - taut.length());
    }
    // Not a no-op: it shortens S4's greedy paths (by 0.2–0.6 m when this was written).
    assert!(
        gains.iter().filter(|g| **g > 0.05).count() >= 3,
        "{gains:?}"
    );
}

/// The planner of `scene` with `cfg` and `seed`, run to the termination its settings ask
/// for.
fn solved(scene: &Scene, cfg: &PlannerSettings, seed: u64) -> AnyPlanner<CdprChecker> {
    let mut planner = planner_for(
        scene,
        &PlannerSettings {
            seed,
            ..cfg.clone()
        },
    )
    .unwrap();
    planner.solve(&termination_for(planner.settings()));
    planner
}

#[test]
fn the_default_taut_pass_is_as_short_as_the_precise_one_on_s4() {
    // The default reuses curvatures and gallops in its final shortcut; the precise
    // settings do neither (the pass as it was). Same raw paths, same length to 5·10⁻⁴ of
    // it (the differences are which waypoints the last shortcut keeps, and the next
    // round's string pulling that follows from them).
    let (scene, cfg) = fixture("s4_clutter.json");
    for seed in [1, 9] {
        let planner = solved(&scene, &cfg, seed);
        let raw = planner.solution().unwrap();
        let checker = planner.checker();
        let fast = raw.pull_taut(checker, &TautSettings::default());
        let precise = raw.pull_taut(checker, &TautSettings::precise());
        verify(&scene, &cfg, &fast);
        assert!(
            fast.length() <= precise.length() * (1.0 + 5e-4),
            "seed {seed}: {} vs {}",
            fast.length(),
            precise.length()
        );
    }
}

#[test]
fn s1_reconfigurable_as_printed_hugs_the_band_past_the_cylinder() {
    // the S1 finding, docs/conventions.md: the straight segment grazes the cylinder (−0.002 m), so the band and the
    // field do work; the printed algorithm (uniform_share 0) solves it.
    let (scene, cfg) = fixture("s1_reconfigurable.json");
    assert_eq!(
        (cfg.apf_mode, cfg.effective_uniform_share()),
        (ApfMode::Paper, 0.0)
    );
    let [x_lower, x_upper] = cfg.band;
    for seed in [1, 2, 3] {
        let report = plan(&scene, &cfg, None, Some(seed));
        assert_eq!(report.status, PlannerStatus::ExactSolution, "seed {seed}");
        let s = &report.stats;
        assert!(s.regimes[1] + s.regimes[2] > 0, "the band acted: {s:?}");
        let raw = report.raw_path.unwrap();
        let path = report.path.unwrap();
        verify(&scene, &cfg, &raw);
        verify(&scene, &cfg, &path);
        assert!(path.len() < raw.len());
        let m = report.min_clearance.unwrap();
        assert!(
            x_lower - 1e-9 <= m && m < x_upper,
            "least clearance {m} inside the band"
        );
    }
}

/// A free world whose only invalid motions are those into or out of one point: the goal
/// is a valid state that no edge can reach.
struct SealedGoal {
    world: SphereWorld,
    goal: Vector3<f64>,
}

impl StateValidityChecker for SealedGoal {
    fn min_clearance(&self) -> f64 {
        self.world.min_clearance()
    }
    fn in_workspace(&self, p: &Vector3<f64>) -> bool {
        self.world.in_workspace(p)
    }
    fn clearance(&self, p: &Vector3<f64>) -> Clearance {
        self.world.clearance(p)
    }
}

impl MotionValidator for SealedGoal {
    fn check_motion(&self, a: &Vector3<f64>, b: &Vector3<f64>) -> bool {
        *a != self.goal && *b != self.goal && self.world.check_motion(a, b)
    }
    fn motion_clearance(&self, a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
        self.world.motion_clearance(a, b)
    }
}

#[test]
fn a_goal_no_edge_reaches_gives_an_approximate_solution_within_the_goal_radius() {
    let ws = Aabb::new(Vector3::zeros(), Vector3::repeat(1.0));
    let goal = Vector3::new(0.8, 0.8, 0.8);
    let checker = SealedGoal {
        world: SphereWorld::new(ws, vec![], 0.0, 0.0),
        goal,
    };
    let problem = ProblemDefinition::new(Vector3::new(0.1, 0.1, 0.1), goal, 0.05);
    let cfg = PlannerSettings {
        algorithm: PlannerAlgorithm::RrtStar,
        goal_bias: 0.2,
        ..Default::default()
    };
    let mut planner = RrtStar::new(
        StateSpace::new(ws, Vector3::zeros()),
        checker,
        problem,
        cfg.clone(),
    );
    let status = planner.solve(&Termination::Iterations(3000));
    assert_eq!(status, PlannerStatus::ApproximateSolution);
    assert_eq!(status.name(), "approximate_solution");
    let path = planner.solution().expect("the approximate path");
    assert_eq!(path.waypoints[0], Vector3::new(0.1, 0.1, 0.1));
    let end = *path.waypoints.last().unwrap();
    assert!(end != goal && (end - goal).norm() < 0.05, "ends at {end:?}");
    // Every edge of it is one the checker accepts.
    assert!(
        path.waypoints
            .windows(2)
            .all(|e| planner.checker().check_motion(&e[0], &e[1]))
    );
}

#[test]
fn the_rewire_factor_scales_the_rrt_star_neighbourhood() {
    // γ is proportional to the rewiring factor, so is the radius below `range`.
    let ws = Aabb::new(Vector3::zeros(), Vector3::repeat(1.0));
    let radius = |f: f64, n: usize| {
        let settings = PlannerSettings {
            rewire_factor: f,
            ..PlannerSettings::default().with_range(10.0)
        };
        let planner = RrtStar::new(
            StateSpace::new(ws, Vector3::zeros()),
            SphereWorld::new(ws, vec![], 0.0, 0.0),
            ProblemDefinition::new(Vector3::repeat(0.1), Vector3::repeat(0.9), 0.02),
            settings,
        );
        planner.rrt_star_radius(n)
    };
    for n in [10, 1000] {
        assert!((radius(2.2, n) / radius(1.1, n) - 2.0).abs() < 1e-12);
    }
    // By hand for the unit cube: γ = 1.1·(2·(4/3)·1/(4π/3))^(1/3) and n = 1000.
    let gamma = 1.1 * (2.0 * (4.0 / 3.0) / (4.0 * std::f64::consts::PI / 3.0)).powf(1.0 / 3.0);
    let expected = gamma * ((1000f64).ln() / 1000.0).powf(1.0 / 3.0);
    assert!((radius(1.1, 1000) - expected).abs() < 1e-12);
}

#[test]
fn s4_taut_passes_keep_to_their_query_budget() {
    // Counted, not timed: the clearance queries of the default pull of each of S4's seeds
    // 1–21 (its raw path from the fixture's planner, a fresh checker). Measured 533 243 in
    // all; 601 441 before the barrier iterations stopped at their cycles (the far set —
    // waypoints provably 0.1 m above their bounds carry no barrier term — had made a
    // waypoint pass in and out of it every step, or an escape from a saddle lead back to
    // it, up to the cap of 100 Newton steps) and before the continuation's middle weight
    // (τ = 10⁻³) went.
    let (scene, cfg) = fixture("s4_clutter.json");
    let mut queries = 0;
    for seed in 1..=21 {
        let raw = solved(&scene, &cfg, seed).solution().unwrap();
        let checker = CdprChecker::from_scene(&scene, cfg.x_lower()).unwrap();
        let taut = raw.pull_taut(&checker, &TautSettings::default());
        verify(&scene, &cfg, &taut);
        queries += checker.counts().clearance;
    }
    assert!(queries <= 560_000, "{queries} clearance queries");
}
