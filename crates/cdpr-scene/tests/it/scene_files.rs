//! Scene files as whole documents: every fixture round-trips through [`SceneFile`], the
//! settings sections are read into their layers' types with JSON paths, a field nobody
//! owns is rejected by name, and the whole is validated model first.

use cdpr_model::scene::parse_section;
use cdpr_model::{ModelError, Scene, SceneError};
use cdpr_plan::{PlannerAlgorithm, PlannerSettings, ShortcutMethod};
use cdpr_reconfig::ReconfigSettings;
use cdpr_scene::SceneFile;
use cdpr_tension::Policy;
use serde_json::{Value, json};
use std::path::PathBuf;

fn fixtures_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures")
}

fn fixture_names() -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(fixtures_dir())
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".json"))
        .collect();
    names.sort();
    assert!(names.len() >= 6, "{names:?}");
    names
}

fn fixture_text(name: &str) -> String {
    std::fs::read_to_string(fixtures_dir().join(name)).unwrap()
}

fn fixture(name: &str) -> SceneFile {
    SceneFile::from_file(&fixtures_dir().join(name)).unwrap()
}

/// Applies `edit` to the S1 fixture and parses the result, expecting an error.
fn parse_edited(edit: impl FnOnce(&mut Value)) -> SceneError {
    let mut v: Value = serde_json::from_str(&fixture_text("s1_paper.json")).unwrap();
    edit(&mut v);
    match SceneFile::from_json_str(&v.to_string()) {
        Ok(_) => panic!("the edited scene should be rejected"),
        Err(e) => e,
    }
}

#[test]
fn every_fixture_round_trips_through_serde() {
    // Both writers: the whole document, and the model's part (`Scene::to_json_string`).
    for name in fixture_names() {
        let file = fixture(&name);
        assert!(
            !file.scene.notes.is_empty(),
            "{name}: fixtures cite their source"
        );
        let text = file.to_json_string();
        let back = SceneFile::from_json_str(&text).unwrap();
        assert_eq!(back, file, "{name}");
        // Serialising again gives the same text: nothing is lost or invented.
        assert_eq!(back.to_json_string(), text, "{name}");
        let part = file.scene.to_json_string();
        let scene = Scene::from_json_str(&part).unwrap();
        assert_eq!(
            (&scene, scene.to_json_string()),
            (&file.scene, part),
            "{name}"
        );
    }
}

#[test]
fn the_document_reads_as_each_layer_reads_its_own_part() {
    // Two readers of the same text, cross-checked: the one-pass document and the model's
    // part plus each section on its own.
    for name in fixture_names() {
        let text = fixture_text(&name);
        let file = fixture(&name);
        assert_eq!(file.scene, Scene::from_json_str(&text).unwrap(), "{name}");
        let planner: Option<PlannerSettings> = parse_section(&text, "planner").unwrap();
        let reconfig: Option<ReconfigSettings> = parse_section(&text, "reconfig").unwrap();
        assert_eq!(file.planner, planner, "{name}");
        assert_eq!(file.reconfig, reconfig, "{name}");
    }
}

#[test]
fn fixtures_hold_their_settings() {
    let s1 = fixture("s1_paper.json");
    let planner = s1.planner_settings();
    assert_eq!(planner.band, [0.01, 0.02]);
    assert_eq!(planner.algorithm, PlannerAlgorithm::RrtStarApf);
    assert_eq!(s1.reconfig_settings().tension_policy, Policy::MinNorm);
    let s3 = fixture("s3_blocked.json");
    assert_eq!(s3.planner_settings().shortcut, ShortcutMethod::Taut);
    assert_eq!(s3.planner_settings().uniform_share, Some(0.1));
    let story = fixture("s1_story.json").reconfig_settings();
    assert!(story.cable_aware_planning);
    assert_eq!(story.cable_slack, 0.015);
    // S2 has no settings sections: the defaults.
    let s2 = fixture("s2_ipanema1.json");
    assert!(s2.planner.is_none() && s2.reconfig.is_none());
    assert_eq!(s2.planner_settings(), PlannerSettings::default());
    assert_eq!(s2.reconfig_settings(), ReconfigSettings::default());
}

