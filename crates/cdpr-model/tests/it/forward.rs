//! Forward kinematics round trip on random robots: pose → lengths (the closed-form
//! inverse kinematics) → pose (damped Gauss–Newton from a nearby start) gives the pose
//! back, and inconsistent lengths are reported as not converged.

use cdpr_model::forward::{ForwardOptions, forward_kinematics};
use cdpr_model::{Cable, MotionPattern, Platform, Pose, Robot};
use nalgebra::{DMatrix, Vector3};
use proptest::prelude::*;
use proptest::strategy::ValueTree;
use proptest::test_runner::TestRunner;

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
            Cable::new(
                Vector3::new(c[0] + j[0], c[1] + j[1], c[2] + j[2]),
                Vector3::new(j[3], j[4], j[5]) * 0.5,
                1.0,
                1000.0,
            )
            .with_ea(1e5)
        })
        .collect();
    Robot::new(
        "random",
        motion,
        Platform::new(1.0, Vector3::zeros()),
        cables,
    )
}

fn jitters(m: usize) -> impl Strategy<Value = Vec<[f64; 6]>> {
    prop::collection::vec(prop::array::uniform6(-0.3..0.3f64), m)
}

/// What a round trip came back with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Outcome {
    /// The pose the lengths were made at.
    Truth,
    /// A local minimum of `½‖l(q) − l*‖²` other than the truth, reported as not converged.
    LocalMinimum,
}

/// The lengths at `truth` → [`forward_kinematics`] from `start` → either the truth (the
/// lengths re-checked at the pose found) or a genuine local minimum. Damped Gauss–Newton is
/// a local method: 4 lengths for 3 coordinates (or 8 for 6) can have a minimum with a
/// residual of a fraction of a millimetre between a nearby start and the truth. The solver
/// must then say it did not converge, and stop where the gradient `Jᵀr` vanishes (`J` by
/// central differences here, independently of the solver's), not anywhere on the way.
fn round_trip(robot: &Robot, truth: [f64; 6], start: [f64; 6]) -> Result<Outcome, TestCaseError> {
    let truth = Pose::from_array(truth);
    let lengths = robot.kinematics(&truth).unwrap().lengths;
    let o = ForwardOptions::default();
    let s = forward_kinematics(robot, lengths.as_slice(), &Pose::from_array(start), &o).unwrap();
    // Re-checked independently: the lengths at the pose found.
    let r = robot.kinematics(&s.pose).unwrap().lengths - &lengths;
    prop_assert!(
        (r.norm() - s.residual).abs() <= 1e-12,
        "{} vs {}",
        r.norm(),
        s.residual
    );
    let free = robot.motion.spatial_components();
    if s.converged {
        prop_assert!(r.amax() <= 1e-9);
        // To first order the coordinates are off by `J⁺·r`: at most ‖r‖/σ_min(J).
        // (A robot whose rotations the lengths do not fix, σ_min = 0, bounds nothing.)
        let sigma_min = jacobian(robot, &truth).singular_values().min();
        let (found, truth) = (s.pose.to_array(), truth.to_array());
        let error = free
            .iter()
            .map(|&i| (found[i] - truth[i]).powi(2))
            .sum::<f64>()
            .sqrt();
        prop_assert!(
            sigma_min <= 0.0 || error <= 2.0 * s.residual / sigma_min + 1e-12,
            "{} vs {}: {error} off with σ_min {sigma_min}",
            s.pose,
            Pose::from_array(truth)
        );
        return Ok(Outcome::Truth);
    }
    prop_assert!(s.residual > o.tolerance);
    let jac = jacobian(robot, &s.pose);
    let gradient = jac.tr_mul(&r);
    prop_assert!(
        gradient.norm() <= 1e-6 * jac.norm() * r.norm(),
        "stopped at {} with residual {} where Jᵀr = {} is not zero",
        s.pose,
        s.residual,
        gradient.norm()
    );
    Ok(Outcome::LocalMinimum)
}

/// `∂l/∂q` over the pattern's free coordinates at `pose`, by central differences (step
/// 1e-6).
fn jacobian(robot: &Robot, pose: &Pose) -> DMatrix<f64> {
    let free = robot.motion.spatial_components();
    let at = pose.to_array();
    let mut jac = DMatrix::zeros(robot.cable_count(), free.len());
    const H: f64 = 1e-6;
    for (k, &i) in free.iter().enumerate() {
        let (mut plus, mut minus) = (at, at);
        plus[i] += H;
        minus[i] -= H;
        let lp = robot.kinematics(&Pose::from_array(plus)).unwrap().lengths;
        let lm = robot.kinematics(&Pose::from_array(minus)).unwrap().lengths;
        jac.set_column(k, &((lp - lm) / (2.0 * H)));
    }
    jac
}

/// The three patterns' round trips: the robot (from `jitters`), the truth and the start
/// (from the pattern's pose and offset draws).
fn spatial6_case(j: &[[f64; 6]], p: [f64; 6], d: [f64; 6]) -> Result<Outcome, TestCaseError> {
    let robot = robot(MotionPattern::Spatial6, j);
    let truth = [p[0], p[1], 1.0 + p[2], p[3], p[4], p[5]];
    let start: Vec<f64> = truth.iter().zip(d).map(|(t, d)| t + d).collect();
    round_trip(&robot, truth, start.try_into().unwrap())
}

