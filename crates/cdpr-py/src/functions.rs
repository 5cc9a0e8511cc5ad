//! The module's functions: `tension` at one pose; the vectorised `static_feasibility`,
//! `tensions`, `clearances` and `cable_clearances` over an `(N, 6)` or `(N, 3)` array of
//! poses (the GIL released, rayon over the poses, results in input order, the same on any
//! number of threads); `workspace` (a map over a grid); `plan` and `run`. Dicts mirror
//! the CLI's `--json` objects.

use crate::classes::Scene;
use crate::convert::{self, dict_with_arrays, rows_out, vec_out};
use crate::core;
use crate::errors::OrRaise;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The arrays of the `tension` dict.
const TENSION_ARRAYS: &[&str] = &[
    "pose",
    "t_particular",
    "null_basis",
    "t_min",
    "t_max",
    "wrench",
    "interval",
    "polygon",
    "centroid",
    "lambda",
    "tensions",
];

/// The arrays of the `plan` and `run` dicts.
const PATH_ARRAYS: &[&str] = &[
    "raw_path",
    "path",
    "cost_history",
    "points",
    "final_anchors",
];

fn pose_or_default(
    py: Python<'_>,
    scene: &Scene,
    pose: Option<&Bound<'_, PyAny>>,
) -> PyResult<core::Pose> {
    match pose {
        Some(p) => convert::pose(p, "pose"),
        None => core::default_pose(&scene.scene)
            .ok_or_else(|| core::BadInput {
                message: "pose: not given, and the scene names no pose (no `poses`, no `task`)"
                    .into(),
                path: Some("pose".into()),
            })
            .or_raise(py),
    }
}

/// The tension distribution at `pose` (default: the scene's default pose) with `method`
/// (`clip` default, `pairwise` (alias `cui`), `qp`, `closed-form`, `improved-closed-form`) and `policy`
/// (`centroid`, `min-norm`, `min-sum`, `interval-midpoint`, `nearest-mid`; default by
/// redundancy): the dict of `cdpr tension --json` — `status` (`ok`, `infeasible`,
/// `rank_deficient`, `closed_form_failed`), `feasible`, `tensions` (N), `t_particular`,
/// `null_basis`, `interval` (r = 1) or `polygon`, `polygon_area`, `centroid` (r = 2,
/// λ in N), `lambda`, `active`, the bounds and the wrench.
#[pyfunction]
#[pyo3(signature = (scene, pose=None, method=None, policy=None))]
fn tension<'py>(
    py: Python<'py>,
    scene: &Bound<'py, Scene>,
    pose: Option<&Bound<'py, PyAny>>,
    method: Option<&str>,
    policy: Option<&str>,
) -> PyResult<Bound<'py, PyDict>> {
    let s = scene.get();
    let p = pose_or_default(py, s, pose)?;
    let v = core::tension(&s.scene, &p, method, policy).or_raise(py)?;
    dict_with_arrays(py, &v, TENSION_ARRAYS)
}

/// `(feasible, margin)` of [`static_feasibility`].
type Feasibility<'py> = (
    Bound<'py, PyArray1<bool>>,
    Option<Bound<'py, PyArray1<f64>>>,
);

/// Static feasibility at each of `poses` ((N, 6) or (N, 3); m, rad): `(feasible,
/// margin)`, `feasible[i]` whether tensions within the bounds balance gravity and the
/// scene's load, `margin[i]` (N) the largest least slack of the balancing tensions to
/// their bounds — ≥ 0 where feasible, ≤ 0 where not, −inf where J loses rank; with
/// `margin=False` the margin is skipped (`(feasible, None)`, much faster).
#[pyfunction]
#[pyo3(signature = (scene, poses, *, margin=true))]
fn static_feasibility<'py>(
    py: Python<'py>,
    scene: &Bound<'py, Scene>,
    poses: &Bound<'py, PyAny>,
    margin: bool,
) -> PyResult<Feasibility<'py>> {
    let s = scene.get();
    let poses = convert::poses(poses)?;
    let out = py
        .detach(|| core::static_feasibility(&s.scene, &poses, margin))
        .or_raise(py)?;
    let (feasible, margins): (Vec<bool>, Vec<f64>) = out.into_iter().unzip();
    Ok((
        feasible.into_pyarray(py),
        margin.then(|| vec_out(py, margins)),
    ))
}

