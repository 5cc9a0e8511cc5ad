//! The artificial potential field step of RRT\*-APF (\[P1\] eqs. 9–15, docs/conventions.md, "Path planning", step 4).
//!
//! With `ρ` the platform's clearance at `x_near`, `∇ρ` the unit direction away from the
//! nearest obstacle, `x_mid = (x_lower + x_upper)/2`, `F_goal = unit(x_goal − x_near)` and
//! `F_rand = unit(x_rand − x_near)`:
//!
//! | regime | condition | direction `F` |
//! |---|---|---|
//! | [`BandRegime::Free`] | `ρ ≥ x_upper` | `F_goal` (eq. 13) |
//! | [`BandRegime::Attraction`] | `x_mid < ρ < x_upper` | `unit(F_goal + F_rand − η·ρ·∇ρ)` (eq. 14) |
//! | [`BandRegime::Repulsion`] | `x_lower < ρ ≤ x_mid` | `unit(F_goal + F_rand + k·(1/ρ − 1/x_mid)·∇ρ/ρ²)` (eqs. 11–12, 15) |
//! | [`BandRegime::Blocked`] | `ρ ≤ x_lower` | none: `x_near` is not expanded |
//!
//! That is [`ApfMode::Paper`]. In SI units its forces are not comparable with the unit
//! vectors `F_goal`, `F_rand`: with the printed band and step `η·ρ ≈ 0.015` (inert) and
//! `F_rep` up to about 1e5. [`ApfMode::Dimensionless`] (the default) measures the
//! attraction's clearance in steps and the repulsion's in band widths `w = x_upper −
//! x_lower`, i.e. the same potentials in the dimensionless lengths `ρ/v_step` and `ρ/w`:
//!
//! `F_att = −η·(ρ/v_step)·∇ρ`, `F_rep = k·(w/ρ − w/x_mid)·(w/ρ)²·∇ρ`
//!
//! (`F_att` of \[P1\] divided by `v_step`, `F_rep` of \[P1\] times `w³`), both of order 1
//! in the band: with the printed band and step `F_att` is 1 to 1.33 and `F_rep` at most
//! `k·(1 − x_lower/x_mid)·(w/x_lower)³`, 1/3 for the printed band.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// How the field's forces are scaled (docs/conventions.md, "Path planning").
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum ApfMode {
    /// The forces in the dimensionless lengths `ρ/v_step` (attraction) and `ρ/w`
    /// (repulsion, `w` the band's width), of order 1 beside the unit `F_goal` and
    /// `F_rand`. The default.
    #[default]
    Dimensionless,
    /// \[P1\]'s eqs. 11–15 as printed, in SI units.
    Paper,
}

impl ApfMode {
    /// The name in scene files and reports.
    ///
    /// # Example
    /// ```
    /// assert_eq!(cdpr_plan::ApfMode::Paper.name(), "paper");
    /// assert_eq!(cdpr_plan::ApfMode::default().name(), "dimensionless");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Self::Dimensionless => "dimensionless",
            Self::Paper => "paper",
        }
    }
}

/// The band `[x_lower, x_upper]` (m), the gains η (attraction) and k (repulsion), the
/// step `v_step` (m) and how the forces are scaled.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ApfParams {
    /// Lower limit of the safe band, m.
    pub x_lower: f64,
    /// Upper limit of the safe band, m.
    pub x_upper: f64,
    /// Attraction gain η of `U_att = ½·η·ρ²`.
    pub eta: f64,
    /// Repulsion gain k of `U_rep = ½·k·(1/ρ − 1/x_mid)²`.
    pub k: f64,
    /// The step `v_step`, m: the attraction's length scale in [`ApfMode::Dimensionless`].
    pub step: f64,
    /// How the forces are scaled.
    pub mode: ApfMode,
}

/// Which part of the band a clearance falls in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BandRegime {
    /// `ρ ≥ x_upper`: the goal alone attracts.
    Free,
    /// `x_mid < ρ < x_upper`: drawn toward the obstacle, into the band's middle.
    Attraction,
    /// `x_lower < ρ ≤ x_mid`: pushed away from the obstacle.
    Repulsion,
    /// `ρ ≤ x_lower`: too close; not expanded.
    Blocked,
}

/// `v/‖v‖`, or zero for a zero vector.
fn unit(v: Vector3<f64>) -> Vector3<f64> {
    v.try_normalize(0.0).unwrap_or_else(Vector3::zeros)
}

impl ApfParams {
    /// `x_mid = (x_lower + x_upper)/2`, m.
    pub fn x_mid(&self) -> f64 {
        0.5 * (self.x_lower + self.x_upper)
    }

