//! The scene documents shipped inside `cdpr-model` for its users' examples
//! (`crates/cdpr-model/data/`, `cdpr_model::examples`) are the fixtures of the same name,
//! and the doc examples use them: a doctest that reads `../fixtures` breaks in a packaged
//! crate, which has no `fixtures/` beside it.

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

/// The `file:line` of every doc-comment line (`///`, `//!`) under `crates/*/src` that
/// reads a file of `fixtures/` with `include_str!`.
pub fn no_doctest_reads_the_fixtures(root: &Path) -> Vec<String> {
    let mut files = Vec::new();
    let crates = fs::read_dir(root.join("crates")).map(|rd| {
        rd.filter_map(|e| e.ok())
            .map(|e| e.path())
            .collect::<Vec<_>>()
    });
    for dir in crates.unwrap_or_default() {
        rust_files(&dir.join("src"), &mut files);
    }
    files.sort();
    let mut problems = Vec::new();
    for f in files {
        let text = fs::read_to_string(&f).unwrap_or_default();
        for (n, line) in text.lines().enumerate() {
            let t = line.trim_start();
            let doc = t.starts_with("///") || t.starts_with("//!");
            if doc && t.contains("include_str!(") && t.contains("fixtures/") {
                problems.push(format!(
                    "{}:{}: a doc example reads fixtures/: use cdpr_model::examples (crates/cdpr-model/data/)",
                    f.strip_prefix(root).unwrap_or(&f).display(),
                    n + 1
                ));
            }
        }
    }
    problems
}

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    let Ok(rd) = fs::read_dir(dir) else { return };
    for p in rd.filter_map(|e| e.ok()).map(|e| e.path()) {
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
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
    fn doc_examples_read_the_shipped_scenes() {
        assert_clean(no_doctest_reads_the_fixtures(&crate::tidy::repo_root()));
    }

    #[test]
    fn the_doctest_check_sees_a_fixture_read() {
        let dir = scratch_dir("tidy-doctest-fixtures");
        let bad = "/// let s = include_str!(\"../../../fixtures/s1_paper.json\");\n";
        let fine = "const S: &str = include_str!(\"../../../fixtures/s1_paper.json\");\n";
        write(
            &dir,
            "crates/cdpr-a/src/lib.rs",
            &format!("//! docs\n{fine}{bad}"),
        );
        let problems = no_doctest_reads_the_fixtures(&dir);
        fs::remove_dir_all(&dir).ok();
        assert_eq!(problems.len(), 1, "{problems:?}");
        assert!(problems[0].contains("lib.rs:3"), "{problems:?}");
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
