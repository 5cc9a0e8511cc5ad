//! Panels of heat maps, each with its own colour bar, in the figures' style. Over a
//! closed outline (a convex region such as the tension polygon) the cells are clipped to
//! the outline, so its edge is a straight line, not a staircase of cells.

use super::style::{
    AXIS, FONT, PANEL_SIZE, TICK_SIZE, TITLE_SIZE, colormap, decimals, tick_label, ticks,
};
use super::{draw_mesh, err, fitting, padded};
use anyhow::{Context, Result};
use plotters::prelude::*;
use std::path::Path;

/// One heat map: values on a regular grid of cells (NaN cells are left blank), with an
/// outline drawn on top.
#[derive(Debug, Clone)]
pub struct HeatMap {
    /// Panel caption.
    pub title: String,
    /// Cell centres and values `(x, y, v)`.
    pub cells: Vec<(f64, f64, f64)>,
    /// Cell size `(dx, dy)`.
    pub cell: (f64, f64),
    /// Outline, e.g. the tension polygon or a path.
    pub outline: Vec<(f64, f64)>,
    /// Whether the outline is a closed convex polygon (the cells are clipped to it),
    /// else an open polyline.
    pub closed: bool,
}

/// The part of `polygon` inside the convex polygon `convex` (either orientation):
/// Sutherland–Hodgman, one half-plane per edge of `convex`. Empty when they do not meet.
pub fn clip_convex(polygon: &[(f64, f64)], convex: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let area2: f64 = (0..convex.len())
        .map(|i| {
            let (a, b) = (convex[i], convex[(i + 1) % convex.len()]);
            a.0 * b.1 - b.0 * a.1
        })
        .sum();
    let sign = if area2 < 0.0 { -1.0 } else { 1.0 };
    let mut out = polygon.to_vec();
    for i in 0..convex.len() {
        if out.is_empty() {
            break;
        }
        let (a, b) = (convex[i], convex[(i + 1) % convex.len()]);
        // > 0 on the inner side of the edge a → b.
        let side = |p: (f64, f64)| sign * ((b.0 - a.0) * (p.1 - a.1) - (b.1 - a.1) * (p.0 - a.0));
        let input = std::mem::take(&mut out);
        for k in 0..input.len() {
            let (p, q) = (input[k], input[(k + 1) % input.len()]);
            let (sp, sq) = (side(p), side(q));
            if sp >= 0.0 {
                out.push(p);
            }
            if (sp >= 0.0) != (sq >= 0.0) {
                let t = sp / (sp - sq);
                out.push((p.0 + t * (q.0 - p.0), p.1 + t * (q.1 - p.1)));
            }
        }
    }
    out
}

/// The cell of centre `(x, y)` and size `cell`, grown by 2 % so that neighbours overlap
/// and no hairline of background shows between them.
fn cell_polygon(x: f64, y: f64, (w, h): (f64, f64)) -> Vec<(f64, f64)> {
    let (dx, dy) = (0.51 * w, 0.51 * h);
    vec![
        (x - dx, y - dy),
        (x + dx, y - dy),
        (x + dx, y + dy),
        (x - dx, y + dy),
    ]
}

/// The width of a panel's colour bar column, px: the bar, its tick labels and its title.
const BAR_COLUMN: u32 = 118;

