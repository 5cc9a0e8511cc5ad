//! A global-best particle-swarm optimiser with constraint handling by feasibility first.
//!
//! Each particle `p` has a position `x_p` and a velocity `v_p`; per iteration and per
//! dimension `d`, with `r₁, r₂ ~ U(0, 1)` drawn afresh:
//!
//! ```text
//! v_pd ← w·v_pd + c₁·r₁·(pbest_pd − x_pd) + c₂·r₂·(gbest_d − x_pd),   |v_pd| ≤ v_max,d
//! x_pd ← clamp(x_pd + v_pd, lo_d, hi_d)     (a clamped component's velocity is set to 0)
//! ```
//!
//! with the constriction-equivalent defaults `w = 0.729`, `c₁ = c₂ = 1.494` (Clerc and
//! Kennedy, IEEE TEC 6(1), 2002, doi:10.1109/4235.985692) and `v_max,d = 0.2·(hi_d − lo_d)`.
//!
//! Constraints follow Deb's rules (CMAME 186, 2000, doi:10.1016/S0045-7825(99)00389-8): a
//! feasible point (violation 0) beats an infeasible one, two feasible points compare by
//! objective, two infeasible ones by total violation.
//!
//! **Determinism**: every random number is drawn on one thread in a fixed order from a
//! ChaCha8 stream seeded by [`ParticleSwarm::with_seed`]; only the objective evaluations
//! run in parallel (rayon), and they are pure. So the result is the same, bit for bit, on
//! any number of threads and in any [`Parallelism`] mode.

use cdpr_model::budget::Budget;
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};
use rayon::prelude::*;

/// The value of a candidate: an objective to minimise and a total constraint violation
/// (0 when every constraint holds).
///
/// # Example
/// ```
/// use cdpr_reconfig::Evaluation;
/// let feasible = Evaluation::feasible(10.0);
/// let nearly = Evaluation::new(1.0, 0.001);
/// assert!(feasible.better_than(&nearly)); // feasibility first
/// assert!(Evaluation::feasible(1.0).better_than(&feasible));
/// assert!(Evaluation::new(f64::NAN, 0.0).violation.is_infinite()); // NaN is never feasible
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    /// The objective (lower is better).
    pub objective: f64,
    /// Total constraint violation, ≥ 0; 0 means feasible.
    pub violation: f64,
}

impl Evaluation {
    /// An evaluation; a NaN objective or violation becomes an infinite violation, a
    /// negative violation becomes 0.
    pub fn new(objective: f64, violation: f64) -> Self {
        if objective.is_nan() || violation.is_nan() {
            return Self {
                objective: f64::INFINITY,
                violation: f64::INFINITY,
            };
        }
        Self {
            objective,
            violation: violation.max(0.0),
        }
    }

    /// A feasible evaluation.
    pub fn feasible(objective: f64) -> Self {
        Self::new(objective, 0.0)
    }

    /// Whether every constraint holds.
    pub fn is_feasible(&self) -> bool {
        self.violation == 0.0
    }

    /// Deb's rules: feasible beats infeasible; then the smaller objective (feasible) or
    /// the smaller violation (infeasible). Ties are not better.
    pub fn better_than(&self, other: &Evaluation) -> bool {
        match (self.is_feasible(), other.is_feasible()) {
            (true, false) => true,
            (false, true) => false,
            (true, true) => self.objective < other.objective,
            (false, false) => self.violation < other.violation,
        }
    }

    /// Whether `self` improves on `other` by more than `tolerance` (relative, with a floor
    /// of 1 on the scale) in the quantity Deb's rules compare.
    fn improves_on(&self, other: &Evaluation, tolerance: f64) -> bool {
        match (self.is_feasible(), other.is_feasible()) {
            (true, false) => true,
            (false, true) => false,
            (true, true) => {
                other.objective - self.objective > tolerance * other.objective.abs().max(1.0)
            }
            (false, false) => {
                other.violation - self.violation > tolerance * other.violation.abs().max(1.0)
            }
        }
    }
}

