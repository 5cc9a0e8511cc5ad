//! `cargo xtask TASK`: the repository's own tasks, wired by `.cargo/config.toml`.
//!
//! - `tidy`: the repository checks of [`tidy`] (also run as tests by `cargo test`).

mod tidy;

use std::process::ExitCode;

fn main() -> ExitCode {
    let task = std::env::args().nth(1);
    match task.as_deref() {
        Some("tidy") => {
            let problems = tidy::check_all(&tidy::repo_root());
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
        _ => {
            eprintln!(
                "usage: cargo xtask <task>\n\ntasks:\n  tidy   check the architecture doc, crate docs and lints"
            );
            ExitCode::from(2)
        }
    }
}
