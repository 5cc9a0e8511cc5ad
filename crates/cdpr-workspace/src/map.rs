//! Maps over a grid of positions at a fixed orientation, and the feasible volume from
//! ray bisection along the grid's x lines.
//!
//! The grid is cell-centred: `n_x × n_y × n_z` cells over the box, one pose at each cell
//! centre, index `i + n_x·(j + n_y·k)`. Along each x line (fixed `j, k`) the verdict is
//! taken constant from the box face to the first centre and from the last centre to the
//! other face; between two neighbouring centres whose verdicts differ the boundary is
//! bisected to `tolerance`. The volume is `Σ_{j,k} (feasible length of line j,k)·h_y·h_z`,
//! which, unlike counting cells, is exact in x for any workspace whose x lines cross the
//! boundary at most once per cell (star-shaped or not).

use crate::condition::{Condition, Verdict};
use crate::error::WorkspaceError;
use cdpr_model::Pose;
use nalgebra::Vector3;
use rayon::prelude::*;

/// A box of positions split into cells, at one orientation.
#[derive(Debug, Clone, PartialEq)]
pub struct PositionGrid {
    /// Lower corner (m).
    pub min: Vector3<f64>,
    /// Upper corner (m).
    pub max: Vector3<f64>,
    /// Cells along x, y, z.
    pub cells: [usize; 3],
    /// Roll, pitch, yaw of every pose (rad).
    pub euler: Vector3<f64>,
}

/// A feasible interval `[start, end]` (m) along the x line through cell row `(j, k)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineInterval {
    /// Row index along y.
    pub j: usize,
    /// Row index along z.
    pub k: usize,
    /// Where the feasible interval starts (m).
    pub start: f64,
    /// Where it ends (m).
    pub end: f64,
}

/// A condition mapped over a [`PositionGrid`].
#[derive(Debug, Clone, PartialEq)]
pub struct MapResult {
    /// The poses, in grid order.
    pub poses: Vec<Pose>,
    /// One verdict per pose.
    pub verdicts: Vec<Verdict>,
    /// The feasible intervals along every x line, in `(k, j)` order.
    pub intervals: Vec<LineInterval>,
    /// Feasible cells over all cells.
    pub feasible_fraction: f64,
    /// The ray-bisected feasible volume (m³).
    pub volume_m3: f64,
}

impl PositionGrid {
    /// A grid, checked.
    ///
    /// # Errors
    /// [`WorkspaceError::EmptyGrid`] for a zero count, [`WorkspaceError::NonFinite`] or
    /// [`WorkspaceError::EmptyBox`] for a bad box.
    ///
    /// ```
    /// use cdpr_workspace::PositionGrid;
    /// use nalgebra::Vector3;
    /// let e = PositionGrid::new(Vector3::zeros(), Vector3::repeat(1.0), [2, 0, 2], Vector3::zeros());
    /// assert!(e.unwrap_err().to_string().contains("grid[1]"));
    /// ```
    pub fn new(
        min: Vector3<f64>,
        max: Vector3<f64>,
        cells: [usize; 3],
        euler: Vector3<f64>,
    ) -> Result<Self, WorkspaceError> {
        if let Some(a) = cells.iter().position(|&c| c == 0) {
            return Err(WorkspaceError::EmptyGrid {
                field: format!("grid[{a}]"),
                value: 0,
            });
        }
        for (name, v) in [
            ("box.min", &min),
            ("box.max", &max),
            ("orientation", &euler),
        ] {
            if let Some(i) = v.iter().position(|x| !x.is_finite()) {
                return Err(WorkspaceError::NonFinite {
                    field: format!("{name}[{i}]"),
                });
            }
        }
        if (0..3).any(|a| max[a] <= min[a]) {
            return Err(WorkspaceError::EmptyBox {
                field: "box".into(),
            });
        }
        Ok(PositionGrid {
            min,
            max,
            cells,
            euler,
        })
    }

    /// Cell sizes `h` (m).
    pub fn spacing(&self) -> Vector3<f64> {
        Vector3::from_fn(|a, _| (self.max[a] - self.min[a]) / self.cells[a] as f64)
    }

    /// Number of poses.
    pub fn len(&self) -> usize {
        self.cells.iter().product()
    }

