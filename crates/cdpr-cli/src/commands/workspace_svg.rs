//! `cdpr workspace --svg DIR`: one SVG per z plane of a position grid, a cell per grid
//! pose, green where the conjunction holds and red where the first condition fails,
//! shaded by the first condition's margin (darker is farther from the boundary) with a
//! colour bar for it, and mauve where the first condition holds but another fails.

use anyhow::Context;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Side of one cell in the drawing, px (a plane is scaled down to fit 600 px).
const CELL: f64 = 24.0;
/// Largest drawing of the cells, px.
const MAX_SIDE: f64 = 600.0;

/// The feasible ramp: light to dark green (sRGB).
const GREEN: ([f64; 3], [f64; 3]) = ([199.0, 233.0, 192.0], [0.0, 109.0, 44.0]);
/// The infeasible ramp: light to dark red.
const RED: ([f64; 3], [f64; 3]) = ([252.0, 187.0, 161.0], [165.0, 15.0, 21.0]);
/// A cell the first condition admits but another does not.
pub const OTHER: &str = "#b07aa1";

/// One plane's cells: `nx × ny` verdicts and margins, x fastest.
#[derive(Debug, Clone, Copy)]
pub struct Plane<'a> {
    /// Cells along x and y.
    pub cells: [usize; 2],
    /// The plane's box in x and y, m: `[xmin, ymin, xmax, ymax]`.
    pub extent: [f64; 4],
    /// Its height, m.
    pub z: f64,
    /// The conjunction's feasibility per cell.
    pub feasible: &'a [bool],
    /// The first condition's feasibility per cell.
    pub first: &'a [bool],
    /// The first condition's margin per cell (its unit in `label`).
    pub margin: &'a [f64],
}

fn mix(ramp: ([f64; 3], [f64; 3]), s: f64) -> String {
    let s = if s.is_finite() {
        s.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let c: Vec<u8> = (0..3)
        .map(|k| (ramp.0[k] + (ramp.1[k] - ramp.0[k]) * s).round() as u8)
        .collect();
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

/// The colour of a cell: the green ramp where every condition holds, by `margin / high`;
/// the red ramp where the first condition fails, by `|margin| / |low|`; [`OTHER`] where
/// the first holds and another fails.
pub fn colour(feasible: bool, first: bool, margin: f64, low: f64, high: f64) -> String {
    if feasible {
        mix(GREEN, margin / high.max(f64::MIN_POSITIVE))
    } else if !first {
        mix(RED, margin.abs() / low.abs().max(f64::MIN_POSITIVE))
    } else {
        OTHER.into()
    }
}

/// The SVG of one plane; `range` is `(least, largest)` margin over the whole map so every
/// plane shares one colour bar, `label` names the margin and its unit.
pub fn plane_svg(plane: &Plane, range: (f64, f64), label: &str) -> String {
    let [nx, ny] = plane.cells;
    let scale = (MAX_SIDE / (CELL * nx.max(ny) as f64)).min(1.0);
    let (w, h) = (CELL * scale, CELL * scale);
    let (left, top) = (60.0, 40.0);
    let (width, height) = (left + w * nx as f64 + 140.0, top + h * ny as f64 + 60.0);
    let (low, high) = (range.0.min(0.0), range.1.max(0.0));
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(
        s,
        r#"<text x="{left}" y="20">z = {:.4} m; shade: {}</text>"#,
        plane.z,
        escape(label)
    );
    for j in 0..ny {
        for i in 0..nx {
            let idx = i + nx * j;
            let (f, m) = (plane.feasible[idx], plane.margin[idx]);
            let first = plane.first[idx];
            let x = left + w * i as f64;
            // y grows upward in the world, downward in SVG.
            let y = top + h * (ny - 1 - j) as f64;
            let _ = writeln!(
                s,
                r#"<rect class="cell {}" data-i="{i}" data-j="{j}" x="{x:.2}" y="{y:.2}" width="{w:.2}" height="{h:.2}" fill="{}" stroke="white" stroke-width="0.5"/>"#,
                if f { "feasible" } else { "infeasible" },
                colour(f, first, m, low, high)
            );
        }
    }
    let [x0, y0, x1, y1] = plane.extent;
    let bottom = top + h * ny as f64;
    let right = left + w * nx as f64;
    let _ = writeln!(
        s,
        r#"<text x="{left}" y="{:.1}">x {x0:.3} … {x1:.3} m</text>"#,
        bottom + 18.0
    );
    let _ = writeln!(
        s,
        r#"<text x="4" y="{:.1}">y {y0:.3}</text><text x="4" y="{:.1}">… {y1:.3} m</text>"#,
        bottom,
        top + 12.0
    );
    // The colour bar: dark red at the least margin, through the boundary (0), to dark
    // green at the largest.
    let (bx, bh) = (right + 30.0, (bottom - top).max(60.0));
    let zero = if high > low { high / (high - low) } else { 0.5 };
    let _ = writeln!(
        s,
        r#"<defs><linearGradient id="bar" x1="0" y1="0" x2="0" y2="1"><stop offset="0" stop-color="{}"/><stop offset="{zero:.4}" stop-color="{}"/><stop offset="{zero:.4}" stop-color="{}"/><stop offset="1" stop-color="{}"/></linearGradient></defs>"#,
        mix(GREEN, 1.0),
        mix(GREEN, 0.0),
        mix(RED, 0.0),
        mix(RED, 1.0)
    );
    let _ = writeln!(
        s,
        r#"<rect class="colour-bar" x="{bx:.1}" y="{top}" width="16" height="{bh:.1}" fill="url(#bar)" stroke="black" stroke-width="0.5"/>"#
    );
    if plane.first.iter().zip(plane.feasible).any(|(a, b)| a != b) {
        let _ = writeln!(
            s,
            r#"<rect class="other-key" x="{left}" y="{:.1}" width="12" height="12" fill="{OTHER}"/><text x="{:.1}" y="{:.1}">the first condition holds, another fails</text>"#,
            bottom + 26.0,
            left + 18.0,
            bottom + 36.0
        );
    }
    for (v, at) in [(high, 0.0), (0.0, zero), (low, 1.0)] {
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}">{}</text>"#,
            bx + 22.0,
            top + bh * at + 4.0,
            short(v)
        );
    }
    s.push_str("</svg>\n");
    s
}

