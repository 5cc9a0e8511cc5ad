//! Pulling a path taut (beyond \[P1\]). The greedy shortcut of docs/conventions.md, "Path planning" keeps the tree's
//! corners, so a path that has to bend around an obstacle stays well above the shortest
//! one (on S3 by 40 % or more). [`Path::pull_taut`] moves it to the locally shortest path,
//! the *taut string*:
//!
//! 1. **String pulling**: the greedy shortcut, split into pieces of at most
//!    `coarse_piece`, is shortcut greedily forward and backward while that shortens it. A
//!    shortcut between two of these points may pass an obstacle on its other side, so this
//!    stage can change the path's homotopy class; the next cannot.
//! 2. **Energy minimisation**: the result, split into `n = ⌈ℓ/piece⌉` equal pieces of
//!    length `h`, has its interior waypoints moved to minimise the discrete energy
//!
//!    `E(V) = Σ_{i=0}^{n−1} ‖v_{i+1} − v_i‖²`  subject to  `ρ(v_i) > b_i`,
//!
//!    where `ρ` is the checker's signed clearance and `b_i = x_lower + margin` (or the
//!    waypoint's starting clearance, if lower). `E`'s minimisers are discrete geodesics
//!    traversed at constant speed, so its minimiser is the shortest path with `n` equal
//!    pieces, pressed against the band's edge where it bends. It is found by a log-barrier
//!    continuation: Newton steps on `F_μ = E − μ Σ log(ρ_i − b_i)`, `μ = τh²` for
//!    `τ = 10⁻², 10⁻³, 10⁻⁴`. The Hessian,
//!    `2·tridiag(−1, 2, −1) ⊗ I₃ + Σ (μ ∇ρ_i ∇ρ_iᵀ/s_i² − (μ/s_i) ∇²ρ_i)` with
//!    `s_i = ρ_i − b_i`, is block tridiagonal and solved in `O(n)`. `∇²ρ` comes from
//!    forward differences of the checker's gradient at the waypoints near their bounds:
//!    without it, sliding the path round a curved obstacle converges at a crawl (the
//!    multipliers `μ/s_i` times the obstacle's curvature are what turns it), and where it
//!    does not give a descent direction the Gauss–Newton Hessian (without it) is used. A
//!    step starts where the first waypoint would meet its bound along the tangent of `ρ`
//!    (the distance to a convex obstacle is convex, so it stays above its tangent) and
//!    backtracks until `F_μ` falls (Armijo) with every waypoint above its bound and in the
//!    workspace. A waypoint's `∇²ρ` is reused until it has moved `curvature_reuse`.
//! 3. **Checking**: every piece goes to the motion validator (the platform's swept body). A
//!    chord cuts into the band by up to `h²/(8R)` where the band's edge bends with radius
//!    `R`; a rejected piece gets waypoints pushed out from its midpoint, bisecting.
//! 4. A shortcut, forward and backward, drops the waypoints a straight valid piece can
//!    skip; it gallops (tries skips of 2, 4, 8, … waypoints, then bisects), so it checks
//!    short pieces rather than every later waypoint from the far end.
//!
//! [`TautSettings::precise`] turns off the reuse and the gallop: the reference the
//! default is tested against.
//!
//! String pulling of a taut path can still find a shorter homotopy class, so stages 1–4
//! repeat while a round shortens the path by more than 10⁻⁴ of its length (three rounds at
//! most). A round's result is kept only if it is shorter, so the pass never lengthens a
//! path, and every piece of what it returns was accepted by the validator. Deterministic:
//! no randomness, the same input gives the same path bit for bit.

use crate::path::Path;
use crate::validity::{Clearance, MotionValidator, StateValidityChecker};
use nalgebra::{Matrix3, Vector3};

