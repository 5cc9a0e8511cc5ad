//! S1's claims, read off the run: the path's points before and after shortcutting, the
//! platform's clearance and the band, which cables the initial anchors let come too
//! close, and whether the walk reconfigures them clear (re-checked independently).

use super::Run;
use crate::claims::{Claim, Comparison, Value, Verdict};
use crate::measure::least;
use crate::walk_check::{SAMPLES, Thresholds, WalkCheck, check_route, check_walk};
use cdpr_reconfig::certify::Certificate;
use cdpr_reconfig::{Constraint, ReconfigError, Walk};
use nalgebra::Vector3;

/// The claims of `run`, in the report's order.
///
/// # Errors
/// A walk that failed for another reason than an unsolvable segment (bad input).
pub(super) fn rows<'r>(run: &'r Run<'_>) -> Result<Vec<Claim>, &'r ReconfigError> {
    let mut claims = path_rows(run);
    claims.push(initial_anchors_row(run));
    claims.extend(walk_rows(run)?);
    Ok(claims)
}

/// The path's points, the platform's clearance and whether the path enters the band.
fn path_rows(run: &Run<'_>) -> Vec<Claim> {
    let raw_min = least(&run.raw_clear);
    let x_upper = run.x_upper;
    vec![
        Claim::compared(
            run.scenario,
            &format!("{}_points", run.tag),
            "Post-processing reduces the path's points",
            "32 → 7 points (Fig. 4)",
            Value::Count(7),
            format!("{} → {} points", run.raw.len(), run.path.len()),
            Value::Count(run.path.len()),
            Comparison::Equal,
        )
        .informational()
        .note(
            "the count depends on the step, the sampling radius and the seed, which [P1] leaves out; ours are the fixture's",
        ),
        Claim::compared(
            run.scenario,
            &format!("{}_band_engages", run.tag),
            "The path comes into the safe band [x_lower, x_upper] near the obstacle",
            "hugs the band (Fig. 8): no number in the paper",
            Value::no_number(),
            format!("least raw-path distance {raw_min:.4} m vs x_upper = {x_upper} m"),
            Value::Number(raw_min),
            Comparison::NoNumber,
        )
        .note(if run.tag != "paper" {
            String::new()
        } else if raw_min > x_upper {
            format!(
                "S1 finding: as printed the planned path ({} points) stays {raw_min:.4} m away, beyond x_upper = {x_upper} m, so the band does not engage",
                run.raw.len()
            )
        } else {
            format!(
                "as printed the planned path comes to {raw_min:.4} m, within x_upper = {x_upper} m: not the S1 finding of docs/conventions.md"
            )
        }),
    ]
}

/// Which cables the initial anchors let come closer than `D_min` on the way.
fn initial_anchors_row(run: &Run<'_>) -> Claim {
    let breaking: Vec<usize> = (0..run.initial.len())
        .filter(|&i| run.initial[i].iter().any(|d| *d < run.d_min))
        .collect();
    let names: Vec<String> = breaking
        .iter()
        .map(|i| format!("cable {}", i + 1))
        .collect();
    let row = Claim::compared(
        run.scenario,
        &format!("{}_initial_anchors_break", run.tag),
        "With the initial anchors some cables come closer than D_min to the obstacle on the way",
        "cables 1 and 2 (Fig. 10)",
        Value::set(["cable 1", "cable 2"]),
        if names.is_empty() {
            "none".into()
        } else {
            names.join(", ")
        },
        Value::set(names),
        Comparison::Equal,
    );
    // Only the moved goal is [P1]'s story in the reading of docs/conventions.md: as printed the path never
    // nears the cylinder, and s1_story.json plans a different (cable-aware) path.
    match run.tag {
        "moved" => row,
        "paper" => {
            let d = least(&run.short_clear);
            let note = if d > run.x_upper {
                format!(
                    "as printed the path stays {d:.4} m from the obstacle, beyond x_upper = {} m (the S1 finding, docs/conventions.md): the cables that break D_min are not [P1]'s",
                    run.x_upper
                )
            } else {
                format!(
                    "as printed the path comes to {d:.4} m of the obstacle, within x_upper = {} m: not the S1 finding of docs/conventions.md",
                    run.x_upper
                )
            };
            row.informational().note(note)
        }
        _ => row.informational().note(
            "s1_story.json plans a cable-aware path, not [P1]'s: which cables break D_min differs",
        ),
    }
}

