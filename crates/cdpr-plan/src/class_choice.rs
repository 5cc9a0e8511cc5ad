//! Choosing the homotopy class of the taut path (beyond \[P1\]). Pulling taut
//! ([`crate::taut`]) is local: after its string pulling it keeps the class of the path it
//! is given, so the planner's first solution decides the length. Among clutter the first
//! solution's class is often not the shortest (on S4 the seed's own taut path is 2.84–2.86
//! m where the best class gives 2.578 m). [`choose_class`] spends a fixed count of extra
//! searches on the choice:
//!
//! 1. `K = planner.taut_candidates` first solutions with the planner's own checker,
//!    problem and settings, by the planner's candidate algorithm
//!    ([`crate::PlannerAlgorithm::candidate`]: plain RRT\* for RRT\*-APF and RRT\*, RRT-Connect
//!    for RRT-Connect), seeded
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
//! [`search_and_choose`] (what [`crate::run_planner`] runs) is the same choice with the
//! candidates searched, string-pulled and the best pulled taut on a second thread
//! (rayon's pool, a clone of the checker) from the start, while the caller's thread runs
//! the planner's own search and pulls its path (the candidates need nothing from it): the
//! same raw path, path, choice and query counts as the planner's search and own pull
//! followed by [`choose_class`], in about the time of the longer of the two. (Started
//! after the planner's search, as before, the candidates waited for it on the seeds
//! where they take longer than the own pull; the median, where the own pull is the
//! longer, is the same either way.)
//!
//! A planner whose own taut path is the straight segment skips the choice (nothing is
//! shorter). Everything is counted, nothing timed (the planner's `time_limit` still stops
//! a candidate's search, as it stops the planner's): the same seed gives the same path
//! on any machine and thread count. The raw path, its cost and the planner's counters
//! stay the planner's own; the candidates' queries are counted in the checker's counts.

use crate::any_planner::AnyPlanner;
use crate::path::Path;
use crate::planner::{Planner, PlannerStatus};
use crate::problem::ProblemDefinition;
use crate::settings::PlannerSettings;
use crate::space::StateSpace;
use crate::taut::{TautSettings, string_pull};
use crate::termination::Termination;
use crate::validity::{CheckCounts, MotionValidator, StateValidityChecker};
use std::sync::OnceLock;
use std::sync::atomic::{AtomicU64, Ordering};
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
pub fn choose_class<P: Planner>(planner: &P, own: Path, started: Instant) -> (Path, ClassChoice) {
    if own.len() <= 2 {
        return (own.clone(), ClassChoice::skipped(&own));
    }
    let checker = planner.checker();
    let own_length = OwnLength::known(own.length());
    let found = search_candidates(
        checker,
        planner.space(),
        planner.problem(),
        planner.settings(),
        started,
        &own_length,
    );
    decide(own, found, checker, planner.settings().seed)
}

