//! An independent re-check of a served walk: the `segments` of `cdpr run --json` against
//! the scene file, sharing no code with cdpr's libraries — its own reading of the JSON,
//! its own geometry and its own statics, on `std` and `serde_json` alone (so that the
//! CLI's tests include this very file and check the binary's output with it).
//!
//! Sampling: every segment at [`SAMPLES`] evenly spaced poses, both ends included; an
//! anchor move at [`SAMPLES`] positions of the moving anchor. At each:
//!
//! | constraint | re-checked as | agrees with the reported margin `m` when |
//! |---|---|---|
//! | cable_obstacle | each cable segment's distance to each obstacle − `D_min` ≥ 0 | `m ≤ r ≤ m + h/2` |
//! | platform_obstacle | the platform box's distance to each obstacle ≥ 0 | `m ≤ r ≤ m + h/2` |
//! | cable_cable | each pair's segment distance − `D_cable` ≥ 0 (pairs sharing an attachment skipped) | `r ≤ m` (the walk measures at the ends) |
//! | cable_platform | minus the length of a cable inside the platform box ≥ 0 | `r ≤ m` |
//! | tension_low/high | tensions within `[t_min, t_max]` with `J·t + w = 0` exist at every sample; the reported tensions at `k+1` balance with this file's `J` and keep their bounds | both ≥ 0 |
//! | anchor_move | the moving anchor's cable segment − `D_min` ≥ 0 | `m ≤ r ≤ m + h_a/2` |
//! | anchors | inside their reach boxes; unmoved anchors equal to the segment before's | — |
//!
//! `r` is the least re-checked value, `h` the distance between samples (every cable point
//! and the platform move by at most that much between two, so the true least lies within
//! `h/2` of the sampled one) and `h_a` the anchor's step. Distances to a convex set are
//! convex along a segment, so a segment's distance is found by golden-section search on
//! the closed-form projections onto cylinder, box, sphere and capsule, and Wolfe's exact
//! nearest-point algorithm for a `convex` obstacle (the hull of its points; see
//! `geometry`); the box–obstacle distance by alternating projections. Tolerance
//! 1e-9 m, and 1e-9 of the largest bound for tensions.
//!
//! [`check_walk`] re-checks the segments it is given; [`check_route`] checks that they
//! are the whole path: one segment per pair of consecutive points, in order, each
//! starting where the one before ended, the first at the path's start and the last at its
//! end — so that a truncated, gapped or empty walk cannot pass for a clear one.

mod geometry;
mod statics;

use geometry::{
    Shape, V3, add, apply, box_distance, length_inside, lerp, norm, rotation, scale,
    segment_distance, segment_segment, sub,
};
use serde_json::Value;
use statics::{Cable, Statics, tensions_exist};

/// Poses per segment, both ends included.
pub const SAMPLES: usize = 51;
/// Distance tolerance, m.
const TOL: f64 = 1e-9;

/// The thresholds the walk was asked to keep, m.
#[derive(Debug, Clone, Copy)]
pub struct Thresholds {
    /// Cable–obstacle clearance `D_min`.
    pub d_min: f64,
    /// Cable–cable clearance.
    pub d_cable: f64,
}

/// The least re-checked values over the whole walk (the table's `r`, before the
/// thresholds are taken off), and every disagreement found.
#[derive(Debug, Clone)]
pub struct WalkCheck {
    /// Least cable–obstacle distance, m.
    pub cable_obstacle: f64,
    /// Least platform–obstacle distance, m.
    pub platform_obstacle: f64,
    /// Least cable–cable distance, m.
    pub cable_cable: f64,
    /// Longest cable length inside the platform, m.
    pub cable_inside: f64,
    /// Least cable distance during the anchors' moves, m (`+∞` when none moved).
    pub anchor_move: f64,
    /// Poses whose tensions were re-checked.
    pub tension_poses: usize,
    /// Each failed check or disagreement, naming the segment.
    pub problems: Vec<String>,
}

