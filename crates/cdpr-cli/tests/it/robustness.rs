//! No input breaks the CLI (issue 12): one regression test per finding of the attack
//! campaign — the SVD hang, the NaN panic, the horizon overflow, the runaway settings,
//! the closed stdout, the non-finite "success", `check` disagreeing with the other
//! subcommands, the messages — and the output rule over every subcommand and fixture.

use crate::common::*;

use serde_json::{Value, json};
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A fixture edited by `edit`, written to a scratch file named `name`.
fn edited(fixture_name: &str, name: &str, edit: impl FnOnce(&mut Value)) -> PathBuf {
    let text = std::fs::read_to_string(fixture(fixture_name)).unwrap();
    let mut v: Value = serde_json::from_str(&text).unwrap();
    edit(&mut v);
    write_scratch(name, v.to_string().as_bytes())
}

fn write_scratch(name: &str, bytes: &[u8]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("cdpr-robustness-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join(name);
    std::fs::write(&file, bytes).unwrap();
    file
}

/// Runs `cdpr ARGS`, killing it after `limit` (a hang is a failure, not a stuck test).
/// Both pipes are drained while it runs: a child whose output outgrows the pipe's buffer
/// (`run --json` on s1_story prints about 180 kB) would otherwise block on its write and
/// look like a hang.
fn cdpr_within(args: &[&str], limit: Duration) -> std::process::Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_cdpr"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let drain = |mut pipe: Box<dyn std::io::Read + Send>| {
        std::thread::spawn(move || {
            let mut bytes = Vec::new();
            pipe.read_to_end(&mut bytes).unwrap();
            bytes
        })
    };
    let stdout = drain(Box::new(child.stdout.take().unwrap()));
    let stderr = drain(Box::new(child.stderr.take().unwrap()));
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > limit {
            child.kill().unwrap();
            panic!("cdpr {args:?} still running after {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    std::process::Output {
        status,
        stdout: stdout.join().unwrap(),
        stderr: stderr.join().unwrap(),
    }
}

