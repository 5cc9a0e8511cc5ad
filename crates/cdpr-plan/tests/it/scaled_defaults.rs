//! The planner's lengths that a scene leaves out scale with its workspace: `step =
//! 0.0075·L` and `neighbour_radius = 0.025·L`, `L` the workspace's diagonal. S1 scaled
//! ten times (robot, obstacle, workspace, task and the scene's own planner lengths, and
//! the potential field's gains by their units: the attraction `η·ρ` wants `η` in 1/m,
//! the repulsion `k/ρ³` wants `k` in m³) plans with ten times the defaults and finds the
//! same tree, ten times larger.

use cdpr_model::Scene;
use cdpr_model::scene::parse_section;
use cdpr_plan::settings::{NEIGHBOUR_SHARE, STEP_SHARE};
use cdpr_plan::{PlanReport, PlannerSettings, PlannerStatus, plan_scene};
use serde_json::{Value, json};

/// Keys whose numbers are not lengths (every other number in S1 is metres).
const NOT_LENGTHS: &[&str] = &[
    "gravity",
    "mass",
    "t_min",
    "t_max",
    "ea",
    "euler_deg",
    "force",
    "moment",
    "seed",
    "max_iterations",
    "particles",
    "iterations",
    "uniform_share",
    "goal_bias",
    "rewire_factor",
    "time_limit",
];

/// Every length in `v` times `factor`, and the field's gains `eta` (1/m) and `k` (m³) by
/// the powers of their units.
fn scale(v: &mut Value, factor: f64) {
    match v {
        Value::Number(n) => *v = json!(n.as_f64().unwrap() * factor),
        Value::Array(a) => a.iter_mut().for_each(|x| scale(x, factor)),
        Value::Object(o) => {
            for (key, x) in o.iter_mut() {
                match key.as_str() {
                    "eta" => scale(x, 1.0 / factor),
                    "k" => scale(x, factor.powi(3)),
                    key if NOT_LENGTHS.contains(&key) => {}
                    _ => scale(x, factor),
                }
            }
        }
        _ => {}
    }
}

/// S1 without its `step` and `neighbour_radius`, every length times `factor`; planned.
fn plan_s1(factor: f64) -> (Scene, PlanReport) {
    let mut v: Value =
        serde_json::from_str(include_str!("../../../../fixtures/s1_paper.json")).unwrap();
    let planner = v["planner"].as_object_mut().unwrap();
    planner.remove("step").unwrap();
    planner.remove("neighbour_radius").unwrap();
    v.as_object_mut().unwrap().remove("reconfig");
    scale(&mut v, factor);
    let text = v.to_string();
    let scene = Scene::from_json_str(&text).unwrap();
    let settings: PlannerSettings = parse_section(&text, "planner").unwrap().unwrap();
    assert_eq!((settings.step, settings.neighbour_radius), (None, None));
    let report = plan_scene(&scene, &settings).unwrap();
    (scene, report)
}

fn diagonal(scene: &Scene) -> f64 {
    let ws = scene.workspace.unwrap();
    (ws.max - ws.min).norm()
}

#[test]
fn a_scene_ten_times_larger_plans_with_ten_times_the_default_lengths() {
    let (small, a) = plan_s1(1.0);
    let (large, b) = plan_s1(10.0);
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * y.abs();
    for (scene, r) in [(&small, &a), (&large, &b)] {
        let l = diagonal(scene);
        assert_eq!(r.settings.step, Some(STEP_SHARE * l));
        assert_eq!(r.settings.neighbour_radius, Some(NEIGHBOUR_SHARE * l));
        assert_eq!(r.status, PlannerStatus::ExactSolution);
    }
    // S1's frame: a 2 × 1.5 × 1.8 m workspace, L = 3.08 m, so a 23 mm step.
    assert!(close(a.settings.step.unwrap(), 0.0075 * 9.49f64.sqrt()));
    assert!(close(
        b.settings.step.unwrap(),
        10.0 * a.settings.step.unwrap()
    ));
    assert!(close(
        b.settings.neighbour_radius.unwrap(),
        10.0 * a.settings.neighbour_radius.unwrap()
    ));
    // The same search, ten times larger: as many iterations and nodes, a raw path ten
    // times as long (its waypoints may differ where collinear nodes tie as parents), and
    // the same shortcut path, ten times as far from the origin.
    assert_eq!(
        (a.stats.iterations, a.stats.tree_size),
        (b.stats.iterations, b.stats.tree_size)
    );
    assert!(close(b.cost.unwrap(), 10.0 * a.cost.unwrap()));
    let (pa, pb) = (a.path.unwrap(), b.path.unwrap());
    assert_eq!(pa.len(), pb.len());
    for (p, q) in pa.waypoints.iter().zip(&pb.waypoints) {
        assert!((p * 10.0 - q).norm() < 1e-9, "{p} × 10 vs {q}");
    }
}

#[test]
fn lengths_the_scene_gives_are_kept() {
    let scene = Scene::from_json_str(include_str!("../../../../fixtures/s1_paper.json")).unwrap();
    let text = include_str!("../../../../fixtures/s1_paper.json");
    let settings: PlannerSettings = parse_section(text, "planner").unwrap().unwrap();
    assert_eq!(
        (settings.step, settings.neighbour_radius),
        (Some(0.015), Some(0.05))
    );
    let report = plan_scene(&scene, &settings).unwrap();
    assert_eq!(
        (report.settings.step, report.settings.neighbour_radius),
        (Some(0.015), Some(0.05))
    );
    // range, left out, is 0.2·L as before.
    assert_eq!(report.settings.range, Some(0.2 * diagonal(&scene)));
}
