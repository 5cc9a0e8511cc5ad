//! The valid range of every number in a scene file (`docs/scene-format.md`, "Limits"):
//! wide enough for every real robot — from a 0.125 kg platform to a 30 t one, 1.2 MN
//! cables, anchors hundreds of metres apart — and narrow enough that no computation
//! downstream overflows or runs away (a squared distance, `EA/l`, a stiffness entry
//! `t/l + EA/l` and its singular values all stay far inside `f64`).
//!
//! A value outside its range is bad input: [`check_range`] fails with a
//! [`ModelError::OutOfRange`] naming the JSON path and the range. The scene file's JSON
//! Schema (`docs/scene.schema.json`) states the same ranges as `minimum` and `maximum`:
//! a field's `#[schemars(transform = limits::SIZE.schema_range())]` puts them there.

use crate::error::ModelError;
use nalgebra::Vector3;
use schemars::Schema;
use serde_json::Value;

/// A closed range `[min, max]` of valid values with its unit, for messages.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limit {
    /// The least valid value.
    pub min: f64,
    /// The greatest valid value.
    pub max: f64,
    /// The unit, as printed after the range (`m`, `kg`, `N`; empty for counts).
    pub unit: &'static str,
}

/// Coordinates of points (anchors, attachments, obstacles, poses, boxes), m: `|x| ≤ 10 km`.
pub const COORDINATE: Limit = Limit {
    min: -1e4,
    max: 1e4,
    unit: "m",
};
/// Sizes (radii, half extents, platform box, step lengths, clearances), m.
pub const SIZE: Limit = Limit {
    min: 1e-6,
    max: 1e4,
    unit: "m",
};
/// Distances that may be zero (clearance thresholds, slack), m.
pub const DISTANCE: Limit = Limit {
    min: 0.0,
    max: 1e4,
    unit: "m",
};
/// Angles in degrees (`euler_deg`), deg: up to ten turns either way.
pub const ANGLE_DEG: Limit = Limit {
    min: -3600.0,
    max: 3600.0,
    unit: "deg",
};
/// Platform mass, kg: 1 g to 1000 t.
pub const MASS: Limit = Limit {
    min: 1e-3,
    max: 1e6,
    unit: "kg",
};
/// Entries of a platform's inertia tensor, kg·m²: a 1000 t platform 30 m across is
/// about 10⁸; products of inertia may be negative.
pub const INERTIA: Limit = Limit {
    min: -1e12,
    max: 1e12,
    unit: "kg*m^2",
};
/// Components of gravity, m/s².
pub const GRAVITY: Limit = Limit {
    min: -1e3,
    max: 1e3,
    unit: "m/s^2",
};
/// Cable tensions (`t_min`, `t_max`, `--tensions`), N: up to 100 MN.
pub const TENSION: Limit = Limit {
    min: 0.0,
    max: 1e8,
    unit: "N",
};
/// Axial stiffness `EA` of a cable, N: 1 mN to 10¹² N.
pub const AXIAL_STIFFNESS: Limit = Limit {
    min: 1e-3,
    max: 1e12,
    unit: "N",
};
/// Components of an external force, N.
pub const FORCE: Limit = Limit {
    min: -1e9,
    max: 1e9,
    unit: "N",
};
/// Components of an external moment, N·m.
pub const MOMENT: Limit = Limit {
    min: -1e10,
    max: 1e10,
    unit: "N*m",
};

impl Limit {
    /// The JSON Schema transform that states this range: `minimum` and `maximum` where
    /// the schema admits a number — on the schema itself, on its `items` (a vector of
    /// coordinates, a list of them) and on each alternative of an `anyOf` (an optional
    /// value) — so one limit serves a number, an optional number, a 3-vector and a list
    /// of 3-vectors. A field's `#[schemars(transform = limits::SIZE.schema_range())]`.
    ///
    /// # Example
    /// ```
    /// use cdpr_model::limits::SIZE;
    /// let mut schema = schemars::json_schema!({"type": "array", "items": {"type": "number"}});
    /// SIZE.schema_range()(&mut schema);
    /// assert_eq!(schema.get("items").unwrap()["minimum"], 1e-6);
    /// assert_eq!(schema.get("items").unwrap()["maximum"], 1e4);
    /// ```
    pub fn schema_range(self) -> impl FnMut(&mut Schema) {
        move |schema| bound_schema(schema, self)
    }
}

