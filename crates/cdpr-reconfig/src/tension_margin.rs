//! The tension constraint's margin at one pose: 0 when tensions within the bounds balance
//! the load, else minus the least total bound violation (N), and that violation itself.

use cdpr_model::{Load, Pose, Robot};
use cdpr_tension::TensionProblem;
use cdpr_tension::nullspace::factor_into;

/// The least total bound violation `min_λ Σ_i max(0, t_min,i − t_i, t_i − t_max,i)` (N)
/// over `t = t_p + N·λ`, exact for `r ≤ 1` (a convex piecewise-linear function of one
/// variable is least at a breakpoint), and its value at `t_p` for `r ≥ 2` (an upper bound).
/// Zero when feasible.
///
/// # Example
/// ```
/// use cdpr_reconfig::problem::least_bound_violation;
/// use cdpr_tension::TensionProblem;
/// use cdpr_model::{Pose, WrenchMatrix};
/// use nalgebra::{Matrix3xX, DVector};
/// // Two opposed cables along x and two holding 9.81 N along y and z.
/// let j = Matrix3xX::from_columns(&[
///     nalgebra::Vector3::x(), -nalgebra::Vector3::x(),
///     nalgebra::Vector3::y(), nalgebra::Vector3::z(),
/// ]);
/// let w = DVector::from_column_slice(&[0.0, -5.0, -9.81]);
/// // t₃ must be 5 N and t₄ 9.81 N; with t_max = 4 N the least violation is 1 + 5.81 N.
/// let ns = TensionProblem::new(&WrenchMatrix::Three(j), w.as_slice(), &[1.0; 4], &[4.0; 4], Pose::from_array([0.0; 6])).unwrap();
/// assert!((least_bound_violation(&ns) - 6.81).abs() < 1e-9);
/// ```
pub fn least_bound_violation(ns: &TensionProblem) -> f64 {
    let m = ns.cable_count();
    let r = ns.redundancy();
    let (t_p, basis) = (ns.null_space().t_particular(), ns.null_space().basis());
    let (t_min, t_max) = (ns.t_min().as_slice(), ns.t_max().as_slice());
    let t_p = t_p.as_slice();
    if r != 1 {
        return (0..m)
            .map(|i| {
                let t = t_p[i] + 0.0;
                (t_min[i] - t).max(0.0) + (t - t_max[i]).max(0.0)
            })
            .sum();
    }
    // The null space's one column, contiguous (column-major storage).
    least_violation_along(t_p, &basis.as_slice()[..m], t_min, t_max)
}

/// [`least_bound_violation`] for `r = 1` on slices: `t = t_p + n·λ`, the least over
/// `λ = 0` and the breakpoints `λ = (bound − t_p,i)/n_i` in a fixed order. The sum has no
/// negative terms, so the first zero is the least: the scan stops there.
fn least_violation_along(t_p: &[f64], n: &[f64], t_min: &[f64], t_max: &[f64]) -> f64 {
    let total = |lambda: f64| -> f64 {
        t_p.iter()
            .zip(n)
            .zip(t_min.iter().zip(t_max))
            .map(|((tp, ni), (lo, hi))| {
                let t = tp + ni * lambda;
                (lo - t).max(0.0) + (t - hi).max(0.0)
            })
            .sum()
    };
    let mut best = total(0.0);
    for i in 0..t_p.len() {
        if best == 0.0 {
            return 0.0;
        }
        if n[i].abs() > 1e-14 {
            for bound in [t_min[i], t_max[i]] {
                best = best.min(total((bound - t_p[i]) / n[i]));
            }
        }
    }
    best
}

/// The tension margin at `pose`: 0 when feasible, else minus the least violation (N).
/// A rank-deficient wrench matrix counts as infinitely infeasible.
///
/// For `r = 1` the least violation `v` is exact, so it decides most poses without
/// [`TensionProblem::is_feasible`]'s projection: `v = 0` is feasible (a breakpoint meets
/// every bound), and `v > 10⁻⁶·scale` is not (the projection accepts a row only within
/// `10⁻¹²·scale` of its bounds, so its points violate by at most `m·10⁻¹²·scale` in
/// total); in between, and for `r ≠ 1`, `is_feasible` decides as before. For `r = 1`
/// the null space is factorised on the stack ([`factor_into`], the QR of
/// [`TensionProblem::at_pose`]), so a decided pose allocates nothing. The answer is the
/// same as [`tension_margin_by_projection`]'s, value for value (a test compares them).
pub(crate) fn tension_margin(robot: &Robot, pose: &Pose, load: &Load) -> f64 {
    let decided = match (robot.motion.dof(), robot.cables.len()) {
        (3, 4) => margin_on_stack::<3, 4>(robot, pose, load),
        _ => None,
    };
    match decided {
        Some(margin) => margin,
        None => match TensionProblem::at_pose(robot, pose, load) {
            Ok(ns) if ns.redundancy() == 1 => {
                let v = least_bound_violation(&ns);
                let feasible = if v == 0.0 {
                    true
                } else if v > 1e-6 * ns.scale() {
                    false
                } else {
                    ns.is_feasible()
                };
                if feasible { 0.0 } else { -v.max(1e-12) }
            }
            Ok(ns) => tension_margin_of(&ns),
            Err(_) => f64::NEG_INFINITY,
        },
    }
}

