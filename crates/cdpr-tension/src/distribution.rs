//! The one-call tension distribution: build the feasible set with the chosen [`Method`],
//! pick a point in it with the chosen [`Policy`], and return everything in a
//! [`Distribution`] (`t_p`, `N`, the set, `λ`, `t`, the active bounds).

use crate::error::TensionError;
use crate::interval::Interval;
use crate::policy::{Method, Policy};
use crate::polygon::{Polygon, clip, pairwise_hull};
use crate::problem::{Bound, TensionProblem};
use nalgebra::DVector;
use serde::Serialize;

/// A bound that the chosen tensions touch (within `1e-9·scale`); see
/// [`TensionProblem::distribute`] for an example.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct ActiveBound {
    /// Zero-based cable index.
    pub cable: usize,
    /// Which bound.
    pub bound: Bound,
}

/// Relative tolerance (times [`TensionProblem::scale`]) within which a tension counts as at
/// its bound in [`Distribution::active`].
pub const ACTIVE_TOLERANCE: f64 = 1e-9;

/// The result of [`TensionProblem::distribute`] (see there for an example).
#[derive(Debug, Clone, PartialEq)]
pub struct Distribution {
    /// The problem: `J`, `w`, the bounds and the null space.
    pub problem: TensionProblem,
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

impl TensionProblem {
    /// Builds the feasible set with `method` and picks the tensions (N) with `policy`
    /// (`None`: [`Policy::default_for`] the redundancy).
    ///
    /// | method | r = 0 | r = 1 | r = 2 | r ≥ 3 |
    /// |---|---|---|---|---|
    /// | `PairwiseHull`, `Clip` | `t_p` | interval | polygon | QP / LP |
    /// | `Qp` | `t_p` | QP / LP | QP / LP | QP / LP |
    ///
    /// Policies need: `Centroid` r ≤ 2 with a polygon method; `IntervalMidpoint` r = 1;
    /// the others any r.
    ///
    /// # Errors
    /// [`TensionError::Redundancy`] or [`TensionError::Unsupported`] for a policy that does
    /// not apply, [`TensionError::ClosedFormFailed`] from the closed-form methods,
    /// [`TensionError::QpStalled`] from the QP methods, and the errors of
    /// [`TensionProblem::min_sum`].
    ///
    /// # Example
    /// ```
    /// use cdpr_model::{Pose, WrenchMatrix};
    /// use cdpr_tension::{Method, Policy, TensionProblem};
    /// use nalgebra::Matrix3xX;
    /// let j = WrenchMatrix::Three(Matrix3xX::from_column_slice(&[
    ///     1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
    /// ]));
    /// let p = TensionProblem::new(&j, &[0.0, -5.0, -9.81], &[1.0; 4], &[101.0; 4], Pose::from_array([0.0; 6])).unwrap();
    /// let d = p.distribute(Method::Clip, Some(Policy::IntervalMidpoint)).unwrap();
    /// let t = d.tensions.unwrap();
    /// assert!((t[0] - 51.0).abs() < 1e-12 && (t[1] - 51.0).abs() < 1e-12);
    /// // Equilibrium J·t + w = 0.
    /// let residual = d.problem.wrench_matrix().apply(&t).unwrap() + d.problem.wrench();
    /// assert!(residual.norm() < 1e-12);
    /// ```
    pub fn distribute(
        self,
        method: Method,
        policy: Option<Policy>,
    ) -> Result<Distribution, TensionError> {
        let r = self.redundancy();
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
            problem: self,
        };
        let ns = &d.problem;
        let lambda_mid = || ns.basis().tr_mul(&ns.t_mid());
        let chosen: Option<Vec<f64>> = match method {
            Method::ClosedForm | Method::ImprovedClosedForm => {
                let t = if method == Method::ClosedForm {
                    ns.closed_form()?
                } else {
                    ns.improved_closed_form()?
                };
                Some(ns.basis().tr_mul(&t).as_slice().to_vec())
            }
            Method::PairwiseHull | Method::Clip | Method::Qp => {
                let policy = policy.unwrap_or(Policy::default_for(r));
                d.policy = Some(policy);
                let geometric = method != Method::Qp;
                match (r, geometric, policy) {
                    (0, ..) => ns.min_sum()?.map(|s| s.lambda.as_slice().to_vec()),
                    (1, true, _) => {
                        let iv = ns.feasible_interval()?;
                        d.interval = iv;
                        iv.map(|iv| {
                            vec![match policy {
                                Policy::Centroid | Policy::IntervalMidpoint => iv.midpoint(),
                                Policy::MinNorm => iv.clamp(0.0),
                                Policy::NearestMid => iv.clamp(lambda_mid()[0]),
                                Policy::MinSum => {
                                    if ns.basis().column(0).sum() >= 0.0 {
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
                        let planes = ns.half_planes()?;
                        let poly = if method == Method::PairwiseHull {
                            pairwise_hull(&planes)
                        } else {
                            clip(&planes)
                        };
                        d.centroid = poly.centroid();
                        let c = [ns.basis().column(0).sum(), ns.basis().column(1).sum()];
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
                    (_, _, Policy::NearestMid) => qp_lambda(ns, ns.t_mid().as_slice())?,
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
                if (t[i] - ns.t_min()[i]).abs() <= tol {
                    d.active.push(ActiveBound {
                        cable: i,
                        bound: Bound::Min,
                    });
                } else if (t[i] - ns.t_max()[i]).abs() <= tol {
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
}

fn qp_lambda(ns: &TensionProblem, t_ref: &[f64]) -> Result<Option<Vec<f64>>, TensionError> {
    Ok(ns.qp(t_ref)?.map(|(_, s)| s.lambda.as_slice().to_vec()))
}
