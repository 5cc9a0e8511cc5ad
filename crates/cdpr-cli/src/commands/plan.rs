//! `cdpr plan SCENE [--planner rrt-star-apf|rrt-star|rrt-connect] [--seed N] [--shortcut
//! greedy|taut] [--cables [--static-feasibility]]`: plan the scene's task with RRT*-APF,
//! the RRT* baseline or RRT-Connect (the names and the list are `cdpr_plan`'s
//! [`PlannerAlgorithm::ALL`]), shorten the path (\[P1\]'s greedy shortcut, or pulled taut), and report it
//! (docs/conventions.md, "Path planning", §7). With `--cables` (or the scene's
//! `reconfig.cable_aware_planning`) every state and motion also keeps each cable's swept
//! triangle `reconfig.d_min + reconfig.cable_slack` from the obstacles (its fixed anchor,
//! or some anchor of its reach box), and with `--static-feasibility` the tensions
//! feasible along the path.

use super::{Failure, Output, SceneArg, absent_if_null, distance_json, load_scene};
use anyhow::anyhow;
use cdpr_plan::{
    PlannerAlgorithm, PlannerSettings, PlannerStatus, ShortcutMethod, plan_scene, to_arrays,
};
use serde_json::json;

/// The planner named on the command line: one of [`PlannerAlgorithm::ALL`], by its
/// [`PlannerAlgorithm::cli_name`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PlannerArg(pub PlannerAlgorithm);

/// Every algorithm as a command-line value.
static PLANNER_ARGS: std::sync::LazyLock<Vec<PlannerArg>> =
    std::sync::LazyLock::new(|| PlannerAlgorithm::ALL.into_iter().map(PlannerArg).collect());

impl clap::ValueEnum for PlannerArg {
    fn value_variants<'a>() -> &'a [Self] {
        &PLANNER_ARGS
    }

    fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
        Some(clap::builder::PossibleValue::new(self.0.cli_name()).help(self.0.description()))
    }
}

impl PlannerArg {
    /// The scene's planner settings with `planner` and `seed` from the command line, where
    /// given.
    pub fn override_settings(
        planner: Option<Self>,
        settings: &mut PlannerSettings,
        seed: Option<u64>,
    ) {
        if let Some(PlannerArg(algorithm)) = planner {
            settings.algorithm = algorithm;
        }
        if let Some(s) = seed {
            settings.seed = s;
        }
    }
}

/// Arguments of `cdpr plan`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    scene: SceneArg,
    /// The planner (default: the scene's `planner.algorithm`).
    #[arg(long, value_enum)]
    planner: Option<PlannerArg>,
    /// The RNG seed, 0 to 2^64 - 1 (default: the scene's `planner.seed`).
    #[arg(long, allow_hyphen_values = true)]
    seed: Option<u64>,
    /// How the raw path is shortened (default: the scene's `planner.shortcut`).
    #[arg(long, value_enum)]
    shortcut: Option<ShortcutArg>,
    /// Also write the shortened path's waypoints to FILE, as a JSON array of `[x, y, z]`
    /// (m).
    #[arg(long, value_name = "FILE")]
    path: Option<std::path::PathBuf>,
    /// Keep every cable clear of the obstacles too: each cable's swept triangle at least
    /// `reconfig.d_min + reconfig.cable_slack` from them, with its fixed anchor (or some
    /// anchor of its reach box), on every state and motion of the planner and the
    /// shortcut (default: the scene's `reconfig.cable_aware_planning`).
    #[arg(long)]
    cables: bool,
    /// With the cables: the robot must also hold the platform (feasible tensions within
    /// the bounds) at both ends of every piece of `reconfig.segment_length`.
    #[arg(long, requires = "cables")]
    static_feasibility: bool,
    #[command(flatten)]
    time_limit: super::time_limit::TimeLimitArg,
}

/// The shortening named on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ShortcutArg {
    /// P1's greedy shortcut.
    Greedy,
    /// Pulled taut: the shortest path in its homotopy class.
    Taut,
}

/// Plans `file`'s task with `settings` as `cdpr plan` does: with the cables (and, with
/// `tensions`, their static feasibility) when `cables`, else the platform alone.
///
/// # Errors
/// As [`plan_scene`].
pub fn plan_file(
    file: &cdpr_scene::SceneFile,
    settings: &PlannerSettings,
    cables: bool,
    tensions: bool,
) -> Result<cdpr_plan::PlanReport, cdpr_plan::PlanError> {
    if cables {
        cdpr_reconfig::plan_with_cables(&file.scene, settings, &file.reconfig_settings(), tensions)
    } else {
        plan_scene(&file.scene, settings)
    }
}

