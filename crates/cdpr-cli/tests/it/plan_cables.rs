//! `cdpr plan --cables` on fixtures/s6_column.json (a fixed-anchor 4-cable robot, a column
//! between start and goal): without the flag a cable passes through the column, with it
//! every cable keeps `D_min`, re-checked here every millimetre with this file's own
//! point–cylinder distance; and settings a plan does not read are reported.

use crate::common::*;

use nalgebra::Vector3;
use serde_json::Value;

/// Sampling step along the path and along each cable, m.
const H: f64 = 1e-3;

/// Signed distance from `p` to the solid cylinder of axis `a → b` and radius `r`
/// (negative inside).
fn point_cylinder(p: &Vector3<f64>, a: &Vector3<f64>, b: &Vector3<f64>, r: f64) -> f64 {
    let len = (b - a).norm();
    let u = (b - a) / len;
    let t = (p - a).dot(&u);
    let radial = (p - a - u * t).norm();
    if (0.0..=len).contains(&t) {
        if radial >= r {
            radial - r
        } else {
            -(r - radial).min(t).min(len - t)
        }
    } else {
        let axial = if t < 0.0 { -t } else { t - len };
        if radial <= r {
            axial
        } else {
            ((radial - r).powi(2) + axial.powi(2)).sqrt()
        }
    }
}

struct Column {
    a: Vector3<f64>,
    b: Vector3<f64>,
    r: f64,
}

fn v3(v: &Value) -> Vector3<f64> {
    let n = numbers(v);
    Vector3::new(n[0], n[1], n[2])
}

/// A cable's fixed anchor and its attachment on the platform, m.
type Cable = (Vector3<f64>, Vector3<f64>);

/// The fixture's anchors and attachments, and its one cylinder.
fn s6() -> (Vec<Cable>, Column) {
    let text = std::fs::read_to_string(fixture("s6_column.json")).unwrap();
    let doc: Value = serde_json::from_str(&text).unwrap();
    let cables = doc["robot"]["cables"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| (v3(&c["anchor"]), v3(&c["attachment"])))
        .collect();
    let c = &doc["obstacles"][0]["cylinder"];
    let column = Column {
        a: v3(&c["a"]),
        b: v3(&c["b"]),
        r: c["radius"].as_f64().unwrap(),
    };
    (cables, column)
}

/// The least signed distance from the segment `[p, q]` to the column: the signed
/// distance to a convex body is convex along a segment, so a ternary search finds its
/// minimum (to about 1e-10 of the segment's length).
fn segment_column(p: &Vector3<f64>, q: &Vector3<f64>, col: &Column) -> f64 {
    let f = |s: f64| point_cylinder(&p.lerp(q, s), &col.a, &col.b, col.r);
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..60 {
        let (m1, m2) = (lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0);
        if f(m1) <= f(m2) {
            hi = m2;
        } else {
            lo = m1;
        }
    }
    f(0.5 * (lo + hi)).min(f(0.0)).min(f(1.0))
}

/// A lower bound of the least cable–column distance along `path`, and the sampled
/// minimum: the platform placed every `H` along each segment, each cable's own minimum
/// there; between two samples no cable point moves more than `H` (fixed anchors, a
/// translation), so the sampled minimum less `H` bounds the true one from below.
fn least_cable_distance(path: &[Vector3<f64>]) -> (f64, f64) {
    let (cables, col) = s6();
    let mut least = f64::INFINITY;
    for pair in path.windows(2) {
        let n = ((pair[1] - pair[0]).norm() / H).ceil().max(1.0) as usize;
        for k in 0..=n {
            let p = pair[0].lerp(&pair[1], k as f64 / n as f64);
            for (anchor, attachment) in &cables {
                least = least.min(segment_column(anchor, &(p + attachment), &col));
            }
        }
    }
    (least - H, least)
}

fn path_of(v: &Value) -> Vec<Vector3<f64>> {
    v["path"].as_array().unwrap().iter().map(v3).collect()
}

#[test]
fn the_distance_code_is_right_on_known_points() {
    let (a, b) = (Vector3::zeros(), Vector3::new(0.0, 0.0, 2.0));
    let d = |x: f64, y: f64, z: f64| point_cylinder(&Vector3::new(x, y, z), &a, &b, 0.5);
    assert!((d(1.0, 0.0, 1.0) - 0.5).abs() < 1e-15);
    assert!((d(0.0, 0.0, 3.0) - 1.0).abs() < 1e-15);
    assert!((d(0.8, 0.0, -0.4) - 0.5).abs() < 1e-15); // the rim: √(0.3² + 0.4²)
    assert!((d(0.4, 0.0, 1.0) + 0.1).abs() < 1e-15);
    assert!((d(0.0, 0.0, 0.05) + 0.05).abs() < 1e-15);
    let col = Column { a, b, r: 0.5 };
    // A segment passing 1 m from the axis, and one through the body.
    let s = segment_column(
        &Vector3::new(-2.0, 1.0, 1.0),
        &Vector3::new(2.0, 1.0, 1.0),
        &col,
    );
    assert!((s - 0.5).abs() < 1e-9, "{s}");
    let s = segment_column(
        &Vector3::new(-2.0, 0.0, 1.0),
        &Vector3::new(2.0, 0.0, 1.0),
        &col,
    );
    assert!((s + 0.5).abs() < 1e-9, "{s}");
}

