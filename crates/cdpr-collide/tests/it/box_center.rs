//! `robot.platform.box_center`: the platform box moved off the platform frame's origin.
//! Above a wide slab, the clearance of the box at any orientation `R` grows by exactly the
//! world height of its centre, `(R·c)_z` (shrinks for a centre below the origin); the cable–platform interference and the swept
//! body move with the box.

use cdpr_collide::{Collider, SweepOptions};
use cdpr_model::{Pose, Scene};
use nalgebra::Vector3;
use proptest::prelude::*;

/// A 0.2 × 0.2 × 0.1 m platform box centred at `center`, above a 100 × 100 m slab whose
/// top face is the plane z = −1.
fn scene(center: [f64; 3]) -> Scene {
    let cable = |x: f64, y: f64| {
        format!(r#"{{"anchor": [{x}, {y}, 3], "attachment": [0, 0, 0], "t_min": 1, "t_max": 100}}"#)
    };
    Scene::from_json_str(&format!(
        r#"{{"robot": {{"name": "offset box", "motion": "spatial6",
            "platform": {{"mass": 1, "box": [0.2, 0.2, 0.1], "box_center": {center:?}}},
            "cables": [{}, {}, {}, {}, {}, {}]}},
          "obstacles": [{{"box": {{"center": [0, 0, -1.5], "half_extents": [50, 50, 0.5]}}}}]}}"#,
        cable(-2.0, -2.0),
        cable(2.0, -2.0),
        cable(2.0, 2.0),
        cable(-2.0, 2.0),
        cable(0.0, -2.5),
        cable(0.0, 2.5),
    ))
    .unwrap()
}

fn clearance(center: [f64; 3], pose: &Pose) -> f64 {
    let collider = Collider::from_scene(&scene(center)).unwrap();
    collider.platform(pose).unwrap().unwrap().distance()
}

#[test]
fn a_centre_below_the_origin_brings_the_box_nearer_by_its_offset() {
    let pose = Pose::from_array([0.3, -0.2, 0.0, 0.0, 0.0, 0.0]);
    // The box's bottom face at z = −0.05, 0.95 m above the slab; 0.1 m lower, 0.85.
    assert!((clearance([0.0; 3], &pose) - 0.95).abs() < 1e-12);
    assert!((clearance([0.0, 0.0, -0.1], &pose) - 0.85).abs() < 1e-12);
    // Sideways over a wide slab: no change.
    assert!((clearance([0.25, -0.4, 0.0], &pose) - 0.95).abs() < 1e-12);
    // Rolled a quarter turn about x, the frame's y axis points up: +0.1 m along it lifts
    // the box (whose half height is now 0.1 m) to 1.0 m above the slab.
    let rolled = Pose::from_array([0.3, -0.2, 0.0, std::f64::consts::FRAC_PI_2, 0.0, 0.0]);
    assert!((clearance([0.0, 0.1, 0.0], &rolled) - 1.0).abs() < 1e-12);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// At any orientation and any centre, the clearance is the centred box's plus the
    /// world height `(R·c)_z` of the centre.
    #[test]
    fn the_clearance_moves_by_the_centre_s_world_height(
        euler in prop::array::uniform3(-3.2f64..3.2),
        c in prop::array::uniform3(-0.3f64..0.3),
    ) {
        let pose = Pose::from_array([0.1, 0.2, 0.0, euler[0], euler[1], euler[2]]);
        let lift = (pose.rotation() * Vector3::from(c)).z;
        let expected = clearance([0.0; 3], &pose) + lift;
        let got = clearance(c, &pose);
        prop_assert!((got - expected).abs() < 1e-9, "{got} vs {expected}");
    }
}

#[test]
fn the_swept_body_and_the_interference_follow_the_box() {
    let center = [0.0, 0.0, -0.3];
    let collider = Collider::from_scene(&scene(center)).unwrap();
    // A translation straight down by 0.2 m: the lowest face ends 0.45 m above the slab.
    let (a, b) = (
        Pose::from_array([0.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
        Pose::from_array([0.0, 0.0, -0.2, 0.0, 0.0, 0.0]),
    );
    let swept = collider
        .platform
        .swept(&a, &b, &SweepOptions::default())
        .unwrap();
    assert!(swept.is_exact());
    let near = collider.platform_motion(&a, &b).unwrap().unwrap();
    assert!(
        (near.distance() - 0.45).abs() < 1e-12,
        "{}",
        near.distance()
    );
    // A cable from the frame's origin straight up misses the lowered box; one from the
    // box's top centre straight down runs through its whole height, 0.1 m.
    let p = &collider.platform;
    let up = cdpr_collide::cable::platform_interference(
        p,
        &a,
        &Vector3::new(0.0, 0.0, 3.0),
        &Vector3::zeros(),
    );
    assert_eq!(up.unwrap(), 0.0);
    let top = Vector3::new(0.0, 0.0, -0.25);
    let down =
        cdpr_collide::cable::platform_interference(p, &a, &Vector3::new(0.0, 0.0, -3.0), &top);
    assert!((down.unwrap() - 0.1).abs() < 1e-8);
}
