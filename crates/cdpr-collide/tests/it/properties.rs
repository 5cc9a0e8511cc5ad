//! Property tests: swept bodies are conservative along densely sampled motions, cable
//! triangles bound their sampled cables and are approached as sampling is refined,
//! overlaps are negative, the normal is the distance's gradient, the BVH finds what brute
//! force finds, and bad shapes give typed errors.

use cdpr_collide::{
    Body, CollideError, ObstacleSet, ObstacleShape, PlatformShape, SweepOptions, cable,
    interpolate, interpolate_rotation,
};
use cdpr_model::{Pose, Robot, Scene};
use nalgebra::{Matrix3, Rotation3, Vector3};
use proptest::prelude::*;

fn s1() -> Scene {
    Scene::from_json_str(include_str!("../../../../fixtures/s1_paper.json")).unwrap()
}

fn s1_cylinder() -> ObstacleShape {
    ObstacleShape::from_spec(&s1().obstacles[0], "obstacles[0]").unwrap()
}

fn vec3(lo: f64, hi: f64) -> impl Strategy<Value = Vector3<f64>> {
    (lo..hi, lo..hi, lo..hi).prop_map(|(x, y, z)| Vector3::new(x, y, z))
}

fn rotation() -> impl Strategy<Value = Matrix3<f64>> {
    vec3(-1.5, 1.5).prop_map(|v| Rotation3::new(v).into_inner())
}

/// One obstacle of any kind near the point (1, 0.75, 1).
fn obstacle() -> impl Strategy<Value = ObstacleShape> {
    let c = || vec3(0.6, 1.4).prop_map(|v| v + Vector3::new(0.0, -0.25, 0.0));
    prop_oneof![
        Just(s1_cylinder()),
        (c(), vec3(-0.4, 0.4), 0.05..0.3f64).prop_map(|(a, d, r)| ObstacleShape::cylinder(
            a,
            a + d + Vector3::x() * 0.1,
            r
        )
        .unwrap()),
        (c(), vec3(0.05, 0.3), rotation())
            .prop_map(|(c, h, r)| ObstacleShape::cuboid(c, h, r).unwrap()),
        (c(), 0.05..0.3f64).prop_map(|(c, r)| ObstacleShape::sphere(c, r).unwrap()),
        (c(), vec3(-0.4, 0.4), 0.03..0.2f64).prop_map(|(a, d, r)| {
            ObstacleShape::capsule(a, a + d + Vector3::y() * 0.05, r).unwrap()
        }),
        (c(), prop::collection::vec(vec3(-0.2, 0.2), 4..12)).prop_filter_map(
            "coplanar",
            |(c, pts)| {
                let pts: Vec<_> = pts.iter().map(|p| c + p).collect();
                ObstacleShape::convex(&pts).ok()
            }
        ),
    ]
}

fn pose(rotate: bool) -> impl Strategy<Value = Pose> {
    let angle = if rotate { 0.8 } else { 0.0 };
    (vec3(0.3, 1.7), vec3(-angle - 1e-12, angle + 1e-12))
        .prop_map(move |(p, e)| Pose::new(p, if rotate { e } else { Vector3::zeros() }))
}

/// A motion of at most ~0.6 m, with or without rotation.
fn motion() -> impl Strategy<Value = (Pose, Pose)> {
    any::<bool>().prop_flat_map(|rotate| {
        (pose(rotate), vec3(-0.3, 0.3), vec3(-0.8, 0.8)).prop_map(move |(a, d, e)| {
            let euler = if rotate { a.euler + e } else { a.euler };
            (a, Pose::new(a.position + d, euler))
        })
    })
}

