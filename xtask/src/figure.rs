//! SVG figures (plotters) in one style ([`style`]): line and point plots with a title
//! that says what is shown, labelled axes with units, ticks written to the data's
//! precision, a light grid at the labelled ticks only, and a legend placed where it covers
//! no data (else beside the axes); and panels of heat maps with a colour bar ([`heat`]).
//! [`texts_outside_view_box`] checks that no text of a written figure is cut off.

mod heat;
mod legend;
pub mod style;

pub use heat::{HeatMap, clip_convex, write_heat_maps};
pub use style::texts_outside_view_box;

use anyhow::{Context, Result, anyhow};
use legend::{CORNERS, Entry, Rect, Sample};
use plotters::coord::Shift;
use plotters::coord::cartesian::Cartesian2d;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;
use style::{
    AXIS, AXIS_SIZE, FONT, GRID, LEGEND_SIZE, TICK_SIZE, TITLE_SIZE, color, decimals, pixels,
    text_width, tick_label, ticks,
};

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Style {
    /// A polyline.
    Line,
    /// A dashed polyline (limits, thresholds).
    Dashed,
    /// Markers only.
    Points,
    /// A closed polygon outline.
    Closed,
}

/// One labelled series of `(x, y)` points.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend entry (none when empty).
    pub label: String,
    /// The points.
    pub points: Vec<(f64, f64)>,
    /// How it is drawn.
    pub style: Style,
    /// Palette index; series with the same index share a colour.
    pub color: usize,
}

impl Series {
    /// A series.
    pub fn new(
        label: impl Into<String>,
        points: Vec<(f64, f64)>,
        style: Style,
        color: usize,
    ) -> Self {
        Self {
            label: label.into(),
            points,
            style,
            color,
        }
    }
}

/// The ranges `((x_min, x_max), (y_min, y_max))` of the finite points among `points`
/// (`(+∞, −∞)` on an axis without any).
pub fn extent(points: impl IntoIterator<Item = (f64, f64)>) -> ((f64, f64), (f64, f64)) {
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for (x, y) in points {
        if x.is_finite() && y.is_finite() {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
    }
    ((x0, x1), (y0, y1))
}

/// The waypoints of `path` projected on the world axes `(u, v)`, for plotting.
pub fn projected(path: &cdpr_plan::Path, u: usize, v: usize) -> Vec<(f64, f64)> {
    path.waypoints.iter().map(|p| (p[u], p[v])).collect()
}

/// A 2-D plot.
#[derive(Debug, Clone)]
pub struct Figure {
    /// Caption: what is shown.
    pub title: String,
    /// X-axis label with its unit, e.g. `"λ₁ (N)"`.
    pub x_label: String,
    /// Y-axis label with its unit.
    pub y_label: String,
    /// The series, drawn in order.
    pub series: Vec<Series>,
    /// Horizontal reference lines `(y, label)` drawn dashed across the plot.
    pub hlines: Vec<(f64, String)>,
    /// Same scale on both axes (for geometry).
    pub equal_aspect: bool,
    /// The corner the legend is tried in first.
    pub legend: Legend,
}

/// The corner of the axes the legend is tried in first; it goes to the first corner
/// where it covers no data, or beside the axes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Legend {
    /// Upper right (default).
    UpperRight,
    /// Lower left.
    LowerLeft,
    /// Upper left.
    UpperLeft,
}

impl Legend {
    /// The corners in the order they are tried.
    fn order(self) -> Vec<(f64, f64)> {
        let first = match self {
            Self::UpperRight => (1.0, 0.0),
            Self::LowerLeft => (0.0, 1.0),
            Self::UpperLeft => (0.0, 0.0),
        };
        std::iter::once(first)
            .chain(CORNERS.into_iter().filter(|&c| c != first))
            .collect()
    }
}

/// The picture's size, px.
const SIZE: (u32, u32) = (800, 600);
/// Tick labels asked for on each axis (plotters picks round steps up to this many).
const X_TICKS: usize = 8;
const Y_TICKS: usize = 7;

fn err<E: std::fmt::Debug>(e: E) -> anyhow::Error {
    anyhow!("plotting: {e:?}")
}

