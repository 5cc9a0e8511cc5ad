//! The layering: every workspace member placed in [`LAYERS`], every dependency on another
//! member (normal, dev or build, target-specific included) pointing to a lower tier, and
//! `docs/ARCHITECTURE.md`'s diagram drawing the same order.
//!
//! To add a crate, put its package name in its tier of [`LAYERS`] (or in a new tier
//! between two) and draw it in the diagram: left of `←` is lower, names on one line
//! without an arrow between them share a tier.

use std::fs;
use std::path::{Path, PathBuf};

/// The tiers of the workspace, lowest first, by package name: a crate may depend only on
/// crates in tiers before its own.
pub const LAYERS: &[&[&str]] = &[
    &["cdpr-model"],
    &["cdpr-tension", "cdpr-import"],
    &["cdpr-collide"],
    &["cdpr-plan"],
    &["cdpr-reconfig"],
    &["cdpr-workspace"],
    &["cdpr-scene"],
    &["cdpr-cli", "cdpr-py", "xtask", "cdpr-benches"],
];

/// A workspace member: its folder and its package name.
#[derive(Debug, Clone, PartialEq)]
pub struct Member {
    /// The folder holding its `Cargo.toml`.
    pub dir: PathBuf,
    /// `[package] name`.
    pub package: String,
}

/// The workspace's members, from the root manifest's `members` (a trailing `/*` stands
/// for every folder below with a `Cargo.toml`), sorted by folder.
pub fn members(root: &Path) -> Vec<Member> {
    let manifest = fs::read_to_string(root.join("Cargo.toml")).unwrap_or_default();
    let list = manifest
        .split_once("members")
        .and_then(|(_, rest)| rest.split_once('['))
        .and_then(|(_, rest)| rest.split_once(']'))
        .map_or("", |(list, _)| list);
    let mut dirs = Vec::new();
    for entry in list.split(',').map(|e| e.trim().trim_matches('"')) {
        if entry.is_empty() {
            continue;
        }
        if let Some(parent) = entry.strip_suffix("/*") {
            if let Ok(rd) = fs::read_dir(root.join(parent)) {
                dirs.extend(rd.filter_map(|e| e.ok()).map(|e| e.path()));
            }
        } else {
            dirs.push(root.join(entry));
        }
    }
    dirs.retain(|d| d.join("Cargo.toml").is_file());
    dirs.sort();
    dirs.into_iter()
        .map(|dir| {
            let text = fs::read_to_string(dir.join("Cargo.toml")).unwrap_or_default();
            let package = package_name(&text).unwrap_or_default();
            Member { dir, package }
        })
        .collect()
}

/// `name` in the `[package]` table.
fn package_name(manifest: &str) -> Option<String> {
    let mut section = "";
    for line in manifest.lines().map(str::trim) {
        if line.starts_with('[') {
            section = line;
        } else if section == "[package]" {
            if let Some((key, value)) = line.split_once('=') {
                if key.trim() == "name" {
                    return Some(value.trim().trim_matches('"').to_owned());
                }
            }
        }
    }
    None
}

