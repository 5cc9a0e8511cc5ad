//! Unit tests of the taut pass's pieces: the block-tridiagonal solve, the Newton step,
//! the barrier and the curvature by differences.

use super::newton::*;
use super::*;
use crate::validity::SphereWorld;
use nalgebra::Matrix3;

/// `H·x` for diagonal blocks `d` and off-diagonal blocks `−2I`, multiplied out.
fn product(d: &[Matrix3<f64>], x: &[Vector3<f64>]) -> Vec<Vector3<f64>> {
    let n = d.len();
    (0..n)
        .map(|i| {
            let mut hx = d[i] * x[i];
            if i > 0 {
                hx -= x[i - 1] * 2.0;
            }
            if i + 1 < n {
                hx -= x[i + 1] * 2.0;
            }
            hx
        })
        .collect()
}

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
    let blocks: Vec<Block> = d.iter().copied().map(Block::plain).collect();
    let x = solve_tridiagonal(&blocks, &r).unwrap();
    for (i, hx) in product(&d, &x).iter().enumerate() {
        assert!(
            (hx - r[i]).norm() < 1e-12,
            "row {i}: {}",
            (hx - r[i]).norm()
        );
    }
}

#[test]
fn an_indefinite_system_has_a_direction_of_negative_curvature() {
    // Diagonal blocks diag(α, 4, 4 + α), off-diagonal −2I, 5 blocks: the x-components
    // alone form tridiag(−2, α, −2), whose least eigenvalue α − 4·cos(π/6) is negative for
    // α < 3.46. Compared with the least eigenvalue of the assembled 15 × 15 matrix, and
    // dᵀHd recomputed on it.
    let n = 5;
    for alpha in [2.5, 3.0, 3.4, 3.5, 3.9, 4.0, 4.5] {
        let d = vec![Matrix3::from_diagonal(&Vector3::new(alpha, 4.0, 4.0 + alpha)); n];
        let r = vec![Vector3::new(1.0, -1.0, 0.5); n];
        let mut dense = nalgebra::DMatrix::<f64>::zeros(3 * n, 3 * n);
        for i in 0..n {
            dense.view_mut((3 * i, 3 * i), (3, 3)).copy_from(&d[i]);
            if i + 1 < n {
                for k in 0..3 {
                    dense[(3 * i + k, 3 * i + 3 + k)] = -2.0;
                    dense[(3 * i + 3 + k, 3 * i + k)] = -2.0;
                }
            }
        }
        let least = dense.symmetric_eigenvalues().min();
        let blocks = vec![Block::plain(d[0]); n];
        let found = negative_curvature_of(&blocks, &r);
        assert_eq!(
            found.is_some(),
            least < 0.0,
            "α = {alpha}: least eigenvalue {least}"
        );
        if let Some((dir, slope, dhd)) = found {
            let dv =
                nalgebra::DVector::from_iterator(3 * n, dir.iter().flat_map(|v| v.iter().copied()));
            let quadratic = (dv.transpose() * &dense * &dv)[(0, 0)];
            assert!(
                dhd < 0.0 && (quadratic - dhd).abs() < 1e-9,
                "α = {alpha}: {quadratic} vs {dhd}"
            );
            assert!(slope <= 0.0);
        }
        // Indefinite or not, the solve is made, and it solves.
        let x = solve_tridiagonal(&blocks, &r).unwrap();
        for (i, hx) in product(&d, &x).iter().enumerate() {
            assert!((hx - r[i]).norm() < 1e-9, "α = {alpha}, row {i}");
        }
    }
}

/// Blocks `4I`, one of them `4I + c·nnᵀ`: the system for weight `c`.
fn with_rank_one(c: f64) -> (Vec<Block>, Vec<Vector3<f64>>) {
    let normal = Vector3::new(1.0, 2.0, 2.0) / 3.0;
    let mut d = vec![Block::plain(Matrix3::identity() * 4.0); 6];
    d[3] = Block {
        d: Matrix3::identity() * 4.0 + normal * normal.transpose() * c,
        a: Matrix3::identity() * 4.0,
        normal,
        weight: c,
    };
    let r = (0..6)
        .map(|i| Vector3::new(1.0, -0.5 * f64::from(i), 0.25))
        .collect();
    (d, r)
}

