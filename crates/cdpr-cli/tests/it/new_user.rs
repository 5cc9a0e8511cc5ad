//! The command-line fixes a new user asked for (issue 15): stiffness columns that never
//! run together, `--tensions auto`, `--pose-name`, `clearance` naming its pose, and
//! `--method`/`--policy` combinations that work or are refused.

use crate::common::*;

use serde_json::Value;
use std::path::PathBuf;

/// s2_ipanema1.json with every cable's EA set to `ea` and a second named pose, written
/// to a scratch file.
fn s2_variant(ea: f64, tag: &str) -> String {
    let text = std::fs::read_to_string(fixture("s2_ipanema1.json")).unwrap();
    let mut v: Value = serde_json::from_str(&text).unwrap();
    for c in v["robot"]["cables"].as_array_mut().unwrap() {
        c["ea"] = serde_json::json!(ea);
    }
    v["poses"]
        .as_array_mut()
        .unwrap()
        .push(serde_json::json!({ "name": "low", "position": [0.0, 0.0, 0.8] }));
    let path: PathBuf =
        std::env::temp_dir().join(format!("cdpr-new-user-{tag}-{}.json", std::process::id()));
    std::fs::write(&path, v.to_string()).unwrap();
    path.display().to_string()
}

fn stdout(out: &std::process::Output) -> String {
    assert!(
        out.status.success(),
        "exit {:?}: {}",
        out.status.code(),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn stiffness_rows_parse_back_to_the_json_matrix_with_a_large_ea() {
    let scene = s2_variant(2.5e8, "stiffness");
    let tensions = "100,100,100,100,100,100,100,100";
    let v = json_of(&cdpr(&[
        "stiffness",
        &scene,
        "--tensions",
        tensions,
        "--json",
    ]));
    let k = matrix(&v["k"]);
    assert!(
        k.iter().flatten().any(|x| x.abs() >= 1e5),
        "EA 2.5e8 gives entries ≥ 1e5"
    );
    let text = stdout(&cdpr(&["stiffness", &scene, "--tensions", tensions]));
    // The six rows after "K = K1 + K2:" are K; each must split into six numbers that
    // are the JSON's (to the printed precision).
    let lines: Vec<&str> = text.lines().collect();
    let at = lines
        .iter()
        .position(|l| l.starts_with("K = K1 + K2"))
        .unwrap();
    for (row, line) in k.iter().zip(&lines[at + 1..at + 7]) {
        let printed: Vec<f64> = line
            .split_whitespace()
            .map(|s| {
                s.parse()
                    .unwrap_or_else(|_| panic!("`{s}` in `{line}` is not one number"))
            })
            .collect();
        assert_eq!(printed.len(), 6, "{line}");
        for (p, j) in printed.iter().zip(row) {
            assert!(
                (p - j).abs() <= 1e-5 * j.abs().max(1.0),
                "{p} vs {j} in `{line}`"
            );
        }
    }
    std::fs::remove_file(&scene).ok();
}

#[test]
fn stiffness_without_tensions_uses_the_scene_policy() {
    let s2 = fixture("s2_ipanema1.json");
    let auto = json_of(&cdpr(&["stiffness", &s2, "--json"]));
    let explicit = json_of(&cdpr(&["stiffness", &s2, "--tensions", "auto", "--json"]));
    assert_eq!(auto["k"], explicit["k"]);
    // The scene leaves `reconfig` out, so its policy is min-norm: the tensions must be
    // those `cdpr tension --method qp --policy min-norm` picks.
    let t = json_of(&cdpr(&[
        "tension", &s2, "--method", "qp", "--policy", "min-norm", "--json",
    ]));
    assert_eq!(numbers(&auto["tensions"]), numbers(&t["tensions"]));
    let given: Vec<String> = numbers(&t["tensions"])
        .iter()
        .map(|x| format!("{x:e}"))
        .collect();
    let by_hand = json_of(&cdpr(&[
        "stiffness",
        &s2,
        "--tensions",
        &given.join(","),
        "--json",
    ]));
    for (a, b) in matrix(&auto["k"])
        .iter()
        .flatten()
        .zip(matrix(&by_hand["k"]).iter().flatten())
    {
        assert!((a - b).abs() <= 1e-9 * b.abs().max(1.0));
    }
}

#[test]
fn pose_name_selects_any_named_pose_on_every_pose_subcommand() {
    let scene = s2_variant(1e5, "pose-name");
    for sub in ["wrench", "stiffness", "tension", "clearance"] {
        let first = json_of(&cdpr(&[sub, &scene, "--json"]));
        let low = json_of(&cdpr(&[sub, &scene, "--pose-name", "low", "--json"]));
        assert_eq!(
            numbers(&low["pose"]),
            vec![0.0, 0.0, 0.8, 0.0, 0.0, 0.0],
            "{sub}"
        );
        assert_ne!(first["pose"], low["pose"], "{sub}");
    }
    let out = cdpr(&["wrench", &scene, "--pose-name", "nowhere"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("nowhere") && err.contains("low"), "{err}");
    std::fs::remove_file(&scene).ok();
}

#[test]
fn clearance_says_which_pose_it_used() {
    let s2 = fixture("s2_ipanema1.json");
    let text = stdout(&cdpr(&["clearance", &s2]));
    assert!(text.contains("[P2] analysis pose"), "{text}");
    let task = stdout(&cdpr(&["clearance", &fixture("s3_blocked.json")]));
    assert!(task.contains("the task's start"), "{task}");
}

#[test]
fn qp_alone_picks_a_policy_it_can_solve() {
    let v = json_of(&cdpr(&[
        "tension",
        &fixture("s2_ipanema1.json"),
        "--method",
        "qp",
        "--json",
    ]));
    assert_eq!(v["policy"], "min-norm");
    let t = numbers(&v["tensions"]);
    assert!(
        t.iter()
            .all(|&x| (10.0 - 1e-9..=1000.0 + 1e-9).contains(&x))
    );
}

#[test]
fn closed_form_refuses_a_policy() {
    for method in ["closed-form", "improved-closed-form"] {
        let out = cdpr(&[
            "tension",
            &fixture("s2_ipanema1.json"),
            "--method",
            method,
            "--policy",
            "centroid",
        ]);
        assert_eq!(out.status.code(), Some(2), "{method}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("--policy"), "{err}");
    }
}

#[test]
fn every_json_output_carries_its_schema_version_and_units() {
    let s2 = fixture("s2_ipanema1.json");
    let s3 = fixture("s3_blocked.json");
    let runs: Vec<Vec<&str>> = vec![
        vec!["check", &s2],
        vec!["wrench", &s2],
        vec!["stiffness", &s2],
        vec!["tension", &s2],
        vec!["clearance", &s2],
        vec!["plan", &s3],
        vec!["wrench", &s2, "--pose", "1,2"],
    ];
    for args in runs {
        let mut args = args.clone();
        args.push("--json");
        let v = json(&cdpr(&args));
        assert_eq!(v["schema_version"], 1, "{args:?}");
        let units = v["units"]
            .as_object()
            .unwrap_or_else(|| panic!("{args:?}: no units"));
        // Every unit names a key that is there, and the pose and tensions have theirs.
        for key in units.keys() {
            assert!(
                !v[key.as_str()].is_null(),
                "{args:?}: units for absent `{key}`"
            );
        }
        assert!(
            !(v["cables"].is_number() && units.contains_key("cables")),
            "{args:?}"
        );
        for key in [
            "pose", "tensions", "lengths", "k", "path", "platform", "residual",
        ] {
            if !v[key].is_null() {
                assert!(units.contains_key(key), "{args:?}: `{key}` has no unit");
            }
        }
    }
}

#[test]
fn plan_lists_its_waypoints_and_writes_them_with_path() {
    let s3 = fixture("s3_blocked.json");
    let v = json_of(&cdpr(&["plan", &s3, "--json"]));
    let path = matrix(&v["path"]);
    let file = std::env::temp_dir().join(format!("cdpr-plan-path-{}.json", std::process::id()));
    let text = stdout(&cdpr(&["plan", &s3, "--path", &file.display().to_string()]));
    let listed: Vec<Vec<f64>> = text
        .lines()
        .skip_while(|l| !l.starts_with("waypoints"))
        .skip(1)
        .map(|l| {
            let inner = l.split_once('(').unwrap().1.trim_end_matches(')');
            inner.split(", ").map(|s| s.parse().unwrap()).collect()
        })
        .collect();
    assert_eq!(listed.len(), path.len(), "{text}");
    for (a, b) in listed.iter().zip(&path) {
        assert!(
            a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 5e-7),
            "{a:?} vs {b:?}"
        );
    }
    let written: Value = serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
    assert_eq!(matrix(&written), path);
    std::fs::remove_file(&file).ok();
}

#[test]
fn check_reports_the_poses_feasibility_and_clearance_without_failing() {
    let s1 = fixture("s1_paper.json");
    // Exit 0: the file is valid although its goal is not clear.
    let v = json_of(&cdpr(&["check", &s1, "--json"]));
    let report = v["pose_report"].as_array().unwrap();
    let names: Vec<&str> = report.iter().map(|p| p["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["task start", "task goal"]);
    for entry in report {
        let pose: Vec<String> = numbers(&entry["pose"])
            .iter()
            .map(|x| format!("{x:e}"))
            .collect();
        let pose = pose.join(",");
        // Re-checked by the subcommands themselves.
        let tension = cdpr(&["tension", &s1, "--pose", &pose, "--json"]);
        assert_eq!(entry["feasible"], tension.status.success(), "{entry}");
        let c = json_of(&cdpr(&["clearance", &s1, "--pose", &pose, "--json"]));
        let least_cable = numbers(&c["cables"])
            .into_iter()
            .fold(f64::INFINITY, f64::min);
        let platform = c["platform"].as_f64().unwrap();
        let d_min = 0.02; // s1_paper's reconfig.d_min
        let x_lower = 0.01; // s1_paper's planner.band[0]
        let cable_margin = entry["cable_margin"].as_f64().unwrap();
        let platform_margin = entry["platform_margin"].as_f64().unwrap();
        assert!(
            (cable_margin - (least_cable - d_min)).abs() < 1e-12,
            "{entry}"
        );
        assert!(
            (platform_margin - (platform - x_lower)).abs() < 1e-12,
            "{entry}"
        );
        assert_eq!(
            entry["clear"],
            cable_margin >= 0.0 && platform_margin >= 0.0
        );
    }
    // The printed goal is the S1 finding: cable 1 cuts the cylinder.
    assert_eq!(report[1]["clear"], false);
    let named = json_of(&cdpr(&["check", &fixture("s2_ipanema1.json"), "--json"]));
    assert_eq!(named["pose_report"][0]["name"], "`[P2] analysis pose`");
    assert_eq!(named["pose_report"][0]["feasible"], true);
}

#[test]
fn forward_finds_the_pose_of_the_wrench_subcommand_lengths() {
    let s2 = fixture("s2_ipanema1.json");
    let truth = "0.2,-0.1,0.9,0.05,-0.03,0.1";
    let w = json_of(&cdpr(&["wrench", &s2, "--pose", truth, "--json"]));
    let lengths: Vec<String> = numbers(&w["lengths"])
        .iter()
        .map(|x| format!("{x:e}"))
        .collect();
    // From the scene's named pose, the [P2] analysis pose.
    let v = json_of(&cdpr(&[
        "forward",
        &s2,
        "--lengths",
        &lengths.join(","),
        "--json",
    ]));
    assert_eq!(v["converged"], true);
    assert!(v["residual"].as_f64().unwrap() <= 1e-9);
    let want = [0.2, -0.1, 0.9, 0.05, -0.03, 0.1];
    for (a, b) in numbers(&v["pose"]).iter().zip(want) {
        assert!((a - b).abs() < 1e-6, "{v}");
    }
    // Lengths no pose has: exit 1, not converged, the residual said.
    let out = cdpr(&[
        "forward",
        &s2,
        "--lengths",
        "0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let v = json(&out);
    assert_eq!(v["converged"], false);
    assert!(v["residual"].as_f64().unwrap() > 0.1);
    // The wrong number of lengths: exit 2.
    assert_eq!(
        cdpr(&["forward", &s2, "--lengths", "1,2"]).status.code(),
        Some(2)
    );
}

#[test]
fn ea_is_needed_only_by_the_stiffness() {
    let text = std::fs::read_to_string(fixture("s2_ipanema1.json")).unwrap();
    let mut v: Value = serde_json::from_str(&text).unwrap();
    for c in v["robot"]["cables"].as_array_mut().unwrap() {
        c.as_object_mut().unwrap().remove("ea");
    }
    let path = std::env::temp_dir().join(format!("cdpr-no-ea-{}.json", std::process::id()));
    std::fs::write(&path, v.to_string()).unwrap();
    let scene = path.display().to_string();
    for sub in ["check", "wrench", "tension", "clearance"] {
        json_of(&cdpr(&[sub, &scene, "--json"]));
    }
    let out = cdpr(&["stiffness", &scene]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("robot.cables[0].ea") && !err.contains("--pose"),
        "{err}"
    );
    std::fs::remove_file(&path).ok();
}
