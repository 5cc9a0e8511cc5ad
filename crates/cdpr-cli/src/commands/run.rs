//! `cdpr run SCENE`: the whole pipeline — plan, shortcut, discretise, walk the path and
//! reconfigure the anchors where the trigger fires (docs/conventions.md, "Reconfiguration", §7).

use super::{Failure, Output, SceneArg, load_scene};
use anyhow::anyhow;
use cdpr_plan::to_arrays;
use cdpr_reconfig::walk::HORIZON;
use cdpr_reconfig::{Mode, ReconfigError, RunError, run_scene};
use serde_json::json;

/// How anchors are chosen when the trigger fires.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ModeArg {
    /// P1: the best Σt/‖K‖ for the segment that triggered.
    Paper,
    /// Anchors valid for as many following segments as possible (up to --horizon).
    LookAhead,
}

/// Arguments of `cdpr run`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    scene: SceneArg,
    /// Reconfiguration mode.
    #[arg(long, value_enum, default_value = "paper")]
    mode: ModeArg,
    /// Look-ahead horizon in segments, 1 to 100000 (`cdpr_reconfig::walk::HORIZON`).
    #[arg(
        long,
        default_value_t = 40,
        value_parser = clap::value_parser!(u64)
            .range(*HORIZON.start() as u64..=*HORIZON.end() as u64),
        allow_hyphen_values = true
    )]
    horizon: u64,
    /// The planner (default: the scene's `planner.algorithm`).
    #[arg(long, value_enum)]
    planner: Option<super::plan::PlannerArg>,
    /// The planner's RNG seed, 0 to 2^64 - 1 (default: the scene's `planner.seed`).
    #[arg(long, allow_hyphen_values = true)]
    seed: Option<u64>,
    #[command(flatten)]
    time_limit: super::time_limit::TimeLimitArg,
}

/// Runs `cdpr run`.
pub fn run(args: &Args) -> Result<Output, Failure> {
    let scene = load_scene(&args.scene.scene)?;
    let fingerprint = super::fingerprint::scene_fingerprint(&scene);
    let file = args.scene.scene.display();
    let mode = match args.mode {
        ModeArg::Paper => Mode::Paper,
        ModeArg::LookAhead => Mode::LookAhead {
            horizon: args.horizon as usize,
        },
    };
    let mut planner = scene.planner_settings();
    super::plan::PlannerArg::override_settings(args.planner, &mut planner, args.seed);
    planner.time_limit = args.time_limit.resolve(planner.time_limit);
    super::time_limit::start_watchdog(planner.time_limit, "run");
    let reconfig = scene.reconfig_settings();
    let unused = super::unused::for_run(&args.scene.scene, &planner, &reconfig)?;
    let run = match run_scene(&scene.scene, &planner, &reconfig, mode) {
        Ok(run) => run,
        Err(RunError::Reconfig(ReconfigError::TimeLimit {
            limit,
            segment,
            segments,
        })) => {
            let reason = format!(
                "run: time limit of {limit} s reached at segment {segment} of {segments} (--time-limit, planner.time_limit)"
            );
            return Err(Failure::NoSolution {
                json: json!({ "status": "time_limit", "reason": reason }),
                reason,
            });
        }
        Err(e) if e.is_no_solution() => {
            let failure = match &e {
                RunError::Reconfig(ReconfigError::Unsolvable(u)) => json!({
                    "segment": u.segment,
                    "from": u.from.to_array(),
                    "to": u.to.to_array(),
                    "violated": u.violated,
                    "reachable": u.reachable,
                }),
                _ => json!({}),
            };
            let status = match &e {
                RunError::NoPath { .. } => "no_path",
                _ => "no_anchors",
            };
            return Err(Failure::NoSolution {
                reason: e.to_string(),
                json: json!({ "status": status, "reason": e.to_string(), "failure": failure }),
            });
        }
        Err(e) => return Err(Failure::BadInput(anyhow!("{file}: {e}"))),
    };
    let walk = &run.walk;
    let json = json!({
        "status": "ok",
        "mode": mode,
        "raw_path": run.plan.raw_path.as_ref().map(to_arrays),
        "path": run.plan.path.as_ref().map(to_arrays),
        "points": run.points.iter().map(|p| p.to_array()).collect::<Vec<_>>(),
        "reconfigurations": walk.reconfigurations,
        "final_anchors": walk.final_anchors,
        "segments": walk.segments,
        "unused_settings": unused.json(),
        "scene_fingerprint": fingerprint,
    });
    let json = super::absent_if_null(json, &["raw_path", "path"]);
    let mut human = format!(
        "{file}: ok\n  path: {} waypoints after shortcutting, {} points\n  reconfigurations: {} ({:?} mode)\n",
        run.plan.path.as_ref().map_or(0, |p| p.len()),
        run.points.len(),
        walk.reconfigurations,
        args.mode
    );
    for s in walk.segments.iter().filter(|s| s.reconfigured) {
        human.push_str(&format!("  before segment {}: anchors moved to", s.index));
        for a in &s.anchors {
            human.push_str(&format!(" ({:.3}, {:.3}, {:.3})", a[0], a[1], a[2]));
        }
        human.push('\n');
    }
    let min_cable = walk
        .segments
        .iter()
        .flat_map(|s| s.cable_clearance.iter().copied())
        .fold(f64::INFINITY, f64::min);
    let min_platform = walk
        .segments
        .iter()
        .map(|s| s.platform_clearance)
        .fold(f64::INFINITY, f64::min);
    let shown = |d: f64| {
        if d == f64::INFINITY {
            "unbounded".to_owned()
        } else {
            format!("{d:.4} m")
        }
    };
    human.push_str(&format!(
        "  least clearance: platform {}, cables {}\n",
        shown(min_platform),
        shown(min_cable)
    ));
    Ok(Output { json, human })
}
