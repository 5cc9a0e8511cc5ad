//! The fingerprint of a scene: which scene a `cdpr plan` or `cdpr run` output was computed
//! from, so that `cdpr view` can refuse a plan or run file of another scene.
//!
//! The fingerprint is the FNV-1a 64-bit hash, as 16 hex digits, of the scene's canonical
//! JSON: the whole scene file as parsed (the robot and its world and every settings section) (defaults filled in, so layout, key order and spelled-out
//! defaults of the file do not matter), without its `notes`, with object keys sorted and
//! numbers in serde_json's shortest round-trip form. FNV-1a is not a cryptographic hash;
//! it guards against mixing files up, not against forgery.

use cdpr_scene::SceneFile;
use serde_json::Value;

/// The scene's fingerprint: 16 lowercase hex digits.
pub fn scene_fingerprint(scene: &SceneFile) -> String {
    let mut value = serde_json::to_value(scene).unwrap_or(Value::Null);
    if let Value::Object(map) = &mut value {
        map.remove("notes");
    }
    let mut canonical = String::new();
    write_canonical(&value, &mut canonical);
    format!("{:016x}", fnv1a64(canonical.as_bytes()))
}

/// FNV-1a, 64 bits: `h ← (h ⊕ byte) · 0x100000001b3` from the offset basis
/// `0xcbf29ce484222325`.
fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// Compact JSON with every object's keys in sorted order, whatever serde_json's map type.
fn write_canonical(value: &Value, out: &mut String) {
    match value {
        Value::Object(map) => {
            let mut keys: Vec<&String> = map.keys().collect();
            keys.sort();
            out.push('{');
            for (i, key) in keys.into_iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                out.push_str(&Value::String(key.clone()).to_string());
                out.push(':');
                write_canonical(&map[key], out);
            }
            out.push('}');
        }
        Value::Array(items) => {
            out.push('[');
            for (i, item) in items.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                write_canonical(item, out);
            }
            out.push(']');
        }
        scalar => out.push_str(&scalar.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a64_matches_the_published_test_vectors() {
        // From the FNV reference test suite (Noll): "" and "a" and "foobar".
        assert_eq!(fnv1a64(b""), 0xcbf29ce484222325);
        assert_eq!(fnv1a64(b"a"), 0xaf63dc4c8601ec8c);
        assert_eq!(fnv1a64(b"foobar"), 0x85944171f73967e8);
    }

    #[test]
    fn canonical_json_sorts_keys_at_every_depth() {
        let v: Value = serde_json::from_str(r#"{"b": [1, {"z": 2, "a": 1.5}], "a": "x"}"#).unwrap();
        let mut s = String::new();
        write_canonical(&v, &mut s);
        assert_eq!(s, r#"{"a":"x","b":[1,{"a":1.5,"z":2}]}"#);
    }

    fn story() -> SceneFile {
        SceneFile::from_json_str(include_str!("../../../../fixtures/s1_story.json")).unwrap()
    }

    #[test]
    fn notes_and_layout_do_not_change_the_fingerprint_and_a_moved_anchor_does() {
        let scene = story();
        let print = scene_fingerprint(&scene);
        assert_eq!(print.len(), 16);
        let mut noted = scene.clone();
        noted.scene.notes.push("another note".into());
        assert_eq!(scene_fingerprint(&noted), print);
        // The same scene re-serialised (another layout, defaults spelled out).
        let again = SceneFile::from_json_str(&scene.to_json_string()).unwrap();
        assert_eq!(scene_fingerprint(&again), print);
        let mut moved = scene.clone();
        moved.scene.robot.cables[0].anchor.x += 1e-9;
        assert_ne!(scene_fingerprint(&moved), print);
        // The settings are part of what a run was computed from.
        let mut reseeded = scene.clone();
        let mut planner = reseeded.planner_settings();
        planner.seed += 1;
        reseeded.planner = Some(planner);
        assert_ne!(scene_fingerprint(&reseeded), print);
        let other =
            SceneFile::from_json_str(include_str!("../../../../fixtures/s1_reconfigurable.json"))
                .unwrap();
        assert_ne!(scene_fingerprint(&other), print);
    }
}
