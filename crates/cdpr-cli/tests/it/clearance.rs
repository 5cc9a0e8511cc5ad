//! `cdpr clearance` end to end: the JSON keys, values against the S1 geometry, the swept
//! variant, and exit status 2 for bad input.

use crate::common::*;

#[test]
fn clearance_at_a_pose_matches_the_s1_geometry() {
    // The platform box (0.2 × 0.2 × 0.1) centred at (1, 0.75, 1.1): its top face at
    // z = 1.05 is 0.3 m below the cylinder's bottom line (z = 0.75).
    let s1 = fixture("s1_paper.json");
    let v = json_of(&cdpr(&["clearance", &s1, "--pose", "1,0.75,1.1", "--json"]));
    assert!((v["platform"].as_f64().unwrap() - 0.3).abs() < 1e-9, "{v}");
    assert_eq!(v["platform_obstacle"], 0);
    let cables = numbers(&v["cables"]);
    assert_eq!(cables.len(), 4);
    // Symmetric about the cylinder's vertical plane y = 0.75: cables 1 and 4, 2 and 3 equal.
    assert!((cables[0] - cables[3]).abs() < 1e-9 && (cables[1] - cables[2]).abs() < 1e-9);
    // Cable 1 from (0, 0, 0) to (0.9, 0.65, 1.05) passes beside the cylinder's end.
    assert!(cables[0] > 0.0 && cables[0] < 0.3, "{cables:?}");
    assert_eq!(v["swept"], false);
    assert_eq!(numbers(&v["cable_platform_interference"]), vec![0.0; 4]);
}

#[test]
fn clearance_swept_to_a_second_pose_is_a_lower_bound() {
    // s1_reconfigurable: the straight start → goal motion grazes the cylinder (the S1 finding, docs/conventions.md).
    let scene = fixture("s1_reconfigurable.json");
    let args = [
        "clearance",
        &scene,
        "--pose",
        "1.4,0.75,1.32",
        "--to",
        "1.4,1.2,0.4",
    ];
    let v = json_of(&cdpr(&[&args[..], &["--json"]].concat()));
    assert_eq!(v["swept"], true);
    let platform = v["platform"].as_f64().unwrap();
    assert!((platform + 0.002).abs() < 1e-3, "{platform}");
    let swept = numbers(&v["cables"]);
    assert!(swept[0] < -0.1, "cable 1 cuts the cylinder: {swept:?}");
    // Every pose on the way is at least as far as the sweep says.
    for k in 0..=10 {
        let s = f64::from(k) / 10.0;
        let pose = format!("1.4,{},{}", 0.75 + 0.45 * s, 1.32 - 0.92 * s);
        let at = json_of(&cdpr(&["clearance", &scene, "--pose", &pose, "--json"]));
        assert!(at["platform"].as_f64().unwrap() >= platform - 1e-9);
        for (c, d) in numbers(&at["cables"]).iter().zip(&swept) {
            assert!(*c >= d - 1e-9, "{pose}: {c} < {d}");
        }
    }
    // The human summary names the cables.
    let out = cdpr(&args);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("cable 1:") && text.contains("swept"),
        "{text}"
    );
}

#[test]
fn clearance_rejects_bad_input_with_exit_2() {
    let s1 = fixture("s1_paper.json");
    for args in [
        vec!["clearance", s1.as_str(), "--pose", "1,2"],
        vec![
            "clearance",
            s1.as_str(),
            "--pose",
            "1,0.75,1",
            "--to",
            "x,0,1",
        ],
        vec!["clearance", "no/such/scene.json", "--pose", "1,0.75,1"],
    ] {
        let out = cdpr(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(!out.stderr.is_empty());
    }
    // A bad obstacle is named by its JSON path.
    let text =
        std::fs::read_to_string(&s1)
            .unwrap()
            .replacen("\"radius\": 0.25", "\"radius\": -0.25", 1);
    let dir = std::env::temp_dir().join(format!("cdpr-clearance-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.json");
    std::fs::write(&bad, text).unwrap();
    let out = cdpr(&["clearance", bad.to_str().unwrap(), "--pose", "1,0.75,1"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("obstacles[0].cylinder.radius"), "{err}");
}

#[test]
fn negative_pose_values_parse() {
    let s1 = fixture("s1_paper.json");
    let v = json_of(&cdpr(&[
        "clearance",
        &s1,
        "--pose",
        "-0.1,0,1,0,0,0.3",
        "--to",
        "1,0.2,1,0,0,-0.2",
        "--json",
    ]));
    assert!(v["sweep_margin"].as_f64().unwrap() > 0.0);
    assert!(v["platform"].as_f64().unwrap() > 0.0);
}
