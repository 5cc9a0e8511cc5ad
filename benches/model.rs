//! cdpr-model: the wrench matrix and the stiffness of the S2 robot (8 cables, 6-DOF) at
//! [P2]'s pose. Targets (issue 2): J ≤ 0.5 µs, K ≤ 1 µs per pose.

use cdpr_benches::s2;
use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::DVector;
use std::hint::black_box;

fn model(c: &mut Criterion) {
    let (scene, pose) = s2();
    let robot = &scene.robot;
    let tensions = DVector::from_element(robot.cable_count(), 200.0);
    let mut group = c.benchmark_group("model/s2");
    group.bench_function("kinematics", |b| {
        b.iter(|| robot.kinematics(black_box(&pose)).unwrap())
    });
    group.bench_function("wrench_matrix", |b| {
        b.iter(|| robot.wrench_matrix(black_box(&pose)).unwrap())
    });
    group.bench_function("stiffness", |b| {
        b.iter(|| {
            robot
                .stiffness(black_box(&pose), black_box(&tensions))
                .unwrap()
        })
    });
    group.finish();
}

criterion_group!(benches, model);
criterion_main!(benches);