/// The planner's search (`search`: solve, then what it reports `S` and the raw path,
/// `None` if none) and its raw path pulled taut ([`crate::shorten`]) with the class
/// chosen as [`choose_class`] does, the candidates searched, string-pulled and the best
/// pulled taut on a clone of the checker on a second thread *while this one searches and
/// then pulls the planner's own path* (the candidates need nothing from the planner's
/// search): the same raw path,
/// path, choice and counts as `search`, the own pull, then [`choose_class`] (the clone's
/// queries are added to the checker's when the sequential choice would have asked them),
/// in about the time of the longer of the two. With one core available
/// (`std::thread::available_parallelism`, which an affinity mask or a cgroup quota
/// lowers) it is that sequence on this thread. The choice is `None` when there is no raw
/// path or the own taut path fails the motion check (the caller replaces it, and no
/// choice is made); the candidates still being searched then stop after the one at hand.
///
/// # Example
/// ```
/// use cdpr_model::Aabb;
/// use cdpr_plan::class_choice::{choose_class, pieces_valid, search_and_choose};
/// use cdpr_plan::*;
/// use nalgebra::Vector3;
/// let ws = Aabb::new(Vector3::zeros(), Vector3::repeat(1.0));
/// let spheres = vec![(Vector3::new(0.5, 0.5, 0.5), 0.2), (Vector3::new(0.3, 0.7, 0.5), 0.1)];
/// let problem = ProblemDefinition::new(Vector3::new(0.1, 0.5, 0.5), Vector3::new(0.9, 0.5, 0.5), 0.02);
/// let settings = PlannerSettings { taut_candidates: 4, ..PlannerSettings::default() }
///     .with_algorithm(PlannerAlgorithm::RrtStar);
/// let world = SphereWorld::new(ws.clone(), spheres.clone(), 0.05, 0.01);
/// let planner = || RrtStar::new(StateSpace::new(ws.clone(), Vector3::zeros()), world.clone(), problem.clone(), settings.clone());
/// let search = |p: &mut RrtStar<SphereWorld>| {
///     let status = p.solve(&Termination::Iterations(5000).or(Termination::FirstSolution));
///     (status, p.solution())
/// };
/// let (mut a, mut b) = (planner(), planner());
/// let (status, raw, chosen) = search_and_choose(&mut a, search, std::time::Instant::now());
/// assert_eq!(status, PlannerStatus::ExactSolution);
/// let (path, choice) = chosen.unwrap();
/// // The same as searching, pulling the own path, checking it, then choosing, on one thread.
/// assert_eq!((status, raw.clone()), search(&mut b));
/// let own = raw.unwrap().pull_taut(b.checker(), &TautSettings::default());
/// assert!(pieces_valid(&own, b.checker()));
/// assert_eq!((path, choice), choose_class(&b, own, std::time::Instant::now()));
/// assert_eq!(a.checker().counts(), b.checker().counts());
/// ```
pub fn search_and_choose<P, S>(
    planner: &mut P,
    search: impl FnOnce(&mut P) -> (S, Option<Path>),
    started: Instant,
) -> (S, Option<Path>, Option<(Path, ClassChoice)>)
where
    P: Planner,
    P::Checker: Clone + Send,
{
    if !second_core() {
        // One core (or an affinity mask of one): a second thread would only take turns
        // with this one, and the candidate's speculative pull would cost the core.
        let (status, raw) = search(planner);
        let chosen = raw.as_ref().and_then(|raw| {
            let checker = planner.checker();
            let own = raw.pull_taut(checker, &TautSettings::default());
            pieces_valid(&own, checker).then(|| choose_class(planner, own, started))
        });
        return (status, raw, chosen);
    }
    let own_length = OwnLength::unknown();
    // The candidates' own copies: the planner is borrowed mutably by its search meanwhile.
    let clone = planner.checker().clone();
    let (space, problem, settings) = (
        planner.space().clone(),
        planner.problem().clone(),
        planner.settings().clone(),
    );
    // The candidates on rayon's pool (its threads are started once), the own search and
    // pull here; the scope returns when both are done.
    let mut found = None;
    let (own_length, found_slot) = (&own_length, &mut found);
    let (status, raw, own) = rayon::in_place_scope(|scope| {
        let (space, problem, settings) = (&space, &problem, &settings);
        scope.spawn(move |_| {
            *found_slot = Some(search_candidates(
                &clone, space, problem, settings, started, own_length,
            ));
        });
        let (status, raw) = search(planner);
        let checker = planner.checker();
        let own = raw
            .as_ref()
            .map(|raw| raw.pull_taut(checker, &TautSettings::default()))
            .filter(|own| pieces_valid(own, checker));
        // An own path that is not to be pulled against: the candidates need not be
        // searched further nor pulled.
        own_length.set(match &own {
            Some(own) if own.len() > 2 => own.length(),
            _ => 0.0,
        });
        (status, raw, own)
    });
    let Some(own) = own else {
        return (status, raw, None);
    };
    let checker = planner.checker();
    if own.len() <= 2 {
        return (status, raw, Some((own.clone(), ClassChoice::skipped(&own))));
    }
    // The scope has run the spawned search (a panic there resumes here), so `found` is
    // set; the `let … else` only spares an unwrap.
    let Some(found) = found else {
        return (status, raw, None);
    };
    checker.add_counts(found.search_counts);
    if found.taut.is_some() && found.pull_wanted(own.length()) {
        checker.add_counts(found.pull_counts);
    }
    (
        status,
        raw,
        Some(decide(own, found, checker, settings.seed)),
    )
}

fn second_core() -> bool {
    static CORES: OnceLock<usize> = OnceLock::new();
    *CORES.get_or_init(|| std::thread::available_parallelism().map_or(1, |n| n.get())) >= 2
}

/// The planner's own taut length as the candidates' thread learns it: the bits of an
/// `f64`, NaN while the own pull runs.
struct OwnLength(AtomicU64);

impl OwnLength {
    fn unknown() -> Self {
        Self(AtomicU64::new(f64::NAN.to_bits()))
    }
    fn known(length: f64) -> Self {
        Self(AtomicU64::new(length.to_bits()))
    }
    fn set(&self, length: f64) {
        self.0.store(length.to_bits(), Ordering::Release);
    }
    fn get(&self) -> f64 {
        f64::from_bits(self.0.load(Ordering::Acquire))
    }
}

/// What the candidates gave: how many were searched and solved, the best by its
/// string-pulled length `(e, k, path)`, its taut path when it was pulled, and the queries
/// of the searches and estimates and of that pull.
struct Candidates {
    searched: u64,
    solved: u64,
    best: Option<(f64, u64, Path)>,
    taut: Option<Path>,
    search_counts: CheckCounts,
    pull_counts: CheckCounts,
}

