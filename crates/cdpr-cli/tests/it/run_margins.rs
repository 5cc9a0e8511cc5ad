//! `cdpr run --json` on fixtures/s1_story.json: every segment carries its seven margins,
//! all ≥ 0 or "unbounded", and an independent re-check — its own sampling and its own
//! distance code and statics, not the library's (xtask's `walk_check`, included here as
//! the very file the reproduction uses) — agrees with every one of them: cable sweeps,
//! cable pairs, cables in the platform, tensions along each segment, anchors in their
//! boxes, anchor moves and the platform.

use crate::common::*;

use serde_json::Value;

#[allow(dead_code)]
#[path = "../../../../xtask/src/walk_check/mod.rs"]
mod walk_check;

#[test]
fn every_served_segment_has_seven_margins_and_the_re_check_agrees() {
    let file = fixture("s1_story.json");
    let scene: Value = serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
    // A debug build on a busy machine walks for longer than the default 10 s budget.
    let out = cdpr(&["run", &file, "--json", "--time-limit", "600"]);
    let v = json_of(&out);
    let segments = v["segments"].as_array().unwrap();
    assert!(!segments.is_empty());
    let keys = [
        "cable_obstacle",
        "cable_cable",
        "cable_platform",
        "tension_low",
        "tension_high",
        "anchor_move",
        "platform_obstacle",
    ];
    for s in segments {
        let m = s["margins"].as_object().unwrap();
        assert_eq!(m.len(), 7, "{m:?}");
        for k in keys {
            let x = &m[k];
            assert!(
                x == "unbounded" || x.as_f64().is_some_and(|x| x >= 0.0),
                "segment {}: {k} = {x}",
                s["index"]
            );
        }
        // No anchor moved: its margin does not apply.
        if s["reconfigured"] == false {
            assert_eq!(m["anchor_move"], "unbounded");
        }
    }

    // The independent re-check, at walk_check::SAMPLES poses a segment.
    let d_min = scene["reconfig"]["d_min"].as_f64().unwrap();
    let d_cable = scene["reconfig"]["cable_clearance"]
        .as_f64()
        .unwrap_or(d_min);
    let th = walk_check::Thresholds { d_min, d_cable };
    let check = walk_check::check_walk(&scene, segments, th).unwrap();
    assert!(check.holds(), "{:#?}", check.problems);
    assert!(
        check.cable_obstacle >= d_min && check.platform_obstacle > 0.0,
        "{check:?}"
    );
    assert_eq!(check.tension_poses, segments.len() * walk_check::SAMPLES);
    assert!(
        segments.iter().any(|s| s["reconfigured"] == true),
        "an anchor move is re-checked"
    );

    // And it can fail: a margin reported 1 cm too high, an anchor outside its box.
    let mut tampered = segments.clone();
    let m = tampered[3]["margins"]["cable_obstacle"].as_f64().unwrap();
    tampered[3]["margins"]["cable_obstacle"] = serde_json::json!(m + 0.01);
    let check = walk_check::check_walk(&scene, &tampered, th).unwrap();
    assert!(
        check
            .problems
            .iter()
            .any(|p| p.starts_with("segment 3: cable_obstacle")),
        "{:?}",
        check.problems
    );
    let mut tampered = segments.clone();
    let last = tampered.len() - 1;
    tampered[last]["anchors"][0][0] = serde_json::json!(-0.5);
    let check = walk_check::check_walk(&scene, &tampered, th).unwrap();
    assert!(
        check
            .problems
            .iter()
            .any(|p| p.contains("outside its reach box")),
        "{:?}",
        check.problems
    );
}
