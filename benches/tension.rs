//! cdpr-tension on the S2 robot (8 cables, 6-DOF, r = 2) at [P2]'s pose and load.
//! Targets (issue 18): full distribution from the pose (J, factorisation, polygon,
//! centroid: `centroid_tensions_at_pose`, on the stack) ≤ 0.8 µs, feasibility from the
//! pose (J, w and the query: `is_feasible_at_pose`) ≤ 0.3 µs; both allocate nothing
//! (`crates/cdpr-tension/tests/no_allocation.rs` counts the same calls). The owning path
//! (`TensionProblem::at_pose(…).distribute(…)`, which returns the problem and the polygon)
//! and the query from a given `w` are timed beside them; [P2]'s method measured too. The
//! QP row solves the same problem that `benches/peers/qp_tension.py` gives quadprog
//! (dumped by `cargo run -p cdpr-tension --example s2_qp_problem`).

use cdpr_benches::{fixture, s2};
use cdpr_model::{Pose, Scene, WrenchMatrix};
use cdpr_tension::polygon::{clip, pairwise_hull};
use cdpr_tension::{
    LpSolver, Method, NullSpace, Policy, TensionProblem, centroid_tensions_at_pose,
    is_feasible_at_pose, is_wrench_feasible,
};
use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::{DMatrix, DVector, SMatrix, SVector, Vector3};
use std::hint::black_box;

fn tension(c: &mut Criterion) {
    let (scene, pose) = s2();
    let (robot, load) = (&scene.robot, &scene.load);
    let ns = TensionProblem::at_pose(robot, &pose, load).unwrap();
    let j = ns.wrench_matrix().clone();
    let w = ns.wrench().clone();
    let (t_min, t_max) = (ns.t_min().clone(), ns.t_max().clone());
    let zeros = vec![0.0; ns.cable_count()];
    let mut group = c.benchmark_group("tension/s2");
    let mut t = [0.0; 8];
    group.bench_function("full_distribution_clip_centroid", |b| {
        b.iter(|| {
            centroid_tensions_at_pose(robot, black_box(&pose), load, black_box(&mut t)).unwrap()
        })
    });
    group.bench_function("owning_distribution_clip_centroid", |b| {
        b.iter(|| {
            TensionProblem::at_pose(robot, black_box(&pose), load)
                .unwrap()
                .distribute(Method::Clip, Some(Policy::Centroid))
                .unwrap()
        })
    });
    group.bench_function("full_distribution_pairwise_centroid", |b| {
        b.iter(|| {
            TensionProblem::at_pose(robot, black_box(&pose), load)
                .unwrap()
                .distribute(Method::PairwiseHull, Some(Policy::Centroid))
                .unwrap()
        })
    });
    group.bench_function("feasibility", |b| {
        b.iter(|| is_feasible_at_pose(robot, black_box(&pose), load).unwrap())
    });
    group.bench_function("feasibility_from_wrench", |b| {
        b.iter(|| {
            let w = robot.external_wrench(black_box(&pose), load);
            is_wrench_feasible(robot, black_box(&pose), w.as_slice()).unwrap()
        })
    });
    group.bench_function("feasibility_via_null_space", |b| {
        b.iter(|| {
            TensionProblem::at_pose(robot, black_box(&pose), load)
                .unwrap()
                .is_feasible()
        })
    });
    group.bench_function("wrench_matrix_and_wrench_only", |b| {
        b.iter(|| {
            let j = robot.wrench_matrix(black_box(&pose)).unwrap();
            (j, robot.external_wrench(black_box(&pose), load))
        })
    });
    group.bench_function("null_space_only", |b| {
        b.iter(|| TensionProblem::at_pose(robot, black_box(&pose), load).unwrap())
    });
    group.bench_function("polygon_clip_from_null_space", |b| {
        b.iter(|| {
            let p = clip(&black_box(&ns).half_planes().unwrap());
            p.centroid()
        })
    });
    group.bench_function("polygon_pairwise_from_null_space", |b| {
        b.iter(|| {
            let p = pairwise_hull(&black_box(&ns).half_planes().unwrap());
            p.centroid()
        })
    });
    group.bench_function("qp_min_norm_from_j_w", |b| {
        b.iter(|| {
            let ns = TensionProblem::new(
                &j,
                black_box(w.as_slice()),
                t_min.as_slice(),
                t_max.as_slice(),
                pose,
            )
            .unwrap();
            ns.qp(&zeros).unwrap()
        })
    });
    group.bench_function("closed_form", |b| {
        b.iter(|| {
            TensionProblem::at_pose(robot, black_box(&pose), load)
                .unwrap()
                .closed_form()
        })
    });
    group.finish();
}

