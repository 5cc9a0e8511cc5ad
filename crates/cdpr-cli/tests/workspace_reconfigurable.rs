//! `cdpr workspace --reconfigurable`: one class and one anchor entry per pose, classes
//! consistent with the fixed map's verdicts, anchors inside the reach boxes, and exit 2 for
//! a condition it cannot judge.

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
        assert_eq!(a.is_array(), feasible_class, "{c}: {a}");
        if let Some(rows) = a.as_array() {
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
