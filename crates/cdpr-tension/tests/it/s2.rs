//! S2 ([P2] §IV–V) on the IPAnema 1 stand-in at [P2]'s pose and load: the tension
//! polygon exists, both methods agree, the centroid and the twelve centroid lines behave
//! as [P2] describes; and degenerate polygons built from a real robot stay finite.

use cdpr_model::Scene;
use cdpr_tension::polygon::{clip, pairwise_hull, paper_angles};
use cdpr_tension::{Method, Policy, TensionProblem};
use std::path::PathBuf;

fn s2() -> (Scene, TensionProblem) {
    let file = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/s2_ipanema1.json");
    let scene = Scene::from_file(&file).unwrap();
    let pose = scene.default_pose().unwrap();
    let ns = TensionProblem::at_pose(&scene.robot, &pose, &scene.load).unwrap();
    (scene, ns)
}

#[test]
fn s2_polygon_is_non_empty_and_both_methods_agree() {
    let (_, ns) = s2();
    assert_eq!(ns.redundancy(), 2);
    let hp = ns.half_planes().unwrap();
    let (a, b) = (pairwise_hull(&hp), clip(&hp));
    println!("S2 wrench w = {:?}", ns.wrench().as_slice());
    println!("S2 t_p = {:?}", ns.null_space().t_particular().as_slice());
    println!(
        "S2 polygon ({} vertices): {:?}",
        b.vertices.len(),
        b.vertices
    );
    println!("S2 area {} N², centroid {:?}", b.area(), b.centroid());
    assert!(b.vertices.len() >= 3, "{b:?}");
    assert!(b.area() > 0.0);
    assert_eq!(a.vertices.len(), b.vertices.len());
    for (p, q) in a.vertices.iter().zip(&b.vertices) {
        assert!((p[0] - q[0]).hypot(p[1] - q[1]) <= 1e-9 * hp.scale);
    }
    assert!(ns.is_feasible());
}

#[test]
fn s2_centroid_tensions_are_inside_the_bounds_with_margin() {
    let (scene, ns) = s2();
    let d = ns.distribute(Method::Clip, Some(Policy::Centroid)).unwrap();
    let t = d.tensions.unwrap();
    println!("S2 centroid tensions {:?}", t.as_slice());
    let residual = d.problem.wrench_matrix().apply(&t).unwrap() + d.problem.wrench();
    assert!(residual.norm() < 1e-9 * (d.problem.wrench().norm() + 1000.0));
    for (ti, c) in t.iter().zip(&scene.robot.cables) {
        assert!(*ti > c.t_min && *ti < c.t_max);
    }
    assert!(d.active.is_empty(), "the centroid touches no bound");
}

#[test]
fn s2_twelve_centroid_lines_cross_the_polygon() {
    let (_, ns) = s2();
    let hp = ns.half_planes().unwrap();
    let p = clip(&hp);
    let c = p.centroid().unwrap();
    for alpha in paper_angles() {
        let chord = p.chord(c, alpha).unwrap();
        assert!(chord.length() > 0.0);
        // The centroid is on its own chord, and both ends on the boundary.
        let s = ((c[0] - chord.start[0]) * alpha.cos() + (c[1] - chord.start[1]) * alpha.sin())
            / chord.length();
        assert!((0.0..=1.0).contains(&s));
        for end in [chord.start, chord.end] {
            let worst = hp
                .planes
                .iter()
                .map(|h| h.distance(end))
                .fold(f64::NEG_INFINITY, f64::max);
            assert!(worst.abs() < 1e-9 * hp.scale);
        }
    }
}

#[test]
fn s2_min_norm_from_polygon_equals_qp() {
    let (_, ns) = s2();
    let p = clip(&ns.half_planes().unwrap());
    let l = p.nearest_point([0.0, 0.0]).unwrap();
    let t_poly = ns.tensions(&l).unwrap();
    let (t_qp, _) = ns.qp(&[0.0; 8]).unwrap().unwrap();
    assert!((t_poly - t_qp).norm() < 1e-7);
}

#[test]
fn degenerate_polygons_from_a_real_robot_are_a_point_and_a_segment() {
    let (_, ns) = s2();
    let p = clip(&ns.half_planes().unwrap());
    let c = p.centroid().unwrap();
    let t_c = ns.tensions(&c).unwrap();
    // Pin cable 1 (t_min = t_max = its centroid tension): a segment; pin cable 2 too: a point.
    for (pinned, expect) in [(vec![0], 2usize), (vec![0, 1], 1)] {
        let mut lo = ns.t_min().clone();
        let mut hi = ns.t_max().clone();
        for &i in &pinned {
            lo[i] = t_c[i];
            hi[i] = t_c[i];
        }
        let ns2 = TensionProblem::new(
            ns.wrench_matrix(),
            ns.wrench().as_slice(),
            lo.as_slice(),
            hi.as_slice(),
            ns.pose(),
        )
        .unwrap();
        let hp = ns2.half_planes().unwrap();
        for poly in [pairwise_hull(&hp), clip(&hp)] {
            assert_eq!(poly.vertices.len(), expect, "{poly:?}");
            assert!(poly.vertices.iter().flatten().all(|x| x.is_finite()));
            let g = poly.centroid().unwrap();
            assert!(g.iter().all(|x| x.is_finite()));
            assert!(poly.chord(g, 0.3).is_some());
            assert_eq!(poly.area(), 0.0);
        }
        let d = ns2.distribute(Method::Clip, None).unwrap();
        assert!(d.feasible);
        assert!(d.tensions.unwrap().iter().all(|x| x.is_finite()));
    }
}
