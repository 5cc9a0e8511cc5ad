//! The one style of every figure: fonts, colours, the grid, tick labels to the data's
//! precision, and the estimate of a text's size that both the legend's placement and
//! the check that no text leaves the picture ([`texts_outside_view_box`]) use.

use plotters::coord::ranged1d::Ranged;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

/// The font family of every text.
pub const FONT: &str = "sans-serif";
/// Font sizes as given to plotters (the SVG's `font-size` is 1/1.24 of these).
pub const TITLE_SIZE: f64 = 19.0;
/// Axis titles.
pub const AXIS_SIZE: f64 = 17.0;
/// Tick labels.
pub const TICK_SIZE: f64 = 15.0;
/// Legend entries.
pub const LEGEND_SIZE: f64 = 15.0;
/// Panel captions of a multi-panel figure.
pub const PANEL_SIZE: f64 = 17.0;

/// The pixel height plotters writes for a font size.
pub fn pixels(size: f64) -> f64 {
    size / 1.24
}

/// Estimated width of `text` in a font of `px` pixels: 0.6 em a character (DejaVu
/// Sans, the usual sans-serif, averages about 0.55 em over letters and digits).
pub fn text_width(text: &str, px: f64) -> f64 {
    0.6 * px * text.chars().count() as f64
}

/// The grid lines at the labelled ticks; there are no minor lines.
pub const GRID: RGBColor = RGBColor(228, 228, 228);
/// Axis lines and tick marks.
pub const AXIS: RGBColor = RGBColor(90, 90, 90);

