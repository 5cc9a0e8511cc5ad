//! cdpr-reconfig: the particle-swarm engine on the 8-D sphere, 40 particles × 100
//! iterations — the same problem `benches/peers/pso_sphere.py` gives pyswarms, so the two
//! medians compare the engines' overhead.

use cdpr_benches::fixture;
use cdpr_collide::Collider;
use cdpr_model::Pose;
use cdpr_reconfig::{Evaluation, Parallelism, ParticleSwarm, SegmentProblem};
use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Vector3;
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

/// One S1 reconfiguration: the moved goal's last segment (z 0.35 → 0.40 m on the
/// cylinder's +y side), where cable 1 touches the cylinder with the initial anchors;
/// 40 particles × 100 iterations, as the fixture says. Target ≤ 10 ms on 2 cores (issue 18).
/// Two rows: the default ([`Parallelism::Auto`], which splits S1's sweeps across rayon's
/// pool; `RAYON_NUM_THREADS` sets its size) and the same swarm on one thread
/// ([`Parallelism::Never`]), so that what the split gains or costs shows.
fn s1_reconfiguration(c: &mut Criterion) {
    let file = fixture("s1_reconfigurable.json");
    let scene = &file.scene;
    let collider = Collider::from_scene(scene).unwrap();
    let config = file.reconfig_settings();
    let problem = SegmentProblem {
        robot: &scene.robot,
        collider: &collider,
        load: &scene.load,
        config: &config,
        index: 0,
        from: Pose::from_position(Vector3::new(1.4, 1.2, 0.35)),
        to: Pose::from_position(Vector3::new(1.4, 1.2, 0.4)),
    };
    let swarm = ParticleSwarm::new(problem.bounds(), config.particles)
        .with_max_iterations(config.iterations)
        .with_seed(config.seed)
        .with_initial_positions(vec![problem.current()]);
    let mut group = c.benchmark_group("reconfig/s1");
    group.sample_size(20);
    group.bench_function("one_reconfiguration_40x100", |b| {
        b.iter(|| swarm.minimize(&problem).unwrap())
    });
    let sequential = swarm.clone().with_parallelism(Parallelism::Never);
    group.bench_function("one_reconfiguration_40x100_sequential", |b| {
        b.iter(|| sequential.minimize(&problem).unwrap())
    });
    // Two evaluation rows, each checked to be what it names: a typical evaluation (the
    // reconfiguration's feasible optimum, which runs every check) and the early exit
    // (the initial anchors, infeasible on this segment, which stop after the checks at
    // the path points and the sweeps). Both are full evaluations (`evaluate`): inside the
    // swarm most candidates stop sooner, against their particle's best
    // (`evaluate_unless_worse`).
    let typical = swarm.minimize(&problem).unwrap();
    assert_eq!(
        typical.best.violation, 0.0,
        "the typical row wants a feasible candidate"
    );
    let initial = problem.current();
    let early = cdpr_reconfig::Objective::evaluate(&problem, &initial);
    assert!(
        early.violation > 0.0,
        "the early-exit row wants an infeasible candidate"
    );
    group.bench_function("one_evaluation_typical_feasible", |b| {
        b.iter(|| cdpr_reconfig::Objective::evaluate(&problem, black_box(&typical.position)))
    });
    group.bench_function("one_evaluation_early_exit_infeasible", |b| {
        b.iter(|| cdpr_reconfig::Objective::evaluate(&problem, black_box(&initial)))
    });
    group.finish();
}

criterion_group!(benches, pso, s1_reconfiguration);
criterion_main!(benches);
