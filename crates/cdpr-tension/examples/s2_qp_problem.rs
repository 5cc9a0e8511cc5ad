//! Writes the S2 tension QP at [P2]'s pose and load as JSON — `j` (6 × 8, rows), `w`,
//! `t_min`, `t_max` and cdpr's minimum-norm answer `t` — so that a peer solver
//! (`benches/peers/qp_tension.py`) solves exactly the same problem:
//! `min ‖t‖²` s.t. `J·t + w = 0`, `t_min ≤ t ≤ t_max`.
//!
//! Usage: `cargo run -p cdpr-tension --example s2_qp_problem -- [OUT.json]` (stdout by
//! default).

use cdpr_model::Scene;
use cdpr_tension::TensionProblem;
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let file = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/s2_ipanema1.json");
    let scene = Scene::from_file(&file)?;
    let pose = scene.default_pose().ok_or("S2 names no pose")?;
    let ns = TensionProblem::at_pose(&scene.robot, &pose, &scene.load)?;
    let m = ns.cable_count();
    let (t, _) = ns.qp(&vec![0.0; m])?.ok_or("S2 is infeasible")?;
    let doc = serde_json::json!({
        "problem": "min |t|^2 s.t. J t + w = 0, t_min <= t <= t_max (S2 at [P2]'s pose and load)",
        "pose": pose.to_array(),
        "j": ns.wrench_matrix().rows(),
        "w": ns.wrench().as_slice(),
        "t_min": ns.t_min().as_slice(),
        "t_max": ns.t_max().as_slice(),
        "t": t.as_slice(),
    });
    let text = serde_json::to_string_pretty(&doc)?;
    match std::env::args().nth(1) {
        Some(out) => std::fs::write(out, text)?,
        None => println!("{text}"),
    }
    Ok(())
}
