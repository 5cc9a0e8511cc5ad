//! `cdpr workspace SCENE --condition static[,…] --grid nx,ny,nz`: a workspace map over the
//! scene's `workspace` box (or `--box`), its feasible fraction, ray-bisected volume and speed.

use super::{Failure, Output, SceneArg, load_scene, parse_numbers};
use anyhow::{Context, anyhow, bail};
use cdpr_workspace::{
    All, Condition, PositionGrid, StaticFeasibility, WorkspaceError, WrenchClosure,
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
    /// Conditions, all of which must hold: static, wrench-closure (comma-separated).
    #[arg(long, default_value = "static")]
    condition: String,
    /// Cells along x, y, z: `nx,ny,nz`.
    #[arg(long, default_value = "10,10,10")]
    grid: String,
    /// The box `xmin,ymin,zmin,xmax,ymax,zmax` (m); default the scene's `workspace`.
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "XMIN,YMIN,ZMIN,XMAX,YMAX,ZMAX"
    )]
    r#box: Option<String>,
    /// Orientation `roll,pitch,yaw` (rad) of every pose; default zero.
    #[arg(long, allow_hyphen_values = true)]
    orientation: Option<String>,
    /// Also write one CSV row per pose to this file.
    #[arg(long)]
    csv: Option<PathBuf>,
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
    match v[..] {
        [a, b, c] => Ok([a, b, c]),
        _ => bail!("--grid: expected 3 counts nx,ny,nz, got {}", v.len()),
    }
}

/// Runs `cdpr workspace`.
pub fn run(args: &Args) -> Result<Output, Failure> {
    let file = load_scene(&args.scene.scene)?;
    let scene = &file.scene;
    let robot = &scene.robot;
    let cells = parse_grid(&args.grid)?;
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
        Some(text) => {
            let v = parse_numbers(text, "orientation")?;
            if v.len() != 3 {
                return Err(anyhow!(
                    "--orientation: expected roll,pitch,yaw, got {} numbers",
                    v.len()
                )
                .into());
            }
            Vector3::new(v[0], v[1], v[2])
        }
        None => Vector3::zeros(),
    };
    let grid = PositionGrid::new(min, max, cells, euler).map_err(|e| anyhow!("--{e}"))?;
    let static_c = StaticFeasibility::new(robot, &scene.load);
    let closure_c = WrenchClosure::new(robot);
    let mut chosen: Vec<&dyn Condition> = Vec::new();
    for (i, name) in args.condition.split(',').map(str::trim).enumerate() {
        match name {
            "static" => chosen.push(&static_c),
            "wrench-closure" => chosen.push(&closure_c),
            other => {
                let e = WorkspaceError::UnknownCondition {
                    field: format!("--condition[{i}]"),
                    name: other.into(),
                };
                return Err(anyhow!("{e}").into());
            }
        }
    }
    let start = Instant::now();
    let per: Vec<_> = chosen
        .iter()
        .map(|c| (c.name().to_string(), grid.map(*c, 1e-6)))
        .collect();
    let all = All {
        conditions: chosen.clone(),
    };
    let total = if chosen.len() == 1 {
        per[0].1.clone()
    } else {
        grid.map(&all, 1e-6)
    };
    let elapsed = start.elapsed().as_secs_f64();
    let n = grid.len();
    let poses_per_second = (n as f64) / elapsed.max(1e-9);
    let poses: Vec<[f64; 6]> = total.poses.iter().map(|p| p.to_array()).collect();
    let mut conditions = serde_json::Map::new();
    for (name, m) in &per {
        conditions.insert(
            name.clone(),
            json!({
                "feasible": m.verdicts.iter().map(|v| v.feasible).collect::<Vec<_>>(),
                "margin": m.verdicts.iter().map(|v| v.margin).collect::<Vec<_>>(),
            }),
        );
    }
    if let Some(path) = &args.csv {
        let mut text = String::from("x,y,z,roll,pitch,yaw");
        for (name, _) in &per {
            text.push_str(&format!(",{name}_feasible,{name}_margin"));
        }
        text.push('\n');
        for (i, p) in poses.iter().enumerate() {
            let cols: Vec<String> = p.iter().map(|v| v.to_string()).collect();
            text.push_str(&cols.join(","));
            for (_, m) in &per {
                text.push_str(&format!(
                    ",{},{}",
                    m.verdicts[i].feasible, m.verdicts[i].margin
                ));
            }
            text.push('\n');
        }
        std::fs::write(path, text)
            .with_context(|| format!("--csv: cannot write {}", path.display()))?;
    }
    let mut json = json!({
        "status": "ok",
        "poses": poses,
        "conditions": conditions,
        "feasible_fraction": total.feasible_fraction,
        "volume_m3": total.volume_m3,
        "elapsed_ms": elapsed * 1e3,
        "poses_per_second": poses_per_second,
    });
    let mut human = format!(
        "workspace of {} ({}), {}×{}×{} grid: feasible fraction {:.4}, volume {:.6} m³ (ray-bisected), {:.0} poses/s\n",
        robot.name,
        args.condition,
        cells[0],
        cells[1],
        cells[2],
        total.feasible_fraction,
        total.volume_m3,
        poses_per_second
    );
    if args.reconfigurable {
        super::workspace_reconfigurable::extend(
            &file,
            &grid,
            &args.condition,
            &mut json,
            &mut human,
        )?;
    }
    Ok(Output { json, human })
}
