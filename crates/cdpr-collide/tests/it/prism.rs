//! The prism closed form (`distance/prism.rs`: a box body and a box or cylinder sharing an
//! axis) against today's GJK/EPA and cylinder path, against SAT over the 15 axes of two
//! boxes and a sampled support-gap minimum, as the distance's gradient, and its dispatch:
//! axes 1e-6 rad off keep the general path.

use cdpr_collide::{Body, DistanceRoutine, ObstacleShape, Separation};
use nalgebra::{Matrix3, Rotation3, Unit, Vector3};
use proptest::prelude::*;
use std::f64::consts::FRAC_PI_2;

/// A box: centre, half extents, rotation (its columns are its axes).
#[derive(Debug, Clone)]
struct Boxy {
    c: Vector3<f64>,
    h: Vector3<f64>,
    r: Matrix3<f64>,
}

impl Boxy {
    fn body(&self) -> Body {
        Body::cuboid(&self.c, &self.h, &self.r).unwrap()
    }

    fn obstacle(&self) -> ObstacleShape {
        ObstacleShape::cuboid(self.c, self.h, self.r).unwrap()
    }

    /// How far `p` lies outside the box (≤ 0 inside), m, along its worst axis.
    fn excess(&self, p: &Vector3<f64>) -> f64 {
        let l = self.r.transpose() * (p - self.c);
        (0..3)
            .map(|k| l[k].abs() - self.h[k])
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Half width along the unit `n`.
    fn radius(&self, n: &Vector3<f64>) -> f64 {
        (0..3)
            .map(|k| self.h[k] * self.r.column(k).dot(n).abs())
            .sum()
    }

    fn moved(&self, d: &Vector3<f64>) -> Self {
        Self {
            c: self.c + d,
            ..self.clone()
        }
    }
}

/// A cylinder: centre, unit axis, half height, radius.
#[derive(Debug, Clone)]
struct Cyl {
    c: Vector3<f64>,
    a: Vector3<f64>,
    h: f64,
    r: f64,
}

impl Cyl {
    fn obstacle(&self) -> ObstacleShape {
        ObstacleShape::cylinder(self.c - self.a * self.h, self.c + self.a * self.h, self.r).unwrap()
    }

