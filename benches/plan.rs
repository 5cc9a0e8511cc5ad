//! cdpr-plan: RRT*-APF, RRT* and RRT-Connect on S1, S3 and S4 with the exact-box
//! clearance rule.
//! Targets (issue 5): first solution on S3 ≤ 5 ms median; length after shortcutting within
//! 5 % of OMPL RRT*'s after 1 s (`benches/peers/ompl_plan.py`, run in the same session).
//!
//! Criterion times the planner's construction, the search to the first solution alone
//! (`solve`, the planner built outside the timing), one new seed per iteration (so its
//! median is a median over seeds), \[P1\]'s greedy shortcut of a raw path, and pulling it
//! taut. Before that, a table over `SEEDS` seeds is printed and written to
//! `target/bench/plan_lengths.json` (for `cargo xtask bench`): the median time to the first
//! solution over the seeds that reached the goal (a timeout is a failure, in `solved`),
//! the raw length, the length after the greedy shortcut and pulled taut (and the
//! time that takes), and — for a 1 s anytime run of each planner — the length after the
//! budget, raw, greedy and taut (`--no-table` skips it). Then the success rate of
//! RRT\*-APF over [`SUCCESS_SEEDS`] seeds in both force modes (`paper` as printed,
//! `dimensionless` the default, each with its default `uniform_share`) on S3, S4 and the
//! two seeded clutter scenes, written to `target/bench/plan_success.json`. Then the class
//! table ([`class_table`]): the whole `plan_scene` with the taut pass on S4 and
//! [`CLASS_SCENES`] seeded 30-box clutter scenes over [`CLASS_SEEDS`] seeds, the taut
//! length with the homotopy-class choice (`planner.taut_candidates`, default) and
//! without it (0), median and worst seed, and the whole run's median time, written to
//! `target/bench/plan_classes.json` with the clutter scenes as scene files beside it
//! (`target/bench/clutter/`) for the native OMPL peer to plan on.
//!
//! Issue 18's whole run: `plan/s3/whole_run_taut` and `plan/s4/whole_run_taut` time
//! [`plan_scene`] with the fixture's settings and the taut shortcut — what
//! `cdpr plan FIXTURE --shortcut taut` reports as `elapsed_ms` (checker construction,
//! search, taut pass, re-check) — one seed of 1..=21 after another; the table writes the
//! medians over those seeds of the whole run and of the taut pass alone, with each seed's
//! taut length, as `{tag}/whole_run_taut` (targets, beside native OMPL RRTConnect, in
//! `cargo xtask bench`).

use cdpr_benches::{fixture, target_dir};
use cdpr_plan::{
    CdprChecker, Planner, PlannerAlgorithm, PlannerSettings, ShortcutMethod, TautSettings,
    Termination, plan_scene, planner_for, termination_for,
};
use cdpr_scene::SceneFile;
use criterion::{BatchSize, BenchmarkId, Criterion, criterion_group, criterion_main};
use serde_json::json;
use std::cell::Cell;
use std::hint::black_box;
use std::time::{Duration, Instant};

const SCENES: [(&str, &str); 3] = [
    ("s1", "s1_paper.json"),
    ("s3", "s3_blocked.json"),
    ("s4", "s4_clutter.json"),
];
const PLANNERS: [(&str, PlannerAlgorithm); 3] = [
    ("rrt_star_apf", PlannerAlgorithm::RrtStarApf),
    ("rrt_star", PlannerAlgorithm::RrtStar),
    ("rrt_connect", PlannerAlgorithm::RrtConnect),
];
const SEEDS: u64 = 21;
/// Seeds of the success-rate table.
const SUCCESS_SEEDS: u64 = 50;
const BUDGET_SEEDS: u64 = 3;
const BUDGET: Duration = Duration::from_secs(1);

fn config(file: &SceneFile, algorithm: PlannerAlgorithm, seed: u64) -> PlannerSettings {
    file.planner_settings()
        .with_algorithm(algorithm)
        .with_seed(seed)
}

/// Lengths (m) of a solved run: raw, greedy shortcut, pulled taut; and the seconds the
/// taut pass took.
struct Lengths {
    raw: f64,
    greedy: f64,
    taut: f64,
    taut_s: f64,
}

fn lengths<P: Planner>(planner: &P) -> Option<Lengths> {
    let raw = planner.solution()?;
    let greedy = raw.shortcut(planner.checker());
    let t0 = Instant::now();
    let taut = raw.pull_taut(planner.checker(), &TautSettings::default());
    Some(Lengths {
        raw: raw.length(),
        greedy: greedy.length(),
        taut: taut.length(),
        taut_s: t0.elapsed().as_secs_f64(),
    })
}

