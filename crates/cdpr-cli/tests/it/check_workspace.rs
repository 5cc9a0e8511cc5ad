//! `cdpr check`'s `workspace` entry against `cdpr workspace` itself: on a scene lacking
//! each thing the map needs, check names it and the map refuses the scene (exit 2) naming
//! the same thing; given what was lacking (the flag), the map runs; on the scene as it is,
//! both say ok.

use crate::common::*;
use serde_json::{Value, json};
use std::path::PathBuf;

/// `s1_story` edited by `edit`, written to a scratch file named `name`.
fn edited(name: &str, edit: impl FnOnce(&mut Value)) -> PathBuf {
    let text = std::fs::read_to_string(fixture("s1_story.json")).unwrap();
    let mut v: Value = serde_json::from_str(&text).unwrap();
    edit(&mut v);
    let dir = std::env::temp_dir().join(format!("cdpr-check-ws-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join(name);
    std::fs::write(&file, v.to_string()).unwrap();
    file
}

/// One scene: what it lacks (a word of both messages) and the flags that supply it.
struct Case {
    name: &'static str,
    edit: fn(&mut Value),
    /// `None`: the scene lacks nothing.
    lacks: Option<&'static str>,
    supply: &'static [&'static str],
}

#[test]
fn check_s_workspace_verdict_is_what_cdpr_workspace_does() {
    let cases = [
        Case {
            name: "as-is.json",
            edit: |_| {},
            lacks: None,
            supply: &[],
        },
        Case {
            name: "no-box.json",
            edit: |v| drop(v.as_object_mut().unwrap().remove("workspace")),
            lacks: Some("`workspace` box"),
            supply: &["--box", "0.2,0.2,0.3,1.0,0.9,1.2"],
        },
        Case {
            name: "no-wrench-set.json",
            edit: |v| v["workspace_analysis"] = json!({ "conditions": ["wrench-feasible"] }),
            lacks: Some("--wrench-box"),
            supply: &["--wrench-box", "-1,-1,-1,1,1,1"],
        },
        Case {
            name: "no-ea.json",
            edit: |v| {
                v["workspace_analysis"] = json!({ "conditions": ["static", "stiffness"] });
                v["robot"]["cables"][1]
                    .as_object_mut()
                    .unwrap()
                    .remove("ea");
            },
            lacks: Some("robot.cables[1].ea"),
            supply: &["--condition", "static"],
        },
        Case {
            name: "no-orientations.json",
            edit: |v| v["workspace_analysis"] = json!({ "map": "orientation" }),
            lacks: Some("--orientations"),
            supply: &["--orientations", "0:0:1,0:0:1,-0.1:0.1:3"],
        },
    ];
    for case in &cases {
        let file = edited(case.name, case.edit);
        let file = file.to_str().unwrap();
        let v = json_of(&cdpr(&["check", file, "--json"]));
        let verdict = v["subcommands"]["workspace"].as_str().unwrap();
        let small = ["workspace", file, "--grid", "2,2,2", "--json"];
        let out = cdpr(&small);
        let err = String::from_utf8_lossy(&out.stderr);
        match case.lacks {
            None => {
                assert_eq!(verdict, "ok", "{}: {v}", case.name);
                assert!(out.status.success(), "{}: {err}", case.name);
            }
            Some(word) => {
                assert!(
                    verdict.contains(word),
                    "{}: check says {verdict}",
                    case.name
                );
                assert_eq!(out.status.code(), Some(2), "{}: {err}", case.name);
                assert!(err.contains(word), "{}: workspace says {err}", case.name);
                // What check asked for is all the map lacked.
                let out = cdpr(&[&small[..], case.supply].concat());
                let err = String::from_utf8_lossy(&out.stderr);
                assert!(
                    out.status.success(),
                    "{} with {:?}: {err}",
                    case.name,
                    case.supply
                );
            }
        }
    }
}
