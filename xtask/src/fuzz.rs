//! `cargo xtask fuzz [--parse N] [--analysis N] [--plan N] [--seed S]`: a fuzz harness on
//! the stable toolchain. Scene documents are mutated from the fixtures (a seeded
//! generator: numbers replaced by extremes, fields deleted, types changed, convex hulls
//! flattened, texts truncated, non-UTF-8 bytes, a trailing document) and fed to the
//! library entry points the CLI's subcommands call — parsing + validation, then wrench,
//! tension, stiffness and clearance at the scene's default pose, then planning and a run
//! with small budgets. Every execution must end in a value or a typed error: a panic, a
//! non-finite result, a run over the hang limit, or an analysis refusing a scene that
//! loaded without [`SceneFile::lacks`] saying it would, is counted and printed.
//!
//! `cargo test` runs a bounded number of cases (the tests below); the big counts run
//! here, in release.

use cdpr_model::{Pose, StiffnessMeasure};
use cdpr_scene::SceneFile;
use cdpr_tension::{Method, TensionProblem};
use nalgebra::DVector;
use serde_json::{Value, json};
use std::panic::AssertUnwindSafe;
use std::path::Path;
use std::time::{Duration, Instant};

/// A run longer than this counts as a hang.
const HANG: Duration = Duration::from_secs(10);

/// SplitMix64: a small seeded generator, enough to drive mutations.
pub struct Rng(u64);

impl Rng {
    /// A generator from `seed`.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// Numbers an attacker tries.
const EXTREMES: [f64; 12] = [
    1e308,
    -1e308,
    0.0,
    -0.0,
    1e-300,
    -1.0,
    1e9,
    1e12,
    3e4,
    1e-7,
    18446744073709551615.0,
    0.5,
];

/// Every node of `v` as a JSON pointer.
fn pointers(v: &Value, at: String, out: &mut Vec<String>) {
    match v {
        Value::Object(o) => o
            .iter()
            .for_each(|(k, x)| pointers(x, format!("{at}/{k}"), out)),
        Value::Array(a) => a
            .iter()
            .enumerate()
            .for_each(|(i, x)| pointers(x, format!("{at}/{i}"), out)),
        _ => {}
    }
    out.push(at);
}

/// One to three structural mutations of the document `v`.
fn mutate_value(v: &mut Value, rng: &mut Rng) {
    for _ in 0..1 + rng.below(3) {
        let mut all = Vec::new();
        pointers(v, String::new(), &mut all);
        let at = all[rng.below(all.len())].clone();
        let Some(node) = v.pointer_mut(&at) else {
            continue;
        };
        match rng.below(8) {
            0..=2 => *node = json!(EXTREMES[rng.below(EXTREMES.len())]),
            3 => {
                *node = [json!("x"), json!(null), json!([]), json!({}), json!(true)][rng.below(5)]
                    .clone()
            }
            4 => {
                if let Some(a) = node.as_array_mut() {
                    match rng.below(3) {
                        0 if !a.is_empty() => drop(a.pop()),
                        1 if !a.is_empty() => a.push(a[0].clone()),
                        _ => a.clear(),
                    }
                }
            }
            5 => {
                if let Some(o) = node.as_object_mut()
                    && !o.is_empty()
                {
                    let key = o
                        .keys()
                        .nth(rng.below(o.len()))
                        .cloned()
                        .unwrap_or_default();
                    o.remove(&key);
                }
            }
            6 => {
                // A flat or repeated hull.
                let points = if rng.below(2) == 0 {
                    json!([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]])
                } else {
                    json!([[1, 1, 1], [1, 1, 1], [1, 1, 1], [1, 1, 1]])
                };
                if let Some(o) = v.as_object_mut() {
                    o.insert(
                        "obstacles".into(),
                        json!([{ "convex": { "points": points } }]),
                    );
                }
            }
            _ => {
                if let Some(x) = node.as_f64() {
                    *node = json!(x * [1e6, -1.0, 1e-6, 0.0][rng.below(4)]);
                }
            }
        }
    }
}

/// A mutated document: usually structural, sometimes a damaged text.
pub fn mutate(fixture: &Value, rng: &mut Rng) -> Vec<u8> {
    let mut v = fixture.clone();
    mutate_value(&mut v, rng);
    let mut bytes = v.to_string().into_bytes();
    match rng.below(10) {
        0 => bytes.truncate(rng.below(bytes.len())),
        1 => {
            let at = rng.below(bytes.len());
            bytes.insert(at, 0xff);
        }
        2 => bytes.extend_from_slice(b" {\"robot\": {}}"),
        _ => {}
    }
    bytes
}

