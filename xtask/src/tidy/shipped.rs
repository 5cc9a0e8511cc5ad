//! The scene documents shipped inside `cdpr-model` for its users' examples
//! (`crates/cdpr-model/data/`, `cdpr_model::examples`) are the fixtures of the same name.

use std::fs;
use std::path::Path;

/// Every file of `crates/cdpr-model/data/` equals `fixtures/` of the same name.
pub fn shipped_scenes_match_the_fixtures(root: &Path) -> Vec<String> {
    let data = root.join("crates/cdpr-model/data");
    let Ok(rd) = fs::read_dir(&data) else {
        return vec!["crates/cdpr-model/data/ is missing".into()];
    };
    let mut problems = Vec::new();
    for entry in rd.filter_map(|e| e.ok()) {
        let name = entry.file_name().to_string_lossy().into_owned();
        let shipped = fs::read(entry.path()).unwrap_or_default();
        match fs::read(root.join("fixtures").join(&name)) {
            Ok(fixture) if fixture == shipped => {}
            Ok(_) => problems.push(format!(
                "crates/cdpr-model/data/{name} differs from fixtures/{name}: copy the fixture again"
            )),
            Err(_) => problems.push(format!(
                "crates/cdpr-model/data/{name} has no fixtures/{name}"
            )),
        }
    }
    problems
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tidy::scratch_dir;
    use crate::tidy::tests::{assert_clean, write};

    #[test]
    fn shipped_example_scenes_are_the_fixtures() {
        assert_clean(shipped_scenes_match_the_fixtures(&crate::tidy::repo_root()));
    }

    #[test]
    fn the_shipped_check_sees_a_stale_copy() {
        let dir = scratch_dir("tidy-shipped");
        write(&dir, "fixtures/a.json", "{}");
        write(&dir, "crates/cdpr-model/data/a.json", "{ }");
        write(&dir, "crates/cdpr-model/data/b.json", "{}");
        let problems = shipped_scenes_match_the_fixtures(&dir);
        fs::remove_dir_all(&dir).ok();
        assert_eq!(problems.len(), 2, "{problems:?}");
    }
}