fn stderr(out: &std::process::Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Exit 2 with `needle` in the message, and no panic.
fn assert_bad_input(out: &std::process::Output, needle: &str) {
    let err = stderr(out);
    assert_eq!(out.status.code(), Some(2), "stderr: {err}");
    assert!(err.contains(needle), "`{needle}` not in: {err}");
    assert!(!err.contains("panicked"), "{err}");
}

/// The JSON path of the first `null` (a NaN/±inf written by serde_json, or an absent
/// value not omitted).
fn first_null(v: &Value, path: &str) -> Option<String> {
    match v {
        Value::Null => Some(path.to_owned()),
        Value::Array(a) => a
            .iter()
            .enumerate()
            .find_map(|(i, x)| first_null(x, &format!("{path}[{i}]"))),
        Value::Object(o) => o
            .iter()
            .find_map(|(k, x)| first_null(x, &format!("{path}.{k}"))),
        _ => None,
    }
}

const SLOW: Duration = Duration::from_secs(120);

#[test]
fn stiffness_with_a_huge_attachment_coordinate_is_refused_not_a_hang() {
    // Old main: nalgebra's SVD looped for ever on the spectral measure.
    let file = edited("s2_ipanema1.json", "huge-attachment.json", |v| {
        v["robot"]["cables"][0]["attachment"][0] = json!(1e308)
    });
    let t = ["100"; 8].join(",");
    let out = cdpr_within(
        &["stiffness", file.to_str().unwrap(), "--tensions", &t],
        SLOW,
    );
    assert_bad_input(
        &out,
        "robot.cables[0].attachment[0]: must be in [-10000, 10000] m",
    );
}

#[test]
fn stiffness_with_huge_tensions_is_refused_not_a_panic() {
    // Old main: "Singular value was NaN", exit 101.
    let out = cdpr(&[
        "stiffness",
        &fixture("s1_paper.json"),
        "--tensions",
        "1e308,1e308,1e308,1e308",
    ]);
    assert_bad_input(&out, "--tensions: entry 1 must be in [0, 1e8] N");
    let out = cdpr(&[
        "stiffness",
        &fixture("s1_paper.json"),
        "--tensions",
        "1e300,1,1,1",
    ]);
    assert_bad_input(&out, "--tensions: entry 1");
}

#[test]
fn forward_with_a_length_no_robot_can_have_is_refused_naming_it() {
    // Before: the residual overflowed and the run ended in exit 1, "non_finite".
    let out = cdpr(&[
        "forward",
        &fixture("s1_paper.json"),
        "--lengths",
        "1,1e200,1,1",
    ]);
    assert_bad_input(&out, "--lengths: lengths[1]: must be in [0, 34641");
}

#[test]
fn a_horizon_beyond_its_range_is_refused_not_an_overflow() {
    // Old main: an overflow panic in walk.rs (debug), 7 reconfigurations instead of 2
    // (release).
    let out = cdpr(&[
        "run",
        &fixture("s1_reconfigurable.json"),
        "--mode",
        "look-ahead",
        "--horizon",
        "18446744073709551615",
    ]);
    assert_bad_input(&out, "--horizon");
    assert!(stderr(&out).contains("1..=100000"), "{}", stderr(&out));
}

#[test]
fn runaway_reconfiguration_settings_are_refused_with_their_range() {
    // Old main: capacity overflow, an 88 TB allocation, memory until abort, minutes.
    for (field, value, needle) in [
        (
            "particles",
            json!(u64::MAX),
            "reconfig.particles: must be in [1, 10000]",
        ),
        (
            "particles",
            json!(1e12 as u64),
            "reconfig.particles: must be in [1, 10000]",
        ),
        ("particles", json!(1_000_000), "reconfig.particles"),
        (
            "iterations",
            json!(1_000_000_000),
            "reconfig.iterations: must be in [1, 10000]",
        ),
        (
            "segment_length",
            json!(1e-300),
            "reconfig.segment_length: must be in [0.001, 10000] m",
        ),
    ] {
        let file = edited("s1_reconfigurable.json", &format!("{field}.json"), |v| {
            v["reconfig"][field] = value
        });
        let out = cdpr_within(&["run", file.to_str().unwrap()], SLOW);
        assert_bad_input(&out, needle);
        let out = cdpr(&["check", file.to_str().unwrap()]);
        assert_bad_input(&out, needle);
    }
}

#[test]
fn a_closed_or_full_stdout_ends_quietly_with_exit_3() {
    // Old main: `println!` panicked, exit 101.
    if std::path::Path::new("/dev/full").exists() {
        let full = std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap();
        let out = Command::new(env!("CARGO_BIN_EXE_cdpr"))
            .args(["wrench", &fixture("s1_paper.json"), "--json"])
            .stdout(full)
            .stderr(Stdio::piped())
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(3), "{}", stderr(&out));
        assert!(!stderr(&out).contains("panicked"), "{}", stderr(&out));
    }
    // A pipe whose reader is gone before the child even starts (so the write cannot
    // land in the pipe's buffer first, which made an earlier version of this test race).
    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    let out = Command::new(env!("CARGO_BIN_EXE_cdpr"))
        .args(["wrench", &fixture("s2_ipanema1.json"), "--json"])
        .stdout(writer)
        .stderr(Stdio::piped())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(3), "{}", stderr(&out));
    assert!(!stderr(&out).contains("panicked"), "{}", stderr(&out));
}

#[test]
fn finite_but_huge_scene_values_are_refused_with_path_and_range() {
    // Old main: accepted, and the results printed as `null` with exit 0.
    for (name, path, value, needle) in [
        (
            "anchor",
            "/robot/cables/0/anchor/0",
            -1e308,
            "robot.cables[0].anchor[0]: must be in [-10000, 10000] m, got -1e308",
        ),
        (
            "mass",
            "/robot/platform/mass",
            1e308,
            "robot.platform.mass: must be in [0.001, 1e6] kg, got 1e308",
        ),
        (
            "ea",
            "/robot/cables/2/ea",
            1e308,
            "robot.cables[2].ea: must be in [0.001, 1e12] N, got 1e308",
        ),
    ] {
        let file = edited("s1_paper.json", &format!("huge-{name}.json"), |v| {
            *v.pointer_mut(path).unwrap() = json!(value)
        });
        for command in ["check", "wrench", "tension", "stiffness", "run"] {
            let mut args = vec![command, file.to_str().unwrap()];
            if command == "stiffness" {
                args.extend(["--tensions", "10,10,10,10"]);
            }
            assert_bad_input(&cdpr_within(&args, SLOW), needle);
        }
    }
    let out = cdpr(&["wrench", &fixture("s1_paper.json"), "--pose", "1e308,0,0"]);
    assert_bad_input(&out, "--pose: entry 1: must be in [-10000, 10000] m");
}

