//! The files `cdpr view` reads beside the scene — the `--json` outputs of `cdpr plan` and
//! `cdpr run`, and a workspace map — each checked against the scene: the fingerprint, the
//! number of cables, and the lengths of the arrays. Errors name the file and the JSON path.

use anyhow::{Context, anyhow, bail};
use cdpr_model::{Pose, Robot};
use cdpr_plan::to_arrays;
use cdpr_scene::SceneFile;
use nalgebra::Vector3;
use serde::Deserialize;
use serde::de::DeserializeOwned;
use std::collections::BTreeMap;
use std::path::Path;

/// A plan: the raw and the shortened path.
#[derive(Debug, Clone)]
pub struct Plan {
    /// The planner's status (`exact_solution`, `timeout`, …).
    pub status: String,
    /// The tree's path.
    pub raw_path: Option<Vec<Vector3<f64>>>,
    /// The shortened path.
    pub path: Option<Vec<Vector3<f64>>>,
    /// How it was shortened (`greedy`, `taut`).
    pub shortcut: String,
    /// The band's lower limit the plan kept, m.
    pub x_lower: Option<f64>,
}

/// One segment of a run: the anchors along it, and whether they moved at its start.
#[derive(Debug, Clone)]
pub struct RunSegment {
    /// The anchors, m.
    pub anchors: Vec<Vector3<f64>>,
    /// Moved at point `index`, before this segment.
    pub reconfigured: bool,
}

/// A run: its paths, the discretised points and the segments between them.
#[derive(Debug, Clone)]
pub struct Run {
    /// The plan's paths as the run planned them.
    pub plan: Plan,
    /// The discretised path's points.
    pub points: Vec<Pose>,
    /// Segment `k` runs from point `k` to `k + 1`.
    pub segments: Vec<RunSegment>,
}

impl Run {
    /// How many times the anchors moved.
    pub fn reconfigurations(&self) -> usize {
        self.segments.iter().filter(|s| s.reconfigured).count()
    }
}

/// A workspace map's verdict on whether some anchor configuration helps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Reach {
    /// Feasible with the initial anchors.
    Fixed,
    /// Feasible only with other anchors.
    AfterReconfiguration,
    /// The search found none.
    NoneFound,
    /// Proven: no anchors make it feasible.
    ProvenNone,
}

/// One condition's verdicts and margins over a map's poses.
#[derive(Debug, Clone, Deserialize)]
pub struct ConditionMap {
    /// Per pose.
    pub feasible: Vec<bool>,
    /// Per pose: how far inside (N for the static and wrench conditions, m for geometric).
    pub margin: Vec<f64>,
}

/// A workspace map: the JSON `cdpr workspace --json` prints.
#[derive(Debug, Clone, Deserialize)]
pub struct WorkspaceMap {
    /// N × 6: x, y, z (m), roll, pitch, yaw (rad).
    pub poses: Vec<[f64; 6]>,
    /// Condition name → verdicts and margins.
    pub conditions: BTreeMap<String, ConditionMap>,
    /// Per pose, with `--reconfigurable`.
    #[serde(default)]
    pub reconfigurable: Option<Vec<Reach>>,
    /// The fingerprint of the scene it was computed from, when it carries one.
    #[serde(default)]
    pub scene_fingerprint: Option<String>,
}

/// The paths both `plan` and `run` outputs carry.
#[derive(Debug, Deserialize)]
struct PathsFile {
    #[serde(default)]
    raw_path: Option<Vec<[f64; 3]>>,
    #[serde(default)]
    path: Option<Vec<[f64; 3]>>,
}

#[derive(Debug, Deserialize)]
struct PlanFile {
    status: String,
    #[serde(flatten)]
    paths: PathsFile,
    #[serde(default)]
    shortcut: Option<String>,
    #[serde(default)]
    x_lower: Option<f64>,
    #[serde(default)]
    scene_fingerprint: Option<String>,
}

#[derive(Debug, Deserialize)]
struct SegmentFile {
    anchors: Vec<[f64; 3]>,
    reconfigured: bool,
}

#[derive(Debug, Deserialize)]
struct RunFile {
    status: String,
    #[serde(flatten)]
    paths: PathsFile,
    #[serde(default)]
    points: Vec<[f64; 6]>,
    #[serde(default)]
    reconfigurations: usize,
    #[serde(default)]
    segments: Vec<SegmentFile>,
    #[serde(default)]
    scene_fingerprint: Option<String>,
}

/// Reads `file` as JSON of type `T`; errors name the file and the JSON path.
fn read_json<T: DeserializeOwned>(file: &Path) -> anyhow::Result<T> {
    let text =
        std::fs::read_to_string(file).with_context(|| format!("cannot read {}", file.display()))?;
    let de = &mut serde_json::Deserializer::from_str(&text);
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        anyhow!("{}: {path}: {}", file.display(), e.into_inner())
    })
}

/// Fails unless `found` is the scene's fingerprint.
fn check_fingerprint(
    file: &Path,
    found: Option<&str>,
    scene: &str,
    command: &str,
) -> anyhow::Result<()> {
    match found {
        None => bail!(
            "{}: scene_fingerprint: missing; this is not the output of `cdpr {command} SCENE --json` of this cdpr (rerun it)",
            file.display()
        ),
        Some(f) if f != scene => bail!(
            "{}: scene_fingerprint: {f} is not the scene's ({scene}): it was computed from another scene, or the scene changed since (rerun `cdpr {command} SCENE --json`)",
            file.display()
        ),
        Some(_) => Ok(()),
    }
}

