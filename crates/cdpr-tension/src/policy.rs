//! Selection policies and the one-call tension distribution: build the feasible set with
//! the chosen [`Method`], pick a point in it with the chosen [`Policy`], and return
//! everything in a [`Distribution`] (`t_p`, `N`, the set, `λ`, `t`, the active bounds).

use crate::error::TensionError;
use crate::halfplane::{Bound, HalfPlanes};
use crate::interval::{Interval, feasible_interval};
use crate::nullspace::NullSpace;
use crate::polygon::{Polygon, PolygonMethod, polygon};
use crate::qp::improved_closed_form;
use cdpr_model::{Load, Pose, Robot};
use nalgebra::DVector;
use serde::{Deserialize, Serialize};

/// How the feasible set (or the tensions) is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// \[P2\]'s polygon: pairwise intersections and Graham's scan (`r = 2`); the interval
    /// for `r = 1`; the QP for `r ≥ 3`.
    Cui,
    /// Half-plane clipping (`r = 2`); the interval for `r = 1`; the QP for `r ≥ 3`.
    #[default]
    Clip,
    /// The dual active-set QP whatever `r` (no polygon is built).
    Qp,
    /// The closed-form method (fails when a tension leaves its bounds).
    ClosedForm,
    /// The improved closed-form method of Pott et al.
    ImprovedClosedForm,
}

impl Method {
    /// The name on the command line.
    ///
    /// # Example
    /// ```
    /// assert_eq!(cdpr_tension::Method::ClosedForm.name(), "closed-form");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Self::Cui => "cui",
            Self::Clip => "clip",
            Self::Qp => "qp",
            Self::ClosedForm => "closed-form",
            Self::ImprovedClosedForm => "improved-closed-form",
        }
    }
}

/// Which feasible tensions to pick. In scene files (`reconfig.tension_policy`) by its
/// snake-case name: `centroid`, `min_norm`, `min_sum`, `interval_midpoint`, `nearest_mid`;
/// on the command line by [`Policy::name`].
///
/// # Example
/// ```
/// use cdpr_tension::Policy;
/// let p: Policy = serde_json::from_str("\"interval_midpoint\"").unwrap();
/// assert_eq!(p, Policy::IntervalMidpoint);
/// assert_eq!(serde_json::to_string(&Policy::MinNorm).unwrap(), "\"min_norm\"");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Policy {
    /// The polygon's centroid (\[P2\] eqs. 30–31; `r = 2`; the midpoint for `r = 1`).
    Centroid,
    /// The least 2-norm `‖t‖` (QP with `t_ref = 0`).
    MinNorm,
    /// The least sum `Σ t_i` (LP).
    MinSum,
    /// The interval's midpoint (`r = 1`).
    IntervalMidpoint,
    /// The tensions nearest to the middle of the bounds (QP with `t_ref = t_m`).
    NearestMid,
}

impl Policy {
    /// docs/scene-format.md's default: centroid for `r = 2`, interval midpoint for `r = 1`, min-norm
    /// otherwise.
    ///
    /// # Example
    /// ```
    /// use cdpr_tension::Policy;
    /// assert_eq!(Policy::default_for(2), Policy::Centroid);
    /// assert_eq!(Policy::default_for(3), Policy::MinNorm);
    /// ```
    pub fn default_for(redundancy: usize) -> Self {
        match redundancy {
            1 => Self::IntervalMidpoint,
            2 => Self::Centroid,
            _ => Self::MinNorm,
        }
    }

    /// The name on the command line.
    ///
    /// # Example
    /// ```
    /// assert_eq!(cdpr_tension::Policy::MinNorm.name(), "min-norm");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Self::Centroid => "centroid",
            Self::MinNorm => "min-norm",
            Self::MinSum => "min-sum",
            Self::IntervalMidpoint => "interval-midpoint",
            Self::NearestMid => "nearest-mid",
        }
    }
}

/// A bound that the chosen tensions touch (within `1e-9·scale`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct ActiveBound {
    /// Zero-based cable index.
    pub cable: usize,
    /// Which bound.
    pub bound: Bound,
}

/// Relative tolerance (times [`NullSpace::scale`]) within which a tension counts as at
/// its bound in [`Distribution::active`].
pub const ACTIVE_TOLERANCE: f64 = 1e-9;

