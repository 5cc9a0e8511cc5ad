//! `cargo xtask TASK`: the repository's own tasks, wired by `.cargo/config.toml`.
//!
//! - `tidy`: the repository checks of [`tidy`] (also run as tests by `cargo test`);
//! - `schema`: writes `docs/scene.schema.json` from the scene types (tidy checks it);
//! - `fuzz [--parse N] [--analysis N] [--plan N] [--seed S]`: the fuzz harness ([`fuzz`]);
//! - `reproduce [--quick] [--out DIR]`: the papers' figures and claims ([`reproduce`]);
//! - `bench [--quick]`: criterion benchmarks beside the peer tools ([`mod@bench`]).

mod bench;
mod bench_native;
mod claims;
mod figure;
mod fuzz;
mod measure;
mod reproduce;
mod s1;
mod s2;
mod s3;
mod tidy;
mod walk_check;
mod workspace;

use std::process::ExitCode;

const USAGE: &str = "usage: cargo xtask <task>

tasks:
  tidy                          check the architecture doc, crate docs and lints
  schema                        write docs/scene.schema.json from the scene types
  fuzz [--parse N] [--analysis N] [--plan N] [--seed S]
                                mutate the fixtures, run every entry point, count findings
  reproduce [--quick] [--out D] [--force]
                                regenerate the papers' figures and check their claims
  bench [--quick]               criterion benchmarks and the peers, one table";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let root = tidy::repo_root();
    match args.first().map(String::as_str) {
        Some("tidy") => {
            let problems = tidy::check_all(&root);
            for p in &problems {
                eprintln!("tidy: {p}");
            }
            if problems.is_empty() {
                println!("tidy: ok");
                ExitCode::SUCCESS
            } else {
                ExitCode::FAILURE
            }
        }
        Some("schema") => match tidy::write_scene_schema(&root) {
            Ok(()) => {
                println!("schema: wrote docs/scene.schema.json");
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("schema: cannot write docs/scene.schema.json: {e}");
                ExitCode::FAILURE
            }
        },
        Some("fuzz") => match fuzz::run(&root, &args[1..]) {
            Ok(true) => ExitCode::SUCCESS,
            Ok(false) => ExitCode::FAILURE,
            Err(e) => {
                eprintln!("fuzz: {e:#}");
                ExitCode::from(2)
            }
        },
        Some("bench") => match bench::run(&root, &args[1..]) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("bench: {e:#}");
                ExitCode::from(2)
            }
        },
        Some("reproduce") => {
            let run = reproduce::Options::parse(&args[1..], &root)
                .and_then(|opts| reproduce::run(&root, &opts).map(|c| (c, opts)));
            match run {
                Ok((claims, opts)) => {
                    for c in &claims {
                        let verdict = match (c.fails(), c.holds) {
                            (true, _) => "FAIL",
                            (false, claims::Verdict::Holds) => "holds",
                            (false, claims::Verdict::DoesNotHold) => "no",
                            (false, claims::Verdict::NotReproducible) => "n/a",
                        };
                        println!(
                            "{verdict:<5} {:<36} paper {} | ours {} | {}",
                            c.id,
                            claims::value_text(&c.paper_value),
                            claims::value_text(&c.ours_value),
                            c.comparison.text()
                        );
                    }
                    let failed = claims.iter().filter(|c| c.fails()).count();
                    println!(
                        "{} claims, {} failed; report in {}",
                        claims.len(),
                        failed,
                        opts.out.join("report.md").display()
                    );
                    if failed == 0 {
                        ExitCode::SUCCESS
                    } else {
                        ExitCode::FAILURE
                    }
                }
                Err(e) => {
                    eprintln!("reproduce: {e:#}");
                    ExitCode::from(2)
                }
            }
        }
        _ => {
            eprintln!("{USAGE}");
            ExitCode::from(2)
        }
    }
}
