//! cdpr-plan: RRT*-APF and RRT* on S1, S3 and S4 with the exact-box clearance rule.
//! Targets (issue 5): first solution on S3 ≤ 5 ms median; length after shortcutting within
//! 5 % of OMPL RRT*'s after 1 s (`benches/peers/ompl_plan.py`, run in the same session).
//!
//! Criterion times the run to the first solution, one new seed per iteration (so its
//! median is a median over seeds), and the greedy shortcut of a raw path. Before that, a
//! table over `SEEDS` seeds is printed: the median time to the first solution, the raw
//! length, the length after shortcutting, and — for a 1 s anytime run of each planner —
//! the length after the budget, raw and shortcut (`--no-table` skips it). "Tightened" is
//! [`Path::tighten`] (repeated greedy shortcutting over 0.02 m pieces), beyond [P1].

use cdpr_benches::fixture;
use cdpr_model::{PlannerAlgorithm, PlannerConfig, Scene};
use cdpr_plan::{Path, Planner, Termination, planner_for, termination_for};
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use std::cell::Cell;
use std::hint::black_box;
use std::time::Duration;

const SCENES: [(&str, &str); 3] = [
    ("s1", "s1_paper.json"),
    ("s3", "s3_blocked.json"),
    ("s4", "s4_clutter.json"),
];
const PLANNERS: [(&str, PlannerAlgorithm); 2] = [
    ("rrt_star_apf", PlannerAlgorithm::RrtStarApf),
    ("rrt_star", PlannerAlgorithm::RrtStar),
];
const SEEDS: u64 = 21;
const BUDGET_SEEDS: u64 = 3;
const BUDGET: Duration = Duration::from_secs(1);
const TIGHTEN_PIECE: f64 = 0.02;
const TIGHTEN_ROUNDS: usize = 10;

fn config(scene: &Scene, algorithm: PlannerAlgorithm, seed: u64) -> PlannerConfig {
    let mut cfg = scene.planner_config();
    cfg.algorithm = algorithm;
    cfg.seed = seed;
    cfg
}

/// `(seconds to first solution, raw path, shortcut path, tightened path)`, `None` if
/// unsolved.
fn first_solution(scene: &Scene, cfg: &PlannerConfig) -> Option<(f64, Path, Path, Path)> {
    let mut planner = planner_for(scene, cfg).expect("plannable");
    let status = planner.solve(&termination_for(cfg));
    if !status.is_exact() {
        return None;
    }
    let t = planner.stats().elapsed.as_secs_f64();
    let raw = planner.solution()?;
    let short = raw.shortcut(planner.checker());
    let taut = raw.tighten(planner.checker(), TIGHTEN_PIECE, TIGHTEN_ROUNDS);
    Some((t, raw, short, taut))
}

fn median(mut v: Vec<f64>) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn table() {
    println!(
        "plan: medians over {SEEDS} seeds (first solution) and {BUDGET_SEEDS} seeds ({} s anytime runs)",
        BUDGET.as_secs_f64()
    );
    for (tag, file) in SCENES {
        let scene = fixture(file);
        for (name, algorithm) in PLANNERS {
            let mut times = Vec::new();
            let (mut raw, mut short, mut taut) = (Vec::new(), Vec::new(), Vec::new());
            for seed in 0..SEEDS {
                if let Some((t, r, s, k)) = first_solution(&scene, &config(&scene, algorithm, seed))
                {
                    times.push(t * 1e3);
                    raw.push(r.length());
                    short.push(s.length());
                    taut.push(k.length());
                }
            }
            let solved = times.len();
            let (mut b_raw, mut b_short) = (Vec::new(), Vec::new());
            for seed in 0..BUDGET_SEEDS {
                let cfg = config(&scene, algorithm, seed);
                let mut planner = planner_for(&scene, &cfg).expect("plannable");
                let status = planner.solve(&Termination::WallTime(BUDGET));
                if status.is_exact() {
                    let p = planner.solution().expect("a path");
                    b_raw.push(p.length());
                    b_short.push(p.shortcut(planner.checker()).length());
                }
            }
            println!(
                "  {tag}/{name:12} solved {solved}/{SEEDS}: first solution {:.3} ms, length {:.4} m, shortcut {:.4} m, tightened {:.4} m; after {} s: {:.4} m, shortcut {:.4} m",
                median(times),
                median(raw),
                median(short),
                median(taut),
                BUDGET.as_secs_f64(),
                median(b_raw),
                median(b_short),
            );
        }
    }
}

fn plan(c: &mut Criterion) {
    if std::env::args().all(|a| a != "--no-table") {
        table();
    }
    for (tag, file) in SCENES {
        let scene = fixture(file);
        let mut group = c.benchmark_group(format!("plan/{tag}"));
        group.sample_size(30);
        for (name, algorithm) in PLANNERS {
            let seed = Cell::new(0u64);
            group.bench_function(BenchmarkId::new("first_solution", name), |b| {
                b.iter(|| {
                    let s = seed.get();
                    seed.set(s + 1);
                    let cfg = config(&scene, algorithm, s);
                    let mut planner = planner_for(black_box(&scene), &cfg).expect("plannable");
                    planner.solve(&termination_for(&cfg))
                })
            });
        }
        let cfg = config(&scene, PlannerAlgorithm::RrtStarApf, 1);
        let mut planner = planner_for(&scene, &cfg).expect("plannable");
        planner.solve(&termination_for(&cfg));
        if let Some(raw) = planner.solution() {
            group.bench_function("shortcut", |b| {
                b.iter(|| black_box(&raw).shortcut(planner.checker()))
            });
        }
        group.finish();
    }
}

criterion_group!(benches, plan);
criterion_main!(benches);
