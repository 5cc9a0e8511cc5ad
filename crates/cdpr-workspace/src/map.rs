//! Maps over a grid of positions at a fixed orientation, and the feasible volume from
//! the feasible intervals along the grid's x lines.
//!
//! The grid is cell-centred: `n_x × n_y × n_z` cells over the box, one pose at each cell
//! centre, index `i + n_x·(j + n_y·k)`. Along each x line (fixed `j, k`) the verdict is
//! taken constant from the box face to the first centre and from the last centre to the
//! other face; between two neighbouring centres whose verdicts differ the boundary is
//! bracketed to `tolerance` (by the ITP method on the margins: at most the evaluations of
//! bisection plus one, usually a third of them). The volume is `Σ_{j,k} (feasible length of line j,k)·h_y·h_z`,
//! which, unlike counting cells, is exact in x for any workspace whose x lines cross the
//! boundary at most once per cell (star-shaped or not).

use crate::condition::{Condition, Verdict};
use crate::error::WorkspaceError;
use cdpr_model::limits::check_range_vec;
use cdpr_model::{Aabb, Pose};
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
    /// A grid of `cells` over the box `[min, max]` (m) at the orientation `euler` (roll,
    /// pitch, yaw, rad), checked as the scene file's own fields are: every corner in
    /// [`cdpr_model::limits::COORDINATE`], `min ≤ max` on every axis, every angle in
    /// [`crate::settings::ANGLE`].
    ///
    /// **A flat axis** (`min[a] == max[a]`, as a planar robot's z, which a planar CASPR
    /// import writes) is a single layer of poses on that plane, whatever `cells[a]` asks:
    /// the grid's `cells[a]` is 1 there and its spacing 0. Such a box has no volume, so a
    /// map's `volume_m3` is 0 (the 3-D measure of a flat set); its `feasible_fraction`
    /// (over the one layer's cells) and, along x, its feasible intervals keep their meaning.
    ///
    /// # Errors
    /// [`WorkspaceError::EmptyGrid`] for a zero count; [`WorkspaceError::Model`] naming
    /// `box.min[k]`, `box.max[k]` or `orientation[k]` for a number out of range or not
    /// finite, or `box` for `min > max`.
    ///
    /// ```
    /// use cdpr_workspace::PositionGrid;
    /// use nalgebra::Vector3;
    /// let e = PositionGrid::new(Vector3::zeros(), Vector3::repeat(1.0), [2, 0, 2], Vector3::zeros());
    /// assert!(e.unwrap_err().to_string().contains("grid[1]"));
    /// let huge = Vector3::repeat(1e308);
    /// let e = PositionGrid::new(-huge, huge, [2, 2, 2], Vector3::zeros()).unwrap_err();
    /// assert!(e.to_string().starts_with("box.min[0]: must be in"), "{e}");
    /// // Flat in z: one layer at z = 0.5 however many cells are asked for along z.
    /// let flat = PositionGrid::new(Vector3::new(0.0, 0.0, 0.5), Vector3::new(2.0, 1.0, 0.5), [4, 2, 10], Vector3::zeros()).unwrap();
    /// assert_eq!((flat.cells, flat.len()), ([4, 2, 1], 8));
    /// assert!(flat.poses().iter().all(|p| p.position.z == 0.5));
    /// ```
    pub fn new(
        min: Vector3<f64>,
        max: Vector3<f64>,
        mut cells: [usize; 3],
        euler: Vector3<f64>,
    ) -> Result<Self, WorkspaceError> {
        if let Some(a) = cells.iter().position(|&c| c == 0) {
            return Err(WorkspaceError::EmptyGrid {
                field: format!("grid[{a}]"),
                value: 0,
            });
        }
        Aabb::new(min, max).validate("box")?;
        check_range_vec("orientation", &euler, crate::settings::ANGLE)?;
        for a in 0..3 {
            if max[a] == min[a] {
                cells[a] = 1;
            }
        }
        Ok(PositionGrid {
            min,
            max,
            cells,
            euler,
        })
    }

    /// Whether the box is flat (`min[a] == max[a]`) along some axis: then it has no
    /// volume and the maps' `volume_m3` is 0 (see [`PositionGrid::new`]).
    ///
    /// ```
    /// use cdpr_workspace::PositionGrid;
    /// use nalgebra::Vector3;
    /// let g = PositionGrid::new(Vector3::zeros(), Vector3::new(1.0, 1.0, 0.0), [3, 3, 3], Vector3::zeros()).unwrap();
    /// assert!(g.is_flat());
    /// ```
    pub fn is_flat(&self) -> bool {
        (0..3).any(|a| self.max[a] == self.min[a])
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
    /// thread count) and brackets line boundaries to `tolerance` (m).
    ///
    /// ```
    /// use cdpr_model::Scene;
    /// use cdpr_workspace::{PositionGrid, StaticFeasibility};
    /// let scene = Scene::from_json_str(cdpr_model::examples::S1_STORY).unwrap();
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
    /// let scene = Scene::from_json_str(cdpr_model::examples::S1_STORY).unwrap();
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
        let at = |p: &Pose| Some(condition.evaluate(p));
        let intervals: Vec<LineInterval> = rows
            .par_iter()
            .flat_map_iter(|&(j, k)| {
                let line = &verdicts[nx * (j + ny * k)..nx * (j + ny * k + 1)];
                // `at` always answers, so every line has its intervals.
                self.line_intervals(&at, line, j, k, tolerance)
                    .into_iter()
                    .flatten()
            })
            .collect();
        let h = self.spacing();
        // A fold from +0: an empty `sum` of f64 is −0, which would print as `-0`.
        let length = intervals.iter().fold(0.0, |a, iv| a + (iv.end - iv.start));
        let volume_m3 = length * h.y * h.z;
        let feasible = verdicts.iter().filter(|v| v.feasible).count();
        MapResult {
            poses,
            verdicts,
            intervals,
            feasible_fraction: feasible as f64 / n as f64,
            volume_m3,
        }
    }

    /// The feasible intervals of x line `(j, k)` from its verdicts `line`, each boundary
    /// bracketed with `condition` (a verdict, or `None` to give up: then `None`, as when a
    /// budget is spent).
    pub(crate) fn line_intervals(
        &self,
        condition: &(dyn Fn(&Pose) -> Option<Verdict> + Sync),
        line: &[Verdict],
        j: usize,
        k: usize,
        tolerance: f64,
    ) -> Option<Vec<LineInterval>> {
        let hx = self.spacing().x;
        let x_at = |i: usize| self.min.x + (i as f64 + 0.5) * hx;
        let mut out = Vec::new();
        let mut start = line[0].feasible.then_some(self.min.x);
        for i in 1..line.len() {
            if line[i].feasible == line[i - 1].feasible {
                continue;
            }
            let at = |x: f64| condition(&self.pose_at_x(x, j, k));
            let edge = boundary(
                &at,
                (x_at(i - 1), line[i - 1]),
                (x_at(i), line[i]),
                tolerance,
            )?;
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
        Some(out)
    }
}