impl WalkCheck {
    /// Whether every constraint holds at the sampling and every margin agrees.
    pub fn holds(&self) -> bool {
        self.problems.is_empty()
    }
}

fn num(v: &Value, what: &str) -> Result<f64, String> {
    v.as_f64().ok_or_else(|| format!("{what}: not a number"))
}
fn vec3(v: &Value, what: &str) -> Result<V3, String> {
    let a = v
        .as_array()
        .filter(|a| a.len() >= 3)
        .ok_or_else(|| format!("{what}: not [x, y, z]"))?;
    Ok([num(&a[0], what)?, num(&a[1], what)?, num(&a[2], what)?])
}
fn pose(v: &Value, what: &str) -> Result<(V3, V3), String> {
    let a = v
        .as_array()
        .filter(|a| a.len() == 6)
        .ok_or_else(|| format!("{what}: not a pose"))?;
    let x: Vec<f64> = a.iter().map(|x| num(x, what)).collect::<Result<_, _>>()?;
    Ok(([x[0], x[1], x[2]], [x[3], x[4], x[5]]))
}
/// A reported margin: a number, or ±∞ for `"unbounded"` / `"-unbounded"`.
fn margin(v: &Value, what: &str) -> Result<f64, String> {
    match v.as_str() {
        Some("unbounded") => Ok(f64::INFINITY),
        Some("-unbounded") => Ok(f64::NEG_INFINITY),
        _ => num(v, what),
    }
}

fn obstacles(scene: &Value) -> Result<Vec<Shape>, String> {
    let empty = Vec::new();
    let list = scene["obstacles"].as_array().unwrap_or(&empty);
    list.iter()
        .enumerate()
        .map(|(k, o)| {
            let w = format!("obstacles[{k}]");
            if let Some(c) = o.get("cylinder") {
                Ok(Shape::Cylinder(
                    vec3(&c["a"], &w)?,
                    vec3(&c["b"], &w)?,
                    num(&c["radius"], &w)?,
                ))
            } else if let Some(b) = o.get("box") {
                let e = b.get("euler_deg").map_or(Ok([0.0; 3]), |e| vec3(e, &w))?;
                let rot = rotation(e.map(f64::to_radians));
                Ok(Shape::Cuboid(
                    vec3(&b["center"], &w)?,
                    vec3(&b["half_extents"], &w)?,
                    rot,
                ))
            } else if let Some(s) = o.get("sphere") {
                Ok(Shape::Ball(vec3(&s["center"], &w)?, num(&s["radius"], &w)?))
            } else if let Some(c) = o.get("capsule") {
                Ok(Shape::Capsule(
                    vec3(&c["a"], &w)?,
                    vec3(&c["b"], &w)?,
                    num(&c["radius"], &w)?,
                ))
            } else if let Some(c) = o.get("convex") {
                let points = c["points"]
                    .as_array()
                    .ok_or_else(|| format!("{w}.convex.points: not a list"))?
                    .iter()
                    .map(|p| vec3(p, &w))
                    .collect::<Result<Vec<_>, _>>()?;
                Ok(Shape::Hull(points))
            } else {
                Err(format!("{w}: shape not supported by the re-check"))
            }
        })
        .collect()
}