/// `t_p` and `N` through nalgebra's `ColPivQR` of `Jᵀ` on heap matrices: `Jᵀ·P = Q·R`,
/// `Rᵀ·y = −Pᵀ·w`, `t_p = Q₁·y`, `N = Q₂` (the full `Q` from `Qᵀ·I`).
fn col_piv_dynamic(j: &WrenchMatrix, w: &[f64]) -> (DVector<f64>, DMatrix<f64>) {
    let jd = j.to_dmatrix();
    let (n, m) = jd.shape();
    let qr = jd.transpose().col_piv_qr();
    let mut qt = DMatrix::identity(m, m);
    qr.q_tr_mul(&mut qt);
    let mut b = -DVector::from_column_slice(w);
    qr.p().permute_rows(&mut b);
    let r = qr.r();
    let y = r.tr_solve_upper_triangular(&b).expect("full rank");
    let t_p = qt.rows(0, n).tr_mul(&y);
    (t_p, qt.rows(n, m - n).transpose())
}

/// [`col_piv_dynamic`] on stack matrices of the sizes fixed at compile time (`$m`
/// cables, `$n` wrench components), with the same heap outputs as ours. (A macro: the
/// decomposition's dimension bounds do not hold for generic `const` sizes.)
macro_rules! col_piv_static {
    ($name:ident, $m:literal, $n:literal) => {
        fn $name(j: &WrenchMatrix, w: &[f64]) -> (DVector<f64>, DMatrix<f64>) {
            // Jᵀ straight from J's column-major storage (no heap copy).
            let js = match j {
                WrenchMatrix::Three(j) => j.as_slice(),
                WrenchMatrix::Six(j) => j.as_slice(),
            };
            let jt = SMatrix::<f64, $m, $n>::from_fn(|i, k| js[i * $n + k]);
            let qr = jt.col_piv_qr();
            let mut qt = SMatrix::<f64, $m, $m>::identity();
            qr.q_tr_mul(&mut qt);
            let mut b = -SVector::<f64, $n>::from_column_slice(w);
            qr.p().permute_rows(&mut b);
            let y = qr.r().tr_solve_upper_triangular(&b).expect("full rank");
            let t_p = qt.fixed_rows::<$n>(0).tr_mul(&y);
            let basis = DMatrix::from_fn($m, $m - $n, |i, k| qt[($n + k, i)]);
            (DVector::from_column_slice(t_p.as_slice()), basis)
        }
    };
}
col_piv_static!(col_piv_static_8x6, 8, 6);
col_piv_static!(col_piv_static_4x3, 4, 3);

/// Asserts that two factorisations describe the same null space: equal `t_p` and equal
/// projectors `N·Nᵀ` (the bases may differ by an orthogonal `r × r` factor).
fn same_null_space(ours: &NullSpace, (t_p, basis): &(DVector<f64>, DMatrix<f64>)) {
    assert!((ours.t_particular() - t_p).norm() <= 1e-9 * (1.0 + t_p.norm()));
    let (a, b) = (ours.basis(), basis);
    assert!((a * a.transpose() - b * b.transpose()).norm() <= 1e-9);
}

