//! The native OMPL + FCL peer of `cargo xtask bench` (`benches/peers/ompl_native/`):
//! Debian's libompl-dev and libfcl-dev installed with apt-get when pkg-config does not find
//! them, `bench.cpp` built into `target/peers/ompl_bench` when missing or older than its
//! source, and run on the planning fixtures. Its figures (the `solve()` call alone; runs
//! without an exact solution are failures, counted in `solved`, not timed) replace the
//! Python peer's for first solution, RRTConnect and the 1 s anytime length; where it cannot
//! be had, the Python peer stays, labelled as the fallback.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The Debian packages the peer builds against.
const PACKAGES: &[&str] = &[
    "libompl-dev",
    "libfcl-dev",
    "nlohmann-json3-dev",
    "libboost-serialization-dev",
    "libboost-filesystem-dev",
    "libboost-system-dev",
];

/// The planning fixtures the peer runs on.
pub const SCENES: [&str; 3] = ["s1_paper.json", "s3_blocked.json", "s4_clutter.json"];

fn have_libraries() -> bool {
    Command::new("pkg-config")
        .args(["--exists", "ompl", "fcl"])
        .status()
        .is_ok_and(|s| s.success())
}

/// apt-get install of [`PACKAGES`] (as root, or through sudo when it is there).
fn install() -> bool {
    println!(
        "bench: installing {} with apt-get (once)",
        PACKAGES.join(" ")
    );
    let root = Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "0");
    let mut cmd = if root {
        Command::new("apt-get")
    } else {
        let mut c = Command::new("sudo");
        c.arg("apt-get");
        c
    };
    cmd.args(["install", "-y", "--no-install-recommends"])
        .args(PACKAGES)
        .env("DEBIAN_FRONTEND", "noninteractive");
    cmd.status().is_ok_and(|s| s.success()) && have_libraries()
}

fn modified(p: &Path) -> Option<std::time::SystemTime> {
    std::fs::metadata(p).and_then(|m| m.modified()).ok()
}

/// The peer's binary, built if needed; `None` (the reason printed) when it cannot be.
pub fn binary(root: &Path, target: &Path) -> Option<PathBuf> {
    let source = root.join("benches/peers/ompl_native/bench.cpp");
    let bin = target.join("peers/ompl_bench");
    if bin.is_file() && modified(&bin) >= modified(&source) {
        return Some(bin);
    }
    if !have_libraries() && !install() {
        println!(
            "bench: libompl-dev/libfcl-dev not available; the Python OMPL peer is the fallback"
        );
        return None;
    }
    let flags = Command::new("pkg-config")
        .args(["--cflags", "--libs", "ompl", "fcl"])
        .output()
        .ok()
        .filter(|o| o.status.success())?;
    let flags = String::from_utf8_lossy(&flags.stdout).into_owned();
    std::fs::create_dir_all(target.join("peers")).ok()?;
    println!("bench: building {}", bin.display());
    let built = Command::new("g++")
        .args(["-O2", "-std=c++17"])
        .arg(&source)
        .arg("-o")
        .arg(&bin)
        .args(flags.split_whitespace())
        .status()
        .is_ok_and(|s| s.success());
    if built {
        Some(bin)
    } else {
        println!("bench: the native OMPL peer did not build; the Python OMPL peer is the fallback");
        None
    }
}

/// Runs the peer on every scene of [`SCENES`] (`runs` runs each, RRT* budget 1 s): its
/// JSON by scene file name.
pub fn run(root: &Path, bin: &Path, runs: u32) -> serde_json::Map<String, Value> {
    let files: Vec<(String, PathBuf)> = SCENES
        .iter()
        .map(|s| (s.to_string(), root.join("fixtures").join(s)))
        .collect();
    run_files(bin, &files, runs)
}

/// Runs the peer on each `(name, scene file)` (`runs` runs each, RRT* budget 1 s): its
/// JSON by name. The clutter scenes of the class table are files the plan benchmark
/// wrote (`target/bench/clutter/`).
pub fn run_files(
    bin: &Path,
    files: &[(String, PathBuf)],
    runs: u32,
) -> serde_json::Map<String, Value> {
    let mut out = serde_json::Map::new();
    for (name, file) in files {
        print!("bench: native OMPL on {name} … ");
        let result = Command::new(bin)
            .arg(file)
            .arg(runs.to_string())
            .arg("1.0")
            .output();
        let parsed = result.ok().filter(|o| o.status.success()).and_then(|o| {
            String::from_utf8_lossy(&o.stdout)
                .lines()
                .rev()
                .find(|l| l.trim_start().starts_with('{'))
                .and_then(|l| serde_json::from_str::<Value>(l).ok())
        });
        match parsed {
            Some(v) => {
                println!("ok");
                out.insert(name.clone(), v);
            }
            None => println!("failed"),
        }
    }
    out
}