/// The result of [`distribute`].
#[derive(Debug, Clone, PartialEq)]
pub struct Distribution {
    /// `t_p`, `N`, the bounds and the wrench.
    pub null_space: NullSpace,
    /// The method used.
    pub method: Method,
    /// The policy used (`None` for the closed-form methods, which have their own).
    pub policy: Option<Policy>,
    /// Whether tensions within the bounds balance the wrench (as far as the method can
    /// tell: a failing closed form is an error, not `false`).
    pub feasible: bool,
    /// `r = 1`: the feasible interval of λ (N), when not empty.
    pub interval: Option<Interval>,
    /// `r = 2` with the polygon methods: the tension polygon (possibly empty).
    pub polygon: Option<Polygon>,
    /// `r = 2` with the polygon methods: the polygon's centroid (N).
    pub centroid: Option<[f64; 2]>,
    /// The chosen λ (N), when feasible.
    pub lambda: Option<DVector<f64>>,
    /// The chosen tensions `t = t_p + N·λ` (N), when feasible.
    pub tensions: Option<DVector<f64>>,
    /// The bounds the chosen tensions touch.
    pub active: Vec<ActiveBound>,
}

/// [`distribute`] for `robot` at `pose` under gravity and `load`.
///
/// # Errors
/// As [`NullSpace::at_pose`] and [`distribute`].
///
/// # Example
/// ```
/// use cdpr_model::Scene;
/// use cdpr_tension::{distribute_at, Method};
/// let scene = Scene::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
/// let pose = scene.default_pose().unwrap();
/// let d = distribute_at(&scene.robot, &pose, &scene.load, Method::Clip, None).unwrap();
/// assert!(d.feasible && d.polygon.as_ref().unwrap().vertices.len() >= 3);
/// let t = d.tensions.unwrap();
/// assert!(t.iter().all(|&ti| (10.0..=1000.0).contains(&ti)));
/// ```
pub fn distribute_at(
    robot: &Robot,
    pose: &Pose,
    load: &Load,
    method: Method,
    policy: Option<Policy>,
) -> Result<Distribution, TensionError> {
    distribute(NullSpace::at_pose(robot, pose, load)?, method, policy)
}