#[test]
fn a_nearly_touching_waypoint_keeps_the_solve_exact() {
    // As c grows the solution tends to the one with x₃·n = 0 (the waypoint held on its
    // bound's tangent plane), continuously across the switch to Sherman–Morrison: each
    // solution is within rounding, plus the O(1/c) move (about 0.1/c here), of the next,
    // and residuals of the rows without the rank-one term stay at rounding. (The whole
    // cofactor inverse was 10⁻⁴ off at c = 10⁷.)
    let weights = [1e2, 1e3, 1e5, 1e6, 1e7, 1e9, 1e12, 1e16, 1e19];
    let solutions: Vec<Vec<Vector3<f64>>> = weights
        .iter()
        .map(|&c| {
            let (d, r) = with_rank_one(c);
            let x = solve_tridiagonal(&d, &r).unwrap();
            let sums: Vec<Matrix3<f64>> = d.iter().map(|b| b.d).collect();
            let hx = product(&sums, &x);
            for i in [0, 1, 5] {
                assert!((hx[i] - r[i]).norm() < 1e-12, "c = {c:e}, row {i}");
            }
            assert!(x[3].dot(&d[3].normal).abs() < 10.0 / c + 1e-14, "c = {c:e}");
            x
        })
        .collect();
    for (pair, c) in solutions.windows(2).zip(weights) {
        let gap: f64 = pair[0]
            .iter()
            .zip(&pair[1])
            .map(|(a, b)| (a - b).norm())
            .sum();
        assert!(gap < 10.0 / c + 1e-14, "from c = {c:e}: {gap:e}");
    }
}