fn short(v: f64) -> String {
    if v != 0.0 && (v.abs() >= 1e4 || v.abs() < 1e-3) {
        format!("{v:.3e}")
    } else {
        format!("{v:.4}")
    }
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Writes `slice_z000.svg`, `slice_z001.svg`, … (one per z plane, `k` from the bottom)
/// into `dir`, creating it; `feasible` and `margin` are in grid order (x fastest, then y,
/// then z). Returns the files written.
///
/// # Errors
/// When the folder or a file cannot be written (the message names `--svg` and the path).
pub fn write_slices(
    dir: &Path,
    cells: [usize; 3],
    extent: ([f64; 3], [f64; 3]),
    feasible: &[bool],
    first: &[bool],
    margin: &[f64],
    label: &str,
) -> anyhow::Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir)
        .with_context(|| format!("--svg: cannot create {}", dir.display()))?;
    let [nx, ny, nz] = cells;
    let (min, max) = extent;
    let range = margin
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |r, &m| {
            (r.0.min(m), r.1.max(m))
        });
    let hz = (max[2] - min[2]) / nz as f64;
    let mut files = Vec::with_capacity(nz);
    for k in 0..nz {
        let cut = nx * ny * k..nx * ny * (k + 1);
        let plane = Plane {
            cells: [nx, ny],
            extent: [min[0], min[1], max[0], max[1]],
            z: min[2] + (k as f64 + 0.5) * hz,
            feasible: &feasible[cut.clone()],
            first: &first[cut.clone()],
            margin: &margin[cut],
        };
        let path = dir.join(format!("slice_z{k:03}.svg"));
        std::fs::write(&path, plane_svg(&plane, range, label))
            .with_context(|| format!("--svg: cannot write {}", path.display()))?;
        files.push(path);
    }
    Ok(files)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ramps_are_green_for_feasible_and_red_for_infeasible_cells() {
        for m in [0.0, 0.3, 1.0] {
            let c = colour(true, true, m, -2.0, 1.0);
            let (r, g) = (
                u8::from_str_radix(&c[1..3], 16).unwrap(),
                u8::from_str_radix(&c[3..5], 16).unwrap(),
            );
            assert!(g > r, "{c}");
        }
        for m in [-0.0, -0.5, -2.0, -5.0] {
            let c = colour(false, false, m, -2.0, 1.0);
            let (r, g) = (
                u8::from_str_radix(&c[1..3], 16).unwrap(),
                u8::from_str_radix(&c[3..5], 16).unwrap(),
            );
            assert!(r > g, "{c}");
        }
        // Deeper inside is darker.
        assert!(colour(true, true, 1.0, -1.0, 1.0) < colour(true, true, 0.1, -1.0, 1.0));
        assert_eq!(colour(false, true, 3.0, -1.0, 1.0), OTHER);
    }
}