    fn excess(&self, p: &Vector3<f64>) -> f64 {
        let d = p - self.c;
        let y = d.dot(&self.a);
        let radial = (d - self.a * y).norm();
        (y.abs() - self.h).max(radial - self.r)
    }
}

/// The 24 rotations of the cube (axes to ± axes), as Euler angles in quarter turns.
fn cube_rotation() -> impl Strategy<Value = Matrix3<f64>> {
    (0..4u8, 0..4u8, 0..4u8).prop_map(|(i, j, k)| {
        let q = |n: u8| f64::from(n) * FRAC_PI_2;
        Rotation3::from_euler_angles(q(i), q(j), q(k)).into_inner()
    })
}

/// A whole-scene rotation: none (the planner's world axes) or any.
fn scene_rotation() -> impl Strategy<Value = Matrix3<f64>> {
    prop_oneof![
        Just(Matrix3::identity()),
        (-2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64)
            .prop_map(|(x, y, z)| Rotation3::new(Vector3::new(x, y, z)).into_inner()),
    ]
}

fn vec3(lo: f64, hi: f64) -> impl Strategy<Value = Vector3<f64>> {
    (lo..hi, lo..hi, lo..hi).prop_map(|(x, y, z)| Vector3::new(x, y, z))
}

/// The world axis `k` (x, y or z), rotated by `q`.
fn axis(q: &Matrix3<f64>, k: usize) -> Vector3<f64> {
    q * Vector3::ith(k, 1.0)
}

/// `q · R_k(angle) · p`: a box turned by `angle` about the scene's axis `k`, its own axes
/// permuted and flipped by the cube rotation `p`.
fn about(q: &Matrix3<f64>, k: usize, angle: f64, p: &Matrix3<f64>) -> Matrix3<f64> {
    let r = Rotation3::from_axis_angle(&Unit::new_normalize(Vector3::ith(k, 1.0)), angle);
    q * r.into_inner() * p
}

/// A body box and an obstacle box sharing the scene's axis `k` (either may be a planner
/// platform: identity rotation).
fn box_pair() -> impl Strategy<Value = (Boxy, Boxy)> {
    (
        scene_rotation(),
        0..3usize,
        (
            vec3(-1.0, 1.0),
            vec3(0.05, 0.6),
            prop_oneof![Just(0.0), -3.2..3.2f64],
            cube_rotation(),
        ),
        (
            vec3(-1.0, 1.0),
            vec3(0.05, 0.6),
            prop_oneof![Just(0.0), Just(FRAC_PI_2), -3.2..3.2f64],
            cube_rotation(),
        ),
    )
        .prop_map(|(q, k, (cb, hb, ab, pb), (co, ho, ao, po))| {
            let body = Boxy {
                c: cb,
                h: hb,
                r: about(&q, k, ab, &pb),
            };
            let obs = Boxy {
                c: co,
                h: ho,
                r: about(&q, k, ao, &po),
            };
            (body, obs)
        })
}

/// A body box and a cylinder along one of its axes (± the scene's axis `k`).
fn cylinder_pair() -> impl Strategy<Value = (Boxy, Cyl)> {
    (
        scene_rotation(),
        0..3usize,
        (
            vec3(-1.0, 1.0),
            vec3(0.05, 0.6),
            prop_oneof![Just(0.0), -3.2..3.2f64],
            cube_rotation(),
        ),
        (vec3(-1.0, 1.0), 0.05..0.8f64, 0.05..0.5f64, prop::bool::ANY),
    )
        .prop_map(|(q, k, (cb, hb, ab, pb), (co, h, r, flip))| {
            let body = Boxy {
                c: cb,
                h: hb,
                r: about(&q, k, ab, &pb),
            };
            let a = axis(&q, k) * if flip { -1.0 } else { 1.0 };
            (body, Cyl { c: co, a, h, r })
        })
}

/// The separation's own consistency: a unit normal, and when apart the witness gap is
/// `distance·normal`.
fn check_contract(s: &Separation) -> Result<(), TestCaseError> {
    prop_assert!((s.normal.norm() - 1.0).abs() < 1e-12, "{s:?}");
    if s.distance > 0.0 {
        let gap = s.body_point - s.obstacle_point;
        prop_assert!((gap.norm() - s.distance).abs() < 1e-9, "{s:?}");
        prop_assert!((gap - s.normal * s.distance).norm() < 1e-9, "{s:?}");
    }
    Ok(())
}

/// SAT over the 15 axes of two boxes: the least `r_A(n) + r_B(n) − |Δc·n|` (the depth when
/// ≥ 0; some axis separates when < 0). Exact for boxes: their Minkowski difference has
/// exactly these face normals.
fn sat15(a: &Boxy, b: &Boxy) -> f64 {
    let mut axes: Vec<Vector3<f64>> = Vec::with_capacity(15);
    for k in 0..3 {
        axes.push(a.r.column(k).into());
        axes.push(b.r.column(k).into());
        for m in 0..3 {
            let c = a.r.column(k).cross(&b.r.column(m));
            if c.norm() > 1e-9 {
                axes.push(c.normalize());
            }
        }
    }
    let d = b.c - a.c;
    axes.iter()
        .map(|n| a.radius(n) + b.radius(n) - d.dot(n).abs())
        .fold(f64::INFINITY, f64::min)
}

/// The escape distance of the body along the unit `n`: `h_O(n) + h_B(−n)` (obstacle's and
/// body's support functions).
fn gap_along(obs: &ObstacleShape, body: &Body, n: &Vector3<f64>) -> f64 {
    obs.support(n).dot(n) - body.support(&-n).dot(n)
}

/// Directions spread over the sphere (a Fibonacci lattice).
fn sphere_directions(count: usize) -> Vec<Vector3<f64>> {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..count)
        .map(|i| {
            let z = 1.0 - 2.0 * (i as f64 + 0.5) / count as f64;
            let rho = (1.0 - z * z).sqrt();
            let t = golden * i as f64;
            Vector3::new(rho * t.cos(), rho * t.sin(), z)
        })
        .collect()
}