/// `[lo, hi]` padded by 5 % (or by 1 when flat).
pub(crate) fn padded(lo: f64, hi: f64) -> (f64, f64) {
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.0, 1.0);
    }
    let span = hi - lo;
    if span <= 1e-12 * lo.abs().max(1.0) {
        (lo - 0.5 * lo.abs().max(1.0), hi + 0.5 * hi.abs().max(1.0))
    } else {
        (lo - 0.05 * span, hi + 0.05 * span)
    }
}

/// A caption font size that fits `text` into `width` px (the title size, or smaller).
pub(crate) fn fitting(text: &str, size: f64, width: f64) -> f64 {
    let natural = text_width(text, pixels(size));
    if natural <= width {
        size
    } else {
        (size * width / natural).floor()
    }
}

type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;
/// The x and y ranges of a plot.
type Ranges = ((f64, f64), (f64, f64));

/// Draws the grid, the axes, their titles and the tick labels in the figures' style.
pub(crate) fn draw_mesh<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    (x, y): Ranges,
    (x_desc, y_desc): (&str, &str),
    (nx, ny): (usize, usize),
) -> Result<()> {
    let (dx, dy) = (decimals(&ticks(x, nx)), decimals(&ticks(y, ny)));
    let fx = move |v: &f64| tick_label(*v, dx);
    let fy = move |v: &f64| tick_label(*v, dy);
    chart
        .configure_mesh()
        .x_labels(nx)
        .y_labels(ny)
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .x_desc(x_desc)
        .y_desc(y_desc)
        .label_style((FONT, TICK_SIZE))
        .axis_desc_style((FONT, AXIS_SIZE))
        .bold_line_style(GRID.stroke_width(1))
        .max_light_lines(0)
        .axis_style(AXIS.stroke_width(1))
        .draw()
        .map_err(err)
}