/// The boundary between `a` (feasible or not, with its margin) and `b` (the other
/// verdict), to within `tolerance`, by the ITP method (Oliveira & Takahashi 2021): a
/// bracketing search that steps towards the regula-falsi point of the margins (which are
/// nearly linear near a boundary, so it converges superlinearly) but never takes more
/// evaluations than bisection plus one. The side of each trial point is its verdict;
/// where the margins do not change sign across the bracket it bisects. The middle of the
/// final bracket (width ≤ `tolerance`); `None` as soon as `at` gives up.
fn boundary(
    at: &dyn Fn(f64) -> Option<Verdict>,
    (mut a, va): (f64, Verdict),
    (mut b, vb): (f64, Verdict),
    tolerance: f64,
) -> Option<f64> {
    let a_feasible = va.feasible;
    // Signed so that the feasible side is positive, as the margins are.
    let (mut fa, mut fb) = (va.margin, vb.margin);
    let eps = 0.5 * tolerance;
    let width = b - a;
    if width <= 2.0 * eps {
        return Some(0.5 * (a + b));
    }
    let n_max = (width / (2.0 * eps)).log2().ceil().max(0.0) as i32 + 1;
    let kappa1 = 0.2 / width;
    let mut step = 0;
    // After `n_max` steps the bracket is ≤ 2ε (up to rounding, which the cap absorbs).
    while b - a > 2.0 * eps && step < n_max {
        let half = 0.5 * (a + b);
        let radius = eps * 2f64.powi(n_max - step) - 0.5 * (b - a);
        let delta = kappa1 * (b - a) * (b - a);
        let falsi = (b * fa - a * fb) / (fa - fb);
        let x = if (fa >= 0.0) != (fb >= 0.0) && falsi.is_finite() && falsi > a && falsi < b {
            let sigma = (half - falsi).signum();
            let truncated = if delta <= (half - falsi).abs() {
                falsi + sigma * delta
            } else {
                half
            };
            if (truncated - half).abs() <= radius {
                truncated
            } else {
                half - sigma * radius
            }
        } else {
            half
        };
        let v = at(x)?;
        if v.feasible == a_feasible {
            (a, fa) = (x, v.margin);
        } else {
            (b, fb) = (x, v.margin);
        }
        step += 1;
    }
    Some(0.5 * (a + b))
}

