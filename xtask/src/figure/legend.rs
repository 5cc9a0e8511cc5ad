//! The legend: its entries, its size, and where it goes — the first corner of the axes
//! where it covers no data, else to the right of the axes.

use super::style::{LEGEND_SIZE, pixels, text_width};

/// How an entry's sample is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sample {
    /// A solid line.
    Line,
    /// A dashed line.
    Dashed,
    /// A filled circle.
    Point,
}

/// One legend entry.
#[derive(Debug, Clone)]
pub struct Entry {
    /// The text.
    pub label: String,
    /// The sample.
    pub sample: Sample,
    /// Palette index.
    pub color: usize,
    /// Line width of the sample, px.
    pub width: u32,
}

/// Padding inside the box, the sample's length and the gap before the text, px.
const PAD: f64 = 8.0;
const SAMPLE: f64 = 22.0;
const GAP: f64 = 6.0;

/// A row's height, px.
pub fn row_height() -> f64 {
    pixels(LEGEND_SIZE) * 1.45
}

/// The legend box's width and height, px.
pub fn size(entries: &[Entry]) -> (f64, f64) {
    let text = entries
        .iter()
        .map(|e| text_width(&e.label, pixels(LEGEND_SIZE)))
        .fold(0.0, f64::max);
    (
        PAD + SAMPLE + GAP + text + PAD,
        2.0 * PAD + row_height() * entries.len() as f64,
    )
}

/// A rectangle in pixels: left, top, right, bottom.
pub type Rect = (f64, f64, f64, f64);

/// The corners tried, as fractions of the free space: `(0, 0)` upper left.
pub const CORNERS: [(f64, f64); 6] = [
    (1.0, 0.0),
    (0.0, 0.0),
    (1.0, 1.0),
    (0.0, 1.0),
    (0.5, 0.0),
    (0.5, 1.0),
];

/// The first of `order`'s places inside `plot` where a `w × h` box (with a 4 px margin
/// round it) covers none of the data pixels `data`.
pub fn free_corner(
    plot: Rect,
    (w, h): (f64, f64),
    data: &[(f64, f64)],
    order: &[(f64, f64)],
) -> Option<Rect> {
    let inset = 10.0;
    let (l, t, r, b) = (
        plot.0 + inset,
        plot.1 + inset,
        plot.2 - inset,
        plot.3 - inset,
    );
    if r - l < w || b - t < h {
        return None;
    }
    order.iter().find_map(|&(fx, fy)| {
        let x = l + fx * (r - l - w);
        let y = t + fy * (b - t - h);
        let covered = data.iter().any(|&(px, py)| {
            px >= x - 4.0 && px <= x + w + 4.0 && py >= y - 4.0 && py <= y + h + 4.0
        });
        (!covered).then_some((x, y, x + w, y + h))
    })
}

/// Points every 2 px along the polyline `points` (pixels), so that a box between two
/// far-apart vertices still counts as covering the line.
pub fn densify(points: &[(f64, f64)], closed: bool, out: &mut Vec<(f64, f64)>) {
    let mut pts = points.to_vec();
    if closed && pts.len() > 2 {
        pts.push(pts[0]);
    }
    if pts.len() == 1 {
        out.push(pts[0]);
    }
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
        let n = (len / 2.0).ceil().clamp(1.0, 10_000.0) as usize;
        for k in 0..=n {
            let f = k as f64 / n as f64;
            out.push((a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1)));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_legend_avoids_the_data_and_gives_up_when_all_is_covered() {
        let plot = (0.0, 0.0, 400.0, 300.0);
        let size = (100.0, 50.0);
        // Data along the top edge: the upper corners are taken, the lower right is free.
        let mut data = Vec::new();
        densify(&[(0.0, 20.0), (400.0, 20.0)], false, &mut data);
        let r = free_corner(plot, size, &data, &CORNERS).unwrap();
        assert_eq!((r.0, r.1), (290.0, 240.0));
        // A grid of data everywhere: no place.
        let everywhere: Vec<(f64, f64)> = (0..40)
            .flat_map(|i| (0..30).map(move |j| (i as f64 * 10.0, j as f64 * 10.0)))
            .collect();
        assert!(free_corner(plot, size, &everywhere, &CORNERS).is_none());
        // A box larger than the plot never fits.
        assert!(free_corner(plot, (500.0, 10.0), &[], &CORNERS).is_none());
    }
}
