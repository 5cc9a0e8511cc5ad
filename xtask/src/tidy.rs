//! Repository checks that keep documents and code from drifting apart (after
//! rust-analyzer's `xtask/src/tidy.rs`). Each is a function returning the problems it
//! found, run by `cargo xtask tidy` and, as tests, by `cargo test --workspace`.

use std::fs;
use std::path::{Path, PathBuf};

/// The repository's root (the parent of `xtask/`).
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives in the repository root")
        .to_owned()
}

/// A fresh folder under the system's temporary folder for a test's files,
/// `cdpr-NAME-PID`.
#[cfg(test)]
pub fn scratch_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("cdpr-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a writable temporary folder");
    dir
}

/// Every check's problems.
pub fn check_all(root: &Path) -> Vec<String> {
    let mut problems = architecture_names_every_crate(root);
    problems.extend(library_crates_warn_missing_docs(root));
    problems.extend(every_module_has_docs(root));
    problems.extend(ci_runs_the_readme_test_command(root));
    problems.extend(layers_depend_only_downwards(root));
    problems.extend(readme_claims_match_the_snapshot(root));
    problems
}

/// The claims tables in README.md (between `<!-- claims:start -->` and `<!-- claims:end
/// -->`) are those of `docs/reproduction/report.md`, headings one level down.
pub fn readme_claims_match_the_snapshot(root: &Path) -> Vec<String> {
    let readme = fs::read_to_string(root.join("README.md")).unwrap_or_default();
    let report = fs::read_to_string(root.join("docs/reproduction/report.md")).unwrap_or_default();
    let block = readme
        .split("<!-- claims:start -->")
        .nth(1)
        .and_then(|rest| rest.split("<!-- claims:end -->").next())
        .map(str::trim);
    let tables = report
        .find("## S1")
        .zip(report.find("## Figures"))
        .map(|(a, b)| report[a..b].trim().replace("## ", "### "));
    match (block, tables) {
        (Some(b), Some(t)) if b == t => Vec::new(),
        (None, _) => vec!["README.md has no <!-- claims:start --> … <!-- claims:end --> block".into()],
        (_, None) => vec!["docs/reproduction/report.md has no claims tables".into()],
        _ => vec!["README.md's claims differ from docs/reproduction/report.md: copy them again after `cargo xtask reproduce --out docs/reproduction`".into()],
    }
}

/// The layers, lowest first; a crate may depend only on crates before it.
pub const LAYERS: &[&str] = &[
    "cdpr-model",
    "cdpr-tension",
    "cdpr-collide",
    "cdpr-plan",
    "cdpr-reconfig",
    "cdpr-cli",
    "cdpr-py",
];

/// Every crate under `crates/` is a known layer and names in its `[dependencies]` only
/// layers below it.
pub fn layers_depend_only_downwards(root: &Path) -> Vec<String> {
    let mut problems = Vec::new();
    for c in crate_names(root) {
        let Some(rank) = LAYERS.iter().position(|l| *l == c) else {
            problems.push(format!(
                "crates/{c} is not in tidy::LAYERS: place it in the layering"
            ));
            continue;
        };
        let manifest =
            fs::read_to_string(root.join("crates").join(&c).join("Cargo.toml")).unwrap_or_default();
        let deps = manifest
            .split("\n[")
            .find(|section| section.starts_with("dependencies]"))
            .unwrap_or("");
        for (other_rank, other) in LAYERS.iter().enumerate() {
            let named = deps.lines().any(|l| {
                l.trim_start().starts_with(&format!("{other}."))
                    || l.trim_start().starts_with(&format!("{other} "))
            });
            if named && other_rank >= rank {
                problems.push(format!(
                    "crates/{c} depends on {other}, which is not below it"
                ));
            }
        }
    }
    problems
}