/// The class table: cdpr's whole `plan` with the taut pass, the homotopy class chosen
/// among `taut_candidates` (and without: the planner's own class), median and worst
/// over the seeds, from `plan_classes.json`, beside native OMPL RRT\*'s 1 s length after
/// `simplifyMax` (median of its runs) on the same scene files (`classes`), and the
/// target: cdpr's chosen taut length ≤ OMPL's, in the median and for the worst seed.
pub fn classes_table(ours: &Value, classes: &serde_json::Map<String, Value>) -> String {
    let mut md = String::from(
        "\n## Taut length across homotopy classes: S4 and seeded 30-box clutter scenes\n\ncdpr: the whole `plan_scene` with `shortcut = taut`, over the seeds, with the class chosen among `taut_candidates` extra plain-RRT* first solutions and without (0: the planner's own class); the run's median time with the choice (without it in brackets). Peer: native OMPL RRT* after its 1 s budget, after `simplifyMax`, median of its runs, on the same scene file. Target: cdpr's chosen taut length ≤ the peer's, in the median and for the worst seed.\n\n| scene | candidates | cdpr own class, median / worst | cdpr chosen, median / worst | native OMPL RRT* 1 s, simplified | median ≤ | worst ≤ | cdpr whole run |\n|---|---|---|---|---|---|---|---|\n",
    );
    let Some(rows) = ours.as_object() else {
        return md;
    };
    let f = |v: Option<&Value>| v.and_then(Value::as_f64).filter(|x| x.is_finite());
    let show = |x: Option<f64>| x.map_or("—".into(), |x| format!("{x:.4}"));
    let yes = |a: Option<f64>, b: Option<f64>| match (a, b) {
        (Some(a), Some(b)) if a <= b => "yes".to_owned(),
        (Some(_), Some(_)) => "**no**".to_owned(),
        _ => "—".to_owned(),
    };
    for (name, row) in rows {
        let peer = f(classes
            .get(name)
            .and_then(|p| p.pointer("/RRTstar-budget/simplified")));
        let (median, worst) = (f(row.get("chosen_median")), f(row.get("chosen_worst")));
        md.push_str(&format!(
            "| {name} | {} | {} / {} | {} / {} | {} | {} | {} | {} ms ({} ms) |\n",
            row.get("taut_candidates")
                .and_then(Value::as_u64)
                .unwrap_or(0),
            show(f(row.get("own_median"))),
            show(f(row.get("own_worst"))),
            show(median),
            show(worst),
            show(peer),
            yes(median, peer),
            yes(worst, peer),
            f(row.get("run_ms_median")).map_or("—".into(), |x| format!("{x:.1}")),
            f(row.get("run_ms_median_own")).map_or("—".into(), |x| format!("{x:.1}")),
        ));
    }
    md
}

/// The `(name, scene file)` pairs of the class table in `plan_classes.json`.
pub fn class_files(root: &Path, ours: &Value) -> Vec<(String, PathBuf)> {
    ours.as_object()
        .map(|rows| {
            rows.iter()
                .filter_map(|(name, row)| {
                    let file = PathBuf::from(row.get("file")?.as_str()?);
                    Some((
                        name.clone(),
                        if file.is_absolute() {
                            file
                        } else {
                            root.join(file)
                        },
                    ))
                })
                .collect()
        })
        .unwrap_or_default()
}

