//! Stiffness `K = −∂W/∂S = K₁ + K₂` of the platform (\[P1\] eqs. 4–7, \[P2\] eqs. 5–25), its
//! conversion to Euler-angle coordinates, scalar measures, and the pose change under a
//! load change.
//!
//! `W = J·t` is the wrench the cables apply and `S = (δp, δθ)` a small displacement twist
//! (`δθ` a rotation vector in the world frame, so that `R ← exp([δθ]×)·R`). With
//! `P_i = I − u_i u_iᵀ`, `f_i = t_i u_i` and `[v]×` the cross-product matrix:
//!
//! ```text
//!              ⎡ (t_i/l_i)·P_i           −(t_i/l_i)·P_i·[r_i]×                     ⎤
//! K₁ = Σ_i     ⎢                                                                   ⎥
//!              ⎣ (t_i/l_i)·[r_i]×·P_i    −[f_i]×·[r_i]× − (t_i/l_i)·[r_i]×·P_i·[r_i]× ⎦
//!
//! K₂ = J·diag(k_i)·Jᵀ,   k_i = E_i·A_i / l_i
//! ```
//!
//! In KaTeX (rendered in the HTML docs):
//!
//! $$
//! K_1 = \sum_i \frac{t_i}{l_i}\begin{bmatrix} P_i & -P_i\[r_i\]_\times \\\\
//!   \[r_i\]_\times P_i & -\frac{l_i}{t_i}\[f_i\]_\times\[r_i\]_\times - \[r_i\]_\times P_i \[r_i\]_\times
//! \end{bmatrix},
//! \qquad K_2 = J\,\mathrm{diag}\!\left(\frac{E_i A_i}{l_i}\right) J^\top .
//! $$
//!
//! `K₁` (the pose or "controllable" stiffness) changes with the tensions at a fixed pose;
//! `K₂` (the cable or "inherent" stiffness) is symmetric positive semi-definite. The
//! 3-DOF patterns keep the rows and columns of their components
//! ([`MotionPattern::spatial_components`]).
//!
//! Called as [`Robot::stiffness`] (in `robot.rs`, with the robot's other methods).

use crate::error::ModelError;
use crate::kinematics::Kinematics;
use crate::motion::MotionPattern;
use crate::pose::{Pose, skew};
use crate::robot::Robot;
use nalgebra::{DMatrix, DVector, Matrix3, Matrix6};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Which length the cable spring constant `k_i = E·A / ℓ` uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CableLength {
    /// `ℓ = l_i`, the current (stretched) length (\[P1\] eq. 7). The default.
    #[default]
    Current,
    /// `ℓ = l₀_i = l_i·EA / (EA + t_i)`, the unstretched length of a linear-elastic cable
    /// carrying `t_i` (\[P2\] eq. 25), so `k_i = (EA + t_i) / l_i`.
    Unstretched,
}

/// A scalar measure of a stiffness matrix, for optimisation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum StiffnessMeasure {
    /// Frobenius norm `‖K‖_F = (Σ K_ij²)^½` (\[P1\] eq. 17). The default.
    #[default]
    Frobenius,
    /// Spectral norm: the largest singular value of `K`.
    Spectral,
    /// The smallest eigenvalue of the symmetric part `(K + Kᵀ)/2`: the stiffness in the
    /// weakest direction.
    MinEigenvalue,
}

/// The stiffness of the platform at one pose, split as `K = K₁ + K₂`, in twist
/// coordinates (`n × n`, N/m, N/rad, N·m/m and N·m/rad blocks).
///
/// # Example
/// ```
/// use cdpr_model::{Pose, Scene};
/// use nalgebra::DVector;
/// let scene = Scene::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
/// let pose = Pose::from_array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
/// let k = scene.robot.stiffness(&pose, &DVector::from_element(8, 100.0)).unwrap();
/// // The cable stiffness is symmetric.
/// assert!((&k.k2 - k.k2.transpose()).norm() < 1e-9 * k.k2.norm());
/// assert_eq!(k.total().nrows(), 6);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Stiffness {
    /// The motion pattern the matrices are expressed in.
    pub motion: MotionPattern,
    /// The pose they were computed at.
    pub pose: Pose,
    /// `K₁ = −(∂J/∂S)·t`, the pose stiffness at fixed tensions.
    pub k1: DMatrix<f64>,
    /// `K₂ = J·diag(k)·Jᵀ`, the cable stiffness.
    pub k2: DMatrix<f64>,
}

