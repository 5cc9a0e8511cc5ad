//! The trigger walk on S1: every segment it reports is re-verified independently of the
//! walk — cables sampled densely along the motion (static segment distances, not the
//! swept triangles the walk used), the anchors' own moves sampled likewise, tensions
//! recomputed from the reported anchors — and the failures name what cannot be met.

use cdpr_collide::{Collider, cable};
use cdpr_model::scene::{parse_section, read_file};
use cdpr_model::{Pose, Robot, Scene};
use cdpr_plan::PlannerSettings;
use cdpr_reconfig::problem::least_bound_violation;
use cdpr_reconfig::{Constraint, Context, Mode, ReconfigError, ReconfigSettings, Walk};
use cdpr_tension::TensionProblem;
use nalgebra::{DVector, Vector3};
use proptest::prelude::*;
use std::path::PathBuf;

/// A fixture's robot and world with its `planner` and `reconfig` sections (each read as
/// `cdpr_scene::SceneFile` reads them; that crate sits above this one).
#[derive(Debug, Clone)]
struct Fixture {
    scene: Scene,
    planner: PlannerSettings,
    reconfig: ReconfigSettings,
}

impl std::ops::Deref for Fixture {
    type Target = Scene;
    fn deref(&self) -> &Scene {
        &self.scene
    }
}

impl std::ops::DerefMut for Fixture {
    fn deref_mut(&mut self) -> &mut Scene {
        &mut self.scene
    }
}

fn fixture(name: &str) -> Fixture {
    let file = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures")
        .join(name);
    let text = read_file(&file).unwrap();
    Fixture {
        scene: Scene::from_json_str(&text).unwrap(),
        planner: parse_section(&text, "planner").unwrap().unwrap_or_default(),
        reconfig: parse_section(&text, "reconfig")
            .unwrap()
            .unwrap_or_default(),
    }
}

/// The whole pipeline on a fixture with its own settings, but for a time limit (the
/// run's whole budget) that a debug build on a loaded machine does not reach: these
/// fixtures' planners stop at their iteration count, not at the clock.
fn run_scene(f: &Fixture, mode: Mode) -> Result<cdpr_reconfig::Run, cdpr_reconfig::RunError> {
    assert!(!f.planner.anytime);
    let planner = PlannerSettings {
        time_limit: 3600.0,
        ..f.planner.clone()
    };
    cdpr_reconfig::run_scene(&f.scene, &planner, &f.reconfig, mode)
}

/// A polyline through `corners`, cut into pieces no longer than `step`.
fn discretise(corners: &[Vector3<f64>], step: f64) -> Vec<Pose> {
    let mut path = vec![Pose::from_position(corners[0])];
    for w in corners.windows(2) {
        let n = ((w[1] - w[0]).norm() / step).ceil().max(1.0) as usize;
        for s in 1..=n {
            path.push(Pose::from_position(
                w[0] + (w[1] - w[0]) * (s as f64 / n as f64),
            ));
        }
    }
    path
}

/// S1 with the moved goal, approached from above on the cylinder's +y side.
fn descent(scene: &Fixture) -> Vec<Pose> {
    let goal = scene.task.as_ref().unwrap().goal;
    discretise(
        &[Vector3::new(1.4, 1.2, 0.15), goal],
        scene.reconfig.segment_length,
    )
}

fn run(scene: &Fixture, path: &[Pose], mode: Mode) -> Result<Walk, ReconfigError> {
    let collider = Collider::from_scene(scene).unwrap();
    Context {
        robot: &scene.robot,
        collider: &collider,
        load: &scene.load,
        config: &scene.reconfig,
        mode,
    }
    .walk(path)
}

fn anchors(robot: &Robot, a: &[[f64; 3]]) -> Robot {
    let v: Vec<Vector3<f64>> = a.iter().map(|p| Vector3::new(p[0], p[1], p[2])).collect();
    robot.with_anchors(&v).unwrap()
}

/// The least distance of each cable's segment to the obstacles, the platform sampled at
/// `steps + 1` points from `from` to `to`.
fn sampled_cable_clearance(
    c: &Collider,
    robot: &Robot,
    from: &Pose,
    to: &Pose,
    steps: usize,
) -> Vec<f64> {
    let mut best = vec![f64::INFINITY; robot.cables.len()];
    for s in 0..=steps {
        let f = s as f64 / steps as f64;
        let pose = Pose::new(
            from.position.lerp(&to.position, f),
            from.euler.lerp(&to.euler, f),
        );
        for (i, b) in best.iter_mut().enumerate() {
            let body = cable::segment(robot, i, &pose).unwrap();
            if let Some(n) = c.obstacles.nearest(&body) {
                *b = b.min(n.distance());
            }
        }
    }
    best
}