/// Settings of [`Path::pull_taut`]. Finer pieces follow a curved obstacle more closely
/// (a chord of length `h` on a bend of radius `R` cuts `h²/(8R)` into the band, which the
/// margin and the repair absorb) at the cost of more waypoints to move.
///
/// The default reuses a waypoint's curvature until it has moved `curvature_reuse` and
/// gallops in the final shortcut; [`TautSettings::precise`] computes fresh curvatures
/// every Newton step and shortcuts from the far end, the reference the default is
/// checked against.
///
/// # Example
/// ```
/// use cdpr_plan::TautSettings;
/// let fine = TautSettings { piece: 0.005, ..TautSettings::default() };
/// assert_eq!(TautSettings::default().piece, 0.02);
/// assert!(fine.piece < fine.coarse_piece);
/// assert_eq!(TautSettings::precise().curvature_reuse, 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TautSettings {
    /// The piece length of the string pulling (stage 1), m.
    pub coarse_piece: f64,
    /// Rounds of string pulling at most.
    pub coarse_rounds: usize,
    /// The piece length `h` of the energy minimisation (stage 2), m.
    pub piece: f64,
    /// The most pieces (bounds `n` on long paths; then the pieces are longer).
    pub max_pieces: usize,
    /// The margin above `x_lower` the waypoints keep, m (room for the chords).
    pub margin: f64,
    /// Newton steps per barrier weight at most.
    pub newton_steps: usize,
    /// A waypoint's `∇²ρ` (three clearance queries) is computed again once it has moved
    /// this far from where it was last computed, m; zero: every Newton step.
    pub curvature_reuse: f64,
    /// Whether the final shortcut gallops forward (checks short pieces first) rather
    /// than trying every later waypoint from the far end ([`Path::shortcut`]).
    pub gallop: bool,
}

impl Default for TautSettings {
    /// Pieces of 0.02 m for both stages, at most 10 rounds of string pulling and 2000
    /// pieces, margin 2·10⁻⁴ m, at most 100 Newton steps per barrier weight, curvatures
    /// reused within 1 mm, the final shortcut galloping.
    fn default() -> Self {
        Self {
            curvature_reuse: 1e-3,
            gallop: true,
            ..Self::precise()
        }
    }
}

impl TautSettings {
    /// The default pieces and margin, every Newton iteration to the decrement `10⁻¹⁶` m²
    /// with fresh curvatures each step: slower, the reference for the default.
    pub fn precise() -> Self {
        Self {
            coarse_piece: 0.02,
            coarse_rounds: 10,
            piece: 0.02,
            max_pieces: 2000,
            margin: 2e-4,
            newton_steps: 100,
            curvature_reuse: 0.0,
            gallop: false,
        }
    }
}

/// The energy `E = Σ‖v_{i+1} − v_i‖²`, m².
fn energy(w: &[Vector3<f64>]) -> f64 {
    w.windows(2).map(|e| (e[1] - e[0]).norm_squared()).sum()
}

fn clearances<C: StateValidityChecker + ?Sized>(checker: &C, w: &[Vector3<f64>]) -> Vec<Clearance> {
    w.iter().map(|p| checker.clearance(p)).collect()
}

/// Solves the block-tridiagonal system with diagonal blocks `d` and off-diagonal blocks
/// `−2I` for right-hand side `r` (the block Thomas algorithm; the matrix is symmetric
/// positive definite). `None` if a pivot block is singular.
fn solve_tridiagonal(d: &[Matrix3<f64>], r: &[Vector3<f64>]) -> Option<Vec<Vector3<f64>>> {
    const OFF: f64 = -2.0;
    let n = d.len();
    let mut c_prime: Vec<Matrix3<f64>> = Vec::with_capacity(n);
    let mut r_prime: Vec<Vector3<f64>> = Vec::with_capacity(n);
    for i in 0..n {
        let (pivot, rhs) = match i {
            0 => (d[0], r[0]),
            _ => (d[i] - c_prime[i - 1] * OFF, r[i] - r_prime[i - 1] * OFF),
        };
        let inv = pivot.try_inverse()?;
        c_prime.push(inv * OFF);
        r_prime.push(inv * rhs);
    }
    let mut x = r_prime;
    for i in (0..n.saturating_sub(1)).rev() {
        x[i] = x[i] - c_prime[i] * x[i + 1];
    }
    Some(x)
}