/// The central difference of the distance along `dir` by ±ε, and whether both one-sided
/// slopes agree (away from a kink of the depth).
fn slope(dist: impl Fn(&Vector3<f64>) -> f64, dir: &Vector3<f64>, eps: f64) -> (f64, bool) {
    let (p, z, m) = (
        dist(&(dir * eps)),
        dist(&Vector3::zeros()),
        dist(&(-dir * eps)),
    );
    let (fwd, back) = ((p - z) / eps, (z - m) / eps);
    ((p - m) / (2.0 * eps), (fwd - back).abs() < 1e-6)
}

/// The prism form's normal `s.normal` is the gradient of its distance in the body's
/// translation: a central difference along `dir` (where the distance is smooth there, or
/// separated; steps of 10⁻⁶ m).
fn normal_is_the_gradient(
    o: &ObstacleShape,
    body: &Boxy,
    s: &Separation,
    dir: &Vector3<f64>,
) -> Result<(), TestCaseError> {
    let Some(dir) = dir.try_normalize(1e-3) else {
        return Ok(());
    };
    let eps = 1e-6;
    let dist = |d: &Vector3<f64>| {
        o.signed_distance_by(&body.moved(d).body(), DistanceRoutine::PrismFirst)
            .distance
    };
    let (fd, smooth) = slope(dist, &dir, eps);
    let tol = 1e-7
        + if s.distance > 0.0 {
            2.0 * eps / s.distance
        } else {
            0.0
        };
    if s.distance.abs() > 1e-4 && (smooth || s.distance > 0.0) {
        prop_assert!((fd - s.normal.dot(&dir)).abs() <= tol, "{fd} {s:?}");
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1500))]

    #[test]
    fn box_box_matches_gjk_sat_and_its_gradient((body, obs) in box_pair(), dir in vec3(-1.0, 1.0)) {
        let (b, o) = (body.body(), obs.obstacle());
        prop_assert!(o.takes_prism_form(&b), "{body:?} {obs:?}");
        let s = o.signed_distance_by(&b, DistanceRoutine::PrismFirst);
        check_contract(&s)?;
        let sat = sat15(&body, &obs);
        if s.distance > 1e-3 {
            let g = o.signed_distance(&b);
            prop_assert!((s.distance - g.distance).abs() <= 1e-9, "{s:?} {g:?}");
            prop_assert!((s.normal - g.normal).norm() <= 1e-6, "{s:?} {g:?}");
            prop_assert!(body.excess(&s.body_point) <= 1e-9 && obs.excess(&s.obstacle_point) <= 1e-9, "{s:?}");
        }
        // Overlap iff SAT finds no separating axis; then the same depth.
        if sat.abs() > 1e-9 {
            prop_assert_eq!(s.distance < 0.0, sat > 0.0, "{:?} sat {}", s, sat);
        }
        if sat > 0.0 {
            prop_assert!((s.distance + sat).abs() <= 1e-9, "{s:?} sat {sat}");
            prop_assert!((gap_along(&o, &b, &s.normal) + s.distance).abs() <= 1e-9, "{s:?}");
        }
        // The normal is the gradient of the distance in the body's translation.
        normal_is_the_gradient(&o, &body, &s, &dir)?;
    }

    #[test]
    fn box_cylinder_matches_today_and_its_gradient((body, cyl) in cylinder_pair(), dir in vec3(-1.0, 1.0)) {
        let (b, o) = (body.body(), cyl.obstacle());
        prop_assert!(o.takes_prism_form(&b), "{body:?} {cyl:?}");
        let s = o.signed_distance_by(&b, DistanceRoutine::PrismFirst);
        check_contract(&s)?;
        let g = o.signed_distance(&b);
        if s.distance > 1e-3 {
            prop_assert!((s.distance - g.distance).abs() <= 1e-9, "{s:?} {g:?}");
            prop_assert!((s.normal - g.normal).norm() <= 1e-6, "{s:?} {g:?}");
            prop_assert!(body.excess(&s.body_point) <= 1e-9 && cyl.excess(&s.obstacle_point) <= 1e-9, "{s:?}");
        }
        if s.distance.abs() > 1e-3 {
            prop_assert_eq!(s.distance < 0.0, g.distance < 0.0, "{:?} {:?}", s, g);
        }
        if s.distance < -1e-3 {
            // Today's EPA depth to its stated 1e-3; the depth is attained along the normal
            // and is no deeper than the escape along any sampled direction.
            prop_assert!((s.distance - g.distance).abs() <= 1e-3, "{s:?} {g:?}");
            prop_assert!((gap_along(&o, &b, &s.normal) + s.distance).abs() <= 1e-9, "{s:?}");
            for n in sphere_directions(400) {
                prop_assert!(-s.distance <= gap_along(&o, &b, &n) + 1e-12, "{s:?} along {n:?}");
            }
        }
        normal_is_the_gradient(&o, &body, &s, &dir)?;
    }

    #[test]
    fn is_closer_than_answers_the_signed_distance(
        (body, obs) in box_pair(),
        (body2, cyl) in cylinder_pair(),
        limit in -0.5..1.0f64,
    ) {
        for (o, b) in [(obs.obstacle(), body.body()), (cyl.obstacle(), body2.body())] {
            let d = o.signed_distance_by(&b, DistanceRoutine::PrismFirst).distance;
            prop_assert_eq!(o.is_closer_than_by(&b, limit, DistanceRoutine::PrismFirst), d < limit, "{} {}", d, limit);
            if (d - limit).abs() > 1e-3 {
                prop_assert_eq!(o.is_closer_than(&b, limit), d < limit);
            }
        }
    }

    #[test]
    fn axes_a_microradian_off_keep_the_general_path(
        (body, obs) in box_pair(),
        (body2, cyl) in cylinder_pair(),
        tilt in vec3(-1.0, 1.0),
        sign in prop_oneof![Just(-1.0), Just(1.0)],
        limit in -0.5..1.0f64,
    ) {
        let Some(t) = tilt.try_normalize(1e-3) else { return Ok(()) };
        // Turn the obstacle by 1e-6 rad about a random axis: each of its axes tilts by up to
        // 1e-6 rad (pairs left within 1e-12 of parallel are skipped).
        let turn = Rotation3::from_axis_angle(&Unit::new_normalize(t), sign * 1e-6).into_inner();
        let tilted = Boxy { r: turn * obs.r, ..obs.clone() };
        let shared_tilt = (0..3)
            .flat_map(|i| (0..3).map(move |j| (i, j)))
            .map(|(i, j)| body.r.column(i).cross(&tilted.r.column(j)).norm())
            .fold(f64::INFINITY, f64::min);
        let (b, o) = (body.body(), tilted.obstacle());
        if shared_tilt > 1e-12 {
            prop_assert!(!o.takes_prism_form(&b));
            prop_assert_eq!(o.signed_distance_by(&b, DistanceRoutine::PrismFirst), o.signed_distance(&b));
            prop_assert_eq!(o.is_closer_than_by(&b, limit, DistanceRoutine::PrismFirst), o.is_closer_than(&b, limit));
        }
        // The cylinder's axis turned by exactly 1e-6 rad (about a normal to it; a turn below
        // ~3e-8 rad would be snapped back by `from_rotation_arc`, which builds it).
        let Some(normal) = (t - cyl.a * t.dot(&cyl.a)).try_normalize(1e-3) else { return Ok(()) };
        let off = Rotation3::from_axis_angle(&Unit::new_normalize(normal), sign * 1e-6);
        let c = Cyl { a: off * cyl.a, ..cyl.clone() };
        let axis_tilt = (0..3)
            .map(|i| body2.r.column(i).cross(&c.a).norm())
            .fold(f64::INFINITY, f64::min);
        prop_assert!(axis_tilt > 0.9e-6, "{axis_tilt}");
        let (b, o) = (body2.body(), c.obstacle());
        prop_assert!(!o.takes_prism_form(&b));
        prop_assert_eq!(o.signed_distance_by(&b, DistanceRoutine::PrismFirst), o.signed_distance(&b));
        prop_assert_eq!(o.is_closer_than_by(&b, limit, DistanceRoutine::PrismFirst), o.is_closer_than(&b, limit));
    }
}