/// Re-verifies a walk as docs/conventions.md, "Reconfiguration" and issue 6 ask, without the walk's own machinery.
fn verify(scene: &Fixture, path: &[Pose], walk: &Walk) {
    let collider = Collider::from_scene(scene).unwrap();
    let config = &scene.reconfig;
    let d_min = config.d_min;
    let reach = scene.robot.reach.as_ref().unwrap();
    let mut previous: Vec<[f64; 3]> = scene
        .robot
        .cables
        .iter()
        .map(|c| [c.anchor.x, c.anchor.y, c.anchor.z])
        .collect();
    assert_eq!(walk.segments.len(), path.len() - 1);
    for seg in &walk.segments {
        let k = seg.index;
        let robot = anchors(&scene.robot, &seg.anchors);
        // Anchors inside their boxes.
        for (i, a) in seg.anchors.iter().enumerate() {
            assert!(
                reach[i].contains(&Vector3::new(a[0], a[1], a[2]), 1e-12),
                "segment {k}: anchor {} outside its box",
                i + 1
            );
        }
        // Each cable, sampled every 1/200 of the motion, keeps D_min.
        for (i, d) in sampled_cable_clearance(&collider, &robot, &path[k], &path[k + 1], 200)
            .iter()
            .enumerate()
        {
            assert!(
                *d >= d_min - 1e-9,
                "segment {k}: cable {} comes to {d} m",
                i + 1
            );
        }
        // The anchors' own moves, with the platform at point k.
        if seg.reconfigured {
            let old = anchors(&scene.robot, &previous);
            for s in 0..=200 {
                let f = s as f64 / 200.0;
                let mid: Vec<[f64; 3]> = previous
                    .iter()
                    .zip(&seg.anchors)
                    .map(|(a, b)| {
                        [
                            a[0] + f * (b[0] - a[0]),
                            a[1] + f * (b[1] - a[1]),
                            a[2] + f * (b[2] - a[2]),
                        ]
                    })
                    .collect();
                let moving = anchors(&old, &mid);
                for i in 0..moving.cables.len() {
                    let body = cable::segment(&moving, i, &path[k]).unwrap();
                    let d = collider.obstacles.nearest(&body).unwrap().distance();
                    assert!(
                        d >= d_min - 1e-9,
                        "segment {k}: cable {} meets {d} m while its anchor moves",
                        i + 1
                    );
                }
            }
        } else {
            assert_eq!(
                seg.anchors, previous,
                "segment {k}: anchors moved without a reconfiguration"
            );
        }
        // Tensions from the reported anchors balance the wrench within the bounds.
        let t = DVector::from_column_slice(&seg.tensions);
        let to = &path[k + 1];
        let j = robot.wrench_matrix(to).unwrap();
        let w = robot.external_wrench(to, &scene.load);
        let residual = (j.apply(&t).unwrap() + &w).norm();
        let t_max = robot.t_max().max();
        assert!(
            residual <= 1e-9 * (w.norm() + t_max),
            "segment {k}: residual {residual}"
        );
        for (i, c) in robot.cables.iter().enumerate() {
            assert!(
                t[i] >= c.t_min - 1e-9 && t[i] <= c.t_max + 1e-9,
                "segment {k}: t{} = {}",
                i + 1,
                t[i]
            );
        }
        previous = seg.anchors.clone();
    }
}

#[test]
fn initial_anchors_break_d_min_for_cable_1_at_the_goal() {
    // On this descent only cable 1 breaks D_min (it touches the cylinder, −0.001 m);
    // cable 2 stays 0.07 m away. the S1 finding, docs/conventions.md's −0.18 m / 0.008 m are not at the goal pose.
    let scene = fixture("s1_reconfigurable.json");
    let collider = Collider::from_scene(&scene).unwrap();
    let path = descent(&scene);
    let n = path.len();
    let d = collider
        .cables_motion(&scene.robot, &path[n - 2], &path[n - 1])
        .unwrap();
    let d: Vec<f64> = d.iter().map(|x| x.unwrap().distance()).collect();
    let d_min = scene.reconfig.d_min;
    assert!(d[0] < 0.0, "cable 1 cuts the cylinder: {d:?}");
    assert!(
        d[1] >= d_min && d[2] >= d_min && d[3] >= d_min,
        "cables 2–4 clear: {d:?}"
    );
}

