//! cdpr-reconfig: the particle-swarm engine on the 8-D sphere, 40 particles × 100
//! iterations — the same problem `benches/peers/pso_sphere.py` gives pyswarms, so the two
//! medians compare the engines' overhead.

use cdpr_reconfig::{Evaluation, ParticleSwarm};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn sphere(x: &[f64]) -> Evaluation {
    Evaluation::feasible(x.iter().map(|v| v * v).sum())
}

fn pso(c: &mut Criterion) {
    let mut group = c.benchmark_group("pso");
    // pyswarms' coefficients in the peer script: w = 0.9, c1 = 0.5, c2 = 0.3.
    let like_peer = ParticleSwarm::new(vec![(-5.12, 5.12); 8], 40)
        .with_inertia(0.9)
        .with_cognitive(0.5)
        .with_social(0.3)
        .with_velocity_clamp(1.0)
        .with_max_iterations(100)
        .with_seed(1);
    group.bench_function("sphere8_40x100_pyswarms_coefficients", |b| {
        b.iter(|| black_box(&like_peer).minimize(&sphere).unwrap())
    });
    let defaults = ParticleSwarm::new(vec![(-5.12, 5.12); 8], 40)
        .with_max_iterations(100)
        .with_seed(1);
    group.bench_function("sphere8_40x100_defaults", |b| {
        b.iter(|| black_box(&defaults).minimize(&sphere).unwrap())
    });
    group.finish();
}

criterion_group!(benches, pso);
criterion_main!(benches);
