//! cdpr-tension on the S2 robot (8 cables, 6-DOF, r = 2) at [P2]'s pose and load.
//! Targets (issue 3): full distribution (J, factorisation, polygon, centroid) ≤ 1.5 µs,
//! feasibility only ≤ 0.7 µs (J, w and the query `is_wrench_feasible`); [P2]'s method
//! measured too. The QP row solves the same
//! problem that `benches/peers/qp_tension.py` gives quadprog (dumped by
//! `cargo run -p cdpr-tension --example s2_qp_problem`).

use cdpr_benches::s2;
use cdpr_tension::polygon::{clip, pairwise_hull};
use cdpr_tension::{Method, Policy, TensionProblem, is_wrench_feasible};
use criterion::{Criterion, criterion_group, criterion_main};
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
    group.bench_function("full_distribution_clip_centroid", |b| {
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

criterion_group!(benches, tension);
criterion_main!(benches);
