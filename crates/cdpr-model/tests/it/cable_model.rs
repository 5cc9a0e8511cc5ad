//! The cable model (`Cable::at`, `Cable::span`): its answers are, bit for bit, the
//! formulas each layer wrote for itself before it existed, and its length derivative is
//! the finite difference of its length in every motion pattern.

use cdpr_model::pose::exp_so3;
use cdpr_model::{Cable, MotionPattern, Platform, Pose, Robot, Span};
use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;

fn vec3(range: std::ops::Range<f64>) -> impl Strategy<Value = Vector3<f64>> {
    (range.clone(), range.clone(), range).prop_map(|(x, y, z)| Vector3::new(x, y, z))
}

/// A cable with its anchor on a shell 1.5–3 m from the origin, attachment within 0.3 m.
fn cable() -> impl Strategy<Value = Cable> {
    (vec3(-1.0..1.0), 1.5..3.0f64, vec3(-0.3..0.3))
        .prop_filter("direction must not vanish", |(d, _, _)| d.norm() > 0.1)
        .prop_map(|(d, radius, b)| Cable::new(d.normalize() * radius, b, 1.0, 100.0))
}

/// A pose near the origin, angles within ±0.6 rad.
fn pose() -> impl Strategy<Value = Pose> {
    (vec3(-0.5..0.5), vec3(-0.6..0.6)).prop_map(|(p, e)| Pose::new(p, e))
}

fn bits(v: &Vector3<f64>) -> [u64; 3] {
    [v.x.to_bits(), v.y.to_bits(), v.z.to_bits()]
}