/// `K₁` and `K₂` of a spatial robot (6 × 6, twist coordinates) from its cable geometry,
/// tensions `t` (N) and spring constants `k` (N/m). This is the allocation-free kernel the
/// other functions use; it does not check lengths.
///
/// # Example
/// ```
/// use cdpr_model::{stiffness::spatial_stiffness, Pose, Scene};
/// let scene = Scene::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
/// let kin = scene.robot.kinematics(&Pose::from_array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0])).unwrap();
/// let t = [100.0; 8];
/// let k = [1.0e5; 8];
/// let (k1, k2) = spatial_stiffness(&kin, &t, &k);
/// // K₁'s force block is Σ (t_i/l_i)·P_i, whose trace is Σ 2·t_i/l_i.
/// let trace: f64 = (0..8).map(|i| 2.0 * 100.0 / kin.lengths[i]).sum();
/// assert!((k1.fixed_view::<3, 3>(0, 0).trace() - trace).abs() < 1e-9);
/// assert!(k2[(0, 0)] > 0.0);
/// ```
pub fn spatial_stiffness(kin: &Kinematics, t: &[f64], k: &[f64]) -> (Matrix6<f64>, Matrix6<f64>) {
    let mut k1 = Matrix6::zeros();
    let mut k2 = Matrix6::zeros();
    for i in 0..kin.cable_count() {
        let u = kin.unit_vector(i);
        let r = kin.arm(i);
        let c = r.cross(&u);
        let ratio = t[i] / kin.lengths[i];
        // The closed form above, through identities that replace 3 × 3 products by outer
        // products (with uᵀ[r]× = −cᵀ, c = r × u):
        //   P·[r]×       = [r]× + u·cᵀ
        //   [r]×·P       = [r]× − c·uᵀ
        //   [r]×·P·[r]×  = r·rᵀ − (r·r)·I + c·cᵀ
        //   [f]×·[r]×    = r·fᵀ − (f·r)·I,  f = t·u
        let rx = skew(&r);
        let top_left = (Matrix3::identity() - u * u.transpose()) * ratio;
        let top_right = -(rx + u * c.transpose()) * ratio;
        let bottom_left = (rx - c * u.transpose()) * ratio;
        let f = u * t[i];
        let bottom_right = -(r * f.transpose()) + Matrix3::identity() * f.dot(&r)
            - (r * r.transpose() - Matrix3::identity() * r.norm_squared() + c * c.transpose())
                * ratio;
        let mut add = |row: usize, col: usize, block: &Matrix3<f64>| {
            let mut view = k1.fixed_view_mut::<3, 3>(row, col);
            view += block;
        };
        add(0, 0, &top_left);
        add(0, 3, &top_right);
        add(3, 0, &bottom_left);
        add(3, 3, &bottom_right);
        // K₂ += k_i·j_i·j_iᵀ with j_i = [u; r × u].
        let ji = nalgebra::Vector6::new(u.x, u.y, u.z, c.x, c.y, c.z);
        k2.ger(k[i], &ji, &ji, 1.0);
    }
    (k1, k2)
}

/// The cable spring constants `k_i` (N/m) of `robot` at `kin` for tensions `t`.
fn spring_constants(
    robot: &Robot,
    kin: &Kinematics,
    t: &[f64],
    length: CableLength,
) -> Result<Vec<f64>, ModelError> {
    robot
        .cables
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let ea = c.ea.ok_or(ModelError::MissingEa { cable: i })?;
            Ok(match length {
                CableLength::Current => ea / kin.lengths[i],
                CableLength::Unstretched => (ea + t[i]) / kin.lengths[i],
            })
        })
        .collect()
}

impl Stiffness {
    /// The stiffness of `robot` at `pose` under tensions `t`, with the spring constants of
    /// `length` ([`Robot::stiffness_with`]).
    pub(crate) fn new(
        robot: &Robot,
        pose: &Pose,
        t: &DVector<f64>,
        length: CableLength,
    ) -> Result<Self, ModelError> {
        if t.len() != robot.cables.len() {
            return Err(ModelError::Length {
                path: "tensions".into(),
                expected: robot.cables.len(),
                found: t.len(),
            });
        }
        for (i, v) in t.iter().enumerate() {
            crate::limits::check_indexed("tensions", i, *v, crate::limits::TENSION)?;
        }
        let kin = robot.kinematics(pose)?;
        let k = spring_constants(robot, &kin, t.as_slice(), length)?;
        let (k1, k2) = spatial_stiffness(&kin, t.as_slice(), &k);
        let rows = robot.motion.spatial_components();
        let select = |m: &Matrix6<f64>| {
            DMatrix::from_fn(rows.len(), rows.len(), |a, b| m[(rows[a], rows[b])])
        };
        let stiffness = Stiffness {
            motion: robot.motion,
            pose: *pose,
            k1: select(&k1),
            k2: select(&k2),
        };
        if stiffness.total().iter().all(|v| v.is_finite()) {
            Ok(stiffness)
        } else {
            Err(ModelError::NoConvergence {
                what: format!("stiffness at pose {pose}"),
            })
        }
    }

    /// `K = K₁ + K₂`.
    pub fn total(&self) -> DMatrix<f64> {
        &self.k1 + &self.k2
    }

