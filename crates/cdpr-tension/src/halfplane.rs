//! The bound system in λ-space for `r = 2`: `t_min − t_p ≤ N·λ ≤ t_max − t_p`, as `2m`
//! half-planes `a·λ ≤ b` with unit normals (\[P2\] eq. 29).

use crate::error::TensionError;
use crate::num::fmax;
use crate::problem::{Bound, INSIDE_TOLERANCE, TensionProblem};

/// One bound of one cable, as a half-plane `normal·λ ≤ offset` in λ-space with
/// `‖normal‖ = 1` (so `normal·λ − offset` is a signed distance, N).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfPlane {
    /// Unit outward normal.
    pub normal: [f64; 2],
    /// Offset, N.
    pub offset: f64,
    /// Zero-based cable index.
    pub cable: usize,
    /// Which of the cable's bounds.
    pub bound: Bound,
}

impl HalfPlane {
    /// Signed distance `normal·λ − offset` (N): ≤ 0 inside.
    ///
    /// # Example
    /// ```
    /// use cdpr_tension::{Bound, HalfPlane};
    /// let h = HalfPlane { normal: [1.0, 0.0], offset: 2.0, cable: 0, bound: Bound::Max };
    /// assert_eq!(h.distance([3.5, 7.0]), 1.5);
    /// ```
    pub fn distance(&self, p: [f64; 2]) -> f64 {
        self.normal[0] * p[0] + self.normal[1] * p[1] - self.offset
    }
}

/// The `2m` half-planes of a redundancy-2 robot, with a radius that bounds the feasible
/// set and the scale that tolerances are relative to.
///
/// Built from a [`TensionProblem`] ([`TensionProblem::half_planes`]) or by hand
/// ([`HalfPlanes::new`]) for tests of the geometry.
#[derive(Debug, Clone, PartialEq)]
pub struct HalfPlanes {
    /// The half-planes (cable rows with a zero normal are left out when their bound holds).
    pub planes: Vec<HalfPlane>,
    /// Every feasible λ has `‖λ‖ ≤ radius`, N.
    pub radius: f64,
    /// Scale of the problem, N (tolerances are relative to it; see
    /// [`TensionProblem::scale`]).
    pub scale: f64,
    /// A bound with a zero normal that is violated: the set is empty whatever λ.
    pub violated_constant: Option<(usize, Bound)>,
}

impl HalfPlanes {
    /// Half-planes given directly; the feasible set must lie within `radius` of the
    /// origin. The scale is `max(1, radius)`.
    ///
    /// # Example
    /// ```
    /// use cdpr_tension::{Bound, HalfPlane, HalfPlanes};
    /// let h = |nx: f64, ny: f64, b: f64| HalfPlane { normal: [nx, ny], offset: b, cable: 0, bound: Bound::Max };
    /// let square = HalfPlanes::new(vec![h(1.0, 0.0, 1.0), h(-1.0, 0.0, 0.0), h(0.0, 1.0, 1.0), h(0.0, -1.0, 0.0)], 2.0);
    /// assert!(square.contains([0.5, 0.5]));
    /// assert!(!square.contains([1.5, 0.5]));
    /// ```
    pub fn new(planes: Vec<HalfPlane>, radius: f64) -> Self {
        Self {
            planes,
            radius,
            scale: radius.max(1.0),
            violated_constant: None,
        }
    }

    /// Tolerance for "inside", N: `INSIDE_TOLERANCE · scale`.
    ///
    /// # Example
    /// ```
    /// use cdpr_tension::HalfPlanes;
    /// assert_eq!(HalfPlanes::new(vec![], 1000.0).tolerance(), 1e-9);
    /// ```
    pub fn tolerance(&self) -> f64 {
        INSIDE_TOLERANCE * self.scale
    }

