//! The moving platform as a rigid body: its mass, centre of mass and inertia tensor, and
//! the box that collision checks use; constructors, the documented default inertia and
//! the checks of every field.
//!
//! The inertia tensor is the one about the centre of mass, in the platform frame
//! (scene field `robot.platform.inertia`, kg·m²):
//!
//! ```text
//!     ⎡ Ixx  Ixy  Ixz ⎤
//! I = ⎢ Ixy  Iyy  Iyz ⎥ ,   I = ∫ (‖r‖²·𝟙 − r·rᵀ) dm,   r measured from the centre of mass
//!     ⎣ Ixz  Iyz  Izz ⎦
//! ```
//!
//! (the products of inertia carry their sign in the tensor, `Ixy = −∫ x·y dm`, as in
//! CASPR's `<inertia>`). Statics never reads it; the dynamics does.

use crate::error::ModelError;
use crate::limits::{self, check_range, check_range_vec};
use crate::motion::MotionPattern;
use nalgebra::{Matrix3, Vector3};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The relative tolerance of the inertia checks ([`Platform::validate`]): symmetry, positive
/// semidefiniteness and the triangle inequalities hold within `INERTIA_TOLERANCE` times the
/// largest entry, so that values printed by a CAD tool to six digits pass (a flat plate has
/// `Izz = Ixx + Iyy` exactly, which rounding may break by a few parts in 10⁷).
pub const INERTIA_TOLERANCE: f64 = 1e-6;

/// The moving platform: a rigid body with a mass, a centre of mass and an inertia tensor,
/// and, for collision checks, an optional box shape aligned with the platform frame,
/// centred on its origin or at `box_center`.
///
/// Build one with [`Platform::new`] and the `with_*` methods (the struct is
/// `#[non_exhaustive]`, so a new field does not break its users), or read it from a scene
/// file; [`Robot::validate`](crate::Robot::validate) checks it.
///
/// # Example
/// ```
/// use cdpr_model::{MotionPattern, Platform};
/// use nalgebra::{Matrix3, Vector3};
/// let p = Platform::new(2.0, Vector3::zeros()).with_box(Vector3::new(0.3, 0.3, 0.1));
/// p.validate(MotionPattern::Spatial6).unwrap();
/// // No `inertia` given: the solid box's, 2/12·(0.3² + 0.1²) about x.
/// assert!((p.inertia_about_com()[(0, 0)] - 2.0 / 12.0 * (0.09 + 0.01)).abs() < 1e-15);
/// let q = p.clone().with_inertia(Matrix3::from_diagonal_element(0.5));
/// assert_eq!(q.inertia_about_com(), Matrix3::from_diagonal_element(0.5));
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
#[non_exhaustive]
pub struct Platform {
    /// Mass, kilograms (> 0).
    #[schemars(transform = limits::MASS.schema_range())]
    pub mass: f64,
    /// Centre of mass in the platform frame, metres.
    #[serde(
        default = "Vector3::<f64>::zeros",
        deserialize_with = "crate::arrays::position"
    )]
    #[schemars(with = "[f64; 3]", transform = limits::COORDINATE.schema_range())]
    pub com: Vector3<f64>,
    /// Full side lengths of the platform's box along its X, Y, Z axes, metres; the box is
    /// centred at [`Platform::box_center`].
    #[serde(
        rename = "box",
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "crate::arrays::optional_position"
    )]
    #[schemars(with = "Option<[f64; 3]>", transform = limits::SIZE.schema_range())]
    pub box_size: Option<Vector3<f64>>,
    /// Centre of the platform's box in the platform frame, metres (`box_center`; default
    /// the origin): the box is the points `box_center + x`, `|x_k| ≤ box[k]/2`. Without a
    /// box it has no effect.
    #[serde(
        default = "Vector3::<f64>::zeros",
        skip_serializing_if = "is_origin",
        deserialize_with = "crate::arrays::position"
    )]
    #[schemars(with = "[f64; 3]", transform = limits::COORDINATE.schema_range())]
    pub box_center: Vector3<f64>,
    /// The inertia tensor about the centre of mass, in the platform frame, kg·m², as the
    /// scene gives it (`inertia`, rows `[[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz,
    /// Izz]]`); `None` when it gives none. Read it through
    /// [`Platform::inertia_about_com`], which supplies the documented default.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "crate::arrays::optional_inertia",
        serialize_with = "crate::arrays::serialize_optional_inertia"
    )]
    #[schemars(with = "Option<[[f64; 3]; 3]>", transform = limits::INERTIA.schema_range())]
    pub inertia: Option<Matrix3<f64>>,
}

fn is_origin(v: &Vector3<f64>) -> bool {
    *v == Vector3::zeros()
}