/// Every dependency a manifest declares — in `[dependencies]`, `[dev-dependencies]`,
/// `[build-dependencies]`, their `[target.….…]` forms and `[dependencies.NAME]` tables —
/// as `(table, package)`, a `package = "…"` rename resolved.
pub fn dependencies(manifest: &str) -> Vec<(String, String)> {
    const KINDS: [&str; 3] = ["dependencies", "dev-dependencies", "build-dependencies"];
    let mut out = Vec::new();
    // The current table, whether it lists dependencies, and the one it is about when it is
    // a `[dependencies.NAME]` table.
    let (mut table, mut listing, mut single) = (String::new(), false, None::<usize>);
    for line in manifest.lines().map(str::trim) {
        if line.starts_with('[') {
            table = line
                .trim_matches(|c| c == '[' || c == ']')
                .trim()
                .to_owned();
            let parts: Vec<&str> = table.split('.').collect();
            let kind_at = parts.iter().rposition(|p| KINDS.contains(p));
            listing = kind_at == Some(parts.len() - 1);
            single = None;
            if let Some(k) = kind_at.filter(|&k| k + 2 == parts.len()) {
                out.push((parts[..=k].join("."), parts[k + 1].to_owned()));
                single = Some(out.len() - 1);
            }
            continue;
        }
        let Some((key, value)) = line.split_once('=') else {
            continue;
        };
        let key = key.trim().trim_matches('"');
        if let Some(i) = single {
            if key == "package" {
                out[i].1 = value.trim().trim_matches('"').to_owned();
            }
        } else if listing && !key.starts_with('#') {
            let name = key
                .split('.')
                .next()
                .unwrap_or(key)
                .trim()
                .trim_matches('"');
            let package = renamed(value).unwrap_or(name);
            out.push((table.clone(), package.to_owned()));
        }
    }
    out
}

/// The `package = "…"` of an inline table, if any.
fn renamed(value: &str) -> Option<&str> {
    let (_, rest) = value.split_once("package")?;
    let (_, rest) = rest.trim_start().strip_prefix('=')?.split_once('"')?;
    rest.split_once('"').map(|(name, _)| name)
}

/// The tier of `package` in `layers`.
fn tier(layers: &[&[&str]], package: &str) -> Option<usize> {
    layers.iter().position(|t| t.contains(&package))
}

/// Every workspace member is placed in [`LAYERS`], [`LAYERS`] names no crate that is not
/// a member, and every member depends only on members (or `cdpr-*` crates) in lower tiers.
pub fn layers_depend_only_downwards(root: &Path) -> Vec<String> {
    check_layering(root, LAYERS)
}

fn check_layering(root: &Path, layers: &[&[&str]]) -> Vec<String> {
    let members = members(root);
    let shown = |m: &Member| {
        m.dir
            .strip_prefix(root)
            .unwrap_or(&m.dir)
            .display()
            .to_string()
    };
    let mut problems = Vec::new();
    for name in layers.iter().flat_map(|t| t.iter()) {
        if !members.iter().any(|m| m.package == *name) {
            problems.push(format!(
                "the LAYERS of xtask/src/tidy/layers.rs names {name}, which is not a workspace member"
            ));
        }
    }
    for m in &members {
        let Some(own) = tier(layers, &m.package) else {
            problems.push(format!(
                "{} ({}) is not in the LAYERS of xtask/src/tidy/layers.rs: place it in the layering (and in docs/ARCHITECTURE.md's diagram)",
                shown(m),
                m.package
            ));
            continue;
        };
        let manifest = fs::read_to_string(m.dir.join("Cargo.toml")).unwrap_or_default();
        for (table, dep) in dependencies(&manifest) {
            let ours = members.iter().any(|o| o.package == dep) || dep.starts_with("cdpr-");
            match tier(layers, &dep) {
                Some(t) if t < own => {}
                Some(_) => problems.push(format!(
                    "{} ({}) depends on {dep} in [{table}], which is not in a lower tier of the LAYERS of xtask/src/tidy/layers.rs",
                    shown(m),
                    m.package
                )),
                None if ours => problems.push(format!(
                    "{} ({}) depends on {dep} in [{table}], which is not in the LAYERS of xtask/src/tidy/layers.rs",
                    shown(m),
                    m.package
                )),
                None => {}
            }
        }
    }
    problems
}

/// `docs/ARCHITECTURE.md`'s diagram (the first fenced block under `## Bird's-eye view`)
/// names every crate of [`LAYERS`] (by package or folder name), no other, and in their
/// order: on each line, a name right of a `←` is in a higher tier than the name before it,
/// right of a `→` in a lower one, and names with no arrow between them share a tier.
pub fn layers_match_the_diagram(root: &Path) -> Vec<String> {
    let doc = fs::read_to_string(root.join("docs/ARCHITECTURE.md")).unwrap_or_default();
    check_diagram(&doc, &members(root), LAYERS)
}

