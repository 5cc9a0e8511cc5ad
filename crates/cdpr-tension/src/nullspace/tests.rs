//! Unit tests of the null-space QR.
use super::*;
use nalgebra::Matrix3xX;

#[test]
fn rank_deficient_planar_cables_name_the_pose() {
    // Four cables all in the plane z = 0: the z row of J is zero.
    let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
        1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0,
    ]));
    let pose = Pose::from_array([0.5, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let e = NullSpace::new(&j, &[0.0; 3], &pose).unwrap_err();
    match e {
        TensionError::RankDeficient {
            rank, dof, pose: p, ..
        } => {
            assert_eq!((rank, dof), (2, 3));
            assert_eq!(p, pose);
        }
        other => panic!("unexpected {other:?}"),
    }
}

#[test]
fn square_matrix_has_empty_basis_and_exact_solution() {
    let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
        1.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 4.0,
    ]));
    let ns = NullSpace::new(&j, &[-1.0, -2.0, -4.0], &Pose::from_array([0.0; 6])).unwrap();
    assert_eq!(ns.redundancy(), 0);
    for v in ns.t_particular.iter() {
        assert!((v - 1.0).abs() < 1e-15);
    }
}

#[test]
fn fixed_size_and_dynamic_factorisations_agree() {
    // A deterministic 6 × 8 matrix and wrench.
    let m = 8;
    let jt: Vec<f64> = (0..6 * m)
        .map(|k| ((k as f64 * 12.9898).sin() * 43758.5453).fract())
        .collect();
    let w = [1.0, -2.0, 3.0, 0.5, -0.25, 0.125];
    let pose = Pose::from_array([0.0; 6]);
    let run = |fixed: bool| {
        let mut a = jt.clone();
        let mut t_p = vec![0.0; m];
        let mut basis = vec![0.0; m * 2];
        if fixed {
            factor_m::<6, 8>(&mut a, m, None, &w, &pose, &mut t_p, &mut basis).unwrap();
        } else {
            factor_m::<6, 0>(&mut a, m, None, &w, &pose, &mut t_p, &mut basis).unwrap();
        }
        (t_p, basis)
    };
    let (a, b) = (run(true), run(false));
    for (x, y) in a.0.iter().chain(&a.1).zip(b.0.iter().chain(&b.1)) {
        assert!((x - y).abs() < 1e-12);
    }
}
