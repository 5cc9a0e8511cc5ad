//! The cable model: one cable, and its geometry at a pose — where it leaves the frame
//! (the exit point), where it meets the platform, its free span, its length, its direction
//! at the platform and the derivative of its length. Written once, here; kinematics, the
//! wrench matrix, the stiffness, forward kinematics, the collision sweeps, the
//! reconfiguration, the workspace conditions, the viewer and Python all ask it
//! (docs/ARCHITECTURE.md, "A new cable model").
//!
//! With the platform at position `p` and orientation `R`, cable `i` with anchor `a_i`
//! (world) and attachment `b_i` (platform frame):
//!
//! | quantity | formula | unit |
//! |---|---|---|
//! | lever arm | `r_i = R·b_i` | m |
//! | attachment point | `B_i = p + r_i` | m |
//! | exit point | `e_i = a_i` (a point anchor: the cable leaves the frame there) | m |
//! | free span | the straight segment `[e_i, B_i]` ([`Span::Straight`]) | — |
//! | length | `l_i = ‖e_i − B_i‖` | m |
//! | direction | `u_i = (e_i − B_i) / l_i`, from the platform towards the frame | — |
//! | unit wrench | `J_i = [u_i ; r_i × u_i]` per newton of tension | —, m |
//! | length derivative | `∂l_i/∂S = −J_iᵀ`, `S = (δp, δθ)` the twist of [`crate::stiffness`] | —, m/rad |
//!
//! The derivative follows from `δB_i = δp + δθ × r_i` with `e_i` fixed:
//! `δl_i = −u_i·δB_i = −u_i·δp − (r_i × u_i)·δθ`.

use crate::check::check_finite;
use crate::error::ModelError;
use crate::limits::{self, check_range, check_range_vec};
use crate::pose::Pose;
use nalgebra::{Matrix3, Vector3};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Cables shorter than this (metres) count as zero-length: their direction is undefined.
pub const MIN_CABLE_LENGTH: f64 = 1e-9;

/// One cable: where it leaves the frame, where it is tied to the platform, its tension
/// limits and its axial stiffness.
///
/// In scene files: `{ "anchor": [x, y, z], "attachment": [x, y, z], "t_min": N, "t_max": N,
/// "ea": N }`.
// In code: `Cable::new(anchor, attachment, t_min, t_max)` and `with_ea` (the struct is
// `#[non_exhaustive]`); its geometry at a pose is `Cable::at`. (Plain comments: the doc
// comment above is the scene schema's description.)
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
#[non_exhaustive]
pub struct Cable {
    /// Anchor point `a_i` in the world frame, metres (the exit point of the pulley).
    #[serde(deserialize_with = "crate::arrays::position")]
    #[schemars(with = "[f64; 3]", transform = limits::COORDINATE.schema_range())]
    pub anchor: Vector3<f64>,
    /// Attachment point `b_i` in the platform frame, metres.
    #[serde(deserialize_with = "crate::arrays::position")]
    #[schemars(with = "[f64; 3]", transform = limits::COORDINATE.schema_range())]
    pub attachment: Vector3<f64>,
    /// Lowest admissible tension, newtons (≥ 0).
    #[schemars(transform = limits::TENSION.schema_range())]
    pub t_min: f64,
    /// Highest admissible tension, newtons (> `t_min`).
    #[schemars(transform = limits::TENSION.schema_range())]
    pub t_max: f64,
    /// Axial stiffness `E·A` (Young's modulus times cross-section), newtons. The cable's
    /// spring constant is `k_i = E·A / l_i`. Needed only by the stiffness (and what uses
    /// it, the reconfiguration's objective); absent, those say
    /// [`ModelError::MissingEa`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(transform = limits::AXIAL_STIFFNESS.schema_range())]
    pub ea: Option<f64>,
}

/// The free span of a cable at a pose: the part between the exit point and the platform
/// that can touch obstacles, other cables and the platform.
///
/// # Example
/// ```
/// use cdpr_model::{Cable, Span};
/// use nalgebra::{Matrix3, Vector3};
/// let c = Cable::new(Vector3::new(2.0, 0.0, 1.0), Vector3::new(0.1, 0.0, 0.0), 1.0, 300.0);
/// let Span::Straight { exit, attachment } = c.span(&Vector3::zeros(), &Matrix3::identity()) else {
///     unreachable!()
/// };
/// assert_eq!((exit, attachment), (Vector3::new(2.0, 0.0, 1.0), Vector3::new(0.1, 0.0, 0.0)));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Span {
    /// The straight segment from the exit point to the attachment point (a taut,
    /// massless cable), world frame, metres.
    Straight {
        /// The exit point `e_i`.
        exit: Vector3<f64>,
        /// The attachment point `B_i`.
        attachment: Vector3<f64>,
    },
}

