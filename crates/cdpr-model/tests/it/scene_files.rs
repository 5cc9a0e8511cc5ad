//! The model's part of the scene files: the other layers' sections are left to them, what
//! it writes reads back, and every class of bad input is reported with its typed error
//! and the JSON path of the field at fault. Every fixture's round trip, for the model's
//! part and the whole document, is in `crates/cdpr-scene/tests/scene_files.rs`.

use cdpr_model::{ModelError, Scene, SceneError};
use serde_json::{Value, json};
use std::path::PathBuf;

fn fixture_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures")
        .join(name)
}

fn fixture_value(name: &str) -> Value {
    let text = std::fs::read_to_string(fixture_path(name)).unwrap();
    serde_json::from_str(&text).unwrap()
}

/// Applies `edit` to the S1 fixture and parses the result, expecting an error.
fn parse_edited(edit: impl FnOnce(&mut Value)) -> SceneError {
    let mut v = fixture_value("s1_paper.json");
    edit(&mut v);
    match Scene::from_json_str(&v.to_string()) {
        Ok(_) => panic!("the edited scene should be rejected"),
        Err(e) => e,
    }
}

#[test]
fn fixtures_hold_the_papers_numbers() {
    let s1 = Scene::from_file(&fixture_path("s1_paper.json")).unwrap();
    let task = s1.task.as_ref().unwrap();
    assert_eq!(task.start.as_slice(), &[1.4, 0.75, 1.32]);
    assert_eq!(task.goal.as_slice(), &[1.4, 1.115, 1.0]);
    assert_eq!(s1.robot.cables[2].anchor.as_slice(), &[2.0, 1.5, 0.0]);
    let moved = Scene::from_file(&fixture_path("s1_reconfigurable.json")).unwrap();
    assert_eq!(moved.task.unwrap().goal.as_slice(), &[1.4, 1.2, 0.4]);
    let mut same_robot = s1.robot.clone();
    same_robot.name = moved.robot.name.clone();
    assert_eq!(moved.robot, same_robot, "only the goal moves");
    let s2 = Scene::from_file(&fixture_path("s2_ipanema1.json")).unwrap();
    assert_eq!(s2.robot.redundancy(), 2);
    assert_eq!(s2.load.force.as_slice(), &[300.0, 300.0, 300.0]);
    let pose = s2.default_pose().unwrap();
    assert!((pose.euler.x - 5f64.to_radians()).abs() < 1e-15);
}

#[test]
fn unknown_fields_are_named_with_their_path() {
    let e = parse_edited(|v| v["robot"]["cables"][1]["anchr"] = json!([0, 0, 0]));
    assert_eq!(e.path().as_deref(), Some("robot.cables[1].anchr"), "{e}");
    assert!(e.to_string().contains("unknown field `anchr`"), "{e}");
}

#[test]
fn the_other_layers_sections_are_left_to_them() {
    // The model reads its own part of a full scene file, whatever the settings sections
    // hold (cdpr-scene checks those), and writes only its own part.
    let mut v = fixture_value("s1_paper.json");
    v["planner"]["stepp"] = json!(0.1);
    v["reconfig"] = json!("not even an object");
    let scene = Scene::from_json_str(&v.to_string()).unwrap();
    assert_eq!(
        scene,
        Scene::from_file(&fixture_path("s1_paper.json")).unwrap()
    );
    let text = scene.to_json_string();
    let written: Value = serde_json::from_str(&text).unwrap();
    let keys: Vec<&str> = written
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    assert_eq!(
        keys,
        ["load", "notes", "obstacles", "robot", "task", "workspace"]
    );
    // And what it writes reads back as it was (every fixture: cdpr-scene's tests).
    assert_eq!(Scene::from_json_str(&text).unwrap(), scene);
}

#[test]
fn missing_fields_are_named_with_their_path() {
    let e = parse_edited(|v| {
        v["robot"]["cables"][3]
            .as_object_mut()
            .unwrap()
            .remove("anchor");
    });
    assert!(matches!(e, SceneError::Parse { .. }));
    assert_eq!(e.path().as_deref(), Some("robot.cables[3].anchor"), "{e}");
    assert!(
        e.to_string()
            .starts_with("robot.cables[3].anchor: missing field `anchor`"),
        "{e}"
    );

    let e = parse_edited(|v| {
        v.as_object_mut().unwrap().remove("robot");
    });
    assert_eq!(e.path().as_deref(), Some("robot"), "{e}");
}

