//! `cdpr workspace SCENE --condition static|wrench-feasible|wrench-closure|interference|stiffness[,…]`:
//! a workspace map and its feasible fraction, ray-bisected volume and speed.
//!
//! Three maps (`--map`): `position` (default) — a grid of `--grid nx,ny,nz` cells over
//! the scene's `workspace` box (or `--box`) at `--orientation`; `orientation` — every
//! orientation of `--orientations` at one `--position`; `total-orientation` — the position
//! grid, a position counted when every orientation of `--orientations` is feasible there.
//! `--orientations` is a grid `RMIN:RMAX:NR,PMIN:PMAX:NP,YMIN:YMAX:NY` (rad, inclusive
//! ends; a count of 1 needs equal ends) or, without `:`, a JSON file holding the scene
//! format's `orientations` value (`{"grid": …}` or `{"list": [[r, p, y], …]}`). Every flag
//! left out takes the scene's `workspace_analysis` value, else its default; every flag is
//! held to its scene field's range (`--box` as `workspace`, `--position` as a coordinate,
//! angles within ten turns), the error naming the flag. A box flat along an axis (`min =
//! max`, as a planar scene's) is one layer of poses there, with volume 0.

use super::progress::Progress;
use super::time_limit::TimeLimitArg;
use super::{Failure, Output, SceneArg, load_scene, parse_numbers};
use anyhow::{Context, anyhow, bail};
use cdpr_model::budget::Budget;
use cdpr_model::limits::{COORDINATE, check_range_vec};
use cdpr_workspace::orientation::orientation_poses;
use cdpr_workspace::{
    Condition, ConditionMap, ConditionName, ConditionSet, MapKind, OrientationSet, PositionGrid,
    Scan, TotalOrientation, WorkspaceError, WrenchSet,
};
use nalgebra::Vector3;
use serde_json::json;
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `cdpr workspace`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    scene: SceneArg,
    /// Conditions, all of which must hold (comma-separated): static, wrench-feasible,
    /// wrench-closure, interference, stiffness [workspace_analysis.conditions, else static].
    #[arg(long)]
    condition: Option<String>,
    /// Which poses: position, orientation or total-orientation [workspace_analysis.map,
    /// else position].
    #[arg(long)]
    map: Option<MapKind>,
    /// Cells along x, y, z: `nx,ny,nz`, each 1 to 1000 [workspace_analysis.grid, else 10,10,10].
    #[arg(long, allow_hyphen_values = true)]
    grid: Option<String>,
    /// The box `xmin,ymin,zmin,xmax,ymax,zmax` (m); default the scene's `workspace`.
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "XMIN,YMIN,ZMIN,XMAX,YMAX,ZMAX"
    )]
    r#box: Option<String>,
    /// Orientation `roll,pitch,yaw` (rad) of every pose of a position map
    /// [workspace_analysis.orientation, else zero].
    #[arg(long, allow_hyphen_values = true)]
    orientation: Option<String>,
    /// The orientation set of the orientation and total-orientation maps:
    /// `RMIN:RMAX:NR,PMIN:PMAX:NP,YMIN:YMAX:NY` (rad) or a JSON file.
    #[arg(long, allow_hyphen_values = true)]
    orientations: Option<String>,
    /// The position `x,y,z` (m) of an orientation map [workspace_analysis.position, else
    /// the scene's default pose's].
    #[arg(long, allow_hyphen_values = true)]
    position: Option<String>,
    /// The wrench box of wrench-feasible: the n lower then the n upper bounds (N, N·m).
    #[arg(long, allow_hyphen_values = true, conflicts_with = "wrench_vertices")]
    wrench_box: Option<String>,
    /// The wrench vertices of wrench-feasible: `w1,…,wn;w1,…,wn;…` (N, N·m).
    #[arg(long, allow_hyphen_values = true)]
    wrench_vertices: Option<String>,
    /// Least eigenvalue of K that stiffness asks for, N/m
    /// [workspace_analysis.stiffness_threshold, else 0].
    #[arg(long, allow_hyphen_values = true)]
    stiffness_threshold: Option<f64>,
    /// Also write one CSV row per pose to this file.
    #[arg(long)]
    csv: Option<PathBuf>,
    /// Also write one SVG slice per z plane into this folder (position maps).
    #[arg(long)]
    svg: Option<PathBuf>,
    #[command(flatten)]
    time_limit: TimeLimitArg,
    /// Also map the reconfigurable workspace (anchors anywhere in the reach boxes).
    #[arg(long)]
    reconfigurable: bool,
}

