//! Property tests of the model's formulas on random robots: every identity is checked
//! against an independent computation (finite differences, explicit force sums, the
//! printed rotation matrix).

use cdpr_model::pose::exp_so3;
use cdpr_model::{Cable, Load, MotionPattern, Platform, Pose, Robot, WrenchMatrix};
use nalgebra::{DMatrix, DVector, Matrix3, Vector3, Vector6};
use proptest::prelude::*;

/// A random robot: `n` to `n + 4` cables, anchors on a shell 2–3 m from the origin,
/// attachments within 0.3 m of the platform's origin.
#[derive(Debug, Clone)]
struct Case {
    robot: Robot,
    pose: Pose,
    tensions: Vec<f64>,
}

fn vec3(range: std::ops::Range<f64>) -> impl Strategy<Value = Vector3<f64>> {
    (range.clone(), range.clone(), range).prop_map(|(x, y, z)| Vector3::new(x, y, z))
}

fn motion() -> impl Strategy<Value = MotionPattern> {
    prop_oneof![
        Just(MotionPattern::Spatial6),
        Just(MotionPattern::Translational3),
        Just(MotionPattern::Planar3),
    ]
}

fn case() -> impl Strategy<Value = Case> {
    (motion(), 0usize..=4).prop_flat_map(|(motion, extra)| {
        let m = motion.dof() + extra;
        let cable = (
            vec3(-1.0..1.0),
            2.0..3.0f64,
            vec3(-0.3..0.3),
            1.0e4..1.0e5f64,
        )
            .prop_filter("direction must not vanish", |(d, _, _, _)| d.norm() > 0.1)
            .prop_map(|(d, radius, attachment, ea)| {
                Cable::new(d.normalize() * radius, attachment, 0.0, 2000.0).with_ea(ea)
            });
        (
            prop::collection::vec(cable, m),
            vec3(-0.5..0.5),
            vec3(-0.5..0.5),
            prop::collection::vec(1.0..1000.0f64, m),
            vec3(-0.1..0.1),
            0.5..5.0f64,
        )
            .prop_map(move |(cables, p, euler, tensions, com, mass)| Case {
                robot: Robot::new("random", motion, Platform::new(mass, com), cables),
                pose: Pose::new(p, euler),
                tensions,
            })
    })
}

/// The spatial wrench `W = Σ t_i·[u_i ; r_i × u_i]` computed from scratch at a position and
/// rotation, with tensions given per cable.
fn cable_wrench(robot: &Robot, p: &Vector3<f64>, r: &Matrix3<f64>, t: &[f64]) -> Vector6<f64> {
    let mut w = Vector6::zeros();
    for (c, ti) in robot.cables.iter().zip(t) {
        let arm = r * c.attachment;
        let along = c.anchor - (p + arm);
        let f = along / along.norm() * *ti;
        let mu = arm.cross(&f);
        w += Vector6::new(f.x, f.y, f.z, mu.x, mu.y, mu.z);
    }
    w
}

fn lengths(robot: &Robot, p: &Vector3<f64>, r: &Matrix3<f64>) -> Vec<f64> {
    robot
        .cables
        .iter()
        .map(|c| (c.anchor - (p + r * c.attachment)).norm())
        .collect()
}

/// `K = −∂W/∂S` by central differences in the pattern's twist components, either at fixed
/// tensions (`elastic = false`, giving K₁) or with `t(S) = t₀ + diag(k)·(l(S) − l(S₀))`.
fn finite_difference_stiffness(case: &Case, elastic: bool) -> DMatrix<f64> {
    let robot = &case.robot;
    let p0 = case.pose.position;
    let r0 = case.pose.rotation();
    let l0 = lengths(robot, &p0, &r0);
    let k: Vec<f64> = robot
        .cables
        .iter()
        .zip(&l0)
        .map(|(c, l)| c.ea.unwrap() / l)
        .collect();
    let rows = robot.motion.spatial_components();
    let h = 1e-5;
    let wrench_at = |p: Vector3<f64>, r: Matrix3<f64>| {
        let t: Vec<f64> = if elastic {
            lengths(robot, &p, &r)
                .iter()
                .enumerate()
                .map(|(i, l)| case.tensions[i] + k[i] * (l - l0[i]))
                .collect()
        } else {
            case.tensions.clone()
        };
        cable_wrench(robot, &p, &r, &t)
    };
    let mut out = DMatrix::zeros(rows.len(), rows.len());
    for (col, &s) in rows.iter().enumerate() {
        let perturbed = |sign: f64| {
            let mut d = Vector3::zeros();
            d[s % 3] = sign * h;
            if s < 3 {
                wrench_at(p0 + d, r0)
            } else {
                wrench_at(p0, exp_so3(&d) * r0)
            }
        };
        let dw = (perturbed(1.0) - perturbed(-1.0)) / (2.0 * h);
        for (row, &q) in rows.iter().enumerate() {
            out[(row, col)] = -dw[q];
        }
    }
    out
}

