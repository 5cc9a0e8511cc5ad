//! Runs one hot path `ITER` times, for instruction counts under callgrind:
//! `valgrind --tool=callgrind --callgrind-out-file=/dev/null target/release/examples/instructions WORK ITER`
//! and divide the total by `ITER` (subtract a run with `ITER = 0` for the set-up).
//! `WORK`: `margin_s1`, `margin_s2` (static feasibility with margin at the default pose),
//! `map_s1`, `map_s2` (the benchmark grids, single-threaded), `distribution_s2` (J, QR,
//! polygon, centroid through the owning `TensionProblem`), `centroid_s2` (the same on the
//! stack, `centroid_tensions_at_pose`), `feasibility_s2` (the yes/no query from the pose).

use cdpr_benches::{fixture, s2};
use cdpr_tension::{
    Method, Policy, TensionProblem, centroid_tensions_at_pose, is_feasible_at_pose,
};
use cdpr_workspace::{Condition, PositionGrid, StaticFeasibility};
use nalgebra::Vector3;
use std::hint::black_box;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (work, iter) = match args.as_slice() {
        [_, w, n] => (w.as_str(), n.parse::<usize>().expect("ITER is a count")),
        _ => panic!("usage: instructions WORK ITER"),
    };
    let (s2_scene, s2_pose) = s2();
    let s1_scene = fixture("s1_story.json").scene;
    let s1_pose = s1_scene.default_pose().expect("S1 names a pose");
    let grid = |scene: &cdpr_model::Scene, n: usize| {
        let ws = scene.workspace.expect("a workspace box");
        PositionGrid::new(ws.min, ws.max, [n, n, n], Vector3::zeros()).expect("a grid")
    };
    let mut sink = 0.0;
    match work {
        "margin_s1" | "margin_s2" => {
            let (scene, pose) = if work == "margin_s1" {
                (&s1_scene, s1_pose)
            } else {
                (&s2_scene, s2_pose)
            };
            let c = StaticFeasibility::new(&scene.robot, &scene.load);
            for _ in 0..iter {
                sink += c.evaluate(black_box(&pose)).margin;
            }
        }
        "map_s1" | "map_s2" => {
            let (scene, n) = if work == "map_s1" {
                (&s1_scene, 10)
            } else {
                (&s2_scene, 5)
            };
            let g = grid(scene, n);
            let c = StaticFeasibility::new(&scene.robot, &scene.load);
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(1)
                .build()
                .expect("a pool");
            pool.install(|| {
                for _ in 0..iter {
                    sink += g.map(&c, 1e-6).volume_m3;
                }
            });
        }
        "distribution_s2" => {
            for _ in 0..iter {
                let d =
                    TensionProblem::at_pose(&s2_scene.robot, black_box(&s2_pose), &s2_scene.load)
                        .expect("S2's pose")
                        .distribute(Method::Clip, Some(Policy::Centroid))
                        .expect("feasible");
                sink += d.tensions.map_or(0.0, |t| t[0]);
            }
        }
        "centroid_s2" => {
            let mut t = [0.0; 8];
            for _ in 0..iter {
                let (robot, load) = (&s2_scene.robot, &s2_scene.load);
                centroid_tensions_at_pose(robot, black_box(&s2_pose), load, &mut t)
                    .expect("S2's pose")
                    .expect("feasible");
                sink += t[0];
            }
        }
        "feasibility_s2" => {
            for _ in 0..iter {
                let f = is_feasible_at_pose(&s2_scene.robot, black_box(&s2_pose), &s2_scene.load)
                    .expect("S2's pose");
                sink += f64::from(u8::from(f));
            }
        }
        other => panic!("unknown WORK {other}"),
    }
    println!("{sink}");
}