#[test]
fn the_walk_reconfigures_and_every_segment_re_verifies() {
    let scene = fixture("s1_reconfigurable.json");
    let path = descent(&scene);
    for mode in [Mode::Paper, Mode::LookAhead { horizon: 20 }] {
        let walk = run(&scene, &path, mode).unwrap();
        assert!(walk.reconfigurations >= 1, "{mode:?}: the trigger fired");
        assert_eq!(
            walk.reconfigurations,
            walk.segments.iter().filter(|s| s.reconfigured).count()
        );
        verify(&scene, &path, &walk);
        // The reported clearances are the swept triangles' own, so they bound the samples.
        for seg in &walk.segments {
            let robot = anchors(&scene.robot, &seg.anchors);
            let collider = Collider::from_scene(&scene).unwrap();
            let sampled = sampled_cable_clearance(
                &collider,
                &robot,
                &path[seg.index],
                &path[seg.index + 1],
                50,
            );
            for (r, s) in seg.cable_clearance.iter().zip(&sampled) {
                assert!(*r <= s + 1e-9);
            }
        }
    }
}

#[test]
fn the_walk_is_deterministic_on_any_thread_count() {
    let scene = fixture("s1_reconfigurable.json");
    let path = descent(&scene);
    let pool = |n| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
    };
    let one = pool(1).install(|| run(&scene, &path, Mode::Paper).unwrap());
    let two = pool(2).install(|| run(&scene, &path, Mode::Paper).unwrap());
    assert_eq!(one, two);
}

#[test]
fn the_printed_goal_is_out_of_cable_1s_reach() {
    // the S1 finding, docs/conventions.md: at x_goal = (1.4, 1.115, 1.0) every cable from anchor 1's box cuts the
    // cylinder (best clearance ≈ −0.10 m).
    let scene = fixture("s1_paper.json");
    let goal = scene.task.as_ref().unwrap().goal;
    let path = discretise(&[Vector3::new(1.4, 1.115, 1.3), goal], 0.05);
    let err = run(&scene, &path, Mode::Paper).unwrap_err();
    let ReconfigError::Unsolvable(u) = &err else {
        panic!("expected Unsolvable, got {err}");
    };
    let (segment, reachable) = (&u.segment, &u.reachable);
    assert_eq!(*segment, path.len() - 2, "named at the last segment");
    let cable1 = reachable
        .iter()
        .find(|r| {
            r.constraint
                == Constraint::CableAtPoint {
                    cable: 0,
                    point: path.len() - 1,
                }
        })
        .expect("cable 1 is named");
    assert!(
        cable1.best_clearance < -0.09 && cable1.best_clearance > -0.12,
        "{}",
        cable1.best_clearance
    );
    assert_eq!(cable1.obstacle_kind, Some("cylinder"));
    let text = err.to_string();
    assert!(
        text.contains("cable 1's reach box") && text.contains("segment"),
        "{text}"
    );
}

#[test]
fn reach_boxes_shrunk_to_points_cannot_reconfigure() {
    let mut scene = fixture("s1_reconfigurable.json");
    let fixed: Vec<_> = scene
        .robot
        .cables
        .iter()
        .map(|c| cdpr_model::Aabb::new(c.anchor, c.anchor))
        .collect();
    scene.robot.reach = Some(fixed);
    let path = descent(&scene);
    let err = run(&scene, &path, Mode::Paper).unwrap_err();
    let ReconfigError::Unsolvable(u) = &err else {
        panic!("expected Unsolvable, got {err}");
    };
    let (segment, violated) = (&u.segment, &u.violated);
    // Which segment fails is the first whose cables meet the cylinder with fixed anchors.
    let collider = Collider::from_scene(&scene).unwrap();
    let d_min = scene.reconfig.d_min;
    let first_bad = (0..path.len() - 1)
        .find(|&k| {
            collider
                .cables_motion(&scene.robot, &path[k], &path[k + 1])
                .unwrap()
                .iter()
                .any(|n| n.unwrap().distance() < d_min)
        })
        .unwrap();
    assert!(
        *segment <= first_bad,
        "failed at {segment}, first bad segment {first_bad}"
    );
    assert!(
        violated.iter().any(|m| matches!(
            m.constraint,
            Constraint::CableSweep { cable: 0 } | Constraint::CableAtPoint { cable: 0, .. }
        )),
        "{err}"
    );
}