#[test]
fn the_clearances_come_from_their_one_home_each() {
    let c = fixture("s1_paper.json").clearances();
    assert_eq!((c.platform, c.cable, c.cable_pair), (0.01, 0.02, 0.02));
    let mut v: Value = serde_json::from_str(&fixture_text("s1_paper.json")).unwrap();
    v["planner"]["band"] = json!([0.005, 0.03]);
    v["reconfig"]["d_min"] = json!(0.04);
    let c = SceneFile::from_json_str(&v.to_string())
        .unwrap()
        .clearances();
    // Without its own value the cable–cable distance follows D_min.
    assert_eq!((c.platform, c.cable, c.cable_pair), (0.005, 0.04, 0.04));
    v["reconfig"]["cable_clearance"] = json!(0.01);
    let c = SceneFile::from_json_str(&v.to_string())
        .unwrap()
        .clearances();
    assert_eq!(c.cable_pair, 0.01);
    // No sections: the layers' defaults.
    let s2 = fixture("s2_ipanema1.json");
    let d = (PlannerSettings::default(), ReconfigSettings::default());
    let c = s2.clearances();
    assert_eq!(
        (c.platform, c.cable, c.cable_pair),
        (d.0.band[0], d.1.d_min, d.1.d_min)
    );
}

#[test]
fn unknown_fields_are_named_with_their_path() {
    let e = parse_edited(|v| v["plannr"] = json!({}));
    assert_eq!(e.path().as_deref(), Some("plannr"), "{e}");
    assert!(
        e.to_string()
            .contains("expected one of `$schema`, `version`, `notes`, `robot`"),
        "{e}"
    );
    let e = parse_edited(|v| v["planner"]["stepp"] = json!(0.1));
    assert_eq!(e.path().as_deref(), Some("planner.stepp"), "{e}");
    let e = parse_edited(|v| v["reconfig"]["dmin"] = json!(0.1));
    assert_eq!(e.path().as_deref(), Some("reconfig.dmin"), "{e}");
    let e = parse_edited(|v| v["robot"]["cables"][1]["anchr"] = json!([0, 0, 0]));
    assert_eq!(e.path().as_deref(), Some("robot.cables[1].anchr"), "{e}");
}

#[test]
fn wrong_values_in_the_settings_are_named_with_their_path() {
    let e = parse_edited(|v| v["planner"]["band"] = json!([0.02, 0.01]));
    assert_eq!(e.path().as_deref(), Some("planner.band"), "{e}");
    let e = parse_edited(|v| v["planner"]["algorithm"] = json!("prm"));
    assert_eq!(e.path().as_deref(), Some("planner.algorithm"), "{e}");
    let e = parse_edited(|v| v["reconfig"]["d_min"] = json!(-0.01));
    assert!(
        matches!(&e, SceneError::Invalid(ModelError::OutOfRange { path, .. }) if path == "reconfig.d_min"),
        "{e}"
    );
    let e = parse_edited(|v| v["reconfig"]["tension_policy"] = json!("min-norm"));
    assert_eq!(e.path().as_deref(), Some("reconfig.tension_policy"), "{e}");
    // A wrong type after the end of the document, too.
    let text = fixture_text("s1_paper.json") + "{}";
    let e = SceneFile::from_json_str(&text).unwrap_err();
    assert!(e.to_string().contains("trailing characters"), "{e}");
}

#[test]
fn the_rewire_factor_is_read_from_the_planner_section() {
    assert_eq!(
        fixture("s1_paper.json").planner_settings().rewire_factor,
        1.1
    );
    let mut v: Value = serde_json::from_str(&fixture_text("s1_paper.json")).unwrap();
    v["planner"]["rewire_factor"] = json!(1.5);
    let file = SceneFile::from_json_str(&v.to_string()).unwrap();
    assert_eq!(file.planner_settings().rewire_factor, 1.5);
    v["planner"]["rewire_factor"] = json!(0.0);
    let e = SceneFile::from_json_str(&v.to_string()).unwrap_err();
    assert_eq!(e.path().as_deref(), Some("planner.rewire_factor"), "{e}");
}