fn median(mut v: Vec<f64>) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Medians of each field over the solved runs.
fn medians(runs: &[Lengths]) -> [f64; 4] {
    let m = |f: fn(&Lengths) -> f64| median(runs.iter().map(f).collect());
    [
        m(|l| l.raw),
        m(|l| l.greedy),
        m(|l| l.taut),
        m(|l| l.taut_s),
    ]
}

/// The scenes of issue 18's whole-run target, with the targets: the whole
/// `cdpr plan --shortcut taut` run's median (ms) and its ratio to native OMPL
/// RRTConnect's first solution.
const WHOLE_RUN: [(&str, &str); 2] = [("s3", "s3_blocked.json"), ("s4", "s4_clutter.json")];
/// Seeds of the whole-run table: 1..=21, as `cdpr plan --seed` takes them.
const WHOLE_RUN_SEEDS: std::ops::RangeInclusive<u64> = 1..=21;
/// Runs of each seed in the whole-run table; a seed's time is the median of its runs
/// (the same path each time), so that one run slowed by the machine does not stand for
/// its seed.
const WHOLE_RUN_REPEATS: usize = 3;

/// The fixture's planner settings with `seed`, shortened taut: what
/// `cdpr plan FIXTURE --shortcut taut --seed SEED` plans with.
fn whole_run_config(file: &SceneFile, seed: u64) -> PlannerSettings {
    PlannerSettings {
        shortcut: ShortcutMethod::Taut,
        ..file.planner_settings().with_seed(seed)
    }
}

/// Per scene of [`WHOLE_RUN`], over [`WHOLE_RUN_SEEDS`]: the median of the whole run's
/// time ([`plan_scene`]: checker construction, search, taut pass, re-check), of the taut
/// pass alone on the same raw path, and each seed's taut length; into
/// `plan_lengths.json` as `{tag}/whole_run_taut`. Each seed runs [`WHOLE_RUN_REPEATS`]
/// times and counts with its median time (its path must come out the same every time).
fn whole_run_table(out: &mut serde_json::Map<String, serde_json::Value>) {
    for (tag, file) in WHOLE_RUN {
        let scene = fixture(file);
        let (mut whole, mut pass, mut lengths) = (Vec::new(), Vec::new(), Vec::new());
        for seed in WHOLE_RUN_SEEDS {
            let cfg = whole_run_config(&scene, seed);
            let (mut seed_whole, mut seed_pass, mut path) = (Vec::new(), Vec::new(), None);
            for _ in 0..WHOLE_RUN_REPEATS {
                let report = plan_scene(&scene.scene, &cfg).expect("plannable");
                seed_whole.push(report.elapsed.as_secs_f64() * 1e3);
                assert!(
                    path.as_ref().is_none_or(|p| *p == report.path),
                    "{tag} seed {seed}: a repeated run planned another path"
                );
                if let Some(raw) = &report.raw_path {
                    let checker =
                        CdprChecker::from_scene(&scene.scene, cfg.x_lower()).expect("checker");
                    let t0 = Instant::now();
                    black_box(raw.pull_taut(&checker, &TautSettings::default()));
                    seed_pass.push(t0.elapsed().as_secs_f64() * 1e3);
                }
                path = Some(report.path);
            }
            whole.push(median(seed_whole));
            if !seed_pass.is_empty() {
                pass.push(median(seed_pass));
            }
            let path = path.flatten();
            lengths.push(path.as_ref().map_or(f64::NAN, |p| p.length()));
        }
        let (whole, pass) = (median(whole), median(pass));
        println!(
            "  {tag}/whole_run_taut over seeds {WHOLE_RUN_SEEDS:?}: whole run {whole:.2} ms, taut pass {pass:.2} ms (medians)"
        );
        out.insert(
            format!("{tag}/whole_run_taut"),
            json!({ "seeds": WHOLE_RUN_SEEDS.count(), "whole_ms": whole, "taut_ms": pass, "lengths": lengths }),
        );
    }
}

