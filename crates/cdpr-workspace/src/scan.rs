//! Evaluating several conditions over many poses within a wall-time budget, with a
//! progress count: what `cdpr workspace` runs.
//!
//! Poses are evaluated in chunks of [`CHUNK`] with rayon, each verdict through
//! [`Condition::evaluate_within`]: the budget is checked before every chunk, and inside a
//! pose every [`crate::condition::INNER_CHECK_EVERY`] inner evaluations of a condition of
//! many (the orientations of a [`crate::TotalOrientation`], the vertices of a
//! [`crate::WrenchFeasibility`]), so a scan stops within one chunk of cheap poses, or a
//! few inner evaluations of a costly one, per thread of its limit
//! ([`WorkspaceError::TimeLimit`], nothing of the map kept). The result is in pose order
//! whatever the thread count.
//! [`PositionGrid::map_conditions`] maps a list of conditions over a grid: every condition
//! at every pose once, their conjunction's verdict from those, and the ray-bisected volume
//! of the conjunction (its bisection checks the budget the same way: before every line,
//! and inside a costly pose).

use crate::condition::{All, Condition, Verdict};
use crate::error::{TIME_LIMIT_MAP, TIME_LIMIT_VOLUME, WorkspaceError, at_most};
use crate::map::{LineInterval, PositionGrid};
use cdpr_model::Pose;
use cdpr_model::budget::Budget;
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Poses per chunk of work handed to a thread, between two budget checks (and counted by
/// the progress bar).
pub const CHUNK: usize = 256;

/// The most poses one scan may hold (about 0.25 GB of poses and verdicts).
pub const MAX_POSES: usize = 4_000_000;

/// How a scan is bounded and watched.
#[derive(Debug, Default, Clone, Copy)]
pub struct Scan<'a> {
    /// Stop with [`WorkspaceError::TimeLimit`] once spent; `None` runs to the end. One
    /// budget may serve several scans (and a [`crate::ReconfigurableWorkspace::map`]) of
    /// one command: it is started once and never restarted.
    pub budget: Option<Budget>,
    /// Incremented by the number of poses of each chunk evaluated (for a progress bar).
    pub progress: Option<&'a AtomicUsize>,
}

impl Scan<'_> {
    /// The error for `part` cut short by the budget.
    fn time_limit(&self, part: &'static str) -> WorkspaceError {
        WorkspaceError::TimeLimit {
            seconds: self.budget.map_or(0.0, |b| b.limit().as_secs_f64()),
            part,
        }
    }

    /// Whether the budget is spent (checked between chunks and lines).
    fn spent(&self) -> bool {
        self.budget.is_some_and(|b| b.exceeded())
    }

    /// `condition` at `pose` within the budget, `None` once it is spent.
    fn verdict(&self, condition: &dyn Condition, pose: &Pose) -> Option<Verdict> {
        match &self.budget {
            Some(b) => condition.evaluate_within(pose, b),
            None => Some(condition.evaluate(pose)),
        }
    }
}

/// At most [`MAX_POSES`] poses: `count` is checked, naming `field`.
///
/// # Errors
/// [`WorkspaceError::TooMany`].
///
/// ```
/// use cdpr_workspace::scan::check_pose_count;
/// assert!(check_pose_count("grid", 1000).is_ok());
/// assert!(check_pose_count("grid", usize::MAX).unwrap_err().to_string().starts_with("grid:"));
/// ```
pub fn check_pose_count(field: &str, count: usize) -> Result<(), WorkspaceError> {
    at_most(field, count, MAX_POSES)
}

