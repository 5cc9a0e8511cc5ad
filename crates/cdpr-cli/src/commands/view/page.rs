//! The page: the scene's geometry and everything computed for it as one JSON blob, and
//! the HTML file that carries the blob, three.js and the viewer script.

use super::inputs::{Plan, Reach, Run, WorkspaceMap};
use super::timeline::{Settings, Timeline};
use cdpr_model::{Aabb, Obstacle, Pose, Scene};
use nalgebra::Vector3;
use serde_json::{Value, json};
use std::path::Path;

/// The page's skeleton, with `{{TITLE}}`, `{{DATA}}`, `{{THREE}}` and `{{VIEWER}}`.
const TEMPLATE: &str = include_str!("../../view/template.html");
/// three.js and OrbitControls, bundled by `viewer/build.mjs` (see `viewer/package.json`).
pub const THREE_BUNDLE: &str = include_str!("../../view/three.min.js");
/// The viewer script.
pub const VIEWER: &str = include_str!("../../view/viewer.js");

/// Everything the page shows.
#[derive(Debug)]
pub struct Blob<'a> {
    /// The scene (robot, obstacles, workspace, task).
    pub scene: &'a Scene,
    /// Its file.
    pub scene_file: &'a Path,
    /// Its fingerprint.
    pub fingerprint: &'a str,
    /// `--plan`.
    pub plan: Option<&'a Plan>,
    /// `--run`.
    pub run: Option<&'a Run>,
    /// `--workspace`.
    pub map: Option<&'a WorkspaceMap>,
    /// The slider's samples.
    pub timeline: &'a Timeline,
    /// Their numbers and the tension range ([`Timeline::evaluate`]).
    pub evaluated: (Value, Option<[f64; 2]>),
    /// D_min, x_lower and the tension policy.
    pub settings: &'a Settings,
}

fn aabb(b: &Aabb) -> Value {
    json!({ "min": b.min.as_slice(), "max": b.max.as_slice() })
}

/// An obstacle in the terms three.js builds it from: centre, unit axis and length for
/// the axial shapes, the rotation matrix (row by row) of a box.
fn obstacle(o: &Obstacle) -> Value {
    let axial = |kind: &str, a: &Vector3<f64>, b: &Vector3<f64>, radius: f64| {
        let d = b - a;
        json!({
            "kind": kind,
            "center": ((a + b) * 0.5).as_slice(),
            "axis": (d / d.norm()).as_slice(),
            "length": d.norm(),
            "radius": radius,
        })
    };
    match o {
        Obstacle::Cylinder(c) => axial("cylinder", &c.a, &c.b, c.radius),
        Obstacle::Capsule(c) => axial("capsule", &c.a, &c.b, c.radius),
        Obstacle::Sphere(s) => {
            json!({ "kind": "sphere", "center": s.center.as_slice(), "radius": s.radius })
        }
        Obstacle::Cuboid(b) => {
            let r = Pose::new(b.center, b.euler_deg.map(f64::to_radians)).rotation();
            json!({
                "kind": "box",
                "center": b.center.as_slice(),
                "half_extents": b.half_extents.as_slice(),
                "rotation": r.transpose().as_slice(),
            })
        }
        Obstacle::Convex(c) => json!({
            "kind": "convex",
            "points": c.points.iter().map(|p| p.as_slice().to_vec()).collect::<Vec<_>>(),
        }),
    }
}

fn path_points(points: &[Vector3<f64>]) -> Value {
    json!(points.iter().map(|p| [p.x, p.y, p.z]).collect::<Vec<_>>())
}

/// `x` to `digits` significant digits (the point cloud's size; display only).
fn round_sig(x: f64, digits: usize) -> f64 {
    format!("{x:.*e}", digits.saturating_sub(1))
        .parse()
        .unwrap_or(x)
}

/// The unit of a workspace condition's margin, by its name (issue 14's conventions).
fn margin_unit(condition: &str) -> &'static str {
    match condition {
        "static" | "wrench-feasible" | "wrench_feasible" | "wrench-closure" | "wrench_closure" => {
            "N"
        }
        "interference" => "m",
        "stiffness" => "N/m",
        _ => "",
    }
}

/// The verdict names of [`workspace_map`]'s `verdict` codes.
const VERDICTS: [&str; 5] = [
    "infeasible",
    "feasible",
    "after_reconfiguration",
    "none_found",
    "proven_none",
];

