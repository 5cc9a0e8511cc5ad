//! Serialising a quantity that may be unbounded (a clearance without obstacles is `+∞`)
//! by the output rule every layer follows: a finite number as itself, `+∞` as the string
//! `"unbounded"` (JSON has no infinity; serde_json would write `null`). Use with
//! `#[serde(serialize_with = "cdpr_model::unbounded::serialize")]`.

use serde::Serializer;

/// `value` as a number, or `"unbounded"` when it is `+∞`.
///
/// # Errors
/// The serializer's, and a custom error for NaN or `−∞` (never a valid result).
///
/// # Example
/// ```
/// #[derive(serde::Serialize)]
/// struct C {
///     #[serde(serialize_with = "cdpr_model::unbounded::serialize")]
///     d: f64,
/// }
/// assert_eq!(serde_json::to_string(&C { d: 0.5 }).unwrap(), r#"{"d":0.5}"#);
/// assert_eq!(serde_json::to_string(&C { d: f64::INFINITY }).unwrap(), r#"{"d":"unbounded"}"#);
/// assert!(serde_json::to_string(&C { d: f64::NAN }).is_err());
/// ```
pub fn serialize<S: Serializer>(value: &f64, s: S) -> Result<S::Ok, S::Error> {
    if value.is_finite() {
        s.serialize_f64(*value)
    } else if *value == f64::INFINITY {
        s.serialize_str("unbounded")
    } else {
        Err(serde::ser::Error::custom(format!(
            "{value} is not a valid quantity"
        )))
    }
}

/// Each entry of `values` as [`serialize`] writes it.
///
/// # Errors
/// As [`serialize`].
///
/// # Example
/// ```
/// #[derive(serde::Serialize)]
/// struct C {
///     #[serde(serialize_with = "cdpr_model::unbounded::serialize_all")]
///     d: Vec<f64>,
/// }
/// let c = C { d: vec![1.0, f64::INFINITY] };
/// assert_eq!(serde_json::to_string(&c).unwrap(), r#"{"d":[1.0,"unbounded"]}"#);
/// ```
pub fn serialize_all<S: Serializer>(values: &[f64], s: S) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeSeq;
    let mut seq = s.serialize_seq(Some(values.len()))?;
    for v in values {
        seq.serialize_element(&Unbounded(*v))?;
    }
    seq.end()
}

struct Unbounded(f64);

impl serde::Serialize for Unbounded {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        serialize(&self.0, s)
    }
}
