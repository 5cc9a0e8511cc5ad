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
//!    `τ = 10⁻², 10⁻⁴`. The Hessian,
//!    `2·tridiag(−1, 2, −1) ⊗ I₃ + Σ (μ ∇ρ_i ∇ρ_iᵀ/s_i² − (μ/s_i) ∇²ρ_i)` with
//!    `s_i = ρ_i − b_i`, is block tridiagonal and solved in `O(n)`. `∇²ρ` comes from
//!    forward differences of the checker's gradient at the waypoints near their bounds:
//!    without it, sliding the path round a curved obstacle converges at a crawl (the
//!    multipliers `μ/s_i` times the obstacle's curvature are what turns it), and where the
//!    Hessian with it does not give a descent direction, the Gauss–Newton Hessian
//!    (without it) is used. Where the decrement vanishes but that Hessian has negative
//!    curvature (a saddle of the length, such as a path round the far side of a ball,
//!    towards which Newton's steps head), the path leaves along the direction of negative
//!    curvature, one piece long, if that lowers `F_μ` — unless the path came back to
//!    the merit the last escape left from (the escape led round a cycle, see below). A
//!    step starts where the first waypoint would meet its bound along the tangent of `ρ`
//!    (the distance to a convex obstacle is convex, so it stays above its tangent) and
//!    backtracks until `F_μ` falls (Armijo) with every waypoint above its bound and in the
//!    workspace. A waypoint's `∇²ρ` is reused until it has moved `curvature_reuse`; a
//!    waypoint provably more than `far` above its bound (`ρ` is 1-Lipschitz, so
//!    `ρ(p) ≥ ρ(a) − ‖p − a‖` from where it was last asked) carries no barrier term that
//!    step and is not asked again until the bound no longer proves it. The far set can
//!    make the iteration cycle: a waypoint at its edge passes in and out of it every step
//!    (its barrier term, there or not, moves it back across), or an escape that lowers
//!    `F_μ` only by moving a waypoint out of it leads back to where it left; a barrier
//!    weight ends when the merit and the near set repeat (two steps apart), or when the
//!    path comes back to the merit of its last escape (within 10⁻¹² of it). In the pulls
//!    of S4's whole runs over seeds 1–21, the cycles had taken 9 of 135 barrier weights to
//!    the cap of 100 Newton steps; now none. Every query goes
//!    through the waypoint's own [`NearMemo`]
//!    ([`StateValidityChecker::clearance_near`]): the same value to rounding (for
//!    [`crate::CdprChecker`], by cdpr-collide's prism closed form where it applies), but among many
//!    obstacles only those whose Lipschitz bound `ρ_j(a) − ‖p − a‖` could be the least
//!    are asked.
//! 3. **Checking**: every piece goes to the motion validator (the platform's swept body). A
//!    chord cuts into the band by up to `h²/(8R)` where the band's edge bends with radius
//!    `R`; a rejected piece gets waypoints pushed out from its midpoint, bisecting.
//! 4. A shortcut, forward and backward, drops the waypoints a straight valid piece can
//!    skip; it gallops (tries skips of 2, 4, 8, … waypoints, then bisects), so it checks
//!    short pieces rather than every later waypoint from the far end.
//!
//! [`TautSettings::precise`] turns off the reuse, the far waypoints and the gallop: the
//! reference the default is tested against.
//!
//! String pulling of a taut path can still find a shorter homotopy class, so stages 1–4
//! repeat while a round shortens the path by more than 10⁻⁴ of its length (three rounds at
//! most); from the second round on, stage 1 starts from a taut path, straight between its
//! bends, and its shortcuts gallop as stage 4's do (on S3 that cut the pass's motion checks
//! from 4164 to 673 per run with every length of seeds 1–21 the same to the bit). A round's result is kept only if it is shorter, so the pass never lengthens a
//! path, and every piece of what it returns was accepted by the validator. Deterministic:
//! no randomness, the same input gives the same path bit for bit.

use crate::path::Path;
use crate::validity::{Clearance, MotionValidator, NearMemo, StateValidityChecker};
use nalgebra::Vector3;
use newton::{barrier_merit, clearances, curvatures, negative_curvature, newton_step};