impl Platform {
    /// A platform of `mass` (kg) with its centre of mass at `com` (platform frame, m), no
    /// box (a point for collision checks) and no inertia given (so the default of
    /// [`Platform::inertia_about_com`]). Not validated: see [`Platform::validate`].
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Platform;
    /// use nalgebra::Vector3;
    /// let p = Platform::new(1.5, Vector3::new(0.0, 0.0, -0.1));
    /// assert_eq!((p.mass, p.com.z, p.box_size, p.inertia), (1.5, -0.1, None, None));
    /// ```
    pub fn new(mass: f64, com: Vector3<f64>) -> Self {
        Self {
            mass,
            com,
            box_size: None,
            box_center: Vector3::zeros(),
            inertia: None,
        }
    }

    /// This platform with a box of full side lengths `size` (m) along its axes.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Platform;
    /// use nalgebra::Vector3;
    /// let p = Platform::new(1.0, Vector3::zeros()).with_box(Vector3::new(0.2, 0.2, 0.1));
    /// assert_eq!(p.box_size, Some(Vector3::new(0.2, 0.2, 0.1)));
    /// ```
    pub fn with_box(mut self, size: Vector3<f64>) -> Self {
        self.box_size = Some(size);
        self
    }

    /// This platform with its box centred at `center` (platform frame, m).
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Platform;
    /// use nalgebra::Vector3;
    /// let p = Platform::new(1.0, Vector3::zeros())
    ///     .with_box(Vector3::new(0.2, 0.2, 0.1))
    ///     .with_box_center(Vector3::new(0.0, 0.0, 0.05));
    /// assert_eq!(p.box_center.z, 0.05);
    /// ```
    pub fn with_box_center(mut self, center: Vector3<f64>) -> Self {
        self.box_center = center;
        self
    }

    /// This platform with the inertia tensor `inertia` about its centre of mass (platform
    /// frame, kg·m²).
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Platform;
    /// use nalgebra::{Matrix3, Vector3};
    /// let i = Matrix3::new(14.0, 0.0, 0.0, 0.0, 14.0, 0.0, 0.0, 0.0, 14.0);
    /// let p = Platform::new(10.0, Vector3::zeros()).with_inertia(i);
    /// assert_eq!(p.inertia, Some(i));
    /// ```
    pub fn with_inertia(mut self, inertia: Matrix3<f64>) -> Self {
        self.inertia = Some(inertia);
        self
    }

    /// The inertia tensor about the centre of mass, platform frame, kg·m²:
    ///
    /// - the scene's `inertia` when given (its symmetric part `(I + Iᵀ)/2`, which is `I`
    ///   itself for a symmetric tensor);
    /// - else, with a box, the solid box's: the uniform box of the platform's mass `m` and
    ///   sides `(a, b, c)` has about its centre ([`Platform::solid_box_inertia`])
    ///   `I_box = m/12·diag(b² + c², a² + c², a² + b²)`, and about the centre of mass `c`
    ///   (parallel-axis theorem, `d = box_center − com`)
    ///   `I = I_box + m·(‖d‖²·𝟙 − d·dᵀ)`. When `com` is not the box's centre the mass is
    ///   not uniform over the box and the box alone fixes no tensor; this one, the uniform
    ///   box's about the axes through `com`, is a physical tensor (the triangle
    ///   inequalities hold) and errs on the side of more inertia. Give `inertia` for the
    ///   true one.
    /// - else (no box: the platform is a point for collision checks) zero: a point mass,
    ///   which turning costs nothing. Statics never reads the inertia.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Platform;
    /// use nalgebra::{Matrix3, Vector3};
    /// // A 1 kg cube of side 0.6 m centred on the origin, its centre of mass 0.1 m off in z.
    /// let p = Platform::new(1.0, Vector3::new(0.0, 0.0, 0.1)).with_box(Vector3::repeat(0.6));
    /// let i = p.inertia_about_com();
    /// assert!((i[(0, 0)] - (0.06 + 0.01)).abs() < 1e-15); // m/12·(2·0.36) + m·0.1²
    /// assert!((i[(2, 2)] - 0.06).abs() < 1e-15); // the offset is along z
    /// assert_eq!(Platform::new(1.0, Vector3::zeros()).inertia_about_com(), Matrix3::zeros());
    /// ```
    pub fn inertia_about_com(&self) -> Matrix3<f64> {
        if let Some(i) = &self.inertia {
            return (i + i.transpose()) * 0.5;
        }
        match &self.box_size {
            Some(size) => {
                let d = self.box_center - self.com;
                Self::solid_box_inertia(self.mass, size)
                    + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * self.mass
            }
            None => Matrix3::zeros(),
        }
    }