/// What the executions found.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct Tally {
    /// Executions per entry point, in [`ENTRY_POINTS`] order.
    pub executions: [u64; 7],
    /// Panics caught.
    pub panics: u64,
    /// Executions over [`HANG`].
    pub hangs: u64,
    /// Results with a NaN or infinite number where a finite one is due.
    pub non_finite: u64,
    /// Scenes that loaded (and `lacks` cleared) but an analysis refused as bad input.
    pub disagreements: u64,
    /// The first few findings, for the report.
    pub examples: Vec<String>,
}

/// The entry points, as the CLI's subcommands name them.
pub const ENTRY_POINTS: [&str; 7] = [
    "parse+validate",
    "wrench",
    "tension",
    "stiffness",
    "clearance",
    "plan",
    "run",
];

impl Tally {
    fn finding(&mut self, kind: &str, what: String) {
        match kind {
            "panic" => self.panics += 1,
            "hang" => self.hangs += 1,
            "non-finite" => self.non_finite += 1,
            _ => self.disagreements += 1,
        }
        if self.examples.len() < 10 {
            self.examples.push(format!("{kind}: {what}"));
        }
    }

    /// Whether nothing was found.
    pub fn clean(&self) -> bool {
        self.panics + self.hangs + self.non_finite + self.disagreements == 0
    }
}

/// Runs `f` as entry point `entry`, counting a panic or a hang.
fn guarded(tally: &mut Tally, entry: usize, f: impl FnOnce(&mut Vec<String>)) {
    tally.executions[entry] += 1;
    let start = Instant::now();
    let mut findings = Vec::new();
    let result = std::panic::catch_unwind(AssertUnwindSafe(|| f(&mut findings)));
    if result.is_err() {
        tally.finding("panic", ENTRY_POINTS[entry].into());
    }
    if start.elapsed() > HANG {
        tally.finding(
            "hang",
            format!("{} took {:?}", ENTRY_POINTS[entry], start.elapsed()),
        );
    }
    for f in findings {
        let (kind, what) = f.split_once(':').unwrap_or(("disagreement", &f));
        tally.finding(kind, format!("{}:{what}", ENTRY_POINTS[entry]));
    }
}

fn wrench_entries(j: &cdpr_model::WrenchMatrix) -> Vec<f64> {
    match j {
        cdpr_model::WrenchMatrix::Three(m) => m.iter().copied().collect(),
        cdpr_model::WrenchMatrix::Six(m) => m.iter().copied().collect(),
    }
}

fn finite(values: impl IntoIterator<Item = f64>) -> bool {
    values.into_iter().all(f64::is_finite)
}

/// The analyses at the scene's default pose (wrench, tension, stiffness, clearance).
fn analyses(file: &SceneFile, tally: &mut Tally) {
    let scene = &file.scene;
    let robot = &scene.robot;
    let Some(pose) = scene.default_pose() else {
        return;
    };
    guarded(tally, 1, |found| match robot.wrench_matrix(&pose) {
        Ok(j) if !finite(wrench_entries(&j)) => found.push("non-finite: J".into()),
        Ok(_) => {}
        Err(e) => found.push(format!("disagreement: {e}")),
    });
    guarded(tally, 2, |found| {
        match TensionProblem::at_pose(robot, &pose, &scene.load) {
            Ok(ns) => {
                for method in [Method::Clip, Method::Qp] {
                    if let Ok(d) = ns.clone().distribute(method, None)
                        && d.feasible
                        && !d
                            .tensions
                            .as_ref()
                            .is_some_and(|t| finite(t.iter().copied()))
                    {
                        found.push(format!("non-finite: tensions ({method:?})"));
                    }
                }
            }
            // Rank deficiency is "no solution", not bad input.
            Err(cdpr_tension::TensionError::RankDeficient { .. }) => {}
            Err(e) => found.push(format!("disagreement: {e}")),
        }
    });
    guarded(tally, 3, |found| {
        let t = DVector::from_iterator(
            robot.cables.len(),
            robot.cables.iter().map(|c| 0.5 * (c.t_min + c.t_max)),
        );
        match robot.stiffness(&pose, &t) {
            Ok(k) => {
                for m in [
                    StiffnessMeasure::Frobenius,
                    StiffnessMeasure::Spectral,
                    StiffnessMeasure::MinEigenvalue,
                ] {
                    if let Ok(v) = k.try_measure(m)
                        && !v.is_finite()
                    {
                        found.push(format!("non-finite: {m:?}"));
                    }
                }
            }
            Err(cdpr_model::ModelError::NoConvergence { .. }) => {}
            Err(e) => found.push(format!("disagreement: {e}")),
        }
    });
    guarded(tally, 4, |found| clearance(file, &pose, found));
}

