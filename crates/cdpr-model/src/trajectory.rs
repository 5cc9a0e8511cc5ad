//! A trajectory as samples in time: the platform's [`MotionState`] at strictly increasing
//! times, and the state between them.
//!
//! Between two samples the state is interpolated **linearly, coordinate by coordinate**
//! (position, Euler angles, twist and acceleration each on its own): simple, exact at the
//! samples, and not consistent between them — the interpolated twist is not the derivative
//! of the interpolated pose. A trajectory that needs consistent states between its
//! samples (a spline through them) samples itself finely enough, or is evaluated where it
//! was sampled.

use crate::check::check_finite;
use crate::error::ModelError;
use crate::motion::MotionPattern;
use crate::pose::Pose;
use crate::state::{Acceleration, MotionState, Twist};
use nalgebra::Vector3;

/// One sample of a [`Trajectory`]: the state `state` at time `t` (s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrajectorySample {
    /// Time, seconds.
    pub t: f64,
    /// The platform's state at `t`.
    pub state: MotionState,
}

impl TrajectorySample {
    /// A sample of `state` at `t` (s).
    pub fn new(t: f64, state: MotionState) -> Self {
        Self { t, state }
    }
}

/// States at strictly increasing times (at least one), checked when built.
///
/// # Example
/// ```
/// use cdpr_model::{MotionState, Pose, Trajectory, TrajectorySample};
/// let at = |t: f64, x: f64| TrajectorySample::new(t, MotionState::at_rest(Pose::from_array([x, 0.0, 1.0, 0.0, 0.0, 0.0])));
/// let traj = Trajectory::new(vec![at(0.0, 0.0), at(2.0, 1.0)]).unwrap();
/// assert_eq!((traj.start_time(), traj.end_time()), (0.0, 2.0));
/// // Linear between samples.
/// assert_eq!(traj.state_at(0.5).unwrap().pose.position.x, 0.25);
/// assert!(traj.state_at(2.5).is_err());
/// // Times must increase.
/// let e = Trajectory::new(vec![at(1.0, 0.0), at(1.0, 1.0)]).unwrap_err();
/// assert_eq!(e.to_string(), "trajectory.samples[1].t: times must increase strictly, got 1 s after 1 s");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    samples: Vec<TrajectorySample>,
}

impl Trajectory {
    /// A trajectory through `samples`.
    ///
    /// # Errors
    /// [`ModelError::Invalid`] naming `trajectory.samples` when there are none, or
    /// `trajectory.samples[k].t` when a time is not after the one before;
    /// [`ModelError::NonFinite`] (`trajectory.samples[k].t`, `….twist.linear[0]`, …) or
    /// [`ModelError::NonFinitePose`] for a NaN or infinite number.
    pub fn new(samples: Vec<TrajectorySample>) -> Result<Self, ModelError> {
        if samples.is_empty() {
            return Err(ModelError::Invalid {
                path: "trajectory.samples".into(),
                reason: "a trajectory needs at least one sample".into(),
            });
        }
        for (k, s) in samples.iter().enumerate() {
            let path = format!("trajectory.samples[{k}]");
            check_finite(&format!("{path}.t"), s.t)?;
            s.state.check_finite(&path)?;
            if k > 0 && s.t <= samples[k - 1].t {
                return Err(ModelError::Invalid {
                    path: format!("{path}.t"),
                    reason: format!(
                        "times must increase strictly, got {} s after {} s",
                        s.t,
                        samples[k - 1].t
                    ),
                });
            }
        }
        Ok(Self { samples })
    }

    /// Checks every sample against `motion` ([`MotionState::check_motion`]).
    ///
    /// # Errors
    /// [`ModelError::Invalid`] naming the sample and the component
    /// (`trajectory.samples[3].twist.angular[0]`).
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Acceleration, MotionPattern, MotionState, Pose, Trajectory, TrajectorySample, Twist};
    /// use nalgebra::Vector3;
    /// let rising = MotionState::new(Pose::from_array([0.0; 6]), Twist::new(Vector3::z(), Vector3::zeros()), Acceleration::zero());
    /// let traj = Trajectory::new(vec![TrajectorySample::new(0.0, rising)]).unwrap();
    /// assert!(traj.check_motion(MotionPattern::Translational3).is_ok());
    /// let e = traj.check_motion(MotionPattern::Planar3).unwrap_err();
    /// assert!(e.to_string().starts_with("trajectory.samples[0].twist.linear[2]: "));
    /// ```
    pub fn check_motion(&self, motion: MotionPattern) -> Result<(), ModelError> {
        for (k, s) in self.samples.iter().enumerate() {
            s.state
                .check_motion(motion, &format!("trajectory.samples[{k}]"))?;
        }
        Ok(())
    }

    /// The samples, in time order.
    pub fn samples(&self) -> &[TrajectorySample] {
        &self.samples
    }

    /// The first sample's time, s.
    pub fn start_time(&self) -> f64 {
        self.samples[0].t
    }

    /// The last sample's time, s.
    pub fn end_time(&self) -> f64 {
        self.samples[self.samples.len() - 1].t
    }

    /// The state at time `t` (s): a sample's own state at its time, bit for bit; between
    /// samples `t_k < t < t_{k+1}` every coordinate `(1 − s)·x_k + s·x_{k+1}`,
    /// `s = (t − t_k)/(t_{k+1} − t_k)` (module docs: linear, and not consistent).
    ///
    /// # Errors
    /// [`ModelError::OutOfRange`] naming `t` when it is outside
    /// `[start_time, end_time]` or not finite.
    pub fn state_at(&self, t: f64) -> Result<MotionState, ModelError> {
        let (t0, t1) = (self.start_time(), self.end_time());
        if !(t0..=t1).contains(&t) {
            return Err(ModelError::OutOfRange {
                path: "t".into(),
                value: t,
                min: t0,
                max: t1,
                unit: "s",
            });
        }
        // The first sample at or after `t`.
        let k = self.samples.partition_point(|s| s.t < t);
        let after = &self.samples[k];
        if after.t == t {
            return Ok(after.state);
        }
        let before = &self.samples[k - 1];
        let s = (t - before.t) / (after.t - before.t);
        let lerp = |a: &Vector3<f64>, b: &Vector3<f64>| a * (1.0 - s) + b * s;
        let (a, b) = (&before.state, &after.state);
        Ok(MotionState::new(
            Pose::new(
                lerp(&a.pose.position, &b.pose.position),
                lerp(&a.pose.euler, &b.pose.euler),
            ),
            Twist::new(
                lerp(&a.twist.linear, &b.twist.linear),
                lerp(&a.twist.angular, &b.twist.angular),
            ),
            Acceleration::new(
                lerp(&a.acceleration.linear, &b.acceleration.linear),
                lerp(&a.acceleration.angular, &b.acceleration.angular),
            ),
        ))
    }
}