/// Runs `cdpr plan`.
pub fn run(args: &Args) -> Result<Output, Failure> {
    let file = load_scene(&args.scene.scene)?;
    let fingerprint = super::fingerprint::scene_fingerprint(&file);
    let mut settings = file.planner_settings();
    PlannerArg::override_settings(args.planner, &mut settings, args.seed);
    if let Some(method) = args.shortcut {
        settings.shortcut = match method {
            ShortcutArg::Greedy => ShortcutMethod::Greedy,
            ShortcutArg::Taut => ShortcutMethod::Taut,
        };
    }
    settings.time_limit = args.time_limit.resolve(settings.time_limit);
    super::time_limit::start_watchdog(settings.time_limit, "plan");
    let name = args.scene.scene.display();
    let reconfig = file.reconfig_settings();
    let cables = args.cables || reconfig.cable_aware_planning;
    let report = plan_file(&file, &settings, cables, args.static_feasibility)
        .map_err(|e| anyhow!("{name}: {e}"))?;
    let unused = super::unused::for_plan(&args.scene.scene, &settings, cables)?;
    let algorithm = report.settings.algorithm.name();
    let raw = report.raw_path.as_ref().map(to_arrays);
    let path = report.path.as_ref().map(to_arrays);
    let shortcut = report.shortcut.name();
    let cable_clearance = match &report.path {
        Some(p) => Some(
            cdpr_reconfig::cable_aware::least_cable_clearance(
                &cdpr_collide::Collider::from_scene(&file.scene)
                    .map_err(|e| anyhow!("{name}: {e}"))?,
                &file.scene.robot,
                &p.waypoints,
                &cdpr_plan::space_of(&file.scene)
                    .map_err(|e| anyhow!("{name}: {e}"))?
                    .pose(&nalgebra::Vector3::zeros())
                    .euler,
            )
            .map_err(|e| anyhow!("{name}: {e}"))?,
        ),
        None => None,
    };
    let cable_required = cables.then_some(reconfig.d_min + reconfig.cable_slack);
    let s = &report.stats;
    let json = json!({
        "status": report.status.name(),
        "planner": algorithm,
        "seed": report.settings.seed,
        "raw_path": raw,
        "path": path,
        "shortcut": shortcut,
        "iterations": s.iterations,
        "tree_size": s.tree_size,
        "cost": report.cost,
        "path_length": report.path.as_ref().map(|p| p.length()),
        "min_clearance": report.min_clearance.map(distance_json),
        "x_lower": report.settings.x_lower(),
        "cable_clearance": cable_clearance.map(distance_json),
        "cables_checked": cables,
        "cable_clearance_required": cable_required,
        "tensions_checked": cables && args.static_feasibility,
        "apf_mode": report.settings.apf_mode.name(),
        "uniform_share": report.settings.effective_uniform_share(),
        "unused_settings": unused.json(),
        "taut_candidates": report.settings.taut_candidates,
        "taut_choice": report.class_choice,
        "step": report.settings.step,
        "neighbour_radius": report.settings.neighbour_radius,
        "range": report.settings.range,
        "elapsed_ms": report.elapsed.as_secs_f64() * 1e3,
        "first_solution_iteration": s.first_solution_iteration,
        "cost_history": s.cost_history,
        "validity_checks": report.checks.clearance,
        "motion_checks": report.checks.motion,
        "scene_fingerprint": fingerprint,
    });
    let json = absent_if_null(
        json,
        &[
            "raw_path",
            "path",
            "cost",
            "path_length",
            "min_clearance",
            "cable_clearance",
            "cable_clearance_required",
            "first_solution_iteration",
            "taut_choice",
        ],
    );
    let reason = match report.status {
        PlannerStatus::ExactSolution => None,
        PlannerStatus::InvalidStart => Some(format!(
            "the start is invalid: the platform is closer than x_lower = {} m to an obstacle, or outside the workspace",
            report.settings.x_lower()
        )),
        PlannerStatus::InvalidGoal => Some(format!(
            "the goal is invalid: the platform is closer than x_lower = {} m to an obstacle, or outside the workspace",
            report.settings.x_lower()
        )),
        PlannerStatus::ApproximateSolution => Some(
            "a node came within goal_radius of the goal but no valid edge reaches the goal itself"
                .into(),
        ),
        PlannerStatus::Timeout { .. } if report.elapsed.as_secs_f64() >= settings.time_limit => {
            Some(format!(
                "no path within the time limit of {} s ({} iterations, {})",
                settings.time_limit, s.iterations, algorithm
            ))
        }
        PlannerStatus::Timeout { .. } => Some(format!(
            "no path within {} iterations ({})",
            s.iterations, algorithm
        )),
    };
    if let Some(reason) = reason {
        return Err(Failure::NoSolution { reason, json });
    }
    let waypoints = report.path.as_ref().map(to_arrays).unwrap_or_default();
    if let Some(out) = &args.path {
        std::fs::write(out, json!(waypoints).to_string())
            .map_err(|e| anyhow!("--path {}: {e}", out.display()))?;
    }
    let path = waypoints.len();
    // The lengths the algorithm steps by.
    let lengths = match report.settings.algorithm {
        PlannerAlgorithm::RrtConnect => format!(
            "range {} m{}",
            report.settings.range.unwrap_or_default(),
            if file.planner_settings().range.is_none() {
                " (scaled from the workspace's diagonal: 0.2·L)"
            } else {
                ""
            }
        ),
        _ => format!(
            "step {} m, neighbour radius {} m{}",
            report.settings.step.unwrap_or_default(),
            report.settings.neighbour_radius.unwrap_or_default(),
            scaled_note(&file),
        ),
    };
    let mut human = format!(
        "{algorithm} (seed {}): {} after {} iterations, tree of {} nodes, {:.1} ms\n\
         raw path: {} waypoints, length {:.4} m\n\
         shortcut path ({shortcut}): {path} waypoints, length {:.4} m, least clearance {:.4} m (x_lower {})\n\
         {lengths}\n",
        report.settings.seed,
        report.status.name(),
        s.iterations,
        s.tree_size,
        report.elapsed.as_secs_f64() * 1e3,
        report.raw_path.as_ref().map_or(0, |p| p.len()),
        report.cost.unwrap_or(f64::NAN),
        report.path.as_ref().map_or(f64::NAN, |p| p.length()),
        report.min_clearance.unwrap_or(f64::INFINITY),
        report.settings.x_lower(),
    );
    if let Some(c) = &report.class_choice {
        human.push_str(&class_choice_line(c));
    }
    if let Some(d) = cable_clearance {
        human.push_str(&format!(
            "least cable clearance along the path (the scene's anchors): {d:.4} m{}\n",
            cable_required.map_or(String::new(), |r| format!(" (cables checked, >= {r} m)"))
        ));
    }
    human.push_str(&waypoint_lines(&waypoints));
    Ok(Output { json, human })
}