/// The planning table: cdpr's search alone (medians over the seeds that reached the
/// goal, from `plan_lengths.json`) with its success rate, beside native OMPL's RRT* and
/// RRTConnect (or, labelled, the Python peer) — RRT* against RRT*, RRT*-APF against
/// both, RRT-Connect against RRTConnect, each labelled.
pub fn planning_table(
    ours: &Value,
    native: &serde_json::Map<String, Value>,
    python: Option<&Value>,
) -> String {
    let mut md = String::from(
        "\n## Planning: time to the first solution (search alone), success rate, 1 s length\n\ncdpr: medians over the seeds that reached the goal (a timeout is a failure, in the success column, not a time); construction is its own criterion row (`plan/*/construction`). Peer: native OMPL 1.5.2 + FCL (C++, `benches/peers/ompl_native/`), or the Python OMPL fallback where it could not be built (labelled).\n\n| scene | cdpr planner | cdpr first solution | cdpr solved | peer planner | peer first solution | peer solved | cdpr taut | peer 1 s, simplified |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    let f = |v: Option<&Value>| v.and_then(Value::as_f64);
    let show = |x: Option<f64>, unit: &str| {
        x.filter(|x| x.is_finite())
            .map_or("—".into(), |x| format!("{x:.4}{unit}"))
    };
    for (tag, file) in [("s1", SCENES[0]), ("s3", SCENES[1]), ("s4", SCENES[2])] {
        let (peer_name, peer) = match native.get(file) {
            Some(v) => ("native OMPL", Some(v)),
            None => (
                "Python OMPL (fallback)",
                python.and_then(|p| p.get(format!("{file}/RRTstar"))),
            ),
        };
        let budget = peer.and_then(|p| {
            f(p.pointer("/RRTstar-budget/simplified")).or_else(|| f(p.get("budget_length")))
        });
        for (planner, against) in [
            ("rrt_star", "RRTstar-first"),
            ("rrt_star_apf", "RRTstar-first"),
            ("rrt_star_apf", "RRTConnect"),
            ("rrt_connect", "RRTConnect"),
        ] {
            let Some(row) = ours.get(format!("{tag}/{planner}")) else {
                continue;
            };
            let (t, solved) = match peer.and_then(|p| p.get(against)) {
                Some(p) => (
                    f(p.get("t_median_ms")),
                    format!(
                        "{}/{}",
                        p.get("solved").and_then(Value::as_u64).unwrap_or(0),
                        p.get("runs").and_then(Value::as_u64).unwrap_or(0)
                    ),
                ),
                // The Python peer reports RRT* only.
                None if against == "RRTstar-first" => {
                    (f(peer.and_then(|p| p.get("t_first_ms"))), "—".into())
                }
                None => (None, "—".into()),
            };
            md.push_str(&format!(
                "| {tag} | {planner} | {} | {}/{} | {peer_name} {} | {} | {solved} | {} | {} |\n",
                show(f(row.get("t_first_ms")), " ms"),
                row.get("solved").and_then(Value::as_u64).unwrap_or(0),
                row.get("seeds").and_then(Value::as_u64).unwrap_or(0),
                against.trim_end_matches("-first"),
                show(t, " ms"),
                show(f(row.get("taut")), " m"),
                show(budget, " m"),
            ));
        }
    }
    md
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn rrt_connect_stands_beside_ompl_rrtconnect_in_the_planning_table() {
        let ours = json!({
            "s3/rrt_connect": { "solved": 21, "seeds": 21, "t_first_ms": 1.25, "taut": 1.2083 },
            "s4/rrt_connect": { "solved": 20, "seeds": 21, "t_first_ms": 9.5, "taut": 2.6 },
            "s4/rrt_star": { "solved": 21, "seeds": 21, "t_first_ms": 30.0, "taut": 2.7 },
        });
        let native: serde_json::Map<String, Value> = serde_json::from_value(json!({
            "s3_blocked.json": {
                "RRTConnect": { "t_median_ms": 3.0, "solved": 9, "runs": 9 },
                "RRTstar-first": { "t_median_ms": 4.2, "solved": 9, "runs": 9 },
                "RRTstar-budget": { "simplified": 1.258 },
            },
            "s4_clutter.json": {
                "RRTConnect": { "t_median_ms": 33.0, "solved": 8, "runs": 9 },
                "RRTstar-first": { "t_median_ms": 86.0, "solved": 9, "runs": 9 },
            },
        }))
        .unwrap();
        let md = planning_table(&ours, &native, None);
        let row = |prefix: &str| {
            md.lines()
                .find(|l| l.starts_with(prefix))
                .unwrap_or_else(|| panic!("no row {prefix} in {md}"))
                .to_owned()
        };
        assert_eq!(
            row("| s3 | rrt_connect |"),
            "| s3 | rrt_connect | 1.2500 ms | 21/21 | native OMPL RRTConnect | 3.0000 ms | 9/9 | 1.2083 m | 1.2580 m |"
        );
        assert_eq!(
            row("| s4 | rrt_connect |"),
            "| s4 | rrt_connect | 9.5000 ms | 20/21 | native OMPL RRTConnect | 33.0000 ms | 8/9 | 2.6000 m | — |"
        );
        // RRT* stays against RRT*; a planner the bench did not run has no row.
        assert!(row("| s4 | rrt_star |").contains("| native OMPL RRTstar | 86.0000 ms | 9/9 |"));
        assert!(!md.contains("| s1 |"));
        // Without the native peer or the Python one: cdpr's figures, the peer's a dash.
        let md = planning_table(&ours, &serde_json::Map::new(), None);
        assert!(md.contains("| s3 | rrt_connect | 1.2500 ms | 21/21 | Python OMPL (fallback) RRTConnect | — | — |"), "{md}");
    }
}