fn clearance(file: &SceneFile, pose: &Pose, found: &mut Vec<String>) {
    let collider = match cdpr_collide::Collider::from_scene(&file.scene) {
        Ok(c) => c,
        Err(e) => return found.push(format!("disagreement: {e}")),
    };
    match (
        collider.platform(pose),
        collider.cables(&file.scene.robot, pose),
    ) {
        (Ok(p), Ok(c)) => {
            let d = p.iter().chain(c.iter().flatten()).map(|n| n.distance());
            if !finite(d) {
                found.push("non-finite: distance".into());
            }
        }
        (Err(e), _) | (_, Err(e)) => found.push(format!("disagreement: {e}")),
    }
}

/// Planning and a run with small budgets, when the scene supports them.
fn searches(file: &SceneFile, tally: &mut Tally) {
    let lacks = file.lacks();
    let mut planner = file.planner_settings();
    planner.max_iterations = planner.max_iterations.min(300);
    planner.time_limit = 2.0;
    let mut reconfig = file.reconfig_settings();
    reconfig.particles = reconfig.particles.min(8);
    reconfig.iterations = reconfig.iterations.min(8);
    if lacks[4].1.is_none() {
        guarded(tally, 5, |found| {
            match cdpr_plan::plan_scene(&file.scene, &planner) {
                Ok(r) => {
                    let points = r
                        .path
                        .iter()
                        .flat_map(|p| p.waypoints.iter().flat_map(|w| [w.x, w.y, w.z]));
                    if !finite(points) || r.min_clearance.is_some_and(f64::is_nan) {
                        found.push("non-finite: path".into());
                    }
                }
                Err(e) => found.push(format!("disagreement: {e}")),
            }
        });
    }
    if lacks[5].1.is_none() {
        guarded(tally, 6, |found| {
            let mode = cdpr_reconfig::Mode::Paper;
            match cdpr_reconfig::run_scene(&file.scene, &planner, &reconfig, mode) {
                Ok(run) => match serde_json::to_value(&run.walk) {
                    Ok(v) if v.to_string().contains("null") => {
                        found.push("non-finite: walk".into())
                    }
                    Ok(_) => {}
                    Err(e) => found.push(format!("non-finite: {e}")),
                },
                Err(e) if e.is_no_solution() => {}
                Err(e) => found.push(format!("disagreement: {e}")),
            }
        });
    }
}

/// How many executions of each kind to run.
#[derive(Debug, Clone, Copy)]
pub struct Counts {
    /// Parse + validate.
    pub parse: u64,
    /// Analyses (each of wrench, tension, stiffness, clearance) on scenes that load.
    pub analysis: u64,
    /// Plan and run on scenes that load.
    pub plan: u64,
}

/// The fixtures as JSON values, in a fixed order.
fn seed_corpus(fixtures: &Path) -> anyhow::Result<Vec<Value>> {
    let mut seeds = Vec::new();
    for entry in std::fs::read_dir(fixtures)? {
        let path = entry?.path();
        if path.extension().is_some_and(|e| e == "json") {
            let text = std::fs::read_to_string(&path)?;
            seeds.push(serde_json::from_str::<Value>(&text)?);
        }
    }
    seeds.sort_by_key(|v| v.to_string());
    Ok(seeds)
}

/// Writes `n` mutated scene files into `dir` (for scripts/mutation-campaign), the last
/// one a document padded to 50 MB.
pub fn write_mutants(fixtures: &Path, dir: &Path, n: u64, seed: u64) -> anyhow::Result<()> {
    let seeds = seed_corpus(fixtures)?;
    std::fs::create_dir_all(dir)?;
    let mut rng = Rng::new(seed);
    for i in 0..n {
        let base = &seeds[(i as usize) % seeds.len()];
        let mut bytes = mutate(base, &mut rng);
        if i + 1 == n {
            let mut v = base.clone();
            v["notes"] = json!(vec!["x".repeat(1 << 20); 50]);
            bytes = v.to_string().into_bytes();
        }
        let file = dir.join(format!("m{i:06}.json"));
        std::fs::write(&file, bytes).map_err(|e| anyhow::anyhow!("{}: {e}", file.display()))?;
    }
    Ok(())
}

