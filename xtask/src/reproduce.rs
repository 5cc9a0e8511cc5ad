//! `cargo xtask reproduce [--quick] [--out DIR]`: runs the papers' scenarios end to end
//! (the S1 finding, docs/conventions.md) and S3's taut path (issue 5), writes the figures, `report.md` and `report.json` into `target/reproduce/`
//! (or `DIR`), and fails when a claim that should hold does not.

use crate::claims::{Claim, write_reports};
use crate::figure::texts_outside_view_box;
use crate::{s1, s2, s3};
use anyhow::{Context, Result, bail};
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

/// What one scenario produced.
#[derive(Debug)]
pub struct Output {
    /// Claims rows.
    pub claims: Vec<Claim>,
    /// Figure file names (relative to the output folder).
    pub figures: Vec<String>,
    /// Numbers for `report.json`.
    pub tables: serde_json::Value,
}

/// Options of `reproduce`.
#[derive(Debug)]
pub struct Options {
    /// Coarser grids and smaller budgets (CI).
    pub quick: bool,
    /// Output folder.
    pub out: PathBuf,
    /// Replace an `--out` folder that holds something other than an earlier output.
    pub force: bool,
}

impl Options {
    /// Parses `--quick`, `--out DIR` and `--force`. Publishing replaces the output folder
    /// whole, so an `--out` whose replacement would delete other files is refused: empty,
    /// a file, the current folder or one above it, or a non-empty folder that is no
    /// earlier output (has no `report.json`) unless `--force`.
    pub fn parse(args: &[String], root: &Path) -> Result<Self> {
        let mut opts = Options {
            quick: false,
            out: root.join("target/reproduce"),
            force: false,
        };
        let mut it = args.iter();
        while let Some(a) = it.next() {
            match a.as_str() {
                "--quick" => opts.quick = true,
                "--force" => opts.force = true,
                "--out" => {
                    let dir = it.next().context("--out needs a folder")?;
                    if dir.trim().is_empty() {
                        bail!("--out: an empty folder name would write into the current folder");
                    }
                    opts.out = PathBuf::from(dir);
                }
                other => {
                    bail!(
                        "reproduce: unknown argument `{other}` (expected --quick, --out DIR, --force)"
                    )
                }
            }
        }
        refuse_unsafe_out(&opts.out, opts.force)?;
        Ok(opts)
    }
}

/// Fails when replacing `out` whole would delete what is not an earlier output
/// ([`Options::parse`]); messages name the full path.
fn refuse_unsafe_out(out: &Path, force: bool) -> Result<()> {
    let full = std::fs::canonicalize(out)
        .or_else(|_| std::path::absolute(out))
        .unwrap_or_else(|_| out.to_owned());
    if !out.exists() {
        return Ok(());
    }
    if !out.is_dir() {
        bail!("--out: {} exists and is not a folder", full.display());
    }
    let here = std::env::current_dir().and_then(std::fs::canonicalize)?;
    if here.starts_with(&full) {
        bail!(
            "--out: {} is the current folder or holds it; the output replaces its folder whole, so give a folder of its own",
            full.display()
        );
    }
    let empty = std::fs::read_dir(out)
        .with_context(|| full.display().to_string())?
        .next()
        .is_none();
    if !empty && !out.join("report.json").exists() && !force {
        bail!(
            "--out: {} holds files and no earlier output (no report.json); the output replaces the folder whole — give --force to replace it anyway",
            full.display()
        );
    }
    Ok(())
}

/// A progress bar on a terminal, nothing otherwise.
fn progress(steps: u64) -> ProgressBar {
    if std::io::stdout().is_terminal() {
        let bar = ProgressBar::new(steps);
        if let Ok(style) = ProgressStyle::with_template("{bar:30} {pos}/{len} {msg}") {
            bar.set_style(style);
        }
        bar
    } else {
        ProgressBar::hidden()
    }
}

/// Runs every scenario into a staging folder next to `--out` and, when all went well,
/// moves it into place in one rename (a failure part-way leaves the old output whole and
/// no mix of new and old files); returns the claims.
pub fn run(root: &Path, opts: &Options) -> Result<Vec<Claim>> {
    let out = std::path::absolute(&opts.out).with_context(|| opts.out.display().to_string())?;
    let staging = sibling(&out, "staging");
    if staging.exists() {
        std::fs::remove_dir_all(&staging).with_context(|| staging.display().to_string())?;
    }
    let staged = Options {
        quick: opts.quick,
        out: staging.clone(),
        force: opts.force,
    };
    match run_into(root, &staged) {
        Ok(claims) => {
            publish(&staging, &out)?;
            Ok(claims)
        }
        Err(e) => {
            let _ = std::fs::remove_dir_all(&staging);
            Err(e)
        }
    }
}

/// `dir` with a suffix, in the same parent folder (so a rename does not cross devices).
fn sibling(dir: &Path, what: &str) -> PathBuf {
    let name = dir
        .file_name()
        .map_or_else(|| "reproduce".into(), |n| n.to_string_lossy().into_owned());
    dir.with_file_name(format!(".{name}.{what}-{}", std::process::id()))
}

/// Replaces `out` by `staging`: the old folder is moved aside, the new one renamed into
/// place, the old one removed.
fn publish(staging: &Path, out: &Path) -> Result<()> {
    let old = sibling(out, "old");
    if out.exists() {
        std::fs::rename(out, &old)
            .with_context(|| format!("moving {} to {}", out.display(), old.display()))?;
    }
    std::fs::rename(staging, out)
        .with_context(|| format!("moving {} to {}", staging.display(), out.display()))?;
    if old.exists() {
        std::fs::remove_dir_all(&old).with_context(|| old.display().to_string())?;
    }
    Ok(())
}