    /// Whether the grid has no pose (never, once built by [`PositionGrid::new`]).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    fn pose_at_x(&self, x: f64, j: usize, k: usize) -> Pose {
        let h = self.spacing();
        let y = self.min.y + (j as f64 + 0.5) * h.y;
        let z = self.min.z + (k as f64 + 0.5) * h.z;
        Pose::new(Vector3::new(x, y, z), self.euler)
    }

    /// The pose at grid index `idx`.
    pub fn pose(&self, idx: usize) -> Pose {
        let [nx, ny, _] = self.cells;
        let (i, j, k) = (idx % nx, (idx / nx) % ny, idx / (nx * ny));
        let x = self.min.x + (i as f64 + 0.5) * self.spacing().x;
        self.pose_at_x(x, j, k)
    }

    /// Maps `condition` over the grid (rayon-parallel; the result does not depend on the
    /// thread count) and bisects line boundaries to `tolerance` (m).
    ///
    /// ```
    /// use cdpr_model::Scene;
    /// use cdpr_workspace::{PositionGrid, StaticFeasibility};
    /// let scene = Scene::from_json_str(include_str!("../../../fixtures/s1_story.json")).unwrap();
    /// let ws = scene.workspace.unwrap();
    /// let grid = PositionGrid::new(ws.min, ws.max, [4, 4, 4], Default::default()).unwrap();
    /// let c = StaticFeasibility::new(&scene.robot, &scene.load);
    /// let map = grid.map(&c, 1e-6);
    /// let cells = map.verdicts.iter().filter(|v| v.feasible).count();
    /// assert_eq!(map.feasible_fraction, cells as f64 / 64.0);
    /// let box_volume = (ws.max - ws.min).product();
    /// assert!(map.volume_m3 >= 0.0 && map.volume_m3 <= box_volume + 1e-9);
    /// ```
    pub fn map(&self, condition: &dyn Condition, tolerance: f64) -> MapResult {
        let poses = self.poses();
        let verdicts: Vec<Verdict> = poses.par_iter().map(|p| condition.evaluate(p)).collect();
        self.map_from_verdicts(verdicts, condition, tolerance)
    }

    /// The poses in grid order (index `i + n_x·(j + n_y·k)`).
    pub fn poses(&self) -> Vec<Pose> {
        (0..self.len()).map(|i| self.pose(i)).collect()
    }

    /// As [`PositionGrid::map`] with the verdicts at the cell centres already known (one
    /// per pose of [`PositionGrid::poses`], e.g. computed with more than a verdict per
    /// pose); `condition` is evaluated only to bisect the line boundaries.
    ///
    /// # Panics
    /// When `verdicts` does not hold one verdict per pose (a caller's bug, not input).
    ///
    /// ```
    /// use cdpr_model::Scene;
    /// use cdpr_workspace::{Condition, PositionGrid, StaticFeasibility};
    /// let scene = Scene::from_json_str(include_str!("../../../fixtures/s1_story.json")).unwrap();
    /// let ws = scene.workspace.unwrap();
    /// let grid = PositionGrid::new(ws.min, ws.max, [3, 3, 3], Default::default()).unwrap();
    /// let c = StaticFeasibility::new(&scene.robot, &scene.load);
    /// let verdicts = grid.poses().iter().map(|p| c.evaluate(p)).collect();
    /// assert_eq!(grid.map_from_verdicts(verdicts, &c, 1e-6), grid.map(&c, 1e-6));
    /// ```
    pub fn map_from_verdicts(
        &self,
        verdicts: Vec<Verdict>,
        condition: &dyn Condition,
        tolerance: f64,
    ) -> MapResult {
        let n = self.len();
        assert_eq!(verdicts.len(), n, "one verdict per grid pose");
        let poses = self.poses();
        let [nx, ny, nz] = self.cells;
        let rows: Vec<(usize, usize)> =
            (0..nz).flat_map(|k| (0..ny).map(move |j| (j, k))).collect();
        let intervals: Vec<LineInterval> = rows
            .par_iter()
            .flat_map_iter(|&(j, k)| {
                let line = &verdicts[nx * (j + ny * k)..nx * (j + ny * k + 1)];
                self.line_intervals(condition, line, j, k, tolerance)
            })
            .collect();
        let h = self.spacing();
        let volume_m3 = intervals.iter().map(|iv| iv.end - iv.start).sum::<f64>() * h.y * h.z;
        let feasible = verdicts.iter().filter(|v| v.feasible).count();
        MapResult {
            poses,
            verdicts,
            intervals,
            feasible_fraction: feasible as f64 / n as f64,
            volume_m3,
        }
    }

    fn line_intervals(
        &self,
        condition: &dyn Condition,
        line: &[Verdict],
        j: usize,
        k: usize,
        tolerance: f64,
    ) -> Vec<LineInterval> {
        let hx = self.spacing().x;
        let x_at = |i: usize| self.min.x + (i as f64 + 0.5) * hx;
        let mut out = Vec::new();
        let mut start = line[0].feasible.then_some(self.min.x);
        for i in 1..line.len() {
            if line[i].feasible == line[i - 1].feasible {
                continue;
            }
            let (mut a, mut b) = (x_at(i - 1), x_at(i));
            let a_feasible = line[i - 1].feasible;
            while b - a > tolerance {
                let mid = 0.5 * (a + b);
                if condition.evaluate(&self.pose_at_x(mid, j, k)).feasible == a_feasible {
                    a = mid;
                } else {
                    b = mid;
                }
            }
            let edge = 0.5 * (a + b);
            match start.take() {
                Some(s) => out.push(LineInterval {
                    j,
                    k,
                    start: s,
                    end: edge,
                }),
                None => start = Some(edge),
            }
        }
        if let Some(s) = start {
            out.push(LineInterval {
                j,
                k,
                start: s,
                end: self.max.x,
            });
        }
        out
    }
}
