//! S1's figures: the path among the obstacles (\[P1\] Fig. 7), the platform's clearance
//! along it (Fig. 8), each cable's distance along it (Fig. 10), the anchors and their
//! reach boxes (Fig. 9), and the map of where cable 1 can be kept off the obstacles.

use super::Run;
use crate::figure::{Figure, HeatMap, Legend, Series, Style, projected, write_heat_maps};
use crate::measure::cable_distance;
use anyhow::Result;
use cdpr_collide::{Collider, ObstacleShape};
use cdpr_model::{Pose, Robot};
use cdpr_reconfig::reach::lattice;
use nalgebra::Vector3;
use std::path::Path as FsPath;

/// Writes every figure of `run` into `out`; their file names, in order.
pub(super) fn write(run: &Run<'_>, out: &FsPath, quick: bool) -> Result<Vec<String>> {
    let mut figures = path_projections(run, out)?;
    figures.push(platform_distance(run, out)?);
    figures.push(cable_distances(run, out)?);
    figures.push(anchors(run, out)?);
    figures.push(cable_1_map(run, out, quick)?);
    Ok(figures)
}

/// The outline of `obstacle` projected on the plane of the world axes `(u, v)`.
fn outline(obstacle: &ObstacleShape, u: usize, v: usize) -> Vec<(f64, f64)> {
    let axis = |k: usize| Vector3::ith(k, 1.0);
    obstacle
        .projected_outline(&axis(u), &axis(v), 72)
        .into_iter()
        .map(|p| (p[0], p[1]))
        .collect()
}

/// Fig. 7: the path and the obstacles in the x–z and y–z projections.
fn path_projections(run: &Run<'_>, out: &FsPath) -> Result<Vec<String>> {
    let mut files = Vec::new();
    for (u, v, axes) in [(0usize, 2usize, "xz"), (1, 2, "yz")] {
        let names = ["x (m)", "y (m)", "z (m, depth below the anchors)"];
        let mut fig = Figure::new(
            format!(
                "{}: planned path, {} projection ([P1] Fig. 7)",
                run.scenario, axes
            ),
            names[u],
            names[v],
        );
        for (k, o) in run.collider.obstacles.obstacles().iter().enumerate() {
            let label = if k == 0 {
                format!("obstacle ({})", o.kind())
            } else {
                String::new()
            };
            fig = fig.with(Series::new(label, outline(o, u, v), Style::Closed, 7));
        }
        fig = fig
            .with(Series::new(
                format!("raw path ({} points)", run.raw.len()),
                projected(&run.raw, u, v),
                Style::Line,
                0,
            ))
            .with(Series::new(
                format!("after shortcutting ({} points)", run.path.len()),
                projected(&run.path, u, v),
                Style::Line,
                3,
            ))
            .with(Series::new(
                "start, goal",
                vec![(run.start[u], run.start[v]), (run.goal[u], run.goal[v])],
                Style::Points,
                2,
            ));
        fig.equal_aspect = true;
        fig.legend = Legend::LowerLeft;
        let file = format!("p1_fig7_{}_path_{axes}.svg", run.tag);
        fig.write_svg(&out.join(&file))?;
        files.push(file);
    }
    Ok(files)
}

/// Fig. 8: the platform's clearance along both paths, with the band.
fn platform_distance(run: &Run<'_>, out: &FsPath) -> Result<String> {
    let file = format!("p1_fig8_{}_platform_distance.svg", run.tag);
    Figure::new(
        format!(
            "{}: platform–obstacle distance along the path ([P1] Fig. 8)",
            run.scenario
        ),
        "arc length (m)",
        "distance (m)",
    )
    .with(Series::new(
        "raw path",
        run.raw_clear.clone(),
        Style::Line,
        0,
    ))
    .with(Series::new(
        "after shortcutting",
        run.short_clear.clone(),
        Style::Line,
        3,
    ))
    .with_hline(run.x_lower, "x_lower")
    .with_hline(run.x_upper, "x_upper")
    .write_svg(&out.join(&file))?;
    Ok(file)
}

