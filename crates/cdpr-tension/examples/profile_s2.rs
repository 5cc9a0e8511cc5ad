//! A fixed workload for instruction-count profiling (`valgrind --tool=callgrind`): the S2
//! robot (8 cables, 6-DOF, r = 2) at `N` poses near its analysis pose, one of the tension
//! hot paths per run.
//!
//! Usage: `cargo run --release -p cdpr-tension --example profile_s2 -- MODE [N]` with MODE
//! `full` (J, QR, clip polygon, centroid), `centroid_at_pose` (the same on the stack,
//! `centroid_tensions_at_pose`), `feasible` (`external_wrench` +
//! `is_wrench_feasible`), `feasible_at_pose` (`is_feasible_at_pose`) or `wrench` (J only).

use cdpr_model::{Pose, Scene};
use cdpr_tension::{
    Method, Policy, TensionProblem, centroid_tensions_at_pose, is_feasible_at_pose,
    is_wrench_feasible,
};
use std::hint::black_box;
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let mode = args.next().unwrap_or_else(|| "full".into());
    let n: usize = args
        .next()
        .map(|a| a.parse())
        .transpose()?
        .unwrap_or(10_000);
    let file = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/s2_ipanema1.json");
    let scene = Scene::from_file(&file)?;
    let (robot, load) = (&scene.robot, &scene.load);
    let base = scene
        .default_pose()
        .ok_or("S2 names its analysis pose")?
        .to_array();
    let pose = |k: usize| {
        let d = 1e-3 * ((k % 101) as f64 - 50.0);
        Pose::from_array([
            base[0] + d,
            base[1] - d,
            base[2] + 0.5 * d,
            base[3],
            base[4],
            base[5],
        ])
    };
    let mut count = 0usize;
    let mut t = [0.0; 8];
    for k in 0..n {
        let p = black_box(pose(k));
        let ok = match mode.as_str() {
            "full" => {
                TensionProblem::at_pose(robot, &p, load)?
                    .distribute(Method::Clip, Some(Policy::Centroid))?
                    .feasible
            }
            "centroid_at_pose" => centroid_tensions_at_pose(robot, &p, load, &mut t)?.is_some(),
            "feasible" => {
                let w = robot.external_wrench(&p, load);
                is_wrench_feasible(robot, &p, w.as_slice())?
            }
            "feasible_at_pose" => is_feasible_at_pose(robot, &p, load)?,
            "wrench" => black_box(robot.wrench_matrix(&p)?).cable_count() == 8,
            other => return Err(format!("unknown mode {other}").into()),
        };
        count += usize::from(ok);
    }
    println!("{mode}: {count} of {n} feasible");
    Ok(())
}
