//! The workspace analysis's settings: the scene file's optional `workspace_analysis`
//! section as serde reads it (docs/scene-format.md, *`workspace_analysis`*), with the
//! condition names and map kinds `cdpr workspace` reads. Every field has a default;
//! `cdpr workspace`'s flags override them.

use crate::error::WorkspaceError;
use crate::orientation::OrientationSet;
use crate::scan::{MAX_POSES, check_pose_count};
use crate::static_feasibility::WrenchSet;
use cdpr_model::ModelError;
use cdpr_model::budget::{DEFAULT_TIME_LIMIT, TIME_LIMIT};
use cdpr_model::limits::{self, Limit, check_range};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// A condition by name, as `--condition` and `workspace_analysis.conditions` spell it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "kebab-case")]
pub enum ConditionName {
    /// [`crate::StaticFeasibility`].
    Static,
    /// [`crate::WrenchFeasibility`] for `wrench_set`.
    WrenchFeasible,
    /// [`crate::WrenchClosure`].
    WrenchClosure,
    /// [`crate::Interference`].
    Interference,
    /// [`crate::StiffnessCondition`].
    Stiffness,
}

impl ConditionName {
    /// Every condition, in the order the help lists them.
    pub const ALL: [ConditionName; 5] = [
        Self::Static,
        Self::WrenchFeasible,
        Self::WrenchClosure,
        Self::Interference,
        Self::Stiffness,
    ];

    /// The name (`static`, `wrench-feasible`, …).
    pub fn name(self) -> &'static str {
        match self {
            Self::Static => "static",
            Self::WrenchFeasible => "wrench-feasible",
            Self::WrenchClosure => "wrench-closure",
            Self::Interference => "interference",
            Self::Stiffness => "stiffness",
        }
    }

    /// The unit of the condition's margin.
    ///
    /// ```
    /// use cdpr_workspace::ConditionName;
    /// assert_eq!(ConditionName::Interference.unit(), "m");
    /// ```
    pub fn unit(self) -> &'static str {
        match self {
            Self::Static | Self::WrenchFeasible | Self::WrenchClosure => "N",
            Self::Interference => "m",
            Self::Stiffness => "N/m",
        }
    }

    /// Every name, comma-separated (for messages).
    ///
    /// ```
    /// use cdpr_workspace::ConditionName;
    /// assert!(ConditionName::names().starts_with("static, wrench-feasible"));
    /// ```
    pub fn names() -> String {
        Self::ALL.map(Self::name).join(", ")
    }

    /// Parses a comma-separated list, errors naming `field[k]`.
    ///
    /// # Errors
    /// [`WorkspaceError::UnknownCondition`] listing the valid names.
    ///
    /// ```
    /// use cdpr_workspace::ConditionName;
    /// let l = ConditionName::parse_list("static, stiffness", "--condition").unwrap();
    /// assert_eq!(l, vec![ConditionName::Static, ConditionName::Stiffness]);
    /// let e = ConditionName::parse_list("static,nope", "--condition").unwrap_err().to_string();
    /// assert!(e.starts_with("--condition[1]: unknown condition `nope`") && e.contains("interference"));
    /// ```
    pub fn parse_list(text: &str, field: &str) -> Result<Vec<Self>, WorkspaceError> {
        text.split(',')
            .enumerate()
            .map(|(i, s)| {
                s.trim()
                    .parse()
                    .map_err(|_| WorkspaceError::UnknownCondition {
                        field: format!("{field}[{i}]"),
                        name: s.trim().into(),
                    })
            })
            .collect()
    }
}

impl fmt::Display for ConditionName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for ConditionName {
    type Err = ();
    fn from_str(s: &str) -> Result<Self, ()> {
        Self::ALL.into_iter().find(|c| c.name() == s).ok_or(())
    }
}

/// Which poses a map covers.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "kebab-case")]
pub enum MapKind {
    /// A grid of positions at one orientation (default).
    #[default]
    Position,
    /// One position, every orientation of `orientations`.
    Orientation,
    /// A grid of positions, each counted when every orientation of `orientations` is
    /// feasible there.
    TotalOrientation,
}

impl MapKind {
    /// The name (`position`, `orientation`, `total-orientation`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Position => "position",
            Self::Orientation => "orientation",
            Self::TotalOrientation => "total-orientation",
        }
    }
}

impl FromStr for MapKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        [Self::Position, Self::Orientation, Self::TotalOrientation]
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| {
                format!("unknown map `{s}` (known: position, orientation, total-orientation)")
            })
    }
}

/// The range of `stiffness_threshold`, N/m.
pub const STIFFNESS_THRESHOLD: Limit = Limit {
    min: 0.0,
    max: 1e15,
    unit: "N/m",
};

/// The range of every angle of a map (`orientation`, `orientations`, `--orientation`),
/// rad: the scene's `euler_deg` range ([`limits::ANGLE_DEG`], ten turns either way) in
/// radians.
///
/// ```
/// use cdpr_workspace::settings::ANGLE;
/// assert_eq!((ANGLE.max, ANGLE.unit), (20.0 * std::f64::consts::PI, "rad"));
/// assert_eq!(ANGLE.min, -ANGLE.max);
/// ```
pub const ANGLE: Limit = Limit {
    min: limits::ANGLE_DEG.min.to_radians(),
    max: limits::ANGLE_DEG.max.to_radians(),
    unit: "rad",
};