/// The barrier weights `μ = τ·h²` of the continuation, largest first. A waypoint on a
/// bend of radius `R` feels `‖∇E_i‖ ≈ 2h²/R`, so at the end it sits `μ/‖∇E_i‖ ≈ τR/2`
/// (here 5·10⁻⁵·R) above its bound: on S3's band edge (`R` ≈ 0.26 m), 13 µm.
const TAUS: [f64; 3] = [1e-2, 1e-3, 1e-4];

/// Halvings of a Newton step before the barrier weight is given up on.
const BACKTRACKS: usize = 12;

/// `F_μ(V) = E(V) − μ Σ log(ρ_i − b_i)`; `+∞` if a waypoint is not above its bound.
fn barrier_merit(w: &[Vector3<f64>], k: &[Clearance], b: &[f64], mu: f64) -> f64 {
    let mut f = energy(w);
    for (q, bi) in k.iter().zip(b) {
        if q.distance.is_finite() {
            let slack = q.distance - bi;
            if slack.is_nan() || slack <= 0.0 {
                return f64::INFINITY;
            }
            f -= mu * slack.ln();
        }
    }
    f
}

/// The Newton step of `F_μ`: `H Δ = −∇F_μ` with `∇F_μ = ∇E − μ Σ ∇ρ_i/s_i`
/// (`s_i = ρ_i − b_i`) and
/// `H = 2·tridiag(−1, 2, −1) ⊗ I₃ + Σ (μ ∇ρ_i ∇ρ_iᵀ/s_i² − (μ/s_i) ∇²ρ_i)`, where `curv`
/// holds the `∇²ρ_i` known (else zero: the Gauss–Newton Hessian, positive definite);
/// with the slope `∇F_μᵀΔ`.
fn newton_step(
    w: &[Vector3<f64>],
    k: &[Clearance],
    b: &[f64],
    mu: f64,
    curv: &[Option<Matrix3<f64>>],
) -> Option<(Vec<Vector3<f64>>, f64)> {
    let n = w.len();
    let mut d = Vec::with_capacity(n - 2);
    let mut r = Vec::with_capacity(n - 2);
    for (i, (q, bi)) in k.iter().zip(b).enumerate() {
        let mut block = Matrix3::identity() * 4.0;
        let mut grad = (w[i + 1] * 2.0 - w[i] - w[i + 2]) * 2.0;
        if q.distance.is_finite() {
            let slack = q.distance - bi;
            grad -= q.direction * (mu / slack);
            block += q.direction * q.direction.transpose() * (mu / (slack * slack));
            if let Some(hessian) = curv[i] {
                block -= hessian * (mu / slack);
            }
        }
        d.push(block);
        r.push(-grad);
    }
    let step = solve_tridiagonal(&d, &r)?;
    let slope = -r.iter().zip(&step).map(|(g, s)| g.dot(s)).sum::<f64>();
    Some((step, slope))
}

/// Where a waypoint's unscaled `∇²ρ` was computed, and what it was (`None`: no finite
/// clearance at a moved point).
type CachedCurvature = (Vector3<f64>, Option<Matrix3<f64>>);

/// `∇²ρ` at the waypoints within `near` of their bounds, by forward differences of the
/// checker's gradient (steps of 10⁻⁶ m, symmetrised), scaled down where the barrier's
/// multiplier `μ/s` times it would exceed 2 (half the energy's diagonal): the rest of `H`
/// then stays positive definite block by block. `cache[i]` holds where `w[i + 1]`'s
/// unscaled `∇²ρ` was last computed and what it was; it is reused while the waypoint is
/// within `reuse` of that point.
#[allow(clippy::too_many_arguments)]
fn curvatures<C: StateValidityChecker + ?Sized>(
    checker: &C,
    w: &[Vector3<f64>],
    k: &[Clearance],
    b: &[f64],
    mu: f64,
    near: f64,
    reuse: f64,
    cache: &mut [Option<CachedCurvature>],
) -> Vec<Option<Matrix3<f64>>> {
    const EPS: f64 = 1e-6;
    k.iter()
        .zip(b)
        .zip(cache.iter_mut())
        .enumerate()
        .map(|(i, ((q, bi), cached))| {
            let slack = q.distance - bi;
            if !(q.distance.is_finite() && slack < near) {
                return None;
            }
            let p = w[i + 1];
            let h = match cached {
                Some((at, h)) if reuse > 0.0 && (p - *at).norm() <= reuse => *h,
                _ => {
                    let h = difference_hessian(checker, &p, q, EPS);
                    *cached = Some((p, h));
                    h
                }
            }?;
            let size = h.norm() * mu / slack;
            Some(if size > 2.0 { h * (2.0 / size) } else { h })
        })
        .collect()
}

