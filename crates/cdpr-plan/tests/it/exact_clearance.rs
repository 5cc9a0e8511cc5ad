//! `cdpr plan`'s `min_clearance` on S4 (fixtures/s4_clutter.json) is the exact least
//! distance of the platform along every segment — the swept box's distance — not the
//! least of samples: it is at most every 1 mm sample, within 12 µm below their least,
//! and equal (to 1e-9 m) to an independent dense minimisation with parry's own distance.

use cdpr_collide::Collider;
use cdpr_model::obstacle::Obstacle;
use cdpr_model::scene::{parse_section, read_file};
use cdpr_model::{Pose, Scene};
use cdpr_plan::{PlannerSettings, PlannerStatus, ShortcutMethod, plan_scene};
use nalgebra::{Matrix3, Vector3};
use parry3d_f64::math::{Mat3, Pose as Iso, Rotation, Vector};
use parry3d_f64::shape::Cuboid;

fn iso(t: &Vector3<f64>, r: &Matrix3<f64>) -> Iso {
    let q = Rotation::from_mat3(&Mat3::from_cols_slice(r.as_slice())).normalize();
    Iso::from_parts(Vector::new(t.x, t.y, t.z), q)
}

/// The least of `f` over `[0, 1]` for a convex `f`, by golden-section search to an
/// interval of 1e-13, ends included.
fn golden_min(f: impl Fn(f64) -> f64) -> f64 {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    let (mut x1, mut x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
    let (mut f1, mut f2) = (f(x1), f(x2));
    while hi - lo > 1e-13 {
        if f1 <= f2 {
            hi = x2;
            (x2, f2) = (x1, f1);
            x1 = hi - g * (hi - lo);
            f1 = f(x1);
        } else {
            lo = x1;
            (x1, f1) = (x2, f2);
            x2 = lo + g * (hi - lo);
            f2 = f(x2);
        }
    }
    f(0.0).min(f(1.0)).min(f1).min(f2)
}

#[test]
fn s4_min_clearance_is_the_exact_swept_minimum() {
    let file =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/s4_clutter.json");
    let text = read_file(&file).unwrap();
    let settings: PlannerSettings = parse_section(&text, "planner").unwrap().unwrap_or_default();
    let scene = Scene::from_json_str(&text).unwrap();
    // The fixture's settings (taut, seed 1: the samples miss by 0.05 µm), and greedy
    // shortcutting with seed 3, whose corner the 1 mm samples miss by 12 µm.
    let greedy = PlannerSettings {
        shortcut: ShortcutMethod::Greedy,
        seed: 3,
        ..settings.clone()
    };
    let gaps: Vec<f64> = [settings, greedy]
        .iter()
        .map(|s| check(&scene, s))
        .collect();
    assert!(gaps[1] > 1e-6, "the samples do miss the minimum: {gaps:?}");
}

/// Plans with `settings` and checks the reported least clearance against 1 mm samples and
/// the dense re-check; the samples' excess over it, m.
fn check(scene: &Scene, settings: &PlannerSettings) -> f64 {
    let report = plan_scene(scene, settings).unwrap();
    assert_eq!(report.status, PlannerStatus::ExactSolution);
    let path = report.path.unwrap();
    let exact = report.min_clearance.unwrap();

    // 1 mm samples along every segment (the former report), with the static box distance.
    let collider = Collider::from_scene(scene).unwrap();
    let euler = scene.task.as_ref().unwrap().euler_deg.map(f64::to_radians);
    let pose = |p: Vector3<f64>| Pose::new(p, euler);
    let mut sampled = f64::INFINITY;
    for w in path.waypoints.windows(2) {
        let n = (((w[1] - w[0]).norm() / 1e-3).ceil() as usize).max(1);
        for i in 0..=n {
            let p = w[0].lerp(&w[1], i as f64 / n as f64);
            let d = collider.platform(&pose(p)).unwrap().unwrap().distance();
            assert!(
                exact <= d + 1e-12,
                "exact {exact} above a sample {d} at {p:?}"
            );
            sampled = sampled.min(d);
        }
    }
    let gap = sampled - exact;
    println!(
        "S4: sampled least {sampled:.12} m, exact {exact:.12} m, gap {:.3} µm",
        gap * 1e6
    );
    assert!((0.0..=12e-6).contains(&gap), "gap {gap}");

    // Independently: parry's distance between the platform's cuboid and each obstacle's,
    // minimised along each segment (convex in the segment's parameter for a translated
    // convex body) by golden-section search.
    let half = scene.robot.platform.box_size.unwrap() * 0.5;
    let platform = Cuboid::new(Vector::new(half.x, half.y, half.z));
    let rotation = pose(Vector3::zeros()).rotation();
    let obstacles: Vec<(Iso, Cuboid)> = scene
        .obstacles
        .iter()
        .map(|o| match o {
            Obstacle::Cuboid(b) => {
                let r = Pose::new(b.center, b.euler_deg.map(f64::to_radians)).rotation();
                let h = b.half_extents;
                (iso(&b.center, &r), Cuboid::new(Vector::new(h.x, h.y, h.z)))
            }
            other => panic!("S4 has boxes only, not {other:?}"),
        })
        .collect();
    let mut dense = f64::INFINITY;
    for w in path.waypoints.windows(2) {
        for (at, shape) in &obstacles {
            let f = |s: f64| {
                let p = iso(&w[0].lerp(&w[1], s), &rotation);
                parry3d_f64::query::distance(&p, &platform, at, shape)
                    .unwrap()
                    .distance
            };
            dense = dense.min(golden_min(f));
        }
    }
    assert!(
        (dense - exact).abs() <= 1e-9,
        "dense re-check {dense} vs exact {exact}: {}",
        dense - exact
    );
    gap
}