#[test]
fn wrong_types_are_named_with_their_path() {
    let e = parse_edited(|v| v["robot"]["cables"][0]["t_max"] = json!("lots"));
    assert_eq!(e.path().as_deref(), Some("robot.cables[0].t_max"), "{e}");
    let e = parse_edited(|v| v["robot"]["motion"] = json!("spatial7"));
    assert_eq!(e.path().as_deref(), Some("robot.motion"), "{e}");
    let e = parse_edited(|v| v["obstacles"][0] = json!({"cone": {"radius": 1.0}}));
    assert_eq!(e.path().as_deref(), Some("obstacles[0]"), "{e}");
    // A number too large for f64 is not silently made infinite.
    let mut v = fixture_value("s1_paper.json");
    v["robot"]["platform"]["mass"] = json!(0);
    let text = v.to_string().replace("\"mass\":0", "\"mass\":1e999");
    let e = Scene::from_json_str(&text).unwrap_err();
    assert_eq!(e.path().as_deref(), Some("robot.platform.mass"), "{e}");
}

#[test]
fn fewer_cables_than_dof() {
    let e = parse_edited(|v| {
        v["robot"]["cables"].as_array_mut().unwrap().truncate(2);
        v["robot"].as_object_mut().unwrap().remove("reach");
    });
    assert!(
        matches!(
            e,
            SceneError::Invalid(ModelError::TooFewCables { cables: 2, dof: 3 })
        ),
        "{e}"
    );
    assert_eq!(e.path().as_deref(), Some("robot.cables"));
}

#[test]
fn t_min_not_below_t_max() {
    let e = parse_edited(|v| v["robot"]["cables"][2]["t_min"] = json!(300.0));
    assert!(
        matches!(&e, SceneError::Invalid(ModelError::TensionBounds { path, t_min, t_max })
            if path == "robot.cables[2]" && *t_min == 300.0 && *t_max == 300.0),
        "{e}"
    );
}

#[test]
fn negative_t_min() {
    let e = parse_edited(|v| v["robot"]["cables"][0]["t_min"] = json!(-1.0));
    assert!(
        matches!(&e, SceneError::Invalid(ModelError::NegativeMinTension { path, .. }) if path == "robot.cables[0].t_min"),
        "{e}"
    );
}

#[test]
fn non_positive_ea_and_mass() {
    let e = parse_edited(|v| v["robot"]["cables"][3]["ea"] = json!(0.0));
    assert!(
        matches!(&e, SceneError::Invalid(ModelError::OutOfRange { path, .. }) if path == "robot.cables[3].ea"),
        "{e}"
    );
    let e = parse_edited(|v| v["robot"]["platform"]["mass"] = json!(-1.0));
    assert!(
        matches!(&e, SceneError::Invalid(ModelError::OutOfRange { path, .. }) if path == "robot.platform.mass"),
        "{e}"
    );
    let e = parse_edited(|v| v["obstacles"][0]["cylinder"]["radius"] = json!(0.0));
    assert_eq!(
        e.path().as_deref(),
        Some("obstacles[0].cylinder.radius"),
        "{e}"
    );
}

#[test]
fn non_finite_numbers() {
    // JSON has no NaN, so build the robot in code as a library user would.
    let mut scene = Scene::from_file(&fixture_path("s1_paper.json")).unwrap();
    scene.robot.cables[1].anchor.y = f64::NAN;
    let e = scene.validate().unwrap_err();
    assert!(
        matches!(&e, ModelError::NonFinite { path, .. } if path == "robot.cables[1].anchor[1]"),
        "{e}"
    );
    let mut scene = Scene::from_file(&fixture_path("s1_paper.json")).unwrap();
    scene.robot.cables[0].t_max = f64::INFINITY;
    let e = scene.validate().unwrap_err();
    assert!(
        matches!(&e, ModelError::NonFinite { path, .. } if path == "robot.cables[0].t_max"),
        "{e}"
    );
}

#[test]
fn zero_length_cable_at_the_task_start() {
    // Put the start where cable 2's attachment meets its anchor (2, 0, 0).
    let e = parse_edited(|v| v["task"]["start"] = json!([1.9, 0.1, 0.05]));
    match &e {
        SceneError::Invalid(ModelError::ZeroLengthCable { cable, pose }) => {
            assert_eq!(*cable, 1);
            assert_eq!(pose.position.as_slice(), &[1.9, 0.1, 0.05]);
        }
        other => panic!("expected a zero-length cable, got {other}"),
    }
    assert!(e.to_string().contains("cable 2"), "{e}");
    assert!(e.to_string().contains("(1.9, 0.1, 0.05 m"), "{e}");
}

#[test]
fn reach_boxes_must_match_the_cables() {
    let e = parse_edited(|v| {
        v["robot"]["reach"].as_array_mut().unwrap().pop();
    });
    assert_eq!(e.path().as_deref(), Some("robot.reach"), "{e}");
    let e = parse_edited(|v| v["robot"]["reach"][1]["min"] = json!([2.5, 0, 0]));
    assert!(
        matches!(&e, SceneError::Invalid(ModelError::EmptyBox { path, axis: 0, .. }) if path == "robot.reach[1]"),
        "{e}"
    );
}