#[test]
fn every_tension_policy_is_read_by_its_scene_name() {
    for (name, policy) in [
        ("centroid", Policy::Centroid),
        ("min_norm", Policy::MinNorm),
        ("min_sum", Policy::MinSum),
        ("interval_midpoint", Policy::IntervalMidpoint),
        ("nearest_mid", Policy::NearestMid),
    ] {
        let mut v: Value = serde_json::from_str(&fixture_text("s1_paper.json")).unwrap();
        v["reconfig"]["tension_policy"] = json!(name);
        let file = SceneFile::from_json_str(&v.to_string()).unwrap();
        assert_eq!(file.reconfig_settings().tension_policy, policy, "{name}");
        let written: Value = serde_json::from_str(&file.to_json_string()).unwrap();
        assert_eq!(written["reconfig"]["tension_policy"], json!(name));
    }
}

#[test]
fn the_model_is_validated_before_the_settings() {
    // Both the robot and the planner are wrong: the first in the document is reported.
    let e = parse_edited(|v| {
        v["robot"]["platform"]["mass"] = json!(-1.0);
        v["planner"]["step"] = json!(-1.0);
    });
    assert_eq!(e.path().as_deref(), Some("robot.platform.mass"), "{e}");
    let e = parse_edited(|v| {
        v["planner"]["step"] = json!(-1.0);
        v["reconfig"]["particles"] = json!(0);
    });
    assert_eq!(e.path().as_deref(), Some("planner.step"), "{e}");
}

#[test]
fn the_workspace_analysis_section_round_trips_and_names_its_paths() {
    let mut v: Value = serde_json::from_str(&fixture_text("s1_paper.json")).unwrap();
    v["workspace_analysis"] = json!({
        "map": "total-orientation",
        "grid": [4, 3, 2],
        "conditions": ["static", "wrench-feasible", "interference"],
        "orientations": {"grid": {"min": [0, 0, -0.1], "max": [0, 0, 0.1], "counts": [1, 1, 3]}},
        "wrench_set": {"box": {"min": [-1, -1, -1], "max": [1, 1, 1]}},
        "stiffness_threshold": 25.0,
        "tolerance": 1e-5,
        "time_limit": 3.0
    });
    let file = SceneFile::from_json_str(&v.to_string()).unwrap();
    let ws = file.workspace_settings();
    assert_eq!(
        (ws.grid, ws.stiffness_threshold, ws.time_limit),
        ([4, 3, 2], 25.0, 3.0)
    );
    let back = SceneFile::from_json_str(&file.to_json_string()).unwrap();
    assert_eq!(back, file);
    // Without the section, the layer's defaults.
    assert_eq!(
        fixture("s1_paper.json").workspace_settings(),
        cdpr_workspace::WorkspaceSettings::default()
    );
    let e = parse_edited(|v| v["workspace_analysis"] = json!({"gird": [1, 1, 1]}));
    assert_eq!(e.path().as_deref(), Some("workspace_analysis.gird"), "{e}");
    let e = parse_edited(|v| v["workspace_analysis"] = json!({"conditions": ["statik"]}));
    assert_eq!(
        e.path().as_deref(),
        Some("workspace_analysis.conditions[0]"),
        "{e}"
    );
    // The wrench vectors have the robot's 3 rows.
    let e = parse_edited(|v| {
        v["workspace_analysis"] = json!({"wrench_set": {"vertices": [[0, 0, 0, 0, 0, 0]]}})
    });
    assert!(
        e.to_string()
            .contains("workspace_analysis.wrench_set.vertices[0]"),
        "{e}"
    );
    let e = parse_edited(|v| v["workspace_analysis"] = json!({"tolerance": 0}));
    assert!(
        e.to_string().contains("workspace_analysis.tolerance"),
        "{e}"
    );
}