fn points(v: Option<Vec<[f64; 3]>>) -> Option<Vec<Vector3<f64>>> {
    v.map(|p| p.into_iter().map(Vector3::from).collect())
}

/// Reads a `cdpr plan --json` output and checks it belongs to the scene.
pub fn read_plan(file: &Path, fingerprint: &str) -> anyhow::Result<Plan> {
    let plan: PlanFile = read_json(file)?;
    check_fingerprint(file, plan.scene_fingerprint.as_deref(), fingerprint, "plan")?;
    Ok(Plan {
        status: plan.status,
        raw_path: points(plan.paths.raw_path),
        path: points(plan.paths.path),
        shortcut: plan.shortcut.unwrap_or_else(|| "greedy".into()),
        x_lower: plan.x_lower,
    })
}

/// Plans the scene here, as `cdpr plan SCENE` does (the scene's planner settings, with
/// the cables when `reconfig.cable_aware_planning`).
pub fn plan_here(doc: &SceneFile, file: &Path) -> anyhow::Result<Plan> {
    let cables = doc.reconfig_settings().cable_aware_planning;
    let report = crate::commands::plan::plan_file(doc, &doc.planner_settings(), cables, false)
        .map_err(|e| anyhow!("{}: {e}", file.display()))?;
    if report.path.is_none() {
        eprintln!(
            "warning: {}: the planner found no path ({}); the page shows the scene without one",
            file.display(),
            report.status.name()
        );
    }
    let shortcut = serde_json::to_value(report.shortcut)
        .ok()
        .and_then(|v| v.as_str().map(String::from))
        .unwrap_or_default();
    Ok(Plan {
        status: report.status.name().into(),
        raw_path: points(report.raw_path.as_ref().map(to_arrays)),
        path: points(report.path.as_ref().map(to_arrays)),
        shortcut,
        x_lower: Some(report.settings.band[0]),
    })
}

/// Reads a `cdpr run --json` output and checks it against the scene: the fingerprint,
/// one anchor per cable in every segment, one segment between each two points, and
/// anchors that change only where the run says it reconfigured.
pub fn read_run(file: &Path, fingerprint: &str, robot: &Robot) -> anyhow::Result<Run> {
    let run: RunFile = read_json(file)?;
    let name = file.display();
    if run.status != "ok" {
        bail!(
            "{name}: status: `{}`: the run reached no goal, so there is nothing to follow (view the scene with --plan instead)",
            run.status
        );
    }
    let m = robot.cable_count();
    for (k, s) in run.segments.iter().enumerate() {
        if s.anchors.len() != m {
            bail!(
                "{name}: segments[{k}].anchors: {} anchors, but the scene has {m} cables: the run is of another robot",
                s.anchors.len()
            );
        }
    }
    check_fingerprint(file, run.scene_fingerprint.as_deref(), fingerprint, "run")?;
    if run.points.len() != run.segments.len() + 1 {
        bail!(
            "{name}: points: {} points for {} segments (need one more point than segments)",
            run.points.len(),
            run.segments.len()
        );
    }
    let mut current: Vec<Vector3<f64>> = robot.anchors();
    let mut segments = Vec::with_capacity(run.segments.len());
    for (k, s) in run.segments.into_iter().enumerate() {
        let anchors: Vec<Vector3<f64>> = s.anchors.into_iter().map(Vector3::from).collect();
        let moved = anchors
            .iter()
            .zip(&current)
            .map(|(a, b)| (a - b).norm())
            .fold(0.0, f64::max);
        if !s.reconfigured && moved > 1e-9 {
            bail!(
                "{name}: segments[{k}].anchors: {moved:.3e} m from the anchors before it, but `reconfigured` is false"
            );
        }
        current.clone_from(&anchors);
        segments.push(RunSegment {
            anchors,
            reconfigured: s.reconfigured,
        });
    }
    let out = Run {
        plan: Plan {
            status: "exact_solution".into(),
            raw_path: points(run.paths.raw_path),
            path: points(run.paths.path),
            shortcut: String::new(),
            x_lower: None,
        },
        points: run.points.into_iter().map(Pose::from_array).collect(),
        segments,
    };
    if out.reconfigurations() != run.reconfigurations {
        bail!(
            "{name}: reconfigurations: {} but {} segments are marked reconfigured",
            run.reconfigurations,
            out.reconfigurations()
        );
    }
    Ok(out)
}

/// Reads a workspace map and checks that every array has one entry per pose.
pub fn read_workspace(file: &Path, fingerprint: &str) -> anyhow::Result<WorkspaceMap> {
    let map: WorkspaceMap = read_json(file)?;
    let name = file.display();
    if let Some(f) = map.scene_fingerprint.as_deref() {
        check_fingerprint(file, Some(f), fingerprint, "workspace")?;
    }
    let n = map.poses.len();
    if map.conditions.is_empty() {
        bail!("{name}: conditions: empty; the map needs at least one condition");
    }
    for (c, v) in &map.conditions {
        for (field, len) in [("feasible", v.feasible.len()), ("margin", v.margin.len())] {
            if len != n {
                bail!("{name}: conditions.{c}.{field}: {len} entries for {n} poses");
            }
        }
    }
    match &map.reconfigurable {
        Some(r) if r.len() != n => {
            bail!("{name}: reconfigurable: {} entries for {n} poses", r.len())
        }
        _ => {}
    }
    Ok(map)
}