fn robot(motion: MotionPattern, cables: Vec<Cable>) -> Robot {
    Robot::new(
        "random",
        motion,
        Platform::new(1.0, Vector3::zeros()),
        cables,
    )
    .with_gravity(Vector3::new(0.0, 0.0, -9.81))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Against the expressions of kinematics.rs, wrench.rs and collide/cable.rs as they
    /// were written before the model (`a − (p + R·b)`, `p + R·b`, `r × u`): every bit.
    #[test]
    fn the_model_answers_the_old_formulas_bit_for_bit(c in cable(), pose in pose()) {
        let (p, r) = (pose.position, pose.rotation());
        let g = c.at(0, &p, &r).unwrap();
        // kinematics.rs: r = R·b, B = p + r, L = a − B, l = ‖L‖, u = L/l.
        let arm = r * c.attachment;
        let b = p + arm;
        let l_vec = c.anchor - b;
        let l = l_vec.norm();
        prop_assert_eq!(bits(&g.arm), bits(&arm));
        prop_assert_eq!(bits(&g.attachment), bits(&b));
        prop_assert_eq!(bits(&g.exit), bits(&c.anchor));
        prop_assert_eq!(g.length.to_bits(), l.to_bits());
        prop_assert_eq!(bits(&g.direction), bits(&(l_vec / l)));
        // wrench.rs: L = a − (p + r), J = [u ; r × u], planar (r × u)_z = r_x·u_y − r_y·u_x.
        let u = (c.anchor - (p + r * c.attachment)) / l;
        let mo = arm.cross(&u);
        let old = [u[0], u[1], u[2], mo[0], mo[1], mo[2]];
        prop_assert_eq!(g.wrench().map(f64::to_bits), old.map(f64::to_bits));
        prop_assert_eq!(g.wrench()[5].to_bits(), (arm[0] * u[1] - arm[1] * u[0]).to_bits());
        // collide/cable.rs: the segment [a, p + R·b], the same from the span.
        let old_b = pose.position + pose.rotation() * c.attachment;
        prop_assert_eq!(bits(&c.attachment_point(&p, &r)), bits(&old_b));
        let Span::Straight { exit, attachment } = c.span(&p, &r) else {
            panic!("a point-anchor cable's span is straight");
        };
        prop_assert_eq!((bits(&exit), bits(&attachment)), (bits(&c.anchor), bits(&old_b)));
        prop_assert_eq!(g.span(), c.span(&p, &r));
    }

    /// The robot's kinematics and wrench columns are the model's, cable by cable.
    #[test]
    fn kinematics_and_wrench_columns_are_the_models(
        cables in prop::collection::vec(cable(), 6..9),
        pose in pose(),
    ) {
        let robot = robot(MotionPattern::Spatial6, cables);
        let kin = robot.kinematics(&pose).unwrap();
        let (p, r) = (pose.position, pose.rotation());
        let mut columns = Vec::new();
        robot.for_each_wrench_column(&pose, |_, col| columns.push(col.to_vec())).unwrap();
        for (i, c) in robot.cables.iter().enumerate() {
            let g = c.at(i, &p, &r).unwrap();
            prop_assert_eq!(kin.lengths[i].to_bits(), g.length.to_bits());
            prop_assert_eq!(bits(&kin.unit_vector(i)), bits(&g.direction));
            prop_assert_eq!(&columns[i], &g.wrench().to_vec());
        }
    }

    /// `∂l/∂S = −J_iᵀ` against central differences of the length, in the coordinates of
    /// each motion pattern: the twist `(δp, δθ)` (spatial6), the position
    /// (translational3), and x, y and the yaw of the pose (planar3, at zero roll and pitch
    /// where the yaw rate is `ω_z`).
    #[test]
    fn the_length_derivative_is_the_finite_difference_of_the_length(
        c in cable(),
        pose in pose(),
        motion in prop_oneof![
            Just(MotionPattern::Spatial6),
            Just(MotionPattern::Translational3),
            Just(MotionPattern::Planar3),
        ],
    ) {
        let pose = match motion {
            MotionPattern::Spatial6 => pose,
            _ => Pose::new(pose.position, Vector3::new(0.0, 0.0, pose.euler.z)),
        };
        let (p, r) = (pose.position, pose.rotation());
        let derivative = c.at(0, &p, &r).unwrap().length_derivative();
        let length = |p: Vector3<f64>, r: Matrix3<f64>| c.at(0, &p, &r).unwrap().length;
        let h = 1e-6;
        for &k in motion.spatial_components() {
            let step = |sign: f64| {
                let mut d = Vector3::zeros();
                d[k % 3] = sign * h;
                match (k < 3, motion) {
                    (true, _) => length(p + d, r),
                    (false, MotionPattern::Planar3) => {
                        let mut a = pose.to_array();
                        a[k] += sign * h;
                        length(p, Pose::from_array(a).rotation())
                    }
                    (false, _) => length(p, exp_so3(&d) * r),
                }
            };
            let fd = (step(1.0) - step(-1.0)) / (2.0 * h);
            prop_assert!((fd - derivative[k]).abs() < 1e-7, "{:?} row {}: {} vs {}", motion, k, fd, derivative[k]);
        }
    }
}

#[test]
fn a_moved_anchor_moves_the_exit_point_and_nothing_else() {
    let c = Cable::new(
        Vector3::new(2.0, 0.0, 1.0),
        Vector3::new(0.1, 0.0, 0.0),
        1.0,
        100.0,
    )
    .with_ea(1e4);
    let moved = c.with_anchor(Vector3::new(2.0, 1.0, 1.0));
    let (p, r) = (Vector3::zeros(), Matrix3::identity());
    assert_eq!(moved.fixed_exit(), Some(Vector3::new(2.0, 1.0, 1.0)));
    assert_eq!(moved.attachment_point(&p, &r), c.attachment_point(&p, &r));
    assert_eq!(
        (moved.t_min, moved.t_max, moved.ea),
        (c.t_min, c.t_max, c.ea)
    );
    // The length grows from √(1.9² + 1) to √(1.9² + 1 + 1).
    let g = moved.at(0, &p, &r).unwrap();
    assert!((g.length - (1.9f64.powi(2) + 2.0).sqrt()).abs() < 1e-15);
}