impl Figure {
    /// A figure with no series yet.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
    ) -> Self {
        Self {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series: Vec::new(),
            hlines: Vec::new(),
            equal_aspect: false,
            legend: Legend::UpperRight,
        }
    }

    /// Adds a series.
    pub fn with(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }

    /// Adds a dashed horizontal line at `y`.
    pub fn with_hline(mut self, y: f64, label: impl Into<String>) -> Self {
        self.hlines.push((y, label.into()));
        self
    }

    /// Axis ranges covering every point and reference line; with `equal_aspect`, one
    /// metre is as long on both axes of a `(w, h)` px plotting area.
    fn ranges(&self, (w, h): (f64, f64)) -> Ranges {
        let pts = self.series.iter().flat_map(|s| s.points.iter().copied());
        let ((x0, x1), (mut y0, mut y1)) = extent(pts);
        for (y, _) in &self.hlines {
            y0 = y0.min(*y);
            y1 = y1.max(*y);
        }
        let (mut xr, mut yr) = (padded(x0, x1), padded(y0, y1));
        if self.equal_aspect && w > 0.0 && h > 0.0 {
            let (dx, dy) = (xr.1 - xr.0, yr.1 - yr.0);
            if dx / dy < w / h {
                let grow = (dy * w / h - dx) / 2.0;
                xr = (xr.0 - grow, xr.1 + grow);
            } else {
                let grow = (dx * h / w - dy) / 2.0;
                yr = (yr.0 - grow, yr.1 + grow);
            }
        }
        (xr, yr)
    }

    /// The legend's entries: every labelled series, then the reference lines.
    fn entries(&self) -> Vec<Entry> {
        let mut entries: Vec<Entry> = self
            .series
            .iter()
            .filter(|s| !s.label.is_empty())
            .map(|s| Entry {
                label: s.label.clone(),
                sample: match s.style {
                    Style::Points => Sample::Point,
                    Style::Dashed => Sample::Dashed,
                    Style::Line | Style::Closed => Sample::Line,
                },
                color: s.color,
                width: 2,
            })
            .collect();
        for (i, (_, label)) in self.hlines.iter().enumerate() {
            entries.push(Entry {
                label: label.clone(),
                sample: Sample::Dashed,
                color: 7 + i,
                width: 1,
            });
        }
        entries
    }

    fn build<'a, DB: DrawingBackend>(
        &self,
        area: &'a DrawingArea<DB, Shift>,
        (x, y): Ranges,
    ) -> Result<Chart<'a, DB>> {
        ChartBuilder::on(area)
            .margin(15)
            .margin_top(6)
            .margin_right(25)
            .x_label_area_size(52)
            .y_label_area_size(78)
            .build_cartesian_2d(x.0..x.1, y.0..y.1)
            .map_err(err)
    }

    /// The plotting area (px) and the axis ranges.
    fn layout(&self) -> Result<(Rect, Ranges)> {
        let mut scratch = String::new();
        let root = SVGBackend::with_string(&mut scratch, SIZE).into_drawing_area();
        let (_, body) = root.split_vertically(TITLE_HEIGHT);
        let (plot, _) = body.split_horizontally(SIZE.0);
        let chart = self.build(&plot, ((0.0, 1.0), (0.0, 1.0)))?;
        let (xs, ys) = chart.plotting_area().get_pixel_range();
        let rect = (
            f64::from(xs.start),
            f64::from(ys.start),
            f64::from(xs.end),
            f64::from(ys.end),
        );
        let ranges = self.ranges((rect.2 - rect.0, rect.3 - rect.1));
        Ok((rect, ranges))
    }

    /// The data's pixels in a plotting area `rect` showing `ranges`.
    fn data_pixels(&self, rect: Rect, ((x0, x1), (y0, y1)): Ranges) -> Vec<(f64, f64)> {
        let to_px = |&(x, y): &(f64, f64)| {
            (
                rect.0 + (x - x0) / (x1 - x0) * (rect.2 - rect.0),
                rect.3 - (y - y0) / (y1 - y0) * (rect.3 - rect.1),
            )
        };
        let mut out = Vec::new();
        for s in &self.series {
            let px: Vec<(f64, f64)> = s
                .points
                .iter()
                .filter(|p| p.0.is_finite() && p.1.is_finite())
                .map(to_px)
                .collect();
            if s.style == Style::Points {
                out.extend(px);
            } else {
                legend::densify(&px, s.style == Style::Closed, &mut out);
            }
        }
        for (y, _) in &self.hlines {
            legend::densify(&[to_px(&(x0, *y)), to_px(&(x1, *y))], false, &mut out);
        }
        out
    }

    /// Writes the figure as an SVG file: axes of 800 × 600 pixels, the legend in the
    /// first corner of the axes where it covers no data, else beside them (the picture
    /// then wider by the legend's width).
    pub fn write_svg(&self, file: &Path) -> Result<()> {
        let entries = self.entries();
        let size = legend::size(&entries);
        let (rect, ranges) = self.layout()?;
        let mut width = SIZE.0;
        let mut place = None;
        if !entries.is_empty() {
            place = legend::free_corner(
                rect,
                size,
                &self.data_pixels(rect, ranges),
                &self.legend.order(),
            );
            if place.is_none() {
                let left = rect.2 + 16.0;
                width = (left + size.0 + 12.0).ceil() as u32;
                place = Some((left, rect.1, left + size.0, rect.1 + size.1));
            }
        }
        let root = SVGBackend::new(file, (width, SIZE.1)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        draw_title(&root, &self.title)?;
        let (_, body) = root.split_vertically(TITLE_HEIGHT);
        let (plot_area, _) = body.split_horizontally(SIZE.0);
        let mut chart = self.build(&plot_area, ranges)?;
        draw_mesh(
            &mut chart,
            ranges,
            (&self.x_label, &self.y_label),
            (X_TICKS, Y_TICKS),
        )?;
        self.draw_series(&mut chart, ranges)?;
        if let Some(place) = place {
            draw_legend(&root, place, &entries)?;
        }
        root.present()
            .map_err(err)
            .with_context(|| file.display().to_string())
    }

    fn draw_series<DB: DrawingBackend>(
        &self,
        chart: &mut Chart<'_, DB>,
        ((x0, x1), _): Ranges,
    ) -> Result<()> {
        for s in &self.series {
            let c = color(s.color);
            let mut pts = s.points.clone();
            if s.style == Style::Closed && !pts.is_empty() {
                pts.push(pts[0]);
            }
            match s.style {
                Style::Line | Style::Closed => {
                    chart.draw_series(LineSeries::new(pts, c.stroke_width(2)))
                }
                Style::Dashed => {
                    chart.draw_series(DashedLineSeries::new(pts, 6, 4, c.stroke_width(2)))
                }
                Style::Points => {
                    chart.draw_series(pts.into_iter().map(|p| Circle::new(p, 4, c.filled())))
                }
            }
            .map_err(err)?;
        }
        for (i, (y, _)) in self.hlines.iter().enumerate() {
            chart
                .draw_series(DashedLineSeries::new(
                    vec![(x0, *y), (x1, *y)],
                    6,
                    4,
                    color(7 + i).stroke_width(1),
                ))
                .map_err(err)?;
        }
        Ok(())
    }
}

