//! What the workspace layer refuses and what it accepts at the edges of its input: an
//! empty wrench vertex list, grid boxes and orientations out of the scene format's ranges,
//! and a box flat along an axis (a planar robot's), mapped as one layer of poses.

use cdpr_model::limits::COORDINATE;
use cdpr_model::{Pose, Scene};
use cdpr_tension::Policy;
use cdpr_workspace::condition_set::{ConditionInputs, ConditionSet};
use cdpr_workspace::{
    Condition, ConditionName, PositionGrid, StaticFeasibility, WorkspaceSettings,
    WrenchFeasibility, WrenchSet,
};
use nalgebra::Vector3;

fn s1() -> Scene {
    Scene::from_json_str(include_str!("../../../../fixtures/s1_story.json")).unwrap()
}

/// The hull of no wrench constrains nothing: refused where the set is built (the CLI's
/// and Python's path) and where the scene is validated, naming `wrench_set.vertices`.
#[test]
fn an_empty_wrench_vertex_list_is_refused_naming_the_field() {
    let scene = s1();
    let empty = WrenchSet::Vertices(vec![]);
    let e = WrenchFeasibility::new(&scene.robot, &scene.load, &empty).unwrap_err();
    assert!(e.to_string().starts_with("wrench_set.vertices: "), "{e}");
    let inputs = ConditionInputs {
        robot: &scene.robot,
        load: &scene.load,
        tension_policy: Policy::MinNorm,
        stiffness_threshold: 0.0,
        wrench_set: Some(&empty),
        collider: None,
        clearances: cdpr_collide::Clearances {
            platform: 0.0,
            cable: 0.0,
            cable_pair: 0.0,
        },
    };
    let e = ConditionSet::new(&[ConditionName::WrenchFeasible], "conditions", &inputs)
        .err()
        .unwrap();
    assert!(e.to_string().starts_with("wrench_set.vertices: "), "{e}");
    let settings = WorkspaceSettings {
        wrench_set: Some(empty),
        ..WorkspaceSettings::default()
    };
    let e = settings.validate(3).unwrap_err().to_string();
    assert!(
        e.starts_with("workspace_analysis.wrench_set.vertices"),
        "{e}"
    );
    // One vertex is a real constraint: far outside the frame it fails.
    let zero = WrenchSet::Vertices(vec![vec![0.0; 3]]);
    let w = WrenchFeasibility::new(&scene.robot, &scene.load, &zero).unwrap();
    assert!(
        !w.evaluate(&Pose::from_position(Vector3::new(10.0, 10.0, 10.0)))
            .feasible
    );
}

/// The grid's box and orientation are held to the scene's ranges: a corner beyond
/// ±10 km (whose spacing would overflow to ∞ and volume to NaN), an angle beyond ten
/// turns, `min > max`; the largest allowed box maps to a finite volume.
#[test]
fn a_grid_out_of_the_scene_ranges_is_refused_naming_the_field() {
    let z = Vector3::zeros();
    let huge = Vector3::repeat(1e308);
    let e = PositionGrid::new(-huge, huge, [2, 2, 2], z).unwrap_err();
    assert_eq!(
        e.to_string(),
        "box.min[0]: must be in [-10000, 10000] m, got -1e308"
    );
    let e = PositionGrid::new(z, Vector3::new(1.0, 2e4, 1.0), [2, 2, 2], z).unwrap_err();
    assert!(e.to_string().starts_with("box.max[1]: must be in"), "{e}");
    let e = PositionGrid::new(z, Vector3::new(1.0, 1.0, f64::NAN), [2, 2, 2], z).unwrap_err();
    assert!(e.to_string().starts_with("box.max[2]"), "{e}");
    let e = PositionGrid::new(
        Vector3::new(0.0, 0.0, 1.0),
        Vector3::repeat(0.5),
        [2, 2, 2],
        z,
    )
    .unwrap_err();
    assert_eq!(e.to_string(), "box: min[2] = 1 exceeds max[2] = 0.5");
    let ten_turns = 20.0 * std::f64::consts::PI;
    let e = PositionGrid::new(
        z,
        Vector3::repeat(1.0),
        [2, 2, 2],
        Vector3::new(0.0, 0.0, 1.01 * ten_turns),
    )
    .unwrap_err();
    assert!(
        e.to_string().starts_with("orientation[2]: must be in"),
        "{e}"
    );
    assert!(
        PositionGrid::new(
            z,
            Vector3::repeat(1.0),
            [1, 1, 1],
            Vector3::new(0.0, 0.0, ten_turns)
        )
        .is_ok()
    );
    let edge = Vector3::repeat(COORDINATE.max);
    let grid = PositionGrid::new(-edge, edge, [1, 1, 1], z).unwrap();
    let scene = s1();
    let map = grid.map(&StaticFeasibility::new(&scene.robot, &scene.load), 1e-3);
    assert!(map.volume_m3.is_finite() && map.volume_m3 >= 0.0);
}

/// A planar robot's workspace box, flat in z: one layer of poses at that z whatever the
/// count asked along z, each at its cell centre in x and y, each verdict the condition's at
/// that pose, and volume 0 (a flat set has none).
#[test]
fn a_flat_box_is_one_layer_of_poses_with_no_volume() {
    let scene =
        Scene::from_json_str(include_str!("../../../../fixtures/caspr/kntu_planar.json")).unwrap();
    let ws = scene.workspace.unwrap();
    assert_eq!(ws.min.z, ws.max.z, "the imported box is flat in z");
    // Wider than the anchors (x = ±1.12 m), so both verdicts occur.
    let (min, max) = (
        Vector3::new(-1.3, -0.5, ws.min.z),
        Vector3::new(1.3, 0.5, ws.min.z),
    );
    let grid = PositionGrid::new(min, max, [6, 2, 5], Vector3::zeros()).unwrap();
    assert_eq!((grid.cells, grid.len()), ([6, 2, 1], 12));
    assert!(grid.is_flat());
    let c = StaticFeasibility::new(&scene.robot, &scene.load);
    let map = grid.map(&c, 1e-6);
    assert_eq!(map.poses.len(), 12);
    let mut seen = [false; 2];
    for (k, (p, v)) in map.poses.iter().zip(&map.verdicts).enumerate() {
        let want = Vector3::new(
            -1.3 + (k % 6) as f64 * (2.6 / 6.0) + 1.3 / 6.0,
            if k < 6 { -0.25 } else { 0.25 },
            ws.min.z,
        );
        assert!((p.position - want).norm() < 1e-12, "pose {k}: {p:?}");
        let direct = c.evaluate(&Pose::from_position(want));
        assert_eq!(v.feasible, direct.feasible, "pose {k}");
        assert!((v.margin - direct.margin).abs() < 1e-9, "pose {k}");
        seen[usize::from(v.feasible)] = true;
    }
    assert_eq!(seen, [true, true]);
    assert_eq!(map.volume_m3, 0.0);
    assert!(map.volume_m3.is_sign_positive());
    let cells = map.verdicts.iter().filter(|v| v.feasible).count();
    assert_eq!(map.feasible_fraction, cells as f64 / 12.0);
}
