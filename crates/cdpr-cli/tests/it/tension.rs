//! `cdpr tension` end to end: the JSON keys of docs/scene-format.md, both polygon methods agreeing,
//! the r = 1 interval, exit 1 with a status when infeasible, exit 2 for bad input.

use crate::common::*;

use serde_json::Value;

fn points(v: &Value) -> Vec<Vec<f64>> {
    v.as_array().unwrap().iter().map(numbers).collect()
}

/// `‖J·t + w‖` (N, N·m) for the tensions and wrench of a `cdpr tension --json` output,
/// `J` from `cdpr wrench` at the same pose (`extra`: the same `--pose` flags): the
/// equilibrium the tension command claims, checked outside it.
fn residual(scene: &str, extra: &[&str], out: &Value) -> f64 {
    let mut args = vec!["wrench", scene];
    args.extend_from_slice(extra);
    args.push("--json");
    let j = points(&json(&cdpr(&args))["j"]);
    let (t, w) = (numbers(&out["tensions"]), numbers(&out["wrench"]));
    assert_eq!((j.len(), j[0].len(), w.len()), (w.len(), t.len(), j.len()));
    j.iter()
        .zip(&w)
        .map(|(row, wk)| row.iter().zip(&t).map(|(a, b)| a * b).sum::<f64>() + wk)
        .map(|r| r * r)
        .sum::<f64>()
        .sqrt()
}

#[test]
fn s2_prints_every_key_with_the_right_shapes() {
    let out = cdpr(&["tension", &fixture("s2_ipanema1.json"), "--json"]);
    let v = json_of(&out);
    assert_eq!(v["status"], "ok");
    assert_eq!(v["feasible"], true);
    assert_eq!(v["method"], "clip");
    assert_eq!(v["policy"], "centroid");
    assert_eq!(numbers(&v["t_particular"]).len(), 8);
    let n = points(&v["null_basis"]);
    assert_eq!((n.len(), n[0].len()), (8, 2));
    let polygon = points(&v["polygon"]);
    assert!(polygon.len() >= 3);
    assert!(polygon.iter().all(|p| p.len() == 2));
    assert_eq!(numbers(&v["centroid"]).len(), 2);
    assert!(v["interval"].is_null());
    let t = numbers(&v["tensions"]);
    assert_eq!(t.len(), 8);
    assert!(t.iter().all(|&x| (10.0..=1000.0).contains(&x)));
    // [P2]'s load plus 1 kg of weight: (300, 300, 300 − 9.81, 10, 10, 10).
    let w = numbers(&v["wrench"]);
    assert_eq!(w.len(), 6);
    assert!((w[2] - 290.19).abs() < 1e-9 && w[0] == 300.0 && w[5] == 10.0);
    let r = residual(&fixture("s2_ipanema1.json"), &[], &v);
    assert!(r < 1e-9, "‖J·t + w‖ = {r}");
}

#[test]
fn pairwise_and_clip_print_the_same_polygon() {
    let s2 = fixture("s2_ipanema1.json");
    let a = json(&cdpr(&["tension", &s2, "--method", "pairwise", "--json"]));
    let b = json(&cdpr(&["tension", &s2, "--method", "clip", "--json"]));
    assert_eq!(
        (a["method"].as_str(), b["method"].as_str()),
        (Some("pairwise"), Some("clip"))
    );
    let (pa, pb) = (points(&a["polygon"]), points(&b["polygon"]));
    assert_eq!(pa.len(), pb.len());
    for (p, q) in pa.iter().zip(&pb) {
        assert!((p[0] - q[0]).abs() < 1e-6 && (p[1] - q[1]).abs() < 1e-6);
    }
}

#[test]
fn old_method_name_cui_still_selects_the_pairwise_hull() {
    let s2 = fixture("s2_ipanema1.json");
    let old = json(&cdpr(&["tension", &s2, "--method", "cui", "--json"]));
    let new = json(&cdpr(&["tension", &s2, "--method", "pairwise", "--json"]));
    assert_eq!(old["method"].as_str(), Some("pairwise"));
    assert_eq!(old, new);
}

#[test]
fn qp_min_norm_and_min_sum_give_balanced_tensions() {
    let s2 = fixture("s2_ipanema1.json");
    let norm = json(&cdpr(&[
        "tension", &s2, "--method", "qp", "--policy", "min-norm", "--json",
    ]));
    let sum = json(&cdpr(&["tension", &s2, "--policy", "min-sum", "--json"]));
    for (name, out) in [("min-norm", &norm), ("min-sum", &sum)] {
        let r = residual(&s2, &[], out);
        assert!(r < 1e-9, "{name}: ‖J·t + w‖ = {r}");
        let t = numbers(&out["tensions"]);
        assert!(
            t.iter()
                .all(|&x| (10.0 - 1e-9..=1000.0 + 1e-9).contains(&x)),
            "{name}: {t:?}"
        );
    }
    let (tn, ts) = (numbers(&norm["tensions"]), numbers(&sum["tensions"]));
    let l2 = |t: &[f64]| t.iter().map(|x| x * x).sum::<f64>();
    assert!(l2(&tn) <= l2(&ts) + 1e-6);
    assert!(tn.iter().sum::<f64>() + 1e-6 >= ts.iter().sum::<f64>());
    // The polygon's nearest point to the origin is the QP's answer.
    let poly = json(&cdpr(&["tension", &s2, "--policy", "min-norm", "--json"]));
    for (a, b) in numbers(&poly["tensions"]).iter().zip(&tn) {
        assert!((a - b).abs() < 1e-6);
    }
}