fn parse_grid(text: &str) -> anyhow::Result<[usize; 3]> {
    let v: Vec<usize> = text
        .split(',')
        .enumerate()
        .map(|(i, s)| {
            s.trim()
                .parse()
                .map_err(|_| anyhow!("--grid: entry {} `{}` is not a count", i + 1, s.trim()))
        })
        .collect::<anyhow::Result<_>>()?;
    let cells = match v[..] {
        [a, b, c] => [a, b, c],
        _ => bail!("--grid: expected 3 counts nx,ny,nz, got {}", v.len()),
    };
    // Each pose is kept in the map: the count bounds the memory (and with it the time).
    if let Some(i) = cells
        .iter()
        .position(|c| !(1..=MAX_CELLS_PER_AXIS).contains(c))
    {
        bail!(
            "--grid[{i}]: must be in [1, {MAX_CELLS_PER_AXIS}], got {}",
            cells[i]
        );
    }
    let poses: usize = cells.iter().product();
    if poses > MAX_POSES {
        bail!("--grid: {text} is {poses} poses, more than {MAX_POSES}");
    }
    Ok(cells)
}

fn vector3(text: &str, flag: &str, what: &str) -> anyhow::Result<Vector3<f64>> {
    match parse_numbers(text, flag)?[..] {
        [a, b, c] => Ok(Vector3::new(a, b, c)),
        ref v => bail!("--{flag}: expected {what}, got {} numbers", v.len()),
    }
}

/// `--orientations`: the grid `A:B:N,A:B:N,A:B:N`, or a JSON file of an `OrientationSet`.
fn parse_orientations(text: &str) -> anyhow::Result<OrientationSet> {
    if !text.contains(':') {
        let body = std::fs::read_to_string(text)
            .with_context(|| format!("--orientations: cannot read {text}"))?;
        return serde_json::from_str(&body)
            .with_context(|| format!("--orientations: {text} is not an orientation set"));
    }
    let axes: Vec<&str> = text.split(',').collect();
    if axes.len() != 3 {
        bail!(
            "--orientations: expected 3 ranges RMIN:RMAX:NR,PMIN:PMAX:NP,YMIN:YMAX:NY, got {}",
            axes.len()
        );
    }
    let (mut min, mut max, mut counts) = ([0.0; 3], [0.0; 3], [0; 3]);
    for (a, axis) in axes.iter().enumerate() {
        let parts: Vec<&str> = axis.split(':').map(str::trim).collect();
        let [lo, hi, n] = parts[..] else {
            bail!("--orientations: range {} `{axis}` is not MIN:MAX:N", a + 1);
        };
        let v = parse_numbers(&format!("{lo},{hi}"), "orientations")?;
        (min[a], max[a]) = (v[0], v[1]);
        counts[a] = n
            .parse()
            .map_err(|_| anyhow!("--orientations: range {} count `{n}` is not a count", a + 1))?;
    }
    Ok(OrientationSet::Grid { min, max, counts })
}

/// `--wrench-box` or `--wrench-vertices`, else the scene's `wrench_set`; the flags are
/// held to the scene's checks (n entries per wrench, each in
/// [`cdpr_workspace::static_feasibility::WRENCH_ENTRY`]), the message naming the flag and
/// the entry (`--wrench-box[4]`, `--wrench-vertices[1][0]`).
fn wrench_set(args: &Args, dof: usize, scene: Option<&WrenchSet>) -> anyhow::Result<WrenchSet> {
    if let Some(text) = &args.wrench_box {
        let v = parse_numbers(text, "wrench-box")?;
        return WrenchSet::from_bounds(&v, dof, "--wrench-box").map_err(|e| anyhow!("{e}"));
    }
    if let Some(text) = &args.wrench_vertices {
        let vertices = text
            .split(';')
            .map(|v| parse_numbers(v, "wrench-vertices"))
            .collect::<anyhow::Result<_>>()?;
        // The lengths and the range of the scene's `wrench_set`, naming the flag's entry.
        return WrenchSet::from_vertices(vertices, dof, "--wrench-vertices")
            .map_err(|e| anyhow!("{e}"));
    }
    scene.cloned().ok_or_else(|| {
        anyhow!("--condition wrench-feasible needs a wrench set: --wrench-box, --wrench-vertices or workspace_analysis.wrench_set")
    })
}