#[test]
fn realistic_extremes_are_accepted() {
    // The ranges are wide enough for real robots: a 30 t platform on 1.2 MN cables with
    // anchors 300 m apart (FAST-like), and a 0.125 kg one.
    let file = edited("s1_paper.json", "fast-like.json", |v| {
        v["robot"]["platform"]["mass"] = json!(30_000.0);
        for (i, c) in v["robot"]["cables"]
            .as_array_mut()
            .unwrap()
            .iter_mut()
            .enumerate()
        {
            c["anchor"][0] = json!(if i % 3 == 0 { -150.0 } else { 150.0 });
            c["t_max"] = json!(1.2e6);
            c["ea"] = json!(2e9);
        }
        v["obstacles"] = json!([]);
        v["workspace"] = json!({"min": [-150, -150, -150], "max": [150, 150, 150]});
    });
    assert_eq!(
        cdpr(&["check", file.to_str().unwrap()]).status.code(),
        Some(0)
    );
    let file = edited("s1_paper.json", "light.json", |v| {
        v["robot"]["platform"]["mass"] = json!(0.125)
    });
    assert_eq!(
        cdpr(&["check", file.to_str().unwrap()]).status.code(),
        Some(0)
    );
}

#[test]
fn a_scene_without_obstacles_prints_unbounded_clearances_never_null() {
    // Old main: `platform_clearance: null` with exit 0.
    let file = edited("s1_reconfigurable.json", "no-obstacles.json", |v| {
        v["obstacles"] = json!([]);
        v["task"]["start"] = json!([1.4, 1.2, 0.15]);
    });
    let v = json_of(&cdpr_within(
        &["run", file.to_str().unwrap(), "--json"],
        SLOW,
    ));
    assert_eq!(first_null(&v, ""), None, "{v}");
    assert_eq!(v["segments"][0]["platform_clearance"], "unbounded");
    let v = json_of(&cdpr(&["clearance", file.to_str().unwrap(), "--json"]));
    assert_eq!(first_null(&v, ""), None, "{v}");
    assert_eq!(v["platform"], "unbounded");
}

#[test]
fn no_subcommand_prints_null_or_a_non_finite_number_on_any_fixture() {
    let fixtures = [
        "s1_paper.json",
        "s1_reconfigurable.json",
        "s1_story.json",
        "s2_ipanema1.json",
        "s3_blocked.json",
        "s4_clutter.json",
        "s6_column.json",
        "s5_rails.json",
    ];
    for f in fixtures {
        let path = fixture(f);
        let scene: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        let m = scene["robot"]["cables"].as_array().unwrap().len();
        let t = vec!["10"; m].join(",");
        let mut runs: Vec<Vec<&str>> = vec![
            vec!["check"],
            vec!["wrench"],
            vec!["tension"],
            vec!["tension", "--method", "qp"],
            vec!["stiffness", "--tensions", &t],
            vec!["clearance"],
            vec![
                "workspace",
                "--grid",
                "3,2,2",
                "--condition",
                "static,wrench-closure,interference,stiffness",
            ],
        ];
        if scene.get("task").is_some() {
            runs.push(vec!["plan"]);
            runs.push(vec!["run"]);
        }
        for run in runs {
            let mut args = vec![run[0], path.as_str(), "--json"];
            args.extend(&run[1..]);
            let out = cdpr_within(&args, SLOW);
            let code = out.status.code();
            assert!(
                matches!(code, Some(0..=2)),
                "{args:?}: exit {code:?}: {}",
                stderr(&out)
            );
            let v = json(&out);
            assert_eq!(first_null(&v, ""), None, "{args:?}: {v}");
            let text = String::from_utf8_lossy(&out.stdout);
            for bad in ["NaN", "inf"] {
                assert!(!text.contains(&format!(":{bad}")), "{args:?}: {text}");
            }
        }
    }
}

