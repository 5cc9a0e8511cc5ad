//! The workspace section (issue 14): the static workspace's volume of the IPAnema 1
//! stand-in (`s2_ipanema1.json`, fixed anchors) and of the S1 robot (`s1_story.json`)
//! and the rails scene (`s5_rails.json`), with the initial anchors and as the
//! reconfigurable union (some anchors in the reach boxes make the pose feasible), as
//! informational rows — neither paper gives a workspace volume — and one figure of the
//! feasible share of each depth layer.

use crate::claims::{Claim, Comparison, Value};
use crate::figure::{Figure, Series, Style};
use crate::reproduce::Output;
use anyhow::{Result, anyhow};
use cdpr_model::budget::Budget;
use cdpr_scene::SceneFile;
use cdpr_workspace::{
    MapResult, PositionGrid, ReconfigurableWorkspace, SearchSettings, StaticFeasibility,
};
use nalgebra::Vector3;
use std::path::Path;

const SCENARIO: &str =
    "Workspace — static and reconfigurable volumes (issue 14, beyond the papers)";

/// The grid of a scene's `workspace` box: `n` cells per metre of its largest side, at
/// least 2 along each axis, zero orientation.
fn grid_of(file: &SceneFile, per_metre: f64) -> Result<PositionGrid> {
    let ws = file
        .scene
        .workspace
        .ok_or_else(|| anyhow!("the scene has no workspace box"))?;
    let cells = [0, 1, 2].map(|a| (((ws.max[a] - ws.min[a]) * per_metre).ceil() as usize).max(2));
    Ok(PositionGrid::new(ws.min, ws.max, cells, Vector3::zeros())?)
}

/// The feasible share of each z layer of the grid, as `(z, share)`.
fn layers(grid: &PositionGrid, map: &MapResult) -> Vec<(f64, f64)> {
    let [nx, ny, nz] = grid.cells;
    let h = grid.spacing();
    (0..nz)
        .map(|k| {
            let layer = &map.verdicts[nx * ny * k..nx * ny * (k + 1)];
            let share = layer.iter().filter(|v| v.feasible).count() as f64 / layer.len() as f64;
            (grid.min.z + (k as f64 + 0.5) * h.z, share)
        })
        .collect()
}

fn volume_row(id: &str, claim: &str, volume: f64, note: String) -> Claim {
    Claim::compared(
        SCENARIO,
        id,
        claim,
        "no number in the paper (neither [P1] nor [P2] gives a workspace volume)",
        Value::no_number(),
        format!("{volume:.4} m³"),
        Value::Number(volume),
        Comparison::NoNumber,
    )
    .note(note)
}

