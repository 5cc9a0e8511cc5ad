//! Workspace maps: `cdpr workspace`'s object, from the workspace layer's conditions and
//! grid.

use super::{BadInput, SceneFile};
use cdpr_workspace::{
    All, Condition, PositionGrid, StaticFeasibility, WorkspaceError, WrenchClosure,
};
use nalgebra::Vector3;
use std::time::Instant;

/// One condition's verdicts over the grid.
#[derive(Debug, Clone, PartialEq)]
pub struct ConditionMap {
    /// The condition's name (`static`, `wrench-closure`).
    pub name: String,
    /// Whether each pose satisfies it.
    pub feasible: Vec<bool>,
    /// Its margin at each pose (N for `static`, N per unit null vector for
    /// `wrench-closure`).
    pub margin: Vec<f64>,
}

/// What `cdpr workspace --json` prints.
#[derive(Debug, Clone, PartialEq)]
pub struct WorkspaceMap {
    /// The grid poses `[x, y, z, roll, pitch, yaw]` (m, rad), index `i + nx·(j + ny·k)`.
    pub poses: Vec<[f64; 6]>,
    /// Each condition's map, in the order asked.
    pub conditions: Vec<ConditionMap>,
    /// Cells where every condition holds, over all cells.
    pub feasible_fraction: f64,
    /// The ray-bisected volume where every condition holds (m³).
    pub volume_m3: f64,
    /// Evaluation time (ms).
    pub elapsed_ms: f64,
    /// Grid poses ÷ evaluation time.
    pub poses_per_second: f64,
}

/// The map of `conditions` (all must hold; default `static`) over a `grid` of cells in
/// `bbox` (`[xmin, ymin, zmin, xmax, ymax, zmax]`, m; default the scene's `workspace`)
/// at `orientation` (roll, pitch, yaw in rad; default zero), exactly as `cdpr workspace
/// SCENE --condition … --grid … [--box …] [--orientation …] --json` (boundaries bracketed
/// to 1e-6 m). The margins are the workspace layer's (`StaticFeasibility`: the exact LP).
///
/// # Errors
/// A zero cell count (`grid[i]`), a box without volume or a non-finite number (`box`,
/// `orientation`), no box in the call or the scene (`box`), an unknown condition
/// (`conditions[i]`).
///
/// # Example
/// ```
/// use cdpr_py::core;
/// let scene = core::scene_from_json(include_str!("../../../../fixtures/s1_story.json")).unwrap();
/// let map = core::workspace(&scene, [4, 3, 2], &["static".into()], None, None).unwrap();
/// assert_eq!(map.poses.len(), 24);
/// let feasible = map.conditions[0].feasible.iter().filter(|&&f| f).count();
/// assert_eq!(map.feasible_fraction, feasible as f64 / 24.0);
/// let e = core::workspace(&scene, [4, 0, 2], &["static".into()], None, None).unwrap_err();
/// assert_eq!(e.path.as_deref(), Some("grid[1]"));
/// ```
pub fn workspace(
    file: &SceneFile,
    grid: [usize; 3],
    conditions: &[String],
    bbox: Option<[f64; 6]>,
    orientation: Option<[f64; 3]>,
) -> Result<WorkspaceMap, BadInput> {
    let scene = &file.scene;
    let robot = &scene.robot;
    let (min, max) = match bbox {
        Some(b) => (
            Vector3::new(b[0], b[1], b[2]),
            Vector3::new(b[3], b[4], b[5]),
        ),
        None => {
            let ws = scene.workspace.as_ref().ok_or_else(|| {
                BadInput::at("box", "not given, and the scene has no `workspace` box")
            })?;
            (ws.min, ws.max)
        }
    };
    let euler = Vector3::from(orientation.unwrap_or([0.0; 3]));
    let grid = PositionGrid::new(min, max, grid, euler).map_err(field_error)?;
    let static_c = StaticFeasibility::new(robot, &scene.load);
    let closure_c = WrenchClosure::new(robot);
    let default = ["static".to_string()];
    let names = if conditions.is_empty() {
        &default[..]
    } else {
        conditions
    };
    let mut chosen: Vec<&dyn Condition> = Vec::new();
    for (i, name) in names.iter().enumerate() {
        match name.as_str() {
            "static" => chosen.push(&static_c),
            "wrench-closure" => chosen.push(&closure_c),
            other => {
                return Err(field_error(WorkspaceError::UnknownCondition {
                    field: format!("conditions[{i}]"),
                    name: other.into(),
                }));
            }
        }
    }
    let start = Instant::now();
    let per: Vec<_> = chosen
        .iter()
        .map(|c| (c.name(), grid.map(*c, 1e-6)))
        .collect();
    let total = if chosen.len() == 1 {
        per[0].1.clone()
    } else {
        grid.map(&All { conditions: chosen }, 1e-6)
    };
    let elapsed = start.elapsed().as_secs_f64();
    Ok(WorkspaceMap {
        poses: total.poses.iter().map(|p| p.to_array()).collect(),
        conditions: per
            .iter()
            .map(|(name, m)| ConditionMap {
                name: (*name).to_string(),
                feasible: m.verdicts.iter().map(|v| v.feasible).collect(),
                margin: m.verdicts.iter().map(|v| v.margin).collect(),
            })
            .collect(),
        feasible_fraction: total.feasible_fraction,
        volume_m3: total.volume_m3,
        elapsed_ms: elapsed * 1e3,
        poses_per_second: grid.len() as f64 / elapsed.max(1e-9),
    })
}

/// A workspace error as bad input at its field (every message starts `FIELD: `).
fn field_error(e: WorkspaceError) -> BadInput {
    let message = e.to_string();
    let path = message.split_once(": ").map(|(f, _)| f.to_string());
    BadInput { message, path }
}