fn platform() -> PlatformShape {
    PlatformShape::from_robot(&s1().robot).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// No intermediate pose sampled at 200 steps is closer than the swept body's distance.
    #[test]
    fn swept_platform_is_never_farther_than_a_sampled_pose(
        o in obstacle(), (a, b) in motion()
    ) {
        let p = platform();
        let swept = p.swept(&a, &b, &SweepOptions::default()).unwrap();
        let d = swept.signed_distance(&o).distance;
        // Positive: both sides come from GJK, which is exact there; EPA depths on curved
        // shapes are approximate, so overlaps are checked for sign only.
        prop_assume!(d > 0.0);
        for j in 0..=200 {
            let pose = interpolate(&a, &b, f64::from(j) / 200.0);
            let dj = o.signed_distance(&p.at(&pose).unwrap()).distance;
            prop_assert!(dj >= d - 1e-9, "step {j}: {dj} < swept {d} (margin {})", swept.margin());
        }
    }

    /// A cable's sampled segments along a motion are never closer than its swept surface,
    /// and for a translation the closest of N nested samples is within |ΔB|/(2N) of it.
    #[test]
    fn cable_samples_bound_and_approach_the_swept_triangle(
        o in obstacle(), (a, b) in motion(), i in 0usize..4
    ) {
        let robot: Robot = s1().robot;
        let swept = cable::swept_by_platform(&robot, i, &a, &b, &SweepOptions::default()).unwrap();
        let d = swept.signed_distance(&o).distance;
        prop_assume!(d > 0.0);
        let attach = robot.cables[i].attachment;
        let mut gaps = Vec::new();
        let mut path = 0.0;
        let mut prev = a.position + a.rotation() * attach;
        for n in [8u32, 32, 128, 512] {
            let mut best = f64::INFINITY;
            for j in 0..=n {
                let (p, r) = interpolate_rotation(&a, &b, f64::from(j) / f64::from(n));
                let bj = p + r * attach;
                if n == 512 {
                    path += (bj - prev).norm();
                    prev = bj;
                }
                let seg = Body::segment(&robot.cables[i].anchor, &bj).unwrap();
                let dj = o.signed_distance(&seg).distance;
                prop_assert!(dj >= d - 1e-9, "n {n}, j {j}: {dj} < {d}");
                best = best.min(dj);
            }
            gaps.push(best - d);
        }
        for w in gaps.windows(2) {
            prop_assert!(w[1] <= w[0] + 1e-12, "refining must not move away: {gaps:?}");
        }
        // The closest point of the swept surface is on some cable a–B(s*); the nearest
        // sample is within |ΔB|/(2N) (Hausdorff) of it, plus the margin for a rotation.
        prop_assert!(
            gaps[3] <= path / 1024.0 + swept.margin() + 1e-9,
            "gap {} > {} ({gaps:?})", gaps[3], path / 1024.0 + swept.margin()
        );
    }

    /// Shapes through each other's centre overlap: their signed distance is negative.
    #[test]
    fn overlapping_shapes_have_negative_distances(
        o in obstacle(), r in rotation(), h in vec3(0.02, 0.2), d in vec3(-0.5, 0.5)
    ) {
        // The mean of six support points is a convex combination of points of the shape.
        let c = [Vector3::x(), -Vector3::x(), Vector3::y(), -Vector3::y(), Vector3::z(), -Vector3::z()]
            .iter()
            .map(|n| o.support(n))
            .sum::<Vector3<f64>>()
            / 6.0;
        let inside = o.signed_distance(&Body::point(&c).unwrap());
        prop_assert!(inside.distance <= 1e-12, "{:?}", inside);
        // (For a sliver hull the six support points may share a face: c is then on it.)
        prop_assume!(inside.distance < -1e-6);
        let bodies = [
            Body::cuboid(&c, &h, &r).unwrap(),
            Body::segment(&(c - d), &(c + d)).unwrap(),
            Body::triangle(&(c - d), &(c + d), &(c + h)).unwrap(),
            Body::point(&(c + d * 0.01)).unwrap().with_radius(0.05).unwrap(),
        ];
        for body in &bodies {
            let s = o.signed_distance(body);
            prop_assert!(s.distance < 0.0, "{} for {body:?}", s.distance);
        }
    }

    /// Translating a body by ε along the normal increases its distance by ε.
    #[test]
    fn normal_is_the_gradient_of_the_distance(
        o in obstacle(), c in vec3(0.0, 2.0), h in vec3(0.02, 0.2), r in rotation()
    ) {
        let body = Body::cuboid(&c, &h, &r).unwrap();
        let s = o.signed_distance(&body);
        prop_assume!(s.distance > 1e-3);
        let eps = 1e-6;
        let moved = Body::cuboid(&(c + s.normal * eps), &h, &r).unwrap();
        let ds = o.signed_distance(&moved).distance - s.distance;
        prop_assert!((ds / eps - 1.0).abs() < 1e-3, "{}", ds / eps);
        prop_assert!(((s.body_point - s.obstacle_point).norm() - s.distance).abs() < 1e-9);
    }

    /// The BVH search returns the least distance, as brute force does.
    #[test]
    fn bvh_nearest_matches_brute_force(
        centers in prop::collection::vec(vec3(-5.0, 5.0), 1..300),
        q in vec3(-6.0, 6.0), h in vec3(0.01, 0.3), r in rotation()
    ) {
        let set = ObstacleSet::new(
            centers.iter().map(|c| ObstacleShape::cuboid(*c, Vector3::new(0.1, 0.2, 0.15), Matrix3::identity()).unwrap()).collect(),
        );
        let body = Body::cuboid(&q, &h, &r).unwrap();
        let fast = set.nearest(&body).unwrap();
        let slow = set.nearest_brute_force(&body).unwrap();
        prop_assert!((fast.distance() - slow.distance()).abs() < 1e-12, "{fast:?} vs {slow:?}");
    }

    /// The early-exit query agrees with the distance, for every obstacle kind and for
    /// limits on both sides of it (a gap within 10⁻⁹ m of the limit is left out: there
    /// the two may round apart).
    #[test]
    fn is_closer_than_agrees_with_the_signed_distance(
        o in obstacle(), pose in pose(true), limit in -0.1..0.4f64, grow in prop_oneof![Just(0.0), 0.0..0.05f64]
    ) {
        let body = platform().at(&pose).unwrap().with_radius(grow).unwrap();
        let d = o.signed_distance(&body).distance;
        prop_assume!((d - limit).abs() > 1e-9);
        prop_assert_eq!(o.is_closer_than(&body, limit), d < limit, "d = {}, limit = {}", d, limit);
    }

    /// The set's early-exit query agrees with the nearest obstacle's distance.
    #[test]
    fn any_closer_than_agrees_with_the_nearest(
        centers in prop::collection::vec(vec3(-2.0, 2.0), 1..60),
        q in vec3(-2.5, 2.5), h in vec3(0.01, 0.3), r in rotation(), limit in -0.2..0.6f64
    ) {
        let set = ObstacleSet::new(
            centers.iter().map(|c| ObstacleShape::cuboid(*c, Vector3::new(0.1, 0.2, 0.15), Matrix3::identity()).unwrap()).collect(),
        );
        let body = Body::cuboid(&q, &h, &r).unwrap();
        let d = set.nearest_brute_force(&body).unwrap().distance();
        prop_assume!((d - limit).abs() > 1e-9);
        prop_assert_eq!(set.any_closer_than(&body, limit), d < limit, "d = {}, limit = {}", d, limit);
    }

    /// The `_below` sweeps are `Some` exactly for the cables closer than the limit, with
    /// the same nearest obstacle as the full query.
    #[test]
    fn below_queries_keep_exactly_the_close_cables(
        (a, b) in motion(), limit in -0.1..0.4f64, anchors in prop::collection::vec(vec3(0.0, 2.0), 4)
    ) {
        let scene = s1();
        let collider = cdpr_collide::Collider::from_scene(&scene).unwrap();
        let robot = &scene.robot;
        let anchors: Vec<_> = anchors.iter().map(|p| Vector3::new(p.x, p.y * 0.75, 0.0)).collect();
        for (full, below) in [
            (collider.cables_motion(robot, &a, &b).unwrap(), collider.cables_motion_below(robot, &a, &b, limit).unwrap()),
            (collider.anchors_motion(robot, &a, &anchors).unwrap(), collider.anchors_motion_below(robot, &a, &anchors, limit).unwrap()),
        ] {
            for (f, w) in full.iter().zip(&below) {
                let d = f.unwrap().distance();
                prop_assume!((d - limit).abs() > 1e-9);
                prop_assert_eq!(w.is_some(), d < limit, "d = {}, limit = {}", d, limit);
                if let Some(w) = w {
                    prop_assert_eq!(w.distance(), d);
                }
            }
        }
    }

    /// Zero, negative or NaN radii and sides, and NaN points, are typed errors.
    #[test]
    fn bad_sizes_are_typed_errors(bad in prop_oneof![-10.0..=0.0f64, Just(f64::NAN)], c in vec3(-1.0, 1.0)) {
        let kind = |e: CollideError| match e {
            CollideError::NonPositive { .. } => "nonpositive",
            CollideError::NonFinite { .. } => "nonfinite",
            _ => "other",
        };
        let expect = if bad.is_nan() { "nonfinite" } else { "nonpositive" };
        prop_assert_eq!(kind(ObstacleShape::sphere(c, bad).unwrap_err()), expect);
        prop_assert_eq!(kind(ObstacleShape::cylinder(c, c + Vector3::x(), bad).unwrap_err()), expect);
        prop_assert_eq!(kind(ObstacleShape::capsule(c, c + Vector3::x(), bad).unwrap_err()), expect);
        prop_assert_eq!(kind(ObstacleShape::cuboid(c, Vector3::new(1.0, bad, 1.0), Matrix3::identity()).unwrap_err()), expect);
        prop_assert_eq!(kind(PlatformShape::cuboid(Vector3::new(bad, 1.0, 1.0)).unwrap_err()), expect);
        let nan = Vector3::new(c.x, f64::NAN, c.z);
        prop_assert_eq!(kind(ObstacleShape::sphere(nan, 1.0).unwrap_err()), "nonfinite");
        prop_assert_eq!(kind(ObstacleShape::convex(&[c, nan, c, c]).unwrap_err()), "nonfinite");
    }

    /// Coplanar (or collinear) hull points and fewer than four points are typed errors.
    #[test]
    fn degenerate_hulls_are_typed_errors(
        origin in vec3(-1.0, 1.0), r in rotation(),
        uv in prop::collection::vec((-1.0..1.0f64, -1.0..1.0f64), 0..12)
    ) {
        let pts: Vec<_> = uv.iter().map(|(u, v)| origin + r * Vector3::new(*u, *v, 0.0)).collect();
        let err = ObstacleShape::convex(&pts).unwrap_err();
        if pts.len() < 4 {
            prop_assert!(matches!(err, CollideError::TooFewPoints { found, .. } if found == pts.len()), "{err}");
        } else {
            prop_assert!(matches!(err, CollideError::DegenerateHull { .. }), "{err}");
        }
        prop_assert_eq!(err.path(), Some("convex.points"));
    }
}