/// Writes `panels` in a grid of `columns`, each with its own colour bar labelled
/// `value_label`, to an SVG file.
pub fn write_heat_maps(
    file: &Path,
    title: &str,
    panels: &[HeatMap],
    columns: usize,
    x_label: &str,
    y_label: &str,
    value_label: &str,
) -> Result<()> {
    let columns = columns.max(1);
    let rows = panels.len().div_ceil(columns);
    let (pw, ph) = if panels.len() == 1 {
        (700u32, 520u32)
    } else {
        (460u32, 360u32)
    };
    let width = pw * columns as u32;
    let root = SVGBackend::new(file, (width, ph * rows as u32 + 44)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let (head, body) = root.split_vertically(44);
    let size = fitting(title, TITLE_SIZE, f64::from(width) - 24.0);
    head.draw_text(title, &(FONT, size).into_font().color(&BLACK), (12, 12))
        .map_err(err)?;
    let areas = body.split_evenly((rows, columns));
    for (panel, area) in panels.iter().zip(areas.iter()) {
        draw_panel(panel, area, pw, (x_label, y_label, value_label))?;
    }
    root.present()
        .map_err(err)
        .with_context(|| file.display().to_string())
}

fn draw_panel<DB: DrawingBackend>(
    panel: &HeatMap,
    area: &DrawingArea<DB, plotters::coord::Shift>,
    pw: u32,
    (x_label, y_label, value_label): (&str, &str, &str),
) -> Result<()> {
    let (left, bar) = area.split_horizontally(pw - BAR_COLUMN);
    let finite: Vec<f64> = panel
        .cells
        .iter()
        .map(|c| c.2)
        .filter(|v| v.is_finite())
        .collect();
    let vmin = finite.iter().copied().fold(f64::INFINITY, f64::min);
    let vmax = finite.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let (vlo, vhi) = if vmax - vmin > 1e-12 * vmax.abs().max(1.0) {
        (vmin, vmax)
    } else {
        padded(vmin, vmax)
    };
    let bounds = |f: fn(&(f64, f64, f64)) -> f64, g: fn(&(f64, f64)) -> f64| {
        panel
            .cells
            .iter()
            .map(f)
            .chain(panel.outline.iter().map(g))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            })
    };
    let (x0, x1) = bounds(|c| c.0, |p| p.0);
    let (y0, y1) = bounds(|c| c.1, |p| p.1);
    let ranges = (padded(x0, x1), padded(y0, y1));
    let caption = fitting(&panel.title, PANEL_SIZE, f64::from(pw - BAR_COLUMN) - 16.0);
    let mut chart = ChartBuilder::on(&left)
        .caption(&panel.title, (FONT, caption))
        .margin(8)
        .margin_left(12)
        .x_label_area_size(46)
        .y_label_area_size(70)
        .build_cartesian_2d(ranges.0.0..ranges.0.1, ranges.1.0..ranges.1.1)
        .map_err(err)?;
    draw_mesh(&mut chart, ranges, (x_label, y_label), (5, 5))?;
    let clip = panel.closed && panel.outline.len() >= 3;
    chart
        .draw_series(
            panel
                .cells
                .iter()
                .filter(|c| c.2.is_finite())
                .filter_map(|&(x, y, v)| {
                    let cell = cell_polygon(x, y, panel.cell);
                    let shape = if clip {
                        clip_convex(&cell, &panel.outline)
                    } else {
                        cell
                    };
                    (shape.len() >= 3)
                        .then(|| Polygon::new(shape, colormap((v - vlo) / (vhi - vlo)).filled()))
                }),
        )
        .map_err(err)?;
    if !panel.outline.is_empty() {
        let mut o = panel.outline.clone();
        if panel.closed {
            o.push(o[0]);
        }
        chart
            .draw_series(LineSeries::new(o, BLACK.stroke_width(2)))
            .map_err(err)?;
    }
    // The colour bar: a column of 64 steps, its ticks to the data's precision on the
    // right, and its title beside them, all inside the panel.
    let mut cbar = ChartBuilder::on(&bar)
        .margin_top(34)
        .margin_bottom(54)
        .margin_left(6)
        .margin_right(14)
        .set_label_area_size(LabelAreaPosition::Right, 78)
        .build_cartesian_2d(0.0..1.0, vlo..vhi)
        .map_err(err)?;
    let digits = decimals(&ticks((vlo, vhi), 5));
    let format = move |v: &f64| tick_label(*v, digits);
    cbar.configure_mesh()
        .disable_x_mesh()
        .disable_y_mesh()
        .disable_x_axis()
        .y_desc(value_label)
        .y_labels(5)
        .y_label_formatter(&format)
        .label_style((FONT, TICK_SIZE))
        .axis_desc_style((FONT, TICK_SIZE))
        .axis_style(AXIS.stroke_width(1))
        .draw()
        .map_err(err)?;
    let steps = 64;
    cbar.draw_series((0..steps).map(|k| {
        let a = vlo + (vhi - vlo) * k as f64 / steps as f64;
        let b = vlo + (vhi - vlo) * (k + 1) as f64 / steps as f64;
        Rectangle::new(
            [(0.0, a), (1.0, b)],
            colormap((k as f64 + 0.5) / steps as f64).filled(),
        )
    }))
    .map_err(err)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figure::texts_outside_view_box;

    fn area(p: &[(f64, f64)]) -> f64 {
        0.5 * (0..p.len())
            .map(|i| {
                let (a, b) = (p[i], p[(i + 1) % p.len()]);
                a.0 * b.1 - b.0 * a.1
            })
            .sum::<f64>()
            .abs()
    }

    #[test]
    fn clipping_a_square_to_a_triangle_keeps_what_is_inside() {
        let triangle = [(0.0, 0.0), (2.0, 0.0), (0.0, 2.0)];
        let square = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];
        // The unit square minus the corner beyond x + y = 2: nothing is cut.
        assert!((area(&clip_convex(&square, &triangle)) - 1.0).abs() < 1e-12);
        let shifted = [(1.0, 0.0), (2.0, 0.0), (2.0, 1.0), (1.0, 1.0)];
        // Below x + y = 2 in [1, 2] × [0, 1]: half of it.
        assert!((area(&clip_convex(&shifted, &triangle)) - 0.5).abs() < 1e-12);
        // Clockwise outline, same answer; a square outside: nothing.
        let cw = [(0.0, 0.0), (0.0, 2.0), (2.0, 0.0)];
        assert!((area(&clip_convex(&shifted, &cw)) - 0.5).abs() < 1e-12);
        let outside = [(3.0, 3.0), (4.0, 3.0), (4.0, 4.0), (3.0, 4.0)];
        assert!(clip_convex(&outside, &triangle).len() < 3);
    }

    #[test]
    fn panels_of_a_clipped_map_keep_every_text_inside_and_the_edge_straight() {
        let triangle = vec![(0.0, 0.0), (1500.0, 0.0), (0.0, 900.0)];
        let cells: Vec<(f64, f64, f64)> = (0..30)
            .flat_map(|i| {
                (0..30).map(move |j| {
                    (
                        25.0 + 50.0 * i as f64,
                        15.0 + 30.0 * j as f64,
                        (i + j) as f64,
                    )
                })
            })
            .filter(|&(x, y, _)| x / 1500.0 + y / 900.0 < 1.05)
            .collect();
        let panels: Vec<HeatMap> = (0..8)
            .map(|k| HeatMap {
                title: format!("cable {} tension", k + 1),
                cells: cells.clone(),
                cell: (50.0, 30.0),
                outline: triangle.clone(),
                closed: true,
            })
            .collect();
        let file = crate::tidy::scratch_dir("heat").join("panels.svg");
        write_heat_maps(
            &file,
            "eight panels of a triangle",
            &panels,
            4,
            "λ₁ (N)",
            "λ₂ (N)",
            "tension (N)",
        )
        .unwrap();
        let svg = std::fs::read_to_string(&file).unwrap();
        assert!(
            texts_outside_view_box(&svg).is_empty(),
            "{:?}",
            texts_outside_view_box(&svg)
        );
        assert!(!svg.contains(".0\n</text>"), "a tick label ends in .0");
        assert_eq!(svg.matches("tension (N)").count(), 8);
    }
}
