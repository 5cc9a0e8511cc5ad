//! `CdprChecker::clearance_near` on S4's 30 boxes against the full query by the same
//! routine (`ObstacleSet::nearest_by` with `DistanceRoutine::PrismFirst`): the memo's
//! Lipschitz bounds only skip obstacles, never change the answer, so the two agree bit
//! for bit along random walks of small and large steps (a step past half the memo's
//! reach lists the obstacles anew); and against `clearance` (the general routine, GJK on
//! these pairs) to rounding.

use cdpr_collide::{DistanceRoutine, OrientedPlatform};
use cdpr_model::Scene;
use cdpr_model::scene::read_file;
use cdpr_plan::{CdprChecker, Clearance, NearMemo, StateValidityChecker};
use nalgebra::Vector3;
use proptest::prelude::*;

fn s4_checker() -> CdprChecker {
    let file =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/s4_clutter.json");
    let scene = Scene::from_json_str(&read_file(&file).unwrap()).unwrap();
    CdprChecker::from_scene(&scene, 0.01).unwrap()
}

/// The full query by the prism-first routine, independently of the checker's memo.
fn full(checker: &CdprChecker, p: &Vector3<f64>) -> Clearance {
    let collider = checker.collider();
    let body = OrientedPlatform::new(collider.platform, Vector3::zeros())
        .at(p)
        .unwrap();
    let n = collider
        .obstacles
        .nearest_by(&body, DistanceRoutine::PrismFirst)
        .unwrap();
    Clearance {
        distance: n.distance(),
        direction: n.separation.normal,
    }
}

/// `a` and `b` (the general routine) agree to rounding.
fn close(a: &Clearance, b: &Clearance) -> bool {
    (a.distance - b.distance).abs() <= 1e-12 && (a.direction - b.direction).norm() <= 1e-9
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn the_memo_answers_as_the_full_query_does(
        start in (0.1..1.9f64, 0.1..1.4f64, 0.1..1.7f64),
        steps in prop::collection::vec(((-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64), 0..4usize), 40),
    ) {
        let checker = s4_checker();
        let mut memo = NearMemo::default();
        let mut p = Vector3::new(start.0, start.1, start.2);
        for ((dx, dy, dz), scale) in steps {
            // Steps of 10⁻⁶ m (a curvature difference) to 0.1 m (past the memo's reach).
            p += Vector3::new(dx, dy, dz) * [1e-6, 1e-3, 1e-2, 1e-1][scale];
            let reference = full(&checker, &p);
            let near = checker.clearance_near(&p, &mut memo);
            prop_assert_eq!(reference.distance.to_bits(), near.distance.to_bits(), "at {:?}", p);
            prop_assert_eq!(reference.direction, near.direction, "at {:?}", p);
            let general = checker.clearance(&p);
            prop_assert!(close(&near, &general), "at {:?}: {:?} {:?}", p, near, general);
        }
        prop_assert!(!memo.is_empty());
    }
}

#[test]
fn the_memo_lists_only_the_obstacles_nearby() {
    // Among S4's 30 boxes a point's memo lists the few within reach; the queries near
    // it ask at most those, and answer as the full query does.
    let checker = s4_checker();
    let mut memo = NearMemo::default();
    let p = Vector3::new(1.0, 0.6, 1.0);
    let first = checker.clearance_near(&p, &mut memo);
    assert_eq!(first, full(&checker, &p));
    assert!(close(&first, &checker.clearance(&p)));
    assert!((1..10).contains(&memo.len()), "{} listed", memo.len());
    for i in 0..20 {
        let q = p + Vector3::new(1e-4, -2e-4, 1e-4) * f64::from(i);
        assert_eq!(checker.clearance_near(&q, &mut memo), full(&checker, &q));
    }
}