/// Fig. 10: each cable's distance along the discretised path, with the initial anchors
/// and (when the walk succeeds) swept with the reconfigured ones.
fn cable_distances(run: &Run<'_>, out: &FsPath) -> Result<String> {
    let mut fig = Figure::new(
        format!(
            "{}: cable–obstacle distance along the path ([P1] Fig. 10)",
            run.scenario
        ),
        "path point",
        "distance (m)",
    );
    for (i, d) in run.initial.iter().enumerate() {
        let pts = d.iter().enumerate().map(|(k, v)| (k as f64, *v)).collect();
        fig = fig.with(Series::new(
            format!("cable {}, initial anchors", i + 1),
            pts,
            Style::Dashed,
            i,
        ));
    }
    if let Ok(w) = &run.walk {
        for i in 0..run.scene.robot.cables.len() {
            let pts = w
                .segments
                .iter()
                .map(|s| ((s.index + 1) as f64, s.cable_clearance[i]))
                .collect();
            fig = fig.with(Series::new(
                format!("cable {} swept, after reconfiguration", i + 1),
                pts,
                Style::Line,
                i,
            ));
        }
    }
    let file = format!("p1_fig10_{}_cable_distance.svg", run.tag);
    fig.with_hline(run.d_min, "D_min")
        .write_svg(&out.join(&file))?;
    Ok(file)
}

/// Fig. 9: the anchors and their reach boxes, before and after the walk.
fn anchors(run: &Run<'_>, out: &FsPath) -> Result<String> {
    let robot = &run.scene.robot;
    let mut fig = Figure::new(
        format!("{}: anchors in the plane z = 0 ([P1] Fig. 9)", run.scenario),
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
            fig = fig.with(Series::new(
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
    let before: Vec<(f64, f64)> = robot.anchors().iter().map(|a| (a.x, a.y)).collect();
    fig = fig.with(Series::new("initial anchors", before, Style::Points, 0));
    if let Ok(w) = &run.walk {
        let after: Vec<(f64, f64)> = w.final_anchors.iter().map(|a| (a[0], a[1])).collect();
        fig = fig.with(Series::new(
            "after reconfiguration",
            after,
            Style::Points,
            3,
        ));
    }
    fig.equal_aspect = true;
    let file = format!("p1_fig9_{}_anchors.svg", run.tag);
    fig.write_svg(&out.join(&file))?;
    Ok(file)
}

/// The best static clearance of cable `i` over the `n`-per-axis [`lattice`] of its reach
/// box, with the platform at `p`.
fn best_cable_clearance(
    collider: &Collider,
    robot: &Robot,
    i: usize,
    p: &Vector3<f64>,
    n: usize,
) -> Result<f64, cdpr_collide::CollideError> {
    let Some(reach) = robot.reach.as_ref().map(|r| r[i]) else {
        return cable_distance(collider, robot, i, &Pose::from_position(*p));
    };
    let (pose, cable) = (Pose::from_position(*p), robot.cables[i]);
    let rotation = pose.rotation();
    let mut best = f64::NEG_INFINITY;
    for anchor in lattice(&reach, n) {
        let span = cable.with_anchor(anchor).span(&pose.position, &rotation);
        let body = cdpr_collide::cable::span_body(i, &span)?;
        let d = collider
            .obstacles
            .nearest(&body)
            .map_or(f64::INFINITY, |near| near.distance());
        best = best.max(d);
    }
    Ok(best)
}

/// The cable-1 map: in the plane of the goal's x, where any anchor in cable 1's box keeps
/// it off the obstacles, with the path over it.
fn cable_1_map(run: &Run<'_>, out: &FsPath, quick: bool) -> Result<String> {
    let n = if quick { 14 } else { 30 };
    let grid = if quick { 6 } else { 12 };
    let ws = run.scene.workspace.unwrap_or(cdpr_model::Aabb::new(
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
                run.goal.x,
                ws.min.y + (a as f64 + 0.5) * dy,
                ws.min.z + (b as f64 + 0.5) * dz,
            );
            let free = run.clearance(&p)? >= run.x_lower;
            let v = if free {
                best_cable_clearance(&run.collider, &run.scene.robot, 0, &p, grid)? * 100.0
            } else {
                f64::NAN
            };
            cells.push((p.y, p.z, v.clamp(-15.0, 15.0)));
        }
    }
    let file = format!("p1_{}_cable1_map.svg", run.tag);
    write_heat_maps(
        &out.join(&file),
        &format!(
            "{}: cable 1's best clearance over its reach box",
            run.scenario
        ),
        &[HeatMap {
            title: format!(
                "platform at x = {:.2} m; blank: platform within x_lower; path in black",
                run.goal.x
            ),
            cells,
            cell: (dy, dz),
            outline: run.path.waypoints.iter().map(|p| (p.y, p.z)).collect(),
            closed: false,
        }],
        1,
        "y (m)",
        "z (m)",
        "best clearance (cm, clipped to ±15)",
    )?;
    Ok(file)
}
