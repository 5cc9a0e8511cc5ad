//! `cdpr workspace`: the JSON shape, the CSV rows, the SVG slices, the orientation maps,
//! the scene's `workspace_analysis` section, the time limit, and exit 2 naming the field
//! for bad input.

use crate::common::{cdpr, numbers};
use serde_json::{Value, json};
use std::path::PathBuf;
use std::process::Command;

const SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/s1_story.json");
const PAPER: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/s1_paper.json");
const IPANEMA: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../fixtures/s2_ipanema1.json"
);

/// A fresh scratch path for this test process.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("cdpr-ws-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// Runs `cdpr workspace ARGS --json`, expecting success, and returns the object.
fn map(args: &[&str]) -> Value {
    let mut all = vec!["workspace"];
    all.extend(args);
    all.push("--json");
    let out = cdpr(&all);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn bools(v: &Value) -> Vec<bool> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|b| b.as_bool().unwrap())
        .collect()
}

/// A copy of a fixture with `workspace_analysis` set to `section`.
fn with_section(fixture: &str, name: &str, section: Value) -> String {
    let mut v: Value = serde_json::from_str(&std::fs::read_to_string(fixture).unwrap()).unwrap();
    v["workspace_analysis"] = section;
    let path = scratch(name);
    std::fs::write(&path, v.to_string()).unwrap();
    path.to_str().unwrap().to_owned()
}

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
    let valid = "static, wrench-feasible, wrench-closure, interference, stiffness";
    for (args, field) in [
        (vec!["--grid", "0,2,2"], "--grid[0]"),
        (vec!["--condition", "static,nope"], "--condition[1]"),
        (vec!["--condition", "static,nope"], valid),
        (vec!["--box", "0,0,0,1,1,nan"], "--box"),
        (vec!["--grid", "2,2"], "--grid"),
        (
            vec![
                "--condition",
                "wrench-feasible",
                "--wrench-box",
                "-1,-1,-1,1,nan,1",
            ],
            "--wrench-box: entry 5 is not finite",
        ),
        (
            vec![
                "--condition",
                "wrench-feasible",
                "--wrench-vertices",
                "0,0,0;0,NaN,0",
            ],
            "--wrench-vertices: entry 2 is not finite",
        ),
        (
            vec![
                "--condition",
                "wrench-feasible",
                "--wrench-box",
                "-1,-1,-1,1,1e300,1",
            ],
            "--wrench-box[4]: must be in",
        ),
        (
            vec![
                "--condition",
                "wrench-feasible",
                "--wrench-vertices",
                "0,0,0;0,0,-2e10",
            ],
            "--wrench-vertices[1][2]: must be in",
        ),
        (
            vec![
                "--condition",
                "wrench-feasible",
                "--wrench-vertices",
                "0,0,0;0,0",
            ],
            "--wrench-vertices[1]: expected 3 entries",
        ),
        (vec!["--condition", "wrench-feasible"], "wrench set"),
        (vec!["--map", "orientation"], "--orientations"),
        (
            vec![
                "--map",
                "orientation",
                "--orientations",
                "0:0:0,0:0:1,0:0:1",
            ],
            "--orientations.counts[0]",
        ),
        (vec!["--stiffness-threshold", "-1"], "--stiffness-threshold"),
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

#[test]
fn a_bad_workspace_analysis_section_exits_2_naming_its_path() {
    for (section, field) in [
        (json!({"grid": [0, 2, 2]}), "workspace_analysis.grid[0]"),
        (json!({"grid": [2, 2, 2], "gird": 1}), "gird"),
        (
            json!({"conditions": ["static", "nope"]}),
            "workspace_analysis.conditions[1]",
        ),
        (json!({"conditions": []}), "workspace_analysis.conditions"),
        (
            json!({"wrench_set": {"vertices": [[0, 0]]}}),
            "workspace_analysis.wrench_set.vertices[0]",
        ),
        (
            json!({"wrench_set": {"box": {"min": [0, 0, 0], "max": [0, 2e10, 0]}}}),
            "workspace_analysis.wrench_set.box.max[1]",
        ),
        (
            json!({"orientations": {"list": [[0, 0, 0], [0, 0, 99]]}}),
            "workspace_analysis.orientations[1][2]: must be in",
        ),
        (
            json!({"stiffness_threshold": -2}),
            "workspace_analysis.stiffness_threshold",
        ),
    ] {
        let scene = with_section(SCENE, "bad_section.json", section);
        let out = cdpr(&["workspace", &scene]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{field}: {err}");
        assert!(err.contains(field), "{field}: {err}");
    }
}

#[test]
fn every_condition_at_once_gives_each_its_verdicts_and_the_conjunction() {
    let v = map(&[
        PAPER,
        "--grid",
        "4,3,3",
        "--condition",
        "static,wrench-feasible,wrench-closure,interference,stiffness",
        "--wrench-box",
        "-2,-2,-2,2,2,2",
    ]);
    let n = 36;
    assert_eq!(v["poses"].as_array().unwrap().len(), n);
    let conditions = v["conditions"].as_object().unwrap();
    assert_eq!(conditions.len(), 5);
    let mut all = vec![true; n];
    for (name, c) in conditions {
        let f = bools(&c["feasible"]);
        let m = c["margin"].as_array().unwrap();
        assert_eq!((f.len(), m.len()), (n, n), "{name}");
        for (k, f) in f.iter().enumerate() {
            all[k] &= f;
            if name != "wrench-closure" {
                assert_eq!(*f, m[k].as_f64().unwrap() >= 0.0, "{name}[{k}]");
            }
        }
    }
    assert_eq!(bools(&v["feasible"]), all);
    let count = all.iter().filter(|f| **f).count();
    assert_eq!(
        v["feasible_fraction"].as_f64().unwrap(),
        count as f64 / n as f64
    );
    // The wrench set contains zero, so wrench-feasible implies static.
    let s = bools(&v["conditions"]["static"]["feasible"]);
    let w = bools(&v["conditions"]["wrench-feasible"]["feasible"]);
    assert!(s.iter().zip(&w).all(|(s, w)| *s || !*w));
    // The cylinder blocks some cables: interference decides somewhere.
    assert!(bools(&v["conditions"]["interference"]["feasible"]).contains(&false));
    for key in ["volume_m3", "elapsed_ms", "poses_per_second"] {
        assert!(v[key].as_f64().unwrap() >= 0.0, "{key}");
    }
    // The scene it was computed from, as plan and run name it (`cdpr view` checks it).
    assert!(!v["scene_fingerprint"].as_str().unwrap().is_empty());
}

#[test]
fn svg_slices_colour_each_cell_by_its_verdict() {
    let dir = scratch("svg");
    let v = map(&[
        PAPER,
        "--grid",
        "5,4,3",
        "--condition",
        "static,interference",
        "--svg",
        dir.to_str().unwrap(),
    ]);
    let feasible = bools(&v["feasible"]);
    let first = bools(&v["conditions"]["static"]["feasible"]);
    let (nx, ny) = (5, 4);
    let mut seen = [0, 0];
    for k in 0..3 {
        let svg = std::fs::read_to_string(dir.join(format!("slice_z{k:03}.svg"))).unwrap();
        assert!(svg.contains("colour-bar"));
        let cells: Vec<&str> = svg.lines().filter(|l| l.contains("data-i=")).collect();
        assert_eq!(cells.len(), nx * ny);
        for line in cells {
            let attr = |name: &str| {
                let start = line.find(&format!("{name}=\"")).unwrap() + name.len() + 2;
                let len = line[start..].find('"').unwrap();
                line[start..start + len].to_owned()
            };
            let (i, j): (usize, usize) = (
                attr("data-i").parse().unwrap(),
                attr("data-j").parse().unwrap(),
            );
            let fill = attr("fill");
            let channel = |c: usize| u8::from_str_radix(&fill[1 + 2 * c..3 + 2 * c], 16).unwrap();
            let green = channel(1) > channel(0);
            let idx = i + nx * (j + ny * k);
            let want = feasible[idx];
            assert_eq!(green, want, "cell ({i}, {j}, {k}) is {fill}");
            // Red shades where static fails, the fixed "another fails" colour where only
            // interference does.
            if !want {
                assert_eq!(
                    fill == "#b07aa1",
                    first[idx],
                    "cell ({i}, {j}, {k}) is {fill}"
                );
            }
            seen[usize::from(want)] += 1;
        }
    }
    assert!(seen[0] > 0 && seen[1] > 0, "{seen:?}");
}

#[test]
fn the_orientation_map_holds_every_orientation_at_one_position() {
    let v = map(&[
        IPANEMA,
        "--map",
        "orientation",
        "--position",
        "0.2,0.1,1.0",
        "--orientations",
        "-0.4:0.4:5,-0.2:0.2:3,0:0:1",
    ]);
    let poses = v["poses"].as_array().unwrap();
    assert_eq!(poses.len(), 15);
    assert_eq!(v["map"], "orientation");
    assert!(v.get("volume_m3").is_none());
    for (k, p) in poses.iter().enumerate() {
        let p = numbers(p);
        assert_eq!(&p[..3], &[0.2, 0.1, 1.0]);
        let roll = -0.4 + 0.2 * (k % 5) as f64;
        assert!((p[3] - roll).abs() < 1e-12, "pose {k}: roll {}", p[3]);
    }
    // The same pose given to the position map at that orientation gives the same margin.
    let one = map(&[
        IPANEMA,
        "--grid",
        "1,1,1",
        "--box",
        "0.1,0,0.9,0.3,0.2,1.1",
        "--orientation",
        "0.4,0.2,0",
    ]);
    let m_orient = v["conditions"]["static"]["margin"][14].as_f64().unwrap();
    let m_pos = one["conditions"]["static"]["margin"][0].as_f64().unwrap();
    assert!((m_orient - m_pos).abs() < 1e-9, "{m_orient} vs {m_pos}");
}

/// Whether some pose of the map is feasible.
fn t_any(v: &Value) -> bool {
    bools(&v["feasible"]).contains(&true)
}

#[test]
fn the_total_orientation_map_is_inside_every_single_orientation_map() {
    let args = [IPANEMA, "--grid", "4,3,2"];
    let total = map(&[
        &args[..],
        &[
            "--map",
            "total-orientation",
            "--orientations",
            "-0.05:0.05:2,0:0:1,0:0:1",
        ],
    ]
    .concat());
    assert_eq!(total["orientations"].as_array().unwrap().len(), 2);
    assert!(t_any(&total));
    let t = bools(&total["feasible"]);
    for roll in ["-0.05", "0.05"] {
        let o = format!("{roll},0,0");
        let single = bools(&map(&[&args[..], &["--orientation", &o]].concat())["feasible"]);
        assert!(t.iter().zip(&single).all(|(t, s)| !*t || *s), "roll {roll}");
    }
}

#[test]
fn the_scene_section_sets_the_defaults_and_flags_override_it() {
    let scene = with_section(
        SCENE,
        "section.json",
        json!({"grid": [2, 2, 1], "conditions": ["static", "wrench-closure"], "tolerance": 1e-4}),
    );
    let v = map(&[&scene]);
    assert_eq!(v["poses"].as_array().unwrap().len(), 4);
    assert_eq!(v["conditions"].as_object().unwrap().len(), 2);
    let v = map(&[&scene, "--grid", "3,1,1", "--condition", "static"]);
    assert_eq!(v["poses"].as_array().unwrap().len(), 3);
    assert_eq!(v["conditions"].as_object().unwrap().len(), 1);
}

#[test]
fn a_grid_too_big_for_the_time_limit_stops_with_exit_1() {
    let out = cdpr(&[
        "workspace",
        IPANEMA,
        "--grid",
        "100,100,100",
        "--time-limit",
        "0.05",
        "--json",
    ]);
    assert_eq!(
        out.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["status"], "time_limit");
    assert!(String::from_utf8_lossy(&out.stderr).contains("time limit of 0.05 s"));
}

/// An empty wrench vertex list would make every pose "wrench-feasible" with margin 0 (the
/// least margin over no vertex): it is refused, naming the field.
#[test]
fn an_empty_wrench_vertex_list_exits_2_naming_the_field() {
    let scene = with_section(
        SCENE,
        "no_vertices.json",
        json!({"conditions": ["wrench-feasible"], "wrench_set": {"vertices": []}, "grid": [2, 2, 2]}),
    );
    let out = cdpr(&["workspace", &scene, "--json"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("workspace_analysis.wrench_set.vertices") && err.contains("vertex"),
        "{err}"
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["status"], "bad_input");
}

/// A planar scene's workspace box is flat in z (as `cdpr import caspr` writes it): the map
/// is one layer of poses at that z whatever `--grid` asks along z, its volume is 0, and each
/// pose's verdict is the one `cdpr tension` gives at that pose.
#[test]
fn a_flat_workspace_box_maps_one_layer_whose_verdicts_match_cdpr_tension() {
    let planar = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../fixtures/caspr/kntu_planar.json"
    );
    let mut scene: Value = serde_json::from_str(&std::fs::read_to_string(planar).unwrap()).unwrap();
    let ws = &scene["workspace"];
    assert_eq!(ws["min"][2], ws["max"][2], "the imported box is flat in z");
    // The scene's own box, untouched: the command succeeds with one layer.
    let own = map(&[planar, "--grid", "3,3,4"]);
    assert_eq!(own["poses"].as_array().unwrap().len(), 9);
    // Wider in x than the anchors (x = ±1.12), so some poses are beyond them.
    scene["workspace"] = json!({"min": [-1.3, -0.2, 0.0], "max": [1.3, 0.2, 0.0]});
    let path = scratch("flat_planar.json");
    std::fs::write(&path, scene.to_string()).unwrap();
    let path = path.to_str().unwrap();
    let v = map(&[path, "--grid", "6,2,4"]);
    let poses = v["poses"].as_array().unwrap();
    assert_eq!(poses.len(), 12, "6 × 2 cells × one layer");
    assert_eq!(v["volume_m3"].as_f64(), Some(0.0));
    let feasible = bools(&v["feasible"]);
    for (k, (p, f)) in poses.iter().zip(&feasible).enumerate() {
        let p = numbers(p);
        // Cell centres: x from -1.3 in steps of 2.6 / 6, y at ±0.1, z on the plane.
        let x = -1.3 + (k % 6) as f64 * 2.6 / 6.0 + 1.3 / 6.0;
        let y = if k < 6 { -0.1 } else { 0.1 };
        assert!(
            (p[0] - x).abs() < 1e-12 && (p[1] - y).abs() < 1e-12,
            "{p:?}"
        );
        assert_eq!(p[2], 0.0);
        let pose = p.iter().map(f64::to_string).collect::<Vec<_>>().join(",");
        let t = cdpr(&["tension", path, "--pose", &pose, "--json"]);
        let t: Value = serde_json::from_slice(&t.stdout).unwrap();
        assert_eq!(t["feasible"].as_bool(), Some(*f), "pose {pose}: {t}");
    }
    assert!(feasible.contains(&true) && feasible.contains(&false));
    // Human mode says why the volume is 0.
    let out = cdpr(&["workspace", path, "--grid", "6,2,4"]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("6×2×1 grid") && text.contains("flat box"),
        "{text}"
    );
}

/// The flags are held to their scene fields' ranges (`--box` as `workspace`, angles within
/// ten turns, coordinates within ±10 km), naming the flag, before anything is written.
#[test]
fn out_of_range_box_orientation_and_position_flags_exit_2_naming_the_flag() {
    let csv = scratch("out_of_range.csv");
    let csv = csv.to_str().unwrap();
    let huge = "-1e308,-1e308,-1e308,1e308,1e308,1e308";
    for (args, field) in [
        (
            vec!["--box", huge],
            "--box.min[0]: must be in [-10000, 10000] m",
        ),
        (vec!["--box", "0,0,0,1,1,20000"], "--box.max[2]"),
        (
            vec!["--box", "0,0,1,1,1,0.5"],
            "--box: min[2] = 1 exceeds max[2] = 0.5",
        ),
        (
            vec!["--orientation", "0,1e300,0"],
            "--orientation[1]: must be in",
        ),
        (
            vec![
                "--map",
                "orientation",
                "--orientations",
                "0:0:1,0:0:1,0:0:1",
                "--position",
                "0,1e6,0",
            ],
            "--position[1]: must be in [-10000, 10000] m",
        ),
        (
            vec![
                "--map",
                "orientation",
                "--orientations",
                "0:0:1,0:0:1,-100:0:2",
            ],
            "--orientations[0][2]: must be in",
        ),
    ] {
        std::fs::remove_file(csv).ok();
        let mut all = vec!["workspace", SCENE, "--grid", "2,2,2", "--csv", csv];
        all.extend(&args);
        let out = cdpr(&all);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(field), "{field}: {err}");
        assert!(
            !std::path::Path::new(csv).exists(),
            "{args:?} wrote the CSV"
        );
    }
    // The largest box the scene format allows still maps.
    let v = map(&[
        SCENE,
        "--grid",
        "1,1,1",
        "--box",
        "-1e4,-1e4,-1e4,1e4,1e4,1e4",
    ]);
    assert!(v["volume_m3"].as_f64().unwrap().is_finite());
}
