//! `OrientedPlatform` places the platform at a fixed orientation with the arithmetic of
//! `PlatformShape::at` and `swept`: the same bodies bit for bit, so every distance to
//! every obstacle is equal (not merely close), also for odd orientations, a box off the
//! frame's origin, a point platform and positions out of range.

use cdpr_collide::{ObstacleShape, OrientedPlatform, PlatformShape, SweepOptions};
use cdpr_model::Pose;
use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;

fn obstacles() -> Vec<ObstacleShape> {
    vec![
        ObstacleShape::cylinder(
            Vector3::new(0.5, 0.75, 0.5),
            Vector3::new(1.5, 0.75, 0.5),
            0.25,
        )
        .unwrap(),
        ObstacleShape::cuboid(
            Vector3::new(1.2, 0.4, 1.1),
            Vector3::new(0.1, 0.2, 0.15),
            *nalgebra::Rotation3::from_euler_angles(0.0, 0.0, 0.4).matrix(),
        )
        .unwrap(),
        ObstacleShape::cuboid(
            Vector3::new(0.3, 1.2, 1.4),
            Vector3::new(0.2, 0.1, 0.1),
            Matrix3::identity(),
        )
        .unwrap(),
        ObstacleShape::sphere(Vector3::new(1.0, 1.0, 0.3), 0.2).unwrap(),
    ]
}

fn shape(kind: u8, size: (f64, f64, f64), centre: (f64, f64, f64)) -> PlatformShape {
    match kind {
        0 => PlatformShape::point(),
        _ => PlatformShape::cuboid(Vector3::new(size.0, size.1, size.2))
            .unwrap()
            .centered_at(Vector3::new(centre.0, centre.1, centre.2))
            .unwrap(),
    }
}

proptest! {
    #[test]
    fn placements_and_sweeps_are_the_slow_paths_to_the_bit(
        kind in 0..3u8,
        size in (0.01..0.5f64, 0.01..0.5f64, 0.01..0.5f64),
        centre in (-0.1..0.1f64, -0.1..0.1f64, -0.1..0.1f64),
        theta in prop_oneof![
            Just((0.0, 0.0, 0.0)),
            (-3.2..3.2f64, -1.6..1.6f64, -3.2..3.2f64),
            (Just(0.0), Just(0.0), -3.2..3.2f64),
        ],
        a in (-0.5..2.5f64, -0.5..2.0f64, -0.5..2.0f64),
        b in (-0.5..2.5f64, -0.5..2.0f64, -0.5..2.0f64),
        same in any::<bool>(),
    ) {
        let shape = shape(kind, size, centre);
        let theta = Vector3::new(theta.0, theta.1, theta.2);
        let oriented = OrientedPlatform::new(shape, theta);
        let a = Vector3::new(a.0, a.1, a.2);
        let b = if same { a } else { Vector3::new(b.0, b.1, b.2) };
        let (fast, slow) = (oriented.at(&a).unwrap(), shape.at(&Pose::new(a, theta)).unwrap());
        prop_assert_eq!(fast.aabb(), slow.aabb());
        let options = SweepOptions::default();
        let fast_sweep = oriented.swept(&a, &b, &options).unwrap();
        let slow_sweep = shape.swept(&Pose::new(a, theta), &Pose::new(b, theta), &options).unwrap();
        prop_assert_eq!(fast_sweep.margin(), slow_sweep.margin());
        prop_assert_eq!(fast_sweep.pieces().len(), slow_sweep.pieces().len());
        for o in &obstacles() {
            prop_assert_eq!(o.signed_distance(&fast), o.signed_distance(&slow));
            prop_assert_eq!(fast_sweep.signed_distance(o), slow_sweep.signed_distance(o));
        }
    }
}

#[test]
fn bad_positions_get_the_slow_paths_errors() {
    let shape = PlatformShape::cuboid(Vector3::new(0.2, 0.2, 0.1)).unwrap();
    let oriented = OrientedPlatform::new(shape, Vector3::new(0.0, 0.0, 0.3));
    for p in [
        Vector3::new(f64::NAN, 0.0, 0.0),
        Vector3::new(f64::INFINITY, 0.0, 0.0),
        Vector3::new(1e300, 0.0, 0.0),
    ] {
        let slow = shape.at(&Pose::new(p, oriented.orientation()));
        let fast = oriented.at(&p);
        assert_eq!(
            fast.err().map(|e| e.to_string()),
            slow.err().map(|e| e.to_string())
        );
        let q = Vector3::new(1.0, 1.0, 1.0);
        let slow = shape.swept(
            &Pose::new(p, oriented.orientation()),
            &Pose::new(q, oriented.orientation()),
            &SweepOptions::default(),
        );
        let fast = oriented.swept(&p, &q, &SweepOptions::default());
        assert_eq!(
            fast.err().map(|e| e.to_string()),
            slow.err().map(|e| e.to_string())
        );
    }
}
