//! Poses per second: the full tension distribution (J, factorisation, polygon, centroid)
//! and the feasibility query alone (`is_wrench_feasible`), for random S2 poses on a rayon pool.
//!
//! Usage: `cargo run --release -p cdpr-tension --example throughput -- [POSES] [THREADS]`
//! (defaults 1 000 000 poses, 2 threads). Poses: position uniform in
//! `[−1, 1] × [−0.75, 0.75] × [0.5, 1.5]` m, each Euler angle in ±10°, [P2]'s load.

use cdpr_model::{Pose, Scene};
use cdpr_tension::{Method, Policy, TensionProblem, is_wrench_feasible};
use rayon::prelude::*;
use std::path::PathBuf;
use std::time::Instant;

fn pose(k: u64) -> Pose {
    // SplitMix64 of the index: the same poses whatever the thread count.
    let mut s = k.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0xD1B5_4A32_D192_ED03;
    let mut next = || {
        s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = s;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    let deg = 10f64.to_radians();
    Pose::from_array([
        -1.0 + 2.0 * next(),
        -0.75 + 1.5 * next(),
        0.5 + next(),
        deg * (2.0 * next() - 1.0),
        deg * (2.0 * next() - 1.0),
        deg * (2.0 * next() - 1.0),
    ])
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let n: u64 = args
        .next()
        .map(|a| a.parse())
        .transpose()?
        .unwrap_or(1_000_000);
    let threads: usize = args.next().map(|a| a.parse()).transpose()?.unwrap_or(2);
    let file = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/s2_ipanema1.json");
    let scene = Scene::from_file(&file)?;
    let (robot, load) = (&scene.robot, &scene.load);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()?;

    let start = Instant::now();
    let feasible_full: u64 = pool.install(|| {
        (0..n)
            .into_par_iter()
            .map(|k| {
                TensionProblem::at_pose(robot, &pose(k), load)
                    .and_then(|p| p.distribute(Method::Clip, Some(Policy::Centroid)))
                    .map(|d| d.feasible as u64)
                    .unwrap_or(0)
            })
            .sum()
    });
    let full = start.elapsed().as_secs_f64();

    let start = Instant::now();
    let feasible_query: u64 = pool.install(|| {
        (0..n)
            .into_par_iter()
            .map(|k| {
                let p = pose(k);
                let w = robot.external_wrench(&p, load);
                is_wrench_feasible(robot, &p, w.as_slice())
                    .map(u64::from)
                    .unwrap_or(0)
            })
            .sum()
    });
    let query = start.elapsed().as_secs_f64();
    assert_eq!(
        feasible_full, feasible_query,
        "the query and the polygon disagree"
    );
    println!(
        "{n} random S2 poses on {threads} threads: full distribution {:.0} poses/s ({:.3} s), \
         feasibility query {:.0} poses/s ({:.3} s); {feasible_full} feasible",
        n as f64 / full,
        full,
        n as f64 / query,
        query
    );
    Ok(())
}
