//! `cdpr plan --planner rrt-connect` and `cdpr run --planner rrt-connect`, and a scene
//! whose `planner.algorithm` is `"rrt_connect"`: solved on S3 and S4, the JSON's
//! `planner` naming it, every printed path re-checked here with a fresh exact-box checker
//! (its ends the task's, each piece's swept clearance ≥ x_lower), the same seed printing
//! the same path, and the keys it does not read reported.

use crate::common::*;
use cdpr_plan::{CdprChecker, MotionValidator};
use nalgebra::Vector3;
use serde_json::Value;

fn points(v: &Value) -> Vec<Vector3<f64>> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|p| Vector3::from_iterator(numbers(p)))
        .collect()
}

/// The independent re-check of `path` on `file`'s scene.
fn recheck(file: &str, path: &[Vector3<f64>], x_lower: f64) {
    let scene = cdpr_scene::SceneFile::from_file(file.as_ref())
        .unwrap()
        .scene;
    let task = scene.task.as_ref().unwrap();
    assert_eq!(path.first(), Some(&task.start), "{file}");
    assert_eq!(path.last(), Some(&task.goal), "{file}");
    let checker = CdprChecker::from_scene(&scene, x_lower).unwrap();
    for w in path.windows(2) {
        assert!(checker.check_motion(&w[0], &w[1]), "{file}: {w:?}");
        assert!(
            checker.motion_clearance(&w[0], &w[1]) >= x_lower - 1e-9,
            "{file}"
        );
    }
}

#[test]
fn rrt_connect_solves_s3_and_s4_and_every_printed_path_checks_out() {
    for file in ["s3_blocked.json", "s4_clutter.json"] {
        let scene = fixture(file);
        for shortcut in ["greedy", "taut"] {
            let args = [
                "plan",
                &scene,
                "--planner",
                "rrt-connect",
                "--shortcut",
                shortcut,
                "--json",
            ];
            let v = json_of(&cdpr(&args));
            assert_eq!(v["status"], "exact_solution", "{file}");
            assert_eq!(v["planner"], "rrt_connect", "{file}");
            assert_eq!(v["shortcut"], shortcut, "{file}");
            let x_lower = v["x_lower"].as_f64().unwrap();
            let (raw, path) = (points(&v["raw_path"]), points(&v["path"]));
            recheck(&scene, &raw, x_lower);
            recheck(&scene, &path, x_lower);
            assert!(v["min_clearance"].as_f64().unwrap() >= x_lower - 1e-9);
            assert!(v["range"].as_f64().unwrap() > 0.0);
            // The same seed prints the same path.
            assert_eq!(json_of(&cdpr(&args))["path"], v["path"], "{file}");
            // The keys it does not read are reported (the fixtures give `step`).
            let unused = v["unused_settings"].as_array().unwrap();
            assert!(
                unused.iter().any(|u| u["setting"] == "planner.step"
                    && u["reason"] == "RRT*-APF only; the planner is rrt_connect"),
                "{unused:?}"
            );
        }
    }
}

#[test]
fn a_scene_that_names_rrt_connect_plans_with_it_and_runs() {
    let text = std::fs::read_to_string(fixture("s3_blocked.json")).unwrap();
    let mut v: Value = serde_json::from_str(&text).unwrap();
    v["planner"]["algorithm"] = serde_json::json!("rrt_connect");
    let dir = std::env::temp_dir().join(format!("cdpr-rrt-connect-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("s3_rrt_connect.json");
    std::fs::write(&file, v.to_string()).unwrap();
    let file = file.display().to_string();
    let plan = json_of(&cdpr(&["plan", &file, "--json"]));
    assert_eq!(plan["planner"], "rrt_connect");
    assert_eq!(plan["status"], "exact_solution");
    recheck(
        &file,
        &points(&plan["path"]),
        plan["x_lower"].as_f64().unwrap(),
    );
    // The scene's algorithm is the command line's unless --planner says otherwise.
    let apf = json_of(&cdpr(&[
        "plan",
        &file,
        "--planner",
        "rrt-star-apf",
        "--json",
    ]));
    assert_eq!(apf["planner"], "rrt_star_apf");
    // `cdpr run` walks the path the scene's planner plans (on S3 the walk may find no
    // anchors for a segment of it: exit 1 with the segment, not bad input), and
    // `--planner` picks it too.
    let out = cdpr(&["run", &file, "--json"]);
    let run = json(&out);
    match out.status.code() {
        Some(0) => assert_eq!(run["path"], plan["path"]),
        Some(1) => assert_eq!(run["status"], "no_anchors", "{run}"),
        other => panic!("exit {other:?}: {run}"),
    }
    let s1 = fixture("s1_story.json");
    let run = json_of(&cdpr(&["run", &s1, "--planner", "rrt-connect", "--json"]));
    assert_eq!(run["status"], "ok");
    let raw = points(&run["raw_path"]);
    assert!(raw.len() >= 2);
}

#[test]
fn an_unknown_planner_lists_rrt_connect() {
    let out = cdpr(&["plan", &fixture("s3_blocked.json"), "--planner", "prm"]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("rrt-connect"), "{stderr}");
}
