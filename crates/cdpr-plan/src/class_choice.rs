//! Choosing the homotopy class of the taut path (beyond \[P1\]). Pulling taut
//! ([`crate::taut`]) is local: after its string pulling it keeps the class of the path it
//! is given, so the planner's first solution decides the length. Among clutter the first
//! solution's class is often not the shortest (on S4 the seed's own taut path is 2.84–2.86
//! m where the best class gives 2.578 m). [`choose_class`] spends a fixed count of extra
//! searches on the choice:
//!
//! 1. `K = planner.taut_candidates` plain-RRT\* first solutions with the planner's own
//!    checker, problem and settings (algorithm `rrt_star`), seeded
//!    [`candidate_seed`]`(seed, k)` for `k = 1…K`; a candidate that finds no path within
//!    the planner's iteration budget ends the search (the next would spend as much).
//! 2. Each is string-pulled ([`crate::taut`]'s stage 1, pieces of [`ESTIMATE_PIECE`]):
//!    a valid path, so its length `e_k` bounds the taut length of its class from above.
//! 3. The candidate with the least `(e_k, k)` is pulled taut in full — only when
//!    `e_k ≤ PULL_RATIO · ℓ₀` ([`PULL_RATIO`]), `ℓ₀` the taut length of the planner's own
//!    path: string pulling leaves a path up to about 6 % above its class's taut length
//!    around boxes (more round curved obstacles, where the planner's own class is usually
//!    as short as any, as on S3).
//! 4. The result is the shorter of the two taut paths (the planner's own on a tie), and
//!    the candidate's only if every piece of it passes the checker's motion check: never
//!    longer than the planner's own taut path.
//!
//! A planner whose own taut path is the straight segment skips the choice (nothing is
//! shorter). Everything is counted, nothing timed (the planner's `time_limit` still stops
//! a candidate's search, as it stops the planner's): the same seed gives the same path
//! on any machine and thread count. The raw path, its cost and the planner's counters
//! stay the planner's own; the candidates' queries are counted in the checker's counts.

use crate::path::Path;
use crate::planner::{Planner, PlannerStatus};
use crate::rrt_star::RrtStar;
use crate::settings::PlannerAlgorithm;
use crate::taut::{TautSettings, string_pull};
use crate::termination::Termination;
use crate::validity::{MotionValidator, StateValidityChecker};
use std::time::{Duration, Instant};

/// The piece length of a candidate's string pulling (the class estimate), m: coarser
/// than the taut pass's 0.02 m, which ranks the classes of S4 and the clutter scenes as
/// well at about half the cost.
pub const ESTIMATE_PIECE: f64 = 0.05;
/// Rounds of a candidate's string pulling at most (more change the ranking on none of
/// the bench's scenes).
pub const ESTIMATE_ROUNDS: usize = 2;
/// The best candidate is pulled taut only when its string-pulled length is at most this
/// many times the planner's own taut length.
pub const PULL_RATIO: f64 = 1.06;

/// The seed of the `k`-th candidate of a planner seeded `seed`: SplitMix64's output
/// function of `seed + k·0x9E3779B97F4A7C15` (wrapping), so that nearby seeds give
/// unrelated candidates and `k = 0` is not the planner's own seed.
///
/// # Example
/// ```
/// use cdpr_plan::class_choice::candidate_seed;
/// assert_eq!(candidate_seed(1, 1), candidate_seed(1, 1));
/// assert_ne!(candidate_seed(1, 1), candidate_seed(1, 2));
/// assert_ne!(candidate_seed(1, 2), candidate_seed(2, 1));
/// assert_ne!(candidate_seed(7, 0), 7);
/// ```
pub fn candidate_seed(seed: u64, k: u64) -> u64 {
    let mut z = seed.wrapping_add(k.wrapping_mul(0x9E37_79B9_7F4A_7C15));
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// What [`choose_class`] did; serialised (as `cdpr plan --json`'s `taut_choice`) with
/// the fields that are none left out.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ClassChoice {
    /// Candidates searched (at most `taut_candidates`; fewer when one found no path).
    pub searched: u64,
    /// Candidates that reached the goal.
    pub solved: u64,
    /// The path returned: 0 the planner's own taut path, `k ≥ 1` the `k`-th candidate's.
    pub chosen: u64,
    /// The chosen candidate's seed ([`candidate_seed`]); none for the planner's own.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub chosen_seed: Option<u64>,
    /// The taut length `ℓ₀` of the planner's own path, m.
    pub own_taut_length: f64,
    /// The best candidate `k` (least string-pulled length); none without one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub best_candidate: Option<u64>,
    /// Its string-pulled length `e_k`, m.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub best_candidate_estimate: Option<f64>,
    /// Its taut length, m, when it was pulled (`e_k ≤ PULL_RATIO·ℓ₀`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub best_candidate_taut_length: Option<f64>,
}

