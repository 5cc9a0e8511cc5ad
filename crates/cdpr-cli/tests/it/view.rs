//! `cdpr view` end to end: the page's data against the `plan` and `run` outputs and
//! against `cdpr clearance`, every obstacle kind, a workspace map, the escaping, and the
//! bad inputs (a plan of another scene, a run of another robot) that exit 2.
//! The page in a real browser is tested by `.ci/browser-test`.

use crate::common::*;

use serde_json::{Value, json};
use std::path::{Path, PathBuf};

/// A scratch folder of this test process.
fn scratch(file: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("cdpr-view-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(file)
}

fn write_json(file: &str, v: &Value) -> String {
    let path = scratch(file);
    std::fs::write(&path, v.to_string()).unwrap();
    path.display().to_string()
}

fn read_fixture(name: &str) -> Value {
    serde_json::from_str(&std::fs::read_to_string(fixture(name)).unwrap()).unwrap()
}

/// The S1 moved-goal scene started above the cylinder's +y side: a short run that
/// reconfigures once (as in tests/run.rs).
fn descent() -> String {
    let mut v = read_fixture("s1_reconfigurable.json");
    v["task"]["start"] = json!([1.4, 1.2, 0.15]);
    write_json("descent.json", &v)
}

/// Writes the `--json` output of `cdpr ARGS` (which must succeed) to a scratch file.
fn save(args: &[&str], file: &str) -> (String, Value) {
    let v = json_of(&cdpr(args));
    (write_json(file, &v), v)
}

/// The text of a page's data script.
fn data_text(html: &str) -> &str {
    let start = r#"<script id="cdpr-data" type="application/json">"#;
    let from = html.find(start).expect("the data script") + start.len();
    let to = from + html[from..].find("</script>").unwrap();
    &html[from..to]
}

/// The JSON blob of a page.
fn blob(page: &Path) -> Value {
    let html = std::fs::read_to_string(page).unwrap();
    serde_json::from_str(data_text(&html)).expect("the data is JSON")
}

/// Runs `cdpr view ARGS -o PAGE` and returns the page's blob.
fn view(args: &[&str], page: &str) -> Value {
    let page = scratch(page);
    let mut all = vec!["view"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["-o", page.to_str().unwrap(), "--json"]);
    let out = json_of(&cdpr(&all));
    assert_eq!(out["file"], page.display().to_string());
    assert_eq!(
        out["bytes"].as_u64().unwrap(),
        std::fs::metadata(&page).unwrap().len()
    );
    blob(&page)
}

fn stderr_of_failure(args: &[&str]) -> String {
    let out = cdpr(args);
    assert_eq!(
        out.status.code(),
        Some(2),
        "stdout {}",
        String::from_utf8_lossy(&out.stdout)
    );
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn close(a: &Value, b: &Value, tol: f64) -> bool {
    let (a, b) = (numbers(a), numbers(b));
    a.len() == b.len() && a.iter().zip(&b).all(|(x, y)| (x - y).abs() <= tol)
}

#[test]
fn a_run_view_shows_the_runs_points_anchors_and_tensions() {
    let scene = descent();
    let (run_file, run) = save(&["run", &scene, "--json"], "descent_run.json");
    let b = view(&[&scene, "--run", &run_file], "descent_run.html");
    let points = run["points"].as_array().unwrap();
    let segments = run["segments"].as_array().unwrap();
    assert_eq!(b["summary"]["cables"], 4);
    assert_eq!(b["summary"]["obstacles"], 1);
    assert_eq!(b["summary"]["pathPoints"], points.len());
    assert_eq!(b["summary"]["reconfigurations"], run["reconfigurations"]);
    assert!(run["reconfigurations"].as_u64().unwrap() >= 1);
    // One anchor set per reconfiguration after the scene's, each the run's.
    let sets = b["anchor_sets"].as_array().unwrap();
    assert_eq!(
        sets.len() as u64,
        run["reconfigurations"].as_u64().unwrap() + 1
    );
    let tl = &b["timeline"];
    let at_point = |k: usize| {
        tl["point"]
            .as_array()
            .unwrap()
            .iter()
            .position(|p| p.as_u64() == Some(k as u64))
            .unwrap()
    };
    for (k, seg) in segments.iter().enumerate() {
        let i = at_point(k);
        let set = &sets[tl["anchor_set"][i].as_u64().unwrap() as usize];
        for c in 0..4 {
            assert!(close(&set[c], &seg["anchors"][c], 0.0), "segment {k}");
            // A point anchor's cable leaves the frame at its anchor: the page draws it from
            // the cable model's exit point.
            assert!(close(&tl["exits"][i][c], &set[c], 0.0), "segment {k}");
        }
        let point = json!(points[k].as_array().unwrap()[..3]);
        assert!(close(&tl["position"][i], &point, 1e-12));
        // The run reports tensions at point k+1 with segment k's anchors: the page's sample
        // at point k+1 uses the next segment's, the same unless it reconfigured there.
        let next_moved = segments
            .get(k + 1)
            .is_some_and(|s| s["reconfigured"] == true);
        if !next_moved {
            let j = if k + 1 == points.len() - 1 {
                tl["s"].as_array().unwrap().len() - 1
            } else {
                at_point(k + 1)
            };
            assert!(
                close(&tl["tensions"][j], &seg["tensions"], 1e-9),
                "point {}: {} vs {}",
                k + 1,
                tl["tensions"][j],
                seg["tensions"]
            );
        }
    }
    // Ends at the goal; s runs from 0 to 1 and never goes back.
    let s = numbers(&tl["s"]);
    assert_eq!((s[0], *s.last().unwrap()), (0.0, 1.0));
    assert!(s.windows(2).all(|w| w[0] <= w[1]));
    let goal = json!([1.4, 1.2, 0.4]);
    assert!(close(&tl["position"][s.len() - 1], &goal, 1e-12));
    // The colour bar's range is the range of the tensions shown.
    let all: Vec<f64> = tl["tensions"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|t| !t.is_null())
        .flat_map(numbers)
        .collect();
    let lo = all.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = all.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert_eq!(numbers(&b["tension_range"]), vec![lo, hi]);
    assert!(lo >= 1.0 - 1e-9 && hi <= 300.0 + 1e-9);
}

#[test]
fn clearances_and_red_cables_are_what_cdpr_clearance_reports() {
    let scene = fixture("s3_blocked.json");
    let (plan_file, plan) = save(&["plan", &scene, "--json"], "s3_plan.json");
    let b = view(&[&scene, "--plan", &plan_file], "s3_plan.html");
    assert_eq!(b["paths"][1]["points"], plan["path"]);
    assert_eq!(
        b["summary"]["pathPoints"],
        plan["path"].as_array().unwrap().len()
    );
    let tl = &b["timeline"];
    let n = tl["s"].as_array().unwrap().len();
    let d_min = b["d_min"].as_f64().unwrap();
    let mut red = 0;
    for i in (0..n).step_by(n / 7) {
        let p = numbers(&tl["position"][i]);
        let pose = format!("{},{},{}", p[0], p[1], p[2]);
        let c = json_of(&cdpr(&["clearance", &scene, "--pose", &pose, "--json"]));
        assert!(
            close(&tl["cable_clearance"][i], &c["cables"], 1e-12),
            "sample {i}"
        );
        assert!(
            (tl["platform_clearance"][i].as_f64().unwrap() - c["platform"].as_f64().unwrap()).abs()
                < 1e-12
        );
        for (k, d) in numbers(&c["cables"]).iter().enumerate() {
            assert_eq!(tl["too_close"][i][k], json!(*d < d_min));
            red += usize::from(*d < d_min);
        }
    }
    // Around the cylinder, with the anchors at the corners, cables cross it.
    assert!(red > 0);
}

#[test]
fn plan_flag_without_a_file_plans_as_cdpr_plan_does() {
    let scene = fixture("s1_story.json");
    let plan = json_of(&cdpr(&["plan", &scene, "--json"]));
    let b = view(&[&scene, "--plan"], "story_planned.html");
    assert_eq!(b["source"], "plan");
    assert_eq!(b["paths"][0]["points"], plan["raw_path"]);
    assert_eq!(b["paths"][1]["points"], plan["path"]);
    assert_eq!(b["x_lower"], plan["x_lower"]);
    assert_eq!(b["fingerprint"], plan["scene_fingerprint"]);
}

#[test]
fn plan_and_run_outputs_carry_the_same_fingerprint_of_their_scene() {
    let scene = descent();
    let plan = json_of(&cdpr(&["plan", &scene, "--json"]));
    let run = json_of(&cdpr(&["run", &scene, "--json"]));
    let print = plan["scene_fingerprint"].as_str().unwrap();
    assert_eq!(print.len(), 16);
    assert!(print.chars().all(|c| c.is_ascii_hexdigit()));
    assert_eq!(run["scene_fingerprint"], plan["scene_fingerprint"]);
    let other = json_of(&cdpr(&[
        "plan",
        &fixture("s1_reconfigurable.json"),
        "--json",
    ]));
    assert_ne!(other["scene_fingerprint"], plan["scene_fingerprint"]);
}

#[test]
fn a_plan_of_another_scene_or_a_run_of_another_robot_exits_2_naming_the_mismatch() {
    let story = fixture("s1_story.json");
    let (paper_plan, mut plan) = save(
        &["plan", &fixture("s1_paper.json"), "--json"],
        "paper_plan.json",
    );
    let err = stderr_of_failure(&["view", &story, "--plan", &paper_plan, "-o", "/dev/null"]);
    assert!(
        err.contains("scene_fingerprint") && err.contains("another scene"),
        "{err}"
    );
    plan.as_object_mut().unwrap().remove("scene_fingerprint");
    let bare = write_json("bare_plan.json", &plan);
    let err = stderr_of_failure(&["view", &story, "--plan", &bare, "-o", "/dev/null"]);
    assert!(err.contains("scene_fingerprint: missing"), "{err}");

    let (run_file, mut run) = save(&["run", &descent(), "--json"], "descent_run2.json");
    let ipanema = fixture("s2_ipanema1.json");
    let err = stderr_of_failure(&["view", &ipanema, "--run", &run_file, "-o", "/dev/null"]);
    assert!(
        err.contains("segments[0].anchors") && err.contains("8 cables"),
        "{err}"
    );
    // Anchors that move where the run says they did not.
    run["segments"][0]["anchors"][0] = json!([0.1, 0.0, 0.0]);
    run["segments"][0]["reconfigured"] = json!(false);
    let tampered = write_json("tampered_run.json", &run);
    let err = stderr_of_failure(&["view", &descent(), "--run", &tampered, "-o", "/dev/null"]);
    assert!(
        err.contains("segments[0].anchors") && err.contains("reconfigured"),
        "{err}"
    );
    let err = stderr_of_failure(&[
        "view",
        &story,
        "--plan",
        &scratch("absent.json").display().to_string(),
    ]);
    assert!(err.contains("cannot read"), "{err}");
}

/// A map of the shape `cdpr workspace --json` prints (issue 14), `n` poses on a line.
fn workspace(n: usize) -> Value {
    let poses: Vec<[f64; 6]> = (0..n)
        .map(|i| {
            [
                0.2 + 1.6 * i as f64 / (n - 1) as f64,
                0.75,
                1.0,
                0.0,
                0.0,
                0.0,
            ]
        })
        .collect();
    let reach = [
        "fixed",
        "after_reconfiguration",
        "none_found",
        "proven_none",
    ];
    json!({
        "poses": poses,
        "conditions": {
            "static": {
                "feasible": (0..n).map(|i| i % 4 == 0).collect::<Vec<_>>(),
                "margin": (0..n).map(|i| i as f64 - 10.0).collect::<Vec<_>>(),
            },
            "interference": {
                "feasible": (0..n).map(|i| i % 2 == 0).collect::<Vec<_>>(),
                "margin": (0..n).map(|i| 0.001 * i as f64).collect::<Vec<_>>(),
            },
        },
        "reconfigurable": (0..n).map(|i| reach[i % 4]).collect::<Vec<_>>(),
        "feasible_fraction": 0.25,
    })
}

#[test]
fn a_workspace_map_becomes_a_point_cloud_with_its_verdicts() {
    let scene = fixture("s1_story.json");
    let mut map = workspace(40);
    let file = write_json("map.json", &map);
    let b = view(&[&scene, "--workspace", &file], "map.html");
    let w = &b["workspace_map"];
    assert_eq!(b["summary"]["workspacePoints"], 40);
    assert_eq!(w["positions"].as_array().unwrap().len(), 120);
    let positions = w["positions"].as_array().unwrap();
    assert!(close(
        &json!(positions[..3]),
        &json!([0.2, 0.75, 1.0]),
        1e-12
    ));
    // Codes: 1 fixed, 2 after reconfiguration, 3 none found, 4 proven none.
    assert_eq!(
        json!(w["verdict"].as_array().unwrap()[..4]),
        json!([1, 2, 3, 4])
    );
    let names: Vec<&str> = w["conditions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["interference", "static"]);
    assert_eq!(w["conditions"][1]["unit"], "N");
    assert_eq!(w["conditions"][0]["unit"], "m");
    assert_eq!(w["conditions"][1]["range"], json!([-10.0, 29.0]));
    // Without `reconfigurable`, a pose is feasible when every condition holds.
    map.as_object_mut().unwrap().remove("reconfigurable");
    let file = write_json("map_plain.json", &map);
    let b = view(&[&scene, "--workspace", &file], "map_plain.html");
    let verdict = numbers(&b["workspace_map"]["verdict"]);
    for (i, v) in verdict.iter().enumerate() {
        assert_eq!(*v, f64::from(u8::from(i % 4 == 0)), "pose {i}");
    }
    // Wrong lengths and unknown verdicts name the field.
    let mut short = workspace(10);
    short["conditions"]["static"]["margin"] = json!([1.0, 2.0]);
    let err = stderr_of_failure(&[
        "view",
        &scene,
        "--workspace",
        &write_json("short.json", &short),
    ]);
    assert!(
        err.contains("conditions.static.margin: 2 entries for 10 poses"),
        "{err}"
    );
    let mut odd = workspace(10);
    odd["reconfigurable"][3] = json!("maybe");
    let err = stderr_of_failure(&["view", &scene, "--workspace", &write_json("odd.json", &odd)]);
    assert!(err.contains("reconfigurable[3]"), "{err}");
}

#[test]
fn every_obstacle_kind_reaches_the_page_in_three_js_terms_and_the_data_is_escaped() {
    let mut v = read_fixture("s1_story.json");
    v["robot"]["name"] = json!("robot </script><!-- \u{2028} & co");
    v["robot"]["platform"]["box_center"] = json!([0.0, 0.01, -0.02]);
    v["obstacles"] = json!([
        { "box": { "center": [1.0, 0.5, 1.0], "half_extents": [0.1, 0.2, 0.3], "euler_deg": [0.0, 0.0, 90.0] } },
        { "cylinder": { "a": [0.5, 0.75, 0.5], "b": [1.5, 0.75, 0.5], "radius": 0.25 } },
        { "capsule": { "a": [0.2, 0.2, 1.5], "b": [0.2, 0.2, 1.7], "radius": 0.05 } },
        { "sphere": { "center": [1.8, 1.3, 1.6], "radius": 0.1 } },
        { "convex": { "points": [[0.1, 1.2, 1.0], [0.3, 1.2, 1.0], [0.1, 1.4, 1.0], [0.1, 1.2, 1.2]] } },
    ]);
    let scene = write_json("kinds.json", &v);
    let page = scratch("kinds.html");
    let out = cdpr(&["view", &scene, "-o", page.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(!html.contains("</script><!--"));
    let data = data_text(&html);
    assert!(!data.contains('\u{2028}') && !data.contains('<') && data.contains("\\u2028"));
    let b = blob(&page);
    assert_eq!(b["title"], v["robot"]["name"]);
    // The platform box as the collision layer places it: its size and its centre.
    assert_eq!(b["platform_box"], v["robot"]["platform"]["box"]);
    assert_eq!(b["platform_box_center"], json!([0.0, 0.01, -0.02]));
    let o = b["obstacles"].as_array().unwrap();
    let kinds: Vec<&str> = o.iter().map(|o| o["kind"].as_str().unwrap()).collect();
    assert_eq!(kinds, ["box", "cylinder", "capsule", "sphere", "convex"]);
    // Rz(90°) takes x to y: the first column of the row-major rotation is (0, 1, 0).
    let r = numbers(&o[0]["rotation"]);
    assert!((r[0]).abs() < 1e-12 && (r[3] - 1.0).abs() < 1e-12 && (r[6]).abs() < 1e-12);
    assert!(close(&o[1]["center"], &json!([1.0, 0.75, 0.5]), 1e-12));
    assert!(close(&o[1]["axis"], &json!([1.0, 0.0, 0.0]), 1e-12));
    assert_eq!(o[1]["length"], 1.0);
    assert!(close(&o[2]["axis"], &json!([0.0, 0.0, 1.0]), 1e-12));
    assert!((o[2]["length"].as_f64().unwrap() - 0.2).abs() < 1e-12);
    assert_eq!(o[4]["points"].as_array().unwrap().len(), 4);
    // No path given: one sample at the task's start, and no path points.
    assert_eq!(b["source"], "pose");
    assert_eq!(b["summary"]["pathPoints"], 0);
    assert!(close(
        &b["timeline"]["position"][0],
        &v["task"]["start"],
        0.0
    ));
}

#[test]
fn without_an_output_the_page_lies_beside_the_scene_and_its_path_is_printed() {
    let scene = write_json("beside.json", &read_fixture("s2_ipanema1.json"));
    let out = cdpr(&["view", &scene]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let page = scratch("beside-view.html");
    assert!(page.exists());
    assert!(String::from_utf8_lossy(&out.stdout).starts_with(&page.display().to_string()));
    // IPAnema 1 stand-in: 8 cables, its named pose, feasible tensions there.
    let b = blob(&page);
    assert_eq!(b["cables"], 8);
    assert_eq!(numbers(&b["timeline"]["tensions"][0]).len(), 8);
}