/// The geometry of one cable at one pose ([`Cable::at`]); see the module's table.
///
/// # Example
/// ```
/// use cdpr_model::Cable;
/// use nalgebra::{Matrix3, Vector3};
/// let c = Cable::new(Vector3::new(3.0, 4.0, 0.0), Vector3::zeros(), 1.0, 300.0);
/// let g = c.at(0, &Vector3::zeros(), &Matrix3::identity()).unwrap();
/// assert_eq!(g.length, 5.0);
/// assert_eq!(g.direction, Vector3::new(0.6, 0.8, 0.0));
/// // Moving the platform towards the anchor shortens the cable: ∂l/∂p = −u.
/// assert_eq!(g.length_derivative()[..3], [-0.6, -0.8, 0.0]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct CableGeometry {
    /// The exit point `e_i`, world frame, metres.
    pub exit: Vector3<f64>,
    /// The lever arm `r_i = R·b_i`, world frame, metres.
    pub arm: Vector3<f64>,
    /// The attachment point `B_i = p + r_i`, world frame, metres.
    pub attachment: Vector3<f64>,
    /// The length `l_i = ‖e_i − B_i‖ ≥` [`MIN_CABLE_LENGTH`], metres.
    pub length: f64,
    /// The unit direction `u_i = (e_i − B_i)/l_i` at the platform (the direction of the
    /// pull).
    pub direction: Vector3<f64>,
}

impl Cable {
    /// A cable from `anchor` (world, m) to `attachment` (platform frame, m) with tension
    /// limits `t_min`, `t_max` (N) and no axial stiffness. [`crate::Robot::validate`]
    /// checks the values.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Cable;
    /// use nalgebra::Vector3;
    /// let c = Cable::new(Vector3::new(0.0, 0.0, 2.0), Vector3::zeros(), 1.0, 100.0);
    /// assert_eq!((c.anchor.z, c.ea), (2.0, None));
    /// ```
    pub fn new(anchor: Vector3<f64>, attachment: Vector3<f64>, t_min: f64, t_max: f64) -> Self {
        Self {
            anchor,
            attachment,
            t_min,
            t_max,
            ea: None,
        }
    }

    /// This cable with axial stiffness `E·A = ea` (N).
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Cable;
    /// use nalgebra::Vector3;
    /// let c = Cable::new(Vector3::z(), Vector3::zeros(), 1.0, 100.0).with_ea(2.0e4);
    /// assert_eq!(c.ea, Some(2.0e4));
    /// ```
    pub fn with_ea(mut self, ea: f64) -> Self {
        self.ea = Some(ea);
        self
    }

    /// This cable with its anchor moved to `anchor` (world, m) — the reconfiguration's
    /// move; everything else kept.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Cable;
    /// use nalgebra::Vector3;
    /// let c = Cable::new(Vector3::z(), Vector3::zeros(), 1.0, 100.0).with_anchor(Vector3::x());
    /// assert_eq!(c.anchor, Vector3::x());
    /// ```
    pub fn with_anchor(mut self, anchor: Vector3<f64>) -> Self {
        self.anchor = anchor;
        self
    }

    /// The lever arm `r_i = R·b_i` (world frame, m) with the platform's orientation
    /// `rotation`.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Cable;
    /// use nalgebra::{Matrix3, Vector3};
    /// let c = Cable::new(Vector3::z(), Vector3::new(0.1, 0.0, 0.0), 1.0, 100.0);
    /// // A quarter turn about z takes the arm from x to y.
    /// let rz = Matrix3::new(0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0);
    /// assert_eq!(c.arm(&rz), Vector3::new(0.0, 0.1, 0.0));
    /// ```
    #[inline(always)]
    pub fn arm(&self, rotation: &Matrix3<f64>) -> Vector3<f64> {
        rotation * self.attachment
    }

    /// The attachment point `B_i = p + R·b_i` (world frame, m) with the platform at
    /// `position` and orientation `rotation`.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Cable;
    /// use nalgebra::{Matrix3, Vector3};
    /// let c = Cable::new(Vector3::z(), Vector3::new(0.1, 0.0, 0.0), 1.0, 100.0);
    /// let b = c.attachment_point(&Vector3::new(1.0, 2.0, 3.0), &Matrix3::identity());
    /// assert_eq!(b, Vector3::new(1.1, 2.0, 3.0));
    /// ```
    #[inline(always)]
    pub fn attachment_point(
        &self,
        position: &Vector3<f64>,
        rotation: &Matrix3<f64>,
    ) -> Vector3<f64> {
        position + self.arm(rotation)
    }