/// The height of the title's strip, px.
const TITLE_HEIGHT: u32 = 40;

/// The title, centred over the whole picture, smaller when it would not fit.
fn draw_title<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, title: &str) -> Result<()> {
    let width = f64::from(area.dim_in_pixel().0);
    let font = (FONT, fitting(title, TITLE_SIZE, width - 30.0))
        .into_font()
        .color(&BLACK)
        .pos(Pos::new(HPos::Center, VPos::Center));
    area.draw_text(
        title,
        &font,
        ((width / 2.0) as i32, (TITLE_HEIGHT / 2) as i32 + 4),
    )
    .map_err(err)
}

/// Draws the legend box `rect` (px) with its entries.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    rect: Rect,
    entries: &[Entry],
) -> Result<()> {
    let px = |v: f64| v.round() as i32;
    let (l, t, r, b) = rect;
    area.draw(&Rectangle::new(
        [(px(l), px(t)), (px(r), px(b))],
        WHITE.mix(0.92).filled(),
    ))
    .map_err(err)?;
    area.draw(&Rectangle::new(
        [(px(l), px(t)), (px(r), px(b))],
        RGBColor(170, 170, 170).stroke_width(1),
    ))
    .map_err(err)?;
    let font = (FONT, LEGEND_SIZE)
        .into_font()
        .color(&BLACK)
        .pos(Pos::new(HPos::Left, VPos::Center));
    for (k, e) in entries.iter().enumerate() {
        let y = px(t + 8.0 + legend::row_height() * (k as f64 + 0.5));
        let x0 = px(l + 8.0);
        let c = color(e.color);
        let style = c.stroke_width(e.width);
        match e.sample {
            Sample::Line => area.draw(&PathElement::new(vec![(x0, y), (x0 + 22, y)], style)),
            Sample::Dashed => area
                .draw(&PathElement::new(vec![(x0, y), (x0 + 6, y)], style))
                .and_then(|_| {
                    area.draw(&PathElement::new(vec![(x0 + 10, y), (x0 + 16, y)], style))
                }),
            Sample::Point => area.draw(&Circle::new((x0 + 11, y), 4, c.filled())),
        }
        .map_err(err)?;
        area.draw_text(&e.label, &font, (x0 + 28, y)).map_err(err)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> std::path::PathBuf {
        crate::tidy::scratch_dir("figure").join(name)
    }

    #[test]
    fn a_figure_is_valid_svg_with_axis_labels_legend_and_whole_number_ticks() {
        let file = scratch("f.svg");
        Figure::new("a parabola", "x (m)", "y (m²)")
            .with(Series::new(
                "y = x²",
                (0..10)
                    .map(|i| (i as f64 * 100.0, (i * i) as f64))
                    .collect(),
                Style::Line,
                0,
            ))
            .with_hline(50.0, "limit")
            .write_svg(&file)
            .unwrap();
        let svg = std::fs::read_to_string(&file).unwrap();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        for text in [
            "x (m)",
            "y (m²)",
            "y = x²",
            "limit",
            "a parabola",
            "\n800\n</text>",
        ] {
            assert!(svg.contains(text), "missing {text}");
        }
        assert!(!svg.contains(".0\n</text>"), "a tick label ends in .0");
        assert!(
            texts_outside_view_box(&svg).is_empty(),
            "{:?}",
            texts_outside_view_box(&svg)
        );
    }

    #[test]
    fn the_extent_skips_points_that_are_not_finite() {
        let pts = [
            (1.0, -2.0),
            (f64::NAN, 9.0),
            (-3.0, 0.5),
            (4.0, f64::INFINITY),
        ];
        assert_eq!(extent(pts), ((-3.0, 1.0), (-2.0, 0.5)));
        let empty = (
            (f64::INFINITY, f64::NEG_INFINITY),
            (f64::INFINITY, f64::NEG_INFINITY),
        );
        assert_eq!(extent([]), empty);
    }

    #[test]
    fn the_legend_covers_no_data_and_moves_out_when_every_corner_is_taken() {
        // A plot whose data fill the axes: the legend must go beside them.
        let dense: Vec<(f64, f64)> = (0..=40)
            .flat_map(|i| (0..=30).map(move |j| (i as f64, j as f64)))
            .collect();
        let fig = Figure::new("data everywhere", "x (m)", "y (m)").with(Series::new(
            "a grid of points",
            dense,
            Style::Points,
            0,
        ));
        let (rect, ranges) = fig.layout().unwrap();
        let size = legend::size(&fig.entries());
        assert!(
            legend::free_corner(
                rect,
                size,
                &fig.data_pixels(rect, ranges),
                &fig.legend.order()
            )
            .is_none()
        );
        let file = scratch("dense.svg");
        fig.write_svg(&file).unwrap();
        let svg = std::fs::read_to_string(&file).unwrap();
        let at = svg.find("a grid of points").unwrap();
        let tag = &svg[svg[..at].rfind("<text").unwrap()..at];
        let x: f64 = tag
            .split("x=\"")
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap()
            .parse()
            .unwrap();
        let (plot_right, _) = (rect.2, rect.3);
        assert!(x > plot_right - size.0, "legend text at x = {x}");
        assert!(
            texts_outside_view_box(&svg).is_empty(),
            "{:?}",
            texts_outside_view_box(&svg)
        );
        // A single line along the top: the legend goes below it, inside.
        let fig = Figure::new("a line at the top", "x (m)", "y (m)").with(Series::new(
            "top",
            vec![(0.0, 1.0), (1.0, 1.0), (1.0, 0.0)],
            Style::Line,
            0,
        ));
        let (rect, ranges) = fig.layout().unwrap();
        let place = legend::free_corner(
            rect,
            legend::size(&fig.entries()),
            &fig.data_pixels(rect, ranges),
            &fig.legend.order(),
        )
        .unwrap();
        assert!(
            place.1 > rect.1 + 20.0 && place.2 < rect.2,
            "{place:?} in {rect:?}"
        );
    }

    #[test]
    fn equal_aspect_gives_a_metre_the_same_length_on_both_axes() {
        let fig = Figure {
            equal_aspect: true,
            ..Figure::new("a square", "x (m)", "y (m)").with(Series::new(
                "",
                vec![(0.0, 0.0), (1.0, 2.0)],
                Style::Line,
                0,
            ))
        };
        let (rect, ((x0, x1), (y0, y1))) = fig.layout().unwrap();
        let (w, h) = (rect.2 - rect.0, rect.3 - rect.1);
        assert!(((x1 - x0) / w - (y1 - y0) / h).abs() < 1e-12);
    }
}

#[cfg(test)]
mod snapshot_tests {
    use super::texts_outside_view_box;

    #[test]
    fn no_text_of_the_committed_figures_is_cut_off() {
        // docs/reproduction holds what `cargo xtask reproduce` writes (the README shows
        // it); `reproduce` runs the same check on every figure it writes.
        let dir = crate::tidy::repo_root().join("docs/reproduction");
        let mut figures = 0;
        let mut problems = Vec::new();
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "svg") {
                figures += 1;
                let svg = std::fs::read_to_string(&path).unwrap();
                for p in texts_outside_view_box(&svg) {
                    problems.push(format!("{}: {p}", path.display()));
                }
            }
        }
        assert!(figures >= 10, "{figures} figures in {}", dir.display());
        assert!(problems.is_empty(), "{}", problems.join("\n"));
    }
}
