//! Forward kinematics round trip on random robots: pose → lengths (the closed-form
//! inverse kinematics) → pose (damped Gauss–Newton from a nearby start) gives the pose
//! back, and inconsistent lengths are reported as not converged.

use cdpr_model::forward::{ForwardOptions, forward_kinematics};
use cdpr_model::{Cable, MotionPattern, Platform, Pose, Robot};
use nalgebra::Vector3;
use proptest::prelude::*;

/// A robot with `m` cables: anchors near the corners of a 4 × 3 × 2 m frame (jittered
/// by up to 0.3 m), attachments within 0.15 m of the platform frame's origin.
fn robot(motion: MotionPattern, jitter: &[[f64; 6]]) -> Robot {
    let corners = [
        [-2.0, -1.5, 2.0],
        [2.0, -1.5, 2.0],
        [2.0, 1.5, 2.0],
        [-2.0, 1.5, 2.0],
        [-2.0, -1.5, 0.0],
        [2.0, -1.5, 0.0],
        [2.0, 1.5, 0.0],
        [-2.0, 1.5, 0.0],
    ];
    let cables = jitter
        .iter()
        .enumerate()
        .map(|(i, j)| {
            let c = corners[i % corners.len()];
            Cable {
                anchor: Vector3::new(c[0] + j[0], c[1] + j[1], c[2] + j[2]),
                attachment: Vector3::new(j[3], j[4], j[5]) * 0.5,
                t_min: 1.0,
                t_max: 1000.0,
                ea: Some(1e5),
            }
        })
        .collect();
    Robot {
        name: "random".into(),
        motion,
        gravity: Vector3::new(0.0, 0.0, -9.81),
        platform: Platform {
            mass: 1.0,
            com: Vector3::zeros(),
            box_size: None,
            box_center: Vector3::zeros(),
        },
        cables,
        reach: None,
    }
}

fn jitters(m: usize) -> impl Strategy<Value = Vec<[f64; 6]>> {
    prop::collection::vec(prop::array::uniform6(-0.3..0.3f64), m)
}

fn round_trip(robot: &Robot, truth: [f64; 6], start: [f64; 6]) -> Result<(), TestCaseError> {
    let truth = Pose::from_array(truth);
    let lengths: Vec<f64> = robot
        .kinematics(&truth)
        .unwrap()
        .lengths
        .iter()
        .copied()
        .collect();
    let s = forward_kinematics(
        robot,
        &lengths,
        &Pose::from_array(start),
        &ForwardOptions::default(),
    )
    .unwrap();
    prop_assert!(
        s.converged,
        "residual {} after {} iterations",
        s.residual,
        s.iterations
    );
    // Re-checked independently: the lengths at the pose found.
    let back = robot.kinematics(&s.pose).unwrap().lengths;
    for (a, b) in back.iter().zip(&lengths) {
        prop_assert!((a - b).abs() <= 1e-9);
    }
    for (a, b) in s.pose.to_array().iter().zip(truth.to_array()) {
        prop_assert!((a - b).abs() < 1e-6, "{} vs {}", s.pose, truth);
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn spatial6_round_trips(j in jitters(8), p in prop::array::uniform6(-0.3..0.3f64),
                            d in prop::array::uniform6(-0.05..0.05f64)) {
        let robot = robot(MotionPattern::Spatial6, &j);
        let truth = [p[0], p[1], 1.0 + p[2], p[3], p[4], p[5]];
        let start: Vec<f64> = truth.iter().zip(d).map(|(t, d)| t + d).collect();
        round_trip(&robot, truth, start.try_into().unwrap())?;
    }

    #[test]
    fn translational3_round_trips(j in jitters(4), p in prop::array::uniform3(-0.5..0.5f64),
                                  d in prop::array::uniform3(-0.2..0.2f64)) {
        let robot = robot(MotionPattern::Translational3, &j);
        let truth = [p[0], p[1], 1.0 + p[2], 0.0, 0.0, 0.0];
        let start = [truth[0] + d[0], truth[1] + d[1], truth[2] + d[2], 0.0, 0.0, 0.0];
        round_trip(&robot, truth, start)?;
    }

    #[test]
    fn planar3_round_trips(j in jitters(4), p in prop::array::uniform3(-0.5..0.5f64),
                           d in prop::array::uniform3(-0.1..0.1f64)) {
        let robot = robot(MotionPattern::Planar3, &j);
        // z, roll and pitch are the start's: the pattern does not move them.
        let truth = [p[0], p[1], 1.0, 0.0, 0.0, p[2]];
        let start = [truth[0] + d[0], truth[1] + d[1], 1.0, 0.0, 0.0, truth[5] + d[2]];
        round_trip(&robot, truth, start)?;
    }
}

#[test]
fn inconsistent_lengths_do_not_converge() {
    let robot = robot(MotionPattern::Translational3, &[[0.0; 6]; 4]);
    // Four cables of 0.1 m cannot all reach a platform: no pose has these lengths.
    let s = forward_kinematics(
        &robot,
        &[0.1; 4],
        &Pose::from_position(Vector3::new(0.0, 0.0, 1.0)),
        &ForwardOptions::default(),
    )
    .unwrap();
    assert!(!s.converged && s.residual > 1.0, "{s:?}");
    assert!(s.pose.is_finite());
}

#[test]
fn wrong_lengths_are_errors_naming_the_entry() {
    let robot = robot(MotionPattern::Translational3, &[[0.0; 6]; 4]);
    let from = Pose::from_position(Vector3::new(0.0, 0.0, 1.0));
    let o = ForwardOptions::default();
    let e = forward_kinematics(&robot, &[1.0; 3], &from, &o).unwrap_err();
    assert!(e.to_string().contains("lengths"), "{e}");
    let e = forward_kinematics(&robot, &[1.0, f64::NAN, 1.0, 1.0], &from, &o).unwrap_err();
    assert!(e.to_string().contains("lengths[1]"), "{e}");
    let e = forward_kinematics(&robot, &[1.0, 1.0, -2.0, 1.0], &from, &o).unwrap_err();
    assert!(e.to_string().contains("lengths[2]"), "{e}");
}
