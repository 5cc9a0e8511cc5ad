//! The motion state and the trajectory: the angular velocity and acceleration against
//! finite differences of the rotation `R(φ(t))` (`[ω]× = Ṙ·Rᵀ`), the motion patterns'
//! restrictions, and a trajectory's checks and interpolation.

use cdpr_model::pose::skew;
use cdpr_model::{
    Acceleration, ModelError, MotionPattern, MotionState, Pose, Trajectory, TrajectorySample, Twist,
};
use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;

fn vec3(range: std::ops::Range<f64>) -> impl Strategy<Value = Vector3<f64>> {
    (range.clone(), range.clone(), range).prop_map(|(x, y, z)| Vector3::new(x, y, z))
}

/// `R` at the Euler angles `φ`.
fn rotation(euler: &Vector3<f64>) -> Matrix3<f64> {
    Pose::new(Vector3::zeros(), *euler).rotation()
}

/// The vector of a (nearly) skew-symmetric matrix, from its antisymmetric part.
fn vee(m: &Matrix3<f64>) -> Vector3<f64> {
    let a = (m - m.transpose()) * 0.5;
    Vector3::new(a[(2, 1)], a[(0, 2)], a[(1, 0)])
}

proptest! {
    /// `[ω]× = Ṙ·Rᵀ` along `φ(t) = φ + t·φ̇`, `Ṙ` by central differences: `ω = E(φ)·φ̇`
    /// (away from gimbal lock, β within 1.2 rad of level).
    #[test]
    fn omega_is_e_times_the_euler_rates(
        euler in vec3(-1.2..1.2),
        rates in vec3(-2.0..2.0),
        velocity in vec3(-1.0..1.0),
    ) {
        let pose = Pose::new(Vector3::new(0.1, 0.2, 0.3), euler);
        let twist = Twist::from_euler_rates(&pose, velocity, rates);
        let h = 1e-6;
        let r_dot = (rotation(&(euler + rates * h)) - rotation(&(euler - rates * h))) / (2.0 * h);
        let w_fd = r_dot * pose.rotation().transpose();
        // The product is skew-symmetric (to the differences' error) and its vector is ω.
        prop_assert!((w_fd + w_fd.transpose()).amax() < 1e-8);
        prop_assert!((skew(&twist.angular) - w_fd).amax() < 1e-8, "{} vs {}", twist.angular, vee(&w_fd));
        prop_assert_eq!(twist.linear, velocity);
        // The inverse gives the rates back.
        let back = twist.euler_rates(&pose).unwrap();
        prop_assert!((back - rates).amax() < 1e-12 * (1.0 + rates.amax()) / pose.euler.y.cos());
    }

    /// `α = d/dt ω(t)` along `φ(t) = φ + t·φ̇ + ½t²·φ̈`, by central differences of
    /// `ω(t) = vee(Ṙ·Rᵀ)` — itself from differences of `R`, so `E` is not used.
    #[test]
    fn alpha_is_the_derivative_of_omega(
        euler in vec3(-1.2..1.2),
        rates in vec3(-2.0..2.0),
        accelerations in vec3(-3.0..3.0),
    ) {
        let pose = Pose::new(Vector3::zeros(), euler);
        let phi = |t: f64| euler + rates * t + accelerations * (0.5 * t * t);
        let omega = |t: f64| {
            let h = 1e-5;
            let r_dot = (rotation(&phi(t + h)) - rotation(&phi(t - h))) / (2.0 * h);
            vee(&(r_dot * rotation(&phi(t)).transpose()))
        };
        let dt = 1e-4;
        let alpha_fd = (omega(dt) - omega(-dt)) / (2.0 * dt);
        let a = Acceleration::from_euler_rates(&pose, Vector3::x(), rates, accelerations);
        prop_assert!((a.angular - alpha_fd).amax() < 1e-6, "{} vs {}", a.angular, alpha_fd);
        prop_assert_eq!(a.linear, Vector3::x());
    }
}

#[test]
fn the_euler_rates_are_undefined_at_gimbal_lock() {
    let locked = Pose::from_array([0.0, 0.0, 0.0, 0.3, std::f64::consts::FRAC_PI_2, 0.0]);
    let t = Twist::new(Vector3::zeros(), Vector3::new(1.0, 0.0, 0.0));
    assert_eq!(t.euler_rates(&locked), None);
}

