//! `cdpr`: the command-line face of the cdpr library.
//!
//! Every subcommand reads a scene file (`import` writes one from another tool's model),
//! prints a human summary, and with `--json` one JSON object on stdout instead. Exit status: 0 on success, 1 when the task has no solution
//! (the reason on stderr and in the JSON `status`), 2 for bad input (the file, the JSON
//! path or argument, and what is wrong).

mod commands;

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
    let result = match cli.command {
        Command::Check(args) => commands::check::run(&args),
        Command::Wrench(args) => commands::wrench::run(&args),
        Command::Stiffness(args) => commands::stiffness::run(&args),
        Command::Tension(args) => commands::tension::run(&args),
        Command::Clearance(args) => commands::clearance::run(&args),
        Command::Plan(args) => commands::plan::run(&args),
        Command::Run(args) => commands::run::run(&args),
        Command::Import(args) => commands::import::run(&args),
        Command::View(args) => commands::view::run(&args),
        Command::Workspace(args) => commands::workspace::run(&args),
        Command::Batch(args) => return commands::batch::run(&args),
    };
    finish(result, cli.json)
}

/// Prints the outcome and maps it to the exit status 0, 1 or 2.
fn finish(result: Result<Output, Failure>, json: bool) -> ExitCode {
    match result {
        Ok(output) => {
            if json {
                println!("{}", output.json);
            } else {
                print!("{}", output.human);
            }
            ExitCode::SUCCESS
        }
        Err(Failure::NoSolution { reason, json: body }) => {
            eprintln!("no solution: {reason}");
            if json {
                println!("{body}");
            }
            ExitCode::from(1)
        }
        Err(Failure::BadInput(error)) => {
            eprintln!("error: {error:#}");
            if json {
                let body =
                    serde_json::json!({ "status": "bad_input", "error": format!("{error:#}") });
                println!("{body}");
            }
            ExitCode::from(2)
        }
    }
}