/// The rotation margin bounds the vertex paths' deviation from their chords, and is
/// tight: the largest sampled deviation is within 10% of it (ρ_⊥/ρ = 0.943 here).
#[test]
fn rotation_margin_bounds_and_nearly_equals_the_sagitta() {
    let p = platform();
    let a = Pose::from_array([1.0, 0.5, 1.0, 0.0, 0.0, 0.0]);
    let b = Pose::from_array([1.0, 0.5, 1.0, 0.0, 0.0, 1.2]);
    let swept = p.swept(&a, &b, &SweepOptions::default()).unwrap();
    let k = swept.pieces().len();
    assert!(k > 1 && swept.margin() <= 1e-4 && swept.margin() > 0.0);
    let mut worst: f64 = 0.0;
    for v in p.vertices() {
        for piece in 0..k {
            let (s0, s1) = (piece as f64 / k as f64, (piece + 1) as f64 / k as f64);
            let at = |s: f64| {
                let (q, r) = interpolate_rotation(&a, &b, s);
                q + r * v
            };
            let (x0, x1) = (at(s0), at(s1));
            for j in 0..=100 {
                let t = f64::from(j) / 100.0;
                let x = at(s0 + (s1 - s0) * t);
                worst = worst.max((x - (x0 * (1.0 - t) + x1 * t)).norm());
            }
        }
    }
    assert!(worst <= swept.margin(), "{worst} > {}", swept.margin());
    // The bound uses ρ = |b| = 0.15 m; about Z the vertices are 0.1414 m from the axis.
    assert!(
        worst >= 0.9 * swept.margin(),
        "{worst} ≪ {}",
        swept.margin()
    );
}

