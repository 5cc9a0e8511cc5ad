//! S1 — \[P1\] §V, the reconfigurable 4-cable robot, as printed and with the moved goal
//! (the S1 finding, docs/conventions.md): the planned path and the obstacle in projections, raw and shortcut
//! (Fig. 7); the platform's distance to the obstacle along the path with the band
//! (Fig. 8); the anchors and their reach boxes before and after reconfiguration (Fig. 9);
//! each cable's distance to the obstacle along the path with `D_min` (Fig. 10); and, to
//! explain what the walk finds, where cable 1 can be kept off the cylinder at all.
//!
//! Here the scenario is run (plan, samples along the path, the walk); [`figures`] draws
//! it and [`claims`] reads the claims off it.

mod claims;
mod figures;

use crate::claims::{Claim, Verdict};
use crate::measure::{along, cable_distance, least, platform_clearance};
use crate::reproduce::Output;
use anyhow::{Result, anyhow};
use cdpr_collide::Collider;
use cdpr_model::{Pose, Scene};
use cdpr_plan::Path;
use cdpr_reconfig::{Context, Mode, ReconfigError, Walk, plan_for_run};
use cdpr_scene::SceneFile;
use nalgebra::Vector3;
use std::path::Path as FsPath;

/// What one S1 fixture's run computed, for its figures and claims.
#[derive(Debug)]
struct Run<'a> {
    /// The fixture.
    scene: &'a Scene,
    /// Names the figures and claims (`paper`, `moved`, `story`).
    tag: &'a str,
    /// The scenario's title.
    scenario: &'a str,
    /// The fixture's JSON, for the walk's independent re-check.
    json: serde_json::Value,
    /// The re-check's thresholds.
    thresholds: crate::walk_check::Thresholds,
    collider: Collider,
    /// The task's start and goal positions, m, and its fixed orientation, rad.
    start: Vector3<f64>,
    goal: Vector3<f64>,
    orientation: Vector3<f64>,
    /// The planner's band `[x_lower, x_upper]` and the reconfiguration's `D_min`, m.
    x_lower: f64,
    x_upper: f64,
    d_min: f64,
    /// The planned path before and after shortening.
    raw: Path,
    path: Path,
    /// The platform's clearance (arc length, m) along each, every `step` metres.
    raw_clear: Vec<(f64, f64)>,
    short_clear: Vec<(f64, f64)>,
    /// The shortened path discretised for the walk.
    points: Vec<Vector3<f64>>,
    /// Per cable, its distance at each pose with the initial anchors, m.
    initial: Vec<Vec<f64>>,
    /// The walk in \[P1\]'s mode.
    walk: Result<Walk, ReconfigError>,
    /// The walk looking ahead (beyond \[P1\]): only for `story`, when the first succeeds.
    ahead: Option<Result<Walk, ReconfigError>>,
}

impl Run<'_> {
    /// The pose at position `p` with the task's orientation.
    fn pose(&self, p: &Vector3<f64>) -> Pose {
        Pose::new(*p, self.orientation)
    }

    /// The platform's clearance at position `p`, m.
    fn clearance(&self, p: &Vector3<f64>) -> Result<f64, cdpr_collide::CollideError> {
        platform_clearance(&self.collider, &self.pose(p))
    }
}