/// Runs every scenario, writing into `opts.out`.
fn run_into(root: &Path, opts: &Options) -> Result<Vec<Claim>> {
    std::fs::create_dir_all(&opts.out).with_context(|| opts.out.display().to_string())?;
    let fixtures = root.join("fixtures");
    let bar = progress(8);
    let tick = |msg: &str| {
        bar.set_message(msg.to_string());
        bar.inc(1);
    };
    let mut claims = Vec::new();
    let mut figures = Vec::new();
    tick("S1 as printed");
    let paper = s1::run(
        &fixtures,
        "s1_paper.json",
        "paper",
        "S1 — [P1] as printed",
        &opts.out,
        opts.quick,
    )?;
    tick("S1 with the moved goal");
    let moved = s1::run(
        &fixtures,
        "s1_reconfigurable.json",
        "moved",
        "S1 — moved goal",
        &opts.out,
        opts.quick,
    )?;
    tick("S1 story variant");
    let story = s1::run(
        &fixtures,
        "s1_story.json",
        "story",
        "S1 — story variant (s1_story.json)",
        &opts.out,
        opts.quick,
    )?;
    let s2 = s2::run(&fixtures, &opts.out, opts.quick, &tick)?;
    tick("S3 pulled taut");
    let s3 = s3::run(&fixtures, &opts.out, opts.quick)?;
    tick("workspace volumes");
    let ws = crate::workspace::run(&fixtures, &opts.out, opts.quick)?;
    let tables = serde_json::json!({
        "s1_paper": paper.tables,
        "s1_moved": moved.tables,
        "s1_story": story.tables,
        "s2": s2.tables,
        "s3": s3.tables,
        "workspace": ws.tables,
    });
    for part in [
        paper.claims,
        moved.claims,
        story.claims,
        s2.claims,
        s3.claims,
        ws.claims,
    ] {
        claims.extend(part);
    }
    for part in [
        paper.figures,
        moved.figures,
        story.figures,
        s2.figures,
        s3.figures,
        ws.figures,
    ] {
        figures.extend(part);
    }
    bar.finish_and_clear();
    write_reports(&opts.out, &claims, &figures, tables)?;
    let clipped: Vec<String> = figures
        .iter()
        .flat_map(|f| {
            let svg = std::fs::read_to_string(opts.out.join(f)).unwrap_or_default();
            texts_outside_view_box(&svg)
                .into_iter()
                .map(move |p| format!("{f}: {p}"))
        })
        .collect();
    if !clipped.is_empty() {
        bail!("text cut off in the figures:\n{}", clipped.join("\n"));
    }
    Ok(claims)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(args: &[&str]) -> Result<Options> {
        let args: Vec<String> = args.iter().map(|s| s.to_string()).collect();
        Options::parse(&args, Path::new("/repo"))
    }

    #[test]
    fn an_empty_or_file_out_is_refused() {
        // Old main: `--out ""` wrote 26 files into the current folder.
        let e = parse(&["--out", ""]).unwrap_err();
        assert!(e.to_string().contains("--out"), "{e}");
        let file = std::env::temp_dir().join(format!("xtask-out-file-{}", std::process::id()));
        std::fs::write(&file, "x").unwrap();
        let e = parse(&["--out", file.to_str().unwrap()]).unwrap_err();
        assert!(e.to_string().contains(file.to_str().unwrap()), "{e}");
        std::fs::remove_file(&file).unwrap();
        assert_eq!(parse(&["--out", "x/y"]).unwrap().out, PathBuf::from("x/y"));
    }

    #[test]
    fn an_out_whose_replacement_would_delete_other_files_is_refused() {
        // Publishing replaces the folder whole: `--out .` would delete the current folder.
        let here = std::env::current_dir().unwrap().canonicalize().unwrap();
        for dir in [".", "..", "/"] {
            let e = parse(&["--out", dir, "--force"]).unwrap_err().to_string();
            assert!(e.contains("current folder"), "{dir}: {e}");
        }
        let e = parse(&["--out", "."]).unwrap_err().to_string();
        assert!(e.contains(here.to_str().unwrap()), "{e}");
        // A folder with other files: refused without --force, named in full.
        let base = std::env::temp_dir().join(format!("xtask-out-busy-{}", std::process::id()));
        std::fs::create_dir_all(&base).unwrap();
        std::fs::write(base.join("notes.txt"), "mine").unwrap();
        let e = parse(&["--out", base.to_str().unwrap()])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("--force") && e.contains(base.to_str().unwrap()),
            "{e}"
        );
        assert!(
            parse(&["--out", base.to_str().unwrap(), "--force"])
                .unwrap()
                .force
        );
        // An earlier output is replaced without asking.
        std::fs::write(base.join("report.json"), "{}").unwrap();
        assert!(!parse(&["--out", base.to_str().unwrap()]).unwrap().force);
        std::fs::remove_dir_all(&base).unwrap();
    }

    #[test]
    fn publishing_replaces_the_old_output_whole() {
        let base = std::env::temp_dir().join(format!("xtask-publish-{}", std::process::id()));
        let out = base.join("out");
        std::fs::create_dir_all(&out).unwrap();
        std::fs::write(out.join("stale.svg"), "old").unwrap();
        let staging = sibling(&out, "staging");
        std::fs::create_dir_all(&staging).unwrap();
        std::fs::write(staging.join("report.md"), "new").unwrap();
        publish(&staging, &out).unwrap();
        assert!(!out.join("stale.svg").exists());
        assert_eq!(
            std::fs::read_to_string(out.join("report.md")).unwrap(),
            "new"
        );
        assert!(!staging.exists() && !sibling(&out, "old").exists());
        std::fs::remove_dir_all(&base).unwrap();
    }
}
