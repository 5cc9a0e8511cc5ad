//! The particle swarm on standard test functions with known optima, its constraint
//! handling, its determinism across thread counts, and its errors.

use cdpr_reconfig::{Evaluation, Parallelism, ParticleSwarm, PsoError, StopReason};
use proptest::prelude::*;

fn sphere(x: &[f64]) -> Evaluation {
    Evaluation::feasible(x.iter().map(|v| v * v).sum())
}

fn rosenbrock(x: &[f64]) -> Evaluation {
    Evaluation::feasible(
        x.windows(2)
            .map(|w| 100.0 * (w[1] - w[0] * w[0]).powi(2) + (1.0 - w[0]).powi(2))
            .sum(),
    )
}

fn on_threads<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(f)
}

#[test]
fn finds_the_8d_sphere_minimum() {
    // Tolerance: f ≤ 1e-8, i.e. every coordinate within 1e-4 of the optimum 0.
    let r = ParticleSwarm::new(vec![(-5.12, 5.12); 8], 40)
        .with_max_iterations(400)
        .with_seed(1)
        .minimize(&sphere)
        .unwrap();
    assert!(r.best.objective <= 1e-8, "f = {:e}", r.best.objective);
    assert!(r.position.iter().all(|v| v.abs() <= 1e-4));
}

#[test]
fn finds_the_8d_rosenbrock_minimum() {
    // Tolerance: f ≤ 1e-6 and every coordinate within 1e-3 of the optimum (1, …, 1), for
    // two seeds. The curved valley needs a long run: with 40 particles, 4000 iterations
    // leave f ≈ 1e-4, 20 000 reach f ≈ 1e-13 (seeds 1–4; measured in release).
    for seed in 1..=2 {
        let r = ParticleSwarm::new(vec![(-2.048, 2.048); 8], 40)
            .with_max_iterations(20_000)
            .with_seed(seed)
            .minimize(&rosenbrock)
            .unwrap();
        assert!(
            r.best.objective <= 1e-6,
            "seed {seed}: f = {:e}",
            r.best.objective
        );
        assert!(
            r.position.iter().all(|v| (v - 1.0).abs() <= 1e-3),
            "seed {seed}: x = {:?}",
            r.position
        );
    }
}

#[test]
fn same_result_on_one_and_two_threads() {
    let swarm = ParticleSwarm::new(vec![(-2.048, 2.048); 8], 40)
        .with_max_iterations(100)
        .with_seed(42)
        .with_parallelism(Parallelism::Always);
    let one = on_threads(1, || swarm.minimize(&rosenbrock).unwrap());
    let two = on_threads(2, || swarm.minimize(&rosenbrock).unwrap());
    assert_eq!(one, two);
    let sequential = swarm.clone().with_parallelism(Parallelism::Never);
    assert_eq!(sequential.minimize(&rosenbrock).unwrap(), two);
    let auto = swarm.clone().with_parallelism(Parallelism::Auto);
    assert_eq!(on_threads(2, || auto.minimize(&rosenbrock).unwrap()), two);
    let other_seed = swarm.clone().with_seed(43).minimize(&rosenbrock).unwrap();
    assert_ne!(one.position, other_seed.position, "the seed matters");
}

#[test]
fn constrained_minimum_on_the_disc_boundary() {
    // min x + y  s.t.  x² + y² ≤ 1: the optimum is −√2 at (−1/√2, −1/√2).
    let f = |x: &[f64]| Evaluation::new(x[0] + x[1], (x[0] * x[0] + x[1] * x[1] - 1.0).max(0.0));
    let r = ParticleSwarm::new(vec![(-2.0, 2.0); 2], 40)
        .with_max_iterations(300)
        .with_seed(3)
        .minimize(&f)
        .unwrap();
    assert!(r.best.is_feasible());
    assert!(
        (r.best.objective + 2f64.sqrt()).abs() <= 1e-6,
        "{:?}",
        r.best
    );
}

