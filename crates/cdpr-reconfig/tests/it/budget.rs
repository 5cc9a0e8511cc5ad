//! The walk keeps within the library's wall-time [`Budget`], not only within the CLI's
//! watchdog: a caller of `Context::walk_within` (and so of `run_scene`) gets
//! `ReconfigError::TimeLimit` once the budget is spent, and a budget that is not spent
//! changes nothing.

use cdpr_collide::Collider;
use cdpr_model::budget::Budget;
use cdpr_model::scene::{parse_section, read_file};
use cdpr_model::{Pose, Scene};
use cdpr_reconfig::{Context, Mode, ReconfigError, ReconfigSettings};
use std::path::PathBuf;
use std::time::Duration;

/// S1 as the story tells it with `edit` applied to its reconfiguration settings, and
/// `n + 1` points `segment_length` apart on the descent to the goal from above, on the
/// cylinder's +y side (where the walk reconfigures).
fn story(
    n: usize,
    edit: impl FnOnce(&mut ReconfigSettings),
) -> (Scene, ReconfigSettings, Vec<Pose>) {
    let file = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/s1_story.json");
    let text = read_file(&file).unwrap();
    let scene = Scene::from_json_str(&text).unwrap();
    let mut config: ReconfigSettings = parse_section(&text, "reconfig").unwrap().unwrap();
    edit(&mut config);
    let task = scene.task.clone().unwrap();
    let start = nalgebra::Vector3::new(1.4, 1.2, 0.15);
    let step = (task.goal - start).normalize() * config.segment_length;
    let path = (0..=n)
        .map(|k| Pose::from_position(start + step * k as f64))
        .collect();
    (scene, config, path)
}

fn context<'a>(
    scene: &'a Scene,
    collider: &'a Collider,
    config: &'a ReconfigSettings,
) -> Context<'a> {
    Context {
        robot: &scene.robot,
        collider,
        load: &scene.load,
        config,
        mode: Mode::LookAhead { horizon: 40 },
    }
}

#[test]
fn a_spent_budget_stops_the_walk_with_a_typed_error() {
    // A walk that takes far longer than a millisecond: many segments, a big swarm.
    let (scene, config, path) = story(5, |c| {
        c.particles = 400;
        c.iterations = 10_000;
    });
    let collider = Collider::from_scene(&scene).unwrap();
    let budget = Budget::new(Duration::from_millis(1));
    let e = context(&scene, &collider, &config)
        .walk_within(&path, budget)
        .unwrap_err();
    match e {
        ReconfigError::TimeLimit {
            limit,
            segment,
            segments,
        } => {
            assert_eq!(limit, 1e-3);
            assert_eq!(segments, path.len() - 1);
            assert!(segment < segments, "{segment} of {segments}");
        }
        other => panic!("expected TimeLimit, got {other}"),
    }
    assert!(budget.exceeded());
}

#[test]
fn a_budget_not_spent_changes_nothing() {
    // A small swarm down to the cylinder: quick, and deterministic for its seed.
    let (scene, config, path) = story(5, |c| {
        c.particles = 8;
        c.iterations = 5;
    });
    let collider = Collider::from_scene(&scene).unwrap();
    let walker = context(&scene, &collider, &config);
    let unbounded = walker.walk(&path);
    let bounded = walker.walk_within(&path, Budget::new(Duration::from_secs(86_400)));
    assert_eq!(bounded, unbounded);
    // The swarm ran (with the budget) at least once.
    assert!(bounded.unwrap().reconfigurations >= 1);
}