fn table() {
    println!(
        "plan: medians over {SEEDS} seeds (first solution) and {BUDGET_SEEDS} seeds ({} s anytime runs)",
        BUDGET.as_secs_f64()
    );
    let mut out = serde_json::Map::new();
    for (tag, file) in SCENES {
        let scene = fixture(file);
        for (name, algorithm) in PLANNERS {
            let mut times = Vec::new();
            let mut first = Vec::new();
            for seed in 0..SEEDS {
                let cfg = config(&scene, algorithm, seed);
                let mut planner = planner_for(&scene.scene, &cfg).expect("plannable");
                if planner.solve(&termination_for(&cfg)).is_exact() {
                    times.push(planner.stats().elapsed.as_secs_f64() * 1e3);
                    first.extend(lengths(&planner));
                }
            }
            let mut budget = Vec::new();
            for seed in 0..BUDGET_SEEDS {
                let cfg = config(&scene, algorithm, seed);
                let mut planner = planner_for(&scene.scene, &cfg).expect("plannable");
                if planner.solve(&Termination::WallTime(BUDGET)).is_exact() {
                    budget.extend(lengths(&planner));
                }
            }
            let solved = first.len();
            let [raw, greedy, taut, taut_s] = medians(&first);
            let [b_raw, b_greedy, b_taut, _] = medians(&budget);
            let t_first = median(times);
            println!(
                "  {tag}/{name:12} solved {solved}/{SEEDS}: first solution {t_first:.3} ms, length {raw:.4} m, greedy {greedy:.4} m, taut {taut:.4} m ({:.1} ms); after {} s: {b_raw:.4} m, greedy {b_greedy:.4} m, taut {b_taut:.4} m",
                taut_s * 1e3,
                BUDGET.as_secs_f64(),
            );
            out.insert(
                format!("{tag}/{name}"),
                json!({
                    "solved": solved, "seeds": SEEDS, "t_first_ms": t_first,
                    "length": raw, "greedy": greedy, "taut": taut, "taut_ms": taut_s * 1e3,
                    "budget_s": BUDGET.as_secs_f64(), "budget_length": b_raw,
                    "budget_greedy": b_greedy, "budget_taut": b_taut,
                }),
            );
        }
    }
    whole_run_table(&mut out);
    let dir = target_dir().join("bench");
    let written = std::fs::create_dir_all(&dir).and_then(|()| {
        std::fs::write(
            dir.join("plan_lengths.json"),
            serde_json::to_string_pretty(&out).unwrap_or_default(),
        )
    });
    if let Err(e) = written {
        println!("plan: could not write {}: {e}", dir.display());
    }
}

/// The success-rate table (module docs).
fn success_table() {
    use cdpr_plan::ApfMode;
    use cdpr_plan::success::{clutter_scenes, in_mode, success_rate};
    let s3 = fixture("s3_blocked.json");
    let s4 = fixture("s4_clutter.json");
    let [(boxes_name, boxes), (cylinders_name, cylinders)] =
        clutter_scenes(&s4.scene).expect("clutter scenes");
    let settings = s4.planner_settings();
    let scenes = [
        ("s3_blocked", &s3.scene, s3.planner_settings()),
        ("s4_clutter", &s4.scene, settings.clone()),
        (boxes_name, &boxes, settings.clone()),
        (cylinders_name, &cylinders, settings),
    ];
    println!("plan: success rate of rrt_star_apf over {SUCCESS_SEEDS} seeds");
    let mut out = Vec::new();
    for (name, scene, settings) in scenes {
        for mode in [ApfMode::Paper, ApfMode::Dimensionless] {
            let cfg = in_mode(&settings, mode);
            let rate = success_rate(scene, &cfg, 0..SUCCESS_SEEDS).expect("plannable");
            println!(
                "  {name:16} {:13} uniform_share {}: solved {}/{}",
                mode.name(),
                cfg.effective_uniform_share(),
                rate.solved,
                rate.seeds
            );
            out.push(json!({
                "scene": name, "apf_mode": mode.name(),
                "uniform_share": cfg.effective_uniform_share(),
                "max_iterations": cfg.max_iterations,
                "solved": rate.solved, "seeds": rate.seeds,
                "median_iterations": rate.median_iterations,
            }));
        }
    }
    let dir = target_dir().join("bench");
    let written = std::fs::create_dir_all(&dir).and_then(|()| {
        std::fs::write(
            dir.join("plan_success.json"),
            serde_json::to_string_pretty(&out).unwrap_or_default(),
        )
    });
    if let Err(e) = written {
        println!("plan: could not write {}: {e}", dir.display());
    }
}

/// Seeds of the clutter scenes of the class table (`success::cluttered`, 30 boxes).
const CLASS_SCENES: [u64; 5] = [1, 2, 3, 4, 5];
/// Planner seeds per scene of the class table.
const CLASS_SEEDS: u64 = 9;