/// The class choice for the human output, one line.
fn class_choice_line(c: &cdpr_plan::class_choice::ClassChoice) -> String {
    let chosen = match c.chosen_seed {
        Some(seed) => format!("candidate {} (seed {seed})", c.chosen),
        None => "the planner's own path".into(),
    };
    format!(
        "homotopy class: {chosen} of {} candidates searched ({} solved); own taut length {:.4} m{}\n",
        c.searched,
        c.solved,
        c.own_taut_length,
        c.best_candidate_taut_length
            .map_or(String::new(), |l| format!(", best candidate's {l:.4} m")),
    )
}

/// Which of `step` and `neighbour_radius` came from the workspace's size rather than the
/// scene file, for the human output.
fn scaled_note(file: &cdpr_scene::SceneFile) -> &'static str {
    let s = file.planner_settings();
    match (s.step.is_none(), s.neighbour_radius.is_none()) {
        (true, true) => " (both scaled from the workspace's diagonal: 0.0075·L, 0.025·L)",
        (true, false) => " (step scaled from the workspace's diagonal: 0.0075·L)",
        (false, true) => " (neighbour radius scaled from the workspace's diagonal: 0.025·L)",
        (false, false) => "",
    }
}

/// The human listing of a path's waypoints, one a line: `  k: (x, y, z) m`, with the
/// coordinates to the micrometre.
fn waypoint_lines(waypoints: &[[f64; 3]]) -> String {
    let mut s = String::from("waypoints (m):\n");
    for (k, [x, y, z]) in waypoints.iter().enumerate() {
        s.push_str(&format!("  {k}: ({x:.6}, {y:.6}, {z:.6})\n"));
    }
    s
}
