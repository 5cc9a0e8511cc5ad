//! Writes the static-feasibility problems of `benches/workspace.rs`'s margin rows for the
//! Python peer (`benches/peers/linprog_workspace.py`): for S1 and the IPAnema 1 stand-in,
//! every pose of the 10 × 10 × 10 grid with its `J` (rows), `w`, the bounds and cdpr's
//! margin (N), which the peer's linprog answers are checked against.
//! Usage: `cargo run --release -p cdpr-benches --example workspace_problems -- FILE`.

use cdpr_benches::fixture;
use cdpr_workspace::{Condition, PositionGrid, StaticFeasibility};
use nalgebra::Vector3;
use serde_json::json;

fn main() {
    let out = std::env::args()
        .nth(1)
        .expect("usage: workspace_problems FILE");
    let mut doc = serde_json::Map::new();
    for (tag, name) in [("s1", "s1_story.json"), ("s2", "s2_ipanema1.json")] {
        let scene = fixture(name).scene;
        let ws = scene.workspace.expect("a workspace box");
        let grid =
            PositionGrid::new(ws.min, ws.max, [10, 10, 10], Vector3::zeros()).expect("a grid");
        let cond = StaticFeasibility::new(&scene.robot, &scene.load);
        let robot = &scene.robot;
        let poses: Vec<_> = (0..grid.len())
            .map(|i| {
                let p = grid.pose(i);
                let j = robot
                    .wrench_matrix(&p)
                    .expect("J at a grid pose")
                    .to_dmatrix();
                let rows: Vec<Vec<f64>> =
                    j.row_iter().map(|r| r.iter().copied().collect()).collect();
                json!({
                    "pose": p.to_array(),
                    "j": rows,
                    "w": robot.external_wrench(&p, &scene.load).as_slice(),
                    "margin": cond.evaluate(&p).margin,
                })
            })
            .collect();
        doc.insert(
            tag.into(),
            json!({
                "scene": name,
                "t_min": robot.t_min().as_slice(),
                "t_max": robot.t_max().as_slice(),
                "poses": poses,
            }),
        );
    }
    std::fs::write(&out, serde_json::to_string(&doc).expect("JSON")).expect("writable FILE");
    println!("{out}");
}
