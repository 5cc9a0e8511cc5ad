//! The centroid tension distribution of a redundancy-2 robot straight from a pose, on the
//! stack: what `TensionProblem::at_pose(…)?.distribute(Method::Clip,
//! Some(Policy::Centroid))` computes, without building the problem.
//!
//! From `robot` at `pose` under gravity and `load`:
//!
//! 1. `Jᵀ` and `w` from one evaluation of `R(pose)`
//!    ([`Robot::for_each_wrench_column_with_external_wrench`]), written column by column
//!    into the QR's buffer;
//! 2. `t_p` and `N` by the same pivoted Householder QR as [`NullSpace`](crate::NullSpace);
//! 3. the `2m` half-planes `−N_i·λ ≤ −(t_min,i − t_p,i)`, `N_i·λ ≤ t_max,i − t_p,i`
//!    (each divided by `‖N_i‖`) as [`TensionProblem::half_planes`];
//! 4. the tension polygon by clipping ([`clip`](crate::polygon::clip)), its centroid
//!    `λ_c` by the shoelace formulas ([`Polygon::centroid`](crate::Polygon::centroid));
//! 5. `t = t_p + N·λ_c`.
//!
//! Each step runs the same kernel in the same order as the owning path, so the result is
//! the same to the bit (a property test compares the bits). Nothing is allocated: a
//! redundancy-2 robot has at most 8 cables, and every buffer is on the stack
//! (`tests/no_allocation.rs` counts).

#[cfg(doc)]
use crate::TensionProblem;
use crate::error::TensionError;
use crate::halfplane::{HalfPlane, cable_half_planes};
use crate::nullspace::factor_m;
use crate::polygon::vertices::Vertices;
use crate::polygon::{centroid_of, clip_into};
use crate::problem::{Bound, check_len, scale_of};
use crate::scratch::Scratch;
use cdpr_model::{Load, Pose, Robot};

/// The centroid of the tension polygon `λ_c` (N) of `robot` at `pose` under gravity and
/// `load`, with the tensions `t = t_p + N·λ_c` (N) written to `tensions` (one entry per
/// cable); `Ok(None)` (and `tensions` untouched) when no tensions within the bounds
/// balance the wrench. The same numbers as
/// `TensionProblem::at_pose(robot, pose, load)?.distribute(Method::Clip,
/// Some(Policy::Centroid))` (its `centroid` and `tensions`), to the bit, without
/// allocating (see the module docs for the steps).
///
/// # Errors
/// [`TensionError::Dimension`] when `tensions` does not have one entry per cable,
/// [`TensionError::Redundancy`] unless `r = m − n = 2`, otherwise as
/// [`TensionProblem::at_pose`].
///
/// # Example
/// ```
/// use cdpr_model::Scene;
/// use cdpr_tension::{Method, Policy, TensionProblem, centroid_tensions_at_pose};
/// let scene = Scene::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
/// let (robot, load, pose) = (&scene.robot, &scene.load, scene.default_pose().unwrap());
/// let mut t = [0.0; 8];
/// let centroid = centroid_tensions_at_pose(robot, &pose, load, &mut t).unwrap().unwrap();
/// let d = TensionProblem::at_pose(robot, &pose, load).unwrap()
///     .distribute(Method::Clip, Some(Policy::Centroid)).unwrap();
/// assert_eq!(Some(centroid), d.centroid);
/// assert_eq!(&t[..], d.tensions.unwrap().as_slice());
/// // Equilibrium J·t + w = 0.
/// let t = nalgebra::DVector::from_column_slice(&t);
/// let residual = robot.wrench_matrix(&pose).unwrap().apply(&t).unwrap()
///     + robot.external_wrench(&pose, load);
/// assert!(residual.norm() < 1e-9);
/// ```
pub fn centroid_tensions_at_pose(
    robot: &Robot,
    pose: &Pose,
    load: &Load,
    tensions: &mut [f64],
) -> Result<Option<[f64; 2]>, TensionError> {
    let m = robot.cables.len();
    if tensions.len() != m {
        return Err(TensionError::Dimension {
            what: "tensions",
            expected: m,
            found: tensions.len(),
        });
    }
    // The two redundancy-2 shapes get a copy with `m` known at compile time (fixed
    // lengths: the loops unroll and lose their bounds checks); any other `m` ends in an
    // error, found in the same order by the general copy.
    match (robot.motion.dof(), m) {
        (6, 8) => centroid_n::<6, 8, 8>(robot, pose, load, tensions),
        (3, 5) => centroid_n::<3, 5, 5>(robot, pose, load, tensions),
        (6, _) => centroid_n::<6, 0, 16>(robot, pose, load, tensions),
        _ => centroid_n::<3, 0, 32>(robot, pose, load, tensions),
    }
}

