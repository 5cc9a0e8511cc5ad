//! Random robots and poses for the cross-checks.

use cdpr_model::{Cable, MotionPattern, Platform, Pose, Robot};
use nalgebra::Vector3;
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// A robot of `m` cables for `motion`: anchors in a 4 m cube, attachments within 0.2 m
/// (none for a point mass), `t_min = 1 N`, `t_max` 20 … 200 N, mass 0.1 … 3 kg.
pub fn random_robot(rng: &mut ChaCha8Rng, motion: MotionPattern, m: usize) -> Robot {
    let planar = motion == MotionPattern::Planar3;
    let cables = (0..m)
        .map(|_| {
            let mut anchor = Vector3::new(
                rng.random_range(-2.0..2.0),
                rng.random_range(-2.0..2.0),
                rng.random_range(-2.0..2.0),
            );
            let mut attachment = match motion {
                MotionPattern::Translational3 => Vector3::zeros(),
                _ => Vector3::new(
                    rng.random_range(-0.2..0.2),
                    rng.random_range(-0.2..0.2),
                    rng.random_range(-0.2..0.2),
                ),
            };
            if planar {
                anchor.z = 0.0;
                attachment.z = 0.0;
            }
            Cable::new(anchor, attachment, 1.0, rng.random_range(20.0..200.0)).with_ea(1e5)
        })
        .collect();
    let gravity = if planar {
        Vector3::new(0.0, -9.81, 0.0)
    } else {
        Vector3::new(0.0, 0.0, -9.81)
    };
    Robot::new(
        "random",
        motion,
        Platform::new(rng.random_range(0.1..3.0), Vector3::zeros()),
        cables,
    )
    .with_gravity(gravity)
}

/// A pose within 0.5 m of the origin and 0.3 rad of level, in the pattern's coordinates.
pub fn random_pose(rng: &mut ChaCha8Rng, motion: MotionPattern) -> Pose {
    let mut p = Pose::from_array([
        rng.random_range(-0.5..0.5),
        rng.random_range(-0.5..0.5),
        rng.random_range(-0.5..0.5),
        rng.random_range(-0.3..0.3),
        rng.random_range(-0.3..0.3),
        rng.random_range(-0.3..0.3),
    ]);
    match motion {
        MotionPattern::Translational3 => p.euler = Vector3::zeros(),
        MotionPattern::Planar3 => {
            p.position.z = 0.0;
            p.euler.x = 0.0;
            p.euler.y = 0.0;
        }
        MotionPattern::Spatial6 => {}
    }
    p
}