fn relative_error(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    (a - b).norm() / b.norm().max(1e-12)
}

/// Whether the pose is comfortably away from a singularity (J of full rank).
fn well_conditioned(case: &Case) -> bool {
    let j = case.robot.wrench_matrix(&case.pose).unwrap().to_dmatrix();
    let sv = j.singular_values();
    sv.min() > 0.05
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn k1_and_k2_match_finite_differences(case in case()) {
        prop_assume!(well_conditioned(&case));
        let t = DVector::from_vec(case.tensions.clone());
        let k = case.robot.stiffness(&case.pose, &t).unwrap();
        let k1_fd = finite_difference_stiffness(&case, false);
        let k_fd = finite_difference_stiffness(&case, true);
        let k2_fd = &k_fd - &k1_fd;
        let e1 = relative_error(&k1_fd, &k.k1);
        let e2 = relative_error(&k2_fd, &k.k2);
        prop_assert!(e1 <= 1e-6, "K1 relative error {e1:e} ({})", case.robot.motion);
        prop_assert!(e2 <= 1e-6, "K2 relative error {e2:e} ({})", case.robot.motion);
    }

    #[test]
    fn euler_stiffness_matches_finite_differences_in_euler_angles(case in case()) {
        prop_assume!(case.robot.motion == MotionPattern::Spatial6);
        let t = DVector::from_vec(case.tensions.clone());
        let k = case.robot.stiffness(&case.pose, &t).unwrap().to_euler();
        let h = 1e-5;
        let mut fd = DMatrix::zeros(6, 6);
        for col in 0..6 {
            let shifted = |sign: f64| {
                let mut a = case.pose.to_array();
                a[col] += sign * h;
                let pose = Pose::from_array(a);
                cable_wrench(&case.robot, &pose.position, &pose.rotation(), &case.tensions)
            };
            let dw = (shifted(1.0) - shifted(-1.0)) / (2.0 * h);
            for row in 0..6 {
                fd[(row, col)] = -dw[row];
            }
        }
        let e = relative_error(&fd, &k.k1);
        prop_assert!(e <= 1e-6, "K1 in Euler coordinates: relative error {e:e}");
    }

    #[test]
    fn j_times_t_is_the_sum_of_cable_forces_and_moments(case in case()) {
        let j = case.robot.wrench_matrix(&case.pose).unwrap();
        let jt = j.apply(&DVector::from_vec(case.tensions.clone())).unwrap();
        let w = cable_wrench(&case.robot, &case.pose.position, &case.pose.rotation(), &case.tensions);
        let rows = case.robot.motion.spatial_components();
        let scale: f64 = case.tensions.iter().sum();
        for (row, &q) in rows.iter().enumerate() {
            prop_assert!((jt[row] - w[q]).abs() <= 1e-12 * scale, "row {row}: {} vs {}", jt[row], w[q]);
        }
        match (&j, case.robot.motion.dof()) {
            (WrenchMatrix::Six(_), 6) | (WrenchMatrix::Three(_), 3) => {}
            _ => prop_assert!(false, "row count does not match the motion pattern"),
        }
    }

    #[test]
    fn rotation_is_orthonormal_and_matches_the_printed_matrix(
        a in -3.2..3.2f64, b in -1.5..1.5f64, g in -3.2..3.2f64,
    ) {
        let r = Pose::from_array([0.0, 0.0, 0.0, a, b, g]).rotation();
        let (sa, ca, sb, cb, sg, cg) = (a.sin(), a.cos(), b.sin(), b.cos(), g.sin(), g.cos());
        // [P1] eq. 2, entry by entry.
        let printed = [
            [cb * cg, sa * sb * cg - ca * sg, ca * sb * cg + sa * sg],
            [cb * sg, sa * sb * sg + ca * cg, ca * sb * sg - sa * cg],
            [-sb, sa * cb, ca * cb],
        ];
        for (i, row) in printed.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                prop_assert!((r[(i, j)] - v).abs() <= 1e-15, "R[{i}][{j}]");
            }
        }
        prop_assert!((r.transpose() * r - Matrix3::identity()).norm() <= 1e-14);
        prop_assert!((r.determinant() - 1.0).abs() <= 1e-14);
        // And it is the composition Rz(γ)·Ry(β)·Rx(α) of elementary rotations.
        let composed = exp_so3(&(Vector3::z() * g)) * exp_so3(&(Vector3::y() * b)) * exp_so3(&(Vector3::x() * a));
        prop_assert!((composed - r).norm() <= 1e-14);
    }

    #[test]
    fn k2_is_symmetric_positive_semidefinite(case in case()) {
        let t = DVector::from_vec(case.tensions.clone());
        let k2 = case.robot.stiffness(&case.pose, &t).unwrap().k2;
        let scale = k2.norm();
        prop_assert!((&k2 - k2.transpose()).norm() <= 1e-12 * scale);
        let min = k2.clone().symmetric_eigenvalues().min();
        prop_assert!(min >= -1e-9 * scale, "smallest eigenvalue {min:e}");
    }

    #[test]
    fn unstretched_length_stiffens_each_cable_by_t_over_l(case in case()) {
        let t = DVector::from_vec(case.tensions.clone());
        let current = case.robot.stiffness(&case.pose, &t).unwrap();
        let unstretched = case.robot
            .stiffness_with(&case.pose, &t, cdpr_model::CableLength::Unstretched)
            .unwrap();
        // k_i grows from EA/l to (EA + t)/l: K₂ grows by J·diag(t/l)·Jᵀ, K₁ is unchanged.
        let kin = case.robot.kinematics(&case.pose).unwrap();
        let j = kin.wrench_matrix(case.robot.motion).to_dmatrix();
        let d = DMatrix::from_diagonal(&DVector::from_fn(t.len(), |i, _| t[i] / kin.lengths[i]));
        let extra = &j * d * j.transpose();
        prop_assert_eq!(&unstretched.k1, &current.k1);
        prop_assert!(relative_error(&(&unstretched.k2 - &current.k2), &extra) <= 1e-9);
    }

    #[test]
    fn gravity_wrench_acts_at_the_centre_of_mass(case in case()) {
        let load = Load { force: Vector3::new(1.0, -2.0, 3.0), moment: Vector3::new(0.5, 0.0, -0.5) };
        let w = case.robot.spatial_external_wrench(&case.pose, &load);
        let weight = case.robot.gravity * case.robot.platform.mass;
        let lever = case.pose.rotation() * case.robot.platform.com;
        let mu = lever.cross(&weight) + load.moment;
        let f = weight + load.force;
        let expected = [f.x, f.y, f.z, mu.x, mu.y, mu.z];
        for k in 0..6 {
            prop_assert!((w[k] - expected[k]).abs() <= 1e-12, "component {k}");
        }
        let reduced = case.robot.external_wrench(&case.pose, &load);
        let rows = case.robot.motion.spatial_components();
        prop_assert_eq!(reduced.len(), rows.len());
        for (row, &q) in rows.iter().enumerate() {
            prop_assert_eq!(reduced[row], w[q]);
        }
    }

    #[test]
    fn pose_change_solves_k_delta_s_equals_delta_w(case in case(), scale in 0.1..10.0f64) {
        prop_assume!(well_conditioned(&case));
        let t = DVector::from_vec(case.tensions.clone());
        let k = case.robot.stiffness(&case.pose, &t).unwrap();
        let n = case.robot.dof();
        let dw = DVector::from_fn(n, |i, _| scale * (1.0 + i as f64));
        let ds = k.pose_change(&dw).unwrap();
        let back = k.total() * &ds;
        prop_assert!((back - &dw).norm() <= 1e-8 * dw.norm(), "K·δS ≠ δw");
    }

    #[test]
    fn scalar_measures_are_consistent(case in case()) {
        use cdpr_model::StiffnessMeasure::*;
        let t = DVector::from_vec(case.tensions.clone());
        let k = case.robot.stiffness(&case.pose, &t).unwrap();
        let total = k.total();
        let fro: f64 = total.iter().map(|v| v * v).sum::<f64>().sqrt();
        prop_assert!((k.measure(Frobenius) - fro).abs() <= 1e-12 * fro);
        let spectral = k.measure(Spectral);
        let n = total.nrows() as f64;
        prop_assert!(spectral <= fro * (1.0 + 1e-12) && fro <= spectral * n.sqrt() * (1.0 + 1e-12));
        // Rayleigh: the smallest eigenvalue of the symmetric part is at most every diagonal entry.
        let min_eig = k.measure(MinEigenvalue);
        for i in 0..total.nrows() {
            prop_assert!(min_eig <= total[(i, i)] + 1e-9 * fro);
        }
    }
}

#[test]
fn zero_length_cable_names_the_cable_and_the_pose() {
    let robot = Robot::new(
        "degenerate",
        MotionPattern::Translational3,
        Platform::new(1.0, Vector3::zeros()),
        (0..4)
            .map(|i| {
                Cable::new(
                    Vector3::new(i as f64, 0.0, 0.0),
                    Vector3::zeros(),
                    1.0,
                    10.0,
                )
                .with_ea(1e4)
            })
            .collect(),
    )
    .with_gravity(Vector3::new(0.0, 0.0, 9.81));
    let pose = Pose::from_position(Vector3::new(2.0, 0.0, 0.0));
    let err = robot.kinematics(&pose).unwrap_err();
    assert_eq!(
        err,
        cdpr_model::ModelError::ZeroLengthCable { cable: 2, pose }
    );
    assert!(
        err.to_string().contains("cable 3 (robot.cables[2])"),
        "{err}"
    );
    assert!(err.to_string().contains("(2, 0, 0 m"), "{err}");
    let nan = Pose::from_position(Vector3::new(f64::NAN, 0.0, 0.0));
    assert!(matches!(
        robot.kinematics(&nan),
        Err(cdpr_model::ModelError::NonFinitePose { .. })
    ));
}