#[test]
fn check_refuses_what_other_subcommands_refuse() {
    // Old main: `check` accepted coplanar or duplicate convex points and coordinates
    // beyond the collision layer's undocumented limit, which `clearance` refused.
    let flat = json!([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]);
    let dup = json!([[0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0]]);
    for (name, points) in [("coplanar", flat), ("duplicate", dup)] {
        let file = edited("s1_paper.json", &format!("{name}.json"), |v| {
            v["obstacles"] = json!([{ "convex": { "points": points } }]);
        });
        for command in ["check", "clearance"] {
            assert_bad_input(&cdpr(&[command, file.to_str().unwrap()]), "obstacles[0]");
        }
    }
    let file = edited("s1_paper.json", "far-sphere.json", |v| {
        v["obstacles"] = json!([{ "sphere": { "center": [2e9, 0, 0], "radius": 1 } }]);
    });
    for command in ["check", "clearance"] {
        assert_bad_input(
            &cdpr(&[command, file.to_str().unwrap()]),
            "obstacles[0].sphere.center[0]",
        );
    }
}

/// A valid scene followed by a second document (or any other text) is refused by every
/// subcommand that reads a scene. Before 006357d ("Settings live with the layer that uses
/// them", which made `parse_json` call serde_json's `Deserializer::end`) the parser
/// stopped after the first document: 637b788's `cdpr check` printed "ok" with exit 0 on
/// this very file, and `wrench`, `tension` and `clearance` used the first document.
#[test]
fn a_trailing_second_document_is_an_error() {
    let mut text = std::fs::read(fixture("s1_paper.json")).unwrap();
    text.extend_from_slice(b"\n{\"robot\": {}}\n");
    let file = write_scratch("trailing.json", &text);
    let file = file.to_str().unwrap();
    for args in [
        vec!["check", file],
        vec!["wrench", file],
        vec!["tension", file],
        vec!["clearance", file],
        vec!["stiffness", file, "--tensions", "10,10,10,10"],
        vec!["plan", file],
        vec!["run", file],
    ] {
        let out = cdpr(&args);
        assert_bad_input(&out, "(the document): trailing characters at line");
    }
    // Text that is not a document is refused alike.
    let mut text = std::fs::read(fixture("s1_paper.json")).unwrap();
    text.extend_from_slice(b" garbage");
    let file = write_scratch("trailing-text.json", &text);
    assert_bad_input(
        &cdpr(&["check", file.to_str().unwrap()]),
        "trailing characters",
    );
}

/// A scratch file's name, the edit of a fixture that makes it, and the start of the
/// message expected.
type Case = (&'static str, fn(&mut Value), &'static str);

/// The message after `error: FILE: `.
fn message_of(out: &std::process::Output, file: &std::path::Path) -> String {
    let err = stderr(out);
    let prefix = format!("error: {}: ", file.display());
    err.strip_prefix(&prefix)
        .unwrap_or_else(|| panic!("`{prefix}` does not start: {err}"))
        .to_owned()
}

#[test]
fn a_fixed_size_array_of_the_wrong_length_names_the_field_the_counts_and_the_unit() {
    // serde said "invalid length 3, expected a matrix array" for four numbers.
    let cases: [Case; 5] = [
        (
            "anchor4.json",
            |v| v["robot"]["cables"][2]["anchor"] = json!([1, 2, 3, 4]),
            "robot.cables[2].anchor: expected 3 numbers [x, y, z] in m, got 4",
        ),
        (
            "euler2.json",
            |v| v["task"]["euler_deg"] = json!([0, 0]),
            "task.euler_deg: expected 3 numbers [α, β, γ] in degrees, got 2",
        ),
        (
            "gravity1.json",
            |v| v["robot"]["gravity"] = json!([9.81]),
            "robot.gravity: expected 3 numbers [x, y, z] in m/s², got 1",
        ),
        (
            "band3.json",
            |v| v["planner"]["band"] = json!([0.01, 0.02, 0.03]),
            "planner.band: expected 2 numbers [x_lower, x_upper] in m, got 3",
        ),
        (
            "points.json",
            |v| v["obstacles"] = json!([{"convex": {"points": [[0, 0, 0], [1, 0]]}}]),
            "obstacles[0].convex.points[1]: expected 3 numbers [x, y, z] in m, got 2",
        ),
    ];
    for (name, edit, expected) in cases {
        let file = edited("s1_paper.json", name, edit);
        for sub in ["check", "run"] {
            let out = cdpr(&[sub, file.to_str().unwrap()]);
            assert_eq!(out.status.code(), Some(2), "{sub} {name}: {}", stderr(&out));
            let message = message_of(&out, &file);
            assert!(message.starts_with(expected), "{sub} {name}: {message}");
        }
    }
}

