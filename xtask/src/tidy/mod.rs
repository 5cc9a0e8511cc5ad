//! Repository checks that keep documents and code from drifting apart (after
//! rust-analyzer's `xtask/src/tidy.rs`). Each is a function returning the problems it
//! found, run by `cargo xtask tidy` and, as tests, by `cargo test --workspace`.

mod citations;
mod layers;
mod schema;
mod shipped;
mod test_binaries;

pub use citations::no_file_cites_the_private_reading;
pub use layers::{layers_depend_only_downwards, layers_match_the_diagram};
pub use schema::{scene_schema_is_current, write_scene_schema};
pub use shipped::{no_doctest_reads_the_fixtures, shipped_scenes_match_the_fixtures};
pub use test_binaries::integration_tests_are_one_binary;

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
    problems.extend(layers_match_the_diagram(root));
    problems.extend(source_files_are_short(root));
    problems.extend(readme_claims_match_the_snapshot(root));
    problems.extend(viewer_bundle_matches_the_lock(root));
    problems.extend(no_file_cites_the_private_reading(root));
    problems.extend(shipped_scenes_match_the_fixtures(root));
    problems.extend(scene_schema_is_current(root));
    problems.extend(integration_tests_are_one_binary(root));
    problems.extend(readme_names_every_crate(root));
    problems.extend(no_doctest_reads_the_fixtures(root));
    problems
}

/// The most lines a source file under `crates/*/src` may have, inline tests included.
pub const MAX_LINES: usize = 600;

