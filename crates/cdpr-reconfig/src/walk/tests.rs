//! The walk's "none exists" is earned: where the swarm misses a narrow pocket of anchors
//! that keep a cable clear, the certifier finds it (or stays undecided), never a proof.

use super::*;
use cdpr_collide::{ObstacleSet, PlatformShape, SweepOptions, cable};
use cdpr_model::Scene;
use cdpr_model::obstacle::{CuboidSpec, Obstacle};

/// An axis-aligned slab `[x0, x1] × [y0, y1]`, 2 mm thick at `z = 0.2`.
fn slab(x0: f64, x1: f64, y0: f64, y1: f64) -> Obstacle {
    Obstacle::Cuboid(CuboidSpec {
        center: Vector3::new((x0 + x1) / 2.0, (y0 + y1) / 2.0, 0.2),
        half_extents: Vector3::new((x1 - x0) / 2.0, (y1 - y0) / 2.0, 0.001),
        euler_deg: Vector3::zeros(),
    })
}

#[test]
fn a_narrow_pocket_the_swarm_misses_is_found_by_the_certifier_not_denied() {
    // [P1]'s S1 robot with the platform at (1, 0.75, 1.2): cable 1 runs from its box
    // (z = 0) to (0.9, 0.65, 1.15) through a plate at z = 0.2. The plate has a long slot
    // 30 mm wide at x = 0.3 (a decoy: at best 15 mm of clearance, below D_min = 20 mm,
    // over a wide strip of anchors) and a square hole 44 mm wide at (0.75, 0.5), through
    // which the cable keeps up to about 22 mm: a pocket a few mm across in the box.
    let scene = Scene::from_json_str(include_str!("../../../../fixtures/s1_paper.json")).unwrap();
    let (h, s) = (0.015, 0.022);
    let plate = vec![
        slab(0.05, 0.3 - h, 0.0, 0.8),
        slab(0.3 + h, 0.75 - s, 0.0, 0.8),
        slab(0.75 + s, 1.05, 0.0, 0.8),
        slab(0.75 - s, 0.75 + s, 0.0, 0.5 - s),
        slab(0.75 - s, 0.75 + s, 0.5 + s, 0.8),
    ];
    let collider = Collider {
        platform: PlatformShape::from_robot(&scene.robot).unwrap(),
        obstacles: ObstacleSet::from_specs(&plate).unwrap(),
        options: SweepOptions::default(),
    };
    let config = ReconfigSettings::default();
    let d_min = config.d_min;
    let context = Context {
        robot: &scene.robot,
        collider: &collider,
        load: &scene.load,
        config: &config,
        mode: Mode::Paper,
    };
    let goal = Pose::from_array([1.0, 0.75, 1.2, 0.0, 0.0, 0.0]);
    let path = [Pose::from_array([1.0, 0.75, 1.25, 0.0, 0.0, 0.0]), goal];
    let clearance = |a: &Vector3<f64>| {
        let mut anchors: Vec<Vector3<f64>> = scene.robot.cables.iter().map(|c| c.anchor).collect();
        anchors[0] = *a;
        let robot = scene.robot.with_anchors(&anchors).unwrap();
        let body = cable::segment(&robot, 0, &goal).unwrap();
        collider.obstacles.nearest(&body).unwrap().distance()
    };
    // The pocket exists: the anchor whose cable passes the hole's centre clears it.
    let b = Vector3::new(0.9, 0.65, 1.15);
    let centre = Vector3::new(0.75, 0.5, 0.2);
    let pocket = b + (centre - b) * (1.15 / 0.95);
    assert!(clearance(&pocket) >= d_min, "{}", clearance(&pocket));

    // The walk's own swarm over cable 1's box misses it, settling on the decoy.
    let bounds = context.problem(&scene.robot, &path, 0).bounds();
    let swarm = context
        .best_clearance_in_box(&bounds, 0, &scene.robot.cables[0].anchor, &|x: &[f64]| {
            (clearance(&Vector3::new(x[0], x[1], x[2])), None)
        })
        .unwrap();
    assert!(
        swarm.0 < d_min,
        "the swarm found the pocket ({}): no test",
        swarm.0
    );

    // The certifier finds it.
    let reach = own_box(&bounds, 0);
    let c = certify_no_anchor(&reach, d_min, clearance, &CertifyOptions::default()).unwrap();
    let Certificate::Found { anchor, .. } = c else {
        panic!("expected the pocket, got {c}")
    };
    println!("swarm best {:.5} m; certifier: {c}", swarm.0);
    let anchor = Vector3::from(anchor);
    assert!(
        reach.contains(&anchor, 0.0) && clearance(&anchor) >= d_min,
        "{c}"
    );
    // So the goal check lets the walk go on: it does not claim "none".
    assert_eq!(context.check_goal(&path, &unbounded(&path)), Ok(()));
    // And the decoy alone (hole closed) is proven impossible, with its bound.
    let mut closed = plate.clone();
    closed.push(slab(0.75 - s, 0.75 + s, 0.5 - s, 0.5 + s));
    let collider = Collider {
        obstacles: ObstacleSet::from_specs(&closed).unwrap(),
        ..collider.clone()
    };
    let context = Context {
        collider: &collider,
        ..context
    };
    let Err(ReconfigError::Unsolvable(u)) = context.check_goal(&path, &unbounded(&path)) else {
        panic!("the closed plate leaves no anchor")
    };
    let proof = u.reachable[0].certificate.unwrap();
    let Certificate::NoneExists { bound, .. } = proof else {
        panic!("expected a proof, got {proof}")
    };
    println!("closed: {proof}");
    assert!(bound < d_min && bound >= h - 1e-3, "{proof}");
    assert!(
        u.to_string()
            .contains("proven: no anchor in the box has clearance above"),
        "{u}"
    );
}

/// No time limit, for tests that call the goal check alone.
fn unbounded(path: &[Pose]) -> Deadline {
    Deadline {
        budget: None,
        segments: path.len() - 1,
    }
}
