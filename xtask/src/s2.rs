//! S2 — \[P2\] §IV–V on the IPAnema 1 stand-in: the tension polygon (CTFR) with its
//! centroid and twelve centroid lines (Figs. 9, 12), tensions along the α = π/4 chord
//! (Fig. 10), each cable's tension over the CTFR (Fig. 13), pose changes under the load
//! over the CTFR (Fig. 14) and their extremes (Table III).

use crate::claims::{Claim, Verdict};
use crate::figure::{Figure, HeatMap, Series, Style, clip_convex, extent, write_heat_maps};
use crate::reproduce::Output;
use anyhow::{Context, Result, anyhow};
use cdpr_model::StiffnessMeasure;
use cdpr_scene::SceneFile;
use cdpr_tension::polygon::{clip, pairwise_hull, paper_angles};
use cdpr_tension::{Polygon, TensionProblem};
use nalgebra::DVector;
use std::path::Path;

const SCENARIO: &str = "S2 — [P2] IPAnema 1 stand-in";

/// The largest distance between corresponding vertices, or ∞ if the counts differ.
fn vertex_gap(a: &Polygon, b: &Polygon) -> f64 {
    if a.vertices.len() != b.vertices.len() {
        return f64::INFINITY;
    }
    a.vertices
        .iter()
        .zip(&b.vertices)
        .map(|(p, q)| (p[0] - q[0]).hypot(p[1] - q[1]))
        .fold(0.0, f64::max)
}

/// Whether a series sampled in increasing λ rises: every step up to `tol` (no step down by
/// more), and the whole by more than `tol` (a flat series does not rise).
fn rises(series: &[(f64, f64)], tol: f64) -> bool {
    let steps_up = series.windows(2).all(|w| w[1].1 >= w[0].1 - tol);
    let total = match (series.first(), series.last()) {
        (Some(a), Some(b)) => b.1 - a.1,
        _ => 0.0,
    };
    steps_up && total > tol
}

/// One cell of an `n × n` grid over the polygon's bounding box that meets the polygon.
struct Cell {
    /// Its centre: where the figure draws it.
    centre: [f64; 2],
    /// Where its value is taken: the centre when inside, else the centroid of the part
    /// of the cell inside the polygon (inside, the polygon being convex).
    sample: [f64; 2],
    /// Whether the centre lies inside (the claims use these cells only).
    inside: bool,
}

/// The grid's cells that meet the polygon, and the cell size.
fn grid(poly: &Polygon, n: usize) -> (Vec<Cell>, (f64, f64)) {
    let ((x0, x1), (y0, y1)) = extent(poly.vertices.iter().map(|v| (v[0], v[1])));
    let outline: Vec<(f64, f64)> = poly.vertices.iter().map(|v| (v[0], v[1])).collect();
    let (dx, dy) = ((x1 - x0) / n as f64, (y1 - y0) / n as f64);
    let mut cells = Vec::new();
    for i in 0..n {
        for j in 0..n {
            let p = [x0 + (i as f64 + 0.5) * dx, y0 + (j as f64 + 0.5) * dy];
            if poly.contains(p, 0.0) {
                cells.push(Cell {
                    centre: p,
                    sample: p,
                    inside: true,
                });
                continue;
            }
            let (hx, hy) = (dx / 2.0, dy / 2.0);
            let square = [
                (p[0] - hx, p[1] - hy),
                (p[0] + hx, p[1] - hy),
                (p[0] + hx, p[1] + hy),
                (p[0] - hx, p[1] + hy),
            ];
            let part = clip_convex(&square, &outline);
            if part.len() >= 3 {
                let k = part.len() as f64;
                let c = part
                    .iter()
                    .fold((0.0, 0.0), |a, q| (a.0 + q.0 / k, a.1 + q.1 / k));
                cells.push(Cell {
                    centre: p,
                    sample: [c.0, c.1],
                    inside: false,
                });
            }
        }
    }
    (cells, (dx, dy))
}

