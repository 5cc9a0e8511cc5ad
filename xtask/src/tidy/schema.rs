//! The scene file's JSON Schema, `docs/scene.schema.json`: generated from the Rust types
//! ([`cdpr_scene::SceneFile::json_schema`]) by `cargo xtask schema`, and checked here to
//! be what they generate, so that the committed file never drifts from what cdpr reads.

use std::fs;
use std::path::Path;

/// Where the schema lives, relative to the repository's root.
pub const SCHEMA_FILE: &str = "docs/scene.schema.json";

/// The schema's text as committed: pretty-printed JSON and a final newline.
pub fn scene_schema_text() -> String {
    let text = serde_json::to_string_pretty(&cdpr_scene::SceneFile::json_schema())
        .expect("a JSON value always serialises");
    text + "\n"
}

/// Writes [`SCHEMA_FILE`] under `root` (`cargo xtask schema`).
///
/// # Errors
/// When the file cannot be written.
pub fn write_scene_schema(root: &Path) -> std::io::Result<()> {
    fs::write(root.join(SCHEMA_FILE), scene_schema_text())
}

/// [`SCHEMA_FILE`] is what the types generate.
pub fn scene_schema_is_current(root: &Path) -> Vec<String> {
    match fs::read_to_string(root.join(SCHEMA_FILE)) {
        Ok(text) if text == scene_schema_text() => Vec::new(),
        Ok(_) => vec![format!(
            "{SCHEMA_FILE} is stale: the scene types changed; run `cargo xtask schema`"
        )],
        Err(_) => vec![format!(
            "{SCHEMA_FILE} is missing: run `cargo xtask schema`"
        )],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tidy::scratch_dir;
    use crate::tidy::tests::{assert_clean, write};

    #[test]
    fn the_committed_scene_schema_is_current() {
        assert_clean(scene_schema_is_current(&crate::tidy::repo_root()));
    }

    #[test]
    fn the_schema_check_sees_a_stale_and_a_missing_schema() {
        let dir = scratch_dir("tidy-schema");
        let missing = scene_schema_is_current(&dir);
        // The schema of a format one field short: what a stale file looks like.
        let mut old = cdpr_scene::SceneFile::json_schema();
        old["properties"]
            .as_object_mut()
            .unwrap()
            .remove("poses")
            .unwrap();
        write(
            &dir,
            SCHEMA_FILE,
            &serde_json::to_string_pretty(&old).unwrap(),
        );
        let stale = scene_schema_is_current(&dir);
        write_scene_schema(&dir).unwrap();
        let fresh = scene_schema_is_current(&dir);
        fs::remove_dir_all(&dir).ok();
        assert!(missing[0].contains("missing"), "{missing:?}");
        assert!(stale[0].contains("stale"), "{stale:?}");
        assert_clean(fresh);
    }
}