/// The tensions `tension` chooses at each of `poses` (same `method` and `policy`): an
/// (N, m) array in N, a row of NaN where no tensions exist (infeasible, J rank-deficient,
/// a failing closed form) — the one place NaN is an answer.
#[pyfunction]
#[pyo3(signature = (scene, poses, method=None, policy=None))]
fn tensions<'py>(
    py: Python<'py>,
    scene: &Bound<'py, Scene>,
    poses: &Bound<'py, PyAny>,
    method: Option<&str>,
    policy: Option<&str>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let s = scene.get();
    let m = core::cable_count(&s.scene.scene.robot);
    let poses = convert::poses(poses)?;
    let rows = py
        .detach(|| core::tensions(&s.scene, &poses, method, policy))
        .or_raise(py)?;
    let flat: Vec<f64> = rows
        .into_iter()
        .flat_map(|r| r.unwrap_or_else(|| vec![f64::NAN; m]))
        .collect();
    Ok(rows_out(py, flat, m))
}

/// Distances at every pose (see [`core::clearances`]), the GIL released.
fn clearance_rows(
    py: Python<'_>,
    scene: &Bound<'_, Scene>,
    poses: &Bound<'_, PyAny>,
    cables: bool,
) -> PyResult<Vec<f64>> {
    let s = scene.get();
    let poses = convert::poses(poses)?;
    let rows = py
        .detach(|| core::clearances(&s.scene, &poses, cables))
        .or_raise(py)?;
    Ok(rows.concat())
}

/// The platform's signed distance to the nearest obstacle at each of `poses`: (N,), m
/// (negative = overlapping, inf without obstacles); as `cdpr clearance`'s `platform`.
#[pyfunction]
fn clearances<'py>(
    py: Python<'py>,
    scene: &Bound<'py, Scene>,
    poses: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    Ok(vec_out(py, clearance_rows(py, scene, poses, false)?))
}

/// Each cable's signed distance to the nearest obstacle at each of `poses`: (N, m), m;
/// as `cdpr clearance`'s `cables`.
#[pyfunction]
fn cable_clearances<'py>(
    py: Python<'py>,
    scene: &Bound<'py, Scene>,
    poses: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let m = core::cable_count(&scene.get().scene.scene.robot);
    Ok(rows_out(py, clearance_rows(py, scene, poses, true)?, m))
}

/// The workspace map of `conditions` (names, all of which must hold: `static`,
/// `wrench-feasible`, `wrench-closure`, `interference`, `stiffness`; default the scene's
/// `workspace_analysis.conditions`, else `["static"]`) over a `grid` `(nx, ny, nz)` of
/// cells (default `workspace_analysis.grid`, else 10, 10, 10) spanning `box` (`(xmin,
/// ymin, zmin, xmax, ymax, zmax)`, m; default the scene's `workspace`), at `orientation`
/// (roll, pitch, yaw, rad; default `workspace_analysis.orientation`, else zero).
/// `wrench-feasible` takes `wrench_box` (the n lower, then the n upper bounds, N and
/// N·m) or `wrench_vertices` ((k, n), N and N·m), else `workspace_analysis.wrench_set`;
/// `stiffness` asks for a least eigenvalue of K of `stiffness_threshold` (N/m; default
/// `workspace_analysis.stiffness_threshold`, else 0). The dict of `cdpr workspace --json`
/// — `poses` (N, 6) in m and rad, `conditions` {name: {`feasible`: bool (N,), `margin`:
/// float (N,)}} (margins in N for `static`, `wrench-feasible`, `wrench-closure`; m for
/// `interference`; N/m for `stiffness`), `feasible` bool (N,) (every condition holds),
/// `feasible_fraction`, `volume_m3` (ray-bisected, m³), `elapsed_ms`, `poses_per_second`.
/// The GIL is released; rayon maps the grid. Raises NoSolution when
/// `workspace_analysis.time_limit` runs out.
#[pyfunction]
#[pyo3(signature = (scene, grid=None, conditions=None, r#box=None, orientation=None,
                    wrench_box=None, wrench_vertices=None, stiffness_threshold=None))]
