//! The cable-aware checker's predicate against a brute-force search over the reach boxes.

use cdpr_collide::{Body, Collider};
use cdpr_model::{Pose, Scene};
use cdpr_plan::{CdprChecker, MotionValidator, StateValidityChecker, space_of};
use cdpr_reconfig::cable_aware::CableAwareChecker;
use nalgebra::Vector3;
use std::path::PathBuf;

fn scene() -> Scene {
    let file =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/s1_reconfigurable.json");
    Scene::from_file(&file).unwrap()
}

fn checker(scene: &Scene, required: f64) -> CableAwareChecker {
    let inner = CdprChecker::new(
        Collider::from_scene(scene).unwrap(),
        space_of(scene).unwrap(),
        0.01,
    );
    CableAwareChecker::new(inner, &scene.robot, &scene.load, required, 8, 0.01)
}

/// The best static clearance of cable `i` over a fine grid of its reach box.
fn brute_force(scene: &Scene, i: usize, p: &Vector3<f64>) -> f64 {
    let collider = Collider::from_scene(scene).unwrap();
    let b = p + Pose::from_position(*p).rotation() * scene.robot.cables[i].attachment;
    let reach = &scene.robot.reach.as_ref().unwrap()[i];
    let mut best = f64::NEG_INFINITY;
    for a in 0..=40 {
        for c in 0..=40 {
            let anchor = Vector3::new(
                reach.min.x + (reach.max.x - reach.min.x) * a as f64 / 40.0,
                reach.min.y + (reach.max.y - reach.min.y) * c as f64 / 40.0,
                reach.min.z,
            );
            let d = collider
                .obstacles
                .nearest(&Body::segment(&anchor, &b).unwrap())
                .unwrap()
                .distance();
            best = best.max(d);
        }
    }
    best
}

#[test]
fn rejects_where_no_anchor_clears_cable_1_and_accepts_the_start() {
    let scene = scene();
    let required = 0.025;
    let c = checker(&scene, required);
    // Beside the cylinder's lower half, on the way the platform-only planner takes.
    let beside = Vector3::new(1.402, 0.906, 1.016);
    assert!(
        brute_force(&scene, 0, &beside) < required,
        "brute force finds no clear anchor"
    );
    assert!(!c.cables_reachable(&beside));
    assert!(!c.is_valid(&beside));
    let start = scene.task.as_ref().unwrap().start;
    for i in 0..4 {
        assert!(brute_force(&scene, i, &start) >= required);
    }
    assert!(c.is_valid(&start));
    // A motion into the blocked region is refused even though the platform itself is clear.
    let inner = CdprChecker::new(
        Collider::from_scene(&scene).unwrap(),
        space_of(&scene).unwrap(),
        0.01,
    );
    assert!(inner.check_motion(&start, &Vector3::new(1.4, 0.95, 1.1)));
    assert!(!c.check_motion(&start, &Vector3::new(1.4, 0.95, 1.1)));
}

#[test]
fn never_accepts_what_brute_force_rejects() {
    // Over a slice of S1 at x = 1.4: whenever the checker accepts, every cable has a clear
    // anchor on the fine grid too (the checker's lattice is a subset of it, up to the
    // current anchor, which the brute force also covers at the box's corner).
    let scene = scene();
    let required = 0.02;
    let c = checker(&scene, required);
    for iy in 0..8 {
        for iz in 0..8 {
            let p = Vector3::new(1.4, 0.6 + 0.1 * iy as f64, 0.3 + 0.15 * iz as f64);
            if c.cables_reachable(&p) {
                for i in 0..4 {
                    assert!(
                        brute_force(&scene, i, &p) >= required - 1e-12,
                        "cable {} at {p:?}",
                        i + 1
                    );
                }
            }
        }
    }
}

/// The taut pass asks `clearance_near`: through the cable-aware checker, and through a
/// borrowed one, it is the inner checker's own (its memo and its prism routine), to the
/// bit, not the trait's default (`clearance`, a general routine that differs in the last
/// bits). Along a line of points, each memo following its point as the pass's do.
#[test]
fn clearance_near_is_the_inner_checkers() {
    let scene = scene();
    let aware = checker(&scene, 0.0);
    let inner = CdprChecker::new(
        Collider::from_scene(&scene).unwrap(),
        space_of(&scene).unwrap(),
        0.01,
    );
    let borrowed: &CableAwareChecker = &aware;
    let (mut m1, mut m2, mut m3) = Default::default();
    let mut differs_from_clearance = 0;
    for i in 0..200 {
        let t = f64::from(i) / 199.0;
        let p = Vector3::new(-0.4 + 0.8 * t, 0.1 - 0.2 * t, 0.2 + 0.3 * t);
        let a = aware.clearance_near(&p, &mut m1);
        let b = inner.clearance_near(&p, &mut m2);
        let c = StateValidityChecker::clearance_near(&borrowed, &p, &mut m3);
        assert_eq!(a.distance.to_bits(), b.distance.to_bits(), "{p}");
        assert_eq!(a.direction, b.direction, "{p}");
        assert_eq!(c.distance.to_bits(), b.distance.to_bits(), "{p}");
        let plain = inner.clearance(&p);
        assert!((plain.distance - b.distance).abs() <= 1e-12, "{p}");
        differs_from_clearance += usize::from(plain.distance != b.distance);
    }
    // Else the test could not tell the two routines apart.
    assert!(differs_from_clearance > 0);
}
