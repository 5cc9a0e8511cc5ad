//! S1's claims, read off the run: the path's points before and after shortcutting, the
//! platform's clearance and the band, which cables the initial anchors let come too
//! close, and whether the walk reconfigures them clear (re-checked independently).

use super::Run;
use crate::claims::{Claim, Verdict};
use crate::measure::{cable_distance, least};
use cdpr_model::Pose;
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

/// The claim row `id` (prefixed by the run's tag) of the run's scenario.
fn row(run: &Run<'_>, id: &str, claim: &str, paper: &str, ours: String, v: Verdict) -> Claim {
    Claim::new(
        run.scenario,
        &format!("{}_{id}", run.tag),
        claim,
        paper,
        ours,
        v,
    )
}

/// The path's points, the platform's clearance and whether the path enters the band.
fn path_rows(run: &Run<'_>) -> Vec<Claim> {
    let (raw_min, short_min) = (least(&run.raw_clear), least(&run.short_clear));
    let x_lower = run.x_lower;
    let x_upper = run.x_upper;
    vec![
        row(
            run,
            "points",
            "Post-processing reduces the path's points",
            "32 → 7 points",
            format!("{} → {} points", run.raw.len(), run.path.len()),
            Verdict::NotReproducible,
        )
        .informational()
        .note(
            "[P1] gives neither the step, the sampling radius nor the seed; ours are the fixture's",
        ),
        row(
            run,
            "platform_clear",
            "The platform stays clear of the band's lower limit all along (sampled every mm)",
            "holds (Fig. 8)",
            format!("least distance {short_min:.4} m (raw path {raw_min:.4} m), x_lower = {x_lower} m"),
            Verdict::from_bool(short_min >= x_lower - 1e-9 && raw_min >= x_lower - 1e-9),
        ),
        row(
            run,
            "band_engages",
            "The path comes into the safe band [x_lower, x_upper] near the obstacle",
            "hugs the band (Fig. 8)",
            format!("least raw-path distance {raw_min:.4} m vs x_upper = {x_upper} m"),
            Verdict::from_bool(raw_min < x_upper),
        )
        .informational()
        .note(if run.tag == "paper" {
            "S1 finding: as printed the straight start-goal segment stays >= 0.27 m away, so the band cannot engage"
        } else {
            ""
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
    row(
        run,
        "initial_anchors_break",
        "With the initial anchors some cables come closer than D_min to the obstacle on the way",
        "cables 1 and 2 (Fig. 10)",
        if names.is_empty() {
            "none".into()
        } else {
            names.join(", ")
        },
        Verdict::from_bool(breaking.contains(&0)),
    )
}

/// Whether the walk reconfigures every cable clear; for the story variant, whether looking
/// ahead needs fewer reconfigurations; as printed, what the walk says of the goal.
fn walk_rows<'r>(run: &'r Run<'_>) -> Result<Vec<Claim>, &'r ReconfigError> {
    let (story, story_text) = match &run.walk {
        Ok(w) => (
            verify_walk(run, w),
            format!(
                "{} reconfiguration(s); every cable ≥ D_min on every segment",
                w.reconfigurations
            ),
        ),
        Err(ReconfigError::Unsolvable(u)) => (false, u.to_string()),
        Err(e) => return Err(e),
    };
    let paper_story = row(
        run,
        "reconfigured_clear",
        "After reconfiguring the anchors all four cables stay beyond D_min to the goal",
        "reconfiguration at the 5th point; all cables clear (Figs. 9, 10)",
        story_text,
        Verdict::from_bool(story),
    );
    let mut claims = vec![match run.tag {
        "paper" => paper_story.informational().note("does not hold as printed (the S1 finding): no anchor in cable 1's box clears the cylinder at the goal"),
        "moved" => paper_story.informational().note("[P1] expects this to hold; the walk's failure is in 'ours', and the cable-1 map shows the platform-only path crossing where no anchor in cable 1's box clears the cylinder (s1_story.json works around it)"),
        _ => paper_story.note("re-verified: every cable sampled 51 times along every segment with the reported anchors"),
    }];
    if let (Ok(w), Some(ahead)) = (&run.walk, &run.ahead) {
        let ahead_text = match ahead {
            Ok(a) => format!(
                "{} in [P1]'s mode, {} looking ahead",
                w.reconfigurations, a.reconfigurations
            ),
            Err(e) => format!(
                "{} in [P1]'s mode; look-ahead failed: {e}",
                w.reconfigurations
            ),
        };
        claims.push(Claim::new(
            run.scenario,
            "story_reconfigurations_by_mode",
            "Looking ahead (beyond [P1]) needs fewer reconfigurations than [P1]'s per-segment choice",
            "(not in [P1])",
            ahead_text,
            Verdict::from_bool(ahead.as_ref().is_ok_and(|a| a.reconfigurations < w.reconfigurations)),
        ).informational());
    }
    if run.tag == "paper" {
        let at_goal = match &run.walk {
            Err(ReconfigError::Unsolvable(u)) => u
                .reachable
                .iter()
                .find(|r| matches!(r.constraint, Constraint::CableAtPoint { cable: 0, .. }))
                .map(|r| r.best_clearance),
            _ => None,
        };
        claims.push(Claim::new(
            run.scenario,
            "paper_goal_unreachable_for_cable_1",
            "S1 finding: at the printed goal no anchor in cable 1's box clears the cylinder; cdpr run says so",
            "(S1 finding: best −0.10 m)",
            at_goal.map_or("the walk did not fail at the goal".into(), |b| format!("best clearance over cable 1's box {b:.4} m")),
            Verdict::from_bool(at_goal.is_some_and(|b| b < 0.0)),
        ));
    }
    Ok(claims)
}

/// Re-checks a successful walk independently: cables sampled along each segment keep
/// `D_min`.
fn verify_walk(run: &Run<'_>, walk: &Walk) -> bool {
    let poses = &run.poses;
    walk.segments.iter().all(|s| {
        let anchors: Vec<Vector3<f64>> = s
            .anchors
            .iter()
            .map(|a| Vector3::new(a[0], a[1], a[2]))
            .collect();
        let Ok(robot) = run.scene.robot.with_anchors(&anchors) else {
            return false;
        };
        (0..=50).all(|j| {
            let f = j as f64 / 50.0;
            let p = Pose::new(
                poses[s.index]
                    .position
                    .lerp(&poses[s.index + 1].position, f),
                poses[s.index].euler,
            );
            (0..robot.cables.len())
                .all(|i| cable_distance(&run.collider, &robot, i, &p) >= run.d_min - 1e-9)
        })
    })
}
