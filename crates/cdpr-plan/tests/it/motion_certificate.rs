//! The motion certificate `ObstacleSet::surely_closer_along`, as `CdprChecker::check_motion`
//! asks it before the swept hull: wherever it rejects a motion on S3 (the cylinder) and
//! S4 (30 boxes), the swept body's exact least clearance (`motion_clearance`, which does
//! not ask the certificate) is below `x_lower` — so a rejection is never wrong — and it
//! does reject the chords that cut through the cylinder, deep or 5 mm into the band.

use cdpr_model::Scene;
use cdpr_model::scene::read_file;
use cdpr_plan::{CdprChecker, MotionValidator, StateValidityChecker};
use nalgebra::Vector3;
use proptest::prelude::*;

fn checker(name: &str) -> CdprChecker {
    let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures")
        .join(name);
    let scene = Scene::from_json_str(&read_file(&file).unwrap()).unwrap();
    CdprChecker::from_scene(&scene, 0.01).unwrap()
}

/// Whether the certificate rejects the platform's motion `a → b`.
fn certified(c: &CdprChecker, a: &Vector3<f64>, b: &Vector3<f64>) -> bool {
    let platform = &c.collider().platform;
    let rotation = c.space().pose(a).rotation();
    let centre = rotation * platform.center();
    let half = platform.half_extents().unwrap();
    c.collider().obstacles.surely_closer_along(
        &(a + centre),
        &(b + centre),
        &rotation,
        &half,
        c.min_clearance(),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn a_certified_rejection_is_a_motion_too_close(
        s4 in any::<bool>(),
        a in (0.1..1.9f64, 0.1..1.4f64, 0.1..1.7f64),
        b in (0.1..1.9f64, 0.1..1.4f64, 0.1..1.7f64),
    ) {
        let c = checker(if s4 { "s4_clutter.json" } else { "s3_blocked.json" });
        let (a, b) = (Vector3::new(a.0, a.1, a.2), Vector3::new(b.0, b.1, b.2));
        if certified(&c, &a, &b) {
            prop_assert!(c.motion_clearance(&a, &b) < c.min_clearance());
            prop_assert!(!c.check_motion(&a, &b));
        }
    }
}

#[test]
fn chords_through_the_cylinder_are_certified() {
    // S3: the cylinder's axis runs along x at (y, z) = (0.75, 0.5), radius 0.25. Chords
    // from above to below it at every x across its length cut through it.
    let c = checker("s3_blocked.json");
    let mut through = 0;
    let mut sure = 0;
    for i in 0..=20 {
        let x = 0.55 + 0.045 * f64::from(i);
        for dy in [-0.1, 0.0, 0.1] {
            let (a, b) = (
                Vector3::new(x, 0.75 + dy, 0.1),
                Vector3::new(x, 0.75 - dy, 0.95),
            );
            assert!(c.motion_clearance(&a, &b) < 0.0);
            through += 1;
            sure += usize::from(certified(&c, &a, &b));
        }
    }
    assert_eq!(sure, through, "{sure} of {through} certified");
    // Sliding under it with the box's top face 5 mm from it (less than x_lower = 0.01):
    // certified; 0.1 m below it: not.
    let (a, b) = (Vector3::new(1.0, 0.2, 0.805), Vector3::new(1.0, 1.3, 0.805));
    assert!((c.motion_clearance(&a, &b) - 0.005).abs() < 1e-9);
    assert!(certified(&c, &a, &b));
    let (a, b) = (Vector3::new(1.0, 0.2, 0.9), Vector3::new(1.0, 1.3, 0.9));
    assert!(c.motion_clearance(&a, &b) > 0.05 && !certified(&c, &a, &b));
}