/// Whether the walk reconfigures every cable clear; for the story variant, whether looking
/// ahead needs fewer reconfigurations; as printed, what the walk says of the goal.
fn walk_rows<'r>(run: &'r Run<'_>) -> Result<Vec<Claim>, &'r ReconfigError> {
    let d_min = run.d_min;
    let (least_clear, story_text) = match &run.walk {
        Ok(w) => re_checked(verify_walk(run, w)),
        Err(ReconfigError::Unsolvable(u)) => (None, u.to_string()),
        Err(e) => return Err(e),
    };
    let mut paper_story = Claim::compared(
        run.scenario,
        &format!("{}_reconfigured_clear", run.tag),
        "After reconfiguring the anchors all four cables stay beyond D_min to the goal",
        "all cables ≥ D_min (Figs. 9, 10)",
        Value::Number(d_min),
        story_text.clone(),
        least_clear.map_or(Value::Text(story_text), Value::Number),
        Comparison::AtLeast,
    );
    if least_clear.is_none() {
        paper_story.holds = Verdict::DoesNotHold;
    }
    // As printed: what the walk found at the goal for cable 1 (the S1 finding), and
    // whether it proved that no anchor in the box clears it.
    let at_goal = match &run.walk {
        Err(ReconfigError::Unsolvable(u)) => u.reachable.iter().find(|r| {
            matches!(r.constraint, Constraint::CableAtPoint { cable: 0, point } if point + 1 == run.points.len())
        }),
        _ => None,
    };
    let proven = at_goal.and_then(|r| match r.certificate {
        Some(Certificate::NoneExists { bound, .. }) => Some(bound),
        _ => None,
    });
    let failed_at = match &run.walk {
        Err(ReconfigError::Unsolvable(u)) => Some(u.segment),
        _ => None,
    };
    let paper_note = match (paper_story.holds, failed_at, proven) {
        (Verdict::Holds, ..) => {
            "holds as printed, against the S1 finding of docs/conventions.md".to_string()
        }
        (_, Some(k), Some(bound)) => format!(
            "does not hold as printed (the S1 finding, docs/conventions.md): the walk fails at segment {k}, proven: no anchor in cable 1's box clears the cylinder at the goal by more than {bound:.4} m, D_min = {d_min} m (paper_goal_unreachable_for_cable_1)"
        ),
        (_, Some(k), None) => format!(
            "does not hold as printed: the walk fails at segment {k}, without a proof that cable 1 cannot clear the goal (paper_goal_unreachable_for_cable_1)"
        ),
        _ => "does not hold as printed: the re-check rejects the walk".to_string(),
    };
    let moved_note = match (paper_story.holds, failed_at) {
        (Verdict::Holds, _) => "[P1] expects this to hold, and it does".to_string(),
        (_, Some(k)) => format!(
            "[P1] expects this to hold; the walk fails at segment {k} (see 'ours'), and the cable-1 map shows where no anchor of its lattice over cable 1's box clears the cylinder along the platform-only path (s1_story.json works around it)"
        ),
        _ => "[P1] expects this to hold; the re-check rejects the walk (see 'ours')".to_string(),
    };
    let mut claims = vec![match run.tag {
        "paper" => paper_story.informational().note(paper_note),
        "moved" => paper_story.informational().note(moved_note),
        _ => paper_story.note("independent re-check (xtask walk_check): cable sweeps, cable pairs, cables in the platform, tensions, anchors in their boxes, anchor moves and the platform, sampled along every segment with the reported anchors, each margin compared, and the segments checked to cover the path from start to goal without a gap"),
    }];
    if let Ok(w) = &run.walk {
        let first = w
            .segments
            .iter()
            .find(|s| s.reconfigured)
            .map(|s| s.index + 1);
        claims.push(
            Claim::compared(
                run.scenario,
                &format!("{}_reconfigurations", run.tag),
                "The walk reconfigures the anchors once, at the 5th point",
                "one reconfiguration, at the 5th point (Fig. 9)",
                Value::Count(1),
                format!(
                    "{} reconfiguration(s){}",
                    w.reconfigurations,
                    first.map_or(String::new(), |p| format!(", the first at point {p}"))
                ),
                Value::Count(w.reconfigurations),
                Comparison::Equal,
            )
            .informational()
            .note("the count depends on the planned path (step, sampling radius and seed, which [P1] leaves out) and on the discretisation's segment length, which it leaves out too"),
        );
    }
    if let (Ok(w), Some(ahead)) = (&run.walk, &run.ahead) {
        claims.push(by_mode_row(run.scenario, w, ahead));
    }
    if run.tag == "paper" {
        let text = match at_goal {
            None => "the walk did not fail at the goal".to_string(),
            Some(r) => match &r.certificate {
                Some(c) => format!("{c} (best found {:.4} m)", r.best_clearance),
                None => format!("none found by the search (best {:.4} m)", r.best_clearance),
            },
        };
        let mut row = Claim::compared(
            run.scenario,
            "paper_goal_unreachable_for_cable_1",
            "S1 finding: at the printed goal no anchor in cable 1's box keeps D_min from the cylinder; cdpr run proves it",
            "(not in [P1]; D_min = the fixture's): proven upper bound below D_min",
            Value::Number(d_min),
            text.clone(),
            proven.map_or(Value::Text(text), Value::Number),
            Comparison::AtMost,
        );
        if proven.is_none() {
            row.holds = Verdict::DoesNotHold;
        }
        claims.push(row);
    }
    Ok(claims)
}

