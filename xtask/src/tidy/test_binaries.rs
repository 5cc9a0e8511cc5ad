//! Each crate's integration tests are one binary (after rust-analyzer's
//! `tests/it/main.rs`): every test binary links the whole workspace again, so 56 files
//! under `tests/` cost 56 links. Cargo makes a binary of every `tests/*.rs` and every
//! `tests/*/main.rs`; this check allows only `tests/it/main.rs`, whose modules are the
//! test files (with the crate's unit-test binary, two binaries a crate; an allocation
//! count is taken per thread, so it needs no binary of its own). It also sees a file in `tests/it/` that no `mod` line declares: such a file
//! is never compiled, so its tests silently never run.

use std::fs;
use std::path::Path;

/// The folder of a crate's one integration-test binary, under `tests/`.
pub const BINARY_DIR: &str = "it";

/// The problems with the integration-test layout of the crates under `root/crates` and
/// of `root/xtask`.
pub fn integration_tests_are_one_binary(root: &Path) -> Vec<String> {
    let mut dirs: Vec<_> = fs::read_dir(root.join("crates"))
        .map(|rd| rd.filter_map(|e| e.ok()).map(|e| e.path()).collect())
        .unwrap_or_default();
    dirs.push(root.join("xtask"));
    dirs.push(root.join("benches"));
    dirs.sort();
    let mut problems = Vec::new();
    for dir in dirs {
        let tests = dir.join("tests");
        let Ok(entries) = fs::read_dir(&tests) else {
            continue;
        };
        let rel = |p: &Path| p.strip_prefix(root).unwrap_or(p).display().to_string();
        let mut entries: Vec<_> = entries.filter_map(|e| e.ok()).map(|e| e.path()).collect();
        entries.sort();
        for path in entries {
            let name = path.file_name().map(|n| n.to_string_lossy().into_owned());
            let name = name.unwrap_or_default();
            if path.is_dir() {
                if name != BINARY_DIR && path.join("main.rs").is_file() {
                    problems.push(format!(
                        "{} is a test binary of its own: move its modules into {}/{BINARY_DIR}/",
                        rel(&path.join("main.rs")),
                        rel(&tests)
                    ));
                }
            } else if name.ends_with(".rs") {
                problems.push(format!(
                    "{} is a test binary of its own: move it to {}/{BINARY_DIR}/ and declare it in {BINARY_DIR}/main.rs",
                    rel(&path),
                    rel(&tests)
                ));
            }
        }
        problems.extend(undeclared_modules(&tests.join(BINARY_DIR), root));
    }
    problems
}

/// The `.rs` files (and module folders) directly in `it/` that `it/main.rs` does not
/// declare with `mod NAME;`.
fn undeclared_modules(it: &Path, root: &Path) -> Vec<String> {
    let Ok(main) = fs::read_to_string(it.join("main.rs")) else {
        return Vec::new();
    };
    let declared: Vec<&str> = main
        .lines()
        .filter_map(|l| {
            let l = l.trim();
            let l = l.strip_prefix("pub ").unwrap_or(l);
            l.strip_prefix("mod ")?.strip_suffix(';')
        })
        .collect();
    let mut files: Vec<_> = fs::read_dir(it)
        .map(|rd| rd.filter_map(|e| e.ok()).map(|e| e.path()).collect())
        .unwrap_or_default();
    files.sort();
    files
        .into_iter()
        .filter_map(|p| {
            let module = if p.is_dir() {
                p.join("mod.rs").is_file().then(|| p.file_name())??
            } else {
                (p.extension()? == "rs").then(|| p.file_stem())??
            };
            let module = module.to_string_lossy();
            (module != "main" && !declared.contains(&module.as_ref())).then(|| {
                format!(
                    "{} is not declared in {}: add `mod {module};` or its tests never run",
                    p.strip_prefix(root).unwrap_or(&p).display(),
                    it.join("main.rs")
                        .strip_prefix(root)
                        .unwrap_or(it)
                        .display()
                )
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tidy::repo_root;
    use crate::tidy::scratch_dir;
    use crate::tidy::tests::{assert_clean, write};

    #[test]
    fn every_crate_has_one_integration_test_binary() {
        assert_clean(integration_tests_are_one_binary(&repo_root()));
    }

    #[test]
    fn the_check_sees_a_second_binary_and_an_undeclared_module() {
        let dir = scratch_dir("tidy-test-binaries");
        write(&dir, "crates/cdpr-a/tests/it/main.rs", "mod one;\n");
        write(&dir, "crates/cdpr-a/tests/it/one.rs", "");
        write(&dir, "crates/cdpr-a/tests/it/forgotten.rs", "");
        write(&dir, "crates/cdpr-a/tests/it/helpers/mod.rs", "");
        write(&dir, "crates/cdpr-a/tests/stray.rs", "#[test] fn t() {}\n");
        write(&dir, "crates/cdpr-a/tests/other/main.rs", "");
        let problems = integration_tests_are_one_binary(&dir);
        fs::remove_dir_all(&dir).ok();
        let joined = problems.join("\n");
        assert_eq!(problems.len(), 4, "{joined}");
        for expected in ["forgotten.rs", "helpers", "stray.rs", "other/main.rs"] {
            assert!(
                joined.contains(expected),
                "{expected} not reported: {joined}"
            );
        }
    }
}
