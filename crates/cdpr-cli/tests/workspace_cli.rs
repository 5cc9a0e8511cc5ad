//! `cdpr workspace`: the JSON shape, the CSV rows, and exit 2 naming the field for bad input.

use std::process::Command;

fn cdpr(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_cdpr"))
        .args(args)
        .output()
        .unwrap()
}

const SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/s1_story.json");

#[test]
fn json_has_one_entry_per_pose_and_csv_one_row_per_pose() {
    let csv = std::env::temp_dir().join(format!("cdpr-ws-{}.csv", std::process::id()));
    let out = cdpr(&[
        "workspace",
        SCENE,
        "--grid",
        "3,2,2",
        "--json",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["poses"].as_array().unwrap().len(), 12);
    let feasible = v["conditions"]["static"]["feasible"].as_array().unwrap();
    let margin = v["conditions"]["static"]["margin"].as_array().unwrap();
    assert_eq!((feasible.len(), margin.len()), (12, 12));
    for (f, m) in feasible.iter().zip(margin) {
        assert_eq!(f.as_bool().unwrap(), m.as_f64().unwrap() >= 0.0);
    }
    let count = feasible.iter().filter(|f| f.as_bool().unwrap()).count();
    assert_eq!(
        v["feasible_fraction"].as_f64().unwrap(),
        count as f64 / 12.0
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    std::fs::remove_file(&csv).ok();
    assert_eq!(text.lines().count(), 13);
}

#[test]
fn bad_input_exits_2_naming_the_field() {
    for (args, field) in [
        (vec!["--grid", "0,2,2"], "--grid[0]"),
        (vec!["--condition", "static,nope"], "--condition[1]"),
        (vec!["--box", "0,0,0,1,1,nan"], "--box"),
        (vec!["--grid", "2,2"], "--grid"),
    ] {
        let mut all = vec!["workspace", SCENE];
        all.extend(args);
        let out = cdpr(&all);
        assert_eq!(out.status.code(), Some(2));
        assert!(
            String::from_utf8_lossy(&out.stderr).contains(field),
            "{field}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}
