//! Static feasibility and wrench feasibility with margins in newtons.
//!
//! At a pose with wrench matrix `J` and external wrench `w`, the tensions in equilibrium are
//! `t = t_p + N·λ` (`N` the null-space basis, `r = m − n` columns). The **margin** is the
//! largest, over all such `t`, of the least slack to the bounds,
//! `max_λ min_i min(t_i − t_min,i, t_max,i − t_i)` (N): ≥ 0 exactly when some
//! `t ∈ [t_min, t_max]` balances `w`. A pose where `J` loses rank gets margin
//! `−max_i t_max,i` (documented stand-in; it is never feasible).
//!
//! **Wrench-feasible for a set**: a convex set of wrenches (a box or the hull of a vertex
//! list) is feasible ⇔ every vertex is, since the feasible wrenches `{−J t : t in the box}`
//! form a convex set; the margin is the least vertex margin.

use crate::condition::{Condition, Verdict, spent_at};
use crate::error::WorkspaceError;
use crate::lp::MaxMinSlack;
use cdpr_model::budget::Budget;
use cdpr_model::limits::{Limit, MOMENT, check_range};
use cdpr_model::{Load, Pose, Robot};
use cdpr_tension::free_tensions::{MAX_CABLES, MAX_FREE};
use cdpr_tension::{FreeTensions, NullSpace};

/// The margin of `J t + w = 0`, `t_min ≤ t ≤ t_max` at `pose` (see the module docs), for
/// the external wrench `w` (in the rows of the motion pattern).
///
/// Solved in the free-tension coordinates of [`FreeTensions`] (no orthonormal basis, no
/// heap): exactly by [`crate::simplex`] for `r ≤ 2`, by clarabel above. Where no
/// well-conditioned basis of cables exists (near rank loss), or for more than
/// [`cdpr_tension::free_tensions::MAX_CABLES`] cables, in the null space's coordinates
/// instead — the same LP, since both parametrise the same affine set of tensions.
pub(crate) fn margin_for_wrench(robot: &Robot, pose: &Pose, w: &[f64]) -> f64 {
    let fail = -robot.cables.iter().map(|c| c.t_max).fold(0.0, f64::max);
    match FreeTensions::at_pose(robot, pose, w) {
        Ok(Some(free)) => free_margin(robot, &free).unwrap_or(fail),
        Ok(None) => null_space_margin(robot, pose, w).unwrap_or(fail),
        Err(_) => fail,
    }
}

/// The margin LP's rows in free-tension coordinates: row `2i` is cable `i`'s lower bound
/// (`a = a_i`, `b = offset_i − t_min,i`), row `2i + 1` its upper bound.
fn free_margin(robot: &Robot, free: &FreeTensions) -> Option<f64> {
    let (m, r) = (free.cable_count(), free.redundancy());
    let mut a = [0.0; 2 * MAX_CABLES * MAX_FREE];
    let mut b = [0.0; 2 * MAX_CABLES];
    for (i, cable) in robot.cables.iter().enumerate() {
        let coefficients = free.coefficients(i);
        a[2 * i * r..(2 * i + 1) * r].copy_from_slice(coefficients);
        for (dst, &c) in a[(2 * i + 1) * r..(2 * i + 2) * r]
            .iter_mut()
            .zip(coefficients)
        {
            *dst = -c;
        }
        b[2 * i] = free.offset(i) - cable.t_min;
        b[2 * i + 1] = cable.t_max - free.offset(i);
    }
    let (a, b) = (&a[..2 * m * r], &b[..2 * m]);
    if r == 0 {
        return Some(b.iter().copied().fold(f64::INFINITY, f64::min));
    }
    MaxMinSlack {
        r,
        a,
        b,
        bound: None,
    }
    .solve()
}

