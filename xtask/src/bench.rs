//! `cargo xtask bench [--quick]`: the criterion benchmarks and, where python3 is there, the
//! peer tools on the same problems in the same run (a virtual environment under
//! `target/peers/` with ompl, quadprog, coal, pyswarms and scipy from PyPI; scipy's
//! linprog is the workspace margin's peer, labelled as a per-pose loop; native OMPL + FCL
//! for planning, [`crate::bench_native`]), then one table of
//! task | cdpr median | peer median | ratio, and one of path lengths (cdpr's raw, greedy and
//! taut paths beside OMPL RRT*'s), one of the taut length across homotopy classes on S4
//! and seeded clutter scenes beside native OMPL RRT*'s 1 s simplified length, and
//! RRT*-APF's success rate over 50 seeds in both force
//! modes, in `target/bench/report.md` and `.json`.

use anyhow::{Context, Result, bail};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Peer packages installed into the virtual environment.
const PEER_PACKAGES: &[&str] = &[
    "ompl",
    "coal",
    "python-fcl",
    "pyswarms",
    "quadprog",
    "numpy",
    "scipy",
];

/// One row: a cdpr criterion benchmark beside a peer's figure on the same problem.
struct Row {
    task: &'static str,
    /// Criterion's folder under `target/criterion/`.
    cdpr: &'static str,
    /// Peer script (under `benches/peers/`) and the JSON pointer to its figure.
    peer: Option<(&'static str, &'static str, &'static str)>,
    /// The peer figure's unit as a factor to nanoseconds.
    peer_ns: f64,
}

const ROWS: &[Row] = &[
    Row {
        task: "S2 wrench matrix J (8 cables, 6-DOF)",
        cdpr: "model_s2/wrench_matrix",
        peer: None,
        peer_ns: 1.0,
    },
    Row {
        task: "S2 stiffness K = K1 + K2",
        cdpr: "model_s2/stiffness",
        peer: None,
        peer_ns: 1.0,
    },
    Row {
        task: "S2 full tension distribution (J, factorisation, polygon, centroid)",
        cdpr: "tension_s2/full_distribution_clip_centroid",
        peer: None,
        peer_ns: 1.0,
    },
    Row {
        task: "S2 feasibility query",
        cdpr: "tension_s2/feasibility",
        peer: None,
        peer_ns: 1.0,
    },
    Row {
        task: "S2 tension QP min |t|^2 (cdpr active set vs quadprog, prebuilt)",
        cdpr: "tension_s2/qp_min_norm_from_j_w",
        peer: Some(("qp_tension.py", "quadprog", "/solve_only_median_us")),
        peer_ns: 1e3,
    },
    Row {
        task: "S1 static margin, 1000 grid poses (cdpr exact vs scipy linprog per pose)",
        cdpr: "workspace/s1_margins_1000_poses",
        peer: Some((
            "linprog_workspace.py",
            "scipy linprog loop",
            "/s1/per_1000_poses_ms",
        )),
        peer_ns: 1e6,
    },
    Row {
        task: "S1 static-margin map, 1000 grid poses + boundary search",
        cdpr: "workspace/s1_map_1000_poses",
        peer: None,
        peer_ns: 1.0,
    },
    Row {
        task: "S2 static margin, 1000 grid poses (cdpr exact vs scipy linprog per pose)",
        cdpr: "workspace/s2_margins_1000_poses",
        peer: Some((
            "linprog_workspace.py",
            "scipy linprog loop",
            "/s2/per_1000_poses_ms",
        )),
        peer_ns: 1e6,
    },
    Row {
        task: "S2 static-margin map, 1000 grid poses + boundary search",
        cdpr: "workspace/s2_map_1000_poses",
        peer: None,
        peer_ns: 1.0,
    },
    Row {
        task: "GJK box-capsule",
        cdpr: "collide_pair/box_capsule",
        peer: Some(("collision.py", "coal", "/coal pair~1box_capsule")),
        peer_ns: 1e3,
    },
    Row {
        task: "GJK box-cylinder",
        cdpr: "collide_pair/box_cylinder",
        peer: Some(("collision.py", "coal", "/coal pair~1box_cylinder")),
        peer_ns: 1e3,
    },
    Row {
        task: "GJK hull16-hull16",
        cdpr: "collide_pair/hull16_hull16",
        peer: Some(("collision.py", "coal", "/coal pair~1hull16_hull16")),
        peer_ns: 1e3,
    },
    Row {
        task: "S1 platform box vs cylinder",
        cdpr: "collide_s1/platform_box",
        peer: Some(("collision.py", "coal", "/coal s1~1platform_box")),
        peer_ns: 1e3,
    },
    Row {
        task: "S1 platform swept hull vs cylinder",
        cdpr: "collide_s1/platform_swept_hull",
        peer: Some((
            "collision.py",
            "coal",
            "/coal s1~1platform_swept_hull (prebuilt hull)",
        )),
        peer_ns: 1e3,
    },
    Row {
        task: "S1 cable swept triangle vs cylinder",
        cdpr: "collide_s1/cable_swept_triangle",
        peer: Some((
            "collision.py",
            "coal",
            "/coal s1~1cable_swept_triangle (prebuilt)",
        )),
        peer_ns: 1e3,
    },
    Row {
        task: "nearest of 1 box",
        cdpr: "collide_set/nearest_box/1",
        peer: Some(("collision.py", "coal", "/coal set~1nearest_box~11")),
        peer_ns: 1e3,
    },
    Row {
        task: "nearest of 10 boxes",
        cdpr: "collide_set/nearest_box/10",
        peer: Some(("collision.py", "coal", "/coal set~1nearest_box~110")),
        peer_ns: 1e3,
    },
    Row {
        task: "nearest of 100 boxes",
        cdpr: "collide_set/nearest_box/100",
        peer: Some(("collision.py", "coal", "/coal set~1nearest_box~1100")),
        peer_ns: 1e3,
    },
    Row {
        task: "nearest of 1000 boxes",
        cdpr: "collide_set/nearest_box/1000",
        peer: Some(("collision.py", "coal", "/coal set~1nearest_box~11000")),
        peer_ns: 1e3,
    },
    Row {
        task: "PSO 8-D sphere, 40 x 100 (same coefficients)",
        cdpr: "pso/sphere8_40x100_pyswarms_coefficients",
        peer: Some(("pso_sphere.py", "pyswarms", "/median_s")),
        peer_ns: 1e9,
    },
    Row {
        task: "S1 reconfiguration, 40 particles x 100 iterations",
        cdpr: "reconfig_s1/one_reconfiguration_40x100",
        peer: None,
        peer_ns: 1.0,
    },
];

fn cargo() -> String {
    std::env::var("CARGO").unwrap_or_else(|_| "cargo".into())
}

fn run_checked(cmd: &mut Command, what: &str) -> Result<String> {
    let out = cmd.output().with_context(|| format!("running {what}"))?;
    if !out.status.success() {
        bail!(
            "{what} failed: {}",
            String::from_utf8_lossy(&out.stderr)
                .lines()
                .last()
                .unwrap_or("")
        );
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// The target folder: `CARGO_TARGET_DIR` if set (criterion and the benches write there),
/// else `ROOT/target`.
fn target_dir(root: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"))
}

/// Criterion's median for `id` (ns), from `target/criterion/ID/new/estimates.json`.
fn criterion_median(root: &Path, id: &str) -> Option<f64> {
    let file = target_dir(root)
        .join("criterion")
        .join(id)
        .join("new/estimates.json");
    let v: Value = serde_json::from_str(&std::fs::read_to_string(file).ok()?).ok()?;
    v.pointer("/median/point_estimate")?.as_f64()
}

/// The virtual environment's python, installing it if needed; `None` (with the reason
/// printed) when python3 or the packages cannot be had.
fn peer_python(root: &Path) -> Option<PathBuf> {
    let venv = target_dir(root).join("peers/venv");
    let python = venv.join("bin/python");
    if python.is_file() {
        return Some(python);
    }
    if !Command::new("python3")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
    {
        println!("bench: python3 not found; running cdpr's benchmarks only");
        return None;
    }
    println!("bench: installing the peers into {} (once)", venv.display());
    let ok = Command::new("python3")
        .args(["-m", "venv"])
        .arg(&venv)
        .status()
        .is_ok_and(|s| s.success())
        && Command::new(&python)
            .args(["-m", "pip", "install", "-q"])
            .args(PEER_PACKAGES)
            .status()
            .is_ok_and(|s| s.success());
    if ok {
        Some(python)
    } else {
        println!("bench: could not install the peers; running cdpr's benchmarks only");
        None
    }
}

/// Runs `cargo run --release -p PACKAGE --example EXAMPLE -- FILE`: the problems a peer
/// script reads, written by cdpr.
fn dump(root: &Path, package: &str, example: &str, file: &Path) -> Result<String> {
    run_checked(
        Command::new(cargo())
            .current_dir(root)
            .args([
                "run",
                "-q",
                "--release",
                "-p",
                package,
                "--example",
                example,
                "--",
            ])
            .arg(file),
        example,
    )
}

/// Runs the peer scripts; their JSON output by script name.
fn run_peers(root: &Path, python: &Path, quick: bool) -> Vec<(&'static str, Value)> {
    let peers = root.join("benches/peers");
    let qp_file = target_dir(root).join("peers/s2_qp.json");
    let made_qp = dump(root, "cdpr-tension", "s2_qp_problem", &qp_file);
    let runs = if quick { "3" } else { "7" };
    let mut jobs: Vec<(&'static str, Vec<String>)> = vec![
        ("pso_sphere.py", vec![]),
        (
            "collision.py",
            vec![
                "--json".into(),
                "--shapes".into(),
                target_dir(root)
                    .join("peers/collide_shapes.json")
                    .display()
                    .to_string(),
            ],
        ),
        (
            "ompl_plan.py",
            vec!["--json".into(), "--runs".into(), runs.into()],
        ),
    ];
    if made_qp.is_ok() {
        jobs.push(("qp_tension.py", vec![qp_file.display().to_string()]));
    }
    let ws_file = target_dir(root).join("peers/workspace_problems.json");
    let made_ws = dump(root, "cdpr-benches", "workspace_problems", &ws_file);
    if made_ws.is_ok() {
        let reps = if quick { "1" } else { "3" };
        jobs.push((
            "linprog_workspace.py",
            vec![ws_file.display().to_string(), "--reps".into(), reps.into()],
        ));
    }
    let mut out = Vec::new();
    // The peers run in target/peers (pyswarms writes a report.log where it runs).
    let work = target_dir(root).join("peers");
    if let Err(e) = std::fs::create_dir_all(&work) {
        println!("bench: cannot create {}: {e}", work.display());
        return Vec::new();
    }
    for (script, args) in jobs {
        print!("bench: peer {script} … ");
        let result = run_checked(
            Command::new(python)
                .current_dir(&work)
                .arg(peers.join(script))
                .args(&args),
            script,
        );
        match result.map(|s| {
            // The JSON is the last line that opens an object, or the whole output.
            serde_json::from_str::<Value>(s.trim()).ok().or_else(|| {
                s.lines()
                    .rev()
                    .find(|l| l.trim_start().starts_with('{'))
                    .and_then(|l| serde_json::from_str(l).ok())
            })
        }) {
            Ok(Some(v)) => {
                println!("ok");
                out.push((script, v));
            }
            Ok(None) => println!("no JSON"),
            Err(e) => println!("{e}"),
        }
    }
    out
}

fn fmt_ns(ns: f64) -> String {
    if ns < 1e3 {
        format!("{ns:.0} ns")
    } else if ns < 1e6 {
        format!("{:.2} µs", ns / 1e3)
    } else if ns < 1e9 {
        format!("{:.2} ms", ns / 1e6)
    } else {
        format!("{:.2} s", ns / 1e9)
    }
}

/// The path-length table: cdpr's medians from `target/bench/plan_lengths.json` (written by
/// the plan benchmark in this run) beside OMPL RRT*'s: the Python peer's (`ompl_plan.py`:
/// first solution, that first solution after `simplifySolution`, and the raw path after
/// its 1 s budget — not simplified, and with Python callbacks far fewer iterations than
/// the native peer's) and the native peer's 1 s length after `simplifyMax`, the figure
/// issue 18 compares with. Ratio: cdpr's first solution pulled taut over the native 1 s
/// simplified length (the Python 1 s raw one, labelled, where the native peer did not
/// run).
fn lengths_table(
    root: &Path,
    peers: &[(&'static str, Value)],
    native: &serde_json::Map<String, Value>,
) -> String {
    let file = target_dir(root).join("bench/plan_lengths.json");
    let Some(ours) = std::fs::read_to_string(&file)
        .ok()
        .and_then(|t| serde_json::from_str::<Value>(&t).ok())
    else {
        return format!("\nNo path lengths: {} is missing.\n", file.display());
    };
    let ompl = peers
        .iter()
        .find(|(s, _)| *s == "ompl_plan.py")
        .map(|(_, v)| v);
    let mut md = String::from(
        "\n## Path lengths, m (medians)\n\ncdpr: first solution over 21 seeds, raw / greedy shortcut ([P1]) / pulled taut (the planner's own path: no class choice), and after a 1 s anytime run pulled taut. Python OMPL RRT* (`ompl_plan.py`): first solution / that first solution after `simplifySolution` / the raw path after its 1 s budget (not simplified; Python callbacks). Native OMPL RRT* (C++): after its 1 s budget and `simplifyMax`. Ratio: cdpr taut at first solution over native OMPL 1 s simplified (target ≤ 1; `py` marks the Python 1 s raw length where the native peer did not run).\n\n| scene, planner | cdpr raw | greedy | taut | taut pass | cdpr 1 s, taut | Python OMPL first | Python first, simplified | Python 1 s, raw | native OMPL 1 s, simplified | ratio |\n|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    let f = |v: Option<&Value>| v.and_then(Value::as_f64);
    let show = |x: Option<f64>| {
        x.filter(|x| x.is_finite())
            .map_or("—".into(), |x| format!("{x:.4}"))
    };
    for (tag, file) in [
        ("s1", "s1_paper.json"),
        ("s3", "s3_blocked.json"),
        ("s4", "s4_clutter.json"),
    ] {
        let peer = ompl.and_then(|v| v.get(format!("{file}/RRTstar")));
        let native_1s = f(native
            .get(file)
            .and_then(|p| p.pointer("/RRTstar-budget/simplified")));
        for planner in ["rrt_star_apf", "rrt_star", "rrt_connect"] {
            let Some(row) = ours.get(format!("{tag}/{planner}")) else {
                continue;
            };
            let taut = f(row.get("taut"));
            let python_1s = f(peer.and_then(|p| p.get("budget_length")));
            let ratio = match (taut, native_1s, python_1s) {
                (Some(a), Some(b), _) if b > 0.0 => format!("{:.2}", a / b),
                (Some(a), None, Some(b)) if b > 0.0 => format!("{:.2} (py)", a / b),
                _ => "—".into(),
            };
            md.push_str(&format!(
                "| {tag} {planner} | {} | {} | {} | {} ms | {} | {} | {} | {} | {} | {ratio} |\n",
                show(f(row.get("length"))),
                show(f(row.get("greedy"))),
                show(taut),
                f(row.get("taut_ms")).map_or("—".into(), |x| format!("{x:.1}")),
                show(f(row.get("budget_taut"))),
                show(f(peer.and_then(|p| p.get("length")))),
                show(f(peer.and_then(|p| p.get("simplified")))),
                show(python_1s),
                show(native_1s),
            ));
        }
    }
    md
}

/// Issue 18's targets for the whole `cdpr plan --shortcut taut` run: per scene (tag and
/// fixture), the most milliseconds (median over seeds 1..=21) and the most times native
/// OMPL RRTConnect's first solution in the same run.
const WHOLE_RUN_TARGETS: [(&str, &str, f64, f64); 2] = [
    ("s3", "s3_blocked.json", 5.0, 2.0),
    ("s4", "s4_clutter.json", 15.0, 0.5),
];

/// The whole-run table: the plan benchmark's `{tag}/whole_run_taut` medians (the whole
/// `cdpr plan --shortcut taut` run and the taut pass alone, seeds 1..=21) beside native
/// OMPL's RRTConnect and RRT* first solutions from this run, with issue 18's targets and
/// whether they are met (`—` where a figure is missing).
///
/// `before` holds the taut lengths when the work on issue 18 began
/// (`crates/cdpr-plan/examples/whole_run_before.txt`, `(scene, seed) → m`): the last
/// column compares each seed's length with it (S4 may not be longer by more than the taut
/// length's tolerance, [`cdpr_plan::taut::LENGTH_TOLERANCE`]; S3 by 0.1 % at most).
fn whole_run_table(
    ours: &Value,
    native: &serde_json::Map<String, Value>,
    before: &std::collections::HashMap<(String, u64), f64>,
) -> String {
    let mut md = String::from(
        "\n## Whole `cdpr plan --shortcut taut` run (issue 18)\n\ncdpr: medians over seeds 1..=21 of the run's `elapsed_ms` (checker construction, search, taut pass, re-check) and of the taut pass alone, each seed's time the median of 3 runs; native OMPL: first solution (median). Targets: whole run ≤ the stated ms and ≤ the stated multiple of RRTConnect.\n\n| scene | cdpr whole run | cdpr taut pass | OMPL RRTConnect | OMPL RRT* first | target | met | taut lengths vs before |\n|---|---|---|---|---|---|---|---|\n",
    );
    let f = |v: Option<&Value>| v.and_then(Value::as_f64).filter(|x| x.is_finite());
    let ms = |x: Option<f64>| x.map_or("—".into(), |x| format!("{x:.2} ms"));
    for (tag, file, most_ms, most_ratio) in WHOLE_RUN_TARGETS {
        let row = ours.get(format!("{tag}/whole_run_taut"));
        let whole = f(row.and_then(|r| r.get("whole_ms")));
        let connect = f(native
            .get(file)
            .and_then(|p| p.pointer("/RRTConnect/t_median_ms")));
        let star = f(native
            .get(file)
            .and_then(|p| p.pointer("/RRTstar-first/t_median_ms")));
        let met = match (whole, connect) {
            (Some(w), Some(c)) => {
                let yes = w <= most_ms && w <= most_ratio * c;
                format!(
                    "{} ({:.2}× RRTConnect)",
                    if yes { "yes" } else { "no" },
                    w / c
                )
            }
            (Some(w), None) => format!(
                "{} (ms only; no RRTConnect)",
                if w <= most_ms { "yes" } else { "no" }
            ),
            _ => "—".into(),
        };
        let stem = file.trim_end_matches(".json");
        // S4: no longer, to the taut length's stated tolerance; S3: within 0.1 %.
        let tolerance = if tag == "s4" {
            cdpr_plan::taut::LENGTH_TOLERANCE
        } else {
            1e-3
        };
        let lengths: Vec<f64> = row
            .and_then(|r| r.get("lengths"))
            .and_then(Value::as_array)
            .map(|a| a.iter().filter_map(Value::as_f64).collect())
            .unwrap_or_default();
        let compared: Vec<f64> = lengths
            .iter()
            .zip(1u64..)
            .filter_map(|(l, seed)| before.get(&(stem.to_string(), seed)).map(|b| l / b - 1.0))
            .collect();
        let versus = if compared.is_empty() {
            "—".to_string()
        } else {
            let longer = compared.iter().filter(|c| **c > tolerance).count();
            let worst = compared.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            format!("{longer} of {} longer; worst {worst:+.1e}", compared.len())
        };
        md.push_str(&format!(
            "| {tag} | {} | {} | {} | {} | ≤ {most_ms} ms and ≤ {most_ratio}× RRTConnect | {met} | {versus} |\n",
            ms(whole),
            ms(f(row.and_then(|r| r.get("taut_ms")))),
            ms(connect),
            ms(star),
        ));
    }
    md
}

/// The taut lengths when the work on issue 18 began, `(scene, seed) → m`, from
/// `crates/cdpr-plan/examples/whole_run_before.txt` (`scene seed length` rows, `#`
/// comments); empty when it cannot be read.
fn lengths_before(root: &Path) -> std::collections::HashMap<(String, u64), f64> {
    let file = root.join("crates/cdpr-plan/examples/whole_run_before.txt");
    std::fs::read_to_string(file)
        .unwrap_or_default()
        .lines()
        .filter(|l| !l.starts_with('#'))
        .filter_map(|l| {
            let v: Vec<&str> = l.split_whitespace().collect();
            let key = (v.first()?.to_string(), v.get(1)?.parse().ok()?);
            Some((key, v.get(2)?.parse().ok()?))
        })
        .collect()
}

/// The class table ([`crate::bench_native::classes_table`]): `plan_classes.json` from the
/// plan benchmark of this run, the native peer run on its scene files.
fn classes_section(root: &Path, quick: bool) -> String {
    let file = target_dir(root).join("bench/plan_classes.json");
    let Some(ours) = std::fs::read_to_string(&file)
        .ok()
        .and_then(|t| serde_json::from_str::<Value>(&t).ok())
    else {
        return format!("\nNo class table: {} is missing.\n", file.display());
    };
    let files = crate::bench_native::class_files(root, &ours);
    let classes = crate::bench_native::binary(root, &target_dir(root))
        .map(|bin| crate::bench_native::run_files(&bin, &files, if quick { 3 } else { 9 }))
        .unwrap_or_default();
    crate::bench_native::classes_table(&ours, &classes)
}

/// The success-rate table from `target/bench/plan_success.json` (written by the plan
/// benchmark in this run): RRT\*-APF's solved seeds per scene in both force modes.
fn success_table(root: &Path) -> String {
    let file = target_dir(root).join("bench/plan_success.json");
    let Some(rows) = std::fs::read_to_string(&file)
        .ok()
        .and_then(|t| serde_json::from_str::<Vec<Value>>(&t).ok())
    else {
        return format!("\nNo success rates: {} is missing.\n", file.display());
    };
    let mut md = String::from(
        "\n## RRT*-APF success rate (solved seeds within max_iterations)\n\n`paper`: [P1]'s force rule as printed (uniform_share 0); `dimensionless`: the default (docs/conventions.md, \"Path planning\"), uniform_share 0.1. The clutter scenes are `cdpr_plan::success::clutter_scenes` on S4's robot and task.\n\n| scene | apf_mode | uniform_share | solved | median iterations |\n|---|---|---|---|---|\n",
    );
    for r in &rows {
        let s = |k: &str| {
            r.get(k)
                .map_or("—".into(), |v| v.to_string().trim_matches('"').to_owned())
        };
        md.push_str(&format!(
            "| {} | {} | {} | {}/{} | {} |\n",
            s("scene"),
            s("apf_mode"),
            s("uniform_share"),
            s("solved"),
            s("seeds"),
            r.get("median_iterations")
                .and_then(Value::as_u64)
                .map_or("—".into(), |i| i.to_string()),
        ));
    }
    md
}

/// What `cargo xtask bench --help` prints.
const USAGE: &str = "cargo xtask bench [--quick]: the criterion benchmarks (cdpr-benches), the peers on the same problems (Python tools under target/peers/, native OMPL + FCL built when its libraries are there), then target/bench/report.md and .json: cdpr beside the peers, planning against native OMPL, the whole `cdpr plan --shortcut taut` run against issue 18's targets, path lengths and RRT*-APF's success rate.\n  --quick  shorter criterion runs (0.5 s warm-up, 1 s measurement) and 3 peer runs instead of 9";

/// Runs `cargo xtask bench`.
pub fn run(root: &Path, args: &[String]) -> Result<()> {
    if args.iter().any(|a| a == "--help" || a == "-h") {
        println!("{USAGE}");
        return Ok(());
    }
    let quick = args.iter().any(|a| a == "--quick");
    if let Some(other) = args.iter().find(|a| *a != "--quick") {
        bail!("bench: unknown argument `{other}` (expected --quick)");
    }
    let mut bench = Command::new(cargo());
    bench
        .current_dir(root)
        .args(["bench", "-p", "cdpr-benches", "--benches", "--", "--noplot"]);
    if quick {
        bench.args(["--warm-up-time", "0.5", "--measurement-time", "1"]);
    }
    println!(
        "bench: cargo bench -p cdpr-benches{}",
        if quick { " (quick)" } else { "" }
    );
    let status = bench.status().context("cargo bench")?;
    if !status.success() {
        bail!("cargo bench failed");
    }
    let peers = peer_python(root)
        .map(|py| run_peers(root, &py, quick))
        .unwrap_or_default();
    let mut md = String::from(
        "# cdpr benchmarks\n\nMedians from one `cargo xtask bench` run; the peers ran right after cdpr on the same problems.\n\n| task | cdpr median | peer | peer median | ratio (peer / cdpr) |\n|---|---|---|---|---|\n",
    );
    let mut rows = Vec::new();
    for r in ROWS {
        let ours = criterion_median(root, r.cdpr);
        let theirs = r.peer.and_then(|(script, _, pointer)| {
            peers
                .iter()
                .find(|(s, _)| *s == script)
                .and_then(|(_, v)| v.pointer(pointer))
                .and_then(Value::as_f64)
                .map(|x| x * r.peer_ns)
        });
        let peer_name = r.peer.map_or("—", |p| p.1);
        let ratio = match (ours, theirs) {
            (Some(a), Some(b)) if a > 0.0 => format!("{:.2}", b / a),
            _ => "—".into(),
        };
        md.push_str(&format!(
            "| {} | {} | {} | {} | {} |\n",
            r.task,
            ours.map_or("not run".into(), fmt_ns),
            peer_name,
            theirs.map_or("—".into(), fmt_ns),
            ratio
        ));
        rows.push(serde_json::json!({ "task": r.task, "cdpr_id": r.cdpr, "cdpr_ns": ours, "peer": peer_name, "peer_ns": theirs }));
    }
    // Planning against the native OMPL peer (the Python one as the labelled fallback).
    let native = crate::bench_native::binary(root, &target_dir(root))
        .map(|bin| crate::bench_native::run(root, &bin, if quick { 3 } else { 9 }))
        .unwrap_or_default();
    let ours = std::fs::read_to_string(target_dir(root).join("bench/plan_lengths.json"))
        .ok()
        .and_then(|t| serde_json::from_str::<Value>(&t).ok());
    if let Some(ours) = &ours {
        let python = peers
            .iter()
            .find(|(s, _)| *s == "ompl_plan.py")
            .map(|(_, v)| v);
        md.push_str(&crate::bench_native::planning_table(ours, &native, python));
        md.push_str(&whole_run_table(ours, &native, &lengths_before(root)));
    }
    md.push_str(&lengths_table(root, &peers, &native));
    md.push_str(&classes_section(root, quick));
    md.push_str(&success_table(root));
    let dir = target_dir(root).join("bench");
    std::fs::create_dir_all(&dir)?;
    std::fs::write(dir.join("report.md"), &md)?;
    let peers_json: serde_json::Map<String, Value> =
        peers.into_iter().map(|(s, v)| (s.to_string(), v)).collect();
    std::fs::write(
        dir.join("report.json"),
        serde_json::to_string_pretty(
            &serde_json::json!({ "rows": rows, "peers": peers_json, "ompl_native": native }),
        )?,
    )?;
    println!(
        "\n{md}\nbench: written to {}",
        dir.join("report.md").display()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn the_whole_run_table_computes_the_verdict_from_both_targets() {
        // S3: 4 ms ≤ 5 ms and ≤ 2 × 3 ms; S4: 12 ms ≤ 15 ms but above 0.5 × 20 ms.
        let ours = json!({
            "s3/whole_run_taut": { "whole_ms": 4.0, "taut_ms": 2.5, "lengths": [1.2083, 1.2085] },
            "s4/whole_run_taut": { "whole_ms": 12.0, "taut_ms": 7.0, "lengths": [2.5, 2.9] },
        });
        // Seed 2 of S4 longer than before (2.9 > 2.8); S3's within 0.1 %.
        let before: std::collections::HashMap<(String, u64), f64> = [
            (("s3_blocked".to_string(), 1), 1.2083),
            (("s3_blocked".to_string(), 2), 1.2084),
            (("s4_clutter".to_string(), 1), 2.6),
            (("s4_clutter".to_string(), 2), 2.8),
        ]
        .into();
        let native: serde_json::Map<String, Value> = serde_json::from_value(json!({
            "s3_blocked.json": { "RRTConnect": { "t_median_ms": 3.0 }, "RRTstar-first": { "t_median_ms": 4.2 } },
            "s4_clutter.json": { "RRTConnect": { "t_median_ms": 20.0 }, "RRTstar-first": { "t_median_ms": 85.6 } },
        }))
        .unwrap();
        let md = whole_run_table(&ours, &native, &before);
        let row = |tag: &str| {
            md.lines()
                .find(|l| l.starts_with(&format!("| {tag} ")))
                .unwrap()
                .to_owned()
        };
        assert!(
            row("s3").contains("| yes (1.33× RRTConnect) |"),
            "{}",
            row("s3")
        );
        assert!(
            row("s4").contains("| no (0.60× RRTConnect) |"),
            "{}",
            row("s4")
        );
        assert!(row("s4").contains("| 7.00 ms |") && row("s4").contains("| 85.60 ms |"));
        assert!(
            row("s3").ends_with("| 0 of 2 longer; worst +8.3e-5 |"),
            "{}",
            row("s3")
        );
        assert!(
            row("s4").ends_with("| 1 of 2 longer; worst +3.6e-2 |"),
            "{}",
            row("s4")
        );
        // The file the bench reads parses to the 42 lengths recorded.
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        assert_eq!(lengths_before(&root).len(), 42);
        // Without the peer: the milliseconds alone, said so.
        let md = whole_run_table(&ours, &serde_json::Map::new(), &before);
        assert!(md.contains("yes (ms only; no RRTConnect)"), "{md}");
    }
}
