//! What every `--json` object carries besides its values (docs/conventions.md, "JSON
//! output"): `schema_version`, and `units`, a map from each top-level key present that
//! has a unit to that unit.

use serde_json::{Map, Value, json};

/// The version of the JSON output's keys; raised when a key changes meaning or goes away.
pub const SCHEMA_VERSION: u64 = 1;

/// The unit of each top-level output key that has one.
const UNITS: &[(&str, &str)] = &[
    ("pose", "[m, m, m, rad, rad, rad]"),
    ("to", "[m, m, m, rad, rad, rad]"),
    ("from_pose", "[m, m, m, rad, rad, rad]"),
    ("lengths", "m"),
    ("attachments_world", "m"),
    ("wrench", "[N, N, N, N·m, N·m, N·m] (the pattern's rows)"),
    (
        "gravity_wrench",
        "[N, N, N, N·m, N·m, N·m] (the pattern's rows)",
    ),
    ("tensions", "N"),
    ("t_particular", "N"),
    ("t_min", "N"),
    ("t_max", "N"),
    ("lambda", "N"),
    ("interval", "N"),
    ("polygon", "N"),
    ("centroid", "N"),
    ("polygon_area", "N²"),
    ("k1", "N/m, N/rad, N·m/m, N·m/rad (twist blocks)"),
    ("k2", "N/m, N/rad, N·m/m, N·m/rad (twist blocks)"),
    ("k", "N/m, N/rad, N·m/m, N·m/rad (twist blocks)"),
    ("k_euler", "N/m, N/rad, N·m/m, N·m/rad (Euler-rate blocks)"),
    ("platform", "m"),
    ("cables", "m"),
    ("sweep_margin", "m"),
    ("raw_path", "[m, m, m] per waypoint"),
    ("path", "[m, m, m] per waypoint"),
    ("points", "[m, m, m, rad, rad, rad] per point"),
    ("cost", "m"),
    ("path_length", "m"),
    ("min_clearance", "m"),
    ("x_lower", "m"),
    ("step", "m"),
    ("neighbour_radius", "m"),
    ("range", "m"),
    ("cable_clearance", "m"),
    ("cable_clearance_required", "m"),
    ("elapsed_ms", "ms"),
    ("poses", "[m, m, m, rad, rad, rad] per pose"),
    ("orientations", "[rad, rad, rad] per orientation"),
    ("volume_m3", "m³"),
    ("poses_per_second", "1/s"),
    ("residual", "m"),
    ("final_anchors", "m"),
];

/// Adds `schema_version` and `units` to an output object (other values are left alone).
pub fn annotate(value: &mut Value) {
    let Some(o) = value.as_object_mut() else {
        return;
    };
    let mut units = Map::new();
    for (key, unit) in UNITS {
        // Only keys whose value applies: an absent or null key has no unit to state.
        // A count (`check`'s `cables`) has no unit.
        let applies = |v: &Value| !(v.is_null() || (*key == "cables" && v.is_number()));
        if o.get(*key).is_some_and(applies) {
            units.insert((*key).into(), json!(unit));
        }
    }
    o.insert("schema_version".into(), json!(SCHEMA_VERSION));
    o.insert("units".into(), Value::Object(units));
}