/// The margin LP in the null space's coordinates `t = t_p + N·λ`; `None` where `J` loses
/// rank.
fn null_space_margin(robot: &Robot, pose: &Pose, w: &[f64]) -> Option<f64> {
    let j = robot.wrench_matrix(pose).ok()?;
    let ns = NullSpace::new(&j, w, pose).ok()?;
    let (tp, n) = (ns.t_particular(), ns.basis());
    let (m, r) = (n.nrows(), n.ncols());
    let mut a = Vec::with_capacity(2 * m * r);
    let mut b = Vec::with_capacity(2 * m);
    for i in 0..m {
        a.extend((0..r).map(|j| n[(i, j)]));
        b.push(tp[i] - robot.cables[i].t_min);
        a.extend((0..r).map(|j| -n[(i, j)]));
        b.push(robot.cables[i].t_max - tp[i]);
    }
    if r == 0 {
        return Some(b.iter().copied().fold(f64::INFINITY, f64::min));
    }
    MaxMinSlack {
        r,
        a: &a,
        b: &b,
        bound: None,
    }
    .solve()
}

/// `w` of [`Robot::external_wrench`] on the stack: the first `n` entries, in the rows of
/// the motion pattern.
fn external_wrench(robot: &Robot, pose: &Pose, load: &Load) -> [f64; 6] {
    let full = robot.spatial_external_wrench(pose, load);
    let mut w = [0.0; 6];
    for (wk, &k) in w.iter_mut().zip(robot.motion.spatial_components()) {
        *wk = full[k];
    }
    w
}

/// `∃ t ∈ [t_min, t_max]: J t + w = 0` for the scene's gravity and load.
#[derive(Debug, Clone)]
pub struct StaticFeasibility<'a> {
    robot: &'a Robot,
    load: Load,
}

impl<'a> StaticFeasibility<'a> {
    /// The condition for `robot` under gravity and `load`.
    pub fn new(robot: &'a Robot, load: &Load) -> Self {
        StaticFeasibility { robot, load: *load }
    }
}

impl Condition for StaticFeasibility<'_> {
    fn name(&self) -> &str {
        "static"
    }

    /// ```
    /// use cdpr_model::{Pose, Scene};
    /// use cdpr_workspace::{Condition, StaticFeasibility};
    /// let scene = Scene::from_json_str(cdpr_model::examples::S1_STORY).unwrap();
    /// let c = StaticFeasibility::new(&scene.robot, &scene.load);
    /// let v = c.evaluate(&scene.default_pose().unwrap());
    /// assert!(v.feasible && v.margin > 0.0);
    /// ```
    fn evaluate(&self, pose: &Pose) -> Verdict {
        let w = external_wrench(self.robot, pose, &self.load);
        let n = self.robot.dof();
        Verdict::from_margin(margin_for_wrench(self.robot, pose, &w[..n]))
    }
}

/// A convex set of external wrenches (rows of the motion pattern, N and N·m); in a scene
/// file `{"box": {"min": [..], "max": [..]}}` or `{"vertices": [[..], ..]}`.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum WrenchSet {
    /// The box `[min, max]` per component; its `2ⁿ` corners are the vertices.
    Box {
        /// Lower corner.
        min: Vec<f64>,
        /// Upper corner.
        max: Vec<f64>,
    },
    /// The convex hull of these wrenches.
    Vertices(Vec<Vec<f64>>),
}

/// The range of every entry of a wrench set, N or N·m: [`cdpr_model::limits::MOMENT`]'s,
/// the wider of the force and moment ranges (a row is a force or a moment by the motion
/// pattern). Every entry point holds its wrench set to it — the scene's
/// `workspace_analysis.wrench_set`, `cdpr workspace --wrench-box`/`--wrench-vertices`,
/// Python's `wrench_box`/`wrench_vertices` — so no margin LP meets a wrench that swamps
/// the tensions' scale.
///
/// ```
/// use cdpr_workspace::static_feasibility::WRENCH_ENTRY;
/// assert_eq!((WRENCH_ENTRY.min, WRENCH_ENTRY.max), (-1e10, 1e10));
/// ```
pub const WRENCH_ENTRY: Limit = Limit {
    min: MOMENT.min,
    max: MOMENT.max,
    unit: "N or N*m",
};

