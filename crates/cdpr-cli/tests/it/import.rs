//! `cdpr import caspr`: each shipped CASPR model imports, checks and holds its weight at
//! `q_initial`; bad model files exit 2 naming the file and line.

use crate::common::*;

use std::path::PathBuf;
use std::process::Output;

/// (scene file, model folder, file stem, extra arguments).
const MODELS: &[(&str, &str, &str, &[&str])] = &[
    ("ipanema1.json", "IPAnema_1", "IPAnema_1", &[]),
    (
        "ipanema1_iros2016.json",
        "IPAnema_1",
        "IPAnema_1",
        &[
            "--cable-set",
            "IROS_CASPR_2016",
            "--trajectories",
            "TRAJECTORIES",
            "--trajectory",
            "traj_1",
        ],
    ),
    ("kntu_planar.json", "KNTU_planar", "KNTU_planar", &[]),
    ("acrobot.json", "ACROBOT", "ACROBOT", &[]),
    (
        "nist_robocrane.json",
        "NIST_ROBOCRANE",
        "NIST_RoboCrane",
        &[],
    ),
];

fn model_file(dir: &str, stem: &str, kind: &str) -> String {
    fixture(&format!("caspr/{dir}/{stem}_{kind}.xml"))
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("cdpr-import-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Runs `cdpr import caspr` on a model with `extra` arguments.
fn import(dir: &str, stem: &str, extra: &[&str]) -> Output {
    let trajectories = model_file(dir, stem, "trajectories");
    let mut args = vec![
        "import".to_owned(),
        "caspr".to_owned(),
        model_file(dir, stem, "bodies"),
        model_file(dir, stem, "cables"),
    ];
    args.extend(extra.iter().map(|a| {
        if *a == "TRAJECTORIES" {
            trajectories.clone()
        } else {
            (*a).to_owned()
        }
    }));
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    cdpr(&args)
}

#[test]
fn every_model_imports_checks_and_is_feasible_at_q_initial() {
    let dir = scratch("models");
    for (json, folder, stem, extra) in MODELS {
        let out_file = dir.join(json);
        let out_path = out_file.display().to_string();
        let mut args = extra.to_vec();
        args.extend(["-o", &out_path]);
        let out = import(folder, stem, &args);
        assert!(out.status.success(), "{json}: {}", stderr(&out));
        // The defaults are said on stderr, naming the fields.
        let warnings = stderr(&out);
        assert!(
            warnings.contains("warning: robot.cables[*].ea"),
            "{warnings}"
        );
        assert!(
            warnings.contains("warning: robot.platform.box"),
            "{warnings}"
        );
        // What the binary writes is the fixture.
        let written = std::fs::read_to_string(&out_file).unwrap();
        let stored = std::fs::read_to_string(fixture(&format!("caspr/{json}"))).unwrap();
        assert_eq!(written, stored, "{json}");

        let check = json_of(&cdpr(&["check", &out_path, "--json"]));
        assert_eq!(check["status"], "ok", "{json}");

        // At q_initial (poses[0]) tensions within CASPR's force limits hold the platform:
        // t_min <= t <= t_max and J·t + w = 0, re-checked with `cdpr wrench`'s J.
        let v = json_of(&cdpr(&["tension", &out_path, "--json"]));
        assert_eq!(v["feasible"], true, "{json}");
        let t = numbers(&v["tensions"]);
        let (lo, hi) = (numbers(&v["t_min"]), numbers(&v["t_max"]));
        for i in 0..t.len() {
            assert!(
                lo[i] - 1e-9 <= t[i] && t[i] <= hi[i] + 1e-9,
                "{json}: cable {}",
                i + 1
            );
        }
        let w = numbers(&v["wrench"]);
        let j = matrix(&json_of(&cdpr(&["wrench", &out_path, "--json"]))["j"]);
        for (row, w_k) in j.iter().zip(&w) {
            let jt: f64 = row.iter().zip(&t).map(|(a, b)| a * b).sum();
            let scale = 1.0 + t.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            assert!(
                (jt + w_k).abs() < 1e-9 * scale,
                "{json}: J·t + w = {}",
                jt + w_k
            );
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn without_an_output_file_the_scene_goes_to_stdout() {
    let out = import("KNTU_planar", "KNTU_planar", &[]);
    assert!(out.status.success(), "{}", stderr(&out));
    let printed = String::from_utf8_lossy(&out.stdout);
    let stored = std::fs::read_to_string(fixture("caspr/kntu_planar.json")).unwrap();
    assert_eq!(printed, stored);

    let v = json_of(&import(
        "KNTU_planar",
        "KNTU_planar",
        &["--json", "--ea", "2e5"],
    ));
    assert_eq!(v["joint"], "PLANAR_XY");
    assert_eq!(v["motion"], "planar3");
    assert_eq!(v["cables"], 4);
    assert_eq!(v["scene"]["robot"]["cables"][0]["ea"], 2e5);
    // EA given: only the platform box is left to warn about.
    assert_eq!(
        v["warnings"].as_array().unwrap().len(),
        1,
        "{}",
        v["warnings"]
    );
}

#[test]
fn a_trajectory_becomes_the_task_when_asked() {
    let v = json_of(&import(
        "IPAnema_1",
        "IPAnema_1",
        &[
            "--trajectories",
            "TRAJECTORIES",
            "--trajectory",
            "traj_z_up",
            "--as-task",
            "--json",
        ],
    ));
    assert_eq!(v["has_task"], true);
    assert_eq!(numbers(&v["scene"]["task"]["start"]), [1.0, 1.0, 0.1]);
    assert_eq!(numbers(&v["scene"]["task"]["goal"]), [1.0, 1.0, 0.2]);
}

/// Writes `text` to a file in `dir` and returns its path.
fn write(dir: &std::path::Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

/// Asserts exit 2 with `error: FILE:LINE:` and `needle` on stderr.
fn assert_bad_model(out: &Output, file: &str, line: usize, needle: &str) {
    let err = stderr(out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.starts_with(&format!("error: {file}:{line}:")), "{err}");
    assert!(err.contains(needle), "`{needle}` not in {err}");
}

#[test]
fn bad_model_files_exit_2_naming_the_file_and_line() {
    let dir = scratch("bad");
    let bodies = std::fs::read_to_string(model_file("IPAnema_1", "IPAnema_1", "bodies")).unwrap();
    let cables = std::fs::read_to_string(model_file("IPAnema_1", "IPAnema_1", "cables")).unwrap();
    let good_bodies = model_file("IPAnema_1", "IPAnema_1", "bodies");
    let good_cables = model_file("IPAnema_1", "IPAnema_1", "cables");
    // The 1-based line of `needle`.
    let line_of =
        |text: &str, needle: &str| text[..text.find(needle).unwrap()].matches('\n').count() + 1;
    let joint_line = line_of(&bodies, "<joint");

    // Truncated: the place is the end of the file.
    let cut = &cables[..cables.find("cable 5").unwrap()];
    let file = write(&dir, "truncated.xml", cut);
    let out = cdpr(&["import", "caspr", &good_bodies, &file]);
    assert_bad_model(&out, &file, cut.lines().count(), "truncated");

    // Wrong number of coordinates.
    let text = bodies.replace(r#"q_initial="0 0 1.0 0 0 0""#, r#"q_initial="0 0 1.0""#);
    let file = write(&dir, "short_q.xml", &text);
    let out = cdpr(&["import", "caspr", &file, &good_cables]);
    assert_bad_model(&out, &file, joint_line, "expected 6 numbers, got 3");

    // Unknown joint type.
    let text = bodies.replace("SPATIAL_EULER_XYZ", "SPATIAL_EULER_ZYX");
    let file = write(&dir, "joint.xml", &text);
    let out = cdpr(&["import", "caspr", &file, &good_cables]);
    assert_bad_model(&out, &file, joint_line, "unknown joint type");

    // A cable with one attachment: drop cable 1's platform attachment.
    let at = cables.find("<location>-0.06 0.06 0.0</location>").unwrap();
    let open = cables[..at].rfind("<attachment>").unwrap();
    let close = at + cables[at..].find("</attachment>").unwrap() + "</attachment>".len();
    let text = format!("{}{}", &cables[..open], &cables[close..]);
    let file = write(&dir, "one_attachment.xml", &text);
    let out = cdpr(&["import", "caspr", &good_bodies, &file]);
    assert_bad_model(
        &out,
        &file,
        line_of(&text, "<attachments>"),
        "1 attachment(s)",
    );

    // An unsupported feature: a spring cable.
    let text = cables.replacen("cable_ideal", "cable_linear_spring", 2);
    let file = write(&dir, "spring.xml", &text);
    let out = cdpr(&["import", "caspr", &good_bodies, &file, "--json"]);
    assert_bad_model(
        &out,
        &file,
        line_of(&text, "<cable_linear_spring"),
        "not supported",
    );
    assert_eq!(json(&out)["status"], "bad_input");

    // A missing file, and bad options.
    let out = cdpr(&["import", "caspr", "no/such/bodies.xml", &good_cables]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("cannot read no/such/bodies.xml"),
        "{}",
        stderr(&out)
    );
    let out = cdpr(&[
        "import",
        "caspr",
        &good_bodies,
        &good_cables,
        "--platform-box",
        "0.1,0.1",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("--platform-box: expected 3 numbers"),
        "{}",
        stderr(&out)
    );
    let out = cdpr(&["import", "caspr", &good_bodies, &good_cables, "--ea", "0"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("option `ea`"), "{}", stderr(&out));
    let out = cdpr(&[
        "import",
        "caspr",
        &good_bodies,
        &good_cables,
        "--trajectory",
        "traj_1",
    ]);
    assert_eq!(
        out.status.code(),
        Some(2),
        "clap: --trajectory needs --trajectories"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_readme_section_on_bringing_a_robot_is_what_the_binary_does() {
    let readme = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../README.md"),
    )
    .unwrap();
    let dir = scratch("readme");
    // The import and check lines it shows are what the binary prints.
    let out_file = dir.join("ipanema1.json").display().to_string();
    let bodies = fixture("caspr/IPAnema_1/IPAnema_1_bodies.xml");
    let cables = fixture("caspr/IPAnema_1/IPAnema_1_cables.xml");
    for args in [
        vec!["import", "caspr", &bodies, &cables, "-o", &out_file],
        vec!["check", &out_file],
    ] {
        let out = cdpr(&args);
        assert!(out.status.success(), "{}", stderr(&out));
        let text = String::from_utf8_lossy(&out.stdout).replace(&out_file, "ipanema1.json");
        for line in text.lines() {
            assert!(
                readme.contains(line),
                "README lacks `{line}` of `cdpr {}`",
                args.join(" ")
            );
        }
    }
    // Its hand-written scene is valid and holds its weight at its named pose.
    let start = readme.find("```json\n").expect("a JSON example") + "```json\n".len();
    let end = start + readme[start..].find("```").unwrap();
    let scene = dir.join("hand.json");
    std::fs::write(&scene, &readme[start..end]).unwrap();
    let scene = scene.display().to_string();
    assert_eq!(json_of(&cdpr(&["check", &scene, "--json"]))["status"], "ok");
    assert_eq!(
        json_of(&cdpr(&["tension", &scene, "--json"]))["feasible"],
        true
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
