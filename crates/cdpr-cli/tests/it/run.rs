//! `cdpr run` end to end: a task whose walk reconfigures once and re-verifies, the
//! printed S1 goal that no anchor can serve, and reach boxes shrunk to points.

use crate::common::*;

use serde_json::Value;
use std::path::PathBuf;

/// The S1 moved-goal fixture edited by `edit`, written to a scratch file.
fn edited(name: &str, edit: impl FnOnce(&mut Value)) -> PathBuf {
    let mut v: Value =
        serde_json::from_str(&std::fs::read_to_string(fixture("s1_reconfigurable.json")).unwrap())
            .unwrap();
    edit(&mut v);
    let dir = std::env::temp_dir().join(format!("cdpr-run-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join(name);
    std::fs::write(&file, v.to_string()).unwrap();
    file
}

#[test]
fn a_descent_to_the_moved_goal_reconfigures_once() {
    // Start above the cylinder's +y side: the straight descent is the plan, and cable 1
    // touches the cylinder on the last segment with the initial anchors.
    let file = edited("descent.json", |v| {
        v["task"]["start"] = serde_json::json!([1.4, 1.2, 0.15])
    });
    let out = cdpr(&["run", file.to_str().unwrap(), "--json"]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["status"], "ok");
    let segments = v["segments"].as_array().unwrap();
    assert!(!segments.is_empty());
    let reconfigured: Vec<&Value> = segments
        .iter()
        .filter(|s| s["reconfigured"] == true)
        .collect();
    assert_eq!(v["reconfigurations"], reconfigured.len());
    assert_eq!(reconfigured.len(), 1, "the descent reconfigures once");
    let d_min = 0.02;
    for s in segments {
        for key in [
            "from",
            "to",
            "anchors",
            "tensions",
            "platform_clearance",
            "cable_clearance",
            "reconfigured",
        ] {
            assert!(!s[key].is_null(), "segment lacks {key}");
        }
        assert_eq!(s["anchors"].as_array().unwrap().len(), 4);
        for d in s["cable_clearance"].as_array().unwrap() {
            assert!(d.as_f64().unwrap() >= d_min - 1e-9);
        }
        for t in s["tensions"].as_array().unwrap() {
            let t = t.as_f64().unwrap();
            assert!((1.0 - 1e-9..=300.0 + 1e-9).contains(&t));
        }
    }
}

#[test]
fn the_printed_goal_exits_1_naming_cable_1() {
    let out = cdpr(&["run", &fixture("s1_paper.json"), "--json"]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("cable 1's reach box") && stderr.contains("path's end"),
        "{stderr}"
    );
    assert!(stderr.contains("segment"), "{stderr}");
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["status"], "no_anchors");
    assert!(v.get("segments").is_none(), "nothing half-written");
    let best = v["failure"]["reachable"][0]["best_clearance"]
        .as_f64()
        .unwrap();
    assert!((-0.12..-0.09).contains(&best), "best clearance {best}");
    // The "none" is proven, and both outputs carry the bound it proved.
    let cert = &v["failure"]["reachable"][0]["certificate"];
    assert_eq!(cert["outcome"], "none_exists", "{cert}");
    let bound = cert["bound"].as_f64().unwrap();
    assert!(best <= bound && bound < 0.02, "bound {bound}");
    let proven = format!("proven: no anchor in the box has clearance above {bound:.4} m");
    assert!(stderr.contains(&proven), "{stderr}");
}

#[test]
fn reach_boxes_shrunk_to_points_exit_1_naming_segment_and_constraint() {
    let file = edited("points.json", |v| {
        let anchors: Vec<Value> = v["robot"]["cables"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["anchor"].clone())
            .collect();
        v["robot"]["reach"] = Value::Array(
            anchors
                .into_iter()
                .map(|a| serde_json::json!({"min": a, "max": a}))
                .collect(),
        );
        v["task"]["start"] = serde_json::json!([1.4, 1.2, 0.15]);
    });
    let out = cdpr(&["run", file.to_str().unwrap(), "--json"]);
    assert_eq!(
        out.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v.get("segments").is_none());
    assert!(v["failure"]["segment"].as_u64().is_some());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("segment") && stderr.contains("cable 1"),
        "{stderr}"
    );
}