/// Every condition at every pose: `out[c][i]` is condition `c` at `poses[i]`.
///
/// # Errors
/// [`WorkspaceError::TimeLimit`] once the budget is spent.
///
/// ```
/// use cdpr_model::Scene;
/// use cdpr_workspace::{Condition, StaticFeasibility, WrenchClosure};
/// use cdpr_workspace::scan::{Scan, evaluate};
/// let scene = Scene::from_json_str(cdpr_model::examples::S1_STORY).unwrap();
/// let (s, c) = (StaticFeasibility::new(&scene.robot, &scene.load), WrenchClosure::new(&scene.robot));
/// let poses = vec![scene.default_pose().unwrap(); 3];
/// let out = evaluate(&poses, &[&s, &c], &Scan::default()).unwrap();
/// assert_eq!(out[1][2], c.evaluate(&poses[2]));
/// ```
pub fn evaluate(
    poses: &[Pose],
    conditions: &[&dyn Condition],
    scan: &Scan,
) -> Result<Vec<Vec<Verdict>>, WorkspaceError> {
    let chunks: Vec<Vec<Vec<Verdict>>> = poses
        .par_chunks(CHUNK)
        .map(|chunk| {
            if scan.spent() {
                return Err(scan.time_limit(TIME_LIMIT_MAP));
            }
            let out = conditions
                .iter()
                .map(|c| {
                    chunk
                        .iter()
                        .map(|p| scan.verdict(*c, p))
                        .collect::<Option<Vec<Verdict>>>()
                })
                .collect::<Option<Vec<_>>>()
                .ok_or_else(|| scan.time_limit(TIME_LIMIT_MAP))?;
            if let Some(p) = scan.progress {
                p.fetch_add(chunk.len(), Ordering::Relaxed);
            }
            Ok(out)
        })
        .collect::<Result<_, WorkspaceError>>()?;
    let mut out: Vec<Vec<Verdict>> = vec![Vec::with_capacity(poses.len()); conditions.len()];
    for chunk in chunks {
        for (c, verdicts) in chunk.into_iter().enumerate() {
            out[c].extend(verdicts);
        }
    }
    Ok(out)
}

/// The conjunction's verdict at each pose from the conditions' verdicts (as [`All`]).
///
/// ```
/// use cdpr_workspace::Verdict;
/// use cdpr_workspace::scan::conjunction;
/// let a = vec![Verdict::from_margin(1.0), Verdict::from_margin(-1.0)];
/// let b = vec![Verdict::from_margin(0.5), Verdict::from_margin(2.0)];
/// let all = conjunction(&[a, b]);
/// assert_eq!(all, vec![Verdict::from_margin(0.5), Verdict::from_margin(-1.0)]);
/// ```
pub fn conjunction(per_condition: &[Vec<Verdict>]) -> Vec<Verdict> {
    let n = per_condition.first().map_or(0, Vec::len);
    (0..n)
        .map(|i| {
            let feasible = per_condition.iter().all(|v| v[i].feasible);
            let margin = per_condition
                .iter()
                .map(|v| v[i].margin)
                .fold(f64::INFINITY, f64::min);
            Verdict {
                feasible,
                margin: if margin.is_finite() { margin } else { 0.0 },
            }
        })
        .collect()
}

/// Several conditions mapped over one set of poses.
#[derive(Debug, Clone, PartialEq)]
pub struct ConditionMap {
    /// The poses, in order.
    pub poses: Vec<Pose>,
    /// `verdicts[c][i]`: condition `c` at pose `i`.
    pub verdicts: Vec<Vec<Verdict>>,
    /// The conjunction at each pose.
    pub all: Vec<Verdict>,
    /// Poses where the conjunction holds over all poses.
    pub feasible_fraction: f64,
    /// The conjunction's feasible intervals along the x lines (position grids only).
    pub intervals: Vec<LineInterval>,
    /// The conjunction's ray-bisected volume, m³ (position grids only).
    pub volume_m3: Option<f64>,
}

