//! The static-feasibility margin and the wrench-closure verdict against LPs in another
//! form: clarabel over the tensions themselves (`max s` s.t. `J t = −w`,
//! `t_min + s ≤ t ≤ t_max − s`; and `max s` s.t. `J t = 0`, `s ≤ t ≤ 1`), for random
//! robots of every motion pattern with m = n+1 … n+4 cables.

use crate::common::{random_pose, random_robot};
use cdpr_model::{Load, MotionPattern};
use cdpr_workspace::{Condition, StaticFeasibility, WrenchClosure};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};
use nalgebra::DMatrix;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// clarabel on `max s` over `x = (t, s)` s.t. `J t = rhs`, `lo + s ≤ t ≤ hi − s`
/// (`hi = None`: `s ≤ t ≤ 1`, the closure form). `None` when J t = rhs has no solution.
fn tension_space_lp(j: &DMatrix<f64>, rhs: &[f64], lo: &[f64], hi: Option<&[f64]>) -> Option<f64> {
    let (n, m) = j.shape();
    let nv = m + 1;
    // Rows: n equalities, then m lower, m upper.
    let mut dense = DMatrix::<f64>::zeros(n + 2 * m, nv);
    let mut b = vec![0.0; n + 2 * m];
    for r in 0..n {
        for c in 0..m {
            dense[(r, c)] = j[(r, c)];
        }
        b[r] = rhs[r];
    }
    for i in 0..m {
        // lo_i + s − t_i ≤ 0  →  −t_i + s ≤ −lo_i
        dense[(n + i, i)] = -1.0;
        dense[(n + i, m)] = 1.0;
        b[n + i] = -lo[i];
        // t_i + s ≤ hi_i   (closure: t_i ≤ 1)
        dense[(n + m + i, i)] = 1.0;
        dense[(n + m + i, m)] = if hi.is_some() { 1.0 } else { 0.0 };
        b[n + m + i] = hi.map_or(1.0, |h| h[i]);
    }
    let mut colptr = vec![];
    let mut rowval = vec![];
    let mut nzval = vec![];
    for c in 0..nv {
        colptr.push(rowval.len());
        for r in 0..n + 2 * m {
            if dense[(r, c)] != 0.0 {
                rowval.push(r);
                nzval.push(dense[(r, c)]);
            }
        }
    }
    colptr.push(rowval.len());
    let a = CscMatrix::new(n + 2 * m, nv, colptr, rowval, nzval);
    let mut c = vec![0.0; nv];
    c[m] = -1.0;
    let p = CscMatrix::zeros((nv, nv));
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .build()
        .unwrap();
    let cones = [
        SupportedConeT::ZeroConeT(n),
        SupportedConeT::NonnegativeConeT(2 * m),
    ];
    let mut solver = DefaultSolver::new(&p, &c, &a, &b, &cones, settings).unwrap();
    solver.solve();
    matches!(
        solver.solution.status,
        SolverStatus::Solved | SolverStatus::AlmostSolved
    )
    .then(|| solver.solution.x[m])
}

const POSES_PER_PATTERN: usize = 10_000;

#[test]
fn static_margin_agrees_with_a_tension_space_lp() {
    let mut rng = ChaCha8Rng::seed_from_u64(14);
    for motion in [
        MotionPattern::Translational3,
        MotionPattern::Planar3,
        MotionPattern::Spatial6,
    ] {
        let n = motion.dof();
        let (mut compared, mut feasible, mut disagreements) = (0, 0, vec![]);
        for sample in 0..POSES_PER_PATTERN {
            let m = n + 1 + sample % 4;
            let robot = random_robot(&mut rng, motion, m);
            let pose = random_pose(&mut rng, motion);
            let v = StaticFeasibility::new(&robot, &Load::default()).evaluate(&pose);
            let Ok(j) = robot.wrench_matrix(&pose) else {
                continue;
            };
            let jd = j.to_dmatrix();
            if jd.clone().svd(false, false).singular_values.min() < 1e-6 {
                continue;
            }
            let w = robot.external_wrench(&pose, &Load::default());
            let rhs: Vec<f64> = w.iter().map(|x| -x).collect();
            let lo: Vec<f64> = robot.cables.iter().map(|c| c.t_min).collect();
            let hi: Vec<f64> = robot.cables.iter().map(|c| c.t_max).collect();
            let Some(reference) = tension_space_lp(&jd, &rhs, &lo, Some(&hi)) else {
                continue;
            };
            compared += 1;
            feasible += usize::from(reference > 0.0);
            // Verdicts agree away from the boundary; margins agree to solver accuracy.
            if reference.abs() > 1e-9 && (reference >= 0.0) != v.feasible
                || (reference - v.margin).abs() > 1e-5 * (1.0 + reference.abs())
            {
                disagreements.push((m, pose, v.margin, reference));
            }
        }
        assert!(
            compared >= POSES_PER_PATTERN * 9 / 10,
            "{motion:?}: only {compared} compared"
        );
        assert!(
            feasible > 0 && feasible < compared,
            "{motion:?}: {feasible}/{compared} feasible: the test needs both kinds"
        );
        assert!(
            disagreements.is_empty(),
            "{motion:?}: {} disagreements, first {:?}",
            disagreements.len(),
            disagreements[0]
        );
    }
}

#[test]
fn wrench_closure_agrees_with_a_positive_null_vector_lp() {
    let mut rng = ChaCha8Rng::seed_from_u64(15);
    for motion in [
        MotionPattern::Translational3,
        MotionPattern::Planar3,
        MotionPattern::Spatial6,
    ] {
        let n = motion.dof();
        let (mut compared, mut closed) = (0, 0);
        for sample in 0..2_000 {
            let m = n + 1 + sample % 4;
            let robot = random_robot(&mut rng, motion, m);
            let pose = random_pose(&mut rng, motion);
            let Ok(j) = robot.wrench_matrix(&pose) else {
                continue;
            };
            let jd = j.to_dmatrix();
            if jd.clone().svd(false, false).singular_values.min() < 1e-6 {
                continue;
            }
            let zero = vec![0.0; n];
            let lo = vec![0.0; m];
            let reference = tension_space_lp(&jd, &zero, &lo, None).unwrap();
            // The reference is ≥ 0 (t = 0 is feasible) and 0 exactly without closure;
            // skip the thin band in between.
            if reference > 1e-12 && reference < 1e-7 {
                continue;
            }
            compared += 1;
            closed += usize::from(reference > 1e-7);
            let v = WrenchClosure::new(&robot).evaluate(&pose);
            assert_eq!(
                v.feasible,
                reference > 1e-7,
                "{motion:?} m={m} {pose:?}: margin {} vs LP {reference}",
                v.margin
            );
        }
        assert!(
            closed > 0 && closed < compared,
            "{motion:?}: {closed}/{compared} in closure"
        );
    }
}