#[test]
fn the_planner_cases_take_the_closed_form() {
    // S4: a box turned about z and the axis-aligned platform; S3: a cylinder along x.
    let platform = Body::cuboid(
        &Vector3::new(1.0, 0.5, 1.0),
        &Vector3::new(0.1, 0.1, 0.05),
        &Matrix3::identity(),
    )
    .unwrap();
    let turned = Rotation3::from_euler_angles(0.0, 0.0, 37f64.to_radians()).into_inner();
    let b = ObstacleShape::cuboid(
        Vector3::new(1.5, 0.2, 0.8),
        Vector3::new(0.2, 0.1, 0.6),
        turned,
    )
    .unwrap();
    assert!(b.takes_prism_form(&platform));
    let cyl = ObstacleShape::cylinder(
        Vector3::new(0.2, 0.5, 0.5),
        Vector3::new(1.8, 0.5, 0.5),
        0.2,
    )
    .unwrap();
    assert!(cyl.takes_prism_form(&platform));
    // Not a box body, not a box or a cylinder: the general path.
    let point = Body::hull(&[Vector3::new(1.0, 0.5, 1.0), Vector3::new(1.1, 0.5, 1.0)]).unwrap();
    assert!(!b.takes_prism_form(&point));
    let ball = ObstacleShape::sphere(Vector3::zeros(), 0.3).unwrap();
    assert!(!ball.takes_prism_form(&platform));
    let s = cyl.signed_distance_by(&platform, DistanceRoutine::PrismFirst);
    // The platform's underside (z = 0.95) above the cylinder's top (z = 0.7).
    assert!((s.distance - 0.25).abs() < 1e-15, "{s:?}");
    assert!((s.normal - Vector3::z()).norm() < 1e-15);
}