/// Whether looking ahead (beyond \[P1\]) needs fewer reconfigurations than \[P1\]'s
/// per-segment choice on the same path: computed, informational (\[P1\] has no
/// look-ahead); a failed look-ahead does not hold.
fn by_mode_row(scenario: &str, paper: &Walk, ahead: &Result<Walk, ReconfigError>) -> Claim {
    let (text, holds, value) = match ahead {
        Ok(a) => (
            format!(
                "{} in [P1]'s mode, {} looking ahead",
                paper.reconfigurations, a.reconfigurations
            ),
            a.reconfigurations < paper.reconfigurations,
            Value::Count(a.reconfigurations),
        ),
        Err(e) => (
            format!(
                "{} in [P1]'s mode; look-ahead failed: {e}",
                paper.reconfigurations
            ),
            false,
            Value::Text("failed".into()),
        ),
    };
    let mut row = Claim::new(
        scenario,
        "story_reconfigurations_by_mode",
        "Looking ahead (beyond [P1]) needs fewer reconfigurations than [P1]'s per-segment choice",
        "(not in [P1])",
        text,
        Verdict::from_bool(holds),
    )
    .informational()
    .note("beyond [P1], so no paper number: compared with our own walk in [P1]'s mode on the same path");
    row.ours_value = value;
    row
}

/// The least cable clearance the re-check found, when it finds nothing wrong with the walk
/// (`None` otherwise: a constraint, a margin or the route disagrees), and the row's text.
fn re_checked(check: Result<WalkCheck, String>) -> (Option<f64>, String) {
    match check {
        Ok(check) if check.holds() => {
            let least = check.cable_obstacle;
            (
                Some(least),
                format!(
                    "re-checked: least cable clearance {least:.4} m, every constraint and margin agrees ({SAMPLES} samples a segment)"
                ),
            )
        }
        Ok(check) => (
            None,
            format!("the re-check disagrees: {}", check.problems.join("; ")),
        ),
        Err(e) => (None, format!("the re-check could not read the walk: {e}")),
    }
}

/// Re-checks a successful walk independently of its own code ([`crate::walk_check`]: its
/// own sampling, geometry and statics on the walk's JSON): every constraint `cdpr run`
/// promises, every reported margin against it, and that the segments are the whole path
/// (one per pair of the discretised path's points, continuous, from the task's start to
/// its goal), so that a truncated, gapped or empty walk cannot pass.
fn verify_walk(run: &Run<'_>, walk: &Walk) -> Result<WalkCheck, String> {
    let segments = serde_json::to_value(&walk.segments).map_err(|e| e.to_string())?;
    let segments = segments
        .as_array()
        .cloned()
        .ok_or("the walk's segments are not a list")?;
    let route: Vec<[f64; 6]> = run.points.iter().map(|p| run.pose(p).to_array()).collect();
    verify_segments(
        &run.json,
        run.thresholds,
        [run.start, run.goal],
        &segments,
        &route,
    )
}

/// [`verify_walk`] on the scene file's JSON, the re-check's thresholds, the task's start
/// and goal positions, the segments' JSON and the route they should walk.
fn verify_segments(
    scene: &serde_json::Value,
    thresholds: Thresholds,
    ends: [Vector3<f64>; 2],
    segments: &[serde_json::Value],
    route: &[[f64; 6]],
) -> Result<WalkCheck, String> {
    let mut check = check_walk(scene, segments, thresholds)?;
    check.problems.extend(check_route(segments, route)?);
    // The route itself runs from the task's start to its goal.
    for (name, point, expected) in [
        ("start", route.first(), ends[0]),
        ("goal", route.last(), ends[1]),
    ] {
        let off = point.map_or(f64::INFINITY, |p| {
            (Vector3::new(p[0], p[1], p[2]) - expected).norm()
        });
        if off > 1e-9 {
            check.problems.push(format!(
                "the path's {name} is {off} m from the task's {name}"
            ));
        }
    }
    Ok(check)
}

