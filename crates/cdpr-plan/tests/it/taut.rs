//! `Path::pull_taut` against the closed-form shortest path around one sphere, and re-checked
//! independently of the checker it used: every millimetre of every piece, with the
//! distance computed here.

use cdpr_model::Aabb;
use cdpr_plan::{MotionValidator, Path, SphereWorld, TautSettings};
use nalgebra::Vector3;
use proptest::prelude::*;

/// The shortest path from `a` to `b` outside the ball of radius `r` about the origin,
/// when the segment `ab` passes through the ball: in the plane of `a`, `b` and the
/// centre, a tangent from each end and the arc between the tangent points.
fn around_ball(a: Vector3<f64>, b: Vector3<f64>, r: f64) -> f64 {
    let (da, db) = (a.norm(), b.norm());
    let angle = a.angle(&b);
    let arc = angle - (r / da).acos() - (r / db).acos();
    (da * da - r * r).sqrt() + (db * db - r * r).sqrt() + r * arc
}

/// The least distance from the origin to points every millimetre along the path.
fn least_distance(path: &Path) -> f64 {
    let mut least = f64::INFINITY;
    for w in path.waypoints.windows(2) {
        let n = (((w[1] - w[0]).norm() / 1e-3).ceil() as usize).max(1);
        for i in 0..=n {
            least = least.min((w[0] + (w[1] - w[0]) * (i as f64 / n as f64)).norm());
        }
    }
    least
}

/// From `a` to `b` past a ball of `radius` about the origin, with the platform's `body`
/// and `clearance`, starting from a detour over the ball (lifted by `lift`, its plane
/// tilted by `tilt`): the taut path starts and ends where the detour does, is no longer
/// than the detour's shortcut, keeps its distance (re-checked every millimetre), and is
/// within 0.1 % of the closed-form shortest path.
fn pulls_round_the_ball(
    (radius, body, clearance): (f64, f64, f64),
    a: Vector3<f64>,
    b: Vector3<f64>,
    (lift, tilt): (f64, f64),
) -> Result<(), TestCaseError> {
    let ws = Aabb::new(Vector3::repeat(-4.0), Vector3::repeat(4.0));
    let world = SphereWorld::new(ws, vec![(Vector3::zeros(), radius)], body, clearance);
    let keep = radius + body + clearance;
    // A detour over the sphere, valid by construction if its two pieces are.
    let over = Vector3::new(0.0, tilt, 1.0).normalize() * (keep + lift) * 1.5;
    let detour = Path::new(vec![a, over, b]);
    prop_assume!(world.check_motion(&a, &over) && world.check_motion(&over, &b));
    prop_assume!(!world.check_motion(&a, &b));
    let taut = detour.pull_taut(&world, &TautSettings::default());
    let shortest = around_ball(a, b, keep);
    prop_assert_eq!(taut.waypoints.first(), Some(&a));
    prop_assert_eq!(taut.waypoints.last(), Some(&b));
    prop_assert!(taut.length() <= detour.shortcut(&world).length() + 1e-12);
    // Valid, so no shorter than the shortest path; and within 0.1 % of it.
    prop_assert!(
        least_distance(&taut) >= keep - 1e-9,
        "{} < {keep}",
        least_distance(&taut)
    );
    prop_assert!(taut.length() >= shortest - 1e-9);
    prop_assert!(
        taut.length() <= shortest * 1.001,
        "{} vs {shortest}",
        taut.length()
    );
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn pulled_taut_around_a_sphere_is_the_shortest_path(
        radius in 0.2..1.0f64,
        body in 0.0..0.2f64,
        clearance in 0.0..0.05f64,
        (ax, ay, az) in (1.5..3.0f64, -0.15..0.15f64, -0.15..0.15f64),
        (bx, by, bz) in (1.5..3.0f64, -0.15..0.15f64, -0.15..0.15f64),
        lift in 0.3..1.5f64,
        tilt in -1.0..1.0f64,
    ) {
        let (a, b) = (Vector3::new(-ax, ay, az), Vector3::new(bx, by, bz));
        pulls_round_the_ball((radius, body, clearance), a, b, (lift, tilt))?;
    }
}