/// Maps the three scenes and writes `workspace_layers.svg`.
pub fn run(fixtures: &Path, out: &Path, quick: bool) -> Result<Output> {
    let per_metre = if quick { 4.0 } else { 10.0 };
    let tolerance = if quick { 1e-3 } else { 1e-5 };
    let budget = Budget::from_secs(600.0);
    let mut claims = Vec::new();
    let mut fig = Figure::new(
        "Static workspace: feasible share of each depth layer, initial anchors vs reconfigurable",
        "z (m, depth below the anchors)",
        "feasible share of the layer",
    );
    let mut tables = serde_json::Map::new();
    // The IPAnema 1 stand-in has no reach boxes: its anchors are fixed.
    let s2 = SceneFile::from_file(&fixtures.join("s2_ipanema1.json"))?;
    let grid = grid_of(&s2, per_metre)?;
    let map = grid.map(
        &StaticFeasibility::new(&s2.scene.robot, &s2.scene.load),
        tolerance,
    );
    claims.push(volume_row(
        "ws_s2_static_volume",
        "IPAnema 1 stand-in: static workspace volume at zero orientation (fixed anchors)",
        map.volume_m3,
        format!(
            "{:?} grid over the workspace box, x lines ray-bisected to {tolerance} m; no reach boxes, so no reconfigurable union",
            grid.cells
        ),
    ));
    tables.insert("s2_static_volume_m3".into(), map.volume_m3.into());
    fig = fig.with(Series::new(
        "IPAnema 1 stand-in (fixed anchors)",
        layers(&grid, &map),
        Style::Line,
        0,
    ));
    for (i, (name, key, what)) in [
        ("s1_story.json", "s1", "S1 robot (s1_story.json)"),
        ("s5_rails.json", "s5", "rails scene (s5_rails.json)"),
    ]
    .into_iter()
    .enumerate()
    {
        let file = SceneFile::from_file(&fixtures.join(name))?;
        let grid = grid_of(&file, per_metre)?;
        let mut w = ReconfigurableWorkspace::new(&file.scene.robot, &file.scene.load);
        w.search = SearchSettings {
            seed: file.reconfig_settings().seed,
            ..SearchSettings::default()
        };
        let start = std::time::Instant::now();
        let map = w.map(&grid, tolerance, &budget)?;
        let per_pose_ms = start.elapsed().as_secs_f64() * 1e3 / grid.len() as f64;
        let grid_note = format!(
            "{:?} grid over the workspace box, x lines ray-bisected to {tolerance} m",
            grid.cells
        );
        claims.push(volume_row(
            &format!("ws_{key}_static_volume_fixed"),
            &format!("{what}: static workspace volume with the initial anchors"),
            map.fixed.volume_m3,
            grid_note.clone(),
        ));
        claims.push(volume_row(
            &format!("ws_{key}_static_volume_reconfigurable"),
            &format!(
                "{what}: static workspace volume of the reconfigurable union (some anchors in the reach boxes)"
            ),
            map.reconfigurable.volume_m3,
            format!(
                "{grid_note}; {:.2}× the fixed volume; anchors by cdpr-reconfig's swarm ({} particles × {} iterations at most, stopping at the first feasible), {per_pose_ms:.2} ms per pose in this run",
                map.reconfigurable.volume_m3 / map.fixed.volume_m3.max(f64::MIN_POSITIVE),
                w.search.particles,
                w.search.iterations
            ),
        ));
        tables.insert(
            format!("{key}_static_volume_m3"),
            serde_json::json!({
                "fixed": map.fixed.volume_m3,
                "reconfigurable": map.reconfigurable.volume_m3,
            }),
        );
        fig = fig
            .with(Series::new(
                format!("{what}, initial anchors"),
                layers(&grid, &map.fixed),
                Style::Dashed,
                1 + i,
            ))
            .with(Series::new(
                format!("{what}, reconfigurable"),
                layers(&grid, &map.reconfigurable),
                Style::Line,
                1 + i,
            ));
    }
    let figure = "workspace_layers.svg".to_string();
    fig.write_svg(&out.join(&figure))?;
    Ok(Output {
        claims,
        figures: vec![figure],
        tables: serde_json::Value::Object(tables),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rails_scene_gains_several_times_its_fixed_volume() {
        let root = crate::tidy::repo_root();
        let out = crate::tidy::scratch_dir("workspace-out");
        let o = run(&root.join("fixtures"), &out, true).unwrap();
        let v = &o.tables["s5_static_volume_m3"];
        let (fixed, reconf) = (
            v["fixed"].as_f64().unwrap(),
            v["reconfigurable"].as_f64().unwrap(),
        );
        assert!(reconf > 3.0 * fixed && fixed > 0.0, "{fixed} {reconf}");
        let s1 = &o.tables["s1_static_volume_m3"];
        assert!(s1["reconfigurable"].as_f64().unwrap() >= s1["fixed"].as_f64().unwrap() - 1e-9);
        let svg = std::fs::read_to_string(out.join(&o.figures[0])).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.contains("(m"),
            "{}",
            &svg[..80]
        );
        assert!(o.claims.iter().all(|c| !c.fails()));
    }
}