/// Something to minimise over a box: the swarm calls it from several threads at once.
///
/// Any `Fn(&[f64]) -> Evaluation + Sync` closure is an objective.
pub trait Objective: Sync {
    /// The value at `x` (one entry per dimension of the box).
    fn evaluate(&self, x: &[f64]) -> Evaluation;

    /// [`Objective::evaluate`]'s value at `x` where it could beat `bound` by Deb's rules
    /// ([`Evaluation::better_than`]), or `None` where it provably cannot, so that an
    /// objective may stop part-way. The swarm asks with each particle's best and keeps
    /// only values that beat it, so stopping early never changes its result. The default
    /// evaluates in full.
    fn evaluate_unless_worse(&self, x: &[f64], bound: &Evaluation) -> Option<Evaluation> {
        let _ = bound;
        Some(self.evaluate(x))
    }
}

impl<F> Objective for F
where
    F: Fn(&[f64]) -> Evaluation + Sync,
{
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        self(x)
    }
}

/// Whether the swarm's objective evaluations run on rayon's thread pool.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Parallelism {
    /// Time the first sweep (run on the calling thread); go parallel only when it took
    /// more than 50 µs, below which splitting costs more than it saves.
    #[default]
    Auto,
    /// Always evaluate in parallel.
    Always,
    /// Always evaluate on the calling thread.
    Never,
}

/// Why the swarm stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopReason {
    /// The iteration budget ran out.
    MaxIterations,
    /// The global best did not improve by more than the tolerance for `patience`
    /// iterations in a row.
    Stagnation,
    /// The wall-time budget ([`ParticleSwarm::with_budget`]) was spent: the result is the
    /// best so far, and depends on the machine's speed — a caller reports it, it does not
    /// use it as an answer.
    TimeLimit,
    /// The global best became feasible and [`ParticleSwarm::with_stop_when_feasible`] asked
    /// to stop there.
    Feasible,
}

/// What [`ParticleSwarm::minimize`] found.
#[derive(Debug, Clone, PartialEq)]
pub struct PsoResult {
    /// The best position seen.
    pub position: Vec<f64>,
    /// Its evaluation.
    pub best: Evaluation,
    /// Iterations run (not counting the initial evaluation).
    pub iterations: usize,
    /// Objective evaluations made.
    pub evaluations: usize,
    /// The global best after the initial evaluation and after each iteration.
    pub history: Vec<Evaluation>,
    /// Why it stopped.
    pub stop: StopReason,
}

/// A settings error: the field named is out of its range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PsoError {
    /// A bound is not finite or `lo > hi`.
    #[error("bounds[{dim}]: need finite lo <= hi, got [{lo}, {hi}]")]
    Bounds {
        /// Dimension index.
        dim: usize,
        /// Lower bound.
        lo: f64,
        /// Upper bound.
        hi: f64,
    },
    /// No dimensions, or no particles.
    #[error("{what} must be >= 1")]
    Empty {
        /// `"bounds"` or `"particles"`.
        what: &'static str,
    },
    /// A coefficient is negative or not finite.
    #[error("{name}: must be finite and >= 0, got {value}")]
    Coefficient {
        /// The coefficient's name.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// An initial position has the wrong dimension or a non-finite entry.
    #[error("initial position {index}: {reason}")]
    Initial {
        /// Which initial position.
        index: usize,
        /// What is wrong.
        reason: String,
    },
}

/// A seeded global-best particle swarm over a box (see the module docs for the update).
///
/// # Example
/// ```
/// use cdpr_reconfig::{Evaluation, ParticleSwarm};
/// let sphere = |x: &[f64]| Evaluation::feasible(x.iter().map(|v| v * v).sum());
/// let result = ParticleSwarm::new(vec![(-5.0, 5.0); 3], 30)
///     .with_max_iterations(200)
///     .with_seed(7)
///     .minimize(&sphere)
///     .unwrap();
/// assert!(result.best.objective < 1e-6);
/// assert_eq!(result.evaluations, 30 * (1 + result.iterations));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ParticleSwarm {
    bounds: Vec<(f64, f64)>,
    particles: usize,
    inertia: f64,
    cognitive: f64,
    social: f64,
    velocity_clamp: f64,
    max_iterations: usize,
    stagnation: Option<(usize, f64)>,
    seed: u64,
    initial: Vec<Vec<f64>>,
    parallelism: Parallelism,
    budget: Option<Budget>,
    stop_when_feasible: bool,
}