/// [`centroid_tensions_at_pose`] for `N` wrench components and `M` cables (`M = 0`: read
/// from `robot`), its buffers on the stack for up to `C` cables (no larger than needed:
/// the stack buffers are zero-filled on every call). Not inlined: one function per shape
/// keeps each small enough for its own closures (the bounds and the half-plane pushes)
/// to be inlined.
fn centroid_n<const N: usize, const M: usize, const C: usize>(
    robot: &Robot,
    pose: &Pose,
    load: &Load,
    tensions: &mut [f64],
) -> Result<Option<[f64; 2]>, TensionError> {
    let m = if M == 0 { robot.cables.len() } else { M };
    debug_assert_eq!(m, robot.cables.len());
    // J column by column (a plain copy: the callback inlines), then transposed.
    let mut cols_scratch = Scratch::<[f64; N], C>::new([0.0; N]);
    let cols = cols_scratch.slice(m);
    let full = robot.for_each_wrench_column_with_external_wrench(pose, load, |i, col| {
        cols[i].copy_from_slice(col)
    })?;
    let cols = &cols[..m];
    // Jᵀ column-major (m × N): entry (i, k) is J_ki.
    let mut a_scratch = Scratch::<[f64; N], C>::new([0.0; N]);
    let a = &mut a_scratch.slice(m).as_flattened_mut()[..m * N];
    let mut all_finite = true;
    for (i, col) in cols.iter().enumerate() {
        for (k, &v) in col.iter().enumerate() {
            a[k * m + i] = v;
            all_finite &= v.is_finite();
        }
    }
    // The first non-finite entry of J in its own (column-major) order, as the null space
    // checks them.
    let non_finite = if all_finite {
        None
    } else {
        cols.as_flattened()
            .iter()
            .enumerate()
            .find(|(_, v)| !v.is_finite())
            .map(|(index, &v)| (index, v))
    };
    let mut w = [0.0; N];
    for (wk, &k) in w.iter_mut().zip(robot.motion.spatial_components()) {
        *wk = full[k];
    }
    // The checks of `TensionProblem::at_pose`, in its order.
    check_len("w", &w, N)?;
    let mut bounds_scratch = Scratch::<[f64; 2], C>::new([0.0; 2]);
    let bounds = &mut bounds_scratch.slice(m).as_flattened_mut()[..2 * m];
    let (t_min, t_max) = bounds.split_at_mut(m);
    for (i, c) in robot.cables.iter().enumerate() {
        (t_min[i], t_max[i]) = (c.t_min, c.t_max);
    }
    check_len("t_min", t_min, m)?;
    check_len("t_max", t_max, m)?;
    for (cable, (&lo, &hi)) in t_min.iter().zip(t_max.iter()).enumerate() {
        if lo > hi {
            return Err(TensionError::Bounds {
                cable,
                t_min: lo,
                t_max: hi,
            });
        }
    }
    if m < N {
        return Err(TensionError::TooFewCables { cables: m, dof: N });
    }
    if let Some((index, value)) = non_finite {
        return Err(TensionError::NonFinite {
            what: "J",
            index,
            value,
        });
    }
    let r = m - N;
    if r != 2 {
        return Err(TensionError::Redundancy {
            what: "the tension polygon",
            needed: "r = 2",
            found: r,
        });
    }
    let mut out_scratch = Scratch::<[f64; 3], C>::new([0.0; 3]);
    let out = &mut out_scratch.slice(m).as_flattened_mut()[..3 * m];
    let (t_p, basis) = out.split_at_mut(m);
    factor_m::<N, M>(a, m, Some(cols), &w, pose, t_p, basis)?;
    let (n0, n1) = basis.split_at(m);
    // The rows' bounds lo_i = t_min,i − t_p,i and hi_i = t_max,i − t_p,i, in place.
    for ((lo, hi), &tp) in t_min.iter_mut().zip(t_max.iter_mut()).zip(t_p.iter()) {
        (*lo, *hi) = (*lo - tp, *hi - tp);
    }
    let (lo, hi) = (&*t_min, &*t_max);
    let row = |i: usize| (lo[i], hi[i]);
    let scale = scale_of(m, row);
    let plane = HalfPlane {
        normal: [0.0; 2],
        offset: 0.0,
        cable: 0,
        bound: Bound::Min,
    };
    let mut planes_scratch = Scratch::<[HalfPlane; 2], C>::new([plane; 2]);
    let planes = &mut planes_scratch.slice(m).as_flattened_mut()[..2 * m];
    let mut count = 0;
    let (radius, violated) = cable_half_planes(n0, n1, row, scale, |h| {
        planes[count] = h;
        count += 1;
    });
    let mut bufs = [Vertices::new(), Vertices::new()];
    let vertices = clip_into(
        &planes[..count],
        radius,
        scale,
        violated.is_some(),
        &mut bufs,
    );
    let Some(c) = centroid_of(vertices) else {
        return Ok(None);
    };
    // t = t_p + λ₁·N₁ + λ₂·N₂ in the order of `NullSpace::tensions`.
    for (i, t) in tensions.iter_mut().enumerate() {
        *t = c[0] * n0[i] + t_p[i];
        *t += c[1] * n1[i];
    }
    Ok(Some(c))
}