#[test]
fn a_saddle_has_a_direction_of_negative_curvature() {
    // A straight path from (0,0,0) to (1,0,0) pressed against a bound with a concave
    // ∇²ρ on y at waypoint 2 of 3: H is indefinite. The direction found has dᵀHd < 0
    // (checked on the assembled 9 × 9 matrix) and does not climb; with the curvature
    // a tenth as strong, H is positive definite and there is none.
    let w: Vec<Vector3<f64>> = (0..5)
        .map(|i| Vector3::new(0.25 * f64::from(i), 0.0, 0.0))
        .collect();
    let near = Clearance {
        distance: 0.1 + 1e-3,
        direction: Vector3::z(),
    };
    let far = Clearance {
        distance: f64::INFINITY,
        direction: Vector3::zeros(),
    };
    let (k, b, mu) = ([far, near, far], [0.0, 0.1, 0.0], 1e-3);
    for (strength, indefinite) in [(3.0, true), (0.3, false)] {
        // −(μ/s)·∇²ρ = −strength on y.
        let hessian = Matrix3::from_diagonal(&Vector3::new(0.0, strength * 1e-3 / mu, 0.0));
        let curv = [None, Some(hessian), None];
        let found = negative_curvature(&w, &k, &b, mu, &curv);
        assert_eq!(found.is_some(), indefinite, "strength {strength}");
        let Some((d, slope, dhd)) = found else {
            continue;
        };
        let mut dense = nalgebra::DMatrix::<f64>::zeros(9, 9);
        for i in 0..3 {
            let mut block = Matrix3::identity() * 4.0;
            if let (Some(h), true) = (curv[i], k[i].distance.is_finite()) {
                let s = k[i].distance - b[i];
                block += k[i].direction * k[i].direction.transpose() * (mu / (s * s));
                block -= h * (mu / s);
            }
            dense.view_mut((3 * i, 3 * i), (3, 3)).copy_from(&block);
            if i + 1 < 3 {
                for c in 0..3 {
                    dense[(3 * i + c, 3 * i + 3 + c)] = -2.0;
                    dense[(3 * i + 3 + c, 3 * i + c)] = -2.0;
                }
            }
        }
        let dv = nalgebra::DVector::from_iterator(9, d.iter().flat_map(|v| v.iter().copied()));
        let quadratic = (dv.transpose() * &dense * &dv)[(0, 0)];
        assert!(
            dhd < 0.0 && (quadratic - dhd).abs() < 1e-9 * dhd.abs(),
            "{quadratic} vs {dhd}"
        );
        assert!(slope <= 0.0);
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

/// The clearances of the interior waypoints of `w` and, for each, the exact `∇²ρ` of a
/// ball's clearance `ρ(p) = ‖p − c‖ − R`: `(I − uuᵀ)/‖p − c‖`, `u` the unit `p − c`.
fn ball_terms(
    world: &SphereWorld,
    w: &[Vector3<f64>],
) -> (Vec<Clearance>, Vec<Option<Matrix3<f64>>>) {
    let c = world.spheres[0].0;
    let inner = &w[1..w.len() - 1];
    let k = inner.iter().map(|p| world.clearance(p)).collect();
    let curv = inner
        .iter()
        .map(|p| {
            let v = p - c;
            let u = v.normalize();
            Some((Matrix3::identity() - u * u.transpose()) / v.norm())
        })
        .collect();
    (k, curv)
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]

    /// `newton_step`'s right-hand side is `−∇F_μ` and its `H` (diagonal blocks from
    /// `hessian`, off-diagonal `−2I`) is `∇²F_μ` when the exact `∇²ρ` is given: both
    /// against central differences of `barrier_merit` (and of the gradient), on random
    /// paths round a ball, each waypoint above its bound.
    #[test]
    fn the_barrier_gradient_and_hessian_are_the_merits_derivatives(
        centre in proptest::array::uniform3(-0.5f64..0.5),
        radius in 0.2f64..0.6,
        offsets in proptest::collection::vec(proptest::array::uniform3(-1.0f64..1.0), 5),
        lifts in proptest::collection::vec(0.05f64..0.5, 5),
        bound_share in 0.1f64..0.9,
        mu in 1e-4f64..1e-1,
        v in proptest::collection::vec(proptest::array::uniform3(-1.0f64..1.0), 3),
    ) {
        let c = Vector3::from(centre);
        let world = SphereWorld::new(
            cdpr_model::Aabb { min: Vector3::repeat(-10.0), max: Vector3::repeat(10.0) },
            vec![(c, radius)],
            0.0,
            0.0,
        );
        // Waypoints at `lift` above the ball in random directions; each bound a share of
        // its clearance below it (slack > 0).
        let w: Vec<Vector3<f64>> = offsets
            .iter()
            .zip(&lifts)
            .map(|(o, lift)| {
                let dir = Vector3::from(*o).try_normalize(1e-6).unwrap_or_else(Vector3::z);
                c + dir * (radius + lift)
            })
            .collect();
        let b: Vec<f64> = lifts[1..4].iter().map(|l| l * bound_share).collect();
        let merit = |w: &[Vector3<f64>]| {
            let (k, _) = ball_terms(&world, w);
            barrier_merit(w, &k, &b, mu)
        };
        let minus_gradient = |w: &[Vector3<f64>]| {
            let (k, curv) = ball_terms(&world, w);
            hessian(w, &k, &b, mu, &curv)
        };
        let (blocks, r) = minus_gradient(&w);
        // ∂F/∂w_ij by central differences, h = 1e-6 m.
        let h = 1e-6;
        for i in 0..3 {
            for j in 0..3 {
                let (mut up, mut down) = (w.clone(), w.clone());
                up[i + 1][j] += h;
                down[i + 1][j] -= h;
                let fd = (merit(&up) - merit(&down)) / (2.0 * h);
                let scale = 1.0 + fd.abs();
                proptest::prop_assert!(
                    (fd + r[i][j]).abs() < 1e-5 * scale,
                    "∂F/∂w[{}][{j}]: differences {fd}, −r {}", i + 1, -r[i][j]
                );
            }
        }
        // H·v against the gradient's central difference along v (interior waypoints).
        let v: Vec<Vector3<f64>> = v.iter().map(|x| Vector3::from(*x)).collect();
        let d: Vec<Matrix3<f64>> = blocks.iter().map(|blk| blk.d).collect();
        let hv = product(&d, &v);
        let eps = 1e-6;
        let moved = |s: f64| {
            let mut m = w.clone();
            for (i, vi) in v.iter().enumerate() {
                m[i + 1] += vi * s;
            }
            minus_gradient(&m).1
        };
        let (r_up, r_down) = (moved(eps), moved(-eps));
        for i in 0..3 {
            let fd = -(r_up[i] - r_down[i]) / (2.0 * eps);
            let scale = 1.0 + fd.norm().max(hv[i].norm());
            proptest::prop_assert!(
                (fd - hv[i]).norm() < 1e-4 * scale,
                "(H·v)[{i}]: differences {fd:?}, H·v {:?}", hv[i]
            );
        }
    }
}
