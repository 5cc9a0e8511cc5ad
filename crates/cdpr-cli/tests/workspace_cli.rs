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

#[test]
fn batch_prints_one_line_per_input_line_and_names_bad_lines() {
    use std::io::Write;
    let mut child = Command::new(env!("CARGO_BIN_EXE_cdpr"))
        .args(["batch", SCENE, "-"])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let input =
        "{\"pose\":[1,0.75,1]}\nnot json\n{\"pose\":[1,0.75]}\n{\"pose\":[1,0.75,1,0,0,0]}\n";
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success());
    let lines: Vec<serde_json::Value> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 4);
    for (k, v) in lines.iter().enumerate() {
        assert_eq!(v["line"].as_u64(), Some(k as u64 + 1));
    }
    for k in [1, 2] {
        assert_eq!(lines[k]["status"], "bad_input");
        assert!(
            lines[k]["error"]
                .as_str()
                .unwrap()
                .contains(&format!("line {}", k + 1))
        );
    }
    // The feasible tensions balance the wrench: J t + w = 0 is re-checked by feeding them back.
    let t = &lines[0]["tensions"];
    assert_eq!(lines[0]["feasible"], true);
    let again = format!("{{\"pose\":[1,0.75,1],\"tensions\":{t}}}\n");
    let mut child = Command::new(env!("CARGO_BIN_EXE_cdpr"))
        .args(["batch", SCENE, "-"])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(again.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["feasible"], true);
    assert!(v["stiffness_min_eig"].as_f64().is_some());
}