/// No source file under `crates/*/src` has more than [`MAX_LINES`] lines.
pub fn source_files_are_short(root: &Path) -> Vec<String> {
    let mut files = Vec::new();
    for c in crate_names(root) {
        rust_files(&root.join("crates").join(c).join("src"), &mut files);
    }
    files.sort();
    files
        .into_iter()
        .filter_map(|f| {
            let lines = fs::read_to_string(&f).ok()?.lines().count();
            (lines > MAX_LINES).then(|| {
                format!(
                    "{} has {lines} lines (at most {MAX_LINES}): split it by concept",
                    f.strip_prefix(root).unwrap_or(&f).display()
                )
            })
        })
        .collect()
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

/// README.md's crate table (rows starting `` | `cdpr-… ` | ``) has a row for every crate
/// under `crates/`, and no row for a crate that does not exist.
pub fn readme_names_every_crate(root: &Path) -> Vec<String> {
    let readme = fs::read_to_string(root.join("README.md")).unwrap_or_default();
    let rows: Vec<&str> = readme
        .lines()
        .filter_map(|l| {
            l.strip_prefix("| `")?
                .split_once("` |")
                .map(|(name, _)| name)
        })
        .filter(|name| name.starts_with("cdpr-"))
        .collect();
    let crates = crate_names(root);
    let mut problems: Vec<String> = crates
        .iter()
        .filter(|c| !rows.contains(&c.as_str()))
        .map(|c| format!("README.md's crate table has no row for `{c}`"))
        .collect();
    problems.extend(
        rows.iter()
            .filter(|r| !crates.iter().any(|c| c == *r))
            .map(|r| format!("README.md's crate table names `{r}`, which is not under crates/")),
    );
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

/// Every source file of every workspace member (its `src/`, or its folder when it has
/// none, as `benches/`) opens with `//!` docs.
pub fn every_module_has_docs(root: &Path) -> Vec<String> {
    let mut files = Vec::new();
    for m in layers::members(root) {
        let src = m.dir.join("src");
        rust_files(if src.is_dir() { &src } else { &m.dir }, &mut files);
    }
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
pub(crate) mod tests {
    use super::*;

    pub(crate) fn assert_clean(problems: Vec<String>) {
        assert!(problems.is_empty(), "{}", problems.join("\n"));
    }

    /// Writes `text` to `root/rel`, creating the folders.
    pub(crate) fn write(root: &Path, rel: &str, text: &str) {
        let path = root.join(rel);
        fs::create_dir_all(path.parent().expect("a file in a folder")).unwrap();
        fs::write(path, text).unwrap();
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
    fn crate_sources_are_at_most_600_lines() {
        assert_clean(source_files_are_short(&repo_root()));
    }

    #[test]
    fn readme_table_names_every_crate() {
        assert_clean(readme_names_every_crate(&repo_root()));
    }

    #[test]
    fn the_readme_check_sees_a_missing_and_a_stale_row() {
        let dir = scratch_dir("tidy-readme-table");
        write(&dir, "crates/cdpr-a/Cargo.toml", "");
        write(&dir, "crates/cdpr-b/Cargo.toml", "");
        write(
            &dir,
            "README.md",
            "| crate | what |\n|---|---|\n| `cdpr-a` | a |\n| `cdpr-gone` | g |\n",
        );
        let problems = readme_names_every_crate(&dir);
        fs::remove_dir_all(&dir).ok();
        assert_eq!(problems.len(), 2, "{problems:?}");
        assert!(
            problems[0].contains("cdpr-b") && problems[1].contains("cdpr-gone"),
            "{problems:?}"
        );
    }

    #[test]
    fn the_architecture_check_sees_a_missing_crate() {
        // The check itself can fail: a scratch repository with an undocumented crate.
        let dir = scratch_dir("tidy-architecture");
        write(&dir, "crates/cdpr-ghost/Cargo.toml", "");
        write(&dir, "docs/ARCHITECTURE.md", "### `crates/cdpr-gone`\n");
        let problems = architecture_names_every_crate(&dir);
        fs::remove_dir_all(&dir).ok();
        assert_eq!(problems.len(), 2, "{problems:?}");
        assert!(problems[0].contains("cdpr-ghost"));
        assert!(problems[1].contains("cdpr-gone"));
    }

    #[test]
    fn the_length_check_sees_a_long_file() {
        let dir = scratch_dir("tidy-length");
        let lines = |n: usize| "//! x\n".repeat(n);
        write(&dir, "crates/cdpr-x/Cargo.toml", "");
        write(&dir, "crates/cdpr-x/src/lib.rs", &lines(MAX_LINES));
        write(
            &dir,
            "crates/cdpr-x/src/deep/long.rs",
            &lines(MAX_LINES + 1),
        );
        // Only crates' sources count.
        write(&dir, "xtask/src/main.rs", &lines(MAX_LINES + 1));
        let problems = source_files_are_short(&dir);
        fs::remove_dir_all(&dir).ok();
        assert_eq!(problems.len(), 1, "{problems:?}");
        assert!(problems[0].starts_with("crates/cdpr-x/src/deep/long.rs has 601 lines"));
    }

    #[test]
    fn the_docs_checks_see_a_missing_lint_and_a_module_without_docs() {
        let dir = scratch_dir("tidy-docs");
        write(
            &dir,
            "Cargo.toml",
            "[workspace]\nmembers = [\"crates/*\", \"benches\"]\n",
        );
        write(
            &dir,
            "crates/cdpr-x/Cargo.toml",
            "[package]\nname = \"cdpr-x\"\n",
        );
        write(
            &dir,
            "crates/cdpr-x/src/lib.rs",
            "//! Docs.\n#![warn(missing_docs)]\n",
        );
        write(
            &dir,
            "crates/cdpr-y/Cargo.toml",
            "[package]\nname = \"cdpr-y\"\n",
        );
        write(&dir, "crates/cdpr-y/src/lib.rs", "//! Docs, no lint.\n");
        write(&dir, "crates/cdpr-y/src/inner/bare.rs", "fn f() {}\n");
        write(
            &dir,
            "benches/Cargo.toml",
            "[package]\nname = \"cdpr-benches\"\n",
        );
        write(&dir, "benches/speed.rs", "use x;\n");
        let lint = library_crates_warn_missing_docs(&dir);
        let docs = every_module_has_docs(&dir);
        fs::remove_dir_all(&dir).ok();
        assert_eq!(
            lint,
            ["crates/cdpr-y/src/lib.rs lacks #![warn(missing_docs)]"]
        );
        assert_eq!(
            docs,
            [
                "benches/speed.rs does not start with //! module docs",
                "crates/cdpr-y/src/inner/bare.rs does not start with //! module docs",
            ]
        );
    }

    #[test]
    fn the_ci_check_sees_a_missing_command() {
        let dir = scratch_dir("tidy-ci");
        write(
            &dir,
            ".ci/run",
            "cargo fmt --all --check\ncargo test --workspace\n",
        );
        write(&dir, "README.md", "cargo test\n");
        let problems = ci_runs_the_readme_test_command(&dir);
        fs::remove_dir_all(&dir).ok();
        assert_eq!(problems.len(), 2, "{problems:?}");
        assert!(problems[0].contains("cargo clippy --workspace --all-targets -- -D warnings"));
        assert!(problems[1].contains("README.md does not give the test command"));
    }

    #[test]
    fn the_readme_check_sees_stale_claims() {
        let dir = scratch_dir("tidy-readme");
        let report = "# R\n\n## S1\n\n| a | b |\n\n## Figures\n";
        write(&dir, "docs/reproduction/report.md", report);
        let readme = |table: &str| {
            format!("# cdpr\n<!-- claims:start -->\n### S1\n\n{table}\n<!-- claims:end -->\n")
        };
        write(&dir, "README.md", &readme("| a | b |"));
        let same = readme_claims_match_the_snapshot(&dir);
        write(&dir, "README.md", &readme("| a | c |"));
        let stale = readme_claims_match_the_snapshot(&dir);
        fs::remove_dir_all(&dir).ok();
        assert_clean(same);
        assert_eq!(stale.len(), 1, "{stale:?}");
        assert!(stale[0].contains("differ"), "{stale:?}");
    }
}

/// The three.js bundle `cdpr view` embeds (`crates/cdpr-cli/src/view/three.min.js`) is
/// what `crates/cdpr-cli/viewer/package-lock.json` pins: its banner names the lock's
/// three and esbuild versions, its code carries that three revision, package.json pins
/// exact versions, and the licence is beside it. Where node and the locked packages are
/// installed (`npm ci` in `crates/cdpr-cli/viewer`), the bundle is also rebuilt in memory
/// and must be byte for byte the committed one (`node build.mjs --check`).
pub fn viewer_bundle_matches_the_lock(root: &Path) -> Vec<String> {
    let viewer = root.join("crates/cdpr-cli/viewer");
    let read = |p: PathBuf| fs::read_to_string(&p).map_err(|e| format!("{}: {e}", p.display()));
    let parse = |p: PathBuf| {
        read(p.clone()).and_then(|t| {
            serde_json::from_str::<serde_json::Value>(&t)
                .map_err(|e| format!("{}: {e}", p.display()))
        })
    };
    let (lock, package, bundle, licence) = match (
        parse(viewer.join("package-lock.json")),
        parse(viewer.join("package.json")),
        read(root.join("crates/cdpr-cli/src/view/three.min.js")),
        read(root.join("crates/cdpr-cli/src/view/three-LICENSE")),
    ) {
        (Ok(l), Ok(p), Ok(b), Ok(c)) => (l, p, b, c),
        (l, p, b, c) => {
            return [l.err(), p.err(), b.err(), c.err()]
                .into_iter()
                .flatten()
                .collect();
        }
    };
    let mut problems = Vec::new();
    let locked = |name: &str| {
        lock["packages"][format!("node_modules/{name}")]["version"]
            .as_str()
            .unwrap_or("")
            .to_string()
    };
    for name in ["three", "esbuild", "playwright-core"] {
        let pinned = package["devDependencies"][name].as_str().unwrap_or("");
        if pinned != locked(name) {
            problems.push(format!(
                "viewer/package.json pins {name} `{pinned}`, the lock file has `{}` (pin exact versions)",
                locked(name)
            ));
        }
    }
    let banner = bundle.lines().next().unwrap_or("");
    for name in ["three", "esbuild"] {
        let want = format!("{name}@{} ", locked(name));
        if !banner.contains(&want) {
            problems.push(format!(
                "src/view/three.min.js's banner does not name {want}from the lock file: rebuild with `npm ci && npm run build` in crates/cdpr-cli/viewer"
            ));
        }
    }
    let revision = locked("three").split('.').nth(1).unwrap_or("?").to_string();
    if !bundle.contains(&format!("revision:\"{revision}\"")) {
        problems.push(format!(
            "src/view/three.min.js does not carry three.js revision {revision}"
        ));
    }
    if !licence.starts_with("The MIT License") {
        problems.push("src/view/three-LICENSE is not three.js's MIT licence".into());
    }
    let installed = fs::read_to_string(viewer.join("node_modules/three/package.json"))
        .ok()
        .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
        .and_then(|v| v["version"].as_str().map(String::from));
    let node = std::process::Command::new("node")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if node && installed.as_deref() == Some(locked("three").as_str()) {
        match std::process::Command::new("node")
            .args(["build.mjs", "--check"])
            .current_dir(&viewer)
            .output()
        {
            Ok(o) if o.status.success() => {}
            Ok(o) => problems.push(format!(
                "viewer/build.mjs --check: {}",
                String::from_utf8_lossy(&o.stderr).trim()
            )),
            Err(e) => problems.push(format!("viewer/build.mjs --check: {e}")),
        }
    } else {
        eprintln!(
            "note: the three.js bundle was checked against the lock file's versions only; \
             `npm ci` in crates/cdpr-cli/viewer (with node) also rebuilds and compares it"
        );
    }
    problems
}

#[cfg(test)]
mod viewer_bundle_tests {
    use super::*;

    #[test]
    fn the_viewer_bundle_is_what_the_lock_file_pins() {
        let problems = viewer_bundle_matches_the_lock(&repo_root());
        assert!(problems.is_empty(), "{}", problems.join("\n"));
    }

    #[test]
    fn the_bundle_check_sees_a_bundle_of_another_version() {
        let dir = scratch_dir("bundle-check");
        let viewer = dir.join("crates/cdpr-cli/viewer");
        let view = dir.join("crates/cdpr-cli/src/view");
        fs::create_dir_all(&viewer).unwrap();
        fs::create_dir_all(&view).unwrap();
        let root = repo_root();
        for f in ["package.json", "package-lock.json"] {
            fs::copy(root.join("crates/cdpr-cli/viewer").join(f), viewer.join(f)).unwrap();
        }
        fs::copy(
            root.join("crates/cdpr-cli/src/view/three-LICENSE"),
            view.join("three-LICENSE"),
        )
        .unwrap();
        fs::write(
            view.join("three.min.js"),
            "/*! three@0.150.0 (MIT) bundled by esbuild@0.1.0 */\nvar a={revision:\"150\"};\n",
        )
        .unwrap();
        let problems = viewer_bundle_matches_the_lock(&dir);
        fs::remove_dir_all(&dir).ok();
        assert_eq!(problems.len(), 3, "{problems:?}");
        assert!(problems[0].contains("three@"), "{problems:?}");
        assert!(problems[2].contains("revision"), "{problems:?}");
    }
}
