//! cdpr-workspace: static feasibility with margins over a 10×10×10 grid of the S1 robot
//! (4 cables, 3-DOF, r = 1: the exact line LP) and a 5×5×5 grid of the IPAnema 1 stand-in
//! (8 cables, 6-DOF, r = 2: clarabel). Targets (issue 14): ≥ 2 M poses/s for S1 and
//! ≥ 1 M poses/s for IPAnema 1 on the 2-core machine — criterion reports the time per
//! grid; poses/s = grid poses ÷ that time.

use cdpr_benches::fixture;
use cdpr_workspace::{PositionGrid, StaticFeasibility};
use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Vector3;
use std::hint::black_box;

fn grid_map(c: &mut Criterion) {
    let mut group = c.benchmark_group("workspace/static_margin");
    group.sample_size(10);
    for (name, n) in [("s1_story.json", 10), ("s2_ipanema1.json", 5)] {
        let scene = fixture(name).scene;
        let ws = scene.workspace.unwrap();
        let grid = PositionGrid::new(ws.min, ws.max, [n, n, n], Vector3::zeros()).unwrap();
        let cond = StaticFeasibility::new(&scene.robot, &scene.load);
        group.bench_function(format!("{name}/{}_poses", grid.len()), |b| {
            b.iter(|| black_box(grid.map(&cond, 1e-6)).volume_m3)
        });
    }
    group.finish();
}

criterion_group!(benches, grid_map);
criterion_main!(benches);
