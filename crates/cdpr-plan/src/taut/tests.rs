//! Unit tests of the taut pass's pieces: the block-tridiagonal solve, the Newton step,
//! the barrier and the curvature by differences.

use super::newton::*;
use super::*;
use nalgebra::Matrix3;

#[test]
fn block_thomas_solves_a_random_tridiagonal_system() {
    // Diagonal blocks 4I + a symmetric PSD part, off-diagonal −2I: check H·x = r by
    // multiplying back.
    let n = 7;
    let d: Vec<Matrix3<f64>> = (0..n)
        .map(|i| {
            let v = Vector3::new(1.0, f64::from(i as u32) * 0.3, -0.5);
            Matrix3::identity() * 4.0 + v * v.transpose() * (1.0 + f64::from(i as u32))
        })
        .collect();
    let r: Vec<Vector3<f64>> = (0..n)
        .map(|i| Vector3::new(f64::from(i as u32), 1.0, -2.0 * f64::from(i as u32)))
        .collect();
    let x = solve_tridiagonal(&d, &r).unwrap();
    for i in 0..n {
        let mut hx = d[i] * x[i];
        if i > 0 {
            hx -= x[i - 1] * 2.0;
        }
        if i + 1 < n {
            hx -= x[i + 1] * 2.0;
        }
        assert!(
            (hx - r[i]).norm() < 1e-12,
            "row {i}: {}",
            (hx - r[i]).norm()
        );
    }
}

#[test]
fn the_newton_step_of_a_free_path_is_the_straight_line() {
    // No obstacle: E is quadratic, so one Newton step lands on its minimiser, equal
    // pieces on the chord.
    let w = vec![
        Vector3::zeros(),
        Vector3::new(0.2, 0.5, 0.0),
        Vector3::new(0.9, -0.3, 0.1),
        Vector3::new(1.5, 0.0, 0.0),
    ];
    let far = Clearance {
        distance: f64::INFINITY,
        direction: Vector3::zeros(),
    };
    let (step, slope) = newton_step(&w, &[far, far], &[0.0, 0.0], 1.0, &[None, None]).unwrap();
    assert!((w[1] + step[0] - Vector3::new(0.5, 0.0, 0.0)).norm() < 1e-12);
    assert!((w[2] + step[1] - Vector3::new(1.0, 0.0, 0.0)).norm() < 1e-12);
    // The slope is ∇Eᵀ Δ = −ΔᵀHΔ = 2·(E(after) − E(before)) for a quadratic.
    let after: Vec<_> = vec![w[0], w[1] + step[0], w[2] + step[1], w[3]];
    assert!((slope - 2.0 * (energy(&after) - energy(&w))).abs() < 1e-12);
}

#[test]
fn the_barrier_pushes_away_and_forbids_the_bound() {
    // A waypoint 0.1 above its bound, the obstacle below (gradient +z): the barrier's
    // gradient −μ∇ρ/s pushes it up, so the step from the chord's midpoint rises.
    let w = vec![
        Vector3::zeros(),
        Vector3::new(0.5, 0.0, 0.0),
        Vector3::new(1.0, 0.0, 0.0),
    ];
    let k = Clearance {
        distance: 0.2,
        direction: Vector3::z(),
    };
    let (step, _) = newton_step(&w, &[k], &[0.1], 1e-3, &[None]).unwrap();
    // H = 4 + μ/s², g = −μ/s along z: Δz = (μ/s)/(4 + μ/s²).
    let (mu, s) = (1e-3, 0.1);
    assert!((step[0].z - (mu / s) / (4.0 + mu / (s * s))).abs() < 1e-15);
    assert!(step[0].x.abs() < 1e-15);
    assert!(barrier_merit(&w, &[k], &[0.1], mu).is_finite());
    assert_eq!(barrier_merit(&w, &[k], &[0.2], mu), f64::INFINITY);
}

#[test]
fn curvature_by_differences_is_the_spheres() {
    // ρ(p) = ‖p‖ − r about a ball at the origin: ∇²ρ = (I − p̂p̂ᵀ)/‖p‖.
    use crate::validity::SphereWorld;
    use cdpr_model::Aabb;
    let ws = Aabb::new(Vector3::repeat(-3.0), Vector3::repeat(3.0));
    let world = SphereWorld::new(ws, vec![(Vector3::zeros(), 1.0)], 0.0, 0.0);
    let p = Vector3::new(0.3, 1.0, -0.2);
    let w = [Vector3::new(-2.0, 0.0, 0.0), p, Vector3::new(2.0, 0.0, 0.0)];
    let mut memo = [NearMemo::default()];
    let k = clearances(&world, &w[1..2], &mut memo);
    let slack = k[0].distance;
    // A small μ keeps the multiplier's bound (μ/s·‖∇²ρ‖ ≤ 2) from scaling it.
    let mut cache = [None];
    // The curvature with `near` (the slack below which it is computed) and `reuse`.
    let mut curvature = |near: f64, reuse: f64| {
        curvatures(
            &world,
            &w,
            &k,
            &[0.0],
            1e-6,
            near,
            reuse,
            &mut cache,
            &mut memo,
        )[0]
    };
    let curv = curvature(slack + 1.0, 0.0);
    let u = p.normalize();
    let exact = (Matrix3::identity() - u * u.transpose()) / p.norm();
    assert!(
        (curv.unwrap() - exact).norm() < 1e-5,
        "{}",
        curv.unwrap() - exact
    );
    // Farther than `near` from its bound: not computed.
    assert!(curvature(slack * 0.5, 0.0).is_none());
    // Reused within `reuse` of where it was computed: no further query.
    let before = world.counts().clearance;
    let again = curvature(slack + 1.0, 1e-3);
    assert_eq!(world.counts().clearance, before);
    assert_eq!(again, curv);
}