/// The series palette (Tableau 10).
const PALETTE: [RGBColor; 10] = [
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

/// Palette colour `i` (cycling).
pub fn color(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// A viridis-like colour for `t ∈ [0, 1]`.
pub fn colormap(t: f64) -> RGBColor {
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

/// The ticks plotters labels on `range` when asked for at most `n` labels.
pub fn ticks(range: (f64, f64), n: usize) -> Vec<f64> {
    RangedCoordf64::from(range.0..range.1).key_points(n)
}

/// The fewest decimals (at most 9) that write every tick exactly: `500` and `1000`
/// take none, `0.2 … 1.2` one, `0.05` two.
pub fn decimals(ticks: &[f64]) -> usize {
    let span = ticks
        .iter()
        .map(|t| t.abs())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    ticks
        .iter()
        .map(|&t| {
            (0..=9)
                .find(|&d| {
                    let scale = 10f64.powi(d as i32);
                    ((t * scale).round() / scale - t).abs() <= 1e-9 * span
                })
                .unwrap_or(9)
        })
        .max()
        .unwrap_or(0)
}

/// A tick label with `decimals` decimals, a typographic minus (U+2212), and no sign on
/// zero.
pub fn tick_label(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    match s.strip_prefix('-') {
        Some(digits) if digits.chars().all(|c| c == '0' || c == '.') => digits.to_string(),
        Some(digits) => format!("\u{2212}{digits}"),
        None => s,
    }
}

/// The text boxes of an SVG that reach outside its `viewBox`, estimated from each text's
/// font size, anchor, baseline shift (`dy`) and rotation: a box 0.6 em a character wide
/// ([`text_width`]), from 0.9 em above the baseline to 0.25 em below.
pub fn texts_outside_view_box(svg: &str) -> Vec<String> {
    let attr = |tag: &str, name: &str| -> Option<String> {
        let key = format!(" {name}=\"");
        let from = tag.find(&key)? + key.len();
        Some(tag[from..from + tag[from..].find('"')?].to_string())
    };
    let number = |tag: &str, name: &str| attr(tag, name).and_then(|v| v.trim().parse::<f64>().ok());
    let Some(head) = svg
        .find("<svg")
        .map(|i| &svg[i..i + svg[i..].find('>').unwrap_or(0)])
    else {
        return vec!["no <svg> element".into()];
    };
    let view: Vec<f64> = attr(head, "viewBox")
        .unwrap_or_default()
        .split_whitespace()
        .filter_map(|v| v.parse().ok())
        .collect();
    let [vx, vy, vw, vh] = view[..] else {
        return vec!["the <svg> element has no viewBox".into()];
    };
    let mut problems = Vec::new();
    let mut rest = svg;
    while let Some(start) = rest.find("<text") {
        let after = &rest[start..];
        let Some(open_end) = after.find('>') else {
            break;
        };
        let tag = &after[..open_end];
        let close = after.find("</text>").unwrap_or(open_end);
        let content = unescape(after[open_end + 1..close.max(open_end + 1)].trim());
        rest = &after[close.max(open_end + 1)..];
        let (Some(x), Some(y), Some(px)) =
            (number(tag, "x"), number(tag, "y"), number(tag, "font-size"))
        else {
            problems.push(format!("a text without x, y or font-size: {tag}>"));
            continue;
        };
        let w = text_width(&content, px);
        let (x0, x1) = match attr(tag, "text-anchor").as_deref() {
            Some("middle") => (x - w / 2.0, x + w / 2.0),
            Some("end") => (x - w, x),
            _ => (x, x + w),
        };
        let dy = attr(tag, "dy").map_or(0.0, |d| {
            let d = d.trim();
            let v = |s: &str| s.parse::<f64>().unwrap_or(0.0);
            if let Some(em) = d.strip_suffix("em") {
                v(em) * px
            } else if let Some(ex) = d.strip_suffix("ex") {
                v(ex) * px * 0.5
            } else {
                v(d)
            }
        });
        let base = y + dy;
        let corners = [
            (x0, base - 0.9 * px),
            (x1, base - 0.9 * px),
            (x0, base + 0.25 * px),
            (x1, base + 0.25 * px),
        ];
        let rotation = attr(tag, "transform").and_then(|t| {
            let inner = t.strip_prefix("rotate(")?.strip_suffix(')')?.to_string();
            let v: Vec<f64> = inner
                .split(',')
                .filter_map(|s| s.trim().parse().ok())
                .collect();
            (v.len() == 3).then(|| (v[0].to_radians(), v[1], v[2]))
        });
        let corners = corners.map(|(cx, cy)| match rotation {
            Some((a, ox, oy)) => {
                let (s, c) = a.sin_cos();
                (
                    ox + c * (cx - ox) - s * (cy - oy),
                    oy + s * (cx - ox) + c * (cy - oy),
                )
            }
            None => (cx, cy),
        });
        let tol = 0.5;
        let out = corners.iter().map(|&(cx, cy)| {
            (vx - cx)
                .max(cx - (vx + vw))
                .max(vy - cy)
                .max(cy - (vy + vh))
        });
        let worst = out.fold(f64::NEG_INFINITY, f64::max);
        if worst > tol {
            problems.push(format!(
                "text \"{content}\" reaches {worst:.1} px outside the picture"
            ));
        }
    }
    problems
}

/// XML text with the five predefined entities resolved.
fn unescape(s: &str) -> String {
    s.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&apos;", "'")
        .replace("&amp;", "&")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_take_the_decimals_of_their_step() {
        assert_eq!(decimals(&[500.0, 1000.0, 1500.0]), 0);
        assert_eq!(decimals(&[0.0, 0.2, 0.4, 1.2]), 1);
        assert_eq!(decimals(&[0.05, 0.1, 0.15]), 2);
        assert_eq!(decimals(&[-0.25, 0.0, 0.25]), 2);
        assert_eq!(tick_label(500.0, 0), "500");
        assert_eq!(tick_label(1.0, 1), "1.0");
        assert_eq!(tick_label(-0.0001, 2), "0.00");
        assert_eq!(tick_label(-500.0, 0), "\u{2212}500");
        // What plotters labels: whole hundreds on a range of a thousand newtons.
        let t = ticks((512.0, 1623.0), 5);
        assert!(t.len() >= 2 && decimals(&t) == 0, "{t:?}");
        let t = ticks((0.0, 1.5), 10);
        assert_eq!(decimals(&t), 1, "{t:?}");
    }

    #[test]
    fn the_text_check_sees_a_clipped_rotated_or_anchored_text() {
        let svg = |body: &str| {
            format!(r#"<svg width="200" height="100" viewBox="0 0 200 100">{body}</svg>"#)
        };
        let inside = r#"<text x="10" y="50" font-size="10">fits</text>"#;
        assert!(texts_outside_view_box(&svg(inside)).is_empty());
        // 20 characters of 10 px from x = 150: 120 px wide, past 200.
        let long = r#"<text x="150" y="50" font-size="10">twenty characters!!!</text>"#;
        assert_eq!(texts_outside_view_box(&svg(long)).len(), 1);
        let ended =
            r#"<text x="150" y="50" font-size="10" text-anchor="end">twenty characters!!!</text>"#;
        assert!(texts_outside_view_box(&svg(ended)).is_empty());
        // Rotated upright at the right edge: 60 px tall around y = 50 fits, at x = 199 it
        // pokes out on the right by most of its height.
        let upright = r#"<text x="180" y="50" font-size="10" text-anchor="middle" transform="rotate(90, 180, 50)">ten chars!</text>"#;
        assert!(texts_outside_view_box(&svg(upright)).is_empty());
        let edge = r#"<text x="199" y="50" font-size="10" text-anchor="middle" transform="rotate(90, 199, 50)">ten chars!</text>"#;
        assert_eq!(texts_outside_view_box(&svg(edge)).len(), 1);
        let top = r#"<text x="10" y="2" font-size="10">cut at the top</text>"#;
        assert_eq!(texts_outside_view_box(&svg(top)).len(), 1);
        let shifted = r#"<text x="10" y="2" dy="0.76em" font-size="10">lowered</text>"#;
        assert!(texts_outside_view_box(&svg(shifted)).is_empty());
    }

    #[test]
    fn colormap_ends() {
        assert_eq!(colormap(0.0), RGBColor(68, 1, 84));
        assert_eq!(colormap(1.0), RGBColor(253, 231, 37));
        assert_eq!(colormap(2.0), colormap(1.0));
    }
}
