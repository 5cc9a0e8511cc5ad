//! `cdpr workspace --reconfigurable`: one class and one anchor entry per pose, classes
//! consistent with the fixed map's verdicts, anchors inside the reach boxes, an empty
//! anchor list (not `null`) where no anchors hold a pose, and exit 2 for a condition it
//! cannot judge.

use std::process::Command;

fn cdpr(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_cdpr"))
        .args(args)
        .output()
        .unwrap()
}

const SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/s5_rails.json");

#[test]
fn reconfigurable_json_has_a_class_and_anchors_per_pose() {
    let out = cdpr(&[
        "workspace",
        SCENE,
        "--grid",
        "4,3,2",
        "--reconfigurable",
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let scene: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(SCENE).unwrap()).unwrap();
    let reach = scene["robot"]["reach"].as_array().unwrap();
    let classes = v["reconfigurable"].as_array().unwrap();
    let anchors = v["anchors"].as_array().unwrap();
    let feasible = v["conditions"]["static"]["feasible"].as_array().unwrap();
    assert_eq!((classes.len(), anchors.len()), (24, 24));
    let mut after = 0;
    for ((c, a), f) in classes.iter().zip(anchors).zip(feasible) {
        let c = c.as_str().unwrap();
        // The fixed map's verdict and the class agree; the map contains the fixed one.
        assert_eq!(c == "fixed", f.as_bool().unwrap(), "{c}");
        assert!(
            [
                "fixed",
                "after_reconfiguration",
                "none_found",
                "proven_none"
            ]
            .contains(&c),
            "{c}"
        );
        after += usize::from(c == "after_reconfiguration");
        let feasible_class = c == "fixed" || c == "after_reconfiguration";
        // m × 3 where anchors were found, `[]` where none were.
        let rows = a.as_array().unwrap();
        assert_eq!(!rows.is_empty(), feasible_class, "{c}: {a}");
        {
            assert_eq!(rows.len(), 4);
            for (row, b) in rows.iter().zip(reach) {
                for k in 0..3 {
                    let x = row[k].as_f64().unwrap();
                    let (lo, hi) = (b["min"][k].as_f64().unwrap(), b["max"][k].as_f64().unwrap());
                    assert!(
                        x >= lo - 1e-12 && x <= hi + 1e-12,
                        "{x} outside [{lo}, {hi}]"
                    );
                }
            }
        }
    }
    assert!(after > 0);
    assert!(
        v["reconfigurable_volume_m3"].as_f64().unwrap() > v["fixed_volume_m3"].as_f64().unwrap()
    );
    assert!(
        (v["fixed_volume_m3"].as_f64().unwrap() - v["volume_m3"].as_f64().unwrap()).abs() < 1e-9
    );
}

#[test]
fn a_condition_it_cannot_judge_exits_2_naming_the_flag() {
    let out = cdpr(&[
        "workspace",
        SCENE,
        "--grid",
        "2,2,2",
        "--condition",
        "static,wrench-closure",
        "--reconfigurable",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--reconfigurable") && err.contains("wrench-closure"),
        "{err}"
    );
}

/// A grid with poses no anchors can hold: `anchors[k]` is the empty list there (the output
/// holds no `null`), and the command succeeds in JSON and in human mode.
#[test]
fn a_pose_no_anchors_can_hold_gets_an_empty_anchor_list_and_the_map_succeeds() {
    let scene: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(SCENE).unwrap()).unwrap();
    // Gravity is +z, every reach box lies in the plane z = 0 and the attachments sit 0.05 m
    // above the platform's origin (−z). A pose with z < 0.05 has every attachment at or
    // above (−z of) every reachable anchor: each cable pulls along +z, as gravity does, so
    // no anchor in the reach boxes balances the weight.
    let g = scene["robot"]["gravity"][2].as_f64().unwrap();
    let reach_z_min = scene["robot"]["reach"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b["min"][2].as_f64().unwrap())
        .fold(f64::INFINITY, f64::min);
    let attachment_dz = scene["robot"]["cables"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["attachment"][2].as_f64().unwrap())
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(g > 0.0);
    // The box's lower z layer is at z = -0.05 (cells of 0.7 m from -0.4).
    let z_low = -0.05;
    assert!(
        z_low + attachment_dz < reach_z_min,
        "the low layer must be above the anchors"
    );
    let args = [
        "workspace",
        SCENE,
        "--grid",
        "2,2,2",
        "--box",
        "0,0,-0.4,2,1.5,1.0",
        "--reconfigurable",
    ];
    let human = cdpr(&args);
    assert!(
        human.status.success(),
        "{}",
        String::from_utf8_lossy(&human.stderr)
    );
    assert!(String::from_utf8_lossy(&human.stdout).contains("none found"));
    let out = cdpr(&[&args[..], &["--json"]].concat());
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let poses = v["poses"].as_array().unwrap();
    let classes = v["reconfigurable"].as_array().unwrap();
    let anchors = v["anchors"].as_array().unwrap();
    assert_eq!((poses.len(), classes.len(), anchors.len()), (8, 8, 8));
    let mut unreachable = 0;
    for ((p, c), a) in poses.iter().zip(classes).zip(anchors) {
        let z = p[2].as_f64().unwrap();
        let c = c.as_str().unwrap();
        if (z - z_low).abs() > 1e-9 {
            continue;
        }
        unreachable += 1;
        assert!(c == "none_found" || c == "proven_none", "pose {p}: {c}");
        assert_eq!(a, &serde_json::json!([]), "pose {p}");
        // Directly: no tensions hold it with the initial anchors either.
        let pose = format!(
            "{},{},{}",
            p[0].as_f64().unwrap(),
            p[1].as_f64().unwrap(),
            z
        );
        let t = cdpr(&["tension", SCENE, "--pose", &pose, "--json"]);
        let t: serde_json::Value = serde_json::from_slice(&t.stdout).unwrap();
        assert_eq!(t["feasible"], false, "pose {pose}: {t}");
    }
    assert_eq!(unreachable, 4);
    // The feasible classes keep their m × 3 anchors.
    assert!(
        classes
            .iter()
            .zip(anchors)
            .any(|(c, a)| c == "after_reconfiguration" && a.as_array().unwrap().len() == 4)
    );
}
