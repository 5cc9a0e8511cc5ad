//! The fixed-size hot paths allocate nothing: the test binary's global allocator
//! (`assert_no_alloc`'s, installed in `main.rs`) counts the allocator calls made on this
//! test's own thread, so the other tests running beside it do not count, while it watches the S2 robot (8 cables, 6-DOF) at its analysis pose and at a
//! batch of nearby poses. The calls counted are the ones the criterion rows
//! `tension/s2/full_distribution_clip_centroid` ([`centroid_tensions_at_pose`]) and
//! `tension/s2/feasibility` ([`is_feasible_at_pose`]) time, plus the wrench columns.

use crate::allocator_calls;
use cdpr_model::{Pose, Scene};
use cdpr_tension::{
    Method, Policy, TensionProblem, centroid_tensions_at_pose, is_feasible_at_pose,
    is_wrench_feasible,
};

#[test]
fn the_centroid_distribution_feasibility_and_the_wrench_columns_allocate_nothing() {
    let scene =
        Scene::from_json_str(include_str!("../../../../fixtures/s2_ipanema1.json")).unwrap();
    let (robot, load) = (&scene.robot, &scene.load);
    let pose = scene.default_pose().unwrap();
    let arr = pose.to_array();
    let poses: Vec<Pose> = (0..20)
        .map(|k| {
            let d = 0.01 * (k as f64 - 10.0);
            Pose::from_array([
                arr[0] + d,
                arr[1] - 0.5 * d,
                arr[2] + 0.3 * d,
                arr[3],
                arr[4],
                arr[5],
            ])
        })
        .collect();
    // The reference answers, computed (with allocation) outside the region.
    let expected: Vec<bool> = poses
        .iter()
        .map(|p| is_wrench_feasible(robot, p, robot.external_wrench(p, load).as_slice()).unwrap())
        .collect();
    assert!(
        expected.iter().all(|&f| f),
        "the test wants poses on the closed-form path"
    );
    let expected_tensions: Vec<Vec<f64>> = poses
        .iter()
        .map(|p| {
            let d = TensionProblem::at_pose(robot, p, load)
                .unwrap()
                .distribute(Method::Clip, Some(Policy::Centroid))
                .unwrap();
            d.tensions.expect("feasible").as_slice().to_vec()
        })
        .collect();
    let mut j = robot.wrench_matrix(&pose).unwrap();
    let mut sum = 0.0;
    let mut answers = [false; 20];
    let mut tensions = [[0.0; 8]; 20];

    // (Re)allocations and frees on this thread while the hot paths run.
    let calls = allocator_calls(|| {
        for ((a, t), p) in answers.iter_mut().zip(&mut tensions).zip(&poses) {
            *a = is_feasible_at_pose(robot, p, load).unwrap();
            centroid_tensions_at_pose(robot, p, load, t)
                .unwrap()
                .expect("feasible");
            robot
                .for_each_wrench_column(p, |_, col| sum += col[0])
                .unwrap();
            robot.fill_wrench_matrix(p, &mut j).unwrap();
        }
    });

    assert_eq!(answers.as_slice(), expected.as_slice());
    for (t, e) in tensions.iter().zip(&expected_tensions) {
        assert_eq!(t.as_slice(), e.as_slice());
    }
    assert_eq!(j, robot.wrench_matrix(poses.last().unwrap()).unwrap());
    assert!(sum.is_finite());
    // The counter does count: building J as a matrix allocates.
    let mut built = None;
    assert!(allocator_calls(|| built = Some(robot.wrench_matrix(&pose).unwrap())) > 0);
    assert_eq!(built.unwrap().cable_count(), 8);
    assert_eq!(calls, 0, "the hot path made {calls} allocator calls");
}
