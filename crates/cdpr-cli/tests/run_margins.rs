//! `cdpr run --json` on fixtures/s1_story.json: every segment carries its seven margins,
//! all ≥ 0 or "unbounded", and an independent re-check — its own sampling and its own
//! distance code, not the library's — agrees that every cable keeps D_min from the
//! cylinder and every tension lies within its bounds.

mod common;
use common::*;

use serde_json::Value;

type V3 = [f64; 3];

fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn at(p: V3, d: V3, s: f64) -> V3 {
    [p[0] + s * d[0], p[1] + s * d[1], p[2] + s * d[2]]
}

/// The distance from `p` to the solid cylinder of axis `a b` and radius `r`, written here
/// independently of cdpr-collide: radial and axial parts outside the side and the caps.
fn cylinder_distance(p: V3, a: V3, b: V3, r: f64) -> f64 {
    let axis = sub(b, a);
    let len = dot(axis, axis).sqrt();
    let u = [axis[0] / len, axis[1] / len, axis[2] / len];
    let t = dot(sub(p, a), u);
    let off = sub(sub(p, a), [t * u[0], t * u[1], t * u[2]]);
    let radial = (dot(off, off).sqrt() - r).max(0.0);
    let axial = if t < 0.0 {
        -t
    } else if t > len {
        t - len
    } else {
        0.0
    };
    radial.hypot(axial)
}

/// The distance from the segment `p q` to the cylinder: the distance to a convex set is
/// convex along a segment, so a ternary search finds its minimum.
fn cable_cylinder_distance(p: V3, q: V3, a: V3, b: V3, r: f64) -> f64 {
    let d = sub(q, p);
    let f = |s: f64| cylinder_distance(at(p, d, s), a, b, r);
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for _ in 0..200 {
        let (m1, m2) = (lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0);
        if f(m1) <= f(m2) {
            hi = m2;
        } else {
            lo = m1;
        }
    }
    f(0.0).min(f(1.0)).min(f(0.5 * (lo + hi)))
}

fn v3(v: &Value) -> V3 {
    let a = v.as_array().unwrap();
    [
        a[0].as_f64().unwrap(),
        a[1].as_f64().unwrap(),
        a[2].as_f64().unwrap(),
    ]
}

#[test]
fn every_served_segment_has_seven_margins_and_the_re_check_agrees() {
    let file = fixture("s1_story.json");
    let scene: Value = serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
    // A debug build on a busy machine walks for longer than the default 10 s budget.
    let out = cdpr(&["run", &file, "--json", "--time-limit", "600"]);
    let v = json_of(&out);
    let segments = v["segments"].as_array().unwrap();
    assert!(!segments.is_empty());
    let keys = [
        "cable_obstacle",
        "cable_cable",
        "cable_platform",
        "tension_low",
        "tension_high",
        "anchor_move",
        "platform_obstacle",
    ];
    for s in segments {
        let m = s["margins"].as_object().unwrap();
        assert_eq!(m.len(), 7, "{m:?}");
        for k in keys {
            let x = &m[k];
            assert!(
                x == "unbounded" || x.as_f64().is_some_and(|x| x >= 0.0),
                "segment {}: {k} = {x}",
                s["index"]
            );
        }
        // No anchor moved: its margin does not apply.
        if s["reconfigured"] == false {
            assert_eq!(m["anchor_move"], "unbounded");
        }
    }

    // The independent re-check: every cable at 101 poses per segment, its exact distance
    // to the cylinder by this file's own code.
    let cyl = &scene["obstacles"][0]["cylinder"];
    let (a, b, r) = (
        v3(&cyl["a"]),
        v3(&cyl["b"]),
        cyl["radius"].as_f64().unwrap(),
    );
    let d_min = scene["reconfig"]["d_min"].as_f64().unwrap();
    let cables = scene["robot"]["cables"].as_array().unwrap();
    assert_eq!(
        scene["task"]["euler_deg"],
        serde_json::json!([0.0, 0.0, 0.0])
    );
    let mut least = f64::INFINITY;
    for s in segments {
        let (from, to) = (&s["from"], &s["to"]);
        let anchors = s["anchors"].as_array().unwrap();
        for j in 0..=100 {
            let f = j as f64 / 100.0;
            let p: V3 = std::array::from_fn(|k| {
                let (x0, x1) = (from[k].as_f64().unwrap(), to[k].as_f64().unwrap());
                x0 + f * (x1 - x0)
            });
            for (i, c) in cables.iter().enumerate() {
                let attach = v3(&c["attachment"]);
                let tip = [p[0] + attach[0], p[1] + attach[1], p[2] + attach[2]];
                let d = cable_cylinder_distance(v3(&anchors[i]), tip, a, b, r);
                least = least.min(d);
            }
        }
        for (i, t) in s["tensions"].as_array().unwrap().iter().enumerate() {
            let t = t.as_f64().unwrap();
            let (lo, hi) = (
                cables[i]["t_min"].as_f64().unwrap(),
                cables[i]["t_max"].as_f64().unwrap(),
            );
            assert!(
                t >= lo - 1e-9 && t <= hi + 1e-9,
                "segment {}: t{} = {t}",
                s["index"],
                i + 1
            );
        }
    }
    assert!(
        least >= d_min,
        "re-checked least cable clearance {least} < D_min {d_min}"
    );
}

#[test]
fn the_independent_distance_is_right_on_known_cases() {
    let (a, b, r) = ([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], 0.25);
    // Beside the side, beyond a cap, off a cap's rim, and a segment passing over it.
    assert!((cylinder_distance([0.5, 1.0, 0.0], a, b, r) - 0.75).abs() < 1e-12);
    assert!((cylinder_distance([-2.0, 0.1, 0.0], a, b, r) - 2.0).abs() < 1e-12);
    assert!((cylinder_distance([2.0, 0.0, 1.25], a, b, r) - 2f64.sqrt()).abs() < 1e-12);
    let d = cable_cylinder_distance([-1.0, 0.0, 1.0], [2.0, 0.0, 1.0], a, b, r);
    assert!((d - 0.75).abs() < 1e-9, "{d}");
}
