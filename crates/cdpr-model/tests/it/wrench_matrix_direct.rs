//! The wrench matrix filled straight from the cables equals the one built from the
//! kinematics (`Kinematics::wrench_matrix`), bit for bit, for every motion pattern, and its
//! allocation-free forms give the same columns.

use cdpr_model::{MotionPattern, Pose, Scene};

fn poses() -> Vec<Pose> {
    (0..27)
        .map(|k| {
            let (a, b, c) = ((k % 3) as f64, ((k / 3) % 3) as f64, (k / 9) as f64);
            Pose::from_array([
                0.3 + 0.4 * a,
                0.2 + 0.35 * b,
                0.4 + 0.3 * c,
                0.05 * a,
                -0.04 * b,
                0.03 * c,
            ])
        })
        .collect()
}

#[test]
fn direct_fill_equals_the_kinematics_route_for_every_motion_pattern() {
    let text = include_str!("../../../../fixtures/s2_ipanema1.json");
    for motion in [
        MotionPattern::Spatial6,
        MotionPattern::Translational3,
        MotionPattern::Planar3,
    ] {
        let mut scene = Scene::from_json_str(text).unwrap();
        scene.robot.motion = motion;
        let robot = &scene.robot;
        let mut filled = robot.wrench_matrix(&poses()[0]).unwrap();
        for pose in poses() {
            let via_kinematics = robot.kinematics(&pose).unwrap().wrench_matrix(motion);
            let direct = robot.wrench_matrix(&pose).unwrap();
            assert_eq!(direct, via_kinematics, "{motion:?} at {pose}");
            robot.fill_wrench_matrix(&pose, &mut filled).unwrap();
            assert_eq!(filled, via_kinematics);
            let jd = via_kinematics.to_dmatrix();
            let mut seen = 0;
            robot
                .for_each_wrench_column(&pose, |i, col| {
                    assert_eq!(col, jd.column(i).as_slice());
                    seen += 1;
                })
                .unwrap();
            assert_eq!(seen, robot.cables.len());
        }
    }
}

#[test]
fn bad_poses_and_shapes_are_errors() {
    let scene =
        Scene::from_json_str(include_str!("../../../../fixtures/s2_ipanema1.json")).unwrap();
    let robot = &scene.robot;
    let nan = Pose::from_array([f64::NAN, 0.0, 1.0, 0.0, 0.0, 0.0]);
    assert!(robot.wrench_matrix(&nan).is_err());
    assert!(robot.for_each_wrench_column(&nan, |_, _| ()).is_err());
    // At an anchor the cable has zero length.
    let at_anchor = Pose::from_position(robot.cables[0].anchor - robot.cables[0].attachment);
    assert!(robot.wrench_matrix(&at_anchor).is_err());
    let mut three = cdpr_model::WrenchMatrix::Three(nalgebra::Matrix3xX::zeros(8));
    assert!(robot.fill_wrench_matrix(&poses()[0], &mut three).is_err());
}