/// Runs the harness over the fixtures in `fixtures` from `seed`.
pub fn campaign(fixtures: &Path, counts: Counts, seed: u64) -> anyhow::Result<Tally> {
    let seeds = seed_corpus(fixtures)?;
    let mut rng = Rng::new(seed);
    let mut tally = Tally::default();
    let quiet = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let mut i = 0u64;
    while tally.executions[0] < counts.parse
        || tally.executions[1] < counts.analysis
        || tally.executions[5] < counts.plan
    {
        let base = &seeds[(i as usize) % seeds.len()];
        i += 1;
        // One in four unmutated-but-for-one-number keeps loadable scenes coming.
        let bytes = if i.is_multiple_of(4) {
            base.to_string().into_bytes()
        } else {
            mutate(base, &mut rng)
        };
        let mut loaded = None;
        guarded(&mut tally, 0, |_| {
            if let Ok(text) = std::str::from_utf8(&bytes) {
                loaded = SceneFile::from_json_str(text).ok();
            }
        });
        let Some(file) = loaded else { continue };
        if tally.executions[1] < counts.analysis {
            analyses(&file, &mut tally);
        }
        if tally.executions[5] < counts.plan {
            searches(&file, &mut tally);
        }
    }
    std::panic::set_hook(quiet);
    Ok(tally)
}

/// `cargo xtask fuzz`: parses the counts, runs, prints the table; exit status 1 on a
/// finding.
pub fn run(root: &Path, args: &[String]) -> anyhow::Result<bool> {
    let mut counts = Counts {
        parse: 1_000_000,
        analysis: 10_000,
        plan: 1_000,
    };
    let mut seed = 1;
    let mut write: Option<std::path::PathBuf> = None;
    let mut files = 200;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = || -> anyhow::Result<u64> {
            let v = it
                .next()
                .ok_or_else(|| anyhow::anyhow!("{a} needs a number"))?;
            v.parse()
                .map_err(|_| anyhow::anyhow!("{a}: `{v}` is not a count (0 to 2^64-1)"))
        };
        match a.as_str() {
            "--parse" => counts.parse = value()?,
            "--analysis" => counts.analysis = value()?,
            "--plan" => counts.plan = value()?,
            "--seed" => seed = value()?,
            "--files" => files = value()?,
            "--write" => {
                let dir = it
                    .next()
                    .ok_or_else(|| anyhow::anyhow!("--write needs a folder"))?;
                if dir.trim().is_empty() {
                    anyhow::bail!("--write: an empty folder name");
                }
                write = Some(dir.into());
            }
            other => anyhow::bail!(
                "fuzz: unknown argument `{other}` (--parse N, --analysis N, --plan N, --seed S)"
            ),
        }
    }
    if let Some(dir) = write {
        write_mutants(&root.join("fixtures"), &dir, files, seed)?;
        println!("{files} mutated scene files in {}", dir.display());
        return Ok(true);
    }
    let start = Instant::now();
    let tally = campaign(&root.join("fixtures"), counts, seed)?;
    println!("| entry point | executions |\n|---|---|");
    for (name, n) in ENTRY_POINTS.iter().zip(tally.executions) {
        println!("| {name} | {n} |");
    }
    println!(
        "\npanics {}, hangs (> {:?}) {}, non-finite {}, disagreements {}; {:.1} s",
        tally.panics,
        HANG,
        tally.hangs,
        tally.non_finite,
        tally.disagreements,
        start.elapsed().as_secs_f64()
    );
    for e in &tally.examples {
        println!("  {e}");
    }
    Ok(tally.clean())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bounded_campaign_finds_nothing() {
        let root = crate::tidy::repo_root();
        let counts = Counts {
            parse: 400,
            analysis: 40,
            plan: 4,
        };
        let tally = campaign(&root.join("fixtures"), counts, 7).unwrap();
        assert!(
            tally.executions[0] >= 400 && tally.executions[1] >= 40,
            "{tally:?}"
        );
        assert!(tally.clean(), "{:#?}", tally.examples);
    }

    #[test]
    fn the_harness_counts_what_it_is_shown() {
        // It can fail: a panic and a non-finite value are counted.
        let mut tally = Tally::default();
        guarded(&mut tally, 1, |_| panic!("boom"));
        guarded(&mut tally, 2, |found| found.push("non-finite: x".into()));
        assert_eq!((tally.panics, tally.non_finite), (1, 1));
        assert!(!tally.clean());
    }

    #[test]
    fn mutations_are_deterministic_in_the_seed() {
        let v = json!({"a": [1.0, 2.0], "b": {"c": 3}});
        let one: Vec<_> = (0..20)
            .map(|_| ())
            .scan(Rng::new(3), |r, ()| Some(mutate(&v, r)))
            .collect();
        let two: Vec<_> = (0..20)
            .map(|_| ())
            .scan(Rng::new(3), |r, ()| Some(mutate(&v, r)))
            .collect();
        assert_eq!(one, two);
        assert!(one.iter().any(|m| *m != v.to_string().into_bytes()));
    }
}
