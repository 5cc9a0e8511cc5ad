//! Paths and their post-processing (\[P1\] §III-C, docs/conventions.md, "Path planning"): greedy shortcutting and
//! discretisation into segments of bounded length (OMPL's `PathSimplifier` and
//! `PathGeometric::interpolate`). Pulling a path taut, beyond \[P1\], is in
//! [`crate::taut`].

use crate::validity::{MotionValidator, StateValidityChecker};
use nalgebra::Vector3;

/// A polyline of platform positions, m.
///
/// # Example
/// ```
/// use cdpr_plan::Path;
/// use nalgebra::Vector3;
/// let p = Path::new(vec![Vector3::zeros(), Vector3::new(3.0, 0.0, 0.0), Vector3::new(3.0, 4.0, 0.0)]);
/// assert_eq!(p.length(), 7.0);
/// assert_eq!(p.discretise(1.5).len(), 6); // 2 + 3 pieces: 5 segments, 6 points
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Path {
    /// The waypoints, start first.
    pub waypoints: Vec<Vector3<f64>>,
}

impl Path {
    /// A path through `waypoints`.
    pub fn new(waypoints: Vec<Vector3<f64>>) -> Self {
        Self { waypoints }
    }

    /// The number of waypoints.
    pub fn len(&self) -> usize {
        self.waypoints.len()
    }

    /// Whether there is no waypoint.
    pub fn is_empty(&self) -> bool {
        self.waypoints.is_empty()
    }

    /// The length `Σ ‖w_{i+1} − w_i‖`, m (the planners' cost).
    pub fn length(&self) -> f64 {
        self.waypoints
            .windows(2)
            .map(|w| (w[1] - w[0]).norm())
            .sum()
    }

    /// Greedy shortcutting (\[P1\] Fig. 4): from the current waypoint, connect to the
    /// farthest later waypoint whose straight motion `validator` accepts, drop the points
    /// in between, and repeat from there until the last. The result starts and ends where
    /// `self` does, is never longer (triangle inequality), and each of its segments was
    /// checked; consecutive waypoints of a valid path are always accepted.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Aabb;
    /// use cdpr_plan::{Path, SphereWorld};
    /// use nalgebra::Vector3;
    /// let ws = Aabb::new(Vector3::repeat(-1.0), Vector3::repeat(1.0));
    /// let free = SphereWorld::new(ws, vec![], 0.0, 0.0);
    /// let zigzag = Path::new((0..=10).map(|i| Vector3::new(0.1 * f64::from(i) - 0.5, 0.05 * f64::from(i % 2), 0.0)).collect());
    /// let short = zigzag.shortcut(&free);
    /// assert_eq!(short.len(), 2);
    /// assert!(short.length() <= zigzag.length());
    /// ```
    pub fn shortcut<M: MotionValidator + ?Sized>(&self, validator: &M) -> Path {
        let w = &self.waypoints;
        if w.len() <= 2 {
            return self.clone();
        }
        let mut out = vec![w[0]];
        let mut i = 0;
        while i + 1 < w.len() {
            let mut next = i + 1;
            for j in (i + 2..w.len()).rev() {
                if validator.check_motion(&w[i], &w[j]) {
                    next = j;
                    break;
                }
            }
            out.push(w[next]);
            i = next;
        }
        Path::new(out)
    }

    /// The path with every segment split into `⌈ℓ/max_len⌉` equal pieces, so no segment is
    /// longer than `max_len` (m; \[P1\] eq. 16's path points, default 0.05 m).
    pub fn discretise(&self, max_len: f64) -> Path {
        let mut out = Vec::new();
        for (k, w) in self.waypoints.windows(2).enumerate() {
            if k == 0 {
                out.push(w[0]);
            }
            let l = (w[1] - w[0]).norm();
            let n = ((l / max_len).ceil() as usize).max(1);
            for i in 1..=n {
                if i == n {
                    out.push(w[1]);
                } else {
                    out.push(w[0] + (w[1] - w[0]) * (i as f64 / n as f64));
                }
            }
        }
        if self.waypoints.len() == 1 {
            out.push(self.waypoints[0]);
        }
        Path::new(out)
    }

    /// The least clearance of the platform along the whole path, m: the minimum over its
    /// segments of [`MotionValidator::motion_clearance`], the distance of the body each
    /// straight motion sweeps — exact, not sampled; `+∞` without obstacles or for an empty
    /// path, and the state's clearance for a single waypoint.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Aabb;
    /// use cdpr_plan::{Path, SphereWorld};
    /// use nalgebra::Vector3;
    /// let ws = Aabb::new(Vector3::repeat(-2.0), Vector3::repeat(2.0));
    /// let world = SphereWorld::new(ws, vec![(Vector3::zeros(), 0.5)], 0.0, 0.0);
    /// // Past the ball 0.7 m from its centre, half-way along the second segment.
    /// let p = Path::new(vec![Vector3::new(-1.0, 1.0, 0.0), Vector3::new(-1.0, 0.7, 0.0), Vector3::new(1.0, 0.7, 0.0)]);
    /// assert!((p.min_clearance(&world) - 0.2).abs() < 1e-15);
    /// ```
    pub fn min_clearance<C: StateValidityChecker + MotionValidator + ?Sized>(
        &self,
        checker: &C,
    ) -> f64 {
        match self.waypoints.as_slice() {
            [] => f64::INFINITY,
            [p] => checker.clearance(p).distance,
            w => w
                .windows(2)
                .map(|w| checker.motion_clearance(&w[0], &w[1]))
                .fold(f64::INFINITY, f64::min),
        }
    }
}

/// The waypoints as `[x, y, z]` arrays, m (for JSON output).
pub fn to_arrays(path: &Path) -> Vec<[f64; 3]> {
    path.waypoints.iter().map(|p| [p.x, p.y, p.z]).collect()
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn discretise_keeps_end_points_and_bounds_segments() {
        let p = Path::new(vec![Vector3::zeros(), Vector3::new(0.12, 0.0, 0.0)]);
        let d = p.discretise(0.05);
        assert_eq!(d.len(), 4);
        assert_eq!(d.waypoints[3], Vector3::new(0.12, 0.0, 0.0));
        assert!(
            d.waypoints
                .windows(2)
                .all(|w| (w[1] - w[0]).norm() <= 0.05 + 1e-15)
        );
        assert!((d.length() - 0.12).abs() < 1e-15);
    }
}