impl Candidates {
    /// Whether the choice pulls the best candidate taut against an own taut length `own`.
    fn pull_wanted(&self, own: f64) -> bool {
        self.best
            .as_ref()
            .is_some_and(|(e, _, _)| *e <= PULL_RATIO * own)
    }
}

impl ClassChoice {
    /// The choice of a planner whose own taut path `own` is the straight segment.
    fn skipped(own: &Path) -> Self {
        ClassChoice {
            searched: 0,
            solved: 0,
            chosen: 0,
            chosen_seed: None,
            own_taut_length: own.length(),
            best_candidate: None,
            best_candidate_estimate: None,
            best_candidate_taut_length: None,
        }
    }
}

/// Steps 1–2 of the module docs with `checker`, and step 3's pull of the best candidate
/// unless `own` already knows it is not wanted (a pull made while the own length was
/// unknown may go unused).
fn search_candidates<C: StateValidityChecker + MotionValidator>(
    checker: &C,
    space: &StateSpace,
    problem: &ProblemDefinition,
    settings: &PlannerSettings,
    started: Instant,
    own: &OwnLength,
) -> Candidates {
    let before = checker.counts();
    let mut found = Candidates {
        searched: 0,
        solved: 0,
        best: None,
        taut: None,
        search_counts: CheckCounts::default(),
        pull_counts: CheckCounts::default(),
    };
    let limit = cdpr_model::budget::Budget::from_secs(settings.time_limit).limit();
    for k in 1..=settings.taut_candidates {
        let remaining = limit.saturating_sub(started.elapsed());
        // Stopped when out of time, or when the own path turned out not to be pulled
        // against (its length set to 0: what was found is not used, nor counted).
        if remaining == Duration::ZERO || own.get() == 0.0 {
            break;
        }
        let mut candidate = AnyPlanner::new(
            space.clone(),
            checker,
            problem.clone(),
            settings
                .clone()
                .with_algorithm(settings.algorithm.candidate())
                .with_seed(candidate_seed(settings.seed, k)),
        );
        let termination = Termination::Iterations(settings.max_iterations)
            .or(Termination::WallTime(remaining))
            .or(Termination::FirstSolution);
        found.searched += 1;
        let solved = candidate.solve(&termination) == PlannerStatus::ExactSolution;
        let Some(raw) = candidate.solution().filter(|_| solved) else {
            break;
        };
        found.solved += 1;
        let pulled = string_pull(&raw, checker, ESTIMATE_PIECE, ESTIMATE_ROUNDS);
        let e = pulled.length();
        if found.best.as_ref().is_none_or(|(b, _, _)| e < *b) {
            found.best = Some((e, k, pulled));
        }
    }
    let searched = checker.counts();
    found.search_counts = searched.minus(before);
    // Pulled while the own length is unknown or wants it: given up as soon as the own
    // pull ends without wanting it (then it is not used, nor are its queries counted).
    if let Some((e, _, pulled)) = &found.best {
        let wanted = || {
            let own_length = own.get();
            own_length.is_nan() || *e <= PULL_RATIO * own_length
        };
        found.taut = pulled.pull_taut_while(checker, &TautSettings::default(), &wanted);
        found.pull_counts = checker.counts().minus(searched);
    }
    found
}

/// Steps 3–4 of the module docs: the planner's own taut path `own` (valid, not straight)
/// against the candidates `found`, whose taut path is checked with `checker`.
fn decide<C: StateValidityChecker + MotionValidator>(
    own: Path,
    found: Candidates,
    checker: &C,
    seed: u64,
) -> (Path, ClassChoice) {
    let mut choice = ClassChoice {
        searched: found.searched,
        solved: found.solved,
        ..ClassChoice::skipped(&own)
    };
    let wanted = found.pull_wanted(choice.own_taut_length);
    let Some((e, k, pulled)) = found.best else {
        return (own, choice);
    };
    choice.best_candidate = Some(k);
    choice.best_candidate_estimate = Some(e);
    if !wanted {
        return (own, choice);
    }
    // Pulled by `search_candidates` whenever wanted (it gives up only an unwanted pull);
    // pulled here should that ever not hold, on `checker`, so the counts stay right.
    let taut = found
        .taut
        .unwrap_or_else(|| pulled.pull_taut(checker, &TautSettings::default()));
    choice.best_candidate_taut_length = Some(taut.length());
    if taut.length() < choice.own_taut_length && pieces_valid(&taut, checker) {
        choice.chosen = k;
        choice.chosen_seed = Some(candidate_seed(seed, k));
        return (taut, choice);
    }
    (own, choice)
}
