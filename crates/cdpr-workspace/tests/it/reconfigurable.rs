//! The reconfigurable workspace against an independent checker: every pose it calls
//! feasible is re-checked with the anchors it reports by static-feasibility code of this
//! test's own (the wrench matrix from unit vectors, its null vector from cofactors, a
//! particular solution from nalgebra's SVD, the tension interval along the null line),
//! not cdpr-tension's QR and not the workspace layer's LP. It contains the fixed map, it
//! is the same on one thread and on two, and it respects the budget.

use cdpr_collide::{Body, Clearances, Collider, cable};
use cdpr_model::budget::Budget;
use cdpr_model::{Pose, Robot, Scene};
use cdpr_workspace::reconfigurable::AnchorClearances;
use cdpr_workspace::{
    PositionGrid, Reconfigurability, ReconfigurableMap, ReconfigurableWorkspace, WorkspaceError,
};
use nalgebra::{DMatrix, DVector, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::time::Duration;

fn scene(name: &str) -> Scene {
    let path = format!("{}/../../fixtures/{name}", env!("CARGO_MANIFEST_DIR"));
    Scene::from_json_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// The least bound violation of the best tensions (N) for a translational robot with one
/// redundant cable at `pose`, with `anchors`, computed here from scratch: 0 when feasible.
fn independent_violation(robot: &Robot, anchors: &[Vector3<f64>], pose: &Pose) -> f64 {
    assert_eq!(robot.cables.len(), 4, "the checker handles m = 4, n = 3");
    let cols: Vec<Vector3<f64>> = robot
        .cables
        .iter()
        .zip(anchors)
        .map(|(c, a)| (a - (pose.position + c.attachment)).normalize())
        .collect();
    let j = DMatrix::from_fn(3, 4, |r, c| cols[c][r]);
    let g = robot.gravity * robot.platform.mass;
    let w = DVector::from_column_slice(&[g.x, g.y, g.z]);
    // Null vector by cofactors: n_c = (−1)^c det(J without column c).
    let n = DVector::from_fn(4, |c, _| {
        let minor = j.clone().remove_column(c);
        let sign = if c % 2 == 0 { 1.0 } else { -1.0 };
        sign * minor.determinant()
    });
    let tp = j.clone().svd(true, true).solve(&(-&w), 1e-12).unwrap();
    assert!(
        (&j * &tp + &w).norm() < 1e-6,
        "the particular solution balances w"
    );
    assert!((&j * &n).norm() < 1e-9 * n.norm().max(1.0));
    // t = tp + λ n: the least total violation is at a breakpoint of the piecewise-linear sum.
    let total = |lambda: f64| -> f64 {
        (0..4)
            .map(|i| {
                let t = tp[i] + lambda * n[i];
                let c = &robot.cables[i];
                (c.t_min - t).max(0.0) + (t - c.t_max).max(0.0)
            })
            .sum()
    };
    let mut best = total(0.0);
    for i in 0..4 {
        if n[i].abs() > 1e-14 {
            for bound in [robot.cables[i].t_min, robot.cables[i].t_max] {
                best = best.min(total((bound - tp[i]) / n[i]));
            }
        }
    }
    best
}

fn in_reach(robot: &Robot, anchors: &[Vector3<f64>]) -> bool {
    let reach = robot.reach.as_ref().unwrap();
    anchors
        .iter()
        .zip(reach)
        .all(|(a, b)| (0..3).all(|k| a[k] >= b.min[k] - 1e-12 && a[k] <= b.max[k] + 1e-12))
}

fn grid(scene: &Scene, cells: [usize; 3]) -> PositionGrid {
    let ws = scene.workspace.unwrap();
    PositionGrid::new(ws.min, ws.max, cells, Vector3::zeros()).unwrap()
}

fn map(w: &ReconfigurableWorkspace, g: &PositionGrid) -> ReconfigurableMap {
    w.map(g, 1e-3, &Budget::from_secs(600.0)).unwrap()
}

/// Contains the fixed map; every feasible pose is re-verified with its anchors (inside the
/// reach boxes) by the independent checker, and the initial anchors fail it wherever the
/// map says only reconfiguration helps.
fn check_against_independent(
    robot: &Robot,
    g: &PositionGrid,
    m: &ReconfigurableMap,
    static_only: bool,
) -> usize {
    let initial: Vec<Vector3<f64>> = robot.cables.iter().map(|c| c.anchor).collect();
    let mut after = 0;
    for (idx, o) in m.outcomes.iter().enumerate() {
        let pose = g.pose(idx);
        let fixed_here = m.fixed.verdicts[idx].feasible;
        assert_eq!(
            fixed_here,
            o.class == Reconfigurability::Fixed,
            "pose {idx}"
        );
        if fixed_here {
            assert!(m.reconfigurable.verdicts[idx].feasible, "pose {idx}");
        }
        assert_eq!(o.class.is_feasible(), o.anchors.is_some(), "pose {idx}");
        if let Some(anchors) = &o.anchors {
            assert!(
                in_reach(robot, anchors),
                "pose {idx}: anchors outside the reach boxes"
            );
            let v = independent_violation(robot, anchors, &pose);
            assert!(v < 1e-6, "pose {idx} ({:?}): violation {v} N", o.class);
        }
        let initial_violation = independent_violation(robot, &initial, &pose);
        if o.class == Reconfigurability::AfterReconfiguration {
            after += 1;
            // Static only, the initial anchors must fail here too (bar the boundary).
            assert!(
                !static_only || initial_violation > 0.0 || o.fixed.margin > -1e-9,
                "pose {idx}: the initial anchors pass the independent check"
            );
        }
        if o.class == Reconfigurability::Fixed {
            assert!(initial_violation < 1e-6, "pose {idx}");
        }
    }
    assert!(m.reconfigurable.volume_m3 >= m.fixed.volume_m3 - 1e-9);
    after
}

#[test]
fn s5_rails_reconfigurable_map_contains_the_fixed_one_and_rechecks_independently() {
    let s = scene("s5_rails.json");
    let g = grid(&s, [8, 6, 3]);
    let w = ReconfigurableWorkspace::new(&s.robot, &s.load);
    let m = map(&w, &g);
    let after = check_against_independent(&s.robot, &g, &m, false);
    assert!(after > 0, "the rails must gain poses");
    assert!(
        m.reconfigurable.volume_m3 > 3.0 * m.fixed.volume_m3,
        "fixed {} m³, reconfigurable {} m³",
        m.fixed.volume_m3,
        m.reconfigurable.volume_m3
    );
    // Static feasibility alone is never certified: no pose is claimed proven.
    assert!(
        m.outcomes
            .iter()
            .all(|o| o.class != Reconfigurability::ProvenNone)
    );
}

#[test]
fn the_map_is_the_same_on_one_thread_and_on_two() {
    let s = scene("s5_rails.json");
    let g = grid(&s, [5, 4, 2]);
    let w = ReconfigurableWorkspace::new(&s.robot, &s.load);
    let on = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| map(&w, &g))
    };
    assert_eq!(on(1), on(2));
}

