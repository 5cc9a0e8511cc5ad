//! The static-feasibility margin allocates nothing for the fixed-size robots: the test
//! binary's global allocator (`assert_no_alloc`'s, installed in `main.rs`) counts the
//! allocator calls on this test's own thread, so the tests beside it do not count, while
//! it watches S1 (4 cables, 3-DOF, r = 1) and the IPAnema 1
//! stand-in (8 cables, 6-DOF, r = 2) over a line of poses through each workspace box,
//! feasible and infeasible ones.

use crate::allocator_calls;
use cdpr_model::{Pose, Scene};
use cdpr_workspace::{Condition, StaticFeasibility};

#[test]
fn static_margins_allocate_nothing() {
    for doc in [
        include_str!("../../../../fixtures/s1_story.json"),
        include_str!("../../../../fixtures/s2_ipanema1.json"),
    ] {
        let scene = Scene::from_json_str(doc).unwrap();
        let ws = scene.workspace.unwrap();
        // From 10 % outside the box on one side to 10 % outside on the other.
        let poses: Vec<Pose> = (0..40)
            .map(|k| {
                let s = -0.1 + 1.2 * k as f64 / 39.0;
                Pose::from_position(ws.min + (ws.max - ws.min) * s)
            })
            .collect();
        let c = StaticFeasibility::new(&scene.robot, &scene.load);
        let expected: Vec<f64> = poses.iter().map(|p| c.evaluate(p).margin).collect();
        assert!(
            expected.iter().any(|&m| m >= 0.0) && expected.iter().any(|&m| m < 0.0),
            "{}: the line wants feasible and infeasible poses: {expected:?}",
            scene.robot.name
        );
        let mut got = [0.0; 40];
        let calls = allocator_calls(|| {
            for (g, p) in got.iter_mut().zip(&poses) {
                *g = c.evaluate(p).margin;
            }
        });
        assert_eq!(got.as_slice(), expected.as_slice());
        assert_eq!(
            calls, 0,
            "{}: the margin made {calls} allocator calls",
            scene.robot.name
        );
    }
    // The counter does count.
    let mut v = Vec::new();
    assert!(allocator_calls(|| v = std::hint::black_box(Vec::<f64>::with_capacity(3))) > 0);
    assert!(v.capacity() >= 3);
}
