//! The ray-bisected boundary against a fine grid's, and the volume as the grid is refined.

use cdpr_model::{Pose, Scene};
use cdpr_workspace::{Condition, PositionGrid, StaticFeasibility};
use nalgebra::Vector3;

fn scene() -> Scene {
    let mut scene =
        Scene::from_json_str(include_str!("../../../../fixtures/s1_story.json")).unwrap();
    // Half the box again on every side, so x lines leave the workspace.
    let ws = scene.workspace.as_mut().unwrap();
    let pad = 0.5 * (ws.max - ws.min);
    ws.min -= pad;
    ws.max += pad;
    scene
}

#[test]
fn bisected_ends_lie_within_a_fine_grid_spacing_of_its_transitions() {
    let scene = scene();
    let ws = scene.workspace.unwrap();
    let c = StaticFeasibility::new(&scene.robot, &scene.load);
    let grid = PositionGrid::new(ws.min, ws.max, [6, 5, 5], Vector3::zeros()).unwrap();
    let map = grid.map(&c, 1e-7);
    let fine = 400;
    let h = (ws.max.x - ws.min.x) / fine as f64;
    let mut checked = 0;
    for iv in &map.intervals {
        let p0 = grid.pose(grid.cells[0] * (iv.j + grid.cells[1] * iv.k));
        let at = |x: f64| {
            c.evaluate(&Pose::new(
                Vector3::new(x, p0.position.y, p0.position.z),
                p0.euler,
            ))
            .feasible
        };
        let xs: Vec<f64> = (0..fine).map(|i| ws.min.x + (i as f64 + 0.5) * h).collect();
        let transitions: Vec<f64> = xs
            .windows(2)
            .filter(|w| at(w[0]) != at(w[1]))
            .map(|w| 0.5 * (w[0] + w[1]))
            .collect();
        for end in [iv.start, iv.end] {
            if end <= ws.min.x || end >= ws.max.x {
                continue;
            }
            checked += 1;
            assert!(
                transitions.iter().any(|t| (t - end).abs() <= h),
                "end {end} has no fine transition within {h}: {transitions:?}"
            );
        }
    }
    assert!(
        checked > 0,
        "no interior boundary crossed: the test needs one"
    );
}

#[test]
fn volume_converges_as_the_grid_is_refined() {
    let scene = scene();
    let ws = scene.workspace.unwrap();
    let c = StaticFeasibility::new(&scene.robot, &scene.load);
    let volumes: Vec<f64> = [5, 10, 20]
        .iter()
        .map(|&n| {
            PositionGrid::new(ws.min, ws.max, [n, n, n], Vector3::zeros())
                .unwrap()
                .map(&c, 1e-6)
                .volume_m3
        })
        .collect();
    let box_volume = (ws.max - ws.min).product();
    assert!(
        volumes.iter().all(|v| *v > 0.0 && *v < box_volume),
        "{volumes:?}"
    );
    let (d1, d2) = (
        (volumes[1] - volumes[0]).abs(),
        (volumes[2] - volumes[1]).abs(),
    );
    assert!(d2 < d1, "volumes {volumes:?} do not converge");
    assert!(
        d2 < 0.05 * volumes[2],
        "volumes {volumes:?}: the last step changes more than 5 %"
    );
}