mod newton;
mod shortcut;

pub(crate) use shortcut::string_pull;
use shortcut::{shortcut_by, string_pull_by};

/// Settings of [`Path::pull_taut`]. Finer pieces follow a curved obstacle more closely
/// (a chord of length `h` on a bend of radius `R` cuts `h²/(8R)` into the band, which the
/// margin and the repair absorb) at the cost of more waypoints to move.
///
/// The default reuses a waypoint's curvature until it has moved `curvature_reuse`, asks
/// no clearance of waypoints provably `far` from their bounds, and gallops in the final
/// shortcut; [`TautSettings::precise`] computes fresh curvatures every Newton step, asks
/// every waypoint's clearance every trial and shortcuts from the far end, the reference
/// the default is checked against.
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
    /// A waypoint whose clearance is provably (ρ is 1-Lipschitz) more than this above
    /// its bound carries no barrier term and is not asked for its clearance, m; zero:
    /// every waypoint, every trial.
    pub far: f64,
    /// Whether the final shortcut, and the string pulling after the first round, gallop
    /// forward (check short pieces first) rather than try every later waypoint from the
    /// far end ([`Path::shortcut`]).
    pub gallop: bool,
}

impl Default for TautSettings {
    /// Pieces of 0.02 m for both stages, at most 10 rounds of string pulling and 2000
    /// pieces, margin 2·10⁻⁴ m, at most 100 Newton steps per barrier weight, curvatures
    /// reused within 1 mm, waypoints 0.1 m above their bounds left out, the final
    /// shortcut galloping.
    fn default() -> Self {
        Self {
            curvature_reuse: 1e-3,
            gallop: true,
            far: 0.1,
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
            far: 0.0,
        }
    }
}

/// The relative tolerance of the taut length, `10⁻⁴`: the pass stops its rounds when one
/// gains less than this share of the length, and a change in the last bits of the
/// clearances (a different but as exact distance routine, another floating-point order)
/// moves the string pulling's and the repair's discrete choices, so the length of the
/// path it settles on moves within about this share (measured on S4 over seeds 1–21:
/// ±5·10⁻⁵). Two taut lengths of one class agree to this tolerance, not to the bit.
///
/// # Example
/// ```
/// use cdpr_plan::taut::LENGTH_TOLERANCE;
/// // On S4's 2.578 m path: 0.26 mm.
/// assert!((2.578 * LENGTH_TOLERANCE - 2.578e-4).abs() < 1e-12);
/// ```
pub const LENGTH_TOLERANCE: f64 = 1e-4;

/// The barrier weights `μ = τ·h²` of the continuation, largest first. A waypoint on a
/// bend of radius `R` feels `‖∇E_i‖ ≈ 2h²/R`, so at the end it sits `μ/‖∇E_i‖ ≈ τR/2`
/// (here 5·10⁻⁵·R) above its bound: on S3's band edge (`R` ≈ 0.26 m), 13 µm. Two
/// weights, a hundredfold apart: with 10⁻³ between them (as before) the pass asked S3
/// 16 % and S4 9 % more clearances (medians over seeds 1–21: 10 487 against 9 043, and
/// 22 419 against 20 646) for the same lengths (to 3·10⁻¹¹ of them); starting lower (10⁻³ or 3·10⁻³) lengthens an S4 seed by more than
/// [`LENGTH_TOLERANCE`].
const TAUS: [f64; 2] = [1e-2, 1e-4];

