//! The `cdpr` binary end to end: JSON keys and shapes, exit codes, error messages.

use crate::common::*;

use serde_json::Value;
use std::process::Output;

#[test]
fn check_prints_the_summary_keys() {
    let v = json_of(&cdpr(&["check", &fixture("s2_ipanema1.json"), "--json"]));
    assert_eq!(v["cables"], 8);
    assert_eq!(v["dof"], 6);
    assert_eq!(v["redundancy"], 2);
    assert_eq!(v["obstacles"], 0);
    assert!(v["robot"].as_str().unwrap().contains("IPAnema"));
    let v = json_of(&cdpr(&["--json", "check", &fixture("s1_paper.json")]));
    assert_eq!(
        (v["cables"].clone(), v["dof"].clone()),
        (4.into(), 3.into())
    );
    assert_eq!(v["obstacles"], 1);
}

#[test]
fn wrench_takes_negative_values_and_degrees() {
    let out = cdpr(&[
        "wrench",
        &fixture("s2_ipanema1.json"),
        "--pose",
        "-0.1,0,1,0,-5,90",
        "--deg",
        "--json",
    ]);
    let v = json_of(&out);
    let pose: Vec<f64> = v["pose"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(pose[0], -0.1);
    assert!((pose[4] + 5f64.to_radians()).abs() < 1e-15);
    assert!((pose[5] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    let j = matrix(&v["j"]);
    assert_eq!((j.len(), j[0].len()), (6, 8));
    let units = matrix(&v["unit_vectors"]);
    let lengths = v["lengths"].as_array().unwrap();
    assert_eq!((units.len(), lengths.len()), (8, 8));
    for (i, u) in units.iter().enumerate() {
        // The force rows of J are the unit vectors.
        for k in 0..3 {
            assert_eq!(j[k][i], u[k]);
        }
        let norm: f64 = u.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!((norm - 1.0).abs() < 1e-12);
    }
}

#[test]
fn stiffness_prints_k1_k2_and_their_sum() {
    let v = json_of(&cdpr(&[
        "stiffness",
        &fixture("s1_reconfigurable.json"),
        "--pose",
        "1.0,0.75,1.0",
        "--tensions",
        "5,5,5,5",
        "--json",
    ]));
    let (k1, k2, k) = (matrix(&v["k1"]), matrix(&v["k2"]), matrix(&v["k"]));
    assert_eq!((k.len(), k[0].len()), (3, 3));
    for a in 0..3 {
        for b in 0..3 {
            assert!((k1[a][b] + k2[a][b] - k[a][b]).abs() <= 1e-9 * k[a][b].abs().max(1.0));
            assert!((k2[a][b] - k2[b][a]).abs() <= 1e-9 * k2[a][b].abs().max(1.0));
        }
    }
    assert!(v["measures"]["frobenius"].as_f64().unwrap() > 0.0);
}

#[test]
fn pose_defaults_to_the_scenes_named_pose() {
    let named = json_of(&cdpr(&["wrench", &fixture("s2_ipanema1.json"), "--json"]));
    let given = json_of(&cdpr(&[
        "wrench",
        &fixture("s2_ipanema1.json"),
        "--pose",
        "0.1,0.1,0.8,5,5,5",
        "--deg",
        "--json",
    ]));
    assert_eq!(named["j"], given["j"]);
}

fn assert_bad_input(out: &Output, needle: &str) {
    assert_eq!(
        out.status.code(),
        Some(2),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains(needle),
        "stderr {stderr:?} should contain {needle:?}"
    );
}

#[test]
fn bad_scene_files_exit_2_with_the_json_path() {
    let dir = std::env::temp_dir().join(format!("cdpr-cli-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(fixture("s1_paper.json")).unwrap();
    let mut v: Value = serde_json::from_str(&text).unwrap();
    v["robot"]["cables"][3]
        .as_object_mut()
        .unwrap()
        .remove("anchor");
    let file = dir.join("missing_anchor.json");
    std::fs::write(&file, v.to_string()).unwrap();
    let out = cdpr(&["check", file.to_str().unwrap()]);
    assert_bad_input(&out, "robot.cables[3].anchor");
    assert_bad_input(&out, "missing_anchor.json");

    let mut v: Value = serde_json::from_str(&text).unwrap();
    v["robot"]["cables"][1]["t_min"] = Value::from(500.0);
    let file = dir.join("bounds.json");
    std::fs::write(&file, v.to_string()).unwrap();
    let out = cdpr(&["wrench", file.to_str().unwrap(), "--json"]);
    assert_bad_input(&out, "robot.cables[1]");
    let body: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(body["status"], "bad_input");

    let out = cdpr(&["check", dir.join("absent.json").to_str().unwrap()]);
    assert_bad_input(&out, "absent.json");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_arguments_exit_2_naming_the_argument() {
    let s1 = fixture("s1_paper.json");
    assert_bad_input(&cdpr(&["wrench", &s1, "--pose", "1,2"]), "--pose");
    assert_bad_input(
        &cdpr(&["wrench", &s1, "--pose", "1,x,2"]),
        "--pose: entry 2",
    );
    assert_bad_input(
        &cdpr(&[
            "stiffness",
            &s1,
            "--pose",
            "1,0.75,1",
            "--tensions",
            "1,2,3",
        ]),
        "--tensions: expected 4",
    );
    assert_bad_input(
        &cdpr(&[
            "stiffness",
            &s1,
            "--pose",
            "1,0.75,1",
            "--tensions",
            "1,2,-3,4",
        ]),
        "--tensions: entry 3",
    );
    // A pose where cable 1's attachment sits on its anchor.
    assert_bad_input(&cdpr(&["wrench", &s1, "--pose", "0.1,0.1,0.05"]), "cable 1");
    // clap's own usage errors also exit 2.
    assert_eq!(cdpr(&["wrench"]).status.code(), Some(2));
}

#[test]
fn the_readme_worked_example_is_what_the_binary_prints() {
    // Every line the README shows for these commands is printed by them, so the example
    // cannot drift from the code.
    let readme = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../README.md"),
    )
    .unwrap();
    let s1 = fixture("s1_reconfigurable.json");
    for args in [
        vec!["check", s1.as_str()],
        vec![
            "stiffness",
            s1.as_str(),
            "--pose",
            "1.0,0.75,1.0",
            "--tensions",
            "5,5,5,5",
        ],
    ] {
        let out = cdpr(&args);
        assert!(out.status.success());
        let text = String::from_utf8_lossy(&out.stdout)
            .replace(s1.as_str(), "fixtures/s1_reconfigurable.json");
        for line in text.lines() {
            assert!(
                readme.contains(line),
                "README lacks `{line}` of `cdpr {}`",
                args.join(" ")
            );
        }
    }
}