/// Builds the feasible set with `method` and picks the tensions with `policy`
/// (`None`: [`Policy::default_for`] the redundancy).
///
/// | method | r = 0 | r = 1 | r = 2 | r ≥ 3 |
/// |---|---|---|---|---|
/// | `Cui`, `Clip` | `t_p` | interval | polygon | QP / LP |
/// | `Qp` | `t_p` | QP / LP | QP / LP | QP / LP |
///
/// Policies need: `Centroid` r ≤ 2 with a polygon method; `IntervalMidpoint` r = 1;
/// the others any r.
///
/// # Errors
/// [`TensionError::Redundancy`] or [`TensionError::Unsupported`] for a policy that does
/// not apply, [`TensionError::ClosedFormFailed`] from the closed-form methods,
/// [`TensionError::TooManyVertices`] from min-sum at large `r`.
///
/// # Example
/// ```
/// use cdpr_model::{Pose, WrenchMatrix};
/// use cdpr_tension::{distribute, Method, NullSpace, Policy};
/// use nalgebra::Matrix3xX;
/// let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
///     1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
/// ]));
/// let ns = NullSpace::new(&j, &[0.0, -5.0, -9.81], &[1.0; 4], &[101.0; 4], Pose::from_array([0.0; 6])).unwrap();
/// let d = distribute(ns, Method::Clip, Some(Policy::IntervalMidpoint)).unwrap();
/// let t = d.tensions.unwrap();
/// assert!((t[0] - 51.0).abs() < 1e-12 && (t[1] - 51.0).abs() < 1e-12);
/// ```
pub fn distribute(
    ns: NullSpace,
    method: Method,
    policy: Option<Policy>,
) -> Result<Distribution, TensionError> {
    let r = ns.redundancy();
    let mut d = Distribution {
        method,
        policy: None,
        feasible: false,
        interval: None,
        polygon: None,
        centroid: None,
        lambda: None,
        tensions: None,
        active: Vec::new(),
        null_space: ns,
    };
    let ns = &d.null_space;
    let t_mid = || (&ns.t_min + &ns.t_max) * 0.5;
    let lambda_mid = || ns.basis.tr_mul(&t_mid());
    let chosen: Option<Vec<f64>> = match method {
        Method::ClosedForm | Method::ImprovedClosedForm => {
            let t = if method == Method::ClosedForm {
                ns.closed_form()?
            } else {
                improved_closed_form(
                    &ns.wrench_matrix,
                    ns.wrench.as_slice(),
                    ns.t_min.as_slice(),
                    ns.t_max.as_slice(),
                    ns.pose,
                )?
            };
            Some(ns.basis.tr_mul(&t).as_slice().to_vec())
        }
        Method::Cui | Method::Clip | Method::Qp => {
            let policy = policy.unwrap_or(Policy::default_for(r));
            d.policy = Some(policy);
            let geometric = method != Method::Qp;
            match (r, geometric, policy) {
                (0, ..) => ns.min_sum()?.map(|s| s.lambda.as_slice().to_vec()),
                (1, true, _) => {
                    let iv = feasible_interval(ns)?;
                    d.interval = iv;
                    iv.map(|iv| {
                        vec![match policy {
                            Policy::Centroid | Policy::IntervalMidpoint => iv.midpoint(),
                            Policy::MinNorm => iv.clamp(0.0),
                            Policy::NearestMid => iv.clamp(lambda_mid()[0]),
                            Policy::MinSum => {
                                if ns.basis.column(0).sum() >= 0.0 {
                                    iv.lo
                                } else {
                                    iv.hi
                                }
                            }
                        }]
                    })
                }
                (2, true, _) => {
                    if policy == Policy::IntervalMidpoint {
                        return Err(TensionError::Redundancy {
                            what: "the interval-midpoint policy",
                            needed: "r = 1",
                            found: r,
                        });
                    }
                    let pm = if method == Method::Cui {
                        PolygonMethod::Cui
                    } else {
                        PolygonMethod::Clip
                    };
                    let poly = polygon(&HalfPlanes::from_null_space(ns)?, pm);
                    d.centroid = poly.centroid();
                    let c = [ns.basis.column(0).sum(), ns.basis.column(1).sum()];
                    let pick = match policy {
                        Policy::Centroid => d.centroid,
                        Policy::MinNorm => poly.nearest_point([0.0, 0.0]),
                        Policy::NearestMid => {
                            let l = lambda_mid();
                            poly.nearest_point([l[0], l[1]])
                        }
                        Policy::MinSum => poly.vertices.iter().copied().min_by(|a, b| {
                            (c[0] * a[0] + c[1] * a[1]).total_cmp(&(c[0] * b[0] + c[1] * b[1]))
                        }),
                        Policy::IntervalMidpoint => None,
                    };
                    d.polygon = Some(poly);
                    pick.map(|p| p.to_vec())
                }
                (_, _, Policy::MinNorm) => qp_lambda(ns, &vec![0.0; ns.cable_count()])?,
                (_, _, Policy::NearestMid) => qp_lambda(ns, t_mid().as_slice())?,
                (_, _, Policy::MinSum) => ns.min_sum()?.map(|s| s.lambda.as_slice().to_vec()),
                (_, true, Policy::Centroid) => {
                    return Err(TensionError::Redundancy {
                        what: "the centroid policy",
                        needed: "r ≤ 2",
                        found: r,
                    });
                }
                (_, true, Policy::IntervalMidpoint) => {
                    return Err(TensionError::Redundancy {
                        what: "the interval-midpoint policy",
                        needed: "r = 1",
                        found: r,
                    });
                }
                (_, false, p) => {
                    return Err(TensionError::Unsupported {
                        method: method.name(),
                        policy: p.name(),
                    });
                }
            }
        }
    };
    if let Some(lambda) = chosen {
        let t = ns.tensions_unchecked(&lambda);
        let tol = ACTIVE_TOLERANCE * ns.scale();
        for i in 0..t.len() {
            if (t[i] - ns.t_min[i]).abs() <= tol {
                d.active.push(ActiveBound {
                    cable: i,
                    bound: Bound::Min,
                });
            } else if (t[i] - ns.t_max[i]).abs() <= tol {
                d.active.push(ActiveBound {
                    cable: i,
                    bound: Bound::Max,
                });
            }
        }
        d.feasible = true;
        d.lambda = Some(DVector::from_vec(lambda));
        d.tensions = Some(t);
    }
    Ok(d)
}

fn qp_lambda(ns: &NullSpace, t_ref: &[f64]) -> Result<Option<Vec<f64>>, TensionError> {
    Ok(ns.qp(t_ref)?.map(|(_, s)| s.lambda.as_slice().to_vec()))
}
