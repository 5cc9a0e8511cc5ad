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
}

impl Options {
    /// Parses `--quick` and `--out DIR`.
    pub fn parse(args: &[String], root: &Path) -> Result<Self> {
        let mut opts = Options {
            quick: false,
            out: root.join("target/reproduce"),
        };
        let mut it = args.iter();
        while let Some(a) = it.next() {
            match a.as_str() {
                "--quick" => opts.quick = true,
                "--out" => opts.out = PathBuf::from(it.next().context("--out needs a folder")?),
                other => {
                    bail!("reproduce: unknown argument `{other}` (expected --quick, --out DIR)")
                }
            }
        }
        Ok(opts)
    }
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

/// Runs every scenario; returns the claims.
pub fn run(root: &Path, opts: &Options) -> Result<Vec<Claim>> {
    std::fs::create_dir_all(&opts.out).with_context(|| opts.out.display().to_string())?;
    let fixtures = root.join("fixtures");
    let bar = progress(7);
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
    let tables = serde_json::json!({
        "s1_paper": paper.tables,
        "s1_moved": moved.tables,
        "s1_story": story.tables,
        "s2": s2.tables,
        "s3": s3.tables,
    });
    for part in [
        paper.claims,
        moved.claims,
        story.claims,
        s2.claims,
        s3.claims,
    ] {
        claims.extend(part);
    }
    for part in [
        paper.figures,
        moved.figures,
        story.figures,
        s2.figures,
        s3.figures,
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