/// The S1 numbers of the S1 finding, docs/conventions.md: the straight start → goal segment of s1_reconfigurable
/// grazes the cylinder (−0.002 m); with the initial anchors cable 1 cuts the cylinder on
/// the way (its swept triangle is deep inside) and cable 2 comes within D_min = 0.02 m.
#[test]
fn s1_reconfigurable_reproduces_the_spec_findings() {
    let scene =
        Scene::from_json_str(include_str!("../../../../fixtures/s1_reconfigurable.json")).unwrap();
    let collider = cdpr_collide::Collider::from_scene(&scene).unwrap();
    let task = scene.task.as_ref().unwrap();
    let (start, goal) = (task.start_pose(), task.goal_pose());
    let swept = collider.platform_motion(&start, &goal).unwrap().unwrap();
    assert!(
        (swept.distance() + 0.002).abs() < 1e-3,
        "{}",
        swept.distance()
    );
    let sweeps: Vec<f64> = collider
        .cables_motion(&scene.robot, &start, &goal)
        .unwrap()
        .iter()
        .map(|c| c.unwrap().distance())
        .collect();
    assert!(sweeps[0] < -0.1, "{sweeps:?}");
    assert!(
        sweeps[1] < 0.02 && sweeps[2] > 0.02 && sweeps[3] > 0.02,
        "{sweeps:?}"
    );
    // Sampled along the motion, cable 1's least clearance is deep inside too.
    let worst = (0..=100)
        .map(|k| {
            let pose = interpolate(&start, &goal, f64::from(k) / 100.0);
            collider.cables(&scene.robot, &pose).unwrap()[0]
                .unwrap()
                .distance()
        })
        .fold(f64::INFINITY, f64::min);
    assert!(worst < -0.18 && worst >= sweeps[0] - 1e-9, "{worst}");
}

