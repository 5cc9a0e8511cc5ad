//! The pure-Rust rate of what `cdpr.static_feasibility` runs (`core::static_feasibility`,
//! rayon over the poses), on the IPAnema 1 stand-in (8 cables, 6-DOF) and S1 (4 cables,
//! 3-DOF), with and without the margin. `examples/feasibility_rate.py` times the binding
//! on the same poses (the same Kronecker sequence), so the two rates give the binding's
//! overhead; `py_core/workspace` is what `cdpr.workspace` runs. Run with `cargo bench -p
//! cdpr-py --bench static_feasibility`.

use cdpr_py::core::{self, Pose, SceneFile};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::PathBuf;

/// Pose `i` (1-based) of the Kronecker sequence: coordinate `k` is `lo_k + (hi_k − lo_k) ·
/// frac(i·√p_k)` with `p = 2, 3, 5, 7, 11, 13` — `feasibility_rate.py` has the same.
fn kronecker_poses(n: usize, lo: [f64; 6], hi: [f64; 6]) -> Vec<Pose> {
    let alpha = [2.0f64, 3.0, 5.0, 7.0, 11.0, 13.0].map(f64::sqrt);
    (1..=n)
        .map(|i| {
            let v: [f64; 6] =
                std::array::from_fn(|k| lo[k] + (hi[k] - lo[k]) * (i as f64 * alpha[k]).fract());
            Pose::from_array(v)
        })
        .collect()
}

/// The box `feasibility_rate.py` samples for S2: x, y ∈ [−0.5, 0.5] m, z ∈ [0.3, 1.3] m,
/// angles ∈ [−0.2, 0.2] rad.
pub const S2_BOX: ([f64; 6], [f64; 6]) = (
    [-0.5, -0.5, 0.3, -0.2, -0.2, -0.2],
    [0.5, 0.5, 1.3, 0.2, 0.2, 0.2],
);

fn scene(name: &str) -> SceneFile {
    let file = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures")
        .join(name);
    core::load_scene(&file).unwrap_or_else(|e| panic!("{}", e.message))
}

fn static_feasibility(c: &mut Criterion) {
    let s2 = scene("s2_ipanema1.json");
    let s1 = scene("s1_story.json");
    let s1_box = (
        [0.1, 0.1, 0.2, 0.0, 0.0, 0.0],
        [1.9, 1.4, 1.7, 0.0, 0.0, 0.0],
    );
    let cases = [
        ("s2", &s2, S2_BOX, false, 20_000),
        ("s2", &s2, S2_BOX, true, 2_000),
        ("s1", &s1, s1_box, false, 20_000),
        ("s1", &s1, s1_box, true, 2_000),
    ];
    let mut group = c.benchmark_group("py_core/static_feasibility");
    group.sample_size(10);
    for (name, scene, (lo, hi), margin, n) in cases {
        let poses = kronecker_poses(n, lo, hi);
        group.throughput(Throughput::Elements(n as u64));
        let id = format!(
            "{name}_{}_{n}_poses",
            if margin { "margin" } else { "verdict" }
        );
        group.bench_function(id, |b| {
            b.iter(|| core::static_feasibility(scene, black_box(&poses), margin).unwrap())
        });
    }
    group.finish();
    // What `cdpr.workspace(scene, grid=(n, n, n))` runs: the map of the static condition
    // over the scene's box (margins at every cell, the boundary searches, the volume).
    let mut group = c.benchmark_group("py_core/workspace");
    group.sample_size(10);
    for (name, scene) in [("s2", &s2), ("s1", &s1)] {
        let n = 20;
        group.throughput(Throughput::Elements((n * n * n) as u64));
        let query = core::WorkspaceQuery {
            grid: Some([n; 3]),
            conditions: Some(vec!["static".into()]),
            ..Default::default()
        };
        group.bench_function(format!("{name}_static_map_{}_poses", n * n * n), |b| {
            b.iter(|| core::workspace(scene, &query).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, static_feasibility);
criterion_main!(benches);