    /// The regime of clearance `rho`.
    ///
    /// # Example
    /// ```
    /// use cdpr_plan::{ApfMode, ApfParams, BandRegime};
    /// let p = ApfParams { x_lower: 0.01, x_upper: 0.02, eta: 1.0, k: 1.0, step: 0.015, mode: ApfMode::Paper };
    /// assert_eq!(p.regime(0.02), BandRegime::Free);
    /// assert_eq!(p.regime(0.016), BandRegime::Attraction);
    /// assert_eq!(p.regime(0.015), BandRegime::Repulsion);
    /// assert_eq!(p.regime(0.01), BandRegime::Blocked);
    /// ```
    pub fn regime(&self, rho: f64) -> BandRegime {
        if rho >= self.x_upper {
            BandRegime::Free
        } else if rho > self.x_mid() {
            BandRegime::Attraction
        } else if rho > self.x_lower {
            BandRegime::Repulsion
        } else {
            BandRegime::Blocked
        }
    }

    /// The attraction force: `F_att = −η·ρ·∇ρ` (the negative gradient of `½·η·ρ²`) in
    /// [`ApfMode::Paper`], `−η·(ρ/v_step)·∇ρ` in [`ApfMode::Dimensionless`].
    ///
    /// # Example
    /// ```
    /// use cdpr_plan::{ApfMode, ApfParams};
    /// use nalgebra::Vector3;
    /// let paper = ApfParams { x_lower: 0.01, x_upper: 0.02, eta: 1.0, k: 1.0, step: 0.015, mode: ApfMode::Paper };
    /// let unitless = ApfParams { mode: ApfMode::Dimensionless, ..paper };
    /// assert!((paper.attraction(0.018, &Vector3::x()).x + 0.018).abs() < 1e-15);
    /// assert!((unitless.attraction(0.018, &Vector3::x()).x + 1.2).abs() < 1e-12);
    /// ```
    pub fn attraction(&self, rho: f64, grad: &Vector3<f64>) -> Vector3<f64> {
        let scale = match self.mode {
            ApfMode::Paper => 1.0,
            ApfMode::Dimensionless => 1.0 / self.step,
        };
        -grad * (self.eta * rho * scale)
    }

    /// The repulsion force `F_rep = k·(1/ρ − 1/x_mid)·(1/ρ²)·∇ρ` (the negative gradient of
    /// `½·k·(1/ρ − 1/x_mid)²`) in [`ApfMode::Paper`]; in [`ApfMode::Dimensionless`] the
    /// same in the length `ρ/w`, `w = x_upper − x_lower`: `k·(w/ρ − w/x_mid)·(w/ρ)²·∇ρ`,
    /// i.e. \[P1\]'s times `w³`.
    ///
    /// # Example
    /// ```
    /// use cdpr_plan::{ApfMode, ApfParams};
    /// use nalgebra::Vector3;
    /// let p = ApfParams { x_lower: 0.01, x_upper: 0.02, eta: 1.0, k: 1.0, step: 0.015, mode: ApfMode::Paper };
    /// // ρ = 0.0125: (80 − 66.67)/1.5625e-4 = 85 333.3 along ∇ρ.
    /// let f = p.repulsion(0.0125, &Vector3::x());
    /// assert!((f.x - (1.0 / 0.0125 - 1.0 / 0.015) / (0.0125 * 0.0125)).abs() < 1e-9);
    /// // Dimensionless: w = 0.01, (0.8 − 0.6667)·0.64 = 0.08533.
    /// let f = ApfParams { mode: ApfMode::Dimensionless, ..p }.repulsion(0.0125, &Vector3::x());
    /// assert!((f.x - (0.8 - 0.01 / 0.015) * 0.64).abs() < 1e-12);
    /// ```
    pub fn repulsion(&self, rho: f64, grad: &Vector3<f64>) -> Vector3<f64> {
        let scale = match self.mode {
            ApfMode::Paper => 1.0,
            ApfMode::Dimensionless => (self.x_upper - self.x_lower).powi(3),
        };
        grad * (self.k * (1.0 / rho - 1.0 / self.x_mid()) / (rho * rho) * scale)
    }

