//! SVG figures (plotters): line and point plots with labelled axes, units and a legend,
//! and panels of heat maps with a colour bar.

use anyhow::{Context, Result, anyhow};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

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
    /// Legend entry.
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
    /// Caption.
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
    /// Where the legend goes.
    pub legend: Legend,
}

/// A legend corner.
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
    fn position(self) -> SeriesLabelPosition {
        match self {
            Self::UpperRight => SeriesLabelPosition::UpperRight,
            Self::LowerLeft => SeriesLabelPosition::LowerLeft,
            Self::UpperLeft => SeriesLabelPosition::UpperLeft,
        }
    }
}

const COLORS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

fn color(i: usize) -> RGBColor {
    COLORS[i % COLORS.len()]
}

fn err<E: std::fmt::Debug>(e: E) -> anyhow::Error {
    anyhow!("plotting: {e:?}")
}

/// `[lo, hi]` padded by 5 % (or by 1 when flat).
fn padded(lo: f64, hi: f64) -> (f64, f64) {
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

    /// Axis ranges covering every point and reference line.
    fn ranges(&self) -> ((f64, f64), (f64, f64)) {
        let pts = self.series.iter().flat_map(|s| s.points.iter().copied());
        let ((x0, x1), (mut y0, mut y1)) = extent(pts);
        for (y, _) in &self.hlines {
            y0 = y0.min(*y);
            y1 = y1.max(*y);
        }
        let (mut xr, mut yr) = (padded(x0, x1), padded(y0, y1));
        if self.equal_aspect {
            let (w, h) = (xr.1 - xr.0, yr.1 - yr.0);
            // Plot area is about 4:3; grow the shorter side.
            if w / h < 4.0 / 3.0 {
                let grow = (h * 4.0 / 3.0 - w) / 2.0;
                xr = (xr.0 - grow, xr.1 + grow);
            } else {
                let grow = (w * 3.0 / 4.0 - h) / 2.0;
                yr = (yr.0 - grow, yr.1 + grow);
            }
        }
        (xr, yr)
    }

    /// Writes the figure as an SVG file of 800 × 600 pixels.
    pub fn write_svg(&self, file: &Path) -> Result<()> {
        let root = SVGBackend::new(file, (800, 600)).into_drawing_area();
        self.draw(&root)?;
        root.present()
            .map_err(err)
            .with_context(|| file.display().to_string())
    }

    fn draw(&self, area: &DrawingArea<SVGBackend<'_>, Shift>) -> Result<()> {
        area.fill(&WHITE).map_err(err)?;
        let ((x0, x1), (y0, y1)) = self.ranges();
        let mut chart = ChartBuilder::on(area)
            .caption(&self.title, ("sans-serif", 17))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .axis_desc_style(("sans-serif", 16))
            .draw()
            .map_err(err)?;
        for s in &self.series {
            let c = color(s.color);
            let mut pts = s.points.clone();
            if s.style == Style::Closed && !pts.is_empty() {
                pts.push(pts[0]);
            }
            let drawn = match s.style {
                Style::Line | Style::Closed => {
                    chart.draw_series(LineSeries::new(pts, c.stroke_width(2)))
                }
                Style::Dashed => {
                    chart.draw_series(DashedLineSeries::new(pts, 6, 4, c.stroke_width(2)))
                }
                Style::Points => {
                    chart.draw_series(pts.into_iter().map(|p| Circle::new(p, 3, c.filled())))
                }
            }
            .map_err(err)?;
            if !s.label.is_empty() {
                let drawn = drawn.label(s.label.clone());
                match s.style {
                    Style::Points => {
                        drawn.legend(move |(x, y)| Circle::new((x + 10, y), 3, c.filled()));
                    }
                    Style::Dashed => {
                        drawn.legend(move |(x, y)| dashes((x, y), c.stroke_width(2)));
                    }
                    Style::Line | Style::Closed => {
                        drawn.legend(move |(x, y)| {
                            PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                        });
                    }
                }
            }
        }
        for (i, (y, label)) in self.hlines.iter().enumerate() {
            let c = color(7 + i);
            chart
                .draw_series(DashedLineSeries::new(
                    vec![(x0, *y), (x1, *y)],
                    6,
                    4,
                    c.stroke_width(1),
                ))
                .map_err(err)?
                .label(label.clone())
                .legend(move |(x, y)| dashes((x, y), c.stroke_width(1)));
        }
        chart
            .configure_series_labels()
            .position(self.legend.position())
            .border_style(BLACK)
            .background_style(WHITE.mix(0.85))
            .label_font(("sans-serif", 13))
            .draw()
            .map_err(err)?;
        Ok(())
    }
}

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
    /// Whether the outline is a closed polygon (else an open polyline).
    pub closed: bool,
}