    /// The same stiffness in Euler-angle coordinates `(δp, δφ)`: `K_φ = K_S·diag(I, E(φ))`
    /// with `ω = E(φ)·φ̇` ([`Pose::euler_rate_matrix`]). For the 3-DOF patterns the twist
    /// and Euler coordinates coincide (planar: `ω_z = γ̇` when `α̇ = β̇ = 0`) and the matrices
    /// are returned unchanged.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, Scene};
    /// use nalgebra::DVector;
    /// let scene = Scene::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
    /// let pose = Pose::from_array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
    /// let k = scene.robot.stiffness(&pose, &DVector::from_element(8, 100.0)).unwrap();
    /// // At zero angles E = I: both coordinates agree.
    /// assert_eq!(k.to_euler().k1, k.k1);
    /// ```
    pub fn to_euler(&self) -> Stiffness {
        if self.motion != MotionPattern::Spatial6 {
            return self.clone();
        }
        let mut d = DMatrix::identity(6, 6);
        d.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&self.pose.euler_rate_matrix());
        Stiffness {
            k1: &self.k1 * &d,
            k2: &self.k2 * &d,
            ..self.clone()
        }
    }

    /// The scalar `measure` of `K = K₁ + K₂`.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, Scene, StiffnessMeasure};
    /// use nalgebra::DVector;
    /// let scene = Scene::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
    /// let pose = Pose::from_array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
    /// let k = scene.robot.stiffness(&pose, &DVector::from_element(8, 100.0)).unwrap();
    /// let fro = k.measure(StiffnessMeasure::Frobenius);
    /// let spec = k.measure(StiffnessMeasure::Spectral);
    /// assert!(spec <= fro && fro <= spec * 6f64.sqrt());
    /// ```
    pub fn measure(&self, measure: StiffnessMeasure) -> f64 {
        self.try_measure(measure).unwrap_or(f64::NAN)
    }

    /// The scalar `measure` of `K = K₁ + K₂`, with the SVD and the symmetric
    /// eigen-decomposition run on a finite input and capped at [`MAX_SWEEPS`] sweeps.
    ///
    /// # Errors
    /// [`ModelError::NoConvergence`] when `K` is not finite or the routine does not
    /// converge within the cap.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, Scene, StiffnessMeasure};
    /// use nalgebra::DVector;
    /// let scene = Scene::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
    /// let pose = Pose::from_array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
    /// let mut k = scene.robot.stiffness(&pose, &DVector::from_element(8, 100.0)).unwrap();
    /// let spec = k.try_measure(StiffnessMeasure::Spectral).unwrap();
    /// assert!(spec >= k.try_measure(StiffnessMeasure::MinEigenvalue).unwrap());
    /// k.k1[(0, 0)] = f64::INFINITY;
    /// assert!(k.try_measure(StiffnessMeasure::Spectral).is_err());
    /// ```
    pub fn try_measure(&self, measure: StiffnessMeasure) -> Result<f64, ModelError> {
        let k = self.total();
        let fail = || ModelError::NoConvergence {
            what: format!("{measure:?} stiffness measure at pose {}", self.pose),
        };
        if !k.iter().all(|v| v.is_finite()) {
            return Err(fail());
        }
        let value = match measure {
            StiffnessMeasure::Frobenius => k.norm(),
            StiffnessMeasure::Spectral => k
                .try_svd(false, false, f64::EPSILON, MAX_SWEEPS)
                .ok_or_else(fail)?
                .singular_values
                .max(),
            StiffnessMeasure::MinEigenvalue => {
                let sym = (&k + k.transpose()) * 0.5;
                sym.try_symmetric_eigen(f64::EPSILON, MAX_SWEEPS)
                    .ok_or_else(fail)?
                    .eigenvalues
                    .min()
            }
        };
        if value.is_finite() {
            Ok(value)
        } else {
            Err(fail())
        }
    }

    /// The small pose change `δS = K⁻¹·δw` (twist coordinates: m and rad) caused by a
    /// change `δw` of the external wrench (\[P2\] §V-A).
    ///
    /// # Errors
    /// [`ModelError::Length`] when `δw` does not have `n` entries;
    /// [`ModelError::SingularStiffness`] when `K` cannot be inverted.
    pub fn pose_change(&self, delta_w: &DVector<f64>) -> Result<DVector<f64>, ModelError> {
        let n = self.k1.nrows();
        if delta_w.len() != n {
            return Err(ModelError::Length {
                path: "load change".into(),
                expected: n,
                found: delta_w.len(),
            });
        }
        let k = self.total();
        let singular = || ModelError::SingularStiffness { pose: self.pose };
        if !k.iter().all(|v| v.is_finite()) {
            return Err(singular());
        }
        let sv = k
            .clone()
            .try_svd(false, false, f64::EPSILON, MAX_SWEEPS)
            .ok_or_else(singular)?
            .singular_values;
        if sv.min().is_nan() || sv.min() <= 1e-12 * sv.max() {
            return Err(singular());
        }
        let x = k.lu().solve(delta_w).ok_or_else(singular)?;
        if x.iter().all(|v| v.is_finite()) {
            Ok(x)
        } else {
            Err(singular())
        }
    }
}

/// The iteration cap of the SVD and eigen-decompositions of a stiffness matrix (a 6×6
/// matrix converges in a few dozen sweeps; nalgebra's own default is no cap).
pub const MAX_SWEEPS: usize = 1000;
