//! One S1 reconfiguration, as `benches/reconfig.rs` times it (`reconfig/s1/
//! one_reconfiguration_40x100`): the moved goal's last segment (z 0.35 → 0.40 m on the
//! cylinder's +y side), 40 particles × 100 iterations. Prints the result so that two builds
//! can be compared value for value, and runs it `N` times (first argument, default 1) for
//! a profiler: `RAYON_NUM_THREADS=1 valgrind --tool=callgrind
//! target/release/examples/s1_reconfiguration`. The second argument, `auto` (default),
//! `always` or `never`, sets where the evaluations run ([`Parallelism`]), to compare the
//! sequential sweep with rayon's (`RAYON_NUM_THREADS` sets the pool's size); the best run's
//! time is printed besides the mean, as the least disturbed by other load. A third argument
//! replaces the fixture's 100 iterations (0: the initial sweep alone, whose time decides
//! [`Parallelism::Auto`]).

use cdpr_collide::Collider;
use cdpr_model::scene::parse_section;
use cdpr_model::{Pose, Scene};
use cdpr_reconfig::{Parallelism, ParticleSwarm, ReconfigSettings, SegmentProblem};
use nalgebra::Vector3;

fn main() {
    let text = include_str!("../../../fixtures/s1_reconfigurable.json");
    let scene = Scene::from_json_str(text).expect("the fixture parses");
    let config: ReconfigSettings = parse_section(text, "reconfig")
        .expect("the reconfig section parses")
        .unwrap_or_default();
    let collider = Collider::from_scene(&scene).expect("the obstacles are valid");
    let problem = SegmentProblem {
        robot: &scene.robot,
        collider: &collider,
        load: &scene.load,
        config: &config,
        index: 0,
        from: Pose::from_position(Vector3::new(1.4, 1.2, 0.35)),
        to: Pose::from_position(Vector3::new(1.4, 1.2, 0.4)),
    };
    let args: Vec<String> = std::env::args().collect();
    let runs: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(1);
    let parallelism = match args.get(2).map(String::as_str) {
        None | Some("auto") => Parallelism::Auto,
        Some("always") => Parallelism::Always,
        Some("never") => Parallelism::Never,
        Some(other) => panic!("mode {other}: want auto, always or never"),
    };
    let swarm = ParticleSwarm::new(problem.bounds(), config.particles)
        .with_max_iterations(args.get(3).map_or(config.iterations, |a| {
            a.parse().expect("the third argument is an iteration count")
        }))
        .with_seed(config.seed)
        .with_initial_positions(vec![problem.current()])
        .with_parallelism(parallelism);
    let mut result = None;
    let mut times = Vec::with_capacity(runs);
    for _ in 0..runs {
        let start = std::time::Instant::now();
        result = Some(
            swarm
                .minimize(&problem)
                .expect("the swarm's settings are valid"),
        );
        times.push(start.elapsed().as_secs_f64() * 1e3);
    }
    let r = result.expect("at least one run");
    times.sort_by(f64::total_cmp);
    let mean = times.iter().sum::<f64>() / runs as f64;
    println!(
        "objective {:?} violation {:?} evaluations {} (ms per run: mean {mean:.3}, median {:.3}, best {:.3})",
        r.best.objective,
        r.best.violation,
        r.evaluations,
        times[runs / 2],
        times[0]
    );
    println!("position {:?}", r.position);
}