/// [`tension_margin`] for `N` wrench rows and `M = N + 1` cables, from `t_p` and `N`
/// factorised on the stack; `None` when the projection must decide (`v` within
/// `10⁻⁶·scale` of zero, but not zero).
fn margin_on_stack<const N: usize, const M: usize>(
    robot: &Robot,
    pose: &Pose,
    load: &Load,
) -> Option<f64> {
    // Jᵀ column-major (M × N): column k of Jᵀ is row k of J.
    let mut jt = [[0.0; M]; N];
    let filled = robot.for_each_wrench_column(pose, |i, col| {
        for (row, &v) in jt.iter_mut().zip(col) {
            row[i] = v;
        }
    });
    let full = robot.spatial_external_wrench(pose, load);
    let mut w = [0.0; N];
    for (wk, &k) in w.iter_mut().zip(robot.motion.spatial_components()) {
        *wk = full[k];
    }
    let mut t_min = [0.0; M];
    let mut t_max = [0.0; M];
    for (i, c) in robot.cables.iter().enumerate() {
        if c.t_min > c.t_max {
            return Some(f64::NEG_INFINITY); // TensionError::Bounds, as at_pose
        }
        (t_min[i], t_max[i]) = (c.t_min, c.t_max);
    }
    let (mut t_p, mut n) = ([0.0; M], [0.0; M]);
    if filled.is_err()
        || factor_into::<N>(jt.as_flattened_mut(), &w, pose, &mut t_p, &mut n).is_err()
    {
        return Some(f64::NEG_INFINITY);
    }
    let v = least_violation_along(&t_p, &n, &t_min, &t_max);
    if v == 0.0 {
        return Some(0.0);
    }
    // TensionProblem::scale: max(1, max_i |t_min,i − t_p,i|, |t_max,i − t_p,i|).
    let scale = (0..M).fold(1.0f64, |s, i| {
        let (lo, hi) = (t_min[i] - t_p[i], t_max[i] - t_p[i]);
        let s = if lo.abs() > s { lo.abs() } else { s };
        if hi.abs() > s { hi.abs() } else { s }
    });
    (v > 1e-6 * scale).then(|| -v.max(1e-12))
}

/// The margin as [`TensionProblem::is_feasible`] decides it, the least violation only
/// where infeasible.
fn tension_margin_of(ns: &TensionProblem) -> f64 {
    if ns.is_feasible() {
        0.0
    } else {
        -least_bound_violation(ns).max(1e-12)
    }
}

/// [`tension_margin`] by the projection alone at every redundancy (the code path before
/// the `r = 1` shortcut), for the test that pins the two to the same values.
#[cfg(test)]
fn tension_margin_by_projection(robot: &Robot, pose: &Pose, load: &Load) -> f64 {
    match TensionProblem::at_pose(robot, pose, load) {
        Ok(ns) => tension_margin_of(&ns),
        Err(_) => f64::NEG_INFINITY,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cdpr_model::Scene;
    use nalgebra::Vector3;
    use rand_chacha::ChaCha8Rng;
    use rand_chacha::rand_core::{RngCore, SeedableRng};

    fn uniform(rng: &mut ChaCha8Rng, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }

    /// [`least_bound_violation`] as it was written before it read slices (indexing the
    /// matrices), for the bit-for-bit comparison.
    fn indexed_least_violation(ns: &TensionProblem) -> f64 {
        let m = ns.cable_count();
        let (t_p, basis) = (ns.null_space().t_particular(), ns.null_space().basis());
        let (t_min, t_max) = (ns.t_min(), ns.t_max());
        let total = |lambda: f64| -> f64 {
            (0..m)
                .map(|i| {
                    let t = t_p[i] + basis[(i, 0)] * lambda;
                    (t_min[i] - t).max(0.0) + (t - t_max[i]).max(0.0)
                })
                .sum()
        };
        let mut best = total(0.0);
        for i in 0..m {
            let n = basis[(i, 0)];
            if n.abs() > 1e-14 {
                for bound in [t_min[i], t_max[i]] {
                    best = best.min(total((bound - t_p[i]) / n));
                }
            }
        }
        best
    }

    /// The `r = 1` shortcut gives the projection's margins bit for bit, over random anchors
    /// in S1's reach boxes at poses round the bench's segment and across the frame (so
    /// both feasible and infeasible, near and far from the boundary).
    #[test]
    fn the_shortcut_margin_equals_the_projection_margin() {
        let scene = Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
        let reach = scene.robot.reach.clone().unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let (mut feasible, mut infeasible) = (0, 0);
        for _ in 0..3000 {
            let anchors: Vec<Vector3<f64>> = reach
                .iter()
                .map(|b| Vector3::from_fn(|k, _| uniform(&mut rng, b.min[k], b.max[k])))
                .collect();
            let robot = scene.robot.with_anchors(&anchors).unwrap();
            let pose = Pose::from_position(Vector3::new(
                uniform(&mut rng, 0.1, 1.9),
                uniform(&mut rng, 0.1, 1.4),
                uniform(&mut rng, 0.2, 1.7),
            ));
            if let Ok(ns) = TensionProblem::at_pose(&robot, &pose, &scene.load) {
                let (a, b) = (least_bound_violation(&ns), indexed_least_violation(&ns));
                assert_eq!(a.to_bits(), b.to_bits());
            }
            let a = tension_margin(&robot, &pose, &scene.load);
            let b = tension_margin_by_projection(&robot, &pose, &scene.load);
            assert_eq!(a.to_bits(), b.to_bits(), "{pose:?} {anchors:?}");
            if a == 0.0 {
                feasible += 1;
            } else {
                infeasible += 1;
            }
        }
        assert!(
            feasible > 100 && infeasible > 100,
            "{feasible} / {infeasible}"
        );
    }
}