    /// The step direction at `x_near` (a unit vector), and its regime; `None` when the
    /// node is not expanded (blocked, or the forces cancel).
    ///
    /// # Arguments
    /// - `rho`, `grad`: the clearance at `x_near` and the unit direction away from the
    ///   nearest obstacle;
    /// - `to_goal = x_goal − x_near`, `to_rand = x_rand − x_near` (normalised here).
    ///
    /// # Example
    /// ```
    /// use cdpr_plan::{ApfMode, ApfParams, BandRegime};
    /// use nalgebra::Vector3;
    /// let p = ApfParams { x_lower: 0.01, x_upper: 0.02, eta: 1.0, k: 1.0, step: 0.015, mode: ApfMode::Paper };
    /// // Far from every obstacle the sample is ignored: straight to the goal.
    /// let (f, r) = p.step_direction(0.5, &Vector3::x(), &Vector3::new(0.0, 0.0, 2.0), &Vector3::y()).unwrap();
    /// assert_eq!((f, r), (Vector3::z(), BandRegime::Free));
    /// ```
    pub fn step_direction(
        &self,
        rho: f64,
        grad: &Vector3<f64>,
        to_goal: &Vector3<f64>,
        to_rand: &Vector3<f64>,
    ) -> Option<(Vector3<f64>, BandRegime)> {
        let regime = self.regime(rho);
        let f_goal = unit(*to_goal);
        let f = match regime {
            BandRegime::Blocked => return None,
            BandRegime::Free => f_goal,
            BandRegime::Attraction => f_goal + unit(*to_rand) + self.attraction(rho, grad),
            BandRegime::Repulsion => f_goal + unit(*to_rand) + self.repulsion(rho, grad),
        };
        let f = f.try_normalize(0.0)?;
        f.iter().all(|x| x.is_finite()).then_some((f, regime))
    }
}

#[cfg(test)]
mod test {
    use super::*;

    const P: ApfParams = ApfParams {
        x_lower: 0.01,
        x_upper: 0.02,
        eta: 1.0,
        k: 1.0,
        step: 0.015,
        mode: ApfMode::Paper,
    };

    #[test]
    fn free_regime_ignores_the_sample_and_the_obstacle() {
        let (f, r) = P
            .step_direction(
                0.02,
                &Vector3::y(),
                &Vector3::new(3.0, 4.0, 0.0),
                &Vector3::new(0.0, 0.0, -1.0),
            )
            .unwrap();
        assert_eq!(r, BandRegime::Free);
        assert!((f - Vector3::new(0.6, 0.8, 0.0)).norm() < 1e-15);
    }

    #[test]
    fn attraction_regime_pulls_toward_the_obstacle() {
        // Goal and sample both straight away from the obstacle (+x); the attraction
        // −η·ρ·∇ρ = −0.018 x shortens, but cannot reverse, the sum 2 − 0.018.
        let rho = 0.018;
        let (f, r) = P
            .step_direction(rho, &Vector3::x(), &Vector3::x(), &Vector3::x())
            .unwrap();
        assert_eq!(r, BandRegime::Attraction);
        assert!((f - Vector3::x()).norm() < 1e-15);
        // Goal along +y, sample along −y: only the attraction is left, along −∇ρ.
        let (f, _) = P
            .step_direction(rho, &Vector3::x(), &Vector3::y(), &-Vector3::y())
            .unwrap();
        assert!((f + Vector3::x()).norm() < 1e-15);
        // Goal along +y, sample along +z: unit(y + z − 0.018 x).
        let (f, _) = P
            .step_direction(rho, &Vector3::x(), &Vector3::y(), &Vector3::z())
            .unwrap();
        let expect = Vector3::new(-0.018, 1.0, 1.0).normalize();
        assert!((f - expect).norm() < 1e-15);
    }

    #[test]
    fn repulsion_regime_pushes_away_and_dominates_near_the_lower_limit() {
        // Goal straight into the obstacle (−x), sample sideways: the repulsion
        // k(1/ρ − 1/x_mid)/ρ² ≈ 1.1e5 at ρ = 0.011 wins.
        let rho = 0.011;
        let (f, r) = P
            .step_direction(rho, &Vector3::x(), &-Vector3::x(), &Vector3::y())
            .unwrap();
        assert_eq!(r, BandRegime::Repulsion);
        let rep = (1.0 / rho - 1.0 / 0.015) / (rho * rho);
        let expect = Vector3::new(rep - 1.0, 1.0, 0.0).normalize();
        assert!((f - expect).norm() < 1e-15);
        assert!(f.x > 0.9999);
        // At ρ = x_mid the repulsion vanishes: unit(F_goal + F_rand).
        let (f, r) = P
            .step_direction(0.015, &Vector3::x(), &-Vector3::x(), &Vector3::y())
            .unwrap();
        assert_eq!(r, BandRegime::Repulsion);
        assert!((f - Vector3::new(-1.0, 1.0, 0.0).normalize()).norm() < 1e-15);
    }

    #[test]
    fn blocked_regime_is_not_expanded() {
        assert_eq!(
            P.step_direction(0.01, &Vector3::x(), &Vector3::x(), &Vector3::x()),
            None
        );
        assert_eq!(
            P.step_direction(-0.5, &Vector3::x(), &Vector3::x(), &Vector3::x()),
            None
        );
    }

    #[test]
    fn cancelling_forces_give_no_step() {
        // Goal +y, sample −y, ρ = x_mid (no repulsion): the sum is zero.
        assert_eq!(
            P.step_direction(0.015, &Vector3::x(), &Vector3::y(), &-Vector3::y()),
            None
        );
    }
}