    /// The inertia tensor of a uniform solid box of `mass` (kg) and full sides
    /// `size = (a, b, c)` (m) about its centre, in its axes (kg·m²):
    /// `m/12·diag(b² + c², a² + c², a² + b²)`.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::Platform;
    /// use nalgebra::Vector3;
    /// let i = Platform::solid_box_inertia(12.0, &Vector3::new(1.0, 2.0, 3.0));
    /// assert_eq!((i[(0, 0)], i[(1, 1)], i[(2, 2)], i[(0, 1)]), (13.0, 10.0, 5.0, 0.0));
    /// ```
    pub fn solid_box_inertia(mass: f64, size: &Vector3<f64>) -> Matrix3<f64> {
        let sq = size.component_mul(size);
        Matrix3::from_diagonal(&Vector3::new(sq.y + sq.z, sq.x + sq.z, sq.x + sq.y)) * (mass / 12.0)
    }

    /// Checks every field (paths `robot.platform.…`): `mass` in its range; `com`,
    /// `box_center` coordinates and `box` sides in theirs; and a given `inertia`:
    ///
    /// 1. every entry finite and in [`limits::INERTIA`] (`robot.platform.inertia[r][c]`);
    /// 2. symmetric: `|I_rc − I_cr| ≤ tol` (`tol` = [`INERTIA_TOLERANCE`] × the largest
    ///    `|I_rc|`);
    /// 3. positive semidefinite: every principal moment (eigenvalue) `≥ −tol`;
    /// 4. for `spatial6`, the triangle inequalities of the principal moments
    ///    `I₁ ≤ I₂ + I₃` (and its permutations) within `tol`, which every rigid body
    ///    satisfies (`I₂ + I₃ − I₁ = 2·∫ x₁² dm`). A planar robot turns only about z, so
    ///    only `Izz` enters its motion, and CASPR's planar models give `Ixx = Iyy = 0`,
    ///    which no body has; `planar3` and `translational3` are not held to it.
    ///
    /// # Errors
    /// [`ModelError::OutOfRange`] or [`ModelError::NonFinite`] for a number out of its
    /// range, [`ModelError::Invalid`] naming `robot.platform.inertia` for 2–4.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{MotionPattern, Platform};
    /// use nalgebra::{Matrix3, Vector3};
    /// let rod = Platform::new(1.0, Vector3::zeros()).with_inertia(Matrix3::from_diagonal(&Vector3::new(0.0, 1.0, 1.0)));
    /// assert!(rod.validate(MotionPattern::Spatial6).is_ok());
    /// let bad = Platform::new(1.0, Vector3::zeros()).with_inertia(Matrix3::from_diagonal(&Vector3::new(0.0, 0.0, 1.0)));
    /// let e = bad.validate(MotionPattern::Spatial6).unwrap_err().to_string();
    /// assert!(e.starts_with("robot.platform.inertia: "), "{e}");
    /// assert!(bad.validate(MotionPattern::Planar3).is_ok());
    /// ```
    pub fn validate(&self, motion: MotionPattern) -> Result<(), ModelError> {
        check_range("robot.platform.mass", self.mass, limits::MASS)?;
        check_range_vec("robot.platform.com", &self.com, limits::COORDINATE)?;
        if let Some(size) = &self.box_size {
            check_range_vec("robot.platform.box", size, limits::SIZE)?;
        }
        check_range_vec(
            "robot.platform.box_center",
            &self.box_center,
            limits::COORDINATE,
        )?;
        if let Some(inertia) = &self.inertia {
            check_inertia(inertia, motion)?;
        }
        Ok(())
    }
}

/// Checks 1–4 of [`Platform::validate`] on a given inertia tensor.
fn check_inertia(i: &Matrix3<f64>, motion: MotionPattern) -> Result<(), ModelError> {
    const PATH: &str = "robot.platform.inertia";
    for r in 0..3 {
        for c in 0..3 {
            check_range(&format!("{PATH}[{r}][{c}]"), i[(r, c)], limits::INERTIA)?;
        }
    }
    let invalid = |reason: String| ModelError::Invalid {
        path: PATH.into(),
        reason,
    };
    let tol = INERTIA_TOLERANCE * i.amax();
    for (r, c) in [(0, 1), (0, 2), (1, 2)] {
        if (i[(r, c)] - i[(c, r)]).abs() > tol {
            return Err(invalid(format!(
                "not symmetric: [{r}][{c}] = {} but [{c}][{r}] = {} kg·m²",
                i[(r, c)],
                i[(c, r)]
            )));
        }
    }
    let mut moments = ((i + i.transpose()) * 0.5).symmetric_eigenvalues();
    moments
        .as_mut_slice()
        .sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
    let [i1, i2, i3] = [moments[0], moments[1], moments[2]];
    if i1 < -tol {
        return Err(invalid(format!(
            "not positive semidefinite: principal moments ({i1}, {i2}, {i3}) kg·m², one \
             negative"
        )));
    }
    if motion == MotionPattern::Spatial6 && i3 > i1 + i2 + tol {
        return Err(invalid(format!(
            "principal moments ({i1}, {i2}, {i3}) kg·m² break the triangle inequality \
             {i3} ≤ {i1} + {i2} that every rigid body's satisfy"
        )));
    }
    Ok(())
}
