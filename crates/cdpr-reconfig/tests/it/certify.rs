//! The certified "none exists" on fixtures/s1_paper.json: at the printed goal no anchor in
//! cable 1's reach box keeps the cable D_min from the cylinder, with the bound proven.

use cdpr_collide::{Collider, cable};
use cdpr_model::{Pose, Scene};
use cdpr_reconfig::certify::{Certificate, CertifyOptions, certify_no_anchor};
use nalgebra::Vector3;

#[test]
fn s1_papers_cable_1_has_no_clear_anchor_at_the_goal_and_the_bound_is_proven() {
    let scene = Scene::from_json_str(include_str!("../../../../fixtures/s1_paper.json")).unwrap();
    let collider = Collider::from_scene(&scene).unwrap();
    let task = scene.task.as_ref().unwrap();
    let goal = Pose::new(task.goal, task.start_pose().euler);
    let reach = &scene.robot.reach.as_ref().unwrap()[0];
    let clearance = |a: &Vector3<f64>| {
        let mut anchors: Vec<Vector3<f64>> = scene.robot.cables.iter().map(|c| c.anchor).collect();
        anchors[0] = *a;
        let robot = scene.robot.with_anchors(&anchors).unwrap();
        let body = cable::segment(&robot, 0, &goal).unwrap();
        collider
            .obstacles
            .nearest(&body)
            .map_or(f64::INFINITY, |n| n.distance())
    };
    let d_min = 0.02;
    let c = certify_no_anchor(reach, d_min, clearance, &CertifyOptions::default()).unwrap();
    let Certificate::NoneExists { bound, best, .. } = c else {
        panic!("expected a proof, got {c}")
    };
    assert!(bound < d_min && best < 0.0, "{c}");
    assert!(c.to_string().starts_with("proven:"), "{c}");
    // Independently, a dense lattice over the box never exceeds the proven bound.
    for i in 0..=60 {
        for j in 0..=60 {
            let a = Vector3::new(
                reach.min.x + (reach.max.x - reach.min.x) * i as f64 / 60.0,
                reach.min.y + (reach.max.y - reach.min.y) * j as f64 / 60.0,
                reach.min.z,
            );
            assert!(clearance(&a) <= bound, "{a:?}: {} > {bound}", clearance(&a));
        }
    }
    // A D_min that is not positive proves nothing: refused.
    let low = certify_no_anchor(reach, -0.5, clearance, &CertifyOptions::default());
    assert!(low.is_err(), "a negative D_min is refused");
}
