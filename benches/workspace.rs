//! cdpr-workspace: static feasibility with margins over a 10 × 10 × 10 grid of the S1
//! robot (4 cables, 3-DOF, r = 1) and of the IPAnema 1 stand-in (8 cables, 6-DOF, r = 2),
//! both exact (free-tension coordinates, the stack simplex). Two rows per robot:
//! `*_margins_1000_poses` (the margin at every grid pose, rayon-parallel: what
//! `benches/peers/linprog_workspace.py` does with scipy's linprog on the same poses) and
//! `*_map_1000_poses` (the whole map: those margins plus the boundary searches along the
//! x lines for the volume). Targets (issue 14): ≥ 2 M poses/s for S1, ≥ 1 M poses/s for
//! IPAnema 1 on the 2-core machine; criterion prints the rate (throughput in poses).

use cdpr_benches::fixture;
use cdpr_workspace::{Condition, PositionGrid, StaticFeasibility};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use nalgebra::Vector3;
use rayon::prelude::*;
use std::hint::black_box;

fn grid_map(c: &mut Criterion) {
    let mut group = c.benchmark_group("workspace");
    group.sample_size(20);
    for (tag, name) in [("s1", "s1_story.json"), ("s2", "s2_ipanema1.json")] {
        let scene = fixture(name).scene;
        let ws = scene.workspace.unwrap();
        let grid = PositionGrid::new(ws.min, ws.max, [10, 10, 10], Vector3::zeros()).unwrap();
        let cond = StaticFeasibility::new(&scene.robot, &scene.load);
        let poses: Vec<_> = (0..grid.len()).map(|i| grid.pose(i)).collect();
        group.throughput(Throughput::Elements(grid.len() as u64));
        group.bench_function(format!("{tag}_margins_{}_poses", grid.len()), |b| {
            b.iter(|| {
                black_box(&poses)
                    .par_iter()
                    .map(|p| cond.evaluate(p).margin)
                    .collect::<Vec<f64>>()
            })
        });
        group.bench_function(format!("{tag}_map_{}_poses", grid.len()), |b| {
            b.iter(|| black_box(grid.map(&cond, 1e-6)).volume_m3)
        });
    }
    group.finish();
}

criterion_group!(benches, grid_map);
criterion_main!(benches);
