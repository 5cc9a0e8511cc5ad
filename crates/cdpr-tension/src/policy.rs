//! The vocabulary of a tension distribution: how the feasible set (or the tensions) is
//! computed, [`Method`], and which feasible tensions are picked, [`Policy`]. Both parse
//! from and print as the names the command line uses ([`Method::name`],
//! [`Policy::name`], listed in `ALL` for argument parsers); a policy reads and writes in
//! scene files as the snake_case spelling (`"min_norm"`).

use crate::error::TensionError;
use schemars::JsonSchema;
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::fmt;
use std::str::FromStr;

/// How the feasible set (or the tensions) is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// \[P2\]'s polygon: the pairwise intersections of the boundary lines ordered by
    /// Graham's scan ([`pairwise_hull`](crate::polygon::pairwise_hull); `r = 2`); the
    /// interval for `r = 1`; the QP for `r ≥ 3`.
    PairwiseHull,
    /// Half-plane clipping ([`clip`](crate::polygon::clip); `r = 2`); the interval for
    /// `r = 1`; the QP for `r ≥ 3`.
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
    /// Every method, in the order the command line lists them.
    pub const ALL: [Method; 5] = [
        Self::PairwiseHull,
        Self::Clip,
        Self::Qp,
        Self::ClosedForm,
        Self::ImprovedClosedForm,
    ];

    /// The name on the command line (what [`FromStr`] reads and [`fmt::Display`] writes).
    ///
    /// # Example
    /// ```
    /// use cdpr_tension::Method;
    /// assert_eq!(Method::ClosedForm.name(), "closed-form");
    /// for m in Method::ALL {
    ///     assert_eq!(m.name().parse::<Method>().unwrap(), m);
    /// }
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Self::PairwiseHull => "pairwise",
            Self::Clip => "clip",
            Self::Qp => "qp",
            Self::ClosedForm => "closed-form",
            Self::ImprovedClosedForm => "improved-closed-form",
        }
    }

    /// Older names still read: `"cui"` (after \[P2\]'s first author) for
    /// [`Method::PairwiseHull`].
    ///
    /// # Example
    /// ```
    /// use cdpr_tension::Method;
    /// assert_eq!(Method::PairwiseHull.aliases(), ["cui"]);
    /// assert_eq!("cui".parse::<Method>().unwrap(), Method::PairwiseHull);
    /// ```
    pub fn aliases(self) -> &'static [&'static str] {
        match self {
            Self::PairwiseHull => &["cui"],
            _ => &[],
        }
    }

    /// One line on what the method does (for `--help`).
    ///
    /// # Example
    /// ```
    /// assert!(cdpr_tension::Method::Qp.description().contains("QP"));
    /// ```
    pub fn description(self) -> &'static str {
        match self {
            Self::PairwiseHull => {
                "[P2]'s polygon: pairwise line intersections ordered by Graham's scan (r = 2)"
            }
            Self::Clip => "The polygon by half-plane clipping (r = 2)",
            Self::Qp => "The exact QP (dual active set), any redundancy",
            Self::ClosedForm => "The closed-form method (may fail while tensions exist)",
            Self::ImprovedClosedForm => "The improved closed-form method of Pott et al.",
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
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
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
    /// The policy `method` works with when the caller names none: min-norm for the QP
    /// (the geometric defaults need a polygon or an interval), none for the closed forms
    /// (they pick the tensions themselves), [`Policy::default_for`] the redundancy `r`
    /// otherwise.
    ///
    /// # Example
    /// ```
    /// use cdpr_tension::{Method, Policy};
    /// assert_eq!(Policy::default_for_method(Method::Qp, 1), Some(Policy::MinNorm));
    /// assert_eq!(Policy::default_for_method(Method::Clip, 2), Some(Policy::Centroid));
    /// assert_eq!(Policy::default_for_method(Method::ClosedForm, 2), None);
    /// ```
    pub fn default_for_method(method: Method, r: usize) -> Option<Policy> {
        match method {
            Method::Qp => Some(Policy::MinNorm),
            Method::ClosedForm | Method::ImprovedClosedForm => None,
            _ => Some(Policy::default_for(r)),
        }
    }
    /// Every policy, in the order the command line lists them.
    pub const ALL: [Policy; 5] = [
        Self::Centroid,
        Self::MinNorm,
        Self::MinSum,
        Self::IntervalMidpoint,
        Self::NearestMid,
    ];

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

    /// The name on the command line (what [`FromStr`] reads and [`fmt::Display`] writes);
    /// scene files spell it in snake_case.
    ///
    /// # Example
    /// ```
    /// use cdpr_tension::Policy;
    /// assert_eq!(Policy::MinNorm.name(), "min-norm");
    /// assert_eq!("min-norm".parse::<Policy>().unwrap(), Policy::MinNorm);
    /// assert_eq!(serde_json::to_string(&Policy::MinNorm).unwrap(), "\"min_norm\"");
    /// let p: Policy = serde_json::from_str("\"interval_midpoint\"").unwrap();
    /// assert_eq!(p, Policy::IntervalMidpoint);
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

    /// Older names still read: none so far (the same shape as [`Method::aliases`]).
    ///
    /// # Example
    /// ```
    /// assert!(cdpr_tension::Policy::Centroid.aliases().is_empty());
    /// ```
    pub fn aliases(self) -> &'static [&'static str] {
        &[]
    }

    /// One line on what the policy picks (for `--help`).
    ///
    /// # Example
    /// ```
    /// assert!(cdpr_tension::Policy::MinSum.description().contains("sum"));
    /// ```
    pub fn description(self) -> &'static str {
        match self {
            Self::Centroid => "The polygon's centroid (P2 eqs. 30-31)",
            Self::MinNorm => "The least 2-norm of the tensions",
            Self::MinSum => "The least sum of the tensions",
            Self::IntervalMidpoint => "The midpoint of the feasible interval (r = 1)",
            Self::NearestMid => "The tensions nearest to the middle of the bounds",
        }
    }
}

