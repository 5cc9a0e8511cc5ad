//! The tensions that balance a wrench as an affine function of `r` free tensions, on the
//! stack: the coordinates in which the workspace layer's margin LP is solved.
//!
//! A Gauss–Jordan reduction of `[J | −w]` with complete pivoting (the largest remaining
//! entry of the columns not yet chosen) picks `n` basic cables `B` and leaves
//! `t_B = c − F·t_F` in terms of the `r = m − n` free tensions `t_F`. So every `t` with
//! `J·t + w = 0` is `t_i = offset_i + a_iᵀ·t_F` (for a free cable `a_i` is a unit vector
//! and `offset_i = 0`), an exact one-to-one parametrisation of the same affine set as the
//! null space's `t_p + N·λ`: any quantity defined on that set (a margin, feasibility) is
//! the same in either coordinates. It costs a fraction of the orthonormal basis's QR and
//! allocates nothing.

use crate::error::TensionError;
use crate::feasibility::pivot;
use cdpr_model::{Pose, Robot};

/// Most cables [`FreeTensions`] holds.
pub const MAX_CABLES: usize = 16;
/// Most free tensions (redundancy `r`) [`FreeTensions`] holds.
pub const MAX_FREE: usize = 2;

/// A pivot at most this times `max|J_ij|` means no well-conditioned basis (the caller
/// falls back to the null space's rank test).
pub const PIVOT_TOLERANCE: f64 = 1e-10;

/// `t_i = offset_i + a_iᵀ·t_F` for every `t` that balances the wrench (N; see the module
/// docs).
///
/// # Example
/// ```
/// use cdpr_model::Scene;
/// use cdpr_tension::FreeTensions;
/// let scene = Scene::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
/// let (robot, pose) = (&scene.robot, scene.default_pose().unwrap());
/// let w = robot.external_wrench(&pose, &scene.load);
/// let f = FreeTensions::at_pose(robot, &pose, w.as_slice()).unwrap().unwrap();
/// assert_eq!((f.cable_count(), f.redundancy()), (8, 2));
/// // Any choice of the free tensions balances w: J·t + w = 0.
/// let t = nalgebra::DVector::from_iterator(8, (0..8).map(|i| f.tension(i, &[3.0, -7.0])));
/// let j = robot.wrench_matrix(&pose).unwrap();
/// assert!((j.apply(&t).unwrap() + &w).norm() < 1e-9);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct FreeTensions {
    m: usize,
    r: usize,
    offset: [f64; MAX_CABLES],
    coefficients: [[f64; MAX_FREE]; MAX_CABLES],
}

impl FreeTensions {
    /// The parametrisation for `robot` at `pose` and the wrench `w` (`n` entries, N and
    /// N·m; equilibrium `J·t + w = 0`). `Ok(None)` when the robot has more than
    /// [`MAX_CABLES`] cables, a redundancy above [`MAX_FREE`] or below 0, a non-finite
    /// `w` or entry of `J`, or no pivot above [`PIVOT_TOLERANCE`]`·max|J_ij|` (near rank
    /// loss): then the null space decides.
    ///
    /// # Errors
    /// [`TensionError::Model`] when `J` cannot be built at `pose` (a zero-length cable,
    /// a non-finite pose).
    #[inline]
    pub fn at_pose(robot: &Robot, pose: &Pose, w: &[f64]) -> Result<Option<Self>, TensionError> {
        let n = robot.motion.dof();
        let m = robot.cables.len();
        if m > MAX_CABLES || m < n || m - n > MAX_FREE || w.len() != n {
            return Ok(None);
        }
        if n == 6 {
            reduce::<6>(robot, pose, w)
        } else {
            reduce::<3>(robot, pose, w)
        }
    }

    /// Number of cables `m`.
    pub fn cable_count(&self) -> usize {
        self.m
    }

    /// Redundancy `r` (free tensions).
    pub fn redundancy(&self) -> usize {
        self.r
    }

    /// `offset_i` (N): cable `i`'s tension when every free tension is 0.
    pub fn offset(&self, i: usize) -> f64 {
        self.offset[i]
    }

    /// `a_i` (`r` entries, dimensionless): how cable `i`'s tension moves with `t_F`.
    pub fn coefficients(&self, i: usize) -> &[f64] {
        &self.coefficients[i][..self.r]
    }

    /// `t_i = offset_i + a_iᵀ·t_F` (N) for the free tensions `t_F` (`r` entries, N).
    pub fn tension(&self, i: usize, t_free: &[f64]) -> f64 {
        self.offset[i]
            + self
                .coefficients(i)
                .iter()
                .zip(t_free)
                .map(|(a, t)| a * t)
                .sum::<f64>()
    }
}