    /// The exit point `e_i` (world frame, m), where the cable leaves the frame towards the
    /// attachment point `attachment` (world, [`Cable::attachment_point`]): the anchor for
    /// a point anchor.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Cable;
    /// use nalgebra::Vector3;
    /// let c = Cable::new(Vector3::new(2.0, 0.0, 1.0), Vector3::zeros(), 1.0, 100.0);
    /// assert_eq!(c.exit_point(&Vector3::zeros()), Vector3::new(2.0, 0.0, 1.0));
    /// ```
    #[inline(always)]
    pub fn exit_point(&self, _attachment: &Vector3<f64>) -> Vector3<f64> {
        self.anchor
    }

    /// The exit point when it does not depend on the pose (world, m): `Some(a_i)` for a
    /// point anchor. A sweep that takes the exit point as fixed (the collision layer's
    /// triangles) asks this.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Cable;
    /// use nalgebra::Vector3;
    /// let c = Cable::new(Vector3::new(2.0, 0.0, 1.0), Vector3::zeros(), 1.0, 100.0);
    /// assert_eq!(c.fixed_exit(), Some(Vector3::new(2.0, 0.0, 1.0)));
    /// ```
    #[inline(always)]
    pub fn fixed_exit(&self) -> Option<Vector3<f64>> {
        Some(self.anchor)
    }

    /// The free span with the platform at `position` and orientation `rotation`:
    /// [`Span::Straight`] `[e_i, B_i]`. Defined at every pose, including those where the
    /// cable has zero length (where [`Cable::at`] fails).
    ///
    /// # Example
    /// See [`Span`].
    #[inline(always)]
    pub fn span(&self, position: &Vector3<f64>, rotation: &Matrix3<f64>) -> Span {
        let attachment = self.attachment_point(position, rotation);
        Span::Straight {
            exit: self.exit_point(&attachment),
            attachment,
        }
    }

    /// The cable's geometry with the platform at `position` and orientation `rotation`
    /// (the module's table); `index` is the cable's index in the robot, named in errors.
    ///
    /// # Errors
    /// [`ModelError::ZeroLengthCable`] when `l_i` is below [`MIN_CABLE_LENGTH`] or NaN.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Cable, ModelError};
    /// use nalgebra::{Matrix3, Vector3};
    /// let c = Cable::new(Vector3::new(0.0, 0.0, 2.0), Vector3::zeros(), 1.0, 100.0);
    /// let g = c.at(3, &Vector3::new(0.0, 0.0, 0.5), &Matrix3::identity()).unwrap();
    /// assert_eq!((g.length, g.direction), (1.5, Vector3::z()));
    /// // At the anchor the direction is undefined.
    /// let e = c.at(3, &Vector3::new(0.0, 0.0, 2.0), &Matrix3::identity()).unwrap_err();
    /// assert!(matches!(e, ModelError::ZeroLengthCable { cable: 3, .. }));
    /// ```
    #[inline(always)]
    pub fn at(
        &self,
        index: usize,
        position: &Vector3<f64>,
        rotation: &Matrix3<f64>,
    ) -> Result<CableGeometry, ModelError> {
        let arm = self.arm(rotation);
        let attachment = position + arm;
        let exit = self.exit_point(&attachment);
        let chord = exit - attachment;
        let length = chord.norm();
        if length.is_nan() || length < MIN_CABLE_LENGTH {
            return Err(ModelError::ZeroLengthCable {
                cable: index,
                pose: Pose::from_rotation(*position, rotation),
            });
        }
        Ok(CableGeometry {
            exit,
            arm,
            attachment,
            length,
            direction: chord / length,
        })
    }

    /// Checks the cable's fields; `path` names it in errors (`robot.cables[3]`): finite
    /// coordinates within the limits, `0 ≤ t_min < t_max`, `ea > 0`.
    pub(crate) fn validate(&self, path: &str) -> Result<(), ModelError> {
        check_range_vec(&format!("{path}.anchor"), &self.anchor, limits::COORDINATE)?;
        check_range_vec(
            &format!("{path}.attachment"),
            &self.attachment,
            limits::COORDINATE,
        )?;
        check_finite(&format!("{path}.t_min"), self.t_min)?;
        if self.t_min < 0.0 {
            return Err(ModelError::NegativeMinTension {
                path: format!("{path}.t_min"),
                value: self.t_min,
            });
        }
        check_range(&format!("{path}.t_min"), self.t_min, limits::TENSION)?;
        check_range(&format!("{path}.t_max"), self.t_max, limits::TENSION)?;
        if self.t_min >= self.t_max {
            return Err(ModelError::TensionBounds {
                path: path.to_owned(),
                t_min: self.t_min,
                t_max: self.t_max,
            });
        }
        if let Some(ea) = self.ea {
            check_range(&format!("{path}.ea"), ea, limits::AXIAL_STIFFNESS)?;
        }
        Ok(())
    }
}

