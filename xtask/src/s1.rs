//! S1 — \[P1\] §V, the reconfigurable 4-cable robot, as printed and with the moved goal
//! (SPEC §6): the planned path and the obstacle in projections, raw and shortcut
//! (Fig. 7); the platform's distance to the obstacle along the path with the band
//! (Fig. 8); the anchors and their reach boxes before and after reconfiguration (Fig. 9);
//! each cable's distance to the obstacle along the path with `D_min` (Fig. 10); and, to
//! explain what the walk finds, where cable 1 can be kept off the cylinder at all.

use crate::claims::{Claim, Verdict};
use crate::figure::{Figure, HeatMap, Legend, Series, Style, write_heat_maps};
use anyhow::{Result, anyhow};
use cdpr_collide::{Body, Collider, cable};
use cdpr_model::{Obstacle, Pose, Robot, Scene};
use cdpr_plan::{Path, plan_scene};
use cdpr_reconfig::reach::lattice;
use cdpr_reconfig::{Context, Mode, ReconfigError, Walk};
use cdpr_tension::polygon::graham_scan;
use nalgebra::Vector3;
use std::path::Path as FsPath;

/// What one S1 fixture produced.
#[derive(Debug)]
pub struct Output {
    /// Claims rows.
    pub claims: Vec<Claim>,
    /// Figure file names.
    pub figures: Vec<String>,
    /// Numbers for `report.json`.
    pub tables: serde_json::Value,
}

/// The outline of an obstacle projected on the plane of axes `(u, v)`: the convex hull of
/// points sampled on its surface.
fn outline(o: &Obstacle, u: usize, v: usize) -> Vec<(f64, f64)> {
    let mut pts: Vec<Vector3<f64>> = Vec::new();
    match o {
        Obstacle::Cylinder(c) => {
            let axis = (c.b - c.a).normalize();
            let helper = if axis.x.abs() < 0.9 {
                Vector3::x()
            } else {
                Vector3::y()
            };
            let e1 = axis.cross(&helper).normalize();
            let e2 = axis.cross(&e1);
            for k in 0..72 {
                let t = k as f64 * std::f64::consts::TAU / 72.0;
                let r = (e1 * t.cos() + e2 * t.sin()) * c.radius;
                pts.push(c.a + r);
                pts.push(c.b + r);
            }
        }
        Obstacle::Sphere(s) => {
            for k in 0..72 {
                let t = k as f64 * std::f64::consts::TAU / 72.0;
                let mut p = s.center;
                p[u] += s.radius * t.cos();
                p[v] += s.radius * t.sin();
                pts.push(p);
            }
        }
        Obstacle::Capsule(c) => {
            for end in [c.a, c.b] {
                for k in 0..72 {
                    let t = k as f64 * std::f64::consts::TAU / 72.0;
                    let mut p = end;
                    p[u] += c.radius * t.cos();
                    p[v] += c.radius * t.sin();
                    pts.push(p);
                }
            }
        }
        Obstacle::Cuboid(b) => {
            let r = Pose::new(Vector3::zeros(), b.euler_deg.map(f64::to_radians)).rotation();
            for k in 0..8 {
                let s = Vector3::new(
                    if k & 1 == 0 { -1.0 } else { 1.0 },
                    if k & 2 == 0 { -1.0 } else { 1.0 },
                    if k & 4 == 0 { -1.0 } else { 1.0 },
                );
                pts.push(b.center + r * b.half_extents.component_mul(&s));
            }
        }
        Obstacle::Convex(c) => pts.extend(c.points.iter().copied()),
    }
    graham_scan(pts.iter().map(|p| [p[u], p[v]]).collect())
        .into_iter()
        .map(|p| (p[0], p[1]))
        .collect()
}

pub(crate) fn projected(path: &Path, u: usize, v: usize) -> Vec<(f64, f64)> {
    path.waypoints.iter().map(|p| (p[u], p[v])).collect()
}

/// The platform's exact distance to the nearest obstacle at `pose`, m (`+∞` without
/// obstacles or for a pose that cannot be placed).
pub(crate) fn platform_clearance(collider: &Collider, pose: &Pose) -> f64 {
    collider
        .platform(pose)
        .ok()
        .flatten()
        .map_or(f64::INFINITY, |n| n.distance())
}