#[test]
fn degenerate_rotations_take_the_general_routine() {
    // Finite but not rotations: a zero matrix (a NaN quaternion inside) and a scaled one.
    let obstacles = [
        ObstacleShape::cuboid(
            Vector3::zeros(),
            Vector3::new(0.5, 0.5, 0.5),
            Matrix3::identity(),
        )
        .unwrap(),
        ObstacleShape::cylinder(Vector3::zeros(), Vector3::x(), 0.3).unwrap(),
    ];
    for r in [
        Matrix3::zeros(),
        Matrix3::identity() * 3.0,
        Matrix3::from_element(1.0),
    ] {
        let body = Body::cuboid(
            &Vector3::new(2.0, 0.0, 0.0),
            &Vector3::new(0.1, 0.2, 0.3),
            &r,
        )
        .unwrap();
        // No closed form for such a body: the prism routine answers as the general one.
        for o in &obstacles {
            let prism = o.signed_distance_by(&body, DistanceRoutine::PrismFirst);
            let general = o.signed_distance_by(&body, DistanceRoutine::General);
            assert!(
                prism.distance.is_finite() && (prism.distance - general.distance).abs() < 1e-12,
                "{r}: {prism:?} vs {general:?}"
            );
            for limit in [0.1, 1.0, 2.0] {
                assert_eq!(
                    o.is_closer_than_by(&body, limit, DistanceRoutine::PrismFirst),
                    o.is_closer_than_by(&body, limit, DistanceRoutine::General),
                    "{r}: limit {limit}"
                );
            }
        }
    }
}

#[test]
fn a_cylinder_pointing_near_minus_y_is_placed_exactly() {
    // Its axis along a box's −y, the box turned 0.0155 rad about z: parry's cylinder is
    // rotated from Y by `from_rotation_arc`, which alone would leave it 1e-12 rad off.
    let r = Rotation3::from_euler_angles(0.0, 0.0, 0.0155).into_inner();
    let body = Body::cuboid(&Vector3::zeros(), &Vector3::new(0.05, 0.05, 0.05), &r).unwrap();
    let a = -(r * Vector3::y());
    let cyl = ObstacleShape::cylinder(
        Vector3::new(0.3, 0.0, 0.0) - a,
        Vector3::new(0.3, 0.0, 0.0) + a,
        0.1,
    )
    .unwrap();
    assert!(cyl.takes_prism_form(&body));
    let (s, g) = (
        cyl.signed_distance_by(&body, DistanceRoutine::PrismFirst),
        cyl.signed_distance(&body),
    );
    assert!((s.distance - g.distance).abs() < 1e-9, "{s:?} {g:?}");
}
