//! `cdpr plan` end to end: docs/scene-format.md's JSON keys, determinism by seed, exit 1 with the reason
//! when there is no path, exit 2 for bad input.

use crate::common::*;

use serde_json::Value;

fn points(v: &Value) -> Vec<[f64; 3]> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|p| {
            let p = p.as_array().unwrap();
            [
                p[0].as_f64().unwrap(),
                p[1].as_f64().unwrap(),
                p[2].as_f64().unwrap(),
            ]
        })
        .collect()
}

#[test]
fn plan_prints_the_spec_keys_and_a_valid_shortcut_path() {
    for planner in ["rrt-star-apf", "rrt-star"] {
        let out = cdpr(&[
            "plan",
            &fixture("s3_blocked.json"),
            "--planner",
            planner,
            "--seed",
            "3",
            "--json",
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v = json(&out);
        for key in [
            "status",
            "raw_path",
            "path",
            "iterations",
            "tree_size",
            "cost",
            "min_clearance",
            "elapsed_ms",
        ] {
            assert!(v.get(key).is_some(), "missing {key}");
        }
        assert_eq!(v["status"], "exact_solution");
        let path = points(&v["path"]);
        let raw = points(&v["raw_path"]);
        assert_eq!(path.first(), Some(&[1.0, 0.75, 0.15]));
        assert_eq!(path.last(), Some(&[1.0, 0.75, 1.0]));
        // S3 pulls the path taut: it may have more waypoints than the tree's (on the arc
        // around the cylinder), but it is never longer (below).
        assert!(path.len() >= 2);
        assert!(v["min_clearance"].as_f64().unwrap() >= 0.01 - 1e-9);
        assert!(v["tree_size"].as_u64().unwrap() >= 2);
        let len = |p: &[[f64; 3]]| -> f64 {
            p.windows(2)
                .map(|w| {
                    ((w[1][0] - w[0][0]).powi(2)
                        + (w[1][1] - w[0][1]).powi(2)
                        + (w[1][2] - w[0][2]).powi(2))
                    .sqrt()
                })
                .sum()
        };
        assert!((len(&raw) - v["cost"].as_f64().unwrap()).abs() < 1e-9);
        assert!(len(&path) <= len(&raw) + 1e-12);
    }
}

#[test]
fn the_same_seed_prints_the_same_path() {
    let run = |seed: &str| {
        let v = json(&cdpr(&[
            "plan",
            &fixture("s4_clutter.json"),
            "--seed",
            seed,
            "--json",
        ]));
        (v["raw_path"].to_string(), v["path"].to_string())
    };
    assert_eq!(run("5"), run("5"));
    assert_ne!(run("5").0, run("6").0);
}

#[test]
fn human_output_names_the_planner_and_the_lengths() {
    let out = cdpr(&["plan", &fixture("s1_paper.json")]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.starts_with("rrt_star_apf (seed 1): exact_solution"),
        "{text}"
    );
    assert!(
        text.contains("shortcut path (greedy): 2 waypoints"),
        "{text}"
    );
}

#[test]
fn shortcut_flag_chooses_greedy_or_taut() {
    // S3 selects `taut`; `--shortcut greedy` is [P1]'s pass over the same raw path.
    let run = |extra: &[&str]| {
        let mut args = vec!["plan", "--json", "--seed", "2"];
        let file = fixture("s3_blocked.json");
        args.push(&file);
        args.extend_from_slice(extra);
        json_of(&cdpr(&args))
    };
    let taut = run(&[]);
    let greedy = run(&["--shortcut", "greedy"]);
    assert_eq!(taut["shortcut"], "taut");
    assert_eq!(greedy["shortcut"], "greedy");
    assert_eq!(taut["raw_path"], greedy["raw_path"], "same seed, same tree");
    let (lt, lg) = (
        taut["path_length"].as_f64().unwrap(),
        greedy["path_length"].as_f64().unwrap(),
    );
    assert!(lt < 0.9 * lg, "taut {lt} vs greedy {lg}");
    assert!(taut["min_clearance"].as_f64().unwrap() >= taut["x_lower"].as_f64().unwrap() - 1e-9);
    let bad = cdpr(&["plan", &fixture("s3_blocked.json"), "--shortcut", "tight"]);
    assert_eq!(bad.status.code(), Some(2));
}

#[test]
fn no_path_exits_1_with_the_reason() {
    // The start inside the cylinder.
    let text = std::fs::read_to_string(fixture("s3_blocked.json")).unwrap();
    let mut scene: Value = serde_json::from_str(&text).unwrap();
    scene["task"]["start"] = serde_json::json!([1.0, 0.75, 0.5]);
    let dir = std::env::temp_dir().join(format!("cdpr-plan-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("start_inside.json");
    std::fs::write(&file, scene.to_string()).unwrap();
    let out = cdpr(&["plan", file.to_str().unwrap(), "--json"]);
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(json(&out)["status"], "invalid_start");
    assert!(String::from_utf8_lossy(&out.stderr).contains("the start is invalid"));

    // As printed (uniform_share 0) and a small budget: the tree cannot get around.
    scene["task"]["start"] = serde_json::json!([1.0, 0.75, 0.15]);
    scene["planner"]["uniform_share"] = serde_json::json!(0.0);
    scene["planner"]["max_iterations"] = serde_json::json!(300);
    let file = dir.join("printed.json");
    std::fs::write(&file, scene.to_string()).unwrap();
    let out = cdpr(&["plan", file.to_str().unwrap(), "--json"]);
    assert_eq!(out.status.code(), Some(1));
    let v = json(&out);
    assert_eq!(v["status"], "timeout");
    assert_eq!(v["iterations"], 300);
    assert!(String::from_utf8_lossy(&out.stderr).contains("no path within 300 iterations"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_input_exits_2() {
    let out = cdpr(&["plan", &fixture("s3_blocked.json"), "--planner", "prm"]);
    assert_eq!(out.status.code(), Some(2));
    let out = cdpr(&["plan", &fixture("s2_ipanema1.json")]);
    assert_eq!(
        out.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// S1 without `planner.step` and `planner.neighbour_radius`, written to a scratch file.
fn s1_without_lengths() -> String {
    let text = std::fs::read_to_string(fixture("s1_paper.json")).unwrap();
    let mut v: Value = serde_json::from_str(&text).unwrap();
    let planner = v["planner"].as_object_mut().unwrap();
    planner.remove("step").unwrap();
    planner.remove("neighbour_radius").unwrap();
    let dir = std::env::temp_dir().join(format!("cdpr-plan-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("s1_scaled_defaults.json");
    std::fs::write(&file, v.to_string()).unwrap();
    file.display().to_string()
}

#[test]
fn plan_reports_the_step_and_neighbour_radius_it_used() {
    // The fixture's own values.
    let v = json(&cdpr(&["plan", &fixture("s1_paper.json"), "--json"]));
    assert_eq!(
        (v["step"].as_f64(), v["neighbour_radius"].as_f64()),
        (Some(0.015), Some(0.05))
    );
    assert_eq!(
        (&v["units"]["step"], &v["units"]["neighbour_radius"]),
        (&"m".into(), &"m".into())
    );
    // Left out: shares of the workspace's diagonal, √(2² + 1.5² + 1.8²) m.
    let scene = s1_without_lengths();
    let v = json(&cdpr(&["plan", &scene, "--json"]));
    let l = (2.0f64 * 2.0 + 1.5 * 1.5 + 1.8 * 1.8).sqrt();
    assert_eq!(v["status"], "exact_solution");
    assert!(
        (v["step"].as_f64().unwrap() - 0.0075 * l).abs() < 1e-15,
        "{}",
        v["step"]
    );
    assert!((v["neighbour_radius"].as_f64().unwrap() - 0.025 * l).abs() < 1e-15);
    let out = cdpr(&["plan", &scene]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("(both scaled from the workspace's diagonal: 0.0075·L, 0.025·L)"),
        "{text}"
    );
    let out = cdpr(&["plan", &fixture("s1_paper.json")]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("step 0.015 m, neighbour radius 0.05 m\n"),
        "{text}"
    );
}