/// Whether every piece of `path` passes `checker`'s motion check.
pub fn pieces_valid<M: MotionValidator + ?Sized>(path: &Path, checker: &M) -> bool {
    path.waypoints
        .windows(2)
        .all(|w| checker.check_motion(&w[0], &w[1]))
}

/// The shortest taut path among the planner's own taut path `own` (its pieces valid) and
/// the best of `planner.settings().taut_candidates` candidates (module docs), with what
/// was done. `started`: when the run began, for the planner's `time_limit`.
///
/// # Example
/// ```
/// use cdpr_model::Aabb;
/// use cdpr_plan::class_choice::{choose_class, pieces_valid};
/// use cdpr_plan::*;
/// use nalgebra::Vector3;
/// // A ball of radius 0.05 past two spheres in a unit box.
/// let ws = Aabb::new(Vector3::zeros(), Vector3::repeat(1.0));
/// let spheres = vec![(Vector3::new(0.5, 0.5, 0.5), 0.2), (Vector3::new(0.3, 0.7, 0.5), 0.1)];
/// let world = SphereWorld::new(ws.clone(), spheres, 0.05, 0.01);
/// let problem = ProblemDefinition::new(Vector3::new(0.1, 0.5, 0.5), Vector3::new(0.9, 0.5, 0.5), 0.02);
/// let settings = PlannerSettings { taut_candidates: 4, ..PlannerSettings::default() }
///     .with_algorithm(PlannerAlgorithm::RrtStar);
/// let mut planner = RrtStar::new(StateSpace::new(ws, Vector3::zeros()), world, problem, settings);
/// planner.solve(&Termination::Iterations(5000).or(Termination::FirstSolution));
/// let own = planner.solution().unwrap().pull_taut(planner.checker(), &TautSettings::default());
/// let (path, choice) = choose_class(&planner, own.clone(), std::time::Instant::now());
/// assert!(path.length() <= own.length());
/// assert_eq!(choice.own_taut_length, own.length());
/// assert!(pieces_valid(&path, planner.checker()));
/// assert_eq!(choice.searched, 4);
/// ```
pub fn choose_class<C: StateValidityChecker + MotionValidator>(
    planner: &RrtStar<C>,
    own: Path,
    started: Instant,
) -> (Path, ClassChoice) {
    let settings = planner.settings();
    let checker = planner.checker();
    let mut choice = ClassChoice {
        searched: 0,
        solved: 0,
        chosen: 0,
        chosen_seed: None,
        own_taut_length: own.length(),
        best_candidate: None,
        best_candidate_estimate: None,
        best_candidate_taut_length: None,
    };
    if own.len() <= 2 {
        return (own, choice);
    }
    let limit = cdpr_model::budget::Budget::from_secs(settings.time_limit).limit();
    let mut best: Option<(f64, u64, Path)> = None;
    for k in 1..=settings.taut_candidates {
        let remaining = limit.saturating_sub(started.elapsed());
        if remaining == Duration::ZERO {
            break;
        }
        let mut candidate = RrtStar::new(
            planner.space().clone(),
            checker,
            planner.problem().clone(),
            settings
                .clone()
                .with_algorithm(PlannerAlgorithm::RrtStar)
                .with_seed(candidate_seed(settings.seed, k)),
        );
        let termination = Termination::Iterations(settings.max_iterations)
            .or(Termination::WallTime(remaining))
            .or(Termination::FirstSolution);
        choice.searched += 1;
        let solved = candidate.solve(&termination) == PlannerStatus::ExactSolution;
        let Some(raw) = candidate.solution().filter(|_| solved) else {
            break;
        };
        choice.solved += 1;
        let pulled = string_pull(&raw, checker, ESTIMATE_PIECE, ESTIMATE_ROUNDS);
        let e = pulled.length();
        if best.as_ref().is_none_or(|(b, _, _)| e < *b) {
            best = Some((e, k, pulled));
        }
    }
    let Some((e, k, pulled)) = best else {
        return (own, choice);
    };
    choice.best_candidate = Some(k);
    choice.best_candidate_estimate = Some(e);
    if e > PULL_RATIO * choice.own_taut_length {
        return (own, choice);
    }
    let taut = pulled.pull_taut(checker, &TautSettings::default());
    choice.best_candidate_taut_length = Some(taut.length());
    if taut.length() < choice.own_taut_length && pieces_valid(&taut, checker) {
        choice.chosen = k;
        choice.chosen_seed = Some(candidate_seed(settings.seed, k));
        return (taut, choice);
    }
    (own, choice)
}
