//! The exact margin (free-tension coordinates, the stack simplex for r ≤ 2) against two
//! references in the null space's coordinates `t = t_p + N·λ`: every vertex of the LP
//! enumerated (exact, a different algorithm in different coordinates) and clarabel's
//! interior point (the general path, kept for r ≥ 3), on random robots and poses.
//!
//! Degenerate cases, skipped and counted: `σ_min(J) < 1e-6·σ_max(J)` (near rank loss, where
//! the two coordinates' pivot tests may disagree on "rank-deficient").

use crate::common::{random_pose, random_robot};
use cdpr_model::{Load, MotionPattern};
use cdpr_tension::NullSpace;
use cdpr_workspace::lp::MaxMinSlack;
use cdpr_workspace::{Condition, StaticFeasibility};
use nalgebra::Matrix3;
use proptest::prelude::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// The margin LP's rows in null-space coordinates (lower, upper per cable), or `None` near
/// rank loss.
fn null_space_rows(
    seed: u64,
    motion: MotionPattern,
    extra: usize,
) -> Option<(usize, Vec<f64>, Vec<f64>, f64)> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let n = motion.dof();
    let robot = random_robot(&mut rng, motion, n + extra);
    let pose = random_pose(&mut rng, motion);
    let j = robot.wrench_matrix(&pose).ok()?;
    let sv = j.to_dmatrix().svd(false, false).singular_values;
    if sv.min() < 1e-6 * sv.max() {
        return None;
    }
    let w = robot.external_wrench(&pose, &Load::default());
    let ns = NullSpace::new(&j, w.as_slice(), &pose).ok()?;
    let (tp, basis) = (ns.t_particular(), ns.basis());
    let r = basis.ncols();
    let (mut a, mut b) = (vec![], vec![]);
    for (i, c) in robot.cables.iter().enumerate() {
        a.extend((0..r).map(|k| basis[(i, k)]));
        b.push(tp[i] - c.t_min);
        a.extend((0..r).map(|k| -basis[(i, k)]));
        b.push(c.t_max - tp[i]);
    }
    let ours = StaticFeasibility::new(&robot, &Load::default())
        .evaluate(&pose)
        .margin;
    Some((r, a, b, ours))
}

/// `max s` s.t. `s ≤ a_kᵀλ + b_k` by enumerating every `r + 1` rows made tight.
fn vertex_enumeration(r: usize, a: &[f64], b: &[f64]) -> f64 {
    let rows = b.len();
    let mut best = f64::NEG_INFINITY;
    let mut consider = |pick: &[usize]| {
        // Solve s − a_kᵀλ = b_k for the picked rows.
        let x: Vec<f64> = if r == 1 {
            let (p, q) = (pick[0], pick[1]);
            let det = a[q] - a[p];
            if det.abs() < 1e-14 {
                return;
            }
            let l = (b[p] - b[q]) / det;
            vec![b[p] + a[p] * l, l]
        } else {
            let m = Matrix3::from_fn(|i, j| if j == 0 { 1.0 } else { -a[pick[i] * 2 + j - 1] });
            let Some(inv) = m.try_inverse() else { return };
            let rhs = nalgebra::Vector3::new(b[pick[0]], b[pick[1]], b[pick[2]]);
            let x = inv * rhs;
            vec![x[0], x[1], x[2]]
        };
        let feasible = (0..rows).all(|k| {
            let v: f64 = (0..r).map(|j| a[k * r + j] * x[1 + j]).sum::<f64>() + b[k];
            x[0] <= v + 1e-10 * (1.0 + v.abs())
        });
        if feasible && x[0] > best {
            best = x[0];
        }
    };
    for p in 0..rows {
        for q in p + 1..rows {
            if r == 1 {
                consider(&[p, q]);
            } else {
                for s in q + 1..rows {
                    consider(&[p, q, s]);
                }
            }
        }
    }
    best
}

fn motion() -> impl Strategy<Value = MotionPattern> {
    prop_oneof![
        Just(MotionPattern::Translational3),
        Just(MotionPattern::Planar3),
        Just(MotionPattern::Spatial6),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 3000, ..ProptestConfig::default() })]

    /// r = 1 and r = 2: the exact margin equals the enumerated optimum to 1e-9 (relative to
    /// 1 + |margin|, N) and clarabel's to its own accuracy.
    #[test]
    fn exact_margin_equals_vertex_enumeration_and_clarabel(
        seed in any::<u64>(), motion in motion(), extra in 1usize..=2,
    ) {
        let Some((r, a, b, ours)) = null_space_rows(seed, motion, extra) else {
            return Ok(()); // degenerate (see the module docs)
        };
        let exact = vertex_enumeration(r, &a, &b);
        prop_assert!((ours - exact).abs() <= 1e-9 * (1.0 + exact.abs()),
            "r = {r}: ours {ours} vs enumeration {exact}");
        let ipm = MaxMinSlack { r, a: &a, b: &b, bound: None }.solve_interior_point().unwrap();
        prop_assert!((ours - ipm).abs() <= 1e-6 * (1.0 + exact.abs()),
            "r = {r}: ours {ours} vs clarabel {ipm}");
    }
}