/// The lines of the first fenced block after `## Bird's-eye view`.
fn diagram(doc: &str) -> Option<Vec<&str>> {
    let (_, rest) = doc.split_once("## Bird's-eye view")?;
    let (_, rest) = rest.split_once("```")?;
    let (_, body) = rest.split_once('\n')?;
    let (block, _) = body.split_once("```")?;
    Some(block.lines().collect())
}

fn check_diagram(doc: &str, members: &[Member], layers: &[&[&str]]) -> Vec<String> {
    let Some(lines) = diagram(doc) else {
        return vec![
            "docs/ARCHITECTURE.md has no diagram (a ``` block) under ## Bird's-eye view".into(),
        ];
    };
    // A word of the diagram names a crate by its package or its folder name.
    let crate_named = |word: &str| -> Option<String> {
        members
            .iter()
            .find(|m| m.package == word || m.dir.file_name().is_some_and(|d| d == word))
            .map(|m| m.package.clone())
            .or_else(|| word.starts_with("cdpr-").then(|| word.to_owned()))
    };
    let mut problems = Vec::new();
    let mut drawn = Vec::new();
    for line in lines {
        // The last crate drawn on this line with its tier, and the arrow since.
        let mut previous: Option<(String, usize)> = None;
        let mut arrow = None;
        for token in tokens(line) {
            let word = match token {
                Token::Arrow(c) => {
                    arrow = Some(c);
                    continue;
                }
                Token::Word(w) => w,
            };
            let Some(package) = crate_named(word) else {
                continue;
            };
            drawn.push(package.clone());
            let Some(t) = tier(layers, &package) else {
                problems.push(format!(
                    "docs/ARCHITECTURE.md's diagram draws {package}, which is not in the LAYERS of xtask/src/tidy/layers.rs"
                ));
                (previous, arrow) = (None, None);
                continue;
            };
            if let Some((before, tb)) = &previous {
                let (holds, says) = match arrow {
                    Some('←') => (t > *tb, "below"),
                    Some(_) => (t < *tb, "above"),
                    None => (t == *tb, "in one tier with"),
                };
                if !holds {
                    problems.push(format!(
                        "docs/ARCHITECTURE.md's diagram draws {before} {says} {package}, but the LAYERS of xtask/src/tidy/layers.rs puts them in tiers {tb} and {t}"
                    ));
                }
            }
            (previous, arrow) = (Some((package, t)), None);
        }
    }
    for name in layers.iter().flat_map(|t| t.iter()) {
        if !drawn.iter().any(|d| d == name) {
            problems.push(format!(
                "docs/ARCHITECTURE.md's diagram does not draw {name}, which the LAYERS of xtask/src/tidy/layers.rs place"
            ));
        }
    }
    problems
}

/// A word (letters, digits, `-`, `_`) or an arrow of a diagram line.
#[derive(Debug, PartialEq)]
enum Token<'a> {
    Word(&'a str),
    Arrow(char),
}