/// [`Limit::schema_range`] on `schema` and the schemas inside it.
fn bound_schema(schema: &mut Schema, limit: Limit) {
    let numeric = |t: &Value| matches!(t.as_str(), Some("number" | "integer"));
    let is_number = match schema.get("type") {
        Some(Value::Array(types)) => types.iter().any(numeric),
        Some(t) => numeric(t),
        None => false,
    };
    if is_number {
        schema.insert("minimum".into(), limit.min.into());
        schema.insert("maximum".into(), limit.max.into());
    }
    if let Some(items) = schema
        .get_mut("items")
        .and_then(|i| <&mut Schema>::try_from(i).ok())
    {
        bound_schema(items, limit);
    }
    if let Some(Value::Array(alternatives)) = schema.get_mut("anyOf") {
        for a in alternatives {
            if let Ok(a) = <&mut Schema>::try_from(a) {
                bound_schema(a, limit);
            }
        }
    }
}

/// `value` is finite and inside `limit`.
///
/// # Errors
/// [`ModelError::NonFinite`] or [`ModelError::OutOfRange`] naming `path`.
///
/// # Example
/// ```
/// use cdpr_model::limits::{MASS, check_range};
/// assert!(check_range("robot.platform.mass", 30_000.0, MASS).is_ok());
/// let e = check_range("robot.platform.mass", 1e308, MASS).unwrap_err();
/// assert_eq!(
///     e.to_string(),
///     "robot.platform.mass: must be in [0.001, 1e6] kg, got 1e308"
/// );
/// ```
pub fn check_range(path: &str, value: f64, limit: Limit) -> Result<(), ModelError> {
    crate::check::check_finite(path, value)?;
    if (limit.min..=limit.max).contains(&value) {
        Ok(())
    } else {
        Err(ModelError::OutOfRange {
            path: path.to_owned(),
            value,
            min: limit.min,
            max: limit.max,
            unit: limit.unit,
        })
    }
}

/// Every coordinate of `v` is finite and inside `limit`; a failure names `path[k]`.
///
/// # Errors
/// As [`check_range`].
///
/// # Example
/// ```
/// use cdpr_model::limits::{COORDINATE, check_range_vec};
/// use nalgebra::Vector3;
/// let e = check_range_vec("task.goal", &Vector3::new(0.0, -1e308, 0.0), COORDINATE);
/// assert_eq!(e.unwrap_err().to_string(), "task.goal[1]: must be in [-10000, 10000] m, got -1e308");
/// ```
pub fn check_range_vec(path: &str, v: &Vector3<f64>, limit: Limit) -> Result<(), ModelError> {
    for k in 0..3 {
        check_indexed(path, k, v[k], limit)?;
    }
    Ok(())
}

/// [`check_range`] for `path[index]`, the path formatted only when the value fails (hot
/// loops check every coordinate or tension and must not allocate when all pass).
///
/// # Errors
/// As [`check_range`], naming `path[index]`.
///
/// # Example
/// ```
/// use cdpr_model::limits::{TENSION, check_indexed};
/// assert!(check_indexed("tensions", 2, 10.0, TENSION).is_ok());
/// let e = check_indexed("tensions", 2, f64::NAN, TENSION).unwrap_err();
/// assert!(e.to_string().starts_with("tensions[2]"));
/// ```
pub fn check_indexed(path: &str, index: usize, value: f64, limit: Limit) -> Result<(), ModelError> {
    if value.is_finite() && (limit.min..=limit.max).contains(&value) {
        Ok(())
    } else {
        check_range(&format!("{path}[{index}]"), value, limit)
    }
}

/// A count (particles, iterations) is in `[min, max]`.
///
/// # Errors
/// [`ModelError::OutOfRange`] naming `path`.
///
/// # Example
/// ```
/// use cdpr_model::limits::check_count_range;
/// let e = check_count_range("reconfig.particles", u64::MAX, 1, 10_000).unwrap_err();
/// assert_eq!(e.to_string(), "reconfig.particles: must be in [1, 10000], got 1.8446744073709552e19");
/// ```
pub fn check_count_range(path: &str, count: u64, min: u64, max: u64) -> Result<(), ModelError> {
    if (min..=max).contains(&count) {
        Ok(())
    } else {
        Err(ModelError::OutOfRange {
            path: path.to_owned(),
            value: count as f64,
            min: min as f64,
            max: max as f64,
            unit: "",
        })
    }
}