/// Re-checks `segments` (`cdpr run --json`'s) against `scene` (the scene file's JSON).
///
/// # Errors
/// A field missing or of the wrong type, or an obstacle shape not supported.
pub fn check_walk(scene: &Value, segments: &[Value], th: Thresholds) -> Result<WalkCheck, String> {
    let robot = &scene["robot"];
    let cables: Vec<Cable> = robot["cables"]
        .as_array()
        .ok_or("robot.cables: not a list")?
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let w = format!("robot.cables[{i}]");
            Ok(Cable {
                attachment: vec3(&c["attachment"], &w)?,
                t_min: num(&c["t_min"], &w)?,
                t_max: num(&c["t_max"], &w)?,
            })
        })
        .collect::<Result<_, String>>()?;
    let initial: Vec<V3> = robot["cables"]
        .as_array()
        .ok_or("robot.cables")?
        .iter()
        .map(|c| vec3(&c["anchor"], "robot.cables[].anchor"))
        .collect::<Result<_, _>>()?;
    let reach: Option<Vec<(V3, V3)>> = robot
        .get("reach")
        .and_then(Value::as_array)
        .map(|r| {
            r.iter()
                .map(|b| {
                    Ok((
                        vec3(&b["min"], "robot.reach")?,
                        vec3(&b["max"], "robot.reach")?,
                    ))
                })
                .collect::<Result<_, String>>()
        })
        .transpose()?;
    let half = robot["platform"]
        .get("box")
        .map(|b| vec3(b, "robot.platform.box").map(|b| scale(b, 0.5)))
        .transpose()?;
    // The box's centre in the platform frame (default its origin).
    let box_center = robot["platform"]
        .get("box_center")
        .map_or(Ok([0.0; 3]), |c| vec3(c, "robot.platform.box_center"))?;
    let shapes = obstacles(scene)?;
    let statics = Statics::read(scene)?;
    let (t_min, t_max): (Vec<f64>, Vec<f64>) = cables.iter().map(|c| (c.t_min, c.t_max)).unzip();
    let m = cables.len();

    let mut out = WalkCheck {
        cable_obstacle: f64::INFINITY,
        platform_obstacle: f64::INFINITY,
        cable_cable: f64::INFINITY,
        cable_inside: 0.0,
        anchor_move: f64::INFINITY,
        tension_poses: 0,
        problems: Vec::new(),
    };
    let mut previous = initial;
    for s in segments {
        let k = s["index"].as_u64().ok_or("segments[].index")?;
        let (p0, e0) = pose(&s["from"], "from")?;
        let (p1, e1) = pose(&s["to"], "to")?;
        let anchors: Vec<V3> = s["anchors"]
            .as_array()
            .ok_or("segments[].anchors")?
            .iter()
            .map(|a| vec3(a, "anchors"))
            .collect::<Result<_, _>>()?;
        let reported = |key: &str| margin(&s["margins"][key], key);
        let mut problem = |what: String| out.problems.push(format!("segment {k}: {what}"));
        if anchors.len() != m {
            return Err(format!(
                "segment {k}: {} anchors for {m} cables",
                anchors.len()
            ));
        }
        // Anchors inside their boxes; unmoved ones unchanged.
        for (i, a) in anchors.iter().enumerate() {
            let inside = match &reach {
                Some(r) => (0..3).all(|x| a[x] >= r[i].0[x] - 1e-12 && a[x] <= r[i].1[x] + 1e-12),
                None => norm(sub(*a, previous[i])) == 0.0,
            };
            if !inside {
                problem(format!(
                    "cable {}'s anchor {a:?} outside its reach box",
                    i + 1
                ));
            }
        }
        let moved = anchors.iter().zip(&previous).any(|(a, b)| a != b);
        let reconfigured = s["reconfigured"] == true;
        if moved && !reconfigured {
            problem("anchors moved without a reconfiguration".to_string());
        }

        // Anchor moves, where the walk reconfigured: each anchor at SAMPLES positions on
        // its way (one for an anchor that stays), the platform at `from`.
        let rot0 = rotation(e0);
        let mut move_least = f64::INFINITY;
        let mut move_step = 0.0f64;
        for i in (0..m).filter(|_| reconfigured) {
            let b = add(p0, apply(&rot0, cables[i].attachment));
            let n = if anchors[i] == previous[i] {
                1
            } else {
                SAMPLES
            };
            move_step = move_step.max(norm(sub(anchors[i], previous[i])) / (SAMPLES - 1) as f64);
            for j in 0..n {
                let a = lerp(previous[i], anchors[i], j as f64 / (SAMPLES - 1) as f64);
                for shape in &shapes {
                    move_least = move_least.min(segment_distance(a, b, shape));
                }
            }
        }
        out.anchor_move = out.anchor_move.min(move_least);
        let m_move = reported("anchor_move")?;
        if move_least < th.d_min - TOL {
            problem(format!(
                "an anchor move comes {move_least} m from an obstacle"
            ));
        }
        if reconfigured && !shapes.is_empty() {
            let r = move_least - th.d_min;
            if !(m_move <= r + TOL && r <= m_move + move_step / 2.0 + TOL) {
                problem(format!("anchor_move reported {m_move}, re-checked {r}"));
            }
        } else if m_move != f64::INFINITY {
            problem(format!(
                "anchor_move reported {m_move} where no anchor moved"
            ));
        }

        // Along the segment.
        let step = norm(sub(p1, p0)) / (SAMPLES - 1) as f64;
        let (mut cable_least, mut platform_least, mut pair_least, mut inside_most) =
            (f64::INFINITY, f64::INFINITY, f64::INFINITY, 0.0f64);
        for j in 0..SAMPLES {
            let f = j as f64 / (SAMPLES - 1) as f64;
            let (p, rot) = (lerp(p0, p1, f), rotation(lerp(e0, e1, f)));
            let tips: Vec<V3> = cables
                .iter()
                .map(|c| add(p, apply(&rot, c.attachment)))
                .collect();
            let centre = add(p, apply(&rot, box_center));
            for shape in &shapes {
                for c in 0..m {
                    cable_least = cable_least.min(segment_distance(anchors[c], tips[c], shape));
                }
                if let Some(h) = half {
                    platform_least = platform_least.min(box_distance(centre, h, &rot, shape));
                } else {
                    platform_least = platform_least.min(shape.distance(p));
                }
            }
            for a in 0..m {
                for b in a + 1..m {
                    if norm(sub(cables[a].attachment, cables[b].attachment)) < 1e-9 {
                        continue;
                    }
                    pair_least =
                        pair_least.min(segment_segment(anchors[a], tips[a], anchors[b], tips[b]));
                }
                if let Some(h) = half {
                    inside_most =
                        inside_most.max(length_inside(anchors[a], tips[a], centre, h, &rot));
                }
            }
            let (jm, w) = statics.at(p, &rot, &anchors, &cables);
            out.tension_poses += 1;
            if !tensions_exist(&jm, &w, &t_min, &t_max) {
                problem(format!("no tensions within bounds {f:.2} of the way along"));
            }
        }
        out.cable_obstacle = out.cable_obstacle.min(cable_least);
        out.platform_obstacle = out.platform_obstacle.min(platform_least);
        out.cable_cable = out.cable_cable.min(pair_least);
        out.cable_inside = out.cable_inside.max(inside_most);
        let mut agree = |key: &str, r: f64, two_sided: bool| -> Result<(), String> {
            let m = reported(key)?;
            if r < -TOL {
                problem(format!("{key}: re-checked margin {r} < 0"));
            }
            let ok = if r == f64::INFINITY {
                m == f64::INFINITY
            } else if two_sided {
                m <= r + TOL && r <= m + step / 2.0 + TOL
            } else {
                r <= m + TOL
            };
            if !ok {
                problem(format!("{key}: reported {m}, re-checked {r}"));
            }
            Ok(())
        };
        agree("cable_obstacle", cable_least - th.d_min, true)?;
        agree("platform_obstacle", platform_least, true)?;
        agree("cable_cable", pair_least - th.d_cable, false)?;
        agree("cable_platform", -inside_most, false)?;
        for key in ["tension_low", "tension_high"] {
            if reported(key)? < 0.0 {
                problem(format!("{key} reported < 0"));
            }
        }
        // The reported tensions at `k+1` balance with this file's `J` and keep their bounds.
        let rot1 = rotation(e1);
        let (jm, w) = statics.at(p1, &rot1, &anchors, &cables);
        let t: Vec<f64> = s["tensions"]
            .as_array()
            .ok_or("segments[].tensions")?
            .iter()
            .map(|x| num(x, "tensions"))
            .collect::<Result<_, _>>()?;
        let scale = t_max.iter().fold(1.0f64, |a, b| a.max(b.abs()));
        for (r, row) in jm.iter().enumerate() {
            let residual = row.iter().zip(&t).map(|(a, b)| a * b).sum::<f64>() + w[r];
            if residual.abs() > 1e-6 * scale {
                problem(format!(
                    "tensions at point {} leave a residual {residual} in row {r}",
                    k + 1
                ));
            }
        }
        for (i, t) in t.iter().enumerate() {
            if *t < t_min[i] - 1e-9 * scale || *t > t_max[i] + 1e-9 * scale {
                problem(format!(
                    "t{} = {t} outside [{}, {}]",
                    i + 1,
                    t_min[i],
                    t_max[i]
                ));
            }
        }
        previous = anchors;
    }
    Ok(out)
}