    /// Whether `λ` (N) satisfies every half-plane within [`HalfPlanes::tolerance`]; see
    /// [`HalfPlanes::new`] for an example.
    pub fn contains(&self, p: [f64; 2]) -> bool {
        let tol = self.tolerance();
        self.violated_constant.is_none() && self.planes.iter().all(|h| h.distance(p) <= tol)
    }
}

impl TensionProblem {
    /// The half-planes `−N_i·λ ≤ −(t_min,i − t_p,i)` and `N_i·λ ≤ t_max,i − t_p,i`, each
    /// divided by `‖N_i‖`; `radius = sqrt(Σ_i max(lo_i², hi_i²))` because `‖λ‖ = ‖N·λ‖`.
    ///
    /// # Errors
    /// [`TensionError::Redundancy`] unless `r = 2`.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::TensionProblem;
    /// use nalgebra::Matrix3xX;
    /// // Cables along +x, −x, +y, −y and +z: a redundancy-2 point mass, 1 ≤ t ≤ 100 N.
    /// let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
    ///     1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0,
    /// ]));
    /// let p = TensionProblem::new(&j, &[0.0, 0.0, -9.81], &[1.0; 5], &[100.0; 5], Pose::from_array([0.0; 6])).unwrap();
    /// let h = p.half_planes().unwrap();
    /// // Cable 5 carries the weight whatever λ: only the four others bound λ.
    /// assert_eq!(h.planes.len(), 8);
    /// // λ = 0 is t = t_p, whose four horizontal tensions are 0 N < t_min.
    /// assert!(!h.contains([0.0, 0.0]));
    /// ```
    pub fn half_planes(&self) -> Result<HalfPlanes, TensionError> {
        if self.redundancy() != 2 {
            return Err(TensionError::Redundancy {
                what: "the tension polygon",
                needed: "r = 2",
                found: self.redundancy(),
            });
        }
        let m = self.cable_count();
        let scale = self.scale();
        let mut planes = Vec::with_capacity(2 * m);
        let basis = self.basis().as_slice();
        let (radius, violated_constant) = cable_half_planes(
            &basis[..m],
            &basis[m..2 * m],
            |i| self.row_bounds(i),
            scale,
            |h| planes.push(h),
        );
        Ok(HalfPlanes {
            planes,
            radius,
            scale,
            violated_constant,
        })
    }
}

/// The kernel of [`TensionProblem::half_planes`]: for each cable `i` with null-space row
/// `(n0[i], n1[i])` and bounds `row(i) = (lo_i, hi_i)` of `N_i·λ`, pushes its two
/// half-planes (none when the row is zero); returns the radius
/// `sqrt(Σ_i max(lo_i², hi_i²))` and the first violated constant bound.
#[inline(always)]
pub(crate) fn cable_half_planes(
    n0: &[f64],
    n1: &[f64],
    row: impl Fn(usize) -> (f64, f64),
    scale: f64,
    mut push: impl FnMut(HalfPlane),
) -> (f64, Option<(usize, Bound)>) {
    let mut radius2 = 0.0;
    let mut violated_constant = None;
    for (i, (&nx, &ny)) in n0.iter().zip(n1).enumerate() {
        let (lo, hi) = row(i);
        let big = fmax(lo.abs(), hi.abs());
        radius2 += big * big;
        let norm = (nx * nx + ny * ny).sqrt();
        if norm <= 1e-12 {
            // t_i = t_p,i whatever λ.
            let tol = INSIDE_TOLERANCE * scale;
            if lo > tol {
                violated_constant.get_or_insert((i, Bound::Min));
            } else if hi < -tol {
                violated_constant.get_or_insert((i, Bound::Max));
            }
            continue;
        }
        let (ux, uy) = (nx / norm, ny / norm);
        push(HalfPlane {
            normal: [-ux, -uy],
            offset: -lo / norm,
            cable: i,
            bound: Bound::Min,
        });
        push(HalfPlane {
            normal: [ux, uy],
            offset: hi / norm,
            cable: i,
            bound: Bound::Max,
        });
    }
    (radius2.sqrt(), violated_constant)
}