/// Halvings of a Newton step before the barrier weight is given up on.
const BACKTRACKS: usize = 12;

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
    go_on: &dyn Fn() -> bool,
) {
    let n = w.len();
    if n < 3 {
        return;
    }
    // One memo of the obstacles around each interior waypoint: its queries (trial
    // points, curvature differences) stay near it.
    let mut memo = vec![NearMemo::default(); n - 2];
    let mut k = clearances(checker, &w[1..n - 1], &mut memo);
    let b: Vec<f64> = k
        .iter()
        .zip(c)
        .map(|(q, ci)| ci.min(q.distance - 1e-9))
        .collect();
    let mut cache = vec![None; k.len()];
    // Where each `k[i]` was computed: the waypoint itself, except for waypoints far from
    // their bounds, whose clearance is not asked again while ρ's 1-Lipschitz bound
    // `ρ(p) ≥ ρ(a) − ‖p − a‖` keeps them more than `settings.far` above their bound.
    let mut at: Vec<Vector3<f64>> = w[1..n - 1].to_vec();
    let free = Clearance {
        distance: f64::INFINITY,
        direction: Vector3::zeros(),
    };
    let lower = |q: &Clearance, bi: f64, a: &Vector3<f64>, p: &Vector3<f64>| {
        q.distance - bi - (p - a).norm()
    };
    for &tau in taus {
        let mu = tau * h * h;
        let mut escaped_from = None;
        // This step's and the step before's merit and near set.
        let mut last: Option<(f64, Vec<bool>)> = None;
        let mut before_last: Option<(f64, Vec<bool>)> = None;
        for _ in 0..settings.newton_steps {
            if !go_on() {
                return;
            }
            // The far waypoints carry no barrier term this step (the merit below is
            // this step's, so the line search compares like with like); a waypoint no
            // longer surely far gets its clearance again.
            for i in 0..k.len() {
                let p = w[i + 1];
                if at[i] != p && lower(&k[i], b[i], &at[i], &p) <= settings.far {
                    k[i] = checker.clearance_near(&p, &mut memo[i]);
                    at[i] = p;
                }
            }
            let near: Vec<bool> = (0..k.len())
                .map(|i| {
                    settings.far <= 0.0 || lower(&k[i], b[i], &at[i], &w[i + 1]) <= settings.far
                })
                .collect();
            let active: Vec<Clearance> = k
                .iter()
                .zip(&near)
                .map(|(q, &near)| if near { *q } else { free })
                .collect();
            let f = barrier_merit(w, &active, &b, mu);
            // A waypoint at the edge of the far set can flip in and out of it every step
            // (its barrier term, there or not, moves it back across): the same merit with
            // the same near set as two steps before is that cycle, not progress.
            if let Some((f2, near2)) = &before_last
                && *near2 == near
                && last.as_ref().is_some_and(|(_, near1)| *near1 != near)
                && (f - f2).abs() <= 1e-12 * f.abs()
            {
                break;
            }
            before_last = last.take();
            last = Some((f, near.clone()));
            // Newton with ρ's curvature where the waypoints touch their bounds; if that
            // is not a descent direction, Gauss–Newton.
            let curv = curvatures(
                checker,
                w,
                &active,
                &b,
                mu,
                h,
                settings.curvature_reuse,
                &mut cache,
                &mut memo,
            );
            let none = vec![None; k.len()];
            let Some((mut step, mut slope)) = newton_step(w, &active, &b, mu, &curv)
                .filter(|(_, slope)| *slope < 0.0)
                .or_else(|| newton_step(w, &active, &b, mu, &none))
            else {
                return;
            };
            // The Newton decrement: stop when the model gains under 10⁻¹⁶ m², unless
            // the Hessian there has negative curvature. Then the path is at (or heading
            // for) a saddle of the length, such as a path round the far side of a ball,
            // and it leaves along that direction, one piece long, if `F_μ` falls.
            if -slope < 1e-16 {
                // Back at the merit the last escape left from: the escape led round in a
                // cycle (its waypoints pass in and out of the far set), not off a saddle.
                if escaped_from.is_some_and(|fe: f64| f >= fe - 1e-12 * fe.abs()) {
                    break;
                }
                escaped_from = Some(f);
                let curved = curv.iter().any(Option::is_some);
                let escape = curved.then(|| negative_curvature(w, &active, &b, mu, &curv));
                let Some((d, gd, dhd)) = escape.flatten() else {
                    break;
                };
                step = d.iter().map(|v| v * h).collect();
                slope = h * gd + 0.5 * h * h * dhd;
            }
            // ρ is convex for a convex obstacle, so it stays above its tangent: no
            // waypoint crosses its bound before α = s_i / (−∇ρ_iᵀ Δ_i) (the nearest
            // obstacle; the line search checks the others).
            let mut alpha: f64 = 1.0;
            for ((q, bi), s) in active.iter().zip(&b).zip(&step) {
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
                    // Near waypoints: their clearance at the trial point. Far ones: the
                    // Lipschitz bound, or (when it no longer proves them above their
                    // bound) their clearance, which must be above it.
                    let mut kt = k.clone();
                    let mut at_t = at.clone();
                    let mut merit_k = active.clone();
                    let mut feasible = true;
                    for i in 0..k.len() {
                        let p = trial[i + 1];
                        if near[i] || lower(&k[i], b[i], &at[i], &p) <= 0.0 {
                            kt[i] = checker.clearance_near(&p, &mut memo[i]);
                            at_t[i] = p;
                            if near[i] {
                                merit_k[i] = kt[i];
                            } else if kt[i].distance.is_nan() || kt[i].distance <= b[i] {
                                feasible = false;
                            }
                        }
                    }
                    let ft = if feasible {
                        barrier_merit(&trial, &merit_k, &b, mu)
                    } else {
                        f64::INFINITY
                    };
                    if ft <= f + 1e-4 * alpha * slope {
                        accepted = Some((trial, kt, at_t));
                        break;
                    }
                }
                alpha *= 0.5;
            }
            let Some((trial, kt, at_t)) = accepted else {
                break;
            };
            w.copy_from_slice(&trial);
            k = kt;
            at = at_t;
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
    // The pass's own clearance routine (`clearance_near`), as the minimisation's.
    let mut memo = NearMemo::default();
    for _ in 0..3 {
        let k = checker.clearance_near(&u, &mut memo);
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
        // Never given up (`go_on` always says yes), so the greedy fallback is not reached;
        // it stands in for a panic, which nothing here may do.
        let always = || true;
        self.pull_taut_while(checker, settings, &always)
            .unwrap_or_else(|| self.shortcut(checker))
    }

    /// [`Path::pull_taut`], given up (`None`) as soon as `go_on` says no — asked before
    /// every Newton step and every round: for a pull that may turn out not to be wanted
    /// ([`crate::class_choice::search_and_choose`]'s candidate). While `go_on` says yes it
    /// is the same pull to the bit.
    pub(crate) fn pull_taut_while<C: StateValidityChecker + MotionValidator + ?Sized>(
        &self,
        checker: &C,
        settings: &TautSettings,
        go_on: &dyn Fn() -> bool,
    ) -> Option<Path> {
        if !go_on() {
            return None;
        }
        let mut best = self.shortcut(checker);
        for round in 0..3 {
            if !go_on() {
                return None;
            }
            // The first round may change the class (shortcuts from the far end); a later
            // one starts from a taut path, straight between its bends, so it gallops.
            let pulled = string_pull_by(
                &best,
                checker,
                settings.coarse_piece,
                settings.coarse_rounds,
                settings.gallop && round > 0,
            );
            let taut = minimise_energy(&pulled, checker, settings, &TAUS, go_on);
            if !go_on() {
                return None;
            }
            let taut = taut.unwrap_or(pulled);
            let gain = best.length() - taut.length();
            if gain > 0.0 {
                best = taut;
            }
            if gain <= LENGTH_TOLERANCE * best.length() {
                break;
            }
        }
        Some(best)
    }
}

/// Stages 2–4 on a path whose pieces are valid; `None` if it is straight or a rejected
/// piece cannot be repaired.
fn minimise_energy<C: StateValidityChecker + MotionValidator + ?Sized>(
    path: &Path,
    checker: &C,
    settings: &TautSettings,
    taus: &[f64],
    go_on: &dyn Fn() -> bool,
) -> Option<Path> {
    if path.len() <= 2 {
        return None;
    }
    let length = path.length();
    let pieces = ((length / settings.piece).ceil() as usize).clamp(2, settings.max_pieces.max(2));
    let h = length / pieces as f64;
    let mut w = path.discretise(h).waypoints;
    let c = vec![checker.min_clearance() + settings.margin; w.len() - 2];
    minimise(checker, &mut w, &c, h, settings, taus, go_on);
    if !go_on() {
        return None;
    }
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
    Some(shortcut_by(&Path::new(valid), checker, settings.gallop))
}

#[cfg(test)]
mod tests;