/// The symmetrised forward-difference `∇²ρ` at `p` (`q` its clearance) with step `eps`;
/// `None` where a moved point has no finite clearance.
fn difference_hessian<C: StateValidityChecker + ?Sized>(
    checker: &C,
    p: &Vector3<f64>,
    q: &Clearance,
    eps: f64,
) -> Option<Matrix3<f64>> {
    let mut m = Matrix3::zeros();
    for axis in 0..3 {
        let mut e = Vector3::zeros();
        e[axis] = eps;
        let moved = checker.clearance(&(p + e));
        if !moved.distance.is_finite() {
            return None;
        }
        m.set_column(axis, &((moved.direction - q.direction) / eps));
    }
    Some((m + m.transpose()) * 0.5)
}

/// Stage 2 in place: the interior waypoints of `w` minimise `E` above the bounds
/// `b_i = min(c_i, ρ_i − 10⁻⁹)` (`c[i]` for `w[i + 1]`; a waypoint that starts nearer
/// than its target may not come nearer), by a log-barrier continuation: Newton steps on
/// `F_μ` for `μ = τ·h²`, `τ` in `taus`, each with a backtracking (Armijo) line search
/// that keeps every waypoint above its bound and inside the workspace.
fn minimise<C: StateValidityChecker + ?Sized>(
    checker: &C,
    w: &mut [Vector3<f64>],
    c: &[f64],
    h: f64,
    settings: &TautSettings,
    taus: &[f64],
) {
    let n = w.len();
    if n < 3 {
        return;
    }
    let mut k = clearances(checker, &w[1..n - 1]);
    let b: Vec<f64> = k
        .iter()
        .zip(c)
        .map(|(q, ci)| ci.min(q.distance - 1e-9))
        .collect();
    let mut cache = vec![None; k.len()];
    for &tau in taus {
        let mu = tau * h * h;
        let mut f = barrier_merit(w, &k, &b, mu);
        for _ in 0..settings.newton_steps {
            // Newton with ρ's curvature where the waypoints touch their bounds; if that
            // is not a descent direction, Gauss–Newton.
            let curv = curvatures(
                checker,
                w,
                &k,
                &b,
                mu,
                h,
                settings.curvature_reuse,
                &mut cache,
            );
            let none = vec![None; k.len()];
            let Some((step, slope)) = newton_step(w, &k, &b, mu, &curv)
                .filter(|(_, slope)| *slope < 0.0)
                .or_else(|| newton_step(w, &k, &b, mu, &none))
            else {
                return;
            };
            // The Newton decrement: stop when the model gains under 10⁻¹⁶ m².
            if -slope < 1e-16 {
                break;
            }
            // ρ is convex for a convex obstacle, so it stays above its tangent: no
            // waypoint crosses its bound before α = s_i / (−∇ρ_iᵀ Δ_i) (the nearest
            // obstacle; the line search checks the others).
            let mut alpha: f64 = 1.0;
            for ((q, bi), s) in k.iter().zip(&b).zip(&step) {
                let closing = -q.direction.dot(s);
                if q.distance.is_finite() && closing > 0.0 {
                    alpha = alpha.min(0.99 * (q.distance - bi) / closing);
                }
            }
            let mut accepted = None;
            for _ in 0..BACKTRACKS {
                let mut trial = w.to_vec();
                for (i, s) in step.iter().enumerate() {
                    trial[i + 1] += s * alpha;
                }
                if trial[1..n - 1].iter().all(|p| checker.in_workspace(p)) {
                    let kt = clearances(checker, &trial[1..n - 1]);
                    let ft = barrier_merit(&trial, &kt, &b, mu);
                    if ft <= f + 1e-4 * alpha * slope {
                        accepted = Some((trial, kt, ft));
                        break;
                    }
                }
                alpha *= 0.5;
            }
            let Some((trial, kt, ft)) = accepted else {
                break;
            };
            w.copy_from_slice(&trial);
            k = kt;
            f = ft;
        }
    }
}