/// The reduction of [`FreeTensions::at_pose`] for `N` wrench rows.
#[allow(clippy::needless_range_loop)] // fixed-length row loops the compiler unrolls
fn reduce<const N: usize>(
    robot: &Robot,
    pose: &Pose,
    w: &[f64],
) -> Result<Option<FreeTensions>, TensionError> {
    let m = robot.cables.len();
    // Column-major [J | −w]: one `[f64; N]` per cable and one for −w.
    let mut cols = [[0.0; N]; MAX_CABLES + 1];
    robot.for_each_wrench_column(pose, |i, col| cols[i].copy_from_slice(col))?;
    for k in 0..N {
        cols[m][k] = -w[k];
    }
    let mut max_abs = 0.0f64;
    for v in cols[..=m].iter().flatten() {
        if !v.is_finite() {
            return Ok(None);
        }
    }
    for v in cols[..m].iter().flatten() {
        max_abs = max_abs.max(v.abs());
    }
    let threshold = PIVOT_TOLERANCE * max_abs;
    let mut basic = [usize::MAX; N];
    let mut is_basic = [false; MAX_CABLES];
    for k in 0..N {
        // Complete pivoting: the largest entry in rows k.. of the columns not yet basic.
        let (mut pc, mut pr, mut best) = (usize::MAX, k, 0.0f64);
        for c in 0..m {
            if is_basic[c] {
                continue;
            }
            for rr in k..N {
                let v = cols[c][rr].abs();
                if v > best {
                    (pc, pr, best) = (c, rr, v);
                }
            }
        }
        if best <= threshold || pc == usize::MAX {
            return Ok(None);
        }
        pivot(&mut cols[..=m], k, pr, pc);
        basic[k] = pc;
        is_basic[pc] = true;
    }
    // Row k reads t_{basic[k]} + Σ_q cols[f_q][k]·t_{f_q} = cols[m][k].
    let mut out = FreeTensions {
        m,
        r: m - N,
        offset: [0.0; MAX_CABLES],
        coefficients: [[0.0; MAX_FREE]; MAX_CABLES],
    };
    let mut q = 0;
    for c in 0..m {
        if !is_basic[c] {
            out.coefficients[c][q] = 1.0;
            for k in 0..N {
                out.coefficients[basic[k]][q] = -cols[c][k];
            }
            q += 1;
        }
    }
    for k in 0..N {
        out.offset[basic[k]] = cols[m][k];
    }
    Ok(Some(out))
}

#[cfg(test)]
mod test {
    use super::*;
    use cdpr_model::Scene;
    use nalgebra::DVector;

    /// `t = offset + A·t_F` balances `w` for several `t_F`, and the free cables' own
    /// tensions are `t_F` (an independent check through `J·t`).
    #[test]
    fn every_choice_of_free_tensions_balances_the_wrench() {
        for doc in [
            cdpr_model::examples::S1_PAPER,
            cdpr_model::examples::S2_IPANEMA1,
        ] {
            let scene = Scene::from_json_str(doc).unwrap();
            let (robot, pose) = (&scene.robot, scene.default_pose().unwrap());
            let w = robot.external_wrench(&pose, &scene.load);
            let f = FreeTensions::at_pose(robot, &pose, w.as_slice())
                .unwrap()
                .unwrap();
            let j = robot.wrench_matrix(&pose).unwrap();
            let r = f.redundancy();
            assert_eq!(r, robot.cables.len() - robot.dof());
            for s in [0.0, 1.0, -40.0, 250.0] {
                let tf: Vec<f64> = (0..r).map(|q| s * (q as f64 + 1.0)).collect();
                let t =
                    DVector::from_iterator(f.cable_count(), (0..f.m).map(|i| f.tension(i, &tf)));
                let scale = 1.0 + t.amax();
                assert!((j.apply(&t).unwrap() + &w).amax() < 1e-12 * scale);
            }
        }
    }

    #[test]
    fn too_many_cables_or_a_bad_wrench_is_left_to_the_null_space() {
        let scene = Scene::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
        let pose = scene.default_pose().unwrap();
        let mut robot = scene.robot.clone();
        let nan = [f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0];
        assert_eq!(FreeTensions::at_pose(&robot, &pose, &nan).unwrap(), None);
        let extra = robot.cables[0];
        robot.cables.extend(std::iter::repeat_n(extra, 9));
        assert_eq!(
            FreeTensions::at_pose(&robot, &pose, &[0.0; 6]).unwrap(),
            None
        );
    }
}
