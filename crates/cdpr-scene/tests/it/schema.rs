//! The committed JSON Schema `docs/scene.schema.json` against what `SceneFile` reads:
//! every fixture satisfies it, and documents that `SceneFile` refuses for their form (a
//! misspelt section or field, a wrong type, a number out of its documented range) are
//! refused by the schema too. (That the committed file is what the types generate is
//! `cargo xtask tidy`'s check.)

use cdpr_scene::SceneFile;
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn validator() -> jsonschema::Validator {
    let text = std::fs::read_to_string(repo().join("docs/scene.schema.json")).unwrap();
    let schema: Value = serde_json::from_str(&text).unwrap();
    jsonschema::meta::validate(&schema).expect("the schema is a valid 2020-12 schema");
    jsonschema::validator_for(&schema).unwrap()
}

/// Every `.json` scene under `dir` and its subfolders.
fn scenes(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap().filter_map(|e| e.ok()) {
        let path = entry.path();
        if path.is_dir() {
            scenes(&path, out);
        } else if path.extension().is_some_and(|e| e == "json") {
            out.push(path);
        }
    }
}

#[test]
fn every_fixture_satisfies_the_schema() {
    let validator = validator();
    let mut files = Vec::new();
    scenes(&repo().join("fixtures"), &mut files);
    assert!(files.len() >= 10, "{files:?}");
    for file in files {
        let text = std::fs::read_to_string(&file).unwrap();
        SceneFile::from_json_str(&text).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        let value: Value = serde_json::from_str(&text).unwrap();
        let errors: Vec<String> = validator
            .iter_errors(&value)
            .map(|e| format!("{}: {e}", e.instance_path()))
            .collect();
        assert!(errors.is_empty(), "{}: {errors:?}", file.display());
    }
}

/// A small valid scene, to break one way at a time.
fn scene() -> Value {
    let cable = |x: f64, y: f64| json!({"anchor": [x, y, 2], "attachment": [0, 0, 0], "t_min": 1, "t_max": 100});
    json!({
        "version": 1,
        "robot": {"name": "three cables", "motion": "translational3",
            "platform": {"mass": 1, "box": [0.1, 0.1, 0.1]},
            "cables": [cable(0.0, 0.0), cable(1.0, 0.0), cable(0.0, 1.0)]},
        "obstacles": [{"sphere": {"center": [0.5, 0.5, 0.5], "radius": 0.1}}],
        "workspace": {"min": [0, 0, 0], "max": [1, 1, 1]},
        "planner": {"band": [0.01, 0.03]},
        "reconfig": {"d_min": 0.025, "particles": 10}
    })
}

fn accepted_by_both(validator: &jsonschema::Validator, doc: &Value) {
    assert!(validator.is_valid(doc), "the schema refuses {doc}");
    SceneFile::from_json_str(&doc.to_string()).unwrap();
}

#[test]
fn the_base_scene_a_schema_key_and_a_box_center_are_accepted() {
    let validator = validator();
    let mut doc = scene();
    accepted_by_both(&validator, &doc);
    doc["$schema"] = json!("../docs/scene.schema.json");
    accepted_by_both(&validator, &doc);
    doc["robot"]["platform"]["box_center"] = json!([0, 0, 0.1]);
    accepted_by_both(&validator, &doc);
}

/// One way to break a scene.
type Edit = fn(&mut Value);

/// Each edit breaks the scene's form; both the schema and `SceneFile` refuse the result,
/// `SceneFile` naming the field.
#[test]
fn broken_scenes_are_refused_by_the_schema_and_by_scene_file() {
    let validator = validator();
    let cases: Vec<(&str, Edit)> = vec![
        ("plannr", |d| d["plannr"] = json!({})),
        ("robot.platform.mas", |d| {
            d["robot"]["platform"]["mas"] = json!(1)
        }),
        ("obstacles[0].cone", |d| {
            d["obstacles"][0] = json!({"cone": {"radius": 1}})
        }),
        ("robot.platform.mass", |d| {
            d["robot"]["platform"]["mass"] = json!("heavy")
        }),
        ("robot.cables[1].anchor", |d| {
            d["robot"]["cables"][1]["anchor"] = json!([1, 2])
        }),
        ("robot.motion", |d| d["robot"]["motion"] = json!("spatial7")),
        ("reconfig.particles", |d| {
            d["reconfig"]["particles"] = json!(-3)
        }),
        ("robot.platform.mass", |d| {
            d["robot"]["platform"]["mass"] = json!(1e9)
        }),
        ("robot.cables[2].t_max", |d| {
            d["robot"]["cables"][2]["t_max"] = json!(1e12)
        }),
        ("robot.cables[0].anchor[2]", |d| {
            d["robot"]["cables"][0]["anchor"][2] = json!(2e4)
        }),
        ("planner.band[1]", |d| {
            d["planner"]["band"] = json!([0.01, 1e5])
        }),
        ("planner.goal_bias", |d| {
            d["planner"]["goal_bias"] = json!(1.5)
        }),
        ("reconfig.particles", |d| {
            d["reconfig"]["particles"] = json!(20_000)
        }),
        ("obstacles[0].sphere.radius", |d| {
            d["obstacles"][0]["sphere"]["radius"] = json!(0)
        }),
        ("version", |d| d["version"] = json!(2)),
    ];
    for (field, edit) in cases {
        let mut doc = scene();
        edit(&mut doc);
        let schema_says: Vec<String> = validator
            .iter_errors(&doc)
            .map(|e| e.instance_path().to_string())
            .collect();
        assert!(
            !schema_says.is_empty(),
            "the schema accepts a bad {field}: {doc}"
        );
        let e = SceneFile::from_json_str(&doc.to_string()).unwrap_err();
        let path = e.path().unwrap_or_default();
        assert!(
            !path.is_empty() && (field.starts_with(&path) || path.starts_with(field)),
            "{field}: SceneFile names {path:?}: {e}"
        );
    }
}