/// One wrench of `n` entries (N, N·m), each finite and in [`WRENCH_ENTRY`]; errors name
/// `field` (its length) or `field[i]` (an entry).
fn check_wrench(w: &[f64], n: usize, field: &str) -> Result<(), WorkspaceError> {
    if w.len() != n {
        return Err(WorkspaceError::Length {
            field: field.into(),
            expected: n,
            got: w.len(),
        });
    }
    for (i, &x) in w.iter().enumerate() {
        if !x.is_finite() {
            return Err(WorkspaceError::NonFinite {
                field: format!("{field}[{i}]"),
            });
        }
        check_range(&format!("{field}[{i}]"), x, WRENCH_ENTRY)?;
    }
    Ok(())
}

impl WrenchSet {
    /// The box from `2n` numbers: the `n` lower, then the `n` upper bounds (N, N·m), each
    /// finite and in [`WRENCH_ENTRY`] (checked here, naming `field` or its entry
    /// `field[i]`, `i` counting over all `2n` numbers).
    ///
    /// # Errors
    /// [`WorkspaceError::Length`] naming `field` when there are not `2n` numbers,
    /// [`WorkspaceError::NonFinite`] or [`WorkspaceError::Model`] (out of range) naming
    /// `field[i]`.
    ///
    /// ```
    /// use cdpr_workspace::WrenchSet;
    /// let s = WrenchSet::from_bounds(&[-1.0, -2.0, 1.0, 2.0], 2, "wrench_box").unwrap();
    /// assert_eq!(s, WrenchSet::Box { min: vec![-1.0, -2.0], max: vec![1.0, 2.0] });
    /// let e = WrenchSet::from_bounds(&[0.0; 3], 2, "wrench_box").unwrap_err();
    /// assert_eq!(e.to_string(), "wrench_box: expected 4 entries, got 3");
    /// let e = WrenchSet::from_bounds(&[0.0, 0.0, 1e300, 0.0], 2, "--wrench-box").unwrap_err();
    /// assert_eq!(e.to_string(), "--wrench-box[2]: must be in [-1e10, 1e10] N or N*m, got 1e300");
    /// ```
    pub fn from_bounds(bounds: &[f64], n: usize, field: &str) -> Result<Self, WorkspaceError> {
        check_wrench(bounds, 2 * n, field)?;
        Ok(WrenchSet::Box {
            min: bounds[..n].to_vec(),
            max: bounds[n..].to_vec(),
        })
    }

    /// The hull of `vertices` (each `n` numbers, N, N·m), checked as
    /// [`WrenchSet::vertices`] checks a scene's, naming `field` (no vertex), `field[k]`
    /// (vertex `k`'s length) or `field[k][i]` (an entry not finite or out of
    /// [`WRENCH_ENTRY`]).
    ///
    /// # Errors
    /// [`WorkspaceError::NoVertices`], [`WorkspaceError::Length`],
    /// [`WorkspaceError::NonFinite`], [`WorkspaceError::Model`] (out of range).
    ///
    /// ```
    /// use cdpr_workspace::WrenchSet;
    /// let s = WrenchSet::from_vertices(vec![vec![0.0, 1.0]], 2, "wrench_vertices").unwrap();
    /// assert_eq!(s, WrenchSet::Vertices(vec![vec![0.0, 1.0]]));
    /// let e = WrenchSet::from_vertices(vec![vec![0.0; 2], vec![0.0, -1e11]], 2, "wrench_vertices");
    /// assert!(e.unwrap_err().to_string().starts_with("wrench_vertices[1][1]: must be in"));
    /// let e = WrenchSet::from_vertices(vec![], 2, "--wrench-vertices").unwrap_err();
    /// assert!(e.to_string().starts_with("--wrench-vertices: "), "{e}");
    /// ```
    pub fn from_vertices(
        vertices: Vec<Vec<f64>>,
        n: usize,
        field: &str,
    ) -> Result<Self, WorkspaceError> {
        let set = WrenchSet::Vertices(vertices);
        set.checked(n, field)?;
        Ok(set)
    }