/// The largest coordinate difference between two poses (m and rad alike).
fn pose_gap(a: (V3, V3), b: &[f64; 6]) -> f64 {
    let x = [a.0[0], a.0[1], a.0[2], a.1[0], a.1[1], a.1[2]];
    x.iter()
        .zip(b)
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max)
}

/// Whether `segments` (`cdpr run --json`'s) walk exactly `route`, the path's points as
/// `[x, y, z, α, β, γ]` (m, rad): `route.len() − 1` segments, segment `k` with index `k`
/// from point `k` to point `k+1`, each starting where the one before ended, the first at
/// the route's start and the last at its end. Returns every disagreement (none when the
/// walk covers the route); positions and angles agree to [`TOL`].
///
/// # Errors
/// A segment's `index`, `from` or `to` missing or of the wrong type.
pub fn check_route(segments: &[Value], route: &[[f64; 6]]) -> Result<Vec<String>, String> {
    let mut problems = Vec::new();
    if route.len() < 2 {
        problems.push(format!(
            "the route has {} point(s): nothing to walk",
            route.len()
        ));
    }
    let expected = route.len().saturating_sub(1);
    if segments.is_empty() {
        problems.push("the walk has no segment".to_string());
    }
    if segments.len() != expected {
        problems.push(format!(
            "{} segment(s) for a route of {} points ({expected} expected)",
            segments.len(),
            route.len()
        ));
    }
    let mut previous_to: Option<(V3, V3)> = None;
    for (k, s) in segments.iter().enumerate() {
        let index = s["index"].as_u64().ok_or("segments[].index")?;
        let from = pose(&s["from"], "from")?;
        let to = pose(&s["to"], "to")?;
        if index != k as u64 {
            problems.push(format!(
                "segment at position {k} has index {index}: out of order"
            ));
        }
        if let Some(p) = previous_to {
            let x = [p.0[0], p.0[1], p.0[2], p.1[0], p.1[1], p.1[2]];
            let gap = pose_gap(from, &x);
            if gap > TOL {
                problems.push(format!(
                    "segment {index}: starts {gap} away from where segment {} ended (a gap)",
                    k - 1
                ));
            }
        }
        for (end, at, j) in [("from", from, k), ("to", to, k + 1)] {
            match route.get(j) {
                Some(r) if pose_gap(at, r) > TOL => problems.push(format!(
                    "segment {index}: `{end}` is {} away from the route's point {j}",
                    pose_gap(at, r)
                )),
                None => problems.push(format!(
                    "segment {index}: `{end}` beyond the route's {} points",
                    route.len()
                )),
                _ => {}
            }
        }
        previous_to = Some(to);
    }
    if let (Some(first), Some(start)) = (segments.first(), route.first()) {
        if pose_gap(pose(&first["from"], "from")?, start) > TOL {
            problems.push("the walk does not start at the route's start".to_string());
        }
    }
    if let (Some(last), Some(goal)) = (segments.last(), route.last()) {
        if pose_gap(pose(&last["to"], "to")?, goal) > TOL {
            problems.push("the walk does not end at the route's goal".to_string());
        }
    }
    Ok(problems)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    /// A straight route of `n` points along x.
    fn route(n: usize) -> Vec<[f64; 6]> {
        (0..n)
            .map(|k| [0.1 * k as f64, 0.5, 1.0, 0.0, 0.0, 0.0])
            .collect()
    }

    /// The segments that walk `route` exactly (only the fields `check_route` reads).
    fn walked(route: &[[f64; 6]]) -> Vec<Value> {
        route
            .windows(2)
            .enumerate()
            .map(|(k, w)| json!({ "index": k, "from": w[0], "to": w[1] }))
            .collect()
    }

    #[test]
    fn a_convex_obstacle_is_read_not_refused() {
        let scene = json!({ "obstacles": [
            { "convex": { "points": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]] } },
            { "sphere": { "center": [5, 0, 0], "radius": 1 } },
        ] });
        let shapes = obstacles(&scene).unwrap();
        assert!(matches!(&shapes[0], Shape::Hull(p) if p.len() == 4));
        assert!((shapes[0].distance([-1.0, 0.0, 0.0]) - 1.0).abs() < 1e-14);
        let bad = json!({ "obstacles": [{ "convex": { "points": [[0, 0]] } }] });
        assert!(obstacles(&bad).is_err());
    }

    #[test]
    fn a_walk_covering_the_route_passes() {
        let r = route(5);
        assert_eq!(check_route(&walked(&r), &r).unwrap(), Vec::<String>::new());
    }

    #[test]
    fn an_empty_walk_fails() {
        let p = check_route(&[], &route(5)).unwrap();
        assert!(p.iter().any(|p| p == "the walk has no segment"), "{p:?}");
        assert!(p.iter().any(|p| p.starts_with("0 segment(s)")), "{p:?}");
    }

    #[test]
    fn a_gapped_walk_fails() {
        // Segment 2 dropped and the rest renumbered: 1 ends at point 2, 2 starts at point 3.
        let r = route(6);
        let mut s = walked(&r);
        s.remove(2);
        for (k, x) in s.iter_mut().enumerate() {
            x["index"] = json!(k);
        }
        let p = check_route(&s, &r).unwrap();
        assert!(
            p.iter()
                .any(|p| p.starts_with("segment 2: starts") && p.ends_with("(a gap)")),
            "{p:?}"
        );
        assert!(p.iter().any(|p| p.starts_with("4 segment(s)")), "{p:?}");
        // A gap with the count kept: segment 2 moved off the route by 1 cm.
        let mut s = walked(&r);
        s[2]["from"][1] = json!(0.51);
        let p = check_route(&s, &r).unwrap();
        assert!(p.iter().any(|p| p.contains("(a gap)")), "{p:?}");
        assert!(
            p.iter().any(|p| p.starts_with("segment 2: `from`")),
            "{p:?}"
        );
    }

    #[test]
    fn a_truncated_or_shifted_walk_fails() {
        let r = route(6);
        let mut s = walked(&r);
        s.pop();
        let p = check_route(&s, &r).unwrap();
        assert!(
            p.iter()
                .any(|p| p == "the walk does not end at the route's goal"),
            "{p:?}"
        );
        // Dropping the first segment instead: the walk starts at point 1.
        let s: Vec<Value> = walked(&r)[1..].to_vec();
        let p = check_route(&s, &r).unwrap();
        assert!(
            p.iter()
                .any(|p| p == "the walk does not start at the route's start"),
            "{p:?}"
        );
        assert!(p.iter().any(|p| p.contains("out of order")), "{p:?}");
        // A route of one point has nothing to walk.
        let p = check_route(&[], &route(1)).unwrap();
        assert!(p.iter().any(|p| p.contains("nothing to walk")), "{p:?}");
    }
}