fn translational3_case(j: &[[f64; 6]], p: [f64; 3], d: [f64; 3]) -> Result<Outcome, TestCaseError> {
    let robot = robot(MotionPattern::Translational3, j);
    let truth = [p[0], p[1], 1.0 + p[2], 0.0, 0.0, 0.0];
    let start = [
        truth[0] + d[0],
        truth[1] + d[1],
        truth[2] + d[2],
        0.0,
        0.0,
        0.0,
    ];
    round_trip(&robot, truth, start)
}

fn planar3_case(j: &[[f64; 6]], p: [f64; 3], d: [f64; 3]) -> Result<Outcome, TestCaseError> {
    let robot = robot(MotionPattern::Planar3, j);
    // z, roll and pitch are the start's: the pattern does not move them.
    let truth = [p[0], p[1], 1.0, 0.0, 0.0, p[2]];
    let start = [
        truth[0] + d[0],
        truth[1] + d[1],
        1.0,
        0.0,
        0.0,
        truth[5] + d[2],
    ];
    round_trip(&robot, truth, start)
}

fn spatial6_draws() -> impl Strategy<Value = (Vec<[f64; 6]>, [f64; 6], [f64; 6])> {
    (
        jitters(8),
        prop::array::uniform6(-0.3..0.3f64),
        prop::array::uniform6(-0.05..0.05f64),
    )
}

fn translational3_draws() -> impl Strategy<Value = (Vec<[f64; 6]>, [f64; 3], [f64; 3])> {
    (
        jitters(4),
        prop::array::uniform3(-0.5..0.5f64),
        prop::array::uniform3(-0.2..0.2f64),
    )
}

fn planar3_draws() -> impl Strategy<Value = (Vec<[f64; 6]>, [f64; 3], [f64; 3])> {
    (
        jitters(4),
        prop::array::uniform3(-0.5..0.5f64),
        prop::array::uniform3(-0.1..0.1f64),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn spatial6_round_trips((j, p, d) in spatial6_draws()) {
        spatial6_case(&j, p, d)?;
    }

    #[test]
    fn translational3_round_trips((j, p, d) in translational3_draws()) {
        // No rotation to mistake: from within 0.2 m the truth comes back every time.
        prop_assert_eq!(translational3_case(&j, p, d)?, Outcome::Truth);
    }

    #[test]
    fn planar3_round_trips((j, p, d) in planar3_draws()) {
        planar3_case(&j, p, d)?;
    }
}

/// How many of `n` seeded draws of `strategy` come back with the truth.
fn truths<S: Strategy>(
    n: usize,
    strategy: S,
    case: impl Fn(S::Value) -> Result<Outcome, TestCaseError>,
) -> usize {
    let mut runner = TestRunner::deterministic();
    (0..n)
        .filter(|_| {
            let draw = strategy.new_tree(&mut runner).unwrap().current();
            case(draw).unwrap() == Outcome::Truth
        })
        .count()
}

/// The local minima are rare: on 2000 seeded robots of each pattern the truth comes back
/// from at least 99.5 % of the starts (measured: all 2000 spatial, 1999 planar).
#[test]
fn nearby_starts_find_the_truth() {
    let spatial = truths(2000, spatial6_draws(), |(j, p, d)| spatial6_case(&j, p, d));
    let planar = truths(2000, planar3_draws(), |(j, p, d)| planar3_case(&j, p, d));
    println!("truth from {spatial} spatial and {planar} planar starts of 2000");
    assert!(spatial >= 1990 && planar >= 1990, "{spatial}, {planar}");
}

/// The planar robot on which CI drew a local minimum (residual 0.217 mm, 0.21 rad of yaw
/// from the truth, behind a ridge of 1.2 mm): reported as not converged, at a stationary
/// point.
#[test]
fn a_local_minimum_is_not_called_converged() {
    let j = [
        [
            0.0,
            -0.07550589392795232,
            0.0,
            -0.16908756112820453,
            -0.15015958860358927,
            0.0,
        ],
        [
            0.0,
            0.0,
            0.0,
            -0.19360224487579286,
            -0.2737088432661615,
            0.0,
        ],
        [
            0.12623693032735922,
            -0.05461871134410599,
            0.0,
            0.2202392614432656,
            0.21986514097505808,
            0.0,
        ],
        [0.0, 0.0, 0.0, -0.291507259693927, -0.2380861973250419, 0.0],
    ];
    let p = [
        -0.19274802372698904,
        -0.3376095845586361,
        -0.20480727174651006,
    ];
    let d = [
        -0.026804066646179445,
        0.05350190695962192,
        0.09030548610766853,
    ];
    assert_eq!(planar3_case(&j, p, d).unwrap(), Outcome::LocalMinimum);
    // From the truth's side of the ridge (half the yaw offset) the truth comes back.
    let d = [d[0], d[1], d[2] / 2.0];
    assert_eq!(planar3_case(&j, p, d).unwrap(), Outcome::Truth);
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
