//! S3 — the cylinder blocking the straight line (issue 5; beyond the papers): the raw,
//! greedy-shortcut and taut paths around it in the plane x = 1, and the claim that pulling
//! taut reaches the shortest path.
//!
//! The shortest path is computed here independently of the planner and of any closed
//! form: the band's edge in the plane x = 1 — where the platform box's exact distance to
//! the cylinder is `x_lower` — is found by bisection along rays from the cylinder's axis
//! (the set of platform positions closer than `x_lower` to a convex obstacle is convex, so
//! each ray crosses its edge once), and the shortest path from start to goal around a
//! convex set is the shorter chain between them of the convex hull of the set and the two
//! points (Graham's scan).

use crate::claims::{Claim, Comparison, Value};
use crate::figure::{Figure, Legend, Series, Style, projected};
use crate::measure::{along, least, platform_clearance};
use crate::reproduce::Output;
use anyhow::{Result, anyhow};
use cdpr_collide::Collider;
use cdpr_model::{Obstacle, Pose};
use cdpr_plan::{Path, plan_scene};
use cdpr_scene::SceneFile;
use cdpr_tension::polygon::graham_scan;
use nalgebra::Vector3;
use std::path::Path as FsPath;

const SCENARIO: &str = "S3 — pulling paths taut (issue 5, beyond [P1])";