/// The value of `all` whose name or alias is `s`, else [`TensionError::UnknownName`].
fn by_name<T: Copy>(
    s: &str,
    kind: &'static str,
    all: &[T],
    name: fn(T) -> &'static str,
    aliases: fn(T) -> &'static [&'static str],
) -> Result<T, TensionError> {
    all.iter()
        .copied()
        .find(|&v| name(v) == s || aliases(v).contains(&s))
        .ok_or_else(|| TensionError::UnknownName {
            kind,
            name: s.to_owned(),
            expected: all.iter().map(|&v| name(v)).collect::<Vec<_>>().join(", "),
        })
}

impl FromStr for Method {
    type Err = TensionError;

    /// A [`Method::name`] or one of its [`Method::aliases`].
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        by_name(s, "method", &Self::ALL, Self::name, Self::aliases)
    }
}

impl FromStr for Policy {
    type Err = TensionError;

    /// A [`Policy::name`].
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        by_name(s, "policy", &Self::ALL, Self::name, Self::aliases)
    }
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl fmt::Display for Policy {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// As its [`Method::name`].
impl Serialize for Method {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

/// From a [`Method::name`] or alias.
impl<'de> Deserialize<'de> for Method {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        s.parse().map_err(serde::de::Error::custom)
    }
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn unknown_names_list_the_known_ones() {
        let e = "simplex".parse::<Method>().unwrap_err();
        assert_eq!(
            e.to_string(),
            "unknown method `simplex` (expected one of: pairwise, clip, qp, closed-form, improved-closed-form)"
        );
        assert!(matches!(
            "min_norm".parse::<Policy>(),
            Err(TensionError::UnknownName { kind: "policy", .. })
        ));
    }

    #[test]
    fn methods_round_trip_through_serde_by_name() {
        for m in Method::ALL {
            let s = serde_json::to_string(&m).unwrap();
            assert_eq!(s, format!("\"{}\"", m.name()));
            assert_eq!(serde_json::from_str::<Method>(&s).unwrap(), m);
        }
        assert_eq!(
            serde_json::from_str::<Method>("\"cui\"").unwrap(),
            Method::PairwiseHull
        );
        assert!(serde_json::from_str::<Method>("\"nope\"").is_err());
    }

    #[test]
    fn policies_read_the_scene_formats_names() {
        for (text, p) in [
            ("centroid", Policy::Centroid),
            ("min_norm", Policy::MinNorm),
            ("min_sum", Policy::MinSum),
            ("interval_midpoint", Policy::IntervalMidpoint),
            ("nearest_mid", Policy::NearestMid),
        ] {
            let json = format!("\"{text}\"");
            assert_eq!(serde_json::from_str::<Policy>(&json).unwrap(), p);
            assert_eq!(serde_json::to_string(&p).unwrap(), json);
            assert_eq!(p.name().parse::<Policy>().unwrap(), p);
            assert_eq!(p.to_string(), p.name());
        }
    }
}