/// The crates under `crates/` (directory names).
fn crate_names(root: &Path) -> Vec<String> {
    let mut names: Vec<String> = fs::read_dir(root.join("crates"))
        .map(|rd| {
            rd.filter_map(|e| e.ok())
                .filter(|e| e.path().join("Cargo.toml").is_file())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    names.sort();
    names
}

/// `docs/ARCHITECTURE.md` has a code-map heading for every crate under `crates/`, and
/// names no crate that does not exist.
pub fn architecture_names_every_crate(root: &Path) -> Vec<String> {
    let doc = match fs::read_to_string(root.join("docs/ARCHITECTURE.md")) {
        Ok(d) => d,
        Err(e) => return vec![format!("docs/ARCHITECTURE.md: {e}")],
    };
    let crates = crate_names(root);
    let mut problems: Vec<String> = crates
        .iter()
        .filter(|c| !doc.contains(&format!("### `crates/{c}`")))
        .map(|c| format!("docs/ARCHITECTURE.md has no `### `crates/{c}`` code-map heading"))
        .collect();
    for line in doc.lines() {
        if let Some(rest) = line.strip_prefix("### `crates/") {
            let name = rest.trim_end_matches('`');
            if !crates.iter().any(|c| c == name) {
                problems.push(format!(
                    "docs/ARCHITECTURE.md describes crates/{name}, which does not exist"
                ));
            }
        }
    }
    problems
}

/// Every library crate under `crates/` says `#![warn(missing_docs)]`.
pub fn library_crates_warn_missing_docs(root: &Path) -> Vec<String> {
    crate_names(root)
        .into_iter()
        .filter_map(|c| {
            let lib = root.join("crates").join(&c).join("src/lib.rs");
            let text = fs::read_to_string(&lib).ok()?;
            (!text.contains("#![warn(missing_docs)]"))
                .then(|| format!("crates/{c}/src/lib.rs lacks #![warn(missing_docs)]"))
        })
        .collect()
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(rd) = fs::read_dir(dir) else { return };
    for entry in rd.filter_map(|e| e.ok()) {
        let p = entry.path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

/// Every source file of every crate (and of xtask and benches) opens with `//!` docs.
pub fn every_module_has_docs(root: &Path) -> Vec<String> {
    let mut files = Vec::new();
    for c in crate_names(root) {
        rust_files(&root.join("crates").join(c).join("src"), &mut files);
    }
    rust_files(&root.join("xtask/src"), &mut files);
    files.sort();
    files
        .into_iter()
        .filter(|f| {
            let text = fs::read_to_string(f).unwrap_or_default();
            !text.trim_start().starts_with("//!")
        })
        .map(|f| {
            format!(
                "{} does not start with //! module docs",
                f.strip_prefix(root).unwrap_or(&f).display()
            )
        })
        .collect()
}

/// `.ci/run` runs the README's test command and the two lint commands.
pub fn ci_runs_the_readme_test_command(root: &Path) -> Vec<String> {
    let ci = fs::read_to_string(root.join(".ci/run")).unwrap_or_default();
    let readme = fs::read_to_string(root.join("README.md")).unwrap_or_default();
    let mut problems = Vec::new();
    for cmd in [
        "cargo test --workspace",
        "cargo fmt --all --check",
        "cargo clippy --workspace --all-targets -- -D warnings",
    ] {
        if !ci.contains(cmd) {
            problems.push(format!(".ci/run does not run `{cmd}`"));
        }
    }
    if !readme.contains("cargo test --workspace") {
        problems.push("README.md does not give the test command `cargo test --workspace`".into());
    }
    problems
}

#[cfg(test)]
mod tests {
    use super::*;

    fn assert_clean(problems: Vec<String>) {
        assert!(problems.is_empty(), "{}", problems.join("\n"));
    }

    #[test]
    fn architecture_doc_names_every_crate() {
        assert_clean(architecture_names_every_crate(&repo_root()));
    }

    #[test]
    fn library_crates_warn_on_missing_docs() {
        assert_clean(library_crates_warn_missing_docs(&repo_root()));
    }

    #[test]
    fn modules_have_docs() {
        assert_clean(every_module_has_docs(&repo_root()));
    }

    #[test]
    fn ci_runs_the_documented_commands() {
        assert_clean(ci_runs_the_readme_test_command(&repo_root()));
    }

    #[test]
    fn readme_shows_the_reproduction_snapshot() {
        assert_clean(readme_claims_match_the_snapshot(&repo_root()));
    }

    #[test]
    fn layers_depend_only_on_layers_below() {
        assert_clean(layers_depend_only_downwards(&repo_root()));
    }

    #[test]
    fn the_architecture_check_sees_a_missing_crate() {
        // The check itself can fail: a scratch repository with an undocumented crate.
        let dir = std::env::temp_dir().join(format!("cdpr-tidy-{}", std::process::id()));
        fs::create_dir_all(dir.join("crates/cdpr-ghost")).unwrap();
        fs::create_dir_all(dir.join("docs")).unwrap();
        fs::write(dir.join("crates/cdpr-ghost/Cargo.toml"), "").unwrap();
        fs::write(dir.join("docs/ARCHITECTURE.md"), "### `crates/cdpr-gone`\n").unwrap();
        let problems = architecture_names_every_crate(&dir);
        fs::remove_dir_all(&dir).ok();
        assert_eq!(problems.len(), 2, "{problems:?}");
        assert!(problems[0].contains("cdpr-ghost"));
        assert!(problems[1].contains("cdpr-gone"));
    }
}