/// The map as the page draws it: positions (flat x, y, z list, µm), per condition its
/// verdicts (0/1), margins and their range, and one verdict code per pose — every
/// condition holds (1) or not (0), or with `reconfigurable` that map's verdict.
fn workspace_map(map: &WorkspaceMap) -> Value {
    let positions: Vec<f64> = map
        .poses
        .iter()
        .flat_map(|p| p[..3].iter().map(|x| (x * 1e6).round() / 1e6))
        .collect();
    let conditions: Vec<Value> = map
        .conditions
        .iter()
        .map(|(name, c)| {
            let lo = c.margin.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = c.margin.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            json!({
                "name": name,
                "unit": margin_unit(name),
                "feasible": c.feasible.iter().map(|&f| u8::from(f)).collect::<Vec<_>>(),
                "margin": c.margin.iter().map(|&m| round_sig(m, 6)).collect::<Vec<_>>(),
                "range": if lo <= hi { json!([lo, hi]) } else { Value::Null },
            })
        })
        .collect();
    let verdict: Vec<u8> = match &map.reconfigurable {
        Some(r) => r
            .iter()
            .map(|v| match v {
                Reach::Fixed => 1,
                Reach::AfterReconfiguration => 2,
                Reach::NoneFound => 3,
                Reach::ProvenNone => 4,
            })
            .collect(),
        None => (0..map.poses.len())
            .map(|i| u8::from(map.conditions.values().all(|c| c.feasible[i])))
            .collect(),
    };
    json!({
        "positions": positions,
        "conditions": conditions,
        "verdict": verdict,
        "verdict_names": VERDICTS,
        "reconfigurable": map.reconfigurable.is_some(),
    })
}

impl Blob<'_> {
    /// The page's data.
    pub fn to_json(&self) -> Value {
        let scene = self.scene;
        let robot = &scene.robot;
        let g = robot.gravity;
        let up = if g.norm() > 0.0 {
            -g / g.norm()
        } else {
            Vector3::z()
        };
        // The lines: the run's paths and the plan's, each labelled with where it is from.
        let mut paths = Vec::new();
        for (from, p) in [("run", self.run.map(|r| &r.plan)), ("plan", self.plan)] {
            let Some(p) = p else { continue };
            if let Some(raw) = &p.raw_path {
                paths.push(json!({ "kind": "raw", "from": from, "label": format!("raw path ({from})"), "points": path_points(raw) }));
            }
            if let Some(path) = &p.path {
                let how = if p.shortcut.is_empty() {
                    String::new()
                } else {
                    format!(", {}", p.shortcut)
                };
                paths.push(json!({ "kind": "shortcut", "from": from, "label": format!("shortened path ({from}{how})"), "points": path_points(path) }));
            }
        }
        let paths_of = self.plan.or(self.run.map(|r| &r.plan));
        let timeline = self.timeline;
        let source = match (self.run, timeline.path_points.is_empty()) {
            (Some(_), _) => "run",
            (None, false) => "plan",
            (None, true) => "pose",
        };
        // The scene format's (snake-case) name of the policy.
        let policy = serde_json::to_value(self.settings.policy).unwrap_or_default();
        let x_lower = paths_of
            .and_then(|p| p.x_lower)
            .unwrap_or(self.settings.x_lower);
        let (ref samples, tension_range) = self.evaluated;
        let workspace_points = self.map.map_or(0, |m| m.poses.len());
        json!({
            "version": 1,
            "title": robot.name,
            "scene_file": self.scene_file.file_name().map(|f| f.to_string_lossy().into_owned()),
            "fingerprint": self.fingerprint,
            "motion": robot.motion,
            "up": up.as_slice(),
            "workspace": scene.workspace.as_ref().map(aabb),
            "platform_box": robot.platform.box_size.map(|b| b.as_slice().to_vec()),
            "platform_box_center": robot.platform.box_center.as_slice(),
            "cables": robot.cable_count(),
            "t_bounds": robot.cables.iter().map(|c| [c.t_min, c.t_max]).collect::<Vec<_>>(),
            "reach": robot.reach.as_ref().map(|r| r.iter().map(aabb).collect::<Vec<_>>()),
            "obstacles": scene.obstacles.iter().map(obstacle).collect::<Vec<_>>(),
            "task": scene.task.as_ref().map(|t| json!({ "start": t.start.as_slice(), "goal": t.goal.as_slice() })),
            "d_min": self.settings.d_min,
            "x_lower": x_lower,
            "tension_policy": policy,
            "plan_status": paths_of.map(|p| p.status.clone()),
            "paths": paths,
            "source": source,
            "path_points": timeline.path_points.iter().map(|p| p.position.as_slice().to_vec()).collect::<Vec<_>>(),
            "anchor_sets": timeline.anchor_sets.iter().map(|s| s.iter().map(|a| [a.x, a.y, a.z]).collect::<Vec<_>>()).collect::<Vec<_>>(),
            "reconfigurations": timeline.reconfigurations.iter().map(|r| json!({ "point": r.point, "anchor_set": r.anchor_set })).collect::<Vec<_>>(),
            "timeline": samples,
            "tension_range": tension_range,
            "workspace_map": self.map.map(workspace_map),
            "summary": {
                "cables": robot.cable_count(),
                "obstacles": scene.obstacles.len(),
                "pathPoints": timeline.path_points.len(),
                "reconfigurations": timeline.reconfigurations.len(),
                "workspacePoints": workspace_points,
            },
        })
    }
}

