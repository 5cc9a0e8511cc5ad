//! The interference condition against brute force: cable–cable distances by an independent
//! segment distance (the least of the four endpoint-to-segment distances and, when both
//! closest points of the two lines fall inside the segments, the lines' distance), and the
//! cable length inside the platform by sampling points along each cable.

use cdpr_collide::{Clearances, Collider};
use cdpr_model::{Pose, Scene};
use cdpr_workspace::{Condition, Interference};
use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn point_segment(p: &Vector3<f64>, a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    let d = b - a;
    let l2 = d.norm_squared();
    let s = if l2 == 0.0 {
        0.0
    } else {
        ((p - a).dot(&d) / l2).clamp(0.0, 1.0)
    };
    (p - (a + d * s)).norm()
}

fn brute_segment(
    p0: &Vector3<f64>,
    p1: &Vector3<f64>,
    q0: &Vector3<f64>,
    q1: &Vector3<f64>,
) -> f64 {
    let mut best = point_segment(p0, q0, q1)
        .min(point_segment(p1, q0, q1))
        .min(point_segment(q0, p0, p1))
        .min(point_segment(q1, p0, p1));
    // Interior critical point of ‖p0 + s u − q0 − t v‖², by Cramer's rule.
    let (u, v, w) = (p1 - p0, q1 - q0, p0 - q0);
    let (a, b, c, d, e) = (u.dot(&u), u.dot(&v), v.dot(&v), u.dot(&w), v.dot(&w));
    let den = a * c - b * b;
    if den > 1e-14 * a * c {
        let s = (b * e - c * d) / den;
        let t = (a * e - b * d) / den;
        if (0.0..=1.0).contains(&s) && (0.0..=1.0).contains(&t) {
            best = best.min((w + u * s - v * t).norm());
        }
    }
    best
}

fn attachments(scene: &Scene, pose: &Pose) -> Vec<Vector3<f64>> {
    let r = pose.rotation();
    scene
        .robot
        .cables
        .iter()
        .map(|c| pose.position + r * c.attachment)
        .collect()
}

fn random_pose(scene: &Scene, rng: &mut ChaCha8Rng, angle: f64) -> Pose {
    let ws = scene.workspace.unwrap();
    let p = Vector3::from_fn(|a, _| rng.random_range(ws.min[a]..ws.max[a]));
    let e = Vector3::from_fn(|_, _| rng.random_range(-1.0..1.0) * angle);
    Pose::new(p, e)
}

#[test]
fn cable_pair_margins_match_brute_force_segment_distances() {
    let mut rng = ChaCha8Rng::seed_from_u64(14);
    for (file, angle) in [
        (include_str!("../../../../fixtures/s2_ipanema1.json"), 0.6),
        (include_str!("../../../../fixtures/s1_paper.json"), 0.0),
    ] {
        let mut scene = Scene::from_json_str(file).unwrap();
        // Without obstacles only the cable parts remain.
        scene.obstacles.clear();
        let collider = Collider::from_scene(&scene).unwrap();
        let clearances = Clearances {
            platform: 0.01,
            cable: 0.02,
            cable_pair: 0.2,
        };
        let cond = Interference::new(&scene.robot, &collider, clearances);
        let cables = &scene.robot.cables;
        let mut close = 0;
        for _ in 0..300 {
            let pose = random_pose(&scene, &mut rng, angle);
            let b = attachments(&scene, &pose);
            let mut want = f64::INFINITY;
            for i in 0..cables.len() {
                for j in i + 1..cables.len() {
                    if (b[i] - b[j]).norm() < 1e-9 {
                        continue;
                    }
                    let d = brute_segment(&cables[i].anchor, &b[i], &cables[j].anchor, &b[j]);
                    want = want.min(d - 0.2);
                }
            }
            let m = cond.margins(&pose).unwrap();
            assert!(
                (m.cable_cable - want).abs() < 1e-9,
                "{pose}: {} vs brute force {want}",
                m.cable_cable
            );
            assert_eq!(
                (m.cable_obstacle, m.platform_obstacle),
                (f64::INFINITY, f64::INFINITY)
            );
            let v = cond.evaluate(&pose);
            assert_eq!(v.margin, m.cable_cable.min(m.cable_platform));
            assert_eq!(v.feasible, v.margin >= 0.0);
            close += usize::from(want < 0.0);
        }
        // The poses reach both verdicts on the 8-cable robot (its cables cross when tilted).
        if angle > 0.0 {
            assert!(close > 0, "no pose came within the cable clearance");
        }
    }
}

#[test]
fn cable_platform_margin_matches_sampled_length_inside_the_box() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut scene =
        Scene::from_json_str(include_str!("../../../../fixtures/s2_ipanema1.json")).unwrap();
    scene.obstacles.clear();
    let half = 0.5
        * scene
            .robot
            .platform
            .box_size
            .expect("the fixture has a platform box");
    let collider = Collider::from_scene(&scene).unwrap();
    let c = Clearances {
        platform: 0.0,
        cable: 0.0,
        cable_pair: 0.0,
    };
    let cond = Interference::new(&scene.robot, &collider, c);
    let samples = 2000;
    let mut crossing = 0;
    for _ in 0..100 {
        let pose = random_pose(&scene, &mut rng, 1.2);
        let b = attachments(&scene, &pose);
        let rt = pose.rotation().transpose();
        let mut longest: f64 = 0.0;
        let mut span: f64 = 0.0;
        for (cable, b) in scene.robot.cables.iter().zip(&b) {
            let d = cable.anchor - b;
            span = span.max(d.norm());
            let inside = (0..=samples)
                .filter(|&k| {
                    let q = rt * (b + d * (k as f64 / samples as f64) - pose.position);
                    (0..3).all(|a| q[a].abs() < half[a] - 1e-9)
                })
                .count();
            longest = longest.max(inside as f64 / samples as f64 * d.norm());
        }
        let m = cond.margins(&pose).unwrap();
        // Two samples' length either way.
        let step = 2.0 * span / samples as f64;
        assert!(
            (-m.cable_platform - longest).abs() <= step,
            "{pose}: {} vs sampled {longest}",
            -m.cable_platform
        );
        crossing += usize::from(longest > 0.0);
    }
    assert!(
        crossing > 0,
        "no sampled pose had a cable through the platform"
    );
}