fn bad(e: WorkspaceError) -> Failure {
    Failure::BadInput(anyhow!("{e}"))
}

/// The most cells `--grid` may ask for along one axis.
const MAX_CELLS_PER_AXIS: usize = 1000;
/// The most poses (`nx·ny·nz`, one per cell) `--grid` may ask for: the workspace
/// layer's own limit, so the flag and `workspace_analysis.grid` agree.
use cdpr_workspace::scan::MAX_POSES;

/// Runs `cdpr workspace`.
pub fn run(args: &Args) -> Result<Output, Failure> {
    let file = load_scene(&args.scene.scene)?;
    let settings = file.workspace_settings();
    // One budget for the whole command, started once: the map, its volume's bisection
    // and the reconfigurable map all draw on it, so the command ends near the limit.
    let limit = args.time_limit.resolve(settings.time_limit);
    let budget = Budget::from_secs(limit);
    let scene = &file.scene;
    let robot = &scene.robot;
    let names = match &args.condition {
        Some(text) => ConditionName::parse_list(text, "--condition").map_err(bad)?,
        None => settings.conditions.clone(),
    };
    let kind = args.map.unwrap_or(settings.map);
    let cells = match &args.grid {
        Some(text) => parse_grid(text)?,
        None => settings.grid,
    };
    let threshold = args
        .stiffness_threshold
        .unwrap_or(settings.stiffness_threshold);
    cdpr_model::limits::check_range(
        "--stiffness-threshold",
        threshold,
        cdpr_workspace::settings::STIFFNESS_THRESHOLD,
    )
    .map_err(anyhow::Error::from)?;
    let (min, max) = match &args.r#box {
        Some(text) => {
            let v = parse_numbers(text, "box")?;
            if v.len() != 6 {
                return Err(anyhow!("--box: expected 6 numbers, got {}", v.len()).into());
            }
            (
                Vector3::new(v[0], v[1], v[2]),
                Vector3::new(v[3], v[4], v[5]),
            )
        }
        None => {
            let ws = scene
                .workspace
                .as_ref()
                .ok_or_else(|| anyhow!("--box: not given, and the scene has no `workspace` box"))?;
            (ws.min, ws.max)
        }
    };
    let euler = match &args.orientation {
        Some(text) => vector3(text, "orientation", "roll,pitch,yaw")?,
        None => Vector3::from(settings.orientation),
    };
    // Built before the conditions so that a bad box or orientation is refused first,
    // checked as the scene's `workspace` box and `orientation` are (each corner and angle
    // in range, min ≤ max: `--box.min[0]`, `--orientation[1]`); a flat axis of the box has
    // one cell whatever `--grid` asks (`grid.cells`).
    let grid = PositionGrid::new(min, max, cells, euler).map_err(|e| anyhow!("--{e}"))?;
    let cells = grid.cells;
    let orientations = match (&args.orientations, &settings.orientations) {
        // Checked as `workspace_analysis.orientations` is, every angle's range included.
        (Some(text), _) => Some(
            parse_orientations(text)?
                .orientations("--orientations")
                .map_err(bad)?,
        ),
        (None, Some(set)) => Some(
            set.orientations("workspace_analysis.orientations")
                .map_err(bad)?,
        ),
        (None, None) => None,
    };
    if kind != MapKind::Position && orientations.is_none() {
        return Err(anyhow!(
            "--orientations: the {} map needs an orientation set (or workspace_analysis.orientations)",
            kind.name()
        )
        .into());
    }

    // The conditions, each built once (by the workspace layer), in the order named.
    let wrench = if names.contains(&ConditionName::WrenchFeasible) {
        Some(wrench_set(args, robot.dof(), settings.wrench_set.as_ref())?)
    } else {
        None
    };
    let collider = ConditionSet::collider(&names, scene).context("obstacles")?;
    let inputs = file.condition_inputs(threshold, wrench.as_ref(), collider.as_ref());
    let set = ConditionSet::new(&names, "--condition", &inputs).map_err(bad)?;
    let mut chosen = set.conditions();
    let totals: Vec<TotalOrientation> = match (&orientations, kind) {
        (Some(set), MapKind::TotalOrientation) => chosen
            .iter()
            .map(|c| TotalOrientation::new(*c, set.clone()))
            .collect(),
        _ => Vec::new(),
    };
    if !totals.is_empty() {
        chosen = totals.iter().map(|t| t as &dyn Condition).collect();
    }

    let position = match (&args.position, settings.position) {
        (Some(text), _) => {
            let p = vector3(text, "position", "x,y,z")?;
            check_range_vec("--position", &p, COORDINATE).map_err(anyhow::Error::from)?;
            p
        }
        (None, Some(p)) => Vector3::from(p),
        (None, None) => scene
            .default_pose()
            .map_or(0.5 * (min + max), |p| p.position),
    };
    let scan_total = match kind {
        MapKind::Orientation => orientations.as_ref().map_or(0, Vec::len),
        _ => cells.iter().fold(1usize, |a, &c| a.saturating_mul(c)),
    };
    let progress = Progress::start(scan_total);
    let scan = Scan {
        budget: Some(budget),
        progress: Some(&progress.done),
    };
    let start = Instant::now();
    let result = match kind {
        MapKind::Orientation => ConditionMap::over_poses(
            orientation_poses(&position, orientations.as_deref().unwrap_or_default()),
            &chosen,
            &scan,
        ),
        _ => grid.map_conditions(&chosen, settings.tolerance, &scan),
    };
    let elapsed = start.elapsed().as_secs_f64();
    progress.finish();
    let map = match result {
        Ok(map) => map,
        Err(e @ WorkspaceError::TimeLimit { .. }) => {
            let reason = e.to_string();
            return Err(Failure::NoSolution {
                json: json!({ "status": "time_limit", "reason": reason }),
                reason,
            });
        }
        Err(e) => return Err(bad(e)),
    };
    super::workspace_output::write(args.csv.as_deref(), &chosen, &map)?;
    if let Some(dir) = &args.svg {
        if kind == MapKind::Orientation {
            return Err(anyhow!(
                "--svg: slices are drawn for position grids, not the orientation map"
            )
            .into());
        }
        let feasible: Vec<bool> = map.all.iter().map(|v| v.feasible).collect();
        let first: Vec<bool> = map.verdicts[0].iter().map(|v| v.feasible).collect();
        let margin: Vec<f64> = map.verdicts[0].iter().map(|v| v.margin).collect();
        let label = format!("margin of {} ({})", names[0], names[0].unit());
        super::workspace_svg::write_slices(
            dir,
            cells,
            (min.into(), max.into()),
            &feasible,
            &first,
            &margin,
            &label,
        )?;
    }
    let n = map.poses.len();
    let poses_per_second = n as f64 / elapsed.max(1e-9);
    let mut o = super::workspace_output::json(&chosen, &map);
    o.insert("map".into(), json!(kind));
    o.insert(
        "scene_fingerprint".into(),
        json!(super::fingerprint::scene_fingerprint(&file)),
    );
    if let Some(set) = &orientations {
        let list: Vec<[f64; 3]> = set.iter().map(|o| [o.x, o.y, o.z]).collect();
        o.insert("orientations".into(), json!(list));
    }
    o.insert("elapsed_ms".into(), json!(elapsed * 1e3));
    o.insert("poses_per_second".into(), json!(poses_per_second));
    let mut json = serde_json::Value::Object(o);
    let shape = match kind {
        MapKind::Orientation => format!(
            "{n} orientations at ({:.3}, {:.3}, {:.3})",
            position.x, position.y, position.z
        ),
        _ => format!("{}×{}×{} grid", cells[0], cells[1], cells[2]),
    };
    let volume = map.volume_m3.map_or(String::new(), |v| {
        if grid.is_flat() {
            format!(", volume {v} m³ (a flat box: one layer of poses)")
        } else {
            format!(", volume {v:.6} m³ (ray-bisected)")
        }
    });
    let mut human = format!(
        "workspace of {} ({}; {} map), {shape}: feasible fraction {:.4}{volume}, {:.0} poses/s\n",
        robot.name,
        names.iter().map(|c| c.name()).collect::<Vec<_>>().join(","),
        kind.name(),
        map.feasible_fraction,
        poses_per_second
    );
    if args.reconfigurable {
        if kind != MapKind::Position {
            return Err(anyhow!(
                "--reconfigurable: maps a position grid, not the {} map",
                kind.name()
            )
            .into());
        }
        super::workspace_reconfigurable::extend(
            &file,
            &grid,
            &names,
            &budget,
            (&mut json, &mut human),
        )?;
    }
    Ok(Output { json, human })
}