#[allow(clippy::too_many_arguments)] // one per `cdpr workspace` flag
fn workspace<'py>(
    py: Python<'py>,
    scene: &Bound<'py, Scene>,
    grid: Option<(usize, usize, usize)>,
    conditions: Option<Vec<String>>,
    r#box: Option<&Bound<'py, PyAny>>,
    orientation: Option<&Bound<'py, PyAny>>,
    wrench_box: Option<&Bound<'py, PyAny>>,
    wrench_vertices: Option<&Bound<'py, PyAny>>,
    stiffness_threshold: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let s = scene.get();
    let fixed = |v: Option<&Bound<'py, PyAny>>, what: &str, len: Option<usize>| {
        v.map(|v| convert::vector(v, what, len)).transpose()
    };
    let vertices = match wrench_vertices {
        Some(v) => {
            let (shape, data) = convert::array(v, "wrench_vertices")?;
            let width = match shape[..] {
                [_, n] => n,
                _ => {
                    let e = core::BadInput {
                        message: format!(
                            "wrench_vertices: expected a (k, n) array, got {} dimensions",
                            shape.len()
                        ),
                        path: Some("wrench_vertices".into()),
                    };
                    return Err(crate::errors::bad_input(py, e));
                }
            };
            Some(data.chunks(width.max(1)).map(<[f64]>::to_vec).collect())
        }
        None => None,
    };
    let query = core::WorkspaceQuery {
        grid: grid.map(|g| [g.0, g.1, g.2]),
        conditions,
        bbox: fixed(r#box, "box", Some(6))?.map(|v| std::array::from_fn(|i| v[i])),
        orientation: fixed(orientation, "orientation", Some(3))?
            .map(|v| std::array::from_fn(|i| v[i])),
        wrench_box: fixed(wrench_box, "wrench_box", None)?,
        wrench_vertices: vertices,
        stiffness_threshold,
    };
    let map = py
        .detach(|| core::workspace(&s.scene, &query))
        .or_raise(py)?;
    let dict = PyDict::new(py);
    dict.set_item("status", "ok")?;
    dict.set_item("map", "position")?;
    let flat: Vec<f64> = map.poses.iter().flatten().copied().collect();
    dict.set_item("poses", rows_out(py, flat, 6))?;
    let per = PyDict::new(py);
    for c in map.conditions {
        let entry = PyDict::new(py);
        entry.set_item("feasible", c.feasible.into_pyarray(py))?;
        entry.set_item("margin", vec_out(py, c.margin))?;
        per.set_item(c.name, entry)?;
    }
    dict.set_item("conditions", per)?;
    dict.set_item("feasible", map.feasible.into_pyarray(py))?;
    dict.set_item("feasible_fraction", map.feasible_fraction)?;
    dict.set_item("volume_m3", map.volume_m3)?;
    dict.set_item("elapsed_ms", map.elapsed_ms)?;
    dict.set_item("poses_per_second", map.poses_per_second)?;
    Ok(dict)
}

/// Plans the scene's task (`cdpr plan`): `seed`, `planner` (`rrt-star-apf`, `rrt-star`,
/// `rrt-connect`) and `shortcut` (`greedy`, `taut`) override the scene's. The dict of `cdpr plan
/// --json` (paths as (k, 3) arrays in m); raises NoSolution when no path reaches the goal.
#[pyfunction]
#[pyo3(signature = (scene, seed=None, planner=None, shortcut=None))]
fn plan<'py>(
    py: Python<'py>,
    scene: &Bound<'py, Scene>,
    seed: Option<u64>,
    planner: Option<&str>,
    shortcut: Option<&str>,
) -> PyResult<Bound<'py, PyDict>> {
    let s = scene.get();
    let v = py
        .detach(|| core::plan(&s.scene, seed, planner, shortcut))
        .or_raise(py)?;
    dict_with_arrays(py, &v, PATH_ARRAYS)
}

/// The whole pipeline (`cdpr run`): plan, discretise, walk the path and reconfigure the
/// anchors; `mode` `paper` or `look-ahead` (up to `horizon` segments). The dict of `cdpr
/// run --json`; raises NoSolution when no path or no anchors are found.
#[pyfunction]
#[pyo3(signature = (scene, mode="paper", horizon=40, planner=None, seed=None))]
fn run<'py>(
    py: Python<'py>,
    scene: &Bound<'py, Scene>,
    mode: &str,
    horizon: usize,
    planner: Option<&str>,
    seed: Option<u64>,
) -> PyResult<Bound<'py, PyDict>> {
    let s = scene.get();
    let v = py
        .detach(|| core::run(&s.scene, mode, horizon, planner, seed))
        .or_raise(py)?;
    dict_with_arrays(py, &v, PATH_ARRAYS)
}

/// Adds the functions to the module.
///
/// # Errors
/// Only when Python cannot allocate.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(tension, m)?)?;
    m.add_function(wrap_pyfunction!(static_feasibility, m)?)?;
    m.add_function(wrap_pyfunction!(tensions, m)?)?;
    m.add_function(wrap_pyfunction!(clearances, m)?)?;
    m.add_function(wrap_pyfunction!(cable_clearances, m)?)?;
    m.add_function(wrap_pyfunction!(workspace, m)?)?;
    m.add_function(wrap_pyfunction!(plan, m)?)?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    Ok(())
}