#[test]
fn without_cables_a_cable_passes_through_the_column() {
    let v = json_of(&cdpr(&["plan", &fixture("s6_column.json"), "--json"]));
    assert_eq!(v["cables_checked"], false);
    let (_, sampled) = least_cable_distance(&path_of(&v));
    // A cable position with points inside the column: it does pass through it.
    assert!(sampled < 0.0, "{sampled}");
    // cdpr's own exact figure agrees that the cables are not clear.
    assert!(v["cable_clearance"].as_f64().unwrap() < 0.0, "{v}");
    // The fixture's reconfig section is reported, not silently ignored.
    let unused = v["unused_settings"].as_array().unwrap();
    assert_eq!(unused[0]["setting"], "reconfig", "{unused:?}");
}

#[test]
fn with_cables_every_cable_keeps_d_min_every_millimetre() {
    for extra in [
        &[][..],
        &["--shortcut", "taut"][..],
        &["--static-feasibility"][..],
    ] {
        let mut args = vec!["plan", "s6", "--cables", "--json"];
        let file = fixture("s6_column.json");
        args[1] = &file;
        args.extend_from_slice(extra);
        let out = cdpr(&args);
        let v = json_of(&out);
        assert_eq!(v["cables_checked"], true);
        assert_eq!(
            v["tensions_checked"],
            extra.contains(&"--static-feasibility")
        );
        let required = v["cable_clearance_required"].as_f64().unwrap();
        assert!(required >= 0.02, "{required}");
        let (bound, _) = least_cable_distance(&path_of(&v));
        assert!(bound >= 0.02, "{extra:?}: {bound}");
        let exact = v["cable_clearance"].as_f64().unwrap();
        assert!(exact >= required - 1e-9, "{extra:?}: {exact}");
        // The bound is below the exact minimum, and not far below it.
        assert!(
            bound <= exact + 1e-9 && exact - bound < 1.5 * H,
            "{bound} {exact}"
        );
        // Planned with the cables, the reconfig section is read: nothing reported.
        assert!(v["unused_settings"].as_array().unwrap().is_empty(), "{v}");
        assert!(
            out.stderr.is_empty(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

#[test]
fn unused_settings_are_warned_on_stderr_and_listed() {
    let dir = std::env::temp_dir().join(format!("cdpr-unused-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut doc: Value =
        serde_json::from_str(&std::fs::read_to_string(fixture("s6_column.json")).unwrap()).unwrap();
    doc["planner"]["algorithm"] = "rrt_star".into();
    doc["planner"]["eta"] = 2.0.into();
    doc["reconfig"]["particles"] = 10.into();
    let file = dir.join("s6.json");
    std::fs::write(&file, doc.to_string()).unwrap();
    let file = file.display().to_string();
    let out = cdpr(&["plan", &file, "--json"]);
    let v = json_of(&out);
    let listed: Vec<&str> = v["unused_settings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|u| u["setting"].as_str().unwrap())
        .collect();
    assert_eq!(listed, ["planner.eta", "reconfig"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("warning: planner.eta is not used"),
        "{stderr}"
    );
    // With the cables, `reconfig` is read but `particles` is a swarm setting.
    let v = json_of(&cdpr(&["plan", &file, "--cables", "--json"]));
    assert_eq!(
        v["unused_settings"][1]["setting"], "reconfig.particles",
        "{v}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `cdpr run` on the fixed-anchor robot plans without the cables (the fixture leaves
/// `cable_aware_planning` off), so a cable meets the column; with no reach boxes there is
/// nothing to search, and the message says the fixed anchors fail — not that a search
/// inside reach boxes found nothing.
#[test]
fn run_on_fixed_anchors_blames_the_fixed_anchors_not_a_search() {
    let out = cdpr(&["run", &fixture("s6_column.json"), "--time-limit", "600"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("the robot's fixed anchors (it has no reach boxes) do not meet"),
        "{stderr}"
    );
    assert!(!stderr.contains("inside the reach boxes"), "{stderr}");
}