/// Our pivoted QR (`NullSpace::new`) against nalgebra's `ColPivQR`, on S2 (8 cables,
/// 6-DOF) and on S1 (4 cables, 3-DOF), from `J` and `w` to `t_p` and `N`.
fn null_space_qr(c: &mut Criterion) {
    let (scene, pose) = s2();
    let j6 = scene.robot.wrench_matrix(&pose).unwrap();
    let w6 = scene.robot.external_wrench(&pose, &scene.load);
    let s1 = fixture("s1_paper.json").scene;
    let pose1 = s1.default_pose().expect("S1 names a pose");
    let j3 = s1.robot.wrench_matrix(&pose1).unwrap();
    let w3 = s1.robot.external_wrench(&pose1, &s1.load);
    let ours6 = NullSpace::new(&j6, w6.as_slice(), &pose).unwrap();
    let ours3 = NullSpace::new(&j3, w3.as_slice(), &pose1).unwrap();
    same_null_space(&ours6, &col_piv_dynamic(&j6, w6.as_slice()));
    same_null_space(&ours6, &col_piv_static_8x6(&j6, w6.as_slice()));
    same_null_space(&ours3, &col_piv_dynamic(&j3, w3.as_slice()));
    same_null_space(&ours3, &col_piv_static_4x3(&j3, w3.as_slice()));
    let mut group = c.benchmark_group("tension/null_space_qr");
    let cases: [(&str, &WrenchMatrix, &DVector<f64>, &Pose); 2] =
        [("8x6", &j6, &w6, &pose), ("4x3", &j3, &w3, &pose1)];
    for (size, j, w, pose) in cases {
        group.bench_function(format!("ours_{size}"), |b| {
            b.iter(|| NullSpace::new(black_box(j), w.as_slice(), pose).unwrap())
        });
        group.bench_function(format!("colpiv_dynamic_{size}"), |b| {
            b.iter(|| col_piv_dynamic(black_box(j), w.as_slice()))
        });
    }
    group.bench_function("colpiv_static_8x6", |b| {
        b.iter(|| col_piv_static_8x6(black_box(&j6), w6.as_slice()))
    });
    group.bench_function("colpiv_static_4x3", |b| {
        b.iter(|| col_piv_static_4x3(black_box(&j3), w3.as_slice()))
    });
    group.finish();
}

/// `scene` at `pose` with copies of its first `extra` cables whose anchors are moved by
/// `to`: redundancy `r + extra`.
fn with_more_cables(
    mut scene: Scene,
    pose: Pose,
    extra: usize,
    to: impl Fn(Vector3<f64>) -> Vector3<f64>,
) -> TensionProblem {
    let more: Vec<_> = scene.robot.cables[..extra]
        .iter()
        .map(|c| c.with_anchor(to(c.anchor)))
        .collect();
    scene.robot.cables.extend(more);
    TensionProblem::at_pose(&scene.robot, &pose, &scene.load).unwrap()
}

/// The min-sum LP for r ≥ 3 by vertex enumeration and by clarabel, from the problem to
/// the tensions: S2 with 9, 10 and 12 cables (6-DOF; r = 3, 4, 6; the new anchors at
/// 1.1·x, 0.9·y of the first corners, 1 m high) and S1 with 6 (3-DOF, r = 3; the new
/// anchors above the first two, 2.64 m high).
fn min_sum_lp(c: &mut Criterion) {
    let (s2_scene, s2_pose) = s2();
    let s1 = fixture("s1_paper.json").scene;
    let s1_pose = s1.default_pose().expect("S1 names a pose");
    let mut problems: Vec<TensionProblem> = [1, 2, 4]
        .map(|extra| {
            with_more_cables(s2_scene.clone(), s2_pose, extra, |a| {
                Vector3::new(1.1 * a.x, 0.9 * a.y, 1.0)
            })
        })
        .into();
    problems.push(with_more_cables(s1, s1_pose, 2, |a| {
        Vector3::new(a.x, a.y, 2.64)
    }));
    let mut group = c.benchmark_group("tension/min_sum");
    for p in &problems {
        let (r, m) = (p.redundancy(), p.cable_count());
        let exact = p.min_sum_with(LpSolver::VertexEnumeration).unwrap();
        let ipm = p.min_sum_with(LpSolver::InteriorPoint).unwrap();
        let (exact, ipm) = (exact.expect("feasible"), ipm.expect("feasible"));
        assert!((exact.tensions.sum() - ipm.tensions.sum()).abs() <= 1e-9 * p.scale());
        group.sample_size(if r == 6 { 10 } else { 100 });
        for solver in [LpSolver::VertexEnumeration, LpSolver::InteriorPoint] {
            let name = match solver {
                LpSolver::VertexEnumeration => "enumeration",
                LpSolver::InteriorPoint => "interior_point",
            };
            group.bench_function(format!("{name}_r{r}_m{m}"), |b| {
                b.iter(|| black_box(p).min_sum_with(solver).unwrap())
            });
        }
    }
    group.finish();
}

criterion_group!(benches, tension, null_space_qr, min_sum_lp);
criterion_main!(benches);