impl ConditionMap {
    /// Every condition at every pose of a list (an orientation workspace, say): no
    /// intervals, no volume.
    ///
    /// # Errors
    /// As [`evaluate`], and [`WorkspaceError::TooMany`] beyond [`MAX_POSES`].
    pub fn over_poses(
        poses: Vec<Pose>,
        conditions: &[&dyn Condition],
        scan: &Scan,
    ) -> Result<Self, WorkspaceError> {
        check_pose_count("poses", poses.len())?;
        let verdicts = evaluate(&poses, conditions, scan)?;
        let all = conjunction(&verdicts);
        let feasible = all.iter().filter(|v| v.feasible).count();
        Ok(ConditionMap {
            feasible_fraction: feasible as f64 / poses.len().max(1) as f64,
            poses,
            verdicts,
            all,
            intervals: Vec::new(),
            volume_m3: None,
        })
    }
}

impl PositionGrid {
    /// Maps `conditions` over the grid (each once per pose, rayon-parallel, in grid order)
    /// and bisects the conjunction's x-line boundaries to `tolerance` (m) for its volume.
    ///
    /// # Errors
    /// [`WorkspaceError::TooMany`] beyond [`MAX_POSES`], [`WorkspaceError::TimeLimit`]
    /// once the budget is spent.
    ///
    /// ```
    /// use cdpr_model::Scene;
    /// use cdpr_workspace::{All, PositionGrid, StaticFeasibility, WrenchClosure};
    /// use cdpr_workspace::scan::Scan;
    /// let scene = Scene::from_json_str(cdpr_model::examples::S1_STORY).unwrap();
    /// let ws = scene.workspace.unwrap();
    /// let grid = PositionGrid::new(ws.min, ws.max, [4, 3, 3], Default::default()).unwrap();
    /// let (s, c) = (StaticFeasibility::new(&scene.robot, &scene.load), WrenchClosure::new(&scene.robot));
    /// let m = grid.map_conditions(&[&s, &c], 1e-6, &Scan::default()).unwrap();
    /// // The same as mapping the conjunction alone.
    /// let one = grid.map(&All { conditions: vec![&s, &c] }, 1e-6);
    /// assert_eq!(m.all, one.verdicts);
    /// assert_eq!(m.volume_m3, Some(one.volume_m3));
    /// ```
    pub fn map_conditions(
        &self,
        conditions: &[&dyn Condition],
        tolerance: f64,
        scan: &Scan,
    ) -> Result<ConditionMap, WorkspaceError> {
        let n = self.cells.iter().try_fold(1usize, |a, &c| a.checked_mul(c));
        check_pose_count("grid", n.unwrap_or(usize::MAX))?;
        let poses: Vec<Pose> = (0..self.len()).map(|i| self.pose(i)).collect();
        let mut map = ConditionMap::over_poses(poses, conditions, scan)?;
        let all = All {
            conditions: conditions.to_vec(),
        };
        let [nx, ny, nz] = self.cells;
        let rows: Vec<(usize, usize)> =
            (0..nz).flat_map(|k| (0..ny).map(move |j| (j, k))).collect();
        let at = |p: &Pose| scan.verdict(&all, p);
        let lines: Vec<Vec<LineInterval>> = rows
            .par_iter()
            .map(|&(j, k)| {
                if scan.spent() {
                    return Err(scan.time_limit(TIME_LIMIT_VOLUME));
                }
                let line = &map.all[nx * (j + ny * k)..nx * (j + ny * k + 1)];
                self.line_intervals(&at, line, j, k, tolerance)
                    .ok_or_else(|| scan.time_limit(TIME_LIMIT_VOLUME))
            })
            .collect::<Result<_, WorkspaceError>>()?;
        map.intervals = lines.into_iter().flatten().collect();
        let h = self.spacing();
        // A fold from +0 (an empty `sum` of f64 is −0).
        let length = map
            .intervals
            .iter()
            .fold(0.0, |a, iv| a + (iv.end - iv.start));
        map.volume_m3 = Some(length * h.y * h.z);
        Ok(map)
    }
}