#[cfg(test)]
mod tests {
    use super::*;
    use cdpr_collide::Collider;
    use cdpr_model::Pose;
    use cdpr_reconfig::{Context, Mode, plan_for_run};
    use cdpr_scene::SceneFile;

    /// What `verify_walk` sees for fixtures/s1_story.json, built the way `s1::run` builds
    /// it: the scene's JSON, the thresholds, the task's ends, the walk's segments (its
    /// served walk in [P1]'s mode) and the discretised path as poses.
    struct Story {
        json: serde_json::Value,
        thresholds: Thresholds,
        ends: [Vector3<f64>; 2],
        segments: Vec<serde_json::Value>,
        route: Vec<[f64; 6]>,
    }

    fn story() -> Story {
        let file = crate::tidy::repo_root().join("fixtures/s1_story.json");
        let scene_file = SceneFile::from_file(&file).unwrap();
        let scene = &scene_file.scene;
        let task = scene.task.as_ref().unwrap();
        let reconfig = scene_file.reconfig_settings();
        let collider = Collider::from_scene(scene).unwrap();
        let plan = plan_for_run(scene, &scene_file.planner_settings(), &reconfig).unwrap();
        let orientation = task.start_pose().euler;
        let poses: Vec<Pose> = plan
            .path
            .unwrap()
            .discretise(reconfig.segment_length)
            .waypoints
            .iter()
            .map(|p| Pose::new(*p, orientation))
            .collect();
        let walk = Context {
            robot: &scene.robot,
            collider: &collider,
            load: &scene.load,
            config: &reconfig,
            mode: Mode::Paper,
        }
        .walk(&poses)
        .unwrap();
        let segments = serde_json::to_value(&walk.segments).unwrap();
        Story {
            json: serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap(),
            thresholds: Thresholds {
                d_min: scene_file.clearances().cable,
                d_cable: reconfig.cable_pair_clearance(),
            },
            ends: [task.start, task.goal],
            segments: segments.as_array().unwrap().clone(),
            route: poses.iter().map(Pose::to_array).collect(),
        }
    }

    #[test]
    fn a_truncated_gapped_or_empty_walk_does_not_hold() {
        let s = story();
        let verdict = |segments: &[serde_json::Value], route: &[[f64; 6]]| {
            re_checked(verify_segments(
                &s.json,
                s.thresholds,
                s.ends,
                segments,
                route,
            ))
        };
        // The served walk holds, at D_min.
        let (least, text) = verdict(&s.segments, &s.route);
        let least = least.unwrap_or_else(|| panic!("{text}"));
        assert!(least >= s.thresholds.d_min, "{least}");
        assert!(s.segments.len() >= 3, "{}", s.segments.len());
        // Empty: the re-check alone finds nothing wrong (and a least clearance of +∞),
        // the route check rejects it.
        let empty = check_walk(&s.json, &[], s.thresholds).unwrap();
        assert!(empty.holds() && empty.cable_obstacle == f64::INFINITY);
        let (least, text) = verdict(&[], &s.route);
        assert!(least.is_none() && text.contains("no segment"), "{text}");
        // Gapped: a middle segment dropped.
        let mut gapped = s.segments.clone();
        gapped.remove(1);
        let (least, text) = verdict(&gapped, &s.route);
        assert!(least.is_none() && text.contains("(a gap)"), "{text}");
        // Truncated: the last segment dropped.
        let truncated = &s.segments[..s.segments.len() - 1];
        let (least, text) = verdict(truncated, &s.route);
        assert!(
            least.is_none() && text.contains("does not end at the route's goal"),
            "{text}"
        );
        // A route that does not reach the task's goal (the walk covering it exactly).
        let short_route = &s.route[..s.route.len() - 1];
        let (least, text) = verdict(truncated, short_route);
        assert!(
            least.is_none() && text.contains("the path's goal is"),
            "{text}"
        );
    }

    #[test]
    fn looking_ahead_is_compared_with_the_papers_mode() {
        let walk = |n| Walk {
            segments: Vec::new(),
            reconfigurations: n,
            final_anchors: Vec::new(),
        };
        let row = |paper, ahead| by_mode_row("S", &walk(paper), &Ok(walk(ahead)));
        assert_eq!(row(42, 2).holds, Verdict::Holds);
        assert_eq!(row(3, 3).holds, Verdict::DoesNotHold);
        assert_eq!(row(2, 5).holds, Verdict::DoesNotHold);
        assert_eq!(row(42, 2).ours_value, Value::Count(2));
        assert!(!row(2, 5).fails(), "informational");
    }
}