/// `u` pushed out along the clearance gradient until its clearance is at least `target`
/// (three Newton steps on `ρ`, whose gradient has unit length).
fn push_out<C: StateValidityChecker + ?Sized>(
    checker: &C,
    mut u: Vector3<f64>,
    target: f64,
) -> Vector3<f64> {
    for _ in 0..3 {
        let k = checker.clearance(&u);
        if !k.distance.is_finite() || k.distance >= target {
            break;
        }
        u += k.direction * (target - k.distance);
    }
    u
}

/// Appends to `out` waypoints after `a` up to and including `b` whose pieces the
/// validator accepts: `b` itself if `a → b` is valid, else a waypoint pushed out from the
/// midpoint (margins `δ`, `4δ`, `16δ`) and each half in turn, at most `depth` levels deep.
/// `false`, with `out` as it was, if that fails.
fn repair<C: StateValidityChecker + MotionValidator + ?Sized>(
    checker: &C,
    (a, b): (Vector3<f64>, Vector3<f64>),
    margin: f64,
    depth: usize,
    out: &mut Vec<Vector3<f64>>,
) -> bool {
    if checker.check_motion(&a, &b) {
        out.push(b);
        return true;
    }
    if depth == 0 {
        return false;
    }
    let mark = out.len();
    for m in [margin, 4.0 * margin, 16.0 * margin] {
        let u = push_out(checker, (a + b) * 0.5, checker.min_clearance() + m);
        if checker.is_valid(&u)
            && repair(checker, (a, u), margin, depth - 1, out)
            && repair(checker, (u, b), margin, depth - 1, out)
        {
            return true;
        }
        out.truncate(mark);
    }
    false
}

/// Forward then backward greedy shortcutting.
fn shortcut_both_ways<M: MotionValidator + ?Sized>(p: &Path, validator: &M) -> Path {
    let mut q = p.shortcut(validator);
    q.waypoints.reverse();
    let mut q = q.shortcut(validator);
    q.waypoints.reverse();
    q
}

/// Drops the waypoints a valid straight piece can skip, galloping forward: from waypoint
/// `i`, the skips `j = i + 2, i + 4, i + 8, …` are tried while the validator accepts
/// them, then the last accepted and the first rejected are bisected. A taut path is
/// straight between its bends, so this checks `O(log)` short pieces per kept waypoint
/// where [`Path::shortcut`] tries every later waypoint from the far end (long pieces
/// that sweep much of the scene). Never longer (triangle inequality); every piece of
/// the result was accepted, or is a piece of `p`.
fn gallop_shortcut<M: MotionValidator + ?Sized>(p: &Path, validator: &M) -> Path {
    let w = &p.waypoints;
    if w.len() <= 2 {
        return p.clone();
    }
    let last = w.len() - 1;
    let mut out = vec![w[0]];
    let mut i = 0;
    while i < last {
        // `good`: a skip known valid (a piece of `p` itself), `bad`: one rejected.
        let (mut good, mut bad) = (i + 1, None);
        let mut skip = 2;
        while bad.is_none() && good < last {
            let j = (i + skip).min(last);
            if validator.check_motion(&w[i], &w[j]) {
                good = j;
            } else {
                bad = Some(j);
            }
            skip *= 2;
        }
        if let Some(mut bad) = bad {
            while bad - good > 1 {
                let mid = good + (bad - good) / 2;
                if validator.check_motion(&w[i], &w[mid]) {
                    good = mid;
                } else {
                    bad = mid;
                }
            }
        }
        out.push(w[good]);
        i = good;
    }
    Path::new(out)
}

/// Stage 1: string pulling over pieces of at most `piece`, while it gains over 1e-9 m.
fn string_pull<M: MotionValidator + ?Sized>(
    p: &Path,
    validator: &M,
    piece: f64,
    rounds: usize,
) -> Path {
    let mut best = shortcut_both_ways(p, validator);
    for _ in 0..rounds {
        let next = shortcut_both_ways(&best.discretise(piece), validator);
        if next.length() < best.length() - 1e-9 {
            best = next;
        } else {
            break;
        }
    }
    best
}