#[test]
fn each_pattern_restricts_the_twist_and_the_acceleration_to_its_components() {
    let pose = Pose::from_array([0.0; 6]);
    let unit = |k: usize| {
        let mut v = [0.0; 6];
        v[k] = 1.0;
        (
            Vector3::new(v[0], v[1], v[2]),
            Vector3::new(v[3], v[4], v[5]),
        )
    };
    for motion in [
        MotionPattern::Spatial6,
        MotionPattern::Translational3,
        MotionPattern::Planar3,
    ] {
        for k in 0..6 {
            let (lin, ang) = unit(k);
            let moving = MotionState::new(pose, Twist::new(lin, ang), Acceleration::zero());
            let accelerating = MotionState::new(pose, Twist::zero(), Acceleration::new(lin, ang));
            let allowed = motion.spatial_components().contains(&k);
            for (state, part) in [(moving, "twist"), (accelerating, "acceleration")] {
                match state.check_motion(motion, "s") {
                    Ok(()) => assert!(allowed, "{motion} {part} {k}"),
                    Err(ModelError::Invalid { path, .. }) => {
                        assert!(!allowed, "{motion} {part} {k}");
                        let half = if k < 3 { "linear" } else { "angular" };
                        assert_eq!(path, format!("s.{part}.{half}[{}]", k % 3));
                    }
                    Err(e) => panic!("{e}"),
                }
            }
        }
    }
    // translational3: ω = 0; planar3: v_z = ω_x = ω_y = 0.
    assert_eq!(
        MotionPattern::Translational3.spatial_components(),
        &[0, 1, 2]
    );
    assert_eq!(MotionPattern::Planar3.spatial_components(), &[0, 1, 5]);
}

fn at(t: f64, x: f64) -> TrajectorySample {
    let pose = Pose::from_array([x, 2.0 * x, 1.0, 0.0, 0.0, 0.1 * x]);
    let twist = Twist::new(Vector3::new(x, 0.0, 0.0), Vector3::new(0.0, 0.0, -x));
    TrajectorySample::new(t, MotionState::new(pose, twist, Acceleration::zero()))
}

#[test]
fn a_trajectory_checks_its_times_and_states() {
    let path = |r: Result<Trajectory, ModelError>| match r.unwrap_err() {
        ModelError::Invalid { path, .. } | ModelError::NonFinite { path, .. } => path,
        e => panic!("{e}"),
    };
    assert_eq!(path(Trajectory::new(vec![])), "trajectory.samples");
    assert_eq!(
        path(Trajectory::new(vec![
            at(0.0, 0.0),
            at(1.0, 1.0),
            at(0.5, 2.0)
        ])),
        "trajectory.samples[2].t"
    );
    assert_eq!(
        path(Trajectory::new(vec![at(0.0, 0.0), at(0.0, 1.0)])),
        "trajectory.samples[1].t"
    );
    assert_eq!(
        path(Trajectory::new(vec![at(f64::NAN, 0.0)])),
        "trajectory.samples[0].t"
    );
    let mut bad = at(1.0, 1.0);
    bad.state.acceleration.angular.y = f64::INFINITY;
    assert_eq!(
        path(Trajectory::new(vec![at(0.0, 0.0), bad])),
        "trajectory.samples[1].acceleration.angular[1]"
    );
    let mut lost = at(1.0, 1.0);
    lost.state.pose.position.x = f64::NAN;
    assert!(matches!(
        Trajectory::new(vec![lost]),
        Err(ModelError::NonFinitePose { .. })
    ));
    // The pattern's restriction, per sample.
    let traj = Trajectory::new(vec![at(0.0, 0.0), at(1.0, 1.0)]).unwrap();
    assert!(traj.check_motion(MotionPattern::Planar3).is_ok());
    let e = traj
        .check_motion(MotionPattern::Translational3)
        .unwrap_err();
    assert!(
        e.to_string()
            .starts_with("trajectory.samples[1].twist.angular[2]: "),
        "{e}"
    );
}

#[test]
fn a_trajectory_is_exact_at_its_samples_and_linear_between() {
    let samples = vec![at(0.0, 0.0), at(0.5, 1.0), at(2.0, -3.0)];
    let traj = Trajectory::new(samples.clone()).unwrap();
    assert_eq!((traj.start_time(), traj.end_time()), (0.0, 2.0));
    for s in &samples {
        assert_eq!(traj.state_at(s.t).unwrap(), s.state);
    }
    // A quarter of the way from the second sample to the third: x = 1 + ¼·(−3 − 1) = 0.
    let mid = traj.state_at(0.875).unwrap();
    assert!(mid.pose.position.x.abs() < 1e-15);
    assert!((mid.pose.euler.z - 0.0).abs() < 1e-15);
    assert!((mid.twist.angular.z - 0.0).abs() < 1e-15);
    let q = traj.state_at(0.125).unwrap(); // between the first two: x = ¼
    assert!((q.pose.position - Vector3::new(0.25, 0.5, 1.0)).norm() < 1e-15);
    assert!((q.twist.linear.x - 0.25).abs() < 1e-15);
    for t in [-0.1, 2.1, f64::NAN] {
        assert!(
            matches!(traj.state_at(t), Err(ModelError::OutOfRange { ref path, .. }) if path == "t"),
            "{t}"
        );
    }
    // One sample: a state at one instant.
    let one = Trajectory::new(vec![at(3.0, 1.0)]).unwrap();
    assert_eq!(one.state_at(3.0).unwrap(), at(3.0, 1.0).state);
    assert!(one.state_at(3.0 + 1e-9).is_err());
}
