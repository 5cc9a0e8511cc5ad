//! `cdpr`: the command-line face of the cdpr library.
//!
//! Every subcommand reads a scene file (`import` writes one from another tool's model),
//! prints a human summary, and with `--json` one JSON object on stdout instead. Exit status: 0 on success, 1 when the task has no solution
//! (the reason on stderr and in the JSON `status`), 2 for bad input (the file, the JSON
//! path or argument, and what is wrong), 3 when the output could not be written (stdout
//! closed or full: nothing more is said). No output contains NaN, ±inf or `null`: a
//! result that is not finite ends with exit 1 and status `non_finite` instead.

mod commands;
mod output;
mod units;

use clap::{Parser, Subcommand};
use commands::{Failure, Output};
use std::process::ExitCode;

/// Cable-driven parallel robots: model, tensions, collisions, planning, reconfiguration.
#[derive(Debug, Parser)]
#[command(name = "cdpr", version, about, long_about = None)]
struct Cli {
    /// Print one JSON object on stdout instead of a human summary.
    #[arg(long, global = true)]
    json: bool,
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Validate a scene file and summarise the robot.
    Check(commands::check::Args),
    /// The wrench matrix J, cable lengths and unit vectors at a pose.
    Wrench(commands::wrench::Args),
    /// The stiffness K = K1 + K2 at a pose under given tensions.
    Stiffness(commands::stiffness::Args),
    /// The tension distribution: t_p, null-space basis, interval or polygon, chosen tensions.
    Tension(commands::tension::Args),
    /// Signed distances of the platform and each cable to the nearest obstacle (swept with --to).
    Clearance(commands::clearance::Args),
    /// Forward kinematics: the pose at which the cables have the given lengths.
    Forward(commands::forward::Args),
    /// Plan the scene's task: RRT*-APF or RRT*, shortcut, least clearance.
    Plan(commands::plan::Args),
    /// Plan, discretise, walk the path and reconfigure the anchors where needed.
    Run(commands::run::Args),
    /// Import another tool's robot model as a scene file (CASPR's XML).
    Import(commands::import::Args),
    /// Write one self-contained HTML page showing the robot, cables, path and reconfigurations in 3-D.
    View(commands::view::Args),
    /// One JSON line per input pose line (JSONL): J, tensions, stiffness, clearance.
    Batch(commands::batch::Args),
    /// A workspace map: feasible fraction, ray-bisected volume, per-pose verdicts and margins.
    Workspace(commands::workspace::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let _ = commands::time_limit::JSON.set(cli.json);
    let result = match cli.command {
        Command::Check(args) => commands::check::run(&args),
        Command::Wrench(args) => commands::wrench::run(&args),
        Command::Stiffness(args) => commands::stiffness::run(&args),
        Command::Tension(args) => commands::tension::run(&args),
        Command::Clearance(args) => commands::clearance::run(&args),
        Command::Forward(args) => commands::forward::run(&args),
        Command::Plan(args) => commands::plan::run(&args),
        Command::Run(args) => commands::run::run(&args),
        Command::Import(args) => commands::import::run(&args),
        Command::View(args) => commands::view::run(&args),
        Command::Workspace(args) => commands::workspace::run(&args),
        Command::Batch(args) => return commands::batch::run(&args),
    };
    finish(result, cli.json)
}

/// Prints the outcome and maps it to the exit status 0, 1, 2 or 3.
fn finish(result: Result<Output, Failure>, json: bool) -> ExitCode {
    let result = result.and_then(refuse_non_finite);
    let (stdout, stderr, code) = match result {
        Ok(mut output) => {
            let text = if json {
                units::annotate(&mut output.json);
                format!("{}\n", output.json)
            } else {
                output.human
            };
            (text, String::new(), 0)
        }
        Err(Failure::NoSolution { reason, json: body }) => {
            let mut body = match output::first_null(&body) {
                None => body,
                Some(_) => serde_json::json!({ "status": "no_solution", "reason": reason }),
            };
            let text = if json {
                units::annotate(&mut body);
                format!("{body}\n")
            } else {
                String::new()
            };
            (text, format!("no solution: {reason}\n"), 1)
        }
        Err(Failure::BadInput(error)) => {
            let message = format!("{error:#}");
            let text = if json {
                let mut body = serde_json::json!({ "status": "bad_input", "error": message });
                units::annotate(&mut body);
                format!("{body}\n")
            } else {
                String::new()
            };
            (text, format!("error: {message}\n"), 2)
        }
    };
    output::write_stderr(&stderr);
    match output::write_stdout(&stdout) {
        Ok(()) => ExitCode::from(code),
        Err(_) => ExitCode::from(3),
    }
}

/// A result with a non-finite number (or a stray `null`) in its JSON becomes exit 1.
fn refuse_non_finite(output: Output) -> Result<Output, Failure> {
    match output::first_null(&output.json) {
        None => Ok(output),
        Some(path) => {
            let reason = format!("the result is not finite ({path})");
            Err(Failure::NoSolution {
                json: serde_json::json!({ "status": "non_finite", "reason": reason }),
                reason,
            })
        }
    }
}