#[test]
fn every_run_error_names_its_json_path() {
    // Each edit makes `run` refuse the scene; the message starts with the path at fault.
    let cases: [Case; 6] = [
        (
            "no-task.json",
            |v| drop(v.as_object_mut().unwrap().remove("task")),
            "task: absent",
        ),
        (
            "no-workspace.json",
            |v| drop(v.as_object_mut().unwrap().remove("workspace")),
            "workspace: absent",
        ),
        (
            "goal-is-start.json",
            |v| v["task"]["goal"] = v["task"]["start"].clone(),
            "task.goal: the same point as task.start",
        ),
        (
            "particles.json",
            |v| v["reconfig"]["particles"] = json!(0),
            "reconfig.particles: must be in",
        ),
        (
            "reach.json",
            |v| v["robot"]["reach"][1]["min"] = json!([3, 0, 0]),
            "robot.reach[1]",
        ),
        (
            "segment.json",
            |v| v["reconfig"]["segment_length"] = json!(1e-300),
            "reconfig.segment_length: must be in",
        ),
    ];
    for (name, edit, expected) in cases {
        let file = edited("s1_paper.json", name, edit);
        let out = cdpr(&["run", file.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(2), "{name}: {}", stderr(&out));
        let message = message_of(&out, &file);
        assert!(message.starts_with(expected), "{name}: {message}");
        // `check` lists what `run` lacks, or refuses the scene with the same path.
        let out = cdpr(&["--json", "check", file.to_str().unwrap()]);
        let listed = json(&out)["subcommands"]["run"]
            .as_str()
            .map(str::to_owned)
            .unwrap_or_else(|| stderr(&out));
        assert_ne!(listed, "ok", "{name}: check says run is fine");
    }
}

#[test]
fn negative_numbers_for_numeric_flags_name_the_flag_and_huge_grids_are_refused() {
    // clap read `-1` as an unknown flag ("unexpected argument '-1' found").
    let s1 = fixture("s1_paper.json");
    for args in [
        vec!["plan", &s1, "--time-limit", "-1"],
        vec!["run", &s1, "--horizon", "-1"],
        vec!["workspace", &s1, "--grid", "-1,2,2"],
        vec!["forward", &s1, "--lengths", "1,1,1,1", "--tolerance", "-1"],
    ] {
        let flag = args[args.len() - 2];
        let out = cdpr(&args);
        assert_bad_input(&out, flag);
        assert!(
            !stderr(&out).contains("unexpected argument"),
            "{}",
            stderr(&out)
        );
    }
    // A grid of 10^15 poses asked for 48 PB and aborted; now the range is in the message.
    let out = cdpr(&["workspace", &s1, "--grid", "100000,100000,100000"]);
    assert_bad_input(&out, "--grid[0]: must be in [1, 1000]");
    // The pose cap is the workspace layer's, the same for `workspace_analysis.grid`.
    let out = cdpr(&["workspace", &s1, "--grid", "1000,1000,5"]);
    assert_bad_input(
        &out,
        &format!("more than {}", cdpr_workspace::scan::MAX_POSES),
    );
}

#[test]
fn check_lists_what_each_subcommand_needs() {
    // A scene without a task: `check` says that plan and run need one.
    let file = edited("s2_ipanema1.json", "no-task.json", |_| {});
    let v = json_of(&cdpr(&["check", file.to_str().unwrap(), "--json"]));
    let subs = &v["subcommands"];
    for ok in ["wrench", "tension", "stiffness", "clearance"] {
        assert_eq!(subs[ok], "ok", "{v}");
    }
    for lacking in ["plan", "run"] {
        assert!(subs[lacking].as_str().unwrap().contains("task"), "{v}");
    }
    let out = cdpr(&["plan", file.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("task"), "{}", stderr(&out));
    // A task without reach boxes: run needs `robot.reach`.
    let v = json_of(&cdpr(&["check", &fixture("s1_paper.json"), "--json"]));
    assert_eq!(v["subcommands"]["plan"], "ok", "{v}");
}

#[test]
fn messages_name_the_flag_the_offset_and_the_default_pose() {
    // `--seed -1` names --seed.
    let out = cdpr(&["plan", &fixture("s1_paper.json"), "--seed", "-1"]);
    assert_bad_input(&out, "--seed");
    // Non-UTF-8 bytes: their offset.
    let mut text = std::fs::read(fixture("s1_paper.json")).unwrap();
    text.insert(10, 0xff);
    let file = write_scratch("latin1.json", &text);
    assert_bad_input(&cdpr(&["check", file.to_str().unwrap()]), "byte 10");
    // The file is named by its full path as given.
    assert_bad_input(
        &cdpr(&["check", file.to_str().unwrap()]),
        file.to_str().unwrap(),
    );
    // A `--time-limit` out of range names the flag and the range.
    let out = cdpr(&["plan", &fixture("s1_paper.json"), "--time-limit", "0"]);
    assert_bad_input(&out, "--time-limit");
}

#[test]
fn plan_and_run_stop_at_the_time_limit() {
    // A wall across the whole workspace at x = 1 m, between start (x = 0.15) and goal
    // (x = 1.85): no path exists, so with a huge iteration budget the search runs until
    // the limit however fast the machine is (an anytime search with a path to improve
    // would instead return its best path at the limit, exit 0).
    let file = edited("s4_clutter.json", "walled.json", |v| {
        v["planner"]["max_iterations"] = json!(10_000_000);
        v["obstacles"].as_array_mut().unwrap().push(json!({
            "box": {"center": [1.0, 0.75, 0.9], "half_extents": [0.05, 1.0, 1.2]}
        }));
    });
    for command in ["plan", "run"] {
        let start = Instant::now();
        let out = cdpr_within(
            &[
                command,
                file.to_str().unwrap(),
                "--time-limit",
                "0.5",
                "--json",
            ],
            SLOW,
        );
        assert_eq!(out.status.code(), Some(1), "{command}: {}", stderr(&out));
        assert!(
            stderr(&out).contains("time limit"),
            "{command}: {}",
            stderr(&out)
        );
        assert!(
            start.elapsed() < Duration::from_secs(30),
            "{command}: {:?}",
            start.elapsed()
        );
        assert_eq!(first_null(&json(&out), ""), None);
    }
}

/// The campaign's one finding on the first full run: a cable without `ea` passed `check`
/// as fine for `stiffness` (which then refused it), and `run` walked with an objective
/// that scored every candidate alike (Σt/‖K‖ needs K).
#[test]
fn check_says_stiffness_and_run_need_every_ea_and_they_name_it() {
    let file = edited("s1_paper.json", "no-ea.json", |v| {
        drop(
            v["robot"]["cables"][1]
                .as_object_mut()
                .unwrap()
                .remove("ea"),
        )
    });
    let file = file.to_str().unwrap();
    let v = json_of(&cdpr(&["--json", "check", file]));
    for sub in ["stiffness", "run"] {
        let need = v["subcommands"][sub].as_str().unwrap();
        assert!(need.contains("robot.cables[1].ea"), "{sub}: {v}");
    }
    for sub in ["wrench", "tension", "clearance", "plan"] {
        assert_eq!(v["subcommands"][sub], "ok", "{sub}: {v}");
    }
    assert_bad_input(
        &cdpr(&["stiffness", file, "--tensions", "10,10,10,10"]),
        "robot.cables[1].ea",
    );
    let out = cdpr(&["run", file]);
    assert_bad_input(&out, "robot.cables[1].ea");
}