impl Path {
    /// The path pulled taut around the obstacles (module docs): string pulling, then the
    /// waypoints of equal pieces of about `settings.piece` minimise the discrete energy
    /// `Σ‖v_{i+1} − v_i‖²` against the band's edge, then greedy shortcutting. Starts and
    /// ends where `self` does, is never longer than `self.shortcut(checker)`, and every
    /// piece of it was accepted by `checker.check_motion` (given that `self`'s pieces
    /// are valid). Waypoints do not slide along the workspace's walls: a step that would
    /// leave the workspace is not taken.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Aabb;
    /// use cdpr_plan::{Path, SphereWorld, TautSettings};
    /// use nalgebra::Vector3;
    /// // Around a unit sphere from (-2, 0, 0) to (2, 0, 0) via a far corner. The shortest
    /// // path is two tangents and an arc: 2·√3 + π/3 ≈ 4.5113 m.
    /// let ws = Aabb::new(Vector3::repeat(-3.0), Vector3::repeat(3.0));
    /// let world = SphereWorld::new(ws, vec![(Vector3::zeros(), 1.0)], 0.0, 0.0);
    /// let detour = Path::new(vec![Vector3::new(-2.0, 0.0, 0.0), Vector3::new(0.0, 2.5, 0.0), Vector3::new(2.0, 0.0, 0.0)]);
    /// let greedy = detour.shortcut(&world);
    /// let taut = detour.pull_taut(&world, &TautSettings::default());
    /// let shortest = 2.0 * 3f64.sqrt() + std::f64::consts::PI / 3.0;
    /// assert!(greedy.length() > shortest + 0.8);
    /// assert!(taut.length() < shortest + 1e-3);
    /// ```
    pub fn pull_taut<C: StateValidityChecker + MotionValidator + ?Sized>(
        &self,
        checker: &C,
        settings: &TautSettings,
    ) -> Path {
        let mut best = self.shortcut(checker);
        for _ in 0..3 {
            let pulled = string_pull(
                &best,
                checker,
                settings.coarse_piece,
                settings.coarse_rounds,
            );
            let taut = minimise_energy(&pulled, checker, settings, &TAUS).unwrap_or(pulled);
            let gain = best.length() - taut.length();
            if gain > 0.0 {
                best = taut;
            }
            if gain <= 1e-4 * best.length() {
                break;
            }
        }
        best
    }
}

/// Stages 2–4 on a path whose pieces are valid; `None` if it is straight or a rejected
/// piece cannot be repaired.
fn minimise_energy<C: StateValidityChecker + MotionValidator + ?Sized>(
    path: &Path,
    checker: &C,
    settings: &TautSettings,
    taus: &[f64],
) -> Option<Path> {
    if path.len() <= 2 {
        return None;
    }
    let length = path.length();
    let pieces = ((length / settings.piece).ceil() as usize).clamp(2, settings.max_pieces.max(2));
    let h = length / pieces as f64;
    let mut w = path.discretise(h).waypoints;
    let c = vec![checker.min_clearance() + settings.margin; w.len() - 2];
    minimise(checker, &mut w, &c, h, settings, taus);
    let rejected: Vec<usize> = (0..w.len() - 1)
        .filter(|&i| !checker.check_motion(&w[i], &w[i + 1]))
        .collect();
    let mut valid = Vec::with_capacity(w.len() + 4 * rejected.len());
    valid.push(w[0]);
    for i in 0..w.len() - 1 {
        if rejected.binary_search(&i).is_err() {
            valid.push(w[i + 1]);
        } else if !repair(checker, (w[i], w[i + 1]), settings.margin, 4, &mut valid) {
            return None;
        }
    }
    if !settings.gallop {
        return Some(shortcut_both_ways(&Path::new(valid), checker));
    }
    let forward = gallop_shortcut(&Path::new(valid), checker);
    let mut backward = Path::new(forward.waypoints.into_iter().rev().collect());
    backward = gallop_shortcut(&backward, checker);
    backward.waypoints.reverse();
    Some(backward)
}

#[cfg(test)]
mod tests;
