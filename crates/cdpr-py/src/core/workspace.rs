//! Workspace maps: `cdpr workspace`'s object, from the workspace layer's conditions
//! ([`ConditionSet`], the one name→condition construction the CLI also uses), grid and
//! scan.

use super::{BadInput, Failure, NoSolution, SceneFile};
use cdpr_model::budget::Budget;
use cdpr_workspace::{ConditionName, ConditionSet, PositionGrid, Scan, WorkspaceError, WrenchSet};
use nalgebra::Vector3;
use serde_json::json;
use std::time::Instant;

/// One condition's verdicts over the grid.
#[derive(Debug, Clone, PartialEq)]
pub struct ConditionMap {
    /// The condition's name (`static`, `wrench-feasible`, …).
    pub name: String,
    /// Whether each pose satisfies it.
    pub feasible: Vec<bool>,
    /// Its margin at each pose: N for `static`, `wrench-feasible` and `wrench-closure`
    /// (per unit-∞-norm null vector), m for `interference`, N/m for `stiffness`.
    pub margin: Vec<f64>,
}

/// What `cdpr workspace --json` prints.
#[derive(Debug, Clone, PartialEq)]
pub struct WorkspaceMap {
    /// The grid poses `[x, y, z, roll, pitch, yaw]` (m, rad), index `i + nx·(j + ny·k)`.
    pub poses: Vec<[f64; 6]>,
    /// Each condition's map, in the order asked.
    pub conditions: Vec<ConditionMap>,
    /// Whether every condition holds at each pose.
    pub feasible: Vec<bool>,
    /// Cells where every condition holds, over all cells.
    pub feasible_fraction: f64,
    /// The ray-bisected volume where every condition holds (m³).
    pub volume_m3: f64,
    /// Evaluation time (ms).
    pub elapsed_ms: f64,
    /// Grid poses ÷ evaluation time.
    pub poses_per_second: f64,
}

/// What a map is asked for; every `None` takes the scene's `workspace_analysis` value,
/// else its default (as the CLI's flags left out).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct WorkspaceQuery {
    /// Cells along x, y, z (`workspace_analysis.grid`, else 10, 10, 10).
    pub grid: Option<[usize; 3]>,
    /// Condition names, all of which must hold (`workspace_analysis.conditions`, else
    /// `static`).
    pub conditions: Option<Vec<String>>,
    /// `[xmin, ymin, zmin, xmax, ymax, zmax]`, m (the scene's `workspace`).
    pub bbox: Option<[f64; 6]>,
    /// Roll, pitch, yaw of every pose, rad (`workspace_analysis.orientation`, else zero).
    pub orientation: Option<[f64; 3]>,
    /// The wrench box of `wrench-feasible`: the n lower then the n upper bounds (N, N·m).
    pub wrench_box: Option<Vec<f64>>,
    /// The wrench vertices of `wrench-feasible` (each n numbers, N, N·m).
    pub wrench_vertices: Option<Vec<Vec<f64>>>,
    /// The least eigenvalue of `K` `stiffness` asks for, N/m
    /// (`workspace_analysis.stiffness_threshold`, else 0).
    pub stiffness_threshold: Option<f64>,
}