/// The class table (module docs).
fn class_table() {
    use cdpr_plan::success::{Clutter, cluttered};
    use cdpr_plan::{PlannerSettings, plan_scene};
    let s4 = fixture("s4_clutter.json");
    let dir = target_dir().join("bench/clutter");
    let mut scenes = vec![("s4_clutter".to_owned(), s4.clone(), None)];
    for seed in CLASS_SCENES {
        let mut file = s4.clone();
        file.scene = cluttered(&s4.scene, Clutter::Boxes, 30, seed).expect("clutter scene");
        file.scene.notes = vec![format!(
            "S4's robot, workspace, task and planner with 30 random boxes: cdpr_plan::success::cluttered(s4, Boxes, 30, {seed}), written by benches/plan.rs for the native OMPL peer."
        )];
        let path = dir.join(format!("boxes_{seed}.json"));
        let written = std::fs::create_dir_all(&dir)
            .and_then(|()| std::fs::write(&path, file.to_json_string() + "\n"));
        if let Err(e) = written {
            println!("plan: could not write {}: {e}", path.display());
        }
        scenes.push((format!("boxes_{seed}"), file, Some(path)));
    }
    println!("plan: taut length with and without the class choice, {CLASS_SEEDS} seeds");
    let mut out = serde_json::Map::new();
    for (name, file, path) in scenes {
        let settings = file.planner_settings();
        let (mut chosen, mut own, mut t_chosen, mut t_own) = (vec![], vec![], vec![], vec![]);
        for seed in 0..CLASS_SEEDS {
            let with = settings.clone().with_seed(seed);
            let without = PlannerSettings {
                taut_candidates: 0,
                ..with.clone()
            };
            let a = plan_scene(&file.scene, &with).expect("plannable");
            let b = plan_scene(&file.scene, &without).expect("plannable");
            if let (Some(pa), Some(pb)) = (&a.path, &b.path) {
                chosen.push(pa.length());
                own.push(pb.length());
                t_chosen.push(a.elapsed.as_secs_f64() * 1e3);
                t_own.push(b.elapsed.as_secs_f64() * 1e3);
            }
        }
        let worst = |v: &[f64]| v.iter().copied().fold(f64::NAN, f64::max);
        let row = json!({
            "file": path.map_or_else(|| "fixtures/s4_clutter.json".into(), |p| p.display().to_string()),
            "taut_candidates": settings.taut_candidates, "seeds": CLASS_SEEDS, "solved": chosen.len(),
            "chosen_median": median(chosen.clone()), "chosen_worst": worst(&chosen),
            "own_median": median(own.clone()), "own_worst": worst(&own),
            "run_ms_median": median(t_chosen), "run_ms_median_own": median(t_own),
        });
        println!("  {name:12} {row}");
        out.insert(name, row);
    }
    let written = std::fs::write(
        target_dir().join("bench/plan_classes.json"),
        serde_json::to_string_pretty(&out).unwrap_or_default(),
    );
    if let Err(e) = written {
        println!("plan: could not write plan_classes.json: {e}");
    }
}

fn plan(c: &mut Criterion) {
    if std::env::args().all(|a| a != "--no-table") {
        table();
        success_table();
        class_table();
    }
    for (tag, file) in SCENES {
        let scene = fixture(file);
        let mut group = c.benchmark_group(format!("plan/{tag}"));
        group.sample_size(30);
        // Construction (the checker, its BVH, the state space) is its own row; the
        // search row times `solve` alone, the planner built outside the timing. A run
        // that times out is timed here too: the table above counts it as a failure.
        group.bench_function("construction", |b| {
            let cfg = config(&scene, PlannerAlgorithm::RrtStar, 0);
            b.iter(|| planner_for(black_box(&scene.scene), &cfg).expect("plannable"))
        });
        for (name, algorithm) in PLANNERS {
            let seed = Cell::new(0u64);
            group.bench_function(BenchmarkId::new("first_solution", name), |b| {
                b.iter_batched(
                    || {
                        let s = seed.get();
                        seed.set(s + 1);
                        let cfg = config(&scene, algorithm, s);
                        let planner = planner_for(&scene.scene, &cfg).expect("plannable");
                        (planner, termination_for(&cfg))
                    },
                    |(mut planner, termination)| planner.solve(&termination),
                    BatchSize::SmallInput,
                )
            });
        }
        let cfg = config(&scene, PlannerAlgorithm::RrtStarApf, 1);
        let mut planner = planner_for(&scene.scene, &cfg).expect("plannable");
        planner.solve(&termination_for(&cfg));
        if let Some(raw) = planner.solution() {
            group.bench_function("shortcut", |b| {
                b.iter(|| black_box(&raw).shortcut(planner.checker()))
            });
            group.bench_function("pull_taut", |b| {
                b.iter(|| black_box(&raw).pull_taut(planner.checker(), &TautSettings::default()))
            });
        }
        // The whole `cdpr plan --shortcut taut` run (issue 18), one seed of 1..=21 after
        // another, so the median is over seeds.
        if WHOLE_RUN.iter().any(|(t, _)| *t == tag) {
            let seed = Cell::new(0u64);
            group.bench_function("whole_run_taut", |b| {
                b.iter(|| {
                    let s = 1 + seed.get() % 21;
                    seed.set(seed.get() + 1);
                    plan_scene(black_box(&scene.scene), &whole_run_config(&scene, s))
                        .expect("plannable")
                })
            });
        }
        group.finish();
    }
}

criterion_group!(benches, plan);
criterion_main!(benches);