/// Arc length and a value sampled every `step` metres along `points`.
pub(crate) fn along<F: Fn(&Vector3<f64>) -> f64>(
    points: &[Vector3<f64>],
    step: f64,
    f: F,
) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut s0 = 0.0;
    for w in points.windows(2) {
        let l = (w[1] - w[0]).norm();
        let n = ((l / step).ceil() as usize).max(1);
        for i in 0..n {
            let t = i as f64 / n as f64;
            out.push((s0 + t * l, f(&w[0].lerp(&w[1], t))));
        }
        s0 += l;
    }
    if let Some(last) = points.last() {
        out.push((s0, f(last)));
    }
    out
}

fn cable_distance(collider: &Collider, robot: &Robot, i: usize, pose: &Pose) -> f64 {
    cable::segment(robot, i, pose)
        .ok()
        .and_then(|b| collider.obstacles.nearest(&b))
        .map_or(f64::INFINITY, |n| n.distance())
}

/// The best static clearance of cable `i` over the `n`-per-axis [`lattice`] of its reach
/// box, with the platform at `p`.
fn best_cable_clearance(
    collider: &Collider,
    robot: &Robot,
    i: usize,
    p: &Vector3<f64>,
    n: usize,
) -> f64 {
    let Some(reach) = robot.reach.as_ref().map(|r| r[i]) else {
        return cable_distance(collider, robot, i, &Pose::from_position(*p));
    };
    let b = p + robot.cables[i].attachment;
    lattice(&reach, n)
        .iter()
        .filter_map(|anchor| Body::segment(anchor, &b).ok())
        .filter_map(|body| collider.obstacles.nearest(&body))
        .fold(f64::NEG_INFINITY, |best, near| best.max(near.distance()))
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
    let scene = Scene::from_file(&fixtures.join(name))?;
    let robot = &scene.robot;
    let task = scene
        .task
        .as_ref()
        .ok_or_else(|| anyhow!("{name}: no task"))?;
    let planner = scene.planner_config();
    let reconfig = scene.reconfig_config();
    let (x_lower, x_upper) = (planner.band[0], planner.band[1]);
    let d_min = reconfig.d_min;
    let collider = Collider::from_scene(&scene)?;
    let plan = if reconfig.cable_aware_planning {
        cdpr_reconfig::pipeline::plan_for_cables(&scene, &Default::default())
            .map_err(|e| anyhow!("{name}: {e}"))?
    } else {
        plan_scene(&scene, None, None)?
    };
    let mut claims = Vec::new();
    let mut figures = Vec::new();
    let (Some(raw), Some(path)) = (plan.raw_path.clone(), plan.path.clone()) else {
        claims.push(Claim::new(
            scenario,
            &format!("{tag}_planned"),
            "RRT*-APF finds a path",
            "a path (Fig. 7)",
            format!("status {}", plan.status.name()),
            Verdict::DoesNotHold,
        ));
        return Ok(Output {
            claims,
            figures,
            tables: serde_json::json!({ "status": plan.status.name() }),
        });
    };
    let orientation = task.start_pose().euler;
    let pose = |p: &Vector3<f64>| Pose::new(*p, orientation);

    // Fig. 7: the path and the obstacles in two projections.
    for (u, v, axes) in [(0usize, 2usize, "xz"), (1, 2, "yz")] {
        let names = ["x (m)", "y (m)", "z (m, depth below the anchors)"];
        let mut fig = Figure::new(
            format!(
                "{scenario}: planned path, {} projection ([P1] Fig. 7)",
                axes
            ),
            names[u],
            names[v],
        );
        for (k, o) in scene.obstacles.iter().enumerate() {
            let label = if k == 0 {
                format!("obstacle ({})", o.kind())
            } else {
                String::new()
            };
            fig = fig.with(Series::new(label, outline(o, u, v), Style::Closed, 7));
        }
        fig = fig
            .with(Series::new(
                format!("raw path ({} points)", raw.len()),
                projected(&raw, u, v),
                Style::Line,
                0,
            ))
            .with(Series::new(
                format!("after shortcutting ({} points)", path.len()),
                projected(&path, u, v),
                Style::Line,
                3,
            ))
            .with(Series::new(
                "start, goal",
                vec![(task.start[u], task.start[v]), (task.goal[u], task.goal[v])],
                Style::Points,
                2,
            ));
        fig.equal_aspect = true;
        fig.legend = Legend::LowerLeft;
        let file = format!("p1_fig7_{tag}_path_{axes}.svg");
        fig.write_svg(&out.join(&file))?;
        figures.push(file);
    }

    // Fig. 8: platform clearance along both paths, sampled every millimetre.
    let step = if quick { 0.005 } else { 0.001 };
    let clearance = |p: &Vector3<f64>| platform_clearance(&collider, &pose(p));
    let raw_clear = along(&raw.waypoints, step, clearance);
    let short_clear = along(&path.waypoints, step, clearance);
    let min_of = |s: &[(f64, f64)]| s.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let (raw_min, short_min) = (min_of(&raw_clear), min_of(&short_clear));
    Figure::new(
        format!("{scenario}: platform–obstacle distance along the path ([P1] Fig. 8)"),
        "arc length (m)",
        "distance (m)",
    )
    .with(Series::new("raw path", raw_clear, Style::Line, 0))
    .with(Series::new(
        "after shortcutting",
        short_clear,
        Style::Line,
        3,
    ))
    .with_hline(x_lower, "x_lower")
    .with_hline(x_upper, "x_upper")
    .write_svg(&out.join(format!("p1_fig8_{tag}_platform_distance.svg")))?;
    figures.push(format!("p1_fig8_{tag}_platform_distance.svg"));

    claims.push(
        Claim::new(
            scenario,
            &format!("{tag}_points"),
            "Post-processing reduces the path's points",
            "32 → 7 points",
            format!("{} → {} points", raw.len(), path.len()),
            Verdict::NotReproducible,
        )
        .informational()
        .note(
            "[P1] gives neither the step, the sampling radius nor the seed; ours are the fixture's",
        ),
    );
    claims.push(Claim::new(
        scenario,
        &format!("{tag}_platform_clear"),
        "The platform stays clear of the band's lower limit all along (sampled every mm)",
        "holds (Fig. 8)",
        format!("least distance {short_min:.4} m (raw path {raw_min:.4} m), x_lower = {x_lower} m"),
        Verdict::from_bool(short_min >= x_lower - 1e-9 && raw_min >= x_lower - 1e-9),
    ));
    let engages = raw_min < x_upper;
    claims.push(Claim::new(
        scenario,
        &format!("{tag}_band_engages"),
        "The path comes into the safe band [x_lower, x_upper] near the obstacle",
        "hugs the band (Fig. 8)",
        format!("least raw-path distance {raw_min:.4} m vs x_upper = {x_upper} m"),
        Verdict::from_bool(engages),
    ).informational().note(if tag == "paper" { "SPEC 6: as printed the straight start-goal segment stays >= 0.27 m away, so the band cannot engage" } else { "" }));

    // Fig. 10 (initial anchors): each cable's distance along the discretised path.
    let points: Vec<Vector3<f64>> = path.discretise(reconfig.segment_length).waypoints;
    let poses: Vec<Pose> = points.iter().map(pose).collect();
    let initial: Vec<Vec<f64>> = (0..robot.cables.len())
        .map(|i| {
            poses
                .iter()
                .map(|p| cable_distance(&collider, robot, i, p))
                .collect()
        })
        .collect();
    let breaking: Vec<usize> = (0..robot.cables.len())
        .filter(|&i| initial[i].iter().any(|d| *d < d_min))
        .collect();
    let names: Vec<String> = breaking
        .iter()
        .map(|i| format!("cable {}", i + 1))
        .collect();
    claims.push(Claim::new(
        scenario,
        &format!("{tag}_initial_anchors_break"),
        "With the initial anchors some cables come closer than D_min to the obstacle on the way",
        "cables 1 and 2 (Fig. 10)",
        if names.is_empty() {
            "none".into()
        } else {
            names.join(", ")
        },
        Verdict::from_bool(breaking.contains(&0)),
    ));

    // The walk.
    let context = Context {
        robot,
        collider: &collider,
        load: &scene.load,
        config: &reconfig,
        mode: Mode::Paper,
    };
    let walk = context.walk(&poses);
    let mut fig10 = Figure::new(
        format!("{scenario}: cable–obstacle distance along the path ([P1] Fig. 10)"),
        "path point",
        "distance (m)",
    );
    for (i, d) in initial.iter().enumerate() {
        let pts = d.iter().enumerate().map(|(k, v)| (k as f64, *v)).collect();
        fig10 = fig10.with(Series::new(
            format!("cable {}, initial anchors", i + 1),
            pts,
            Style::Dashed,
            i,
        ));
    }
    if let Ok(w) = &walk {
        for i in 0..robot.cables.len() {
            let pts = w
                .segments
                .iter()
                .map(|s| ((s.index + 1) as f64, s.cable_clearance[i]))
                .collect();
            fig10 = fig10.with(Series::new(
                format!("cable {} swept, after reconfiguration", i + 1),
                pts,
                Style::Line,
                i,
            ));
        }
    }
    fig10 = fig10.with_hline(d_min, "D_min");
    fig10.write_svg(&out.join(format!("p1_fig10_{tag}_cable_distance.svg")))?;
    figures.push(format!("p1_fig10_{tag}_cable_distance.svg"));

    // Fig. 9: anchors and reach boxes, before and after.
    let mut fig9 = Figure::new(
        format!("{scenario}: anchors in the plane z = 0 ([P1] Fig. 9)"),
        "x (m)",
        "y (m)",
    );
    if let Some(reach) = &robot.reach {
        for (i, b) in reach.iter().enumerate() {
            let r = vec![
                (b.min.x, b.min.y),
                (b.max.x, b.min.y),
                (b.max.x, b.max.y),
                (b.min.x, b.max.y),
            ];
            fig9 = fig9.with(Series::new(
                if i == 0 {
                    "reach boxes".to_string()
                } else {
                    String::new()
                },
                r,
                Style::Closed,
                7,
            ));
        }
    }
    let before: Vec<(f64, f64)> = robot
        .cables
        .iter()
        .map(|c| (c.anchor.x, c.anchor.y))
        .collect();
    fig9 = fig9.with(Series::new("initial anchors", before, Style::Points, 0));
    if let Ok(w) = &walk {
        let after: Vec<(f64, f64)> = w.final_anchors.iter().map(|a| (a[0], a[1])).collect();
        fig9 = fig9.with(Series::new(
            "after reconfiguration",
            after,
            Style::Points,
            3,
        ));
    }
    fig9.equal_aspect = true;
    fig9.write_svg(&out.join(format!("p1_fig9_{tag}_anchors.svg")))?;
    figures.push(format!("p1_fig9_{tag}_anchors.svg"));

    let (story, story_text, failure) = match &walk {
        Ok(w) => (
            verify_walk(&scene, &collider, &poses, w),
            format!(
                "{} reconfiguration(s); every cable ≥ D_min on every segment",
                w.reconfigurations
            ),
            serde_json::Value::Null,
        ),
        Err(ReconfigError::Unsolvable(u)) => (
            false,
            u.to_string(),
            serde_json::json!({ "segment": u.segment, "reachable": u.reachable, "violated": u.violated }),
        ),
        Err(e) => return Err(anyhow!("{name}: {e}")),
    };
    let paper_story = Claim::new(
        scenario,
        &format!("{tag}_reconfigured_clear"),
        "After reconfiguring the anchors all four cables stay beyond D_min to the goal",
        "reconfiguration at the 5th point; all cables clear (Figs. 9, 10)",
        story_text.clone(),
        Verdict::from_bool(story),
    );
    claims.push(match tag {
        "paper" => paper_story.informational().note("does not hold as printed (SPEC 6): no anchor in cable 1's box clears the cylinder at the goal"),
        "moved" => paper_story.informational().note("SPEC 6 expects this to hold; the walk's failure is in 'ours', and the cable-1 map shows the platform-only path crossing where no anchor in cable 1's box clears the cylinder (s1_story.json works around it)"),
        _ => paper_story.note("re-verified: every cable sampled 51 times along every segment with the reported anchors"),
    });
    if let (Ok(w), true) = (&walk, tag == "story") {
        let ahead = Context {
            mode: Mode::LookAhead { horizon: 40 },
            ..context
        }
        .walk(&poses);
        let ahead_text = match &ahead {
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
            scenario,
            "story_reconfigurations_by_mode",
            "Looking ahead (beyond [P1]) needs fewer reconfigurations than [P1]'s per-segment choice",
            "(not in [P1])",
            ahead_text,
            Verdict::from_bool(ahead.as_ref().is_ok_and(|a| a.reconfigurations < w.reconfigurations)),
        ).informational());
    }
    if tag == "paper" {
        let at_goal = match &walk {
            Err(ReconfigError::Unsolvable(u)) => u
                .reachable
                .iter()
                .find(|r| {
                    matches!(
                        r.constraint,
                        cdpr_reconfig::Constraint::CableAtPoint { cable: 0, .. }
                    )
                })
                .map(|r| r.best_clearance),
            _ => None,
        };
        claims.push(Claim::new(
            scenario,
            "paper_goal_unreachable_for_cable_1",
            "SPEC 6: at the printed goal no anchor in cable 1's box clears the cylinder; cdpr run says so",
            "(SPEC finding: best −0.10 m)",
            at_goal.map_or("the walk did not fail at the goal".into(), |b| format!("best clearance over cable 1's box {b:.4} m")),
            Verdict::from_bool(at_goal.is_some_and(|b| b < 0.0)),
        ));
    }

    // The cable-1 map: where any anchor in its box keeps cable 1 off the obstacles.
    let n = if quick { 14 } else { 30 };
    let lattice = if quick { 6 } else { 12 };
    let ws = scene.workspace.unwrap_or(cdpr_model::Aabb::new(
        Vector3::zeros(),
        Vector3::repeat(2.0),
    ));
    let (dy, dz) = (
        (ws.max.y - ws.min.y) / n as f64,
        (ws.max.z - ws.min.z) / n as f64,
    );
    let mut cells = Vec::new();
    for a in 0..n {
        for b in 0..n {
            let p = Vector3::new(
                task.goal.x,
                ws.min.y + (a as f64 + 0.5) * dy,
                ws.min.z + (b as f64 + 0.5) * dz,
            );
            let free = clearance(&p) >= x_lower;
            let v = if free {
                best_cable_clearance(&collider, robot, 0, &p, lattice) * 100.0
            } else {
                f64::NAN
            };
            cells.push((p.y, p.z, v.clamp(-15.0, 15.0)));
        }
    }
    write_heat_maps(
        &out.join(format!("p1_{tag}_cable1_map.svg")),
        &format!("{scenario}: cable 1's best clearance over its reach box"),
        &[HeatMap {
            title: format!(
                "platform at x = {:.2} m; blank: platform within x_lower; path in black",
                task.goal.x
            ),
            cells,
            cell: (dy, dz),
            outline: path.waypoints.iter().map(|p| (p.y, p.z)).collect(),
            closed: false,
        }],
        1,
        "y (m)",
        "z (m)",
        "best clearance (cm, clipped to ±15)",
    )?;
    figures.push(format!("p1_{tag}_cable1_map.svg"));

    let tables = serde_json::json!({
        "raw_path": raw.waypoints.iter().map(|p| [p.x, p.y, p.z]).collect::<Vec<_>>(),
        "path": path.waypoints.iter().map(|p| [p.x, p.y, p.z]).collect::<Vec<_>>(),
        "points": points.len(),
        "platform_min_clearance": short_min,
        "initial_cable_min": initial.iter().map(|d| d.iter().copied().fold(f64::INFINITY, f64::min)).collect::<Vec<_>>(),
        "walk_failure": failure,
    });
    Ok(Output {
        claims,
        figures,
        tables,
    })
}