/// The map of the query's conditions over its grid, exactly as `cdpr workspace SCENE
/// --condition … --grid … [--box …] [--orientation …] [--wrench-box …|--wrench-vertices
/// …] [--stiffness-threshold …] --json` (boundaries bracketed to
/// `workspace_analysis.tolerance`, within `workspace_analysis.time_limit`).
///
/// # Errors
/// Bad input: a zero cell count (`grid[i]`), a box with `min > max` (`box`), a corner or
/// angle out of the scene file's ranges or not finite (`box.min[k]`, `box.max[k]`,
/// `orientation[k]`: coordinates within ±10 km, angles within ten turns), no box in the
/// call or the scene (`box`), an unknown condition (`conditions[i]`), `wrench-feasible`
/// without a wrench set (`conditions[i]`), with no vertex (`wrench_vertices`), a wrench of
/// the wrong length (`wrench_box`, `wrench_vertices[k]`) or an entry out of
/// [`cdpr_workspace::static_feasibility::WRENCH_ENTRY`] (`wrench_box[i]`,
/// `wrench_vertices[k][i]`), a threshold out of range (`stiffness_threshold`). No solution: the time limit ran out. A box flat along an
/// axis (`min = max`, as a planar scene's) is one layer of poses there, whatever `grid`
/// asks along it, and its `volume_m3` is 0.
///
/// # Example
/// ```
/// use cdpr_py::core::{self, WorkspaceQuery};
/// let scene = core::scene_from_json(cdpr_model::examples::S1_STORY).unwrap();
/// let q = WorkspaceQuery { grid: Some([4, 3, 2]), ..Default::default() };
/// let map = core::workspace(&scene, &q).unwrap();
/// assert_eq!(map.poses.len(), 24);
/// let feasible = map.conditions[0].feasible.iter().filter(|&&f| f).count();
/// assert_eq!(map.feasible_fraction, feasible as f64 / 24.0);
/// let q = WorkspaceQuery { grid: Some([4, 0, 2]), ..Default::default() };
/// let e = core::workspace(&scene, &q).unwrap_err();
/// assert!(matches!(e, core::Failure::BadInput(e) if e.path.as_deref() == Some("grid[1]")));
/// let q = WorkspaceQuery { bbox: Some([-1e308, 0.0, 0.0, 1e308, 1.0, 1.0]), ..Default::default() };
/// let e = core::workspace(&scene, &q).unwrap_err();
/// assert!(matches!(e, core::Failure::BadInput(e) if e.path.as_deref() == Some("box.min[0]")));
/// let q = WorkspaceQuery {
///     conditions: Some(vec!["wrench-feasible".into()]),
///     wrench_vertices: Some(vec![]),
///     ..Default::default()
/// };
/// let e = core::workspace(&scene, &q).unwrap_err();
/// assert!(matches!(e, core::Failure::BadInput(e) if e.path.as_deref() == Some("wrench_vertices")));
/// ```
pub fn workspace(file: &SceneFile, q: &WorkspaceQuery) -> Result<WorkspaceMap, Failure> {
    let settings = file.workspace_settings();
    let scene = &file.scene;
    let robot = &scene.robot;
    let names = match &q.conditions {
        Some(list) if !list.is_empty() => list
            .iter()
            .enumerate()
            .map(|(i, n)| {
                n.trim().parse::<ConditionName>().map_err(|()| {
                    field_error(WorkspaceError::UnknownCondition {
                        field: format!("conditions[{i}]"),
                        name: n.trim().into(),
                    })
                })
            })
            .collect::<Result<Vec<_>, _>>()?,
        _ => settings.conditions.clone(),
    };
    let threshold = q
        .stiffness_threshold
        .unwrap_or(settings.stiffness_threshold);
    cdpr_model::limits::check_range(
        "stiffness_threshold",
        threshold,
        cdpr_workspace::settings::STIFFNESS_THRESHOLD,
    )
    .map_err(|e| BadInput {
        message: e.to_string(),
        path: Some("stiffness_threshold".into()),
    })?;
    let (min, max) = match q.bbox {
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
    let euler = Vector3::from(q.orientation.unwrap_or(settings.orientation));
    let cells = q.grid.unwrap_or(settings.grid);
    let grid = PositionGrid::new(min, max, cells, euler).map_err(field_error)?;
    let wrench = match (&q.wrench_box, &q.wrench_vertices) {
        (Some(_), Some(_)) => {
            let msg = "give wrench_box or wrench_vertices, not both";
            return Err(BadInput::at("wrench_vertices", msg).into());
        }
        (Some(b), None) => {
            Some(WrenchSet::from_bounds(b, robot.dof(), "wrench_box").map_err(field_error)?)
        }
        (None, Some(v)) => Some(
            WrenchSet::from_vertices(v.clone(), robot.dof(), "wrench_vertices")
                .map_err(field_error)?,
        ),
        (None, None) => settings.wrench_set.clone(),
    };
    let collider =
        ConditionSet::collider(&names, scene).map_err(|e| BadInput::at("obstacles", e))?;
    let inputs = file.condition_inputs(threshold, wrench.as_ref(), collider.as_ref());
    let set = ConditionSet::new(&names, "conditions", &inputs).map_err(field_error)?;
    let chosen = set.conditions();
    let scan = Scan {
        budget: Some(Budget::from_secs(settings.time_limit)),
        progress: None,
    };
    let start = Instant::now();
    let map = match grid.map_conditions(&chosen, settings.tolerance, &scan) {
        Ok(map) => map,
        Err(e @ WorkspaceError::TimeLimit { .. }) => {
            let message = e.to_string();
            let result = json!({ "status": "time_limit", "reason": message });
            return Err(Failure::NoSolution(NoSolution { message, result }));
        }
        Err(e) => return Err(field_error(e).into()),
    };
    let elapsed = start.elapsed().as_secs_f64();
    Ok(WorkspaceMap {
        poses: map.poses.iter().map(|p| p.to_array()).collect(),
        conditions: chosen
            .iter()
            .zip(&map.verdicts)
            .map(|(c, verdicts)| ConditionMap {
                name: c.name().to_string(),
                feasible: verdicts.iter().map(|v| v.feasible).collect(),
                margin: verdicts.iter().map(|v| v.margin).collect(),
            })
            .collect(),
        feasible: map.all.iter().map(|v| v.feasible).collect(),
        feasible_fraction: map.feasible_fraction,
        volume_m3: map.volume_m3.unwrap_or(0.0),
        elapsed_ms: elapsed * 1e3,
        poses_per_second: map.poses.len() as f64 / elapsed.max(1e-9),
    })
}

/// A workspace error as bad input at its field (every message starts `FIELD: `).
fn field_error(e: WorkspaceError) -> BadInput {
    let message = e.to_string();
    let path = message.split_once(": ").map(|(f, _)| f.to_string());
    BadInput { message, path }
}