/// Runs S2 and writes its figures into `out`.
pub fn run(fixtures: &Path, out: &Path, quick: bool, tick: &dyn Fn(&str)) -> Result<Output> {
    let scene = SceneFile::from_file(&fixtures.join("s2_ipanema1.json"))?.scene;
    let robot = &scene.robot;
    let pose = scene
        .default_pose()
        .ok_or_else(|| anyhow!("s2_ipanema1.json names no analysis pose"))?;
    // Each null-space column summing to ≥ 0: the convention of [P2]'s Fig. 13.
    let ns = TensionProblem::at_pose(robot, &pose, &scene.load)?.with_rising_basis();
    let planes = ns.half_planes()?;
    let poly = clip(&planes);
    let poly_pairwise = pairwise_hull(&planes);
    let mut claims = Vec::new();
    let mut figures = Vec::new();
    tick("S2: tension polygon");

    let area = poly.area();
    let nonempty = poly.vertices.len() >= 3 && area > 0.0;
    claims.push(
        Claim::new(
            SCENARIO,
            "s2_ctfr_nonempty",
            "Under [P2]'s pose and load the CTFR is a non-empty convex polygon (Fig. 12)",
            "a polygon (Fig. 12; TCPR-8 geometry)",
            format!(
                "{} vertices, area {:.4e} N² (stand-in geometry)",
                poly.vertices.len(),
                area
            ),
            Verdict::from_bool(nonempty),
        )
        .must_hold(),
    );
    let scale = poly
        .vertices
        .iter()
        .fold(1.0f64, |m, v| m.max(v[0].abs()).max(v[1].abs()));
    let gap = vertex_gap(&poly, &poly_pairwise);
    claims.push(
        Claim::new(
            SCENARIO,
            "s2_pairwise_equals_clip",
            "[P2]'s method (pairwise intersections + Graham scan) gives the same polygon as half-plane clipping",
            "(method of §IV-A)",
            format!(
                "largest vertex gap {gap:.2e} N over {} vertices",
                poly.vertices.len()
            ),
            Verdict::from_bool(gap <= 1e-9 * scale),
        )
        .must_hold(),
    );
    if !nonempty {
        // No polygon: nothing to draw or sample; the report names the failing row.
        return Ok(Output {
            claims,
            figures,
            tables: serde_json::json!({ "polygon": poly.vertices, "area": area }),
        });
    }
    let centroid = poly
        .centroid()
        .ok_or_else(|| anyhow!("the S2 polygon has no centroid"))?;
    // Figs. 9 and 12: the polygon, its centroid and the twelve centroid lines.
    let outline: Vec<(f64, f64)> = poly.vertices.iter().map(|v| (v[0], v[1])).collect();
    let mut fig = Figure::new(
        "S2: tension polygon (CTFR), centroid and centroid lines ([P2] Figs. 9, 12)",
        "λ₁ (N)",
        "λ₂ (N)",
    )
    .with(Series::new("CTFR", outline.clone(), Style::Closed, 0))
    .with(Series::new("vertices", outline.clone(), Style::Points, 0));
    let chords: Vec<_> = paper_angles()
        .iter()
        .filter_map(|&a| poly.chord(centroid, a))
        .collect();
    for (k, c) in chords.iter().enumerate() {
        let label = if k == 0 {
            "centroid lines α = −5π/12 … π/2".to_string()
        } else {
            String::new()
        };
        fig = fig.with(Series::new(
            label,
            vec![(c.start[0], c.start[1]), (c.end[0], c.end[1])],
            Style::Line,
            1,
        ));
    }
    if let Some(c) = poly.chord(centroid, std::f64::consts::FRAC_PI_4) {
        let pts = vec![(c.start[0], c.start[1]), (c.end[0], c.end[1])];
        fig = fig.with(Series::new("α = π/4 (Fig. 10)", pts, Style::Dashed, 2));
    }
    fig = fig.with(Series::new(
        "centroid",
        vec![(centroid[0], centroid[1])],
        Style::Points,
        3,
    ));
    fig.equal_aspect = true;
    fig.legend = crate::figure::Legend::LowerLeft;
    fig.write_svg(&out.join("p2_fig9_ctfr_centroid_lines.svg"))?;
    figures.push("p2_fig9_ctfr_centroid_lines.svg".to_string());
    // Fig. 10: tensions along the α = π/4 chord.
    let chord = poly
        .chord(centroid, std::f64::consts::FRAC_PI_4)
        .ok_or_else(|| anyhow!("no α = π/4 chord"))?;
    let samples = if quick { 41 } else { 201 };
    let mut along: Vec<Vec<(f64, f64)>> = vec![Vec::new(); robot.cable_count()];
    for s in 0..samples {
        let lambda = chord.point(s as f64 / (samples - 1) as f64);
        let t = ns.tensions(&lambda)?;
        for (i, series) in along.iter_mut().enumerate() {
            series.push((lambda[0], t[i]));
        }
    }
    // Tensions along a chord are affine in λ (t = t_p + N·λ): a rising cable's steps are
    // all equal and positive up to rounding, a few ulps of the largest tension (~1e-13 N
    // at kN). 1e-9 of the largest tension (~1e-6 N) is far above that and far below one
    // step of a rising cable (the chord's length × slope / samples).
    let t_scale = along.iter().flatten().fold(1.0f64, |m, p| m.max(p.1.abs()));
    let rising = along.iter().filter(|s| rises(s, 1e-9 * t_scale)).count();
    let mut fig = Figure::new(
        "S2: cable tensions along the α = π/4 centroid line ([P2] Fig. 10)",
        "λ₁ along the chord (N)",
        "tension (N)",
    );
    for (i, s) in along.into_iter().enumerate() {
        fig = fig.with(Series::new(format!("t{}", i + 1), s, Style::Line, i));
    }
    let t_min = robot.cables[0].t_min;
    let t_max = robot.cables[0].t_max;
    fig = fig.with_hline(t_min, "t_min").with_hline(t_max, "t_max");
    fig.write_svg(&out.join("p2_fig10_tensions_along_chord.svg"))?;
    figures.push("p2_fig10_tensions_along_chord.svg".to_string());
    claims.push(
        Claim::new(
            SCENARIO,
            "s2_tensions_rise_along_chord",
            "Along the α = π/4 centroid line every cable's tension rises with λ (Fig. 10, §V-B)",
            "all rise",
            format!(
                "{rising} of {} rise at every one of {} steps",
                robot.cable_count(),
                samples - 1
            ),
            Verdict::from_bool(rising == robot.cable_count()),
        )
        .informational()
        .note("depends on the geometry (stand-in) and on the signs of N's columns (ours: each column sums to ≥ 0)"),
    );
    tick("S2: tension surfaces");

    // Figs. 13 and 14: tensions and pose changes over the CTFR.
    let n = if quick { 24 } else { 60 };
    let (cells, cell) = grid(&poly, n);
    let delta_w = DVector::from_column_slice(&[
        scene.load.force.x,
        scene.load.force.y,
        scene.load.force.z,
        scene.load.moment.x,
        scene.load.moment.y,
        scene.load.moment.z,
    ]);
    struct Sample {
        lambda: [f64; 2],
        t: DVector<f64>,
        ds: DVector<f64>,
        k1: f64,
    }
    let mut grid_samples = Vec::with_capacity(cells.len());
    let mut edge_samples = Vec::new();
    for c in &cells {
        let lambda = &c.sample;
        let t = ns.tensions(lambda)?;
        let k = robot.stiffness(&pose, &t)?;
        let ds = k.pose_change(&delta_w)?;
        let k1 = k.k1.norm();
        let sample = Sample {
            lambda: c.centre,
            t,
            ds,
            k1,
        };
        if c.inside {
            grid_samples.push(sample);
        } else {
            edge_samples.push(sample);
        }
    }
    if grid_samples.is_empty() {
        return Err(anyhow!("no grid cell inside the S2 polygon"));
    }
    // A quantity over the CTFR (inner and edge cells), outlined.
    let over_ctfr = |title: String, value: &dyn Fn(&Sample) -> f64| HeatMap {
        title,
        cells: grid_samples
            .iter()
            .chain(&edge_samples)
            .map(|s| (s.lambda[0], s.lambda[1], value(s)))
            .collect(),
        cell,
        outline: outline.clone(),
        closed: true,
    };
    let tension_maps: Vec<HeatMap> = (0..robot.cable_count())
        .map(|i| over_ctfr(format!("cable {} tension", i + 1), &|s| s.t[i]))
        .collect();
    write_heat_maps(
        &out.join("p2_fig13_tension_surfaces.svg"),
        "S2: each cable's tension over the CTFR, outlined in black ([P2] Fig. 13)",
        &tension_maps,
        4,
        "λ₁ (N)",
        "λ₂ (N)",
        "tension (N)",
    )?;
    figures.push("p2_fig13_tension_surfaces.svg".to_string());
    tick("S2: pose-change surfaces");

    let names = ["δx", "δy", "δz", "δθx", "δθy", "δθz"];
    let units = ["mm", "mm", "mm", "mrad", "mrad", "mrad"];
    let pose_maps: Vec<HeatMap> = (0..6)
        .map(|c| {
            let title = format!("{} under the load ({})", names[c], units[c]);
            over_ctfr(title, &|s| s.ds[c] * 1e3)
        })
        .collect();
    write_heat_maps(
        &out.join("p2_fig14_pose_change_surfaces.svg"),
        "S2: pose change δS = K⁻¹·δw under [P2]'s load over the CTFR, outlined in black ([P2] Fig. 14)",
        &pose_maps,
        3,
        "λ₁ (N)",
        "λ₂ (N)",
        "mm or mrad",
    )?;
    figures.push("p2_fig14_pose_change_surfaces.svg".to_string());

    // Table III: extremes of each pose component over the CTFR.
    let mut table = Vec::new();
    let mut varies = true;
    for c in 0..6 {
        let (mut lo, mut hi) = (&grid_samples[0], &grid_samples[0]);
        for s in &grid_samples {
            if s.ds[c] < lo.ds[c] {
                lo = s;
            }
            if s.ds[c] > hi.ds[c] {
                hi = s;
            }
        }
        varies &= (hi.ds[c] - lo.ds[c]).abs() > 1e-6 * hi.ds[c].abs().max(lo.ds[c].abs());
        table.push(serde_json::json!({
            "component": names[c],
            "unit": units[c],
            "min": lo.ds[c] * 1e3,
            "min_at_lambda": lo.lambda,
            "max": hi.ds[c] * 1e3,
            "max_at_lambda": hi.lambda,
        }));
    }
    let fmt_row = |r: &serde_json::Value| {
        format!(
            "{} {:.4}…{:.4} {}",
            r["component"].as_str().unwrap_or(""),
            r["min"].as_f64().unwrap_or(f64::NAN),
            r["max"].as_f64().unwrap_or(f64::NAN),
            r["unit"].as_str().unwrap_or("")
        )
    };
    claims.push(
        Claim::new(
            SCENARIO,
            "s2_table3_pose_change_extremes",
            "Table III: the minimum and maximum pose changes across the CTFR",
            "TCPR-8 values (Table III)",
            table.iter().map(fmt_row).collect::<Vec<_>>().join("; "),
            Verdict::NotReproducible,
        )
        .informational()
        .note("TCPR-8's dimensions (Table I) and cable properties (Table II) are not in the text; ours are the IPAnema 1 stand-in with EA = 1e5 N and δw = [P2]'s load"),
    );
    claims.push(
        Claim::new(
            SCENARIO,
            "s2_pose_change_varies",
            "The pose change under a fixed load varies across the CTFR: tensions control stiffness (Fig. 14)",
            "varies (Fig. 14)",
            format!("every component varies: {varies}"),
            Verdict::from_bool(varies),
        )
        .must_hold(),
    );
    let (k1_lo, k1_hi) = grid_samples
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), s| {
            (a.min(s.k1), b.max(s.k1))
        });
    claims.push(
        Claim::new(
            SCENARIO,
            "s2_k1_controllable",
            "K₁ changes with the tensions across the CTFR (§III); K₂ = Σ k_i·u_i·u_iᵀ never sees t, so its constancy is a unit test, not a row",
            "K₁ controllable",
            format!(
                "‖K₁‖_F {k1_lo:.2}…{k1_hi:.2} ({} samples)",
                grid_samples.len()
            ),
            Verdict::from_bool(k1_hi - k1_lo > 1e-3 * k1_hi),
        )
        .must_hold(),
    );
    // Larger tensions, smaller deflection: compare the extremes of ‖δp‖.
    let deflection = |s: &Sample| s.ds.fixed_rows::<3>(0).norm();
    let stiffest = grid_samples
        .iter()
        .min_by(|a, b| deflection(a).total_cmp(&deflection(b)))
        .context("samples")?;
    let softest = grid_samples
        .iter()
        .max_by(|a, b| deflection(a).total_cmp(&deflection(b)))
        .context("samples")?;
    claims.push(
        Claim::new(
            SCENARIO,
            "s2_tension_stiffens",
            "Raising the tensions stiffens the platform: the smallest deflection comes with more total tension than the largest",
            "stiffness grows with tension (§V-B)",
            format!(
                "‖δp‖ {:.4} mm at Σt = {:.0} N; {:.4} mm at Σt = {:.0} N",
                deflection(stiffest) * 1e3,
                stiffest.t.sum(),
                deflection(softest) * 1e3,
                softest.t.sum()
            ),
            Verdict::from_bool(stiffest.t.sum() > softest.t.sum()),
        )
        .informational(),
    );
    let k_measure = robot
        .stiffness(&pose, &ns.tensions(&centroid)?)?
        .measure(StiffnessMeasure::Frobenius);
    let tables = serde_json::json!({
        "polygon": poly.vertices,
        "centroid": centroid,
        "area": area,
        "table_iii": table,
        "k_frobenius_at_centroid": k_measure,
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

    fn scratch(name: &str) -> std::path::PathBuf {
        crate::tidy::scratch_dir(&format!("s2-{name}"))
    }

    fn ours(claims: &[Claim], id: &str) -> String {
        claims.iter().find(|c| c.id == id).unwrap().ours.clone()
    }

    #[test]
    fn claims_are_computed_from_the_fixture() {
        let root = crate::tidy::repo_root();
        let out = scratch("out");
        let base = run(&root.join("fixtures"), &out, true, &|_| {}).unwrap();
        assert!(base.claims.iter().all(|c| !c.fails()), "{:#?}", base.claims);
        // Every figure is a complete SVG with its axis labels.
        for f in &base.figures {
            let svg = std::fs::read_to_string(out.join(f)).unwrap();
            assert!(
                svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
                "{f}"
            );
            assert!(
                svg.contains("λ₁") && svg.contains("(N)"),
                "{f} lacks its axis labels"
            );
        }
        // A lighter load changes the polygon, and so the rows.
        let fixtures = scratch("fixtures");
        let text = std::fs::read_to_string(root.join("fixtures/s2_ipanema1.json")).unwrap();
        let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
        v["load"]["force"] = serde_json::json!([100.0, 100.0, 100.0]);
        std::fs::write(fixtures.join("s2_ipanema1.json"), v.to_string()).unwrap();
        let lighter = run(&fixtures, &out, true, &|_| {}).unwrap();
        for id in [
            "s2_ctfr_nonempty",
            "s2_k1_controllable",
            "s2_table3_pose_change_extremes",
        ] {
            assert_ne!(
                ours(&base.claims, id),
                ours(&lighter.claims, id),
                "{id} did not change"
            );
        }
        // Ten times the load: no polygon. The run reports the must-hold row that fails
        // (and so fails the reproduction) instead of drawing a polygon or erroring out.
        v["load"]["force"] = serde_json::json!([3000.0, 3000.0, 3000.0]);
        std::fs::write(fixtures.join("s2_ipanema1.json"), v.to_string()).unwrap();
        let heavy = run(&fixtures, &out, true, &|_| {}).unwrap();
        let row = heavy
            .claims
            .iter()
            .find(|c| c.id == "s2_ctfr_nonempty")
            .unwrap();
        assert_eq!(row.holds, Verdict::DoesNotHold, "{row:#?}");
        assert!(row.must_hold && row.fails(), "{row:#?}");
        assert!(heavy.figures.is_empty(), "{:?}", heavy.figures);
        let failed: Vec<&str> = heavy
            .claims
            .iter()
            .filter(|c| c.fails())
            .map(|c| c.id.as_str())
            .collect();
        assert_eq!(failed, ["s2_ctfr_nonempty"]);
        std::fs::remove_dir_all(&out).ok();
        std::fs::remove_dir_all(&fixtures).ok();
    }

    #[test]
    fn the_must_hold_rows_are_marked() {
        let root = crate::tidy::repo_root();
        let out = scratch("marked");
        let base = run(&root.join("fixtures"), &out, true, &|_| {}).unwrap();
        let must: Vec<&str> = base
            .claims
            .iter()
            .filter(|c| c.must_hold)
            .map(|c| c.id.as_str())
            .collect();
        assert_eq!(
            must,
            [
                "s2_ctfr_nonempty",
                "s2_pairwise_equals_clip",
                "s2_pose_change_varies",
                "s2_k1_controllable"
            ]
        );
        std::fs::remove_dir_all(&out).ok();
    }

    #[test]
    fn rising_means_every_step() {
        let tol = 1e-9;
        let up: Vec<(f64, f64)> = (0..5).map(|k| (k as f64, 10.0 + k as f64)).collect();
        assert!(rises(&up, tol));
        // Last above first, but a step down on the way: does not rise.
        let dip = [(0.0, 1.0), (1.0, 3.0), (2.0, 2.0), (3.0, 4.0)];
        assert!(!rises(&dip, tol));
        // Flat within the tolerance: does not rise; rounding noise below it is no dip.
        assert!(!rises(&[(0.0, 5.0), (1.0, 5.0), (2.0, 5.0)], tol));
        assert!(rises(
            &[(0.0, 1.0), (1.0, 2.0), (2.0, 2.0 - 1e-12), (3.0, 3.0)],
            tol
        ));
        assert!(!rises(&[], tol) && !rises(&[(0.0, 1.0)], tol));
    }
}