/// Runs one S1 fixture (`tag` names its figures) and writes its figures into `out`.
pub fn run(
    fixtures: &FsPath,
    name: &str,
    tag: &str,
    scenario: &str,
    out: &FsPath,
    quick: bool,
) -> Result<Output> {
    let file = SceneFile::from_file(&fixtures.join(name))?;
    let scene = &file.scene;
    let task = scene
        .task
        .as_ref()
        .ok_or_else(|| anyhow!("{name}: no task"))?;
    let planner = file.planner_settings();
    let reconfig = file.reconfig_settings();
    let clearances = file.clearances();
    let collider = Collider::from_scene(scene)?;
    let plan = plan_for_run(scene, &planner, &reconfig).map_err(|e| anyhow!("{name}: {e}"))?;
    let (Some(raw), Some(path)) = (plan.raw_path.clone(), plan.path.clone()) else {
        let claims = vec![
            Claim::new(
                scenario,
                &format!("{tag}_planned"),
                "RRT*-APF finds a path",
                "a path (Fig. 7)",
                format!("status {}", plan.status.name()),
                Verdict::DoesNotHold,
            )
            .must_hold(),
        ];
        return Ok(Output {
            claims,
            figures: Vec::new(),
            tables: serde_json::json!({ "status": plan.status.name() }),
        });
    };
    let orientation = task.start_pose().euler;
    let pose = |p: &Vector3<f64>| Pose::new(*p, orientation);

    // The platform's clearance along both paths, sampled every millimetre.
    let step = if quick { 0.005 } else { 0.001 };
    let clearance = |p: &Vector3<f64>| platform_clearance(&collider, &pose(p));
    let raw_clear = along(&raw.waypoints, step, clearance)?;
    let short_clear = along(&path.waypoints, step, clearance)?;

    // Each cable's distance along the discretised path with the initial anchors.
    let points: Vec<Vector3<f64>> = path.discretise(reconfig.segment_length).waypoints;
    let poses: Vec<Pose> = points.iter().map(pose).collect();
    let robot = &scene.robot;
    let initial: Vec<Vec<f64>> = (0..robot.cables.len())
        .map(|i| {
            poses
                .iter()
                .map(|p| cable_distance(&collider, robot, i, p))
                .collect()
        })
        .collect::<Result<_, _>>()?;

    // The walk, and for the story variant the walk looking ahead.
    let context = Context {
        robot,
        collider: &collider,
        load: &scene.load,
        config: &reconfig,
        mode: Mode::Paper,
    };
    let walk = context.walk(&poses);
    let ahead = (walk.is_ok() && tag == "story").then(|| {
        Context {
            mode: Mode::LookAhead { horizon: 40 },
            ..context
        }
        .walk(&poses)
    });

    let json = serde_json::from_str(&std::fs::read_to_string(fixtures.join(name))?)?;
    let thresholds = crate::walk_check::Thresholds {
        d_min: clearances.cable,
        d_cable: reconfig.cable_pair_clearance(),
    };
    let run = Run {
        scene,
        tag,
        scenario,
        json,
        thresholds,
        start: task.start,
        goal: task.goal,
        orientation,
        x_lower: clearances.platform,
        x_upper: planner.band[1],
        d_min: clearances.cable,
        raw,
        path,
        raw_clear,
        short_clear,
        points,
        initial,
        walk,
        ahead,
        collider,
    };
    let figures = figures::write(&run, out, quick)?;
    let claims = claims::rows(&run).map_err(|e| anyhow!("{name}: {e}"))?;
    let failure = match &run.walk {
        Err(ReconfigError::Unsolvable(u)) => {
            serde_json::json!({ "segment": u.segment, "reachable": u.reachable, "violated": u.violated })
        }
        _ => serde_json::json!({}),
    };
    let tables = serde_json::json!({
        "raw_path": run.raw.waypoints.iter().map(|p| [p.x, p.y, p.z]).collect::<Vec<_>>(),
        "path": run.path.waypoints.iter().map(|p| [p.x, p.y, p.z]).collect::<Vec<_>>(),
        "points": run.points.len(),
        "platform_min_clearance": least(&run.short_clear),
        "initial_cable_min": run.initial.iter().map(|d| d.iter().copied().fold(f64::INFINITY, f64::min)).collect::<Vec<_>>(),
        "walk_failure": failure,
    });
    Ok(Output {
        claims,
        figures,
        tables,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn s1_claims_follow_the_fixture() {
        let root = crate::tidy::repo_root();
        let out = crate::tidy::scratch_dir("s1");
        let run_on = |fixtures: &FsPath| {
            run(
                fixtures,
                "s1_reconfigurable.json",
                "moved",
                "S1",
                &out,
                true,
            )
            .unwrap()
        };
        let base = run_on(&root.join("fixtures"));
        let row = |o: &Output, id: &str| o.claims.iter().find(|c| c.id == id).unwrap().ours.clone();
        assert_eq!(
            row(&base, "moved_initial_anchors_break"),
            "cable 1, cable 2"
        );
        assert!(base.claims.iter().all(|c| !c.fails()), "{:#?}", base.claims);
        let verdict = |o: &Output, id: &str| o.claims.iter().find(|c| c.id == id).unwrap().holds;
        assert_eq!(
            verdict(&base, "moved_initial_anchors_break"),
            Verdict::Holds
        );
        // The planner's validity check keeps x_lower on the shortcut path: a test, not a row.
        let file = SceneFile::from_file(&root.join("fixtures/s1_reconfigurable.json")).unwrap();
        let least = base.tables["platform_min_clearance"].as_f64().unwrap();
        assert!(least >= file.clearances().platform - 1e-9, "{least}");
        for f in &base.figures {
            let svg = std::fs::read_to_string(out.join(f)).unwrap();
            assert!(svg.starts_with("<svg") && svg.contains("(m"), "{f}");
        }
        // A smaller D_min: cable 2 no longer counts as too close.
        let fixtures = out.join("fixtures");
        std::fs::create_dir_all(&fixtures).unwrap();
        let text = std::fs::read_to_string(root.join("fixtures/s1_reconfigurable.json")).unwrap();
        let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
        v["reconfig"]["d_min"] = serde_json::json!(0.001);
        std::fs::write(fixtures.join("s1_reconfigurable.json"), v.to_string()).unwrap();
        let relaxed = run_on(&fixtures);
        assert_eq!(row(&relaxed, "moved_initial_anchors_break"), "cable 1");
        // Ours ({cable 1}) has left the paper's set ({cable 1, cable 2}): the verdict flips.
        assert_eq!(
            verdict(&relaxed, "moved_initial_anchors_break"),
            Verdict::DoesNotHold
        );
        std::fs::remove_dir_all(&out).ok();
    }
}
