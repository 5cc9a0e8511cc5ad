//! Random robots for the property tests: a seeded generator (so a failing case is one
//! `u64` to replay) builds anchors around a frame's corners, attachments on a small
//! platform, a pose inside and a wrench that is feasible by construction half the time.
#![allow(dead_code)]

use cdpr_model::{Cable, MotionPattern, Platform, Pose, Robot, WrenchMatrix};
use cdpr_tension::TensionProblem;
use nalgebra::{DVector, Vector3};

/// SplitMix64: tiny, seeded, good enough for test data.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed ^ 0x9E37_79B9_7F4A_7C15)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// One random problem: the robot, the pose, `J`, `w` and the tension problem.
pub struct Case {
    pub robot: Robot,
    pub pose: Pose,
    pub j: WrenchMatrix,
    pub w: DVector<f64>,
    pub problem: TensionProblem,
}

impl Case {
    pub fn t_max(&self) -> f64 {
        self.robot
            .cables
            .iter()
            .map(|c| c.t_max)
            .fold(0.0, f64::max)
    }

    /// `‖J·t + w‖ ≤ 1e-9·(‖w‖ + t_max)`.
    pub fn residual_ok(&self, t: &DVector<f64>) -> Result<(), String> {
        let res = (self.j.apply(t).unwrap() + &self.w).norm();
        let lim = 1e-9 * (self.w.norm() + self.t_max());
        if res <= lim {
            Ok(())
        } else {
            Err(format!("residual {res:e} > {lim:e} for t = {t}"))
        }
    }

    /// Every `t_i` within its bounds up to `1e-9`.
    pub fn bounds_ok(&self, t: &DVector<f64>) -> Result<(), String> {
        for (i, c) in self.robot.cables.iter().enumerate() {
            if t[i] < c.t_min - 1e-9 || t[i] > c.t_max + 1e-9 {
                return Err(format!(
                    "cable {i}: {} outside [{}, {}]",
                    t[i], c.t_min, c.t_max
                ));
            }
        }
        Ok(())
    }
}

/// A random robot with `m` cables in `motion`, at a random pose, with a random wrench.
/// Returns `None` in the (rare) rank-deficient case.
pub fn case(seed: u64, motion: MotionPattern, m: usize) -> Option<Case> {
    let mut g = Rng::new(seed);
    let corners = [
        [-2.0, 1.5, 2.0],
        [2.0, 1.5, 2.0],
        [2.0, -1.5, 2.0],
        [-2.0, -1.5, 2.0],
        [-2.0, 1.5, 0.0],
        [2.0, 1.5, 0.0],
        [2.0, -1.5, 0.0],
        [-2.0, -1.5, 0.0],
    ];
    let t_min = g.uniform(0.0, 20.0);
    let t_max = t_min + g.uniform(100.0, 1000.0);
    let cables: Vec<Cable> = (0..m)
        .map(|i| {
            let c = corners[(i * 3 + (seed as usize % 8)) % 8];
            let jitter = if i < 8 { 0.3 } else { 1.5 };
            let anchor = Vector3::new(
                c[0] + g.uniform(-jitter, jitter),
                c[1] + g.uniform(-jitter, jitter),
                c[2] + g.uniform(-jitter, jitter),
            );
            let attachment = Vector3::new(
                g.uniform(-0.1, 0.1),
                g.uniform(-0.1, 0.1),
                g.uniform(-0.05, 0.05),
            );
            Cable::new(anchor, attachment, t_min, t_max).with_ea(1e5)
        })
        .collect();
    let robot = Robot::new(
        format!("random {seed}"),
        motion,
        Platform::new(1.0, Vector3::zeros()),
        cables,
    );
    let pose = Pose::from_array([
        g.uniform(-0.5, 0.5),
        g.uniform(-0.5, 0.5),
        g.uniform(0.6, 1.4),
        g.uniform(-0.2, 0.2),
        g.uniform(-0.2, 0.2),
        g.uniform(-0.2, 0.2),
    ]);
    let j = robot.wrench_matrix(&pose).ok()?;
    let n = j.dof();
    let w = if g.next_u64().is_multiple_of(2) {
        // Feasible by construction: w = −J·t* with t* inside the bounds.
        let t = DVector::from_fn(m, |_, _| g.uniform(t_min, t_max));
        -j.apply(&t).unwrap()
    } else {
        let mag = g.uniform(0.0, 0.8 * t_max);
        DVector::from_fn(n, |k, _| {
            mag * g.uniform(-1.0, 1.0) * if k < 3 { 1.0 } else { 0.1 }
        })
    };
    let problem = TensionProblem::with_robot_bounds(&robot, &j, w.as_slice(), &pose).ok()?;
    Some(Case {
        robot,
        pose,
        j,
        w,
        problem,
    })
}