#[test]
fn a_one_point_path_is_an_error() {
    let scene = fixture("s1_reconfigurable.json");
    let err = run(
        &scene,
        &[Pose::from_position(Vector3::new(1.0, 0.75, 1.0))],
        Mode::Paper,
    )
    .unwrap_err();
    assert_eq!(err, ReconfigError::ShortPath { points: 1 });
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// For r = 1 the least total bound violation equals a dense scan of λ.
    #[test]
    fn least_bound_violation_matches_a_dense_scan(
        x in 0.3..1.7f64, y in 0.3..1.2f64, z in 0.2..1.6f64, t_max in 2.0..40.0f64,
    ) {
        let scene = fixture("s1_reconfigurable.json");
        let pose = Pose::from_position(Vector3::new(x, y, z));
        let mut robot = scene.robot.clone();
        for c in &mut robot.cables {
            c.t_max = t_max;
        }
        let ns = TensionProblem::at_pose(&robot, &pose, &scene.load).unwrap();
        let exact = least_bound_violation(&ns);
        let total = |l: f64| -> f64 {
            (0..4).map(|i| {
                let t = ns.null_space().t_particular()[i] + ns.null_space().basis()[(i, 0)] * l;
                (ns.t_min()[i] - t).max(0.0) + (t - ns.t_max()[i]).max(0.0)
            }).sum()
        };
        let mut scan = f64::INFINITY;
        for s in -20000..=20000 {
            scan = scan.min(total(s as f64 * 0.01));
        }
        prop_assert!(exact <= scan + 1e-9, "exact {exact} above the scan {scan}");
        prop_assert!(exact >= scan - 0.01 * 4.0, "exact {exact} far below the scan {scan}");
        if ns.is_feasible() {
            prop_assert!(exact <= 1e-9, "feasible, yet violation {exact}");
        } else {
            prop_assert!(exact > 0.0, "infeasible, yet no violation");
        }
    }
}

/// The planned path of a scene, discretised as the pipeline does.
fn planned_points(scene: &Fixture) -> Vec<Pose> {
    let plan = cdpr_plan::plan_scene(scene, &scene.planner).unwrap();
    let orientation = scene.task.as_ref().unwrap().start_pose().euler;
    plan.path
        .unwrap()
        .discretise(scene.reconfig.segment_length)
        .waypoints
        .iter()
        .map(|p| Pose::new(*p, orientation))
        .collect()
}

/// The cables whose segment comes closer than D_min to an obstacle at some point of the
/// path, with the initial anchors (cable numbers from 1).
fn cables_breaking_d_min(scene: &Fixture, points: &[Pose]) -> Vec<usize> {
    let collider = Collider::from_scene(scene).unwrap();
    let d_min = scene.reconfig.d_min;
    (0..scene.robot.cables.len())
        .filter(|&i| {
            points.iter().any(|p| {
                let body = cable::segment(&scene.robot, i, p).unwrap();
                collider.obstacles.nearest(&body).unwrap().distance() < d_min
            })
        })
        .map(|i| i + 1)
        .collect()
}

#[test]
fn on_the_moved_goal_cables_1_and_2_break_d_min_with_the_initial_anchors() {
    // the S1 finding, docs/conventions.md expects cables 1 and 2 on the way to the moved goal.
    let scene = fixture("s1_reconfigurable.json");
    let points = planned_points(&scene);
    assert_eq!(cables_breaking_d_min(&scene, &points), vec![1, 2]);
    // And the pipeline then stops where the search finds no anchor in cable 1's box that
    // clears the cylinder beside its lower half (the finding s1_story.json works around).
    let err = run_scene(&scene, Mode::Paper).unwrap_err();
    assert!(err.is_no_solution(), "{err}");
    assert!(err.to_string().contains("cable 1's reach box"), "{err}");
}

#[test]
fn the_story_variant_runs_end_to_end_and_every_segment_re_verifies() {
    let scene = fixture("s1_story.json");
    let run = run_scene(&scene, Mode::LookAhead { horizon: 40 }).unwrap();
    let breaking = cables_breaking_d_min(&scene, &run.points);
    assert!(
        !breaking.is_empty(),
        "with the initial anchors some cable breaks D_min on the way"
    );
    assert!(run.walk.reconfigurations >= 1);
    verify(&scene, &run.points, &run.walk);
    // The path reaches the goal.
    let goal = scene.task.as_ref().unwrap().goal;
    assert!((run.points.last().unwrap().position - goal).norm() < 1e-12);
}

#[test]
fn paper_mode_needs_more_reconfigurations_than_look_ahead_on_the_story_variant() {
    let scene = fixture("s1_story.json");
    let paper = run_scene(&scene, Mode::Paper).unwrap();
    verify(&scene, &paper.points, &paper.walk);
    let ahead = run_scene(&scene, Mode::LookAhead { horizon: 40 }).unwrap();
    assert_eq!(paper.points, ahead.points, "the same plan");
    assert!(
        ahead.walk.reconfigurations < paper.walk.reconfigurations,
        "look-ahead {} vs paper {}",
        ahead.walk.reconfigurations,
        paper.walk.reconfigurations
    );
}