impl Span {
    /// The exit point and the attachment point, the span's two ends (world, m).
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Cable;
    /// use nalgebra::{Matrix3, Vector3};
    /// let c = Cable::new(Vector3::new(2.0, 0.0, 1.0), Vector3::zeros(), 1.0, 100.0);
    /// let (e, b) = c.span(&Vector3::x(), &Matrix3::identity()).ends();
    /// assert_eq!((e, b), (Vector3::new(2.0, 0.0, 1.0), Vector3::x()));
    /// ```
    pub fn ends(&self) -> (Vector3<f64>, Vector3<f64>) {
        match *self {
            Self::Straight { exit, attachment } => (exit, attachment),
        }
    }
}

impl CableGeometry {
    /// The free span ([`Cable::span`] at the same pose).
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Cable;
    /// use nalgebra::{Matrix3, Vector3};
    /// let c = Cable::new(Vector3::new(2.0, 0.0, 1.0), Vector3::zeros(), 1.0, 100.0);
    /// let (p, r) = (Vector3::x(), Matrix3::identity());
    /// assert_eq!(c.at(0, &p, &r).unwrap().span(), c.span(&p, &r));
    /// ```
    #[inline(always)]
    pub fn span(&self) -> Span {
        Span::Straight {
            exit: self.exit,
            attachment: self.attachment,
        }
    }

    /// The unit wrench `J_i = [u_i ; r_i × u_i]` (N and N·m per newton of tension) the cable
    /// applies to the platform: its column of the spatial wrench matrix.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Cable;
    /// use nalgebra::{Matrix3, Vector3};
    /// let c = Cable::new(Vector3::new(0.0, 0.0, 2.0), Vector3::new(0.1, 0.0, 0.0), 1.0, 100.0);
    /// let g = c.at(0, &Vector3::new(-0.1, 0.0, 0.0), &Matrix3::identity()).unwrap();
    /// // Pulling up at an arm along x: a moment −0.1 about y.
    /// assert_eq!(g.wrench(), [0.0, 0.0, 1.0, 0.0, -0.1, 0.0]);
    /// ```
    #[inline(always)]
    pub fn wrench(&self) -> [f64; 6] {
        unit_wrench(&self.arm, &self.direction)
    }

    /// The derivative of the length with respect to the platform's twist `S = (δp, δθ)`
    /// (`δθ` a rotation vector in the world frame): `∂l_i/∂S = −J_iᵀ =
    /// −[u_i ; r_i × u_i]` (m/m, m/rad). Its rows in a motion pattern's coordinates are
    /// [`crate::MotionPattern::spatial_components`].
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Cable;
    /// use nalgebra::{Matrix3, Vector3};
    /// let c = Cable::new(Vector3::new(0.0, 0.0, 2.0), Vector3::new(0.1, 0.0, 0.0), 1.0, 100.0);
    /// let g = c.at(0, &Vector3::new(-0.1, 0.0, 0.0), &Matrix3::identity()).unwrap();
    /// // Turning about y by +δθ lowers the attachment by 0.1·δθ: the cable lengthens.
    /// assert_eq!(g.length_derivative(), [-0.0, -0.0, -1.0, -0.0, 0.1, -0.0]);
    /// ```
    #[inline]
    pub fn length_derivative(&self) -> [f64; 6] {
        self.wrench().map(|x| -x)
    }
}

/// `[u ; r × u]` for the lever arm `r` and the direction `u`: [`CableGeometry::wrench`],
/// and the columns of [`crate::Kinematics::spatial_wrench_matrix`].
#[inline(always)]
pub(crate) fn unit_wrench(r: &Vector3<f64>, u: &Vector3<f64>) -> [f64; 6] {
    let mo = r.cross(u);
    [u[0], u[1], u[2], mo[0], mo[1], mo[2]]
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn a_nan_attachment_is_a_zero_length_cable_not_a_nan_direction() {
        let c = Cable::new(Vector3::z(), Vector3::new(f64::NAN, 0.0, 0.0), 1.0, 2.0);
        let e = c
            .at(1, &Vector3::zeros(), &Matrix3::identity())
            .unwrap_err();
        assert!(matches!(e, ModelError::ZeroLengthCable { cable: 1, .. }));
    }
}