#[test]
fn infeasible_problems_return_the_least_violation() {
    // x ≥ 3 cannot hold in [−1, 1]: the best is x = 1 with violation 2.
    let f = |x: &[f64]| Evaluation::new(x[0], 3.0 - x[0]);
    let r = ParticleSwarm::new(vec![(-1.0, 1.0)], 10)
        .with_max_iterations(100)
        .minimize(&f)
        .unwrap();
    assert!(!r.best.is_feasible());
    assert!((r.best.violation - 2.0).abs() <= 1e-9 && (r.position[0] - 1.0).abs() <= 1e-9);
}

#[test]
fn a_flat_dimension_stays_fixed_and_nan_is_never_chosen() {
    let f = |x: &[f64]| {
        if x[0] > 0.5 {
            Evaluation::feasible(f64::NAN)
        } else {
            Evaluation::feasible((x[0] - 0.25).powi(2) + x[1])
        }
    };
    let r = ParticleSwarm::new(vec![(0.0, 1.0), (0.7, 0.7)], 20)
        .with_max_iterations(200)
        .with_seed(5)
        .minimize(&f)
        .unwrap();
    assert_eq!(r.position[1], 0.7);
    assert!(r.best.objective.is_finite());
    assert!((r.position[0] - 0.25).abs() <= 1e-4);
}

#[test]
fn stagnation_stops_early() {
    let r = ParticleSwarm::new(vec![(-1.0, 1.0); 2], 10)
        .with_max_iterations(10_000)
        .with_stagnation(20, 1e-12)
        .minimize(&|_: &[f64]| Evaluation::feasible(1.0))
        .unwrap();
    assert_eq!(r.stop, StopReason::Stagnation);
    assert_eq!(r.iterations, 20);
    assert_eq!(r.history.len(), 21);
}

#[test]
fn settings_errors_name_the_setting() {
    let e = ParticleSwarm::new(vec![(0.0, 1.0), (2.0, 1.0)], 5)
        .minimize(&sphere)
        .unwrap_err();
    assert_eq!(
        e,
        PsoError::Bounds {
            dim: 1,
            lo: 2.0,
            hi: 1.0
        }
    );
    let e = ParticleSwarm::new(vec![(0.0, 1.0)], 0)
        .minimize(&sphere)
        .unwrap_err();
    assert_eq!(e, PsoError::Empty { what: "particles" });
    let e = ParticleSwarm::new(vec![(0.0, f64::NAN)], 3)
        .minimize(&sphere)
        .unwrap_err();
    assert!(matches!(e, PsoError::Bounds { dim: 0, .. }));
    let e = ParticleSwarm::new(vec![(0.0, 1.0)], 3)
        .with_inertia(-1.0)
        .minimize(&sphere)
        .unwrap_err();
    assert!(e.to_string().starts_with("inertia"), "{e}");
    let e = ParticleSwarm::new(vec![(0.0, 1.0)], 3)
        .with_initial_positions(vec![vec![0.5, 0.5]])
        .minimize(&sphere)
        .unwrap_err();
    assert!(matches!(e, PsoError::Initial { index: 0, .. }));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn history_never_worsens_and_positions_stay_in_bounds(
        seed in 0u64..1000,
        start in prop::collection::vec(-3.0..3.0f64, 4),
        particles in 1usize..12,
    ) {
        let bounds = vec![(-2.0, 2.0), (-1.0, 0.5), (0.0, 3.0), (-2.0, 2.0)];
        let f = |x: &[f64]| Evaluation::new(rosenbrock(x).objective, (x[0] + x[1] - 1.0).max(0.0));
        let r = ParticleSwarm::new(bounds.clone(), particles)
            .with_max_iterations(30)
            .with_seed(seed)
            .with_initial_positions(vec![start.clone()])
            .minimize(&f)
            .unwrap();
        for w in r.history.windows(2) {
            prop_assert!(!w[0].better_than(&w[1]), "the global best got worse");
        }
        for (v, (lo, hi)) in r.position.iter().zip(&bounds) {
            prop_assert!(v >= lo && v <= hi);
        }
        // The seeded start (clamped) was evaluated: the best is at least as good.
        let clamped: Vec<f64> = start.iter().zip(&bounds).map(|(v, (lo, hi))| v.clamp(*lo, *hi)).collect();
        prop_assert!(!f(&clamped).better_than(&r.best));
        prop_assert_eq!(r.best, f(&r.position));
    }
}