/// The range of `tolerance` (the bisection's), m.
pub const TOLERANCE: Limit = Limit {
    min: 1e-12,
    max: 1e4,
    unit: "m",
};

/// The scene's `workspace_analysis` section.
///
/// # Example
/// ```
/// use cdpr_workspace::{ConditionName, WorkspaceSettings};
/// let s: WorkspaceSettings = serde_json::from_str(
///     r#"{"grid": [4, 4, 2], "conditions": ["static", "stiffness"], "stiffness_threshold": 50}"#).unwrap();
/// assert_eq!(s.conditions[1], ConditionName::Stiffness);
/// assert!(s.validate(3).is_ok());
/// let e = WorkspaceSettings { grid: [4, 0, 2], ..s }.validate(3).unwrap_err();
/// assert!(e.to_string().starts_with("workspace_analysis.grid[1]:"), "{e}");
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct WorkspaceSettings {
    /// Which poses: `"position"` [default], `"orientation"`, `"total-orientation"`.
    pub map: MapKind,
    /// Cells along x, y, z of the position grid over the scene's `workspace` box.
    pub grid: [usize; 3],
    /// The conditions, all of which must hold.
    pub conditions: Vec<ConditionName>,
    /// Roll, pitch, yaw of every pose of a position map, rad.
    pub orientation: [f64; 3],
    /// The position of an orientation map, m (default: the scene's default pose's).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub position: Option<[f64; 3]>,
    /// The orientations of an orientation or total-orientation map.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub orientations: Option<OrientationSet>,
    /// The wrenches `wrench-feasible` must resist besides gravity and load (the pattern's
    /// rows, N and N·m).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wrench_set: Option<WrenchSet>,
    /// The least eigenvalue of `K` that `stiffness` asks for, N/m.
    pub stiffness_threshold: f64,
    /// How closely the boundaries along x lines are bisected, m.
    pub tolerance: f64,
    /// Wall-time budget of a map, s.
    pub time_limit: f64,
}

impl Default for WorkspaceSettings {
    fn default() -> Self {
        Self {
            map: MapKind::Position,
            grid: [10, 10, 10],
            conditions: vec![ConditionName::Static],
            orientation: [0.0; 3],
            position: None,
            orientations: None,
            wrench_set: None,
            stiffness_threshold: 0.0,
            tolerance: 1e-6,
            time_limit: DEFAULT_TIME_LIMIT,
        }
    }
}

impl WorkspaceSettings {
    /// Checks every field for a robot of `dof` rows, naming it by its JSON path
    /// (`workspace_analysis.grid[1]`).
    ///
    /// # Errors
    /// The first field at fault.
    pub fn validate(&self, dof: usize) -> Result<(), ModelError> {
        let invalid = |e: WorkspaceError| {
            let message = e.to_string();
            let (path, reason) = message.split_once(": ").unwrap_or(("", &message));
            ModelError::Invalid {
                path: format!("workspace_analysis.{path}"),
                reason: reason.into(),
            }
        };
        if let Some(a) = self.grid.iter().position(|&c| c == 0) {
            return Err(invalid(WorkspaceError::EmptyGrid {
                field: format!("grid[{a}]"),
                value: 0,
            }));
        }
        let cells = self.grid.iter().try_fold(1usize, |a, &c| a.checked_mul(c));
        check_pose_count("grid", cells.unwrap_or(MAX_POSES + 1)).map_err(invalid)?;
        if self.conditions.is_empty() {
            return Err(ModelError::Invalid {
                path: "workspace_analysis.conditions".into(),
                reason: format!("name at least one of {}", ConditionName::names()),
            });
        }
        for (k, v) in self.orientation.iter().enumerate() {
            check_range(&format!("workspace_analysis.orientation[{k}]"), *v, ANGLE)?;
        }
        for (k, v) in self.position.iter().flatten().enumerate() {
            check_range(
                &format!("workspace_analysis.position[{k}]"),
                *v,
                limits::COORDINATE,
            )?;
        }
        if let Some(set) = &self.orientations {
            // Counts, finiteness and every angle's range (`OrientationSet::orientations`).
            set.orientations("orientations").map_err(invalid)?;
        }
        if let Some(set) = &self.wrench_set {
            // Lengths, finiteness and the range of every entry: the one check every entry
            // point's wrench set gets (`WrenchSet::vertices`).
            set.vertices(dof).map_err(invalid)?;
        }
        check_range(
            "workspace_analysis.stiffness_threshold",
            self.stiffness_threshold,
            STIFFNESS_THRESHOLD,
        )?;
        check_range("workspace_analysis.tolerance", self.tolerance, TOLERANCE)?;
        check_range("workspace_analysis.time_limit", self.time_limit, TIME_LIMIT)
    }
}