#[cfg(test)]
mod test {
    use super::*;
    use std::cell::Cell;

    /// Nowhere feasible.
    struct Never;

    impl Condition for Never {
        fn name(&self) -> &str {
            "never"
        }
        fn evaluate(&self, _: &Pose) -> Verdict {
            Verdict::from_margin(-1.0)
        }
    }

    /// With nothing feasible the volume is +0, not the −0 of an empty f64 sum (which
    /// JSON and `{}` print as `-0`).
    #[test]
    fn an_empty_map_has_volume_plus_zero() {
        let grid = PositionGrid::new(
            Vector3::zeros(),
            Vector3::repeat(1.0),
            [3, 2, 2],
            Vector3::zeros(),
        )
        .unwrap();
        let map = grid.map(&Never, 1e-6);
        assert!(map.intervals.is_empty());
        assert_eq!(map.volume_m3, 0.0);
        assert!(map.volume_m3.is_sign_positive(), "{}", map.volume_m3);
    }

    /// Against the true root of margins that are linear, curved, kinked and flat-topped
    /// (no sign change: bisection), from either side: within the tolerance, and never
    /// more evaluations than bisection plus one.
    #[test]
    fn itp_brackets_the_root_within_bisection_s_budget() {
        let root = 0.3137;
        let cases: [&dyn Fn(f64) -> f64; 4] = [
            &|x| root - x,
            &|x| (root - x) * (1.0 + 5.0 * x * x),
            &|x| {
                if x < root {
                    0.1 * (root - x)
                } else {
                    40.0 * (root - x)
                }
            },
            &|x| if x < root { 1.0 } else { -1.0 },
        ];
        for f in cases {
            for flip in [false, true] {
                let calls = Cell::new(0);
                let g = |x: f64| if flip { -f(x) } else { f(x) };
                let at = |x: f64| {
                    calls.set(calls.get() + 1);
                    Some(Verdict::from_margin(g(x)))
                };
                let tol = 1e-7;
                let ends = (at(0.0).unwrap(), at(1.0).unwrap());
                let edge = boundary(&at, (0.0, ends.0), (1.0, ends.1), tol).unwrap();
                let evaluations = calls.get() - 2;
                assert!((edge - root).abs() <= tol, "{edge} vs {root}");
                let bisection = (1.0 / tol).log2().ceil() as usize;
                assert!(
                    evaluations <= bisection + 1,
                    "{evaluations} > {bisection} + 1"
                );
            }
        }
    }
}
