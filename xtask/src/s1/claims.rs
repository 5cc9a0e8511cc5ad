//! S1's claims, read off the run: the path's points before and after shortcutting, the
//! platform's clearance and the band, which cables the initial anchors let come too
//! close, and whether the walk reconfigures them clear (re-checked independently).

use super::Run;
use crate::claims::{Claim, Comparison, Value, Verdict};
use crate::measure::least;
use crate::walk_check::{SAMPLES, WalkCheck, check_walk};
use cdpr_reconfig::certify::Certificate;
use cdpr_reconfig::{Constraint, ReconfigError, Walk};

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
        "paper" => row.informational().note("as printed the path stays >= 0.27 m from the cylinder (the S1 finding, docs/conventions.md): the cables that break D_min are not [P1]'s"),
        _ => row.informational().note("s1_story.json plans a cable-aware path, not [P1]'s: which cables break D_min differs"),
    }
}

/// Whether the walk reconfigures every cable clear; for the story variant, whether looking
/// ahead needs fewer reconfigurations; as printed, what the walk says of the goal.
fn walk_rows<'r>(run: &'r Run<'_>) -> Result<Vec<Claim>, &'r ReconfigError> {
    let d_min = run.d_min;
    let (least_clear, story_text) = match &run.walk {
        Ok(w) => match verify_walk(run, w) {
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
        },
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
    let mut claims = vec![match run.tag {
        "paper" => paper_story.informational().note("does not hold as printed (the S1 finding, docs/conventions.md): proven, no anchor in cable 1's box clears the cylinder at the goal (paper_goal_unreachable_for_cable_1)"),
        "moved" => paper_story.informational().note("[P1] expects this to hold; the walk's failure is in 'ours', and the cable-1 map shows the platform-only path crossing where no anchor of its lattice over cable 1's box clears the cylinder (s1_story.json works around it)"),
        _ => paper_story.note("independent re-check (xtask walk_check): cable sweeps, cable pairs, cables in the platform, tensions, anchors in their boxes, anchor moves and the platform, sampled along every segment with the reported anchors, each margin compared"),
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
        claims.push(Claim::compared(
            run.scenario,
            "story_reconfigurations_by_mode",
            "Looking ahead (beyond [P1]) needs fewer reconfigurations than [P1]'s per-segment choice",
            "(not in [P1])",
            Value::no_number(),
            ahead_text,
            ahead.as_ref().map_or(Value::Text("failed".into()), |a| Value::Count(a.reconfigurations)),
            Comparison::NoNumber,
        ));
    }
    if run.tag == "paper" {
        let at_goal = match &run.walk {
            Err(ReconfigError::Unsolvable(u)) => u
                .reachable
                .iter()
                .find(|r| matches!(r.constraint, Constraint::CableAtPoint { cable: 0, .. })),
            _ => None,
        };
        let proven = at_goal.and_then(|r| match r.certificate {
            Some(Certificate::NoneExists { bound, .. }) => Some(bound),
            _ => None,
        });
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

/// Re-checks a successful walk independently of its own code ([`crate::walk_check`]: its
/// own sampling, geometry and statics on the walk's JSON): every constraint `cdpr run`
/// promises, and every reported margin against it.
fn verify_walk(run: &Run<'_>, walk: &Walk) -> Result<WalkCheck, String> {
    let segments = serde_json::to_value(&walk.segments).map_err(|e| e.to_string())?;
    let segments = segments.as_array().cloned().unwrap_or_default();
    check_walk(&run.json, &segments, run.thresholds)
}
