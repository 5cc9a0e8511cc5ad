//! The orientation and total-orientation maps against per-pose evaluation, their order on
//! any thread count, and the budget.

use cdpr_model::Scene;
use cdpr_model::budget::Budget;
use cdpr_workspace::orientation::orientation_poses;
use cdpr_workspace::{
    Condition, ConditionMap, OrientationSet, PositionGrid, Scan, StaticFeasibility,
    TotalOrientation, WorkspaceError, WrenchClosure,
};
use nalgebra::Vector3;
use std::time::Duration;

fn scene() -> Scene {
    Scene::from_json_str(include_str!("../../../../fixtures/s2_ipanema1.json")).unwrap()
}

fn set() -> Vec<Vector3<f64>> {
    OrientationSet::Grid {
        min: [-0.05, 0.0, -0.01],
        max: [0.05, 0.0, 0.01],
        counts: [2, 1, 2],
    }
    .orientations("orientations")
    .unwrap()
}

#[test]
fn a_position_counts_in_the_total_orientation_map_when_every_orientation_is_feasible() {
    let scene = scene();
    let ws = scene.workspace.unwrap();
    let s = StaticFeasibility::new(&scene.robot, &scene.load);
    let total = TotalOrientation::new(&s, set());
    let grid = PositionGrid::new(ws.min, ws.max, [4, 3, 3], Vector3::zeros()).unwrap();
    let map = grid
        .map_conditions(&[&total], 1e-4, &Scan::default())
        .unwrap();
    let mut both = [0, 0];
    for (pose, v) in map.poses.iter().zip(&map.all) {
        // The orientation workspace at this position, evaluated pose by pose.
        let at = ConditionMap::over_poses(
            orientation_poses(&pose.position, &set()),
            &[&s],
            &Scan::default(),
        )
        .unwrap();
        let each: Vec<_> = at.poses.iter().map(|p| s.evaluate(p)).collect();
        assert_eq!(at.all, each);
        assert_eq!(v.feasible, each.iter().all(|e| e.feasible), "{pose}");
        let least = each.iter().map(|e| e.margin).fold(f64::INFINITY, f64::min);
        assert_eq!(v.margin, least);
        both[usize::from(v.feasible)] += 1;
        // The total-orientation map is inside the map at zero orientation.
        if v.feasible {
            assert!(
                s.evaluate(&cdpr_model::Pose::new(pose.position, Vector3::zeros()))
                    .feasible
            );
        }
    }
    assert!(
        both[0] > 0 && both[1] > 0,
        "{both:?}: the grid should reach both verdicts"
    );
}

#[test]
fn maps_are_the_same_on_one_thread_and_on_several() {
    let scene = scene();
    let ws = scene.workspace.unwrap();
    let s = StaticFeasibility::new(&scene.robot, &scene.load);
    let c = WrenchClosure::new(&scene.robot);
    let grid = PositionGrid::new(ws.min, ws.max, [9, 5, 4], Vector3::new(0.1, 0.0, 0.2)).unwrap();
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| {
                grid.map_conditions(&[&s, &c], 1e-6, &Scan::default())
                    .unwrap()
            })
    };
    assert_eq!(run(1), run(3));
}

#[test]
fn a_spent_budget_stops_the_scan_with_a_time_limit_error() {
    let scene = scene();
    let ws = scene.workspace.unwrap();
    let s = StaticFeasibility::new(&scene.robot, &scene.load);
    let grid = PositionGrid::new(ws.min, ws.max, [20, 20, 20], Vector3::zeros()).unwrap();
    let spent = Scan {
        budget: Some(Budget::new(Duration::ZERO)),
        progress: None,
    };
    let e = grid.map_conditions(&[&s], 1e-6, &spent).unwrap_err();
    assert!(matches!(e, WorkspaceError::TimeLimit { .. }));
    assert!(e.to_string().contains("time limit"), "{e}");
    // A budget that suffices changes nothing.
    let ample = Scan {
        budget: Some(Budget::new(Duration::from_secs(3600))),
        progress: None,
    };
    let small = PositionGrid::new(ws.min, ws.max, [3, 3, 3], Vector3::zeros()).unwrap();
    assert_eq!(
        small.map_conditions(&[&s], 1e-6, &ample).unwrap(),
        small.map_conditions(&[&s], 1e-6, &Scan::default()).unwrap()
    );
}
