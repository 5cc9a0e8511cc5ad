//! `cdpr workspace`'s rows: the `--json` object's per-pose part and the `--csv` file.
//!
//! JSON: `poses` (N × 6: x, y, z, roll, pitch, yaw; m and rad), `conditions` (condition
//! name → `{"feasible": [N bools], "margin": [N numbers]}`, margins in the condition's
//! unit: N for static, wrench-feasible and wrench-closure, m for interference, N/m for
//! stiffness), `feasible` (N bools, the conjunction), `feasible_fraction`, and
//! `volume_m3` for the position and total-orientation maps (`workspace.rs` adds `map`,
//! `orientations`, `scene_fingerprint`, `elapsed_ms`, `poses_per_second`). In a
//! total-orientation map the poses' angles are the grid's orientation, unused: every
//! orientation of the set is evaluated at each position. CSV: a header
//! `x,y,z,roll,pitch,yaw,<name>_feasible,<name>_margin,…,feasible`, then one row per pose.

use anyhow::Context;
use cdpr_workspace::{Condition, ConditionMap};
use serde_json::{Map, Value, json};
use std::fmt::Write as _;
use std::path::Path;

/// The per-pose part of the JSON object (the caller adds timing and the map's kind).
pub fn json(conditions: &[&dyn Condition], map: &ConditionMap) -> Map<String, Value> {
    let poses: Vec<[f64; 6]> = map.poses.iter().map(|p| p.to_array()).collect();
    let mut per = Map::new();
    for (c, verdicts) in conditions.iter().zip(&map.verdicts) {
        per.insert(
            c.name().into(),
            json!({
                "feasible": verdicts.iter().map(|v| v.feasible).collect::<Vec<_>>(),
                "margin": verdicts.iter().map(|v| v.margin).collect::<Vec<_>>(),
            }),
        );
    }
    let mut o = Map::new();
    o.insert("status".into(), json!("ok"));
    o.insert("poses".into(), json!(poses));
    o.insert("conditions".into(), Value::Object(per));
    o.insert(
        "feasible".into(),
        json!(map.all.iter().map(|v| v.feasible).collect::<Vec<_>>()),
    );
    o.insert("feasible_fraction".into(), json!(map.feasible_fraction));
    if let Some(v) = map.volume_m3 {
        o.insert("volume_m3".into(), json!(v));
    }
    o
}

/// Writes the CSV rows to `path` when given.
///
/// # Errors
/// When the file cannot be written (the message names `--csv` and the path).
pub fn write(
    path: Option<&Path>,
    conditions: &[&dyn Condition],
    map: &ConditionMap,
) -> anyhow::Result<()> {
    let Some(path) = path else {
        return Ok(());
    };
    let mut text = String::from("x,y,z,roll,pitch,yaw");
    for c in conditions {
        let _ = write!(text, ",{0}_feasible,{0}_margin", c.name());
    }
    text.push_str(",feasible\n");
    for (i, p) in map.poses.iter().enumerate() {
        let cols: Vec<String> = p.to_array().iter().map(f64::to_string).collect();
        text.push_str(&cols.join(","));
        for verdicts in &map.verdicts {
            let _ = write!(text, ",{},{}", verdicts[i].feasible, verdicts[i].margin);
        }
        let _ = writeln!(text, ",{}", map.all[i].feasible);
    }
    std::fs::write(path, text).with_context(|| format!("--csv: cannot write {}", path.display()))
}