    /// The set's vertices, checked: at least one, each of length `n`, every entry finite
    /// and in [`WRENCH_ENTRY`]; errors name the scene's fields (`wrench_set.box.min[i]`,
    /// `wrench_set.vertices[k][i]`).
    ///
    /// # Errors
    /// [`WorkspaceError::NoVertices`] naming `wrench_set.vertices` for an empty list (the
    /// hull of no wrench is empty: every pose would pass vacuously),
    /// [`WorkspaceError::Length`], [`WorkspaceError::NonFinite`] or
    /// [`WorkspaceError::Model`] (out of range) naming the entry.
    ///
    /// ```
    /// use cdpr_workspace::WrenchSet;
    /// let s = WrenchSet::Box { min: vec![-1.0, 0.0, 0.0], max: vec![1.0, 0.0, 2.0] };
    /// assert_eq!(s.vertices(3).unwrap().len(), 8);
    /// let bad = WrenchSet::Vertices(vec![vec![0.0, f64::NAN, 0.0]]);
    /// assert!(bad.vertices(3).unwrap_err().to_string().contains("vertices[0][1]"));
    /// let none = WrenchSet::Vertices(vec![]).vertices(3).unwrap_err().to_string();
    /// assert!(none.starts_with("wrench_set.vertices: "), "{none}");
    /// let huge = WrenchSet::Box { min: vec![0.0; 3], max: vec![0.0, 2e10, 0.0] };
    /// let e = huge.vertices(3).unwrap_err().to_string();
    /// assert!(e.starts_with("wrench_set.box.max[1]: must be in [-1e10, 1e10]"), "{e}");
    /// ```
    pub fn vertices(&self, n: usize) -> Result<Vec<Vec<f64>>, WorkspaceError> {
        let field = match self {
            WrenchSet::Box { .. } => "wrench_set.box",
            WrenchSet::Vertices(_) => "wrench_set.vertices",
        };
        self.checked(n, field)?;
        Ok(match self {
            WrenchSet::Box { min, max } => (0..1usize << n)
                .map(|bits| {
                    (0..n)
                        .map(|k| if bits >> k & 1 == 1 { max[k] } else { min[k] })
                        .collect()
                })
                .collect(),
            WrenchSet::Vertices(vs) => vs.clone(),
        })
    }

    /// The checks of [`WrenchSet::vertices`], naming `field.min`/`field.max` (a box) or
    /// `field` (a vertex list).
    fn checked(&self, n: usize, field: &str) -> Result<(), WorkspaceError> {
        match self {
            WrenchSet::Box { min, max } => {
                check_wrench(min, n, &format!("{field}.min"))?;
                check_wrench(max, n, &format!("{field}.max"))
            }
            WrenchSet::Vertices(vs) => {
                if vs.is_empty() {
                    return Err(WorkspaceError::NoVertices {
                        field: field.into(),
                    });
                }
                for (k, v) in vs.iter().enumerate() {
                    check_wrench(v, n, &format!("{field}[{k}]"))?;
                }
                Ok(())
            }
        }
    }
}

/// Feasible for every wrench of a set added to gravity and load (see the module docs).
#[derive(Debug, Clone)]
pub struct WrenchFeasibility<'a> {
    robot: &'a Robot,
    load: Load,
    vertices: Vec<Vec<f64>>,
}