#[test]
fn a_spent_budget_gives_a_time_limit_error_not_a_partial_map() {
    let s = scene("s5_rails.json");
    let w = ReconfigurableWorkspace::new(&s.robot, &s.load);
    let e = w
        .map(&grid(&s, [3, 3, 3]), 1e-3, &Budget::new(Duration::ZERO))
        .unwrap_err();
    assert!(matches!(e, WorkspaceError::TimeLimit { .. }));
    assert!(e.to_string().starts_with("time limit of 0 s"), "{e}");
}

/// Cable `k`'s clearance to the obstacles by the collider's brute-force query.
fn cable_clearance(collider: &Collider, a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    collider
        .obstacles
        .nearest_brute_force(&Body::segment(a, b).unwrap())
        .map_or(f64::INFINITY, |n| n.distance())
}

#[test]
fn s1_story_with_interference_rechecks_clearances_and_proofs_by_sampling() {
    let s = scene("s1_story.json");
    let collider = Collider::from_scene(&s).unwrap();
    let d_min = 0.02;
    let mut w = ReconfigurableWorkspace::new(&s.robot, &s.load);
    w.interference = Some(AnchorClearances {
        collider: &collider,
        clearances: Clearances {
            platform: 0.0,
            cable: d_min,
            cable_pair: d_min,
        },
    });
    // A slab of the frame round the cylinder (y across it, z through it).
    let g = PositionGrid::new(
        Vector3::new(0.6, 0.1, 0.3),
        Vector3::new(1.4, 1.4, 1.2),
        [2, 6, 4],
        Vector3::zeros(),
    )
    .unwrap();
    let m = map(&w, &g);
    check_against_independent(&s.robot, &g, &m, false);
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let reach = s.robot.reach.as_ref().unwrap();
    for (idx, o) in m.outcomes.iter().enumerate() {
        let pose = g.pose(idx);
        let b = cable::attachments(&s.robot, &pose).unwrap();
        if let Some(anchors) = &o.anchors {
            for (a, b) in anchors.iter().zip(&b) {
                assert!(
                    cable_clearance(&collider, a, b) >= d_min - 1e-9,
                    "pose {idx}"
                );
            }
        }
        if o.class == Reconfigurability::ProvenNone {
            // Platform inside an obstacle, or some cable that no sampled anchor clears.
            let platform = collider
                .platform(&pose)
                .unwrap()
                .map_or(f64::INFINITY, |n| n.distance());
            let blocked = (0..4).any(|k| {
                (0..300).all(|_| {
                    let a = Vector3::from_fn(|i, _| {
                        rng.random_range(reach[k].min[i]..=reach[k].max[i])
                    });
                    cable_clearance(&collider, &a, &b[k]) < d_min
                })
            });
            assert!(
                platform < 0.0 || blocked,
                "pose {idx}: claimed proven, a sample clears"
            );
        }
    }
}