/// Points of the band's edge in the plane `x = x0`: for `n` directions about the point
/// `(y, z) = centre`, the distance `r` along the ray at which the platform's clearance
/// is `x_lower`, by bisection to 10⁻¹⁰ m.
///
/// # Errors
/// A pose the collision layer cannot place.
fn band_edge(
    collider: &Collider,
    x0: f64,
    centre: (f64, f64),
    x_lower: f64,
    n: usize,
) -> Result<Vec<(f64, f64)>, cdpr_collide::CollideError> {
    let clearance =
        |y: f64, z: f64| platform_clearance(collider, &Pose::from_position(Vector3::new(x0, y, z)));
    (0..n)
        .map(|k| {
            let t = k as f64 * std::f64::consts::TAU / n as f64;
            let (c, s) = (t.cos(), t.sin());
            let (mut lo, mut hi) = (0.0, 1.0);
            while hi - lo > 1e-10 {
                let mid = 0.5 * (lo + hi);
                if clearance(centre.0 + mid * c, centre.1 + mid * s)? < x_lower {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            Ok((centre.0 + hi * c, centre.1 + hi * s))
        })
        .collect()
}

/// The length of the shorter chain from `a` to `b` along the convex hull of `edge`, `a`
/// and `b`; `None` if either is not a hull vertex (then the hull chain is not the path).
fn hull_path_length(edge: &[(f64, f64)], a: (f64, f64), b: (f64, f64)) -> Option<f64> {
    let mut pts: Vec<[f64; 2]> = edge.iter().map(|p| [p.0, p.1]).collect();
    pts.push([a.0, a.1]);
    pts.push([b.0, b.1]);
    let hull = graham_scan(pts);
    let find = |p: (f64, f64)| hull.iter().position(|q| q[0] == p.0 && q[1] == p.1);
    let (i, j) = (find(a)?, find(b)?);
    let n = hull.len();
    let chain = |from: usize, to: usize| {
        let mut len = 0.0;
        let mut k = from;
        while k != to {
            let next = (k + 1) % n;
            len += (hull[next][0] - hull[k][0]).hypot(hull[next][1] - hull[k][1]);
            k = next;
        }
        len
    };
    Some(chain(i, j).min(chain(j, i)))
}

/// Runs S3 from `fixtures/s3_blocked.json`.
pub fn run(fixtures: &FsPath, out: &FsPath, quick: bool) -> Result<Output> {
    let file = SceneFile::from_file(&fixtures.join("s3_blocked.json"))?;
    let scene = &file.scene;
    let task = scene
        .task
        .as_ref()
        .ok_or_else(|| anyhow!("s3_blocked.json: no task"))?;
    let config = file.planner_settings();
    let x_lower = file.clearances().platform;
    let Some(Obstacle::Cylinder(cyl)) = scene.obstacles.first() else {
        return Err(anyhow!(
            "s3_blocked.json: the first obstacle is not the cylinder"
        ));
    };
    let collider = Collider::from_scene(scene)?;
    let report = plan_scene(scene, &config)?;
    let (Some(raw), Some(taut)) = (report.raw_path.clone(), report.path.clone()) else {
        return Err(anyhow!("S3: no path ({})", report.status.name()));
    };
    let checker = cdpr_plan::CdprChecker::from_scene(scene, x_lower)?;
    let greedy = raw.shortcut(&checker);

    // The shortest path, in the plane of the start and goal (x = 1), across the axis.
    let x0 = task.start.x;
    let centre = (cyl.a.y, cyl.a.z);
    let samples = if quick { 1024 } else { 8192 };
    let edge = band_edge(&collider, x0, centre, x_lower, samples)?;
    let (s, g) = ((task.start.y, task.start.z), (task.goal.y, task.goal.z));
    let shortest = hull_path_length(&edge, s, g)
        .ok_or_else(|| anyhow!("S3: start or goal inside the band edge's hull"))?;

    let mut figures = Vec::new();
    let circle: Vec<(f64, f64)> = (0..144)
        .map(|k| {
            let t = k as f64 * std::f64::consts::TAU / 144.0;
            (
                centre.0 + cyl.radius * t.cos(),
                centre.1 + cyl.radius * t.sin(),
            )
        })
        .collect();
    let mut fig = Figure::new(
        "S3: paths around the cylinder, plane x = 1 (y–z)",
        "y (m)",
        "z (m, depth below the anchors)",
    )
    .with(Series::new("cylinder", circle, Style::Closed, 7))
    .with(Series::new(
        format!("band edge (clearance x_lower = {x_lower} m)"),
        edge.iter()
            .step_by((samples / 256).max(1))
            .copied()
            .collect(),
        Style::Dashed,
        8,
    ))
    .with(Series::new(
        format!("raw path, {:.3} m", raw.length()),
        yz(&raw),
        Style::Line,
        0,
    ))
    .with(Series::new(
        format!("greedy shortcut [P1], {:.3} m", greedy.length()),
        yz(&greedy),
        Style::Line,
        3,
    ))
    .with(Series::new(
        format!("pulled taut, {:.4} m", taut.length()),
        yz(&taut),
        Style::Line,
        2,
    ))
    .with(Series::new("start, goal", vec![s, g], Style::Points, 4));
    fig.equal_aspect = true;
    fig.legend = Legend::UpperLeft;
    fig.write_svg(&out.join("s3_paths_yz.svg"))?;
    figures.push("s3_paths_yz.svg".to_string());

    let step = if quick { 0.005 } else { 0.001 };
    let orientation = task.start_pose().euler;
    let clearance = |p: &Vector3<f64>| platform_clearance(&collider, &Pose::new(*p, orientation));
    let greedy_clear = along(&greedy.waypoints, step, clearance)?;
    let taut_clear = along(&taut.waypoints, step, clearance)?;
    let taut_least = least(&taut_clear);
    Figure::new(
        "S3: platform–cylinder distance along the paths",
        "arc length (m)",
        "distance (m)",
    )
    .with(Series::new(
        "greedy shortcut [P1]",
        greedy_clear,
        Style::Line,
        3,
    ))
    .with(Series::new("pulled taut", taut_clear, Style::Line, 2))
    .with_hline(x_lower, "x_lower")
    .with_hline(config.band[1], "x_upper")
    .write_svg(&out.join("s3_clearance.svg"))?;
    figures.push("s3_clearance.svg".to_string());

    let excess = |l: f64| 100.0 * (l / shortest - 1.0);
    // Ours against the shortest path computed from the collision layer alone (no paper
    // number: [P1] stops at the greedy shortcut), to 0.1 %.
    let claims = vec![
        Claim::compared(
            SCENARIO,
            "s3_taut_is_shortest",
            "Pulled taut, the path is the shortest one around the band's edge (to 0.1 %)",
            "— ([P1] stops at the greedy shortcut); reference: the band edge's convex-hull path",
            Value::Number(shortest),
            format!(
                "{:.4} m vs {shortest:.4} m ({samples}-point band edge, convex hull): {:+.3} %",
                taut.length(),
                excess(taut.length())
            ),
            Value::Number(taut.length()),
            Comparison::Within(0.001),
        )
        .note(format!(
            "planner.shortcut = {}; the shortest path is computed from the collision layer alone",
            config.shortcut.name()
        )),
        Claim::compared(
            SCENARIO,
            "s3_greedy_excess",
            "[P1]'s greedy shortcut of the same raw path, against the shortest",
            "no number in the paper for S3 (a scene beyond [P1])",
            Value::no_number(),
            format!(
                "{} → {} points, {:.4} m: {:+.1} % over the shortest",
                raw.len(),
                greedy.len(),
                greedy.length(),
                excess(greedy.length())
            ),
            Value::Number(excess(greedy.length())),
            Comparison::NoNumber,
        ),
    ];
    let tables = serde_json::json!({
        "shortest": shortest,
        "raw": raw.length(),
        "greedy": greedy.length(),
        "taut": taut.length(),
        "taut_least_clearance": taut_least,
        "band_edge_samples": samples,
    });
    Ok(Output {
        claims,
        figures,
        tables,
    })
}

/// The path in the y–z plane.
fn yz(path: &Path) -> Vec<(f64, f64)> {
    projected(path, 1, 2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_taut_claim_follows_the_fixture() {
        let scratch = |name: &str| crate::tidy::scratch_dir(&format!("s3-{name}"));
        let root = crate::tidy::repo_root();
        let out = scratch("out");
        let base = run(&root.join("fixtures"), &out, true).unwrap();
        assert!(base.claims.iter().all(|c| !c.fails()), "{:#?}", base.claims);
        for f in &base.figures {
            let svg = std::fs::read_to_string(out.join(f)).unwrap();
            assert!(svg.starts_with("<svg") && svg.contains("(m)"), "{f}");
        }
        // The taut path keeps x_lower (the planner's validity check enforces it, so this
        // is a test, not a report row).
        let scene = SceneFile::from_file(&root.join("fixtures/s3_blocked.json")).unwrap();
        let least = base.tables["taut_least_clearance"].as_f64().unwrap();
        assert!(least >= scene.clearances().platform - 1e-9, "{least}");
        // With [P1]'s greedy shortcut the path is not the shortest: the row fails.
        let fixtures = scratch("fixtures");
        let text = std::fs::read_to_string(root.join("fixtures/s3_blocked.json")).unwrap();
        let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
        v["planner"]["shortcut"] = serde_json::json!("greedy");
        std::fs::write(fixtures.join("s3_blocked.json"), v.to_string()).unwrap();
        let greedy = run(&fixtures, &out, true).unwrap();
        let row = greedy
            .claims
            .iter()
            .find(|c| c.id == "s3_taut_is_shortest")
            .unwrap();
        assert!(row.fails(), "{row:#?}");
    }

    #[test]
    fn the_hull_path_round_a_square_takes_the_shorter_side() {
        // The unit square's corners, a point left of it and one right and lower: round
        // the bottom (via (0, 0) and (1, 0)) is shorter than round the top.
        let square = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];
        let (a, b) = ((-0.5, 0.5), (1.5, 0.2));
        let below = (0.5f64.hypot(0.5)) + 1.0 + (0.5f64.hypot(0.2));
        let above = (0.5f64.hypot(0.5)) + 1.0 + (0.5f64.hypot(0.8));
        let got = hull_path_length(&square, a, b).unwrap();
        assert!((got - below.min(above)).abs() < 1e-12, "{got}");
        // A point inside the hull is not a vertex of it.
        assert!(hull_path_length(&square, (0.5, 0.5), b).is_none());
    }
}