#[test]
fn four_cable_robot_has_an_interval_and_its_midpoint() {
    let out = cdpr(&[
        "tension",
        &fixture("s1_paper.json"),
        "--pose",
        "1.0,0.75,1.0",
        "--json",
    ]);
    let v = json_of(&out);
    assert_eq!(v["redundancy"], 1);
    assert_eq!(v["policy"], "interval-midpoint");
    let iv = numbers(&v["interval"]);
    assert!(iv[0] < iv[1]);
    assert!(v["polygon"].is_null());
    let lambda = numbers(&v["lambda"]);
    assert!((lambda[0] - 0.5 * (iv[0] + iv[1])).abs() < 1e-9);
    let r = residual(&fixture("s1_paper.json"), &["--pose", "1.0,0.75,1.0"], &v);
    assert!(r < 1e-9, "‖J·t + w‖ = {r}");
}

#[test]
fn negative_pose_values_parse_and_human_output_names_the_polygon() {
    let out = cdpr(&[
        "tension",
        &fixture("s2_ipanema1.json"),
        "--pose",
        "-0.1,0,1,0,0,0",
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("tension polygon"), "{text}");
    assert!(text.contains("tensions (N)"), "{text}");
}

#[test]
fn infeasible_load_exits_1_with_status_and_reason() {
    // S2 with ten times [P2]'s load: 1000 N cables cannot hold it.
    let text = std::fs::read_to_string(fixture("s2_ipanema1.json")).unwrap();
    let mut scene: Value = serde_json::from_str(&text).unwrap();
    scene["load"]["force"] = serde_json::json!([3000.0, 3000.0, 3000.0]);
    let file = std::env::temp_dir().join(format!("cdpr_tension_heavy_{}.json", std::process::id()));
    std::fs::write(&file, scene.to_string()).unwrap();
    let out = cdpr(&["tension", file.to_str().unwrap(), "--json"]);
    std::fs::remove_file(&file).ok();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no tensions"));
    let v = json(&out);
    assert_eq!(v["status"], "infeasible");
    assert_eq!(v["feasible"], false);
    assert!(v["tensions"].is_null());
    assert_eq!(points(&v["polygon"]).len(), 0);
    assert_eq!(numbers(&v["t_particular"]).len(), 8);
}

#[test]
fn bad_input_exits_2() {
    let s2 = fixture("s2_ipanema1.json");
    assert_eq!(
        cdpr(&["tension", &s2, "--pose", "1,2"]).status.code(),
        Some(2)
    );
    assert_eq!(
        cdpr(&["tension", &s2, "--policy", "interval-midpoint"])
            .status
            .code(),
        Some(2)
    );
    assert_eq!(
        cdpr(&["tension", "/nonexistent.json"]).status.code(),
        Some(2)
    );
    assert_eq!(
        cdpr(&["tension", &s2, "--method", "simplex"]).status.code(),
        Some(2)
    );
}

#[test]
fn closed_form_failure_exits_1_but_the_improved_method_succeeds() {
    // S2 with t_max = 750 N: the tensions exist, the plain closed form leaves the bounds.
    let text = std::fs::read_to_string(fixture("s2_ipanema1.json")).unwrap();
    let mut scene: Value = serde_json::from_str(&text).unwrap();
    for cable in scene["robot"]["cables"].as_array_mut().unwrap() {
        cable["t_max"] = serde_json::json!(750.0);
    }
    let file = std::env::temp_dir().join(format!("cdpr_tension_cf_{}.json", std::process::id()));
    std::fs::write(&file, scene.to_string()).unwrap();
    let path = file.to_str().unwrap();
    let plain = cdpr(&["tension", path, "--method", "closed-form", "--json"]);
    let improved = cdpr(&[
        "tension",
        path,
        "--method",
        "improved-closed-form",
        "--json",
    ]);
    std::fs::remove_file(&file).ok();
    assert_eq!(plain.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&plain.stderr).contains("closed-form failed"));
    let v = json(&plain);
    assert_eq!(v["status"], "closed_form_failed");
    assert_eq!(v["feasible"], true);
    assert_eq!(improved.status.code(), Some(0));
    let t = numbers(&json(&improved)["tensions"]);
    assert!(t.iter().all(|&x| (10.0 - 1e-9..=750.0 + 1e-9).contains(&x)));
}
