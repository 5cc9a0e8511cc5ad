//! No tracked file cites the private reading of the papers that the project was built
//! from: a user who clones the repository does not have it, so the project's own docs
//! (docs/conventions.md, docs/scene-format.md) carry every convention and formula.

use std::fs;
use std::path::Path;
use std::process::Command;

/// The citations a file must not make. Built from pieces so that this file does not
/// cite them itself.
fn forbidden() -> [String; 3] {
    [
        ["..", "/shared"].concat(),
        ["/work", "/shared"].concat(),
        ["SP", "EC"].concat(),
    ]
}

/// Whether `line` cites the private reading: one of the shared folders' paths, or the
/// word written in capitals as a whole word (so `spec`, `ObstacleSpec` and
/// `SPECIFIC_X` do not count).
pub fn cites_the_private_reading(line: &str) -> bool {
    let [rel, abs, word] = forbidden();
    if line.contains(&rel) || line.contains(&abs) {
        return true;
    }
    let is_word = |c: char| c.is_alphanumeric() || c == '_';
    line.match_indices(&word).any(|(i, w)| {
        let before = line[..i].chars().next_back();
        let after = line[i + w.len()..].chars().next();
        !before.is_some_and(is_word) && !after.is_some_and(|c| is_word(c) && c != 's')
    })
}

/// The files git tracks under `root` (relative paths); empty when git is not there.
fn tracked_files(root: &Path) -> Vec<String> {
    Command::new("git")
        .arg("-C")
        .arg(root)
        .args(["ls-files", "-z"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| {
            String::from_utf8_lossy(&o.stdout)
                .split('\0')
                .filter(|s| !s.is_empty())
                .map(str::to_owned)
                .collect()
        })
        .unwrap_or_default()
}

/// Every `file:line` of `files` (relative to `root`) that cites the private reading.
pub fn files_cite_no_private_reading(root: &Path, files: &[String]) -> Vec<String> {
    let mut problems = Vec::new();
    for rel in files {
        // Binary and unreadable files cannot cite anything a reader sees.
        let Ok(text) = fs::read_to_string(root.join(rel)) else {
            continue;
        };
        for (n, line) in text.lines().enumerate() {
            if cites_the_private_reading(line) {
                problems.push(format!(
                    "{rel}:{}: cites a document users do not have; cite docs/conventions.md or docs/scene-format.md",
                    n + 1
                ));
            }
        }
    }
    problems
}

/// No tracked file of the repository cites the private reading.
pub fn no_file_cites_the_private_reading(root: &Path) -> Vec<String> {
    let files = tracked_files(root);
    if files.is_empty() {
        return vec!["git ls-files listed no file: run the check inside the repository".into()];
    }
    files_cite_no_private_reading(root, &files)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tidy::scratch_dir;
    use crate::tidy::tests::{assert_clean, write};

    #[test]
    fn no_tracked_file_cites_the_private_reading() {
        assert_clean(no_file_cites_the_private_reading(&crate::tidy::repo_root()));
    }

    #[test]
    fn the_citation_check_sees_each_kind_of_citation() {
        let dir = scratch_dir("tidy-citations");
        let [rel, abs, word] = forbidden();
        write(&dir, "a.md", &format!("as {word} §6 says\n"));
        write(&dir, "b.rs", &format!("// see {rel}/{word}.md\n"));
        write(&dir, "c.json", &format!("\"note\": \"read in {abs}/x\"\n"));
        write(
            &dir,
            "d.rs",
            &format!("struct ObstacleSpec; // a spec, {word}IFIC_X\n"),
        );
        let files: Vec<String> = ["a.md", "b.rs", "c.json", "d.rs"].map(String::from).into();
        let problems = files_cite_no_private_reading(&dir, &files);
        fs::remove_dir_all(&dir).ok();
        assert_eq!(problems.len(), 3, "{problems:?}");
        assert!(problems[0].starts_with("a.md:1"));
        assert!(problems[1].starts_with("b.rs:1"));
        assert!(problems[2].starts_with("c.json:1"));
    }
}
