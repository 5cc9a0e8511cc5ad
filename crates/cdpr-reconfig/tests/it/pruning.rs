//! The segment problem's early stop (`Objective::evaluate_unless_worse`) on S1's bench
//! segment: a candidate it gives up on is never better than the bound by the full
//! evaluation, one it finishes has the full evaluation's value, and the swarm's result is
//! the same, every field and the whole history, with the stop and without it.

use cdpr_collide::Collider;
use cdpr_model::scene::parse_section;
use cdpr_model::{Pose, Scene};
use cdpr_reconfig::{Evaluation, Objective, ParticleSwarm, ReconfigSettings, SegmentProblem};
use nalgebra::Vector3;
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};
use std::sync::atomic::{AtomicUsize, Ordering};

const S1: &str = include_str!("../../../../fixtures/s1_reconfigurable.json");

fn s1() -> (Scene, Collider, ReconfigSettings) {
    let scene = Scene::from_json_str(S1).unwrap();
    let collider = Collider::from_scene(&scene).unwrap();
    let config = parse_section(S1, "reconfig").unwrap().unwrap_or_default();
    (scene, collider, config)
}

/// The bench's segment: z 0.35 → 0.40 m on the cylinder's +y side.
fn segment<'a>(
    scene: &'a Scene,
    collider: &'a Collider,
    config: &'a ReconfigSettings,
) -> SegmentProblem<'a> {
    SegmentProblem {
        robot: &scene.robot,
        collider,
        load: &scene.load,
        config,
        index: 0,
        from: Pose::from_position(Vector3::new(1.4, 1.2, 0.35)),
        to: Pose::from_position(Vector3::new(1.4, 1.2, 0.4)),
    }
}

/// The problem without its early stop (the trait's default, a full evaluation), counting
/// nothing; and with it, counting the candidates given up.
struct Full<'a>(&'a SegmentProblem<'a>);

impl Objective for Full<'_> {
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        self.0.evaluate(x)
    }
}

struct Counting<'a>(&'a SegmentProblem<'a>, AtomicUsize);

impl Objective for Counting<'_> {
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        self.0.evaluate(x)
    }
    fn evaluate_unless_worse(&self, x: &[f64], bound: &Evaluation) -> Option<Evaluation> {
        let e = self.0.evaluate_unless_worse(x, bound);
        if e.is_none() {
            self.1.fetch_add(1, Ordering::Relaxed);
        }
        e
    }
}

#[test]
fn a_candidate_given_up_is_never_better_than_the_bound() {
    let (scene, collider, config) = s1();
    let problem = segment(&scene, &collider, &config);
    let bounds = problem.bounds();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut random = || -> Vec<f64> {
        let u = |r: &mut ChaCha8Rng| (r.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        bounds
            .iter()
            .map(|(lo, hi)| lo + (hi - lo) * u(&mut rng))
            .collect()
    };
    // Bounds: values of other candidates (feasible and not), and the extremes.
    let mut bounds_seen = vec![Evaluation::new(f64::INFINITY, f64::INFINITY)];
    let (mut given_up, mut finished) = (0, 0);
    for _ in 0..300 {
        let x = random();
        let full = problem.evaluate(&x);
        for bound in &bounds_seen {
            match problem.evaluate_unless_worse(&x, bound) {
                Some(e) => {
                    assert_eq!(e, full);
                    finished += 1;
                }
                None => {
                    assert!(!full.better_than(bound), "{full:?} beats {bound:?}");
                    given_up += 1;
                }
            }
        }
        if bounds_seen.len() < 12 {
            bounds_seen.push(full);
        }
    }
    assert!(bounds_seen.iter().any(Evaluation::is_feasible));
    assert!(bounds_seen.iter().any(|b| !b.is_feasible()));
    assert!(given_up > 100 && finished > 100, "{given_up} / {finished}");
}

#[test]
fn the_swarm_finds_the_same_with_the_early_stop_and_without() {
    let (scene, collider, config) = s1();
    let problem = segment(&scene, &collider, &config);
    let swarm = ParticleSwarm::new(problem.bounds(), config.particles)
        .with_max_iterations(25)
        .with_seed(config.seed)
        .with_initial_positions(vec![problem.current()]);
    let counting = Counting(&problem, AtomicUsize::new(0));
    let stopped = swarm.minimize(&counting).unwrap();
    let full = swarm.minimize(&Full(&problem)).unwrap();
    assert_eq!(stopped, full);
    assert!(full.best.is_feasible());
    let given_up = counting.1.load(Ordering::Relaxed);
    assert!(
        given_up > full.evaluations / 4,
        "{given_up} of {}",
        full.evaluations
    );
}