/// Re-checks a successful walk independently: cables sampled along each segment keep
/// `D_min`.
fn verify_walk(scene: &Scene, collider: &Collider, poses: &[Pose], walk: &Walk) -> bool {
    let d_min = scene.reconfig_config().d_min;
    walk.segments.iter().all(|s| {
        let anchors: Vec<Vector3<f64>> = s
            .anchors
            .iter()
            .map(|a| Vector3::new(a[0], a[1], a[2]))
            .collect();
        let Ok(robot) = scene.robot.with_anchors(&anchors) else {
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
            (0..robot.cables.len()).all(|i| cable_distance(collider, &robot, i, &p) >= d_min - 1e-9)
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn s1_claims_follow_the_fixture() {
        let root = crate::tidy::repo_root();
        let out = crate::tidy::scratch_dir("s1");
        let base = run(
            &root.join("fixtures"),
            "s1_reconfigurable.json",
            "moved",
            "S1",
            &out,
            true,
        )
        .unwrap();
        let row = |o: &Output, id: &str| o.claims.iter().find(|c| c.id == id).unwrap().ours.clone();
        assert_eq!(
            row(&base, "moved_initial_anchors_break"),
            "cable 1, cable 2"
        );
        assert!(base.claims.iter().all(|c| !c.fails()), "{:#?}", base.claims);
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
        let relaxed = run(
            &fixtures,
            "s1_reconfigurable.json",
            "moved",
            "S1",
            &out,
            true,
        )
        .unwrap();
        assert_eq!(row(&relaxed, "moved_initial_anchors_break"), "cable 1");
        std::fs::remove_dir_all(&out).ok();
    }
}
