//! Property tests on random robots with redundancy r = 1, 2, 3 (6-DOF with 7/8/9 cables,
//! translational and planar 3-DOF with 4/5/6 cables): every identity of docs/conventions.md, "Tension distribution" that could fail.

use crate::common::{Case, case};
use cdpr_model::{Load, MotionPattern};
use cdpr_tension::polygon::{clip, pairwise_hull};
use cdpr_tension::{Bound, LpSolver, Method, Policy, Polygon};
use cdpr_tension::{HalfPlanes, TensionProblem, centroid_tensions_at_pose};
use nalgebra::DVector;
use proptest::prelude::*;

const SPATIAL: MotionPattern = MotionPattern::Spatial6;
const TRANS: MotionPattern = MotionPattern::Translational3;

fn config() -> ProptestConfig {
    with_cases(512)
}

/// `default` cases, unless PROPTEST_CASES says otherwise (e.g. 20000 for a long hunt).
fn with_cases(default: u32) -> ProptestConfig {
    ProptestConfig {
        cases: std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(default),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// The robot shapes with redundancy `r`: spatial 6-DOF, translational and planar 3-DOF.
fn shapes(r: usize) -> [(MotionPattern, usize); 3] {
    [
        (SPATIAL, 6 + r),
        (TRANS, 3 + r),
        (MotionPattern::Planar3, 3 + r),
    ]
}

fn polygons(c: &Case) -> (Polygon, Polygon, HalfPlanes) {
    let hp = c.problem.half_planes().unwrap();
    (pairwise_hull(&hp), clip(&hp), hp)
}

fn tensions(c: &Case, l: &[f64]) -> DVector<f64> {
    c.problem.tensions(l).unwrap()
}

/// The load under which the case's robot feels (about) the case's wrench `w`: force
/// `w_f − m·g` and moment `w_μ` (the centre of mass is the reference point) in the rows
/// the motion pattern keeps.
fn load_for(c: &Case) -> Load {
    let mut full = [0.0; 6];
    for (&k, &v) in c.robot.motion.spatial_components().iter().zip(c.w.iter()) {
        full[k] = v;
    }
    let weight = c.robot.gravity * c.robot.platform.mass;
    Load {
        force: nalgebra::Vector3::new(full[0], full[1], full[2]) - weight,
        moment: nalgebra::Vector3::new(full[3], full[4], full[5]),
    }
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// Area-weighted centroid of the triangle fan from vertex 0.
fn fan_centroid(p: &Polygon) -> [f64; 2] {
    let v = &p.vertices;
    let (mut a, mut x, mut y) = (0.0, 0.0, 0.0);
    for k in 1..v.len() - 1 {
        let (p0, p1, p2) = (v[0], v[k], v[k + 1]);
        let ak = 0.5 * ((p1[0] - p0[0]) * (p2[1] - p0[1]) - (p2[0] - p0[0]) * (p1[1] - p0[1]));
        a += ak;
        x += ak * (p0[0] + p1[0] + p2[0]) / 3.0;
        y += ak * (p0[1] + p1[1] + p2[1]) / 3.0;
    }
    [x / a, y / a]
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn null_space_is_orthonormal_and_t_p_balances(seed in any::<u64>(), r in 1usize..=3, s in 0usize..3) {
        let (motion, m) = shapes(r)[s];
        let Some(c) = case(seed, motion, m) else { return Ok(()) };
        let n = c.problem.null_space().basis();
        prop_assert!((n.tr_mul(n) - nalgebra::DMatrix::<f64>::identity(r, r)).norm() < 1e-12);
        let jn = c.j.to_dmatrix() * n;
        prop_assert!(jn.norm() < 1e-12, "J·N = {jn}");
        prop_assert!(n.tr_mul(c.problem.null_space().t_particular()).norm() <= 1e-12 * (1.0 + c.problem.null_space().t_particular().norm()));
        c.residual_ok(c.problem.null_space().t_particular()).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn polygon_vertices_balance_the_wrench_within_bounds(seed in any::<u64>(), s in 0usize..3) {
        let (motion, m) = shapes(2)[s];
        let Some(c) = case(seed, motion, m) else { return Ok(()) };
        let (a, b, _) = polygons(&c);
        for v in a.vertices.iter().chain(&b.vertices) {
            let t = tensions(&c, v);
            c.residual_ok(&t).map_err(TestCaseError::fail)?;
            c.bounds_ok(&t).map_err(TestCaseError::fail)?;
        }
    }

    #[test]
    fn pairwise_hull_and_clip_give_the_same_vertices(seed in any::<u64>(), s in 0usize..3) {
        let (motion, m) = shapes(2)[s];
        let Some(c) = case(seed, motion, m) else { return Ok(()) };
        let (a, b, hp) = polygons(&c);
        let tol = 1e-9 * hp.scale;
        prop_assert_eq!(a.vertices.len(), b.vertices.len(), "pairwise {:?}\nclip {:?}", a, b);
        for (p, q) in a.vertices.iter().zip(&b.vertices) {
            prop_assert!((p[0] - q[0]).hypot(p[1] - q[1]) <= tol, "pairwise {:?}\nclip {:?}", a, b);
        }
    }

    #[test]
    fn feasibility_query_agrees_with_the_polygon(seed in any::<u64>(), s in 0usize..3) {
        let (motion, m) = shapes(2)[s];
        let Some(c) = case(seed, motion, m) else { return Ok(()) };
        let (_, b, _) = polygons(&c);
        prop_assert_eq!(c.problem.is_feasible(), !b.is_empty());
        prop_assert_eq!(c.problem.qp(&vec![0.0; m]).unwrap().is_some(), !b.is_empty());
    }

    #[test]
    fn robot_level_query_agrees_with_the_null_space_query(seed in any::<u64>(), r in 1usize..=3, s in 0usize..3) {
        let (motion, m) = shapes(r)[s];
        let Some(c) = case(seed, motion, m) else { return Ok(()) };
        let fast = cdpr_tension::is_wrench_feasible(&c.robot, &c.pose, c.w.as_slice()).unwrap();
        prop_assert_eq!(fast, c.problem.is_feasible());
    }

    #[test]
    fn query_from_the_pose_agrees_with_the_query_from_the_wrench(seed in any::<u64>(), r in 1usize..=3, s in 0usize..3) {
        let (motion, m) = shapes(r)[s];
        let Some(c) = case(seed, motion, m) else { return Ok(()) };
        let load = load_for(&c);
        let w = c.robot.external_wrench(&c.pose, &load);
        let from_pose = cdpr_tension::is_feasible_at_pose(&c.robot, &c.pose, &load);
        prop_assert_eq!(from_pose.clone(), cdpr_tension::is_wrench_feasible(&c.robot, &c.pose, w.as_slice()));
        if let Ok(p) = TensionProblem::at_pose(&c.robot, &c.pose, &load) {
            prop_assert_eq!(from_pose, Ok(p.is_feasible()));
        }
    }

    #[test]
    fn centroid_from_the_pose_on_the_stack_equals_the_owning_distribution_to_the_bit(seed in any::<u64>(), s in 0usize..3) {
        let (motion, m) = shapes(2)[s];
        let Some(c) = case(seed, motion, m) else { return Ok(()) };
        let load = load_for(&c);
        let mut t = vec![f64::NAN; m];
        let fast = centroid_tensions_at_pose(&c.robot, &c.pose, &load, &mut t);
        let problem = TensionProblem::at_pose(&c.robot, &c.pose, &load);
        if let Ok(p) = &problem {
            // The problem's J and w (from one evaluation of R) are the robot's.
            prop_assert_eq!(p.wrench_matrix(), &c.robot.wrench_matrix(&c.pose).unwrap());
            prop_assert_eq!(bits(p.wrench().as_slice()), bits(c.robot.external_wrench(&c.pose, &load).as_slice()));
        }
        let slow = problem.and_then(|p| p.distribute(Method::Clip, Some(Policy::Centroid)));
        match (fast, slow) {
            (Ok(lambda), Ok(d)) => {
                prop_assert_eq!(lambda.map(|l| bits(&l)), d.centroid.map(|l| bits(&l)));
                match d.tensions {
                    Some(td) => prop_assert_eq!(bits(&t), bits(td.as_slice())),
                    None => prop_assert!(t.iter().all(|x| x.is_nan()), "tensions left untouched"),
                }
            }
            (Err(a), Err(b)) => prop_assert_eq!(a, b),
            (a, b) => prop_assert!(false, "stack {:?}, owning {:?}", a, b),
        }
    }

    #[test]
    fn centroid_is_inside_and_equals_the_triangle_fan_centroid(seed in any::<u64>(), s in 0usize..3) {
        let (motion, m) = shapes(2)[s];
        let Some(c) = case(seed, motion, m) else { return Ok(()) };
        let (_, p, hp) = polygons(&c);
        let Some(g) = p.centroid() else { return Ok(()) };
        prop_assert!(g.iter().all(|x| x.is_finite()));
        prop_assert!(p.contains(g, 1e-9 * hp.scale));
        if p.vertices.len() >= 3 && p.area() > 1e-6 * hp.scale * hp.scale {
            let f = fan_centroid(&p);
            prop_assert!((f[0] - g[0]).hypot(f[1] - g[1]) <= 1e-9 * hp.scale, "{:?} vs {:?}", f, g);
        }
        let t = tensions(&c, &g);
        c.residual_ok(&t).map_err(TestCaseError::fail)?;
        c.bounds_ok(&t).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn centroid_line_chords_end_on_the_boundary(seed in any::<u64>(), alpha in -1.6f64..1.6) {
        let Some(c) = case(seed, SPATIAL, 8) else { return Ok(()) };
        let (_, p, hp) = polygons(&c);
        let Some(g) = p.centroid() else { return Ok(()) };
        let chord = p.chord(g, alpha).expect("a line through the centroid meets the polygon");
        for end in [chord.start, chord.end] {
            let t = tensions(&c, &end);
            c.bounds_ok(&t).map_err(TestCaseError::fail)?;
            if p.vertices.len() >= 3 && chord.length() > 1e-6 * hp.scale {
                // An end of the chord is on the boundary: some bound is active there.
                let worst = hp.planes.iter().map(|h| h.distance(end)).fold(f64::NEG_INFINITY, f64::max);
                prop_assert!(worst.abs() <= 1e-9 * hp.scale, "end {:?} at {:e}", end, worst);
            }
        }
    }

    #[test]
    fn polygon_min_norm_point_equals_the_qp(seed in any::<u64>(), s in 0usize..3) {
        let (motion, m) = shapes(2)[s];
        let Some(c) = case(seed, motion, m) else { return Ok(()) };
        let (_, p, _) = polygons(&c);
        let qp = c.problem.qp(&vec![0.0; m]).unwrap();
        match (p.nearest_point([0.0, 0.0]), qp) {
            (None, None) => {}
            (Some(l), Some((t, _))) => {
                let tp = tensions(&c, &l);
                prop_assert!((&tp - &t).norm() <= 1e-7, "polygon {tp} vs qp {t}");
            }
            (a, b) => prop_assert!(false, "polygon {:?} vs qp {:?}", a, b.map(|x| x.0)),
        }
    }

    #[test]
    fn interval_ends_have_exactly_one_active_bound(seed in any::<u64>(), s in 0usize..3) {
        let (motion, m) = shapes(1)[s];
        let Some(c) = case(seed, motion, m) else { return Ok(()) };
        let iv = c.problem.feasible_interval().unwrap();
        prop_assert_eq!(iv.is_some(), c.problem.is_feasible());
        let Some(iv) = iv else { return Ok(()) };
        if iv.hi - iv.lo < 1e-6 * c.problem.scale() {
            return Ok(()); // a point: both ends share the bounds
        }
        for (l, tag) in [(iv.lo, iv.lo_active), (iv.hi, iv.hi_active)] {
            let t = tensions(&c, &[l]);
            c.residual_ok(&t).map_err(TestCaseError::fail)?;
            c.bounds_ok(&t).map_err(TestCaseError::fail)?;
            let tol = 1e-9 * c.problem.scale();
            let active: Vec<(usize, Bound)> = c.robot.cables.iter().enumerate().filter_map(|(i, cb)| {
                if (t[i] - cb.t_min).abs() <= tol { Some((i, Bound::Min)) }
                else if (t[i] - cb.t_max).abs() <= tol { Some((i, Bound::Max)) }
                else { None }
            }).collect();
            prop_assert_eq!(active, vec![tag]);
        }
    }

    #[test]
    fn qp_meets_the_kkt_conditions_for_any_r(seed in any::<u64>(), r in 1usize..=3, s in 0usize..3, mid in any::<bool>()) {
        let (motion, m) = shapes(r)[s];
        let Some(c) = case(seed, motion, m) else { return Ok(()) };
        let t_ref = if mid { (c.problem.t_min() + c.problem.t_max()) * 0.5 } else { DVector::zeros(m) };
        let Some((t, sol)) = c.problem.qp(t_ref.as_slice()).unwrap() else {
            prop_assert!(!c.problem.is_feasible());
            return Ok(());
        };
        c.residual_ok(&t).map_err(TestCaseError::fail)?;
        c.bounds_ok(&t).map_err(TestCaseError::fail)?;
        // Stationarity: t − t_ref projected on null(J) = Σ u_k·(±e_i) projected.
        let mut g = &t - &t_ref;
        for (&(i, bound), &u) in sol.active.iter().zip(&sol.multipliers) {
            prop_assert!(u >= -1e-9, "negative multiplier {}", u);
            let norm = c.problem.null_space().basis().row(i).norm();
            g[i] -= match bound { Bound::Min => u, Bound::Max => -u } / norm;
        }
        let stat = c.problem.null_space().basis().tr_mul(&g).norm();
        prop_assert!(stat <= 1e-8 * c.problem.scale(), "stationarity {:e}", stat);
    }

    #[test]
    fn min_sum_is_feasible_and_no_worse_than_the_qp(seed in any::<u64>(), r in 1usize..=3, s in 0usize..3) {
        let (motion, m) = shapes(r)[s];
        let Some(c) = case(seed, motion, m) else { return Ok(()) };
        let lp = c.problem.min_sum().unwrap();
        prop_assert_eq!(lp.is_some(), c.problem.is_feasible());
        if let Some(sol) = lp {
            let t = sol.tensions;
            c.residual_ok(&t).map_err(TestCaseError::fail)?;
            c.bounds_ok(&t).map_err(TestCaseError::fail)?;
            let (tq, _) = c.problem.qp(&vec![0.0; m]).unwrap().unwrap();
            prop_assert!(t.sum() <= tq.sum() + 1e-9 * c.problem.scale());
        }
    }

    #[test]
    fn closed_forms_are_feasible_when_they_succeed(seed in any::<u64>(), r in 1usize..=3, s in 0usize..3) {
        let (motion, m) = shapes(r)[s];
        let Some(c) = case(seed, motion, m) else { return Ok(()) };
        let cf = c.problem.closed_form();
        let icf = c.problem.improved_closed_form();
        if let Ok(t) = &cf {
            prop_assert_eq!(Some(t), icf.as_ref().ok());
        }
        for t in [cf.ok(), icf.ok()].into_iter().flatten() {
            c.residual_ok(&t).map_err(TestCaseError::fail)?;
            c.bounds_ok(&t).map_err(TestCaseError::fail)?;
        }
    }

    #[test]
    fn every_policy_returns_balanced_tensions_within_bounds(seed in any::<u64>(), r in 1usize..=3, s in 0usize..3) {
        let (motion, m) = shapes(r)[s];
        let Some(c) = case(seed, motion, m) else { return Ok(()) };
        let feasible = c.problem.is_feasible();
        for method in [Method::PairwiseHull, Method::Clip, Method::Qp] {
            for policy in [Policy::Centroid, Policy::MinNorm, Policy::MinSum, Policy::IntervalMidpoint, Policy::NearestMid] {
                let Ok(d) = c.problem.clone().distribute(method, Some(policy)) else { continue };
                prop_assert_eq!(d.feasible, feasible, "{:?} {:?}", method, policy);
                if let Some(t) = &d.tensions {
                    c.residual_ok(t).map_err(TestCaseError::fail)?;
                    c.bounds_ok(t).map_err(TestCaseError::fail)?;
                }
            }
        }
    }
}

proptest! {
    // Fewer cases: the vertex enumeration at r = 6 solves C(24, 6) systems a case.
    #![proptest_config(with_cases(48))]

    #[test]
    fn min_sum_by_enumeration_and_by_interior_point_agree(seed in any::<u64>(), r in 3usize..=6, s in 0usize..3) {
        let (motion, m) = shapes(r)[s];
        let Some(c) = case(seed, motion, m) else { return Ok(()) };
        let exact = c.problem.min_sum_with(LpSolver::VertexEnumeration).unwrap();
        let ipm = c.problem.min_sum_with(LpSolver::InteriorPoint).unwrap();
        let feasible = c.problem.is_feasible();
        prop_assert_eq!(exact.is_some(), feasible, "enumeration's verdict");
        prop_assert_eq!(ipm.is_some(), feasible, "interior point's verdict");
        if let (Some(a), Some(b)) = (exact, ipm) {
            for t in [&a.tensions, &b.tensions] {
                c.residual_ok(t).map_err(TestCaseError::fail)?;
                c.bounds_ok(t).map_err(TestCaseError::fail)?;
            }
            let (sa, sb) = (a.tensions.sum(), b.tensions.sum());
            prop_assert!((sa - sb).abs() <= 1e-9 * c.problem.scale(), "sums {} vs {} (r = {})", sa, sb, r);
        }
    }
}

/// Seed 5 of the generator: a feasible 8-cable robot where the plain closed form leaves
/// the bounds and Pott's improved closed form recovers (over 3000 seeds, 1699 feasible:
/// closed form 1337, improved 1696).
#[test]
fn improved_closed_form_rescues_a_case_where_plain_closed_form_fails() {
    let c = case(5, SPATIAL, 8).unwrap();
    assert!(c.problem.is_feasible());
    assert!(matches!(
        c.problem.closed_form(),
        Err(cdpr_tension::TensionError::ClosedFormFailed { .. })
    ));
    let t = c.problem.improved_closed_form().unwrap();
    c.residual_ok(&t).unwrap();
    c.bounds_ok(&t).unwrap();
}