/// A viridis-like colour for `t ∈ [0, 1]`.
fn colormap(t: f64) -> RGBColor {
    const STOPS: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let t = t.clamp(0.0, 1.0) * 4.0;
    let i = (t.floor() as usize).min(3);
    let f = t - i as f64;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let mix = |p: f64, q: f64| (p + (q - p) * f).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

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
    let rows = panels.len().div_ceil(columns.max(1));
    let (pw, ph) = if panels.len() == 1 {
        (640u32, 480u32)
    } else {
        (440u32, 340u32)
    };
    let root =
        SVGBackend::new(file, (pw * columns as u32, ph * rows as u32 + 40)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let (head, body) = root.split_vertically(40);
    head.draw_text(
        title,
        &("sans-serif", 20).into_font().color(&BLACK),
        (10, 10),
    )
    .map_err(err)?;
    let areas = body.split_evenly((rows, columns));
    for (panel, area) in panels.iter().zip(areas.iter()) {
        let (left, bar) = area.split_horizontally(pw - 100);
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
        let points = panel.cells.iter().map(|c| (c.0, c.1));
        let ((x0, x1), (y0, y1)) = extent(points.chain(panel.outline.iter().copied()));
        let (x0, x1) = padded(x0, x1);
        let (y0, y1) = padded(y0, y1);
        let mut chart = ChartBuilder::on(&left)
            .caption(&panel.title, ("sans-serif", 15))
            .margin(8)
            .x_label_area_size(35)
            .y_label_area_size(55)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(y_label)
            .x_labels(5)
            .y_labels(5)
            .draw()
            .map_err(err)?;
        let (dx, dy) = (panel.cell.0 / 2.0, panel.cell.1 / 2.0);
        chart
            .draw_series(
                panel
                    .cells
                    .iter()
                    .filter(|c| c.2.is_finite())
                    .map(|&(x, y, v)| {
                        let c = colormap((v - vlo) / (vhi - vlo));
                        Rectangle::new([(x - dx, y - dy), (x + dx, y + dy)], c.filled())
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
        let mut cbar = ChartBuilder::on(&bar)
            .margin_top(30)
            .margin_bottom(43)
            .margin_left(4)
            .set_label_area_size(LabelAreaPosition::Right, 70)
            .build_cartesian_2d(0.0..1.0, vlo..vhi)
            .map_err(err)?;
        cbar.configure_mesh()
            .disable_x_mesh()
            .disable_x_axis()
            .y_desc(value_label)
            .y_labels(5)
            .y_label_style(("sans-serif", 12))
            .axis_desc_style(("sans-serif", 12))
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
    }
    root.present()
        .map_err(err)
        .with_context(|| file.display().to_string())
}

/// A legend sample for a dashed series: two 6-pixel dashes with a 4-pixel gap, as the
/// series is drawn.
fn dashes<'a, DB: DrawingBackend + 'a>(
    (x, y): (i32, i32),
    style: ShapeStyle,
) -> impl IntoDynElement<'a, DB, (i32, i32)> + 'a {
    EmptyElement::at((x, y))
        + PathElement::new(vec![(0, 0), (6, 0)], style)
        + PathElement::new(vec![(10, 0), (16, 0)], style)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_figure_is_valid_svg_with_axis_labels_and_legend() {
        let dir = std::env::temp_dir().join(format!("cdpr-figure-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("f.svg");
        Figure::new("a parabola", "x (m)", "y (m²)")
            .with(Series::new(
                "y = x²",
                (0..10).map(|i| (i as f64, (i * i) as f64)).collect(),
                Style::Line,
                0,
            ))
            .with_hline(50.0, "limit")
            .write_svg(&file)
            .unwrap();
        let svg = std::fs::read_to_string(&file).unwrap();
        std::fs::remove_dir_all(&dir).ok();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        for text in ["x (m)", "y (m²)", "y = x²", "limit", "a parabola"] {
            assert!(svg.contains(text), "missing {text}");
        }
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
    fn colormap_ends() {
        assert_eq!(colormap(0.0), RGBColor(68, 1, 84));
        assert_eq!(colormap(1.0), RGBColor(253, 231, 37));
        assert_eq!(colormap(2.0), colormap(1.0));
    }
}