/// A detour over the top when the shortest path passes below (`a` and `b` a little under
/// the centre, nearly opposite): the path must turn half-way round the line `ab`, and a
/// path wrapped over the top is a saddle of the length. Newton's step with the ball's
/// curvature headed for the saddle and stopped there, 3.65 % long, until an indefinite
/// Hessian fell back to Gauss–Newton (found by the property test above, 1 case in about
/// 3000).
#[test]
fn a_detour_over_the_far_side_comes_round() {
    let a = Vector3::new(
        -1.5290138960958104,
        -0.13428440513515078,
        -0.05707873466320538,
    );
    let b = Vector3::new(1.7576239918800018, 0.07842570631135959, -0.1439905695559261);
    let sizes = (0.3674464992952711, 0.10203121996930987, 0.0190540483263951);
    let start = (1.2999356477686435, 0.3597604267967824);
    if let Err(e) = pulls_round_the_ball(sizes, a, b, start) {
        panic!("{e}");
    }
}

#[test]
fn a_free_path_is_pulled_to_the_straight_line() {
    let ws = Aabb::new(Vector3::repeat(-1.0), Vector3::repeat(1.0));
    let free = SphereWorld::new(ws, vec![], 0.0, 0.0);
    let zigzag = Path::new(
        (0..=8)
            .map(|i| Vector3::new(0.2 * f64::from(i) - 0.8, 0.1 * f64::from(i % 2), 0.0))
            .collect(),
    );
    let taut = zigzag.pull_taut(&free, &TautSettings::default());
    assert_eq!(
        taut.waypoints,
        vec![zigzag.waypoints[0], zigzag.waypoints[8]]
    );
}

#[test]
fn a_path_of_one_or_two_waypoints_is_returned_as_it_is() {
    let ws = Aabb::new(Vector3::repeat(-1.0), Vector3::repeat(1.0));
    let world = SphereWorld::new(ws, vec![(Vector3::zeros(), 0.2)], 0.0, 0.0);
    for p in [
        Path::new(vec![Vector3::new(0.5, 0.5, 0.5)]),
        Path::new(vec![
            Vector3::new(0.5, 0.5, 0.5),
            Vector3::new(0.5, -0.5, 0.5),
        ]),
    ] {
        assert_eq!(p.pull_taut(&world, &TautSettings::default()), p);
    }
}

#[test]
fn odd_paths_neither_panic_nor_give_nan() {
    // Repeated waypoints, a piece through the ball, a waypoint outside the workspace:
    // whatever comes back starts and ends where the input does and is finite.
    let ws = Aabb::new(Vector3::repeat(-1.0), Vector3::repeat(1.0));
    let world = SphereWorld::new(ws, vec![(Vector3::zeros(), 0.3)], 0.05, 0.01);
    let (a, b) = (Vector3::new(-0.8, 0.0, 0.0), Vector3::new(0.8, 0.0, 0.0));
    let over = Vector3::new(0.0, 0.7, 0.0);
    for path in [
        Path::new(vec![a, a, over, over, b, b]),
        Path::new(vec![a, b]),
        Path::new(vec![a, Vector3::zeros(), b]),
        Path::new(vec![a, Vector3::new(0.0, 3.0, 0.0), b]),
        Path::new(vec![a]),
        Path::new(vec![]),
    ] {
        let taut = path.pull_taut(&world, &TautSettings::default());
        assert_eq!(taut.waypoints.first(), path.waypoints.first());
        assert_eq!(taut.waypoints.last(), path.waypoints.last());
        assert!(
            taut.waypoints
                .iter()
                .all(|p| p.iter().all(|x| x.is_finite()))
        );
        assert!(taut.length() <= path.length() + 1e-12, "{path:?}");
    }
}