/// JSON text made safe inside a `<script>` element: `<`, `>` and `&` (so neither
/// `</script>` nor `<!--` can occur) and the line separators U+2028, U+2029 written as
/// `\uXXXX` escapes, which can only occur inside JSON strings, where they mean the same.
pub fn escape_script_json(json: &str) -> String {
    let mut out = String::with_capacity(json.len());
    for c in json.chars() {
        match c {
            '<' => out.push_str("\\u003c"),
            '>' => out.push_str("\\u003e"),
            '&' => out.push_str("\\u0026"),
            '\u{2028}' => out.push_str("\\u2028"),
            '\u{2029}' => out.push_str("\\u2029"),
            c => out.push(c),
        }
    }
    out
}

/// Text made safe in HTML content.
fn escape_html(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The page: [`TEMPLATE`] with its four markers filled in, each once, in order (so
/// nothing inserted is searched for a marker again).
pub fn html(title: &str, blob: &Value) -> String {
    let parts = [
        ("{{TITLE}}", escape_html(title)),
        ("{{DATA}}", escape_script_json(&blob.to_string())),
        ("{{THREE}}", THREE_BUNDLE.to_string()),
        ("{{VIEWER}}", VIEWER.to_string()),
    ];
    let mut out = String::new();
    let mut rest = TEMPLATE;
    for (marker, text) in parts {
        let (before, after) = rest.split_once(marker).unwrap_or((rest, ""));
        out.push_str(before);
        out.push_str(&text);
        rest = after;
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn script_json_escapes_what_would_end_the_script_and_parses_back_the_same() {
        let nasty = "a</script><!-- b & c\u{2028}d\u{2029}e>";
        let blob = json!({ "title": nasty, "n": [1.5, -2] });
        let text = escape_script_json(&blob.to_string());
        for bad in ["<", ">", "\u{2028}", "\u{2029}"] {
            assert!(!text.contains(bad), "{bad:?} left in {text}");
        }
        let back: Value = serde_json::from_str(&text).unwrap();
        assert_eq!(back, blob);
    }

    #[test]
    fn the_page_has_each_part_once_in_order_and_nothing_ends_a_script_early() {
        let page = html("S1 <robot>", &json!({ "title": "</script>" }));
        assert!(page.contains("<title>cdpr view: S1 &lt;robot&gt;</title>"));
        for marker in ["{{TITLE}}", "{{DATA}}", "{{THREE}}", "{{VIEWER}}"] {
            assert!(
                TEMPLATE.contains(marker),
                "{marker} missing from the template"
            );
        }
        // Exactly the template's own three closing tags: the data, three.js, the viewer.
        assert_eq!(page.matches("</script>").count(), 3);
        for asset in [THREE_BUNDLE, VIEWER] {
            let lower = asset.to_ascii_lowercase();
            assert!(!lower.contains("</script") && !lower.contains("<!--"));
        }
        let data = page.find("{\"title\"").unwrap();
        let three = page.find(THREE_BUNDLE).unwrap();
        let viewer = page.find(VIEWER).unwrap();
        assert!(data < three && three < viewer);
    }

    #[test]
    fn the_bundle_exports_every_three_name_the_viewer_uses() {
        let entry = include_str!("../../../viewer/entry.js");
        let mut used: Vec<&str> = VIEWER
            .split("THREE.")
            .skip(1)
            .map(|s| {
                s.split(|c: char| !c.is_ascii_alphanumeric() && c != '_')
                    .next()
                    .unwrap_or("")
            })
            .collect();
        used.sort_unstable();
        used.dedup();
        assert!(used.len() > 10, "the viewer uses three.js: {used:?}");
        let exported = |name: &str| {
            entry
                .split(|c: char| !c.is_ascii_alphanumeric() && c != '_')
                .any(|w| w == name)
        };
        let missing: Vec<&&str> = used.iter().filter(|n| !exported(n)).collect();
        assert!(
            missing.is_empty(),
            "viewer/entry.js does not export {missing:?}"
        );
    }

    #[test]
    fn significant_digits_round_as_printed() {
        assert_eq!(round_sig(0.123456789, 6), 0.123457);
        assert_eq!(round_sig(-1234.5678, 3), -1230.0);
        assert_eq!(round_sig(0.0, 6), 0.0);
    }
}