/// Coordinates so large that GJK's dot products would overflow are typed errors, not
/// panics (parry's GJK asserts finite intermediate values).
#[test]
fn huge_coordinates_are_typed_errors_not_panics() {
    let big = 1e300;
    let too_large = |e: CollideError| matches!(e, CollideError::TooLarge { .. });
    assert!(too_large(
        ObstacleShape::sphere(Vector3::new(big, 0.0, 0.0), 1.0).unwrap_err()
    ));
    assert!(too_large(
        ObstacleShape::cylinder(Vector3::zeros(), Vector3::x(), big).unwrap_err()
    ));
    assert!(too_large(
        Body::segment(&Vector3::zeros(), &Vector3::new(0.0, big, 0.0)).unwrap_err()
    ));
    let p = platform();
    assert!(too_large(
        p.at(&Pose::from_array([0.0, 0.0, big, 0.0, 0.0, 0.0]))
            .unwrap_err()
    ));
    let robot = s1().robot;
    let far = Pose::from_array([big, 0.0, 0.0, 0.0, 0.0, 0.0]);
    assert!(cable::segment(&robot, 0, &far).is_err());
    assert!(cable::swept_by_platform(&robot, 0, &far, &far, &SweepOptions::default()).is_err());
    // Large but sane values still work.
    let s = ObstacleShape::sphere(Vector3::new(1e6, 0.0, 0.0), 1.0).unwrap();
    let d = s
        .signed_distance(&Body::point(&Vector3::zeros()).unwrap())
        .distance;
    assert!((d - (1e6 - 1.0)).abs() < 1e-6);
}
