//! The external wrench as a function of the motion state: at rest it is the static wrench
//! of the pose, bit for bit, on every fixture and each of its poses; a moving state is
//! refused until the dynamics fills in its inertial wrench.

use cdpr_model::{Acceleration, Load, ModelError, MotionState, Pose, Scene, Twist};
use nalgebra::Vector3;
use std::path::PathBuf;

/// Every scene file under `fixtures/` and `fixtures/caspr/`.
fn fixtures() -> Vec<PathBuf> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures");
    let mut files: Vec<PathBuf> = [root.clone(), root.join("caspr")]
        .iter()
        .flat_map(|d| std::fs::read_dir(d).unwrap().map(|e| e.unwrap().path()))
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    files.sort();
    files
}

/// The scene's poses: its named poses, its task's start and goal, and a tilted copy of
/// each (for the patterns whose orientation is free).
fn poses(scene: &Scene) -> Vec<Pose> {
    let mut poses: Vec<Pose> = scene.poses.iter().map(|p| p.pose()).collect();
    if let Some(task) = &scene.task {
        poses.extend([task.start_pose(), task.goal_pose()]);
    }
    let tilted: Vec<Pose> = poses
        .iter()
        .map(|p| Pose::new(p.position, p.euler + Vector3::new(0.05, -0.04, 0.03)))
        .collect();
    poses.extend(tilted);
    poses
}

fn bits(w: &[f64]) -> Vec<u64> {
    w.iter().map(|v| v.to_bits()).collect()
}

#[test]
fn at_rest_the_external_wrench_is_the_static_one_bit_for_bit_on_every_fixture() {
    let files = fixtures();
    assert!(files.len() >= 10, "{files:?}");
    let loads = |scene: &Scene| {
        [
            scene.load,
            Load::default(),
            Load {
                force: Vector3::new(300.0, -20.0, 5.5),
                moment: Vector3::new(1.0, 2.0, -3.0),
            },
        ]
    };
    let mut checked = 0;
    for file in &files {
        let scene = Scene::from_file(file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        let robot = &scene.robot;
        for pose in poses(&scene) {
            for load in loads(&scene) {
                let state = MotionState::at_rest(pose);
                let at = robot.spatial_external_wrench_at(&state, &load).unwrap();
                let spatial = robot.spatial_external_wrench(&pose, &load);
                assert_eq!(bits(&at), bits(&spatial), "{} at {pose}", file.display());
                let fused = robot
                    .for_each_wrench_column_with_external_wrench(&pose, &load, |_, _| {})
                    .unwrap();
                assert_eq!(bits(&fused), bits(&spatial), "{} at {pose}", file.display());
                let rows = robot.external_wrench_at(&state, &load).unwrap();
                let statics = robot.external_wrench(&pose, &load);
                assert_eq!(
                    bits(rows.as_slice()),
                    bits(statics.as_slice()),
                    "{}",
                    file.display()
                );
                // And the formula, recomputed here: (m·g + f, (R·c) × m·g + μ).
                let weight = robot.gravity * robot.platform.mass;
                let lever = pose.rotation() * robot.platform.com;
                let (f, mu) = (weight + load.force, lever.cross(&weight) + load.moment);
                let by_hand = [f.x, f.y, f.z, mu.x, mu.y, mu.z];
                assert_eq!(bits(&spatial), bits(&by_hand), "{}", file.display());
                checked += 1;
            }
        }
    }
    assert!(checked >= 3 * 2 * files.len(), "{checked}");
}

#[test]
fn a_moving_state_is_refused_until_the_dynamics_is_modelled() {
    let scene = Scene::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
    let pose = scene.default_pose().unwrap();
    for state in [
        MotionState::new(
            pose,
            Twist::new(Vector3::x(), Vector3::zeros()),
            Acceleration::zero(),
        ),
        MotionState::new(
            pose,
            Twist::zero(),
            Acceleration::new(Vector3::zeros(), Vector3::z()),
        ),
    ] {
        let e = scene
            .robot
            .external_wrench_at(&state, &scene.load)
            .unwrap_err();
        assert!(matches!(e, ModelError::NotAtRest { .. }), "{e}");
    }
    let mut nan = MotionState::at_rest(pose);
    nan.twist.angular.y = f64::NAN;
    let e = scene
        .robot
        .external_wrench_at(&nan, &scene.load)
        .unwrap_err();
    assert!(
        matches!(&e, ModelError::NonFinite { path, .. } if path == "state.twist.angular[1]"),
        "{e}"
    );
    // −0 is at rest.
    let signed = MotionState::new(
        pose,
        Twist::new(Vector3::new(-0.0, 0.0, 0.0), Vector3::zeros()),
        Acceleration::zero(),
    );
    assert!(signed.is_at_rest());
}