struct Particle {
    x: Vec<f64>,
    v: Vec<f64>,
    best_x: Vec<f64>,
    best: Evaluation,
}

/// One evaluation against the particle's best, normalised by [`Evaluation::new`]; `None`
/// when the objective found it cannot beat that best.
fn evaluate<O: Objective + ?Sized>(objective: &O, p: &Particle) -> Option<Evaluation> {
    let e = objective.evaluate_unless_worse(&p.x, &p.best)?;
    Some(Evaluation::new(e.objective, e.violation))
}

/// A uniform number in `[0, 1)` with 53 random bits.
fn unit(rng: &mut ChaCha8Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

impl ParticleSwarm {
    /// A swarm of `particles` over the box `bounds` (one `(lo, hi)` per dimension; `lo ==
    /// hi` fixes that dimension), with the default coefficients, 100 iterations, no
    /// stagnation stop and seed 0.
    pub fn new(bounds: Vec<(f64, f64)>, particles: usize) -> Self {
        Self {
            bounds,
            particles,
            inertia: 0.729,
            cognitive: 1.494,
            social: 1.494,
            velocity_clamp: 0.2,
            max_iterations: 100,
            stagnation: None,
            seed: 0,
            initial: Vec::new(),
            parallelism: Parallelism::Auto,
            budget: None,
            stop_when_feasible: false,
        }
    }

    /// Stops after the iteration during which `budget` ran out, with
    /// [`StopReason::TimeLimit`] (default: no budget). A budget spent before the start
    /// still evaluates the initial swarm once.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::budget::Budget;
    /// use cdpr_reconfig::{Evaluation, ParticleSwarm, StopReason};
    /// let spent = Budget::new(std::time::Duration::ZERO);
    /// let r = ParticleSwarm::new(vec![(-1.0, 1.0)], 5)
    ///     .with_budget(spent)
    ///     .minimize(&|x: &[f64]| Evaluation::feasible(x[0] * x[0]))
    ///     .unwrap();
    /// assert_eq!((r.stop, r.iterations, r.evaluations), (StopReason::TimeLimit, 0, 5));
    /// ```
    pub fn with_budget(mut self, budget: Budget) -> Self {
        self.budget = Some(budget);
        self
    }

    /// Inertia weight `w` (default 0.729).
    pub fn with_inertia(mut self, w: f64) -> Self {
        self.inertia = w;
        self
    }

    /// Cognitive coefficient `c₁` (default 1.494).
    pub fn with_cognitive(mut self, c1: f64) -> Self {
        self.cognitive = c1;
        self
    }

    /// Social coefficient `c₂` (default 1.494).
    pub fn with_social(mut self, c2: f64) -> Self {
        self.social = c2;
        self
    }

    /// Largest speed per dimension as a fraction of the box's width (default 0.2).
    pub fn with_velocity_clamp(mut self, fraction: f64) -> Self {
        self.velocity_clamp = fraction;
        self
    }

    /// Iteration budget (default 100).
    pub fn with_max_iterations(mut self, iterations: usize) -> Self {
        self.max_iterations = iterations;
        self
    }

    /// Stop when the global best has not improved by more than `tolerance` (relative)
    /// for `patience` iterations in a row.
    pub fn with_stagnation(mut self, patience: usize, tolerance: f64) -> Self {
        self.stagnation = Some((patience, tolerance));
        self
    }

    /// RNG seed (default 0).
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// Start the first particles at these positions (clamped to the box), e.g. the
    /// current configuration; the others start at random.
    pub fn with_initial_positions(mut self, positions: Vec<Vec<f64>>) -> Self {
        self.initial = positions;
        self
    }

    /// Where evaluations run (default [`Parallelism::Auto`]); the result is the same in
    /// every mode.
    pub fn with_parallelism(mut self, parallelism: Parallelism) -> Self {
        self.parallelism = parallelism;
        self
    }

    /// Stop as soon as the global best is feasible (after the initial evaluation or an
    /// iteration), for a search that wants any feasible point rather than the best one
    /// (default `false`). Deterministic as the rest: the check sees the same values on
    /// any number of threads.
    ///
    /// ```
    /// use cdpr_reconfig::{Evaluation, ParticleSwarm, StopReason};
    /// // Feasible where x ≥ 4 in [0, 5]: found long before the 100 iterations.
    /// let f = |x: &[f64]| Evaluation::new(0.0, (4.0 - x[0]).max(0.0));
    /// let r = ParticleSwarm::new(vec![(0.0, 5.0)], 10).with_seed(3).with_stop_when_feasible(true).minimize(&f).unwrap();
    /// assert!(r.best.is_feasible() && r.position[0] >= 4.0);
    /// assert!(r.stop == StopReason::Feasible && r.iterations < 100);
    /// ```
    pub fn with_stop_when_feasible(mut self, stop: bool) -> Self {
        self.stop_when_feasible = stop;
        self
    }

    fn validate(&self) -> Result<(), PsoError> {
        if self.bounds.is_empty() {
            return Err(PsoError::Empty { what: "bounds" });
        }
        if self.particles == 0 {
            return Err(PsoError::Empty { what: "particles" });
        }
        for (dim, &(lo, hi)) in self.bounds.iter().enumerate() {
            if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
                return Err(PsoError::Bounds { dim, lo, hi });
            }
        }
        for (name, value) in [
            ("inertia", self.inertia),
            ("cognitive", self.cognitive),
            ("social", self.social),
            ("velocity_clamp", self.velocity_clamp),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(PsoError::Coefficient { name, value });
            }
        }
        if let Some((_, tol)) = self.stagnation
            && !(tol.is_finite() && tol >= 0.0)
        {
            return Err(PsoError::Coefficient {
                name: "stagnation tolerance",
                value: tol,
            });
        }
        for (index, x) in self.initial.iter().enumerate() {
            if x.len() != self.bounds.len() {
                return Err(PsoError::Initial {
                    index,
                    reason: format!("has {} entries, the box {}", x.len(), self.bounds.len()),
                });
            }
            if x.iter().any(|v| !v.is_finite()) {
                return Err(PsoError::Initial {
                    index,
                    reason: "has a non-finite entry".into(),
                });
            }
        }
        Ok(())
    }

    /// Minimises `objective` over the box.
    ///
    /// # Errors
    /// [`PsoError`] when a setting is out of range; the objective itself cannot fail (a
    /// NaN is an infinitely infeasible point, see [`Evaluation::new`]).
    pub fn minimize<O: Objective + ?Sized>(&self, objective: &O) -> Result<PsoResult, PsoError> {
        self.validate()?;
        let dims = self.bounds.len();
        let vmax: Vec<f64> = self
            .bounds
            .iter()
            .map(|(lo, hi)| self.velocity_clamp * (hi - lo))
            .collect();
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        let mut swarm: Vec<Particle> = (0..self.particles)
            .map(|p| {
                let x: Vec<f64> = match self.initial.get(p) {
                    Some(start) => start
                        .iter()
                        .zip(&self.bounds)
                        .map(|(v, (lo, hi))| v.clamp(*lo, *hi))
                        .collect(),
                    None => self
                        .bounds
                        .iter()
                        .map(|(lo, hi)| lo + (hi - lo) * unit(&mut rng))
                        .collect(),
                };
                let v: Vec<f64> = vmax
                    .iter()
                    .map(|m| m * (2.0 * unit(&mut rng) - 1.0))
                    .collect();
                Particle {
                    best_x: x.clone(),
                    x,
                    v,
                    best: Evaluation::new(f64::INFINITY, f64::INFINITY),
                }
            })
            .collect();

        // The first sweep runs on this thread and is timed: when a whole sweep takes less
        // than some tens of microseconds, splitting it across threads (a few microseconds
        // per sweep on a worker, see below) costs more than it saves, and the later sweeps
        // stay sequential too. Either way each evaluation is the same pure call, so the
        // choice changes the speed, never the result.
        let start = std::time::Instant::now();
        let first: Vec<_> = swarm.iter().map(|p| evaluate(objective, p)).collect();
        let sweep = start.elapsed().as_secs_f64();
        let parallel = match self.parallelism {
            Parallelism::Auto => sweep > 50e-6 && rayon::current_num_threads() > 1,
            Parallelism::Always => true,
            Parallelism::Never => false,
        };
        // A parallel swarm runs its iterations on a worker of rayon's pool: each sweep's
        // split is then a push onto that worker's own queue (an idle worker steals half,
        // else this one does it all), where from outside the pool every sweep would wake a
        // worker and then sleep until woken itself, two thread wake-ups per iteration.
        let run = move || {
            let evaluate_all = |swarm: &mut Vec<Particle>, values: Option<Vec<_>>| {
                let values: Vec<Option<Evaluation>> = values.unwrap_or_else(|| {
                    if parallel {
                        swarm.par_iter().map(|p| evaluate(objective, p)).collect()
                    } else {
                        swarm.iter().map(|p| evaluate(objective, p)).collect()
                    }
                });
                for (p, e) in swarm.iter_mut().zip(values) {
                    if let Some(e) = e
                        && e.better_than(&p.best)
                    {
                        p.best = e;
                        p.best_x.clone_from(&p.x);
                    }
                }
            };

            evaluate_all(&mut swarm, Some(first));
            let mut evaluations = self.particles;
            let (mut g_x, mut g_best) = (swarm[0].best_x.clone(), swarm[0].best);
            for p in &swarm[1..] {
                if p.best.better_than(&g_best) {
                    g_best = p.best;
                    g_x.clone_from(&p.best_x);
                }
            }
            let mut history = vec![g_best];
            let mut stale = 0usize;
            let mut stop = StopReason::MaxIterations;
            let mut iterations = 0;
            if self.stop_when_feasible && g_best.is_feasible() {
                stop = StopReason::Feasible;
            }
            while stop != StopReason::Feasible && iterations < self.max_iterations {
                if self.budget.is_some_and(|b| b.exceeded()) {
                    stop = StopReason::TimeLimit;
                    break;
                }
                iterations += 1;
                for p in &mut swarm {
                    for d in 0..dims {
                        let (lo, hi) = self.bounds[d];
                        let r1 = unit(&mut rng);
                        let r2 = unit(&mut rng);
                        let v = self.inertia * p.v[d]
                            + self.cognitive * r1 * (p.best_x[d] - p.x[d])
                            + self.social * r2 * (g_x[d] - p.x[d]);
                        let v = v.clamp(-vmax[d], vmax[d]);
                        let x = p.x[d] + v;
                        if x < lo || x > hi {
                            p.x[d] = x.clamp(lo, hi);
                            p.v[d] = 0.0;
                        } else {
                            p.x[d] = x;
                            p.v[d] = v;
                        }
                    }
                }
                evaluate_all(&mut swarm, None);
                evaluations += self.particles;
                let previous = g_best;
                for p in &swarm {
                    if p.best.better_than(&g_best) {
                        g_best = p.best;
                        g_x.clone_from(&p.best_x);
                    }
                }
                history.push(g_best);
                if self.stop_when_feasible && g_best.is_feasible() {
                    stop = StopReason::Feasible;
                    break;
                }
                if let Some((patience, tolerance)) = self.stagnation {
                    if g_best.improves_on(&previous, tolerance) {
                        stale = 0;
                    } else {
                        stale += 1;
                        if stale >= patience {
                            stop = StopReason::Stagnation;
                            break;
                        }
                    }
                }
            }
            PsoResult {
                position: g_x,
                best: g_best,
                iterations,
                evaluations,
                history,
                stop,
            }
        };
        Ok(if parallel && rayon::current_thread_index().is_none() {
            rayon::scope(|_| run())
        } else {
            run()
        })
    }
}