impl<'a> WrenchFeasibility<'a> {
    /// The condition for `robot` with `set` added to the scene's gravity and load.
    ///
    /// # Errors
    /// As [`WrenchSet::vertices`].
    pub fn new(robot: &'a Robot, load: &Load, set: &WrenchSet) -> Result<Self, WorkspaceError> {
        let vertices = set.vertices(robot.dof())?;
        Ok(WrenchFeasibility {
            robot,
            load: *load,
            vertices,
        })
    }
}

impl Condition for WrenchFeasibility<'_> {
    fn name(&self) -> &str {
        "wrench-feasible"
    }

    /// ```
    /// use cdpr_model::Scene;
    /// use cdpr_workspace::{Condition, StaticFeasibility, WrenchFeasibility, WrenchSet};
    /// let scene = Scene::from_json_str(cdpr_model::examples::S1_STORY).unwrap();
    /// let pose = scene.default_pose().unwrap();
    /// let zero = WrenchSet::Vertices(vec![vec![0.0; 3]]);
    /// let wf = WrenchFeasibility::new(&scene.robot, &scene.load, &zero).unwrap();
    /// let s = StaticFeasibility::new(&scene.robot, &scene.load);
    /// assert!((wf.evaluate(&pose).margin - s.evaluate(&pose).margin).abs() < 1e-9);
    /// ```
    fn evaluate(&self, pose: &Pose) -> Verdict {
        self.least_margin(pose, None)
            .unwrap_or(Verdict::from_margin(0.0))
    }

    /// As [`WrenchFeasibility::evaluate`], the budget checked before the first vertex's LP
    /// and every [`crate::condition::INNER_CHECK_EVERY`] after it: a long vertex list stops
    /// within a few LPs once the budget is spent (`None`).
    ///
    /// ```
    /// use cdpr_model::{Scene, budget::Budget};
    /// use cdpr_workspace::{Condition, WrenchFeasibility, WrenchSet};
    /// use std::time::Duration;
    /// let scene = Scene::from_json_str(cdpr_model::examples::S1_STORY).unwrap();
    /// let pose = scene.default_pose().unwrap();
    /// // Far more LPs than a millisecond holds: given up part-way, where the default (one
    /// // check before all the vertices) would have answered.
    /// let many = WrenchSet::Vertices(vec![vec![0.0; 3]; 200_000]);
    /// let wf = WrenchFeasibility::new(&scene.robot, &scene.load, &many).unwrap();
    /// assert_eq!(wf.evaluate_within(&pose, &Budget::new(Duration::from_millis(1))), None);
    /// let one = WrenchSet::Vertices(vec![vec![0.0; 3]]);
    /// let wf = WrenchFeasibility::new(&scene.robot, &scene.load, &one).unwrap();
    /// let ample = Budget::new(Duration::from_secs(3600));
    /// assert_eq!(wf.evaluate_within(&pose, &ample), Some(wf.evaluate(&pose)));
    /// ```
    fn evaluate_within(&self, pose: &Pose, budget: &Budget) -> Option<Verdict> {
        self.least_margin(pose, Some(budget))
    }
}

impl WrenchFeasibility<'_> {
    /// The least margin over the vertices; `None` once `budget` is spent (checked every
    /// [`crate::condition::INNER_CHECK_EVERY`] vertices).
    fn least_margin(&self, pose: &Pose, budget: Option<&Budget>) -> Option<Verdict> {
        let w0 = external_wrench(self.robot, pose, &self.load);
        let n = self.robot.dof();
        let mut margin = f64::INFINITY;
        for (i, v) in self.vertices.iter().enumerate() {
            if budget.is_some_and(|b| spent_at(i, b)) {
                return None;
            }
            let mut w = w0;
            for (wk, vk) in w.iter_mut().zip(v) {
                *wk += vk;
            }
            margin = margin.min(margin_for_wrench(self.robot, pose, &w[..n]));
        }
        Some(Verdict::from_margin(if margin.is_finite() {
            margin
        } else {
            0.0
        }))
    }
}