/// The words and arrows (`←`, `→`) of `line`, in order.
fn tokens(line: &str) -> Vec<Token<'_>> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, c) in line.char_indices() {
        let in_word = c.is_alphanumeric() || c == '-' || c == '_';
        match (in_word, start) {
            (true, None) => start = Some(i),
            (false, Some(s)) => {
                out.push(Token::Word(&line[s..i]));
                start = None;
            }
            _ => {}
        }
        if c == '←' || c == '→' {
            out.push(Token::Arrow(c));
        }
    }
    if let Some(s) = start {
        out.push(Token::Word(&line[s..]));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tidy::tests::{assert_clean, write};

    #[test]
    fn layers_depend_only_on_layers_below() {
        assert_clean(layers_depend_only_downwards(&crate::tidy::repo_root()));
    }

    #[test]
    fn the_diagram_draws_the_layers() {
        assert_clean(layers_match_the_diagram(&crate::tidy::repo_root()));
    }

    #[test]
    fn every_member_is_placed_and_the_layers_cover_xtask_and_benches() {
        let members: Vec<String> = members(&crate::tidy::repo_root())
            .into_iter()
            .map(|m| m.package)
            .collect();
        for name in ["cdpr-model", "cdpr-cli", "xtask", "cdpr-benches"] {
            assert!(members.iter().any(|m| m == name), "{members:?}");
        }
        let placed = LAYERS.iter().map(|t| t.len()).sum::<usize>();
        assert_eq!(placed, members.len(), "{members:?}");
    }

    #[test]
    fn every_kind_of_dependency_is_read() {
        let manifest = r#"
[package]
name = "cdpr-x"

[dependencies]
cdpr-model.workspace = true
nalgebra = { version = "0.35", features = ["serde"] }
model = { package = "cdpr-tension", path = "../t" }

[dev-dependencies]
"cdpr-plan" = { path = "../p" }

[build-dependencies]
cdpr-reconfig = "0.1"

[target.'cfg(unix)'.dependencies]
cdpr-collide.workspace = true

[dependencies.renamed]
path = "../c"
package = "cdpr-cli"

[lints]
workspace = true
"#;
        let found = dependencies(manifest);
        let expected = [
            ("dependencies", "cdpr-model"),
            ("dependencies", "nalgebra"),
            ("dependencies", "cdpr-tension"),
            ("dev-dependencies", "cdpr-plan"),
            ("build-dependencies", "cdpr-reconfig"),
            ("target.'cfg(unix)'.dependencies", "cdpr-collide"),
            ("dependencies", "cdpr-cli"),
        ];
        let got: Vec<(&str, &str)> = found
            .iter()
            .map(|(t, p)| (t.as_str(), p.as_str()))
            .collect();
        assert_eq!(got, expected);
        assert_eq!(package_name(manifest).as_deref(), Some("cdpr-x"));
    }

    /// A scratch workspace: `crates/cdpr-{low,high,new}`, `tools/xtask` and `benches`.
    fn workspace(name: &str, manifests: &[(&str, &str)]) -> PathBuf {
        let root = crate::tidy::scratch_dir(&format!("layers-{name}"));
        write(
            &root,
            "Cargo.toml",
            "[workspace]\nmembers = [\n  \"crates/*\",\n  \"tools/xtask\", \"benches\"]\n",
        );
        for (dir, deps) in manifests {
            let package = match *dir {
                "benches" => "cdpr-benches".to_owned(),
                d => d.rsplit('/').next().unwrap_or(d).to_owned(),
            };
            let text = format!("[package]\nname = \"{package}\"\n\n{deps}\n");
            write(&root, &format!("{dir}/Cargo.toml"), &text);
        }
        root
    }

    /// One problem per expected phrase, in order, each saying it.
    fn assert_says(problems: &[String], expected: &[&str]) {
        assert_eq!(problems.len(), expected.len(), "{problems:#?}");
        for (p, e) in problems.iter().zip(expected) {
            assert!(p.contains(e), "{p}\n  does not say\n{e}");
        }
    }

    const TIERS: &[&[&str]] = &[&["cdpr-low"], &["cdpr-high"], &["xtask", "cdpr-benches"]];

    #[test]
    fn the_layering_check_sees_upward_and_sideways_dependencies() {
        let good = workspace(
            "good",
            &[
                ("crates/cdpr-low", "[dependencies]\nserde = \"1\""),
                (
                    "crates/cdpr-high",
                    "[dependencies]\ncdpr-low.workspace = true",
                ),
                (
                    "tools/xtask",
                    "[dependencies]\ncdpr-high = { path = \"..\" }",
                ),
                ("benches", "[dev-dependencies]\ncdpr-low.workspace = true"),
            ],
        );
        assert_clean(check_layering(&good, TIERS));
        fs::remove_dir_all(&good).ok();

        let bad = workspace(
            "bad",
            &[
                (
                    "crates/cdpr-low",
                    "[dev-dependencies]\ncdpr-high.workspace = true",
                ),
                (
                    "crates/cdpr-high",
                    "[build-dependencies]\nup = { package = \"cdpr-benches\" }",
                ),
                (
                    "crates/cdpr-new",
                    "[dependencies]\ncdpr-low.workspace = true",
                ),
                (
                    "tools/xtask",
                    "[dependencies]\ncdpr-benches = { path = \"../../benches\" }",
                ),
                ("benches", "[dependencies]\ncdpr-ghost = \"0.1\""),
            ],
        );
        let tiers: &[&[&str]] = &[
            &["cdpr-low"],
            &["cdpr-high"],
            &["xtask", "cdpr-benches", "cdpr-gone"],
        ];
        let problems = check_layering(&bad, tiers);
        fs::remove_dir_all(&bad).ok();
        let expected = [
            "names cdpr-gone, which is not a workspace member",
            "benches (cdpr-benches) depends on cdpr-ghost in [dependencies], which is not in the LAYERS",
            "crates/cdpr-high (cdpr-high) depends on cdpr-benches in [build-dependencies], which is not in a lower tier",
            "crates/cdpr-low (cdpr-low) depends on cdpr-high in [dev-dependencies], which is not in a lower tier",
            "crates/cdpr-new (cdpr-new) is not in the LAYERS",
            "tools/xtask (xtask) depends on cdpr-benches in [dependencies], which is not in a lower tier",
        ];
        assert_says(&problems, &expected);
    }

    #[test]
    fn the_diagram_check_sees_a_wrong_order_and_a_missing_crate() {
        let members: Vec<Member> = [
            ("crates/cdpr-low", "cdpr-low"),
            ("crates/cdpr-high", "cdpr-high"),
            ("tools/xtask", "xtask"),
            ("benches", "cdpr-benches"),
        ]
        .iter()
        .map(|(d, p)| Member {
            dir: PathBuf::from(d),
            package: (*p).to_owned(),
        })
        .collect();
        let doc = |body: &str| {
            format!(
                "# A\n\n## Bird's-eye view\n\n```\n{body}\n```\n\n## Next\n\n```\ncdpr-ghost\n```\n"
            )
        };
        let good = doc("cdpr-low  ←  cdpr-high\n  geometry     plans\n     ↑\nxtask, benches");
        assert_clean(check_diagram(&good, &members, TIERS));
        // Reversed arrows read the same order.
        assert_clean(check_diagram(
            &doc("cdpr-high → cdpr-low\nbenches xtask"),
            &members,
            TIERS,
        ));

        let problems = check_diagram(
            &doc("cdpr-high ← cdpr-low, cdpr-ghost\nxtask ← benches"),
            &members,
            TIERS,
        );
        let expected = [
            "draws cdpr-high below cdpr-low, but the LAYERS of xtask/src/tidy/layers.rs puts them in tiers 1 and 0",
            "draws cdpr-ghost, which is not in the LAYERS",
            "draws xtask below cdpr-benches, but the LAYERS of xtask/src/tidy/layers.rs puts them in tiers 2 and 2",
        ];
        assert_says(&problems, &expected);
        let missing = check_diagram(&doc("cdpr-low ← cdpr-high, xtask"), &members, TIERS);
        assert_eq!(missing.len(), 2, "{missing:#?}");
        assert!(
            missing[0].contains("draws cdpr-high in one tier with xtask"),
            "{missing:#?}"
        );
        assert!(
            missing[1].contains("does not draw cdpr-benches"),
            "{missing:#?}"
        );
        assert_eq!(check_diagram("# no diagram", &members, TIERS).len(), 1);
    }
}
