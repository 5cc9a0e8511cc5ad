//! The format's fixed-length number arrays (`[x, y, z]` in m, `[α, β, γ]` in degrees, a
//! band `[x_lower, x_upper]` …) read with a message in the user's terms: a wrong count is
//! "expected 3 numbers [x, y, z] in m, got 4" at the field's JSON path
//! (`robot.cables[2].anchor`), where serde's own array readers say "invalid length 3,
//! expected a matrix array" (nalgebra's, counting only up to the first extra element) or
//! "trailing characters" (serde's `[f64; N]`).
//!
//! Each field of the format that holds such an array names its reader with
//! `#[serde(deserialize_with = …)]`; [`read_array`] is the one reader they share, public so
//! that the layers above read their own arrays (the planner's `band`) alike.

use nalgebra::{Matrix3, Vector3};
use serde::de::{DeserializeSeed, Deserializer, Error as _, IgnoredAny, SeqAccess, Visitor};
use std::fmt;

/// Reads exactly `N` numbers; `what` says what they are and in which unit, as the message
/// shows it ("[x, y, z] in m" → "expected 3 numbers [x, y, z] in m, got 4"). Extra
/// elements are counted (whatever they are), so the count in the message is the one given.
///
/// # Errors
/// `D::Error` (a custom one) when the value is not an array of exactly `N` numbers.
///
/// # Example
/// ```
/// use cdpr_model::arrays::read_array;
/// let mut de = serde_json::Deserializer::from_str("[1, 2, 3, 4]");
/// let e = read_array::<_, 3>(&mut de, "[x, y, z] in m").unwrap_err();
/// assert!(e.to_string().starts_with("expected 3 numbers [x, y, z] in m, got 4"), "{e}");
/// let mut de = serde_json::Deserializer::from_str("[0.5, 1]");
/// assert_eq!(read_array::<_, 2>(&mut de, "[x_lower, x_upper] in m").unwrap(), [0.5, 1.0]);
/// ```
pub fn read_array<'de, D: Deserializer<'de>, const N: usize>(
    d: D,
    what: &'static str,
) -> Result<[f64; N], D::Error> {
    Numbers::<N> { what }.deserialize(d)
}

/// The seed and visitor of one array of `N` numbers.
#[derive(Clone, Copy)]
struct Numbers<const N: usize> {
    what: &'static str,
}

impl<'de, const N: usize> DeserializeSeed<'de> for Numbers<N> {
    type Value = [f64; N];
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<[f64; N], D::Error> {
        d.deserialize_seq(self)
    }
}

impl<'de, const N: usize> Visitor<'de> for Numbers<N> {
    type Value = [f64; N];
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(f, "{N} numbers {}", self.what)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<[f64; N], A::Error> {
        let mut out = [0.0; N];
        let mut given = 0;
        while given < N {
            match seq.next_element::<f64>()? {
                Some(v) => out[given] = v,
                None => break,
            }
            given += 1;
        }
        if given == N {
            while seq.next_element::<IgnoredAny>()?.is_some() {
                given += 1;
            }
        }
        if given == N {
            Ok(out)
        } else {
            Err(A::Error::custom(format_args!(
                "expected {N} numbers {}, got {given}",
                self.what
            )))
        }
    }
}

/// Reads an optional array: absent or `null` is `None`.
struct Optional<S>(S);

impl<'de, S: DeserializeSeed<'de>> Visitor<'de> for Optional<S> {
    type Value = Option<S::Value>;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("an array of numbers or null")
    }
    fn visit_none<E: serde::de::Error>(self) -> Result<Self::Value, E> {
        Ok(None)
    }
    fn visit_unit<E: serde::de::Error>(self) -> Result<Self::Value, E> {
        Ok(None)
    }
    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Self::Value, D::Error> {
        self.0.deserialize(d).map(Some)
    }
}

/// Reads a list of arrays, each with the message of [`read_array`] at its index.
struct List<S>(S);

impl<'de, S: DeserializeSeed<'de> + Copy> Visitor<'de> for List<S> {
    type Value = Vec<S::Value>;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a list of arrays of numbers")
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
        let mut out = Vec::new();
        while let Some(v) = seq.next_element_seed(self.0)? {
            out.push(v);
        }
        Ok(out)
    }
}

const POSITION: &str = "[x, y, z] in m";

/// A point or a size `[x, y, z]` in metres.
pub(crate) fn position<'de, D: Deserializer<'de>>(d: D) -> Result<Vector3<f64>, D::Error> {
    read_array::<D, 3>(d, POSITION).map(Vector3::from)
}

/// An optional size `[x, y, z]` in metres (the platform's box).
pub(crate) fn optional_position<'de, D: Deserializer<'de>>(
    d: D,
) -> Result<Option<Vector3<f64>>, D::Error> {
    d.deserialize_option(Optional(Numbers::<3> { what: POSITION }))
        .map(|v| v.map(Vector3::from))
}

/// A list of points `[x, y, z]` in metres (a convex obstacle's).
pub(crate) fn positions<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Vector3<f64>>, D::Error> {
    d.deserialize_seq(List(Numbers::<3> { what: POSITION }))
        .map(|v| v.into_iter().map(Vector3::from).collect())
}

/// What a row of the inertia tensor is, as its messages say it.
const INERTIA_ROW: &str = "[I_r0, I_r1, I_r2] in kg·m² (a row of the inertia tensor)";

/// The three rows of a 3 × 3 tensor, each read by [`Numbers`].
#[derive(Clone, Copy)]
struct Rows;

impl<'de> DeserializeSeed<'de> for Rows {
    type Value = Matrix3<f64>;
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Matrix3<f64>, D::Error> {
        d.deserialize_seq(self)
    }
}

impl<'de> Visitor<'de> for Rows {
    type Value = Matrix3<f64>;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("3 rows [[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]] in kg·m²")
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Matrix3<f64>, A::Error> {
        let mut rows = Vec::with_capacity(3);
        while let Some(row) = seq.next_element_seed(Numbers::<3> { what: INERTIA_ROW })? {
            rows.push(row);
        }
        match rows.as_slice() {
            [a, b, c] => Ok(Matrix3::new(
                a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2],
            )),
            _ => Err(A::Error::custom(format_args!(
                "expected 3 rows [[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]] in kg·m², \
                 got {}",
                rows.len()
            ))),
        }
    }
}

/// An optional inertia tensor `[[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]]` in
/// kg·m² (the platform's), row by row.
pub(crate) fn optional_inertia<'de, D: Deserializer<'de>>(
    d: D,
) -> Result<Option<Matrix3<f64>>, D::Error> {
    d.deserialize_option(Optional(Rows))
}

/// Writes an inertia tensor as [`optional_inertia`] reads it: three rows (nalgebra's own
/// serialisation is one flat list in column order).
pub(crate) fn serialize_optional_inertia<S: serde::Serializer>(
    inertia: &Option<Matrix3<f64>>,
    s: S,
) -> Result<S::Ok, S::Error> {
    let rows = inertia.map(|i| [0, 1, 2].map(|r| [i[(r, 0)], i[(r, 1)], i[(r, 2)]]));
    serde::Serialize::serialize(&rows, s)
}

/// Euler angles `[α, β, γ]` in degrees.
pub(crate) fn angles_deg<'de, D: Deserializer<'de>>(d: D) -> Result<Vector3<f64>, D::Error> {
    read_array::<D, 3>(d, "[α, β, γ] in degrees").map(Vector3::from)
}

/// An acceleration `[x, y, z]` in m/s² (gravity).
pub(crate) fn acceleration<'de, D: Deserializer<'de>>(d: D) -> Result<Vector3<f64>, D::Error> {
    read_array::<D, 3>(d, "[x, y, z] in m/s²").map(Vector3::from)
}

/// A force `[fx, fy, fz]` in newtons.
pub(crate) fn force<'de, D: Deserializer<'de>>(d: D) -> Result<Vector3<f64>, D::Error> {
    read_array::<D, 3>(d, "[fx, fy, fz] in N").map(Vector3::from)
}

/// A moment `[mx, my, mz]` in newton-metres.
pub(crate) fn moment<'de, D: Deserializer<'de>>(d: D) -> Result<Vector3<f64>, D::Error> {
    read_array::<D, 3>(d, "[mx, my, mz] in N·m").map(Vector3::from)
}

#[cfg(test)]
mod tests {
    use crate::scene::parse_json;
    use crate::{Aabb, ConvexSpec, Load, Platform, Task};

    /// The message without serde_json's " at line L column C".
    fn message<T: serde::de::DeserializeOwned + std::fmt::Debug>(text: &str) -> String {
        let e = parse_json::<T>(text).unwrap_err().to_string();
        e.split(" at line ").next().unwrap().to_owned()
    }

    #[test]
    fn a_wrong_count_names_the_field_the_count_given_and_the_unit() {
        assert_eq!(
            message::<Task>(r#"{"start": [0, 0, 0, 1], "goal": [1, 1, 1]}"#),
            "start: expected 3 numbers [x, y, z] in m, got 4"
        );
        assert_eq!(
            message::<Task>(r#"{"start": [0, 0, 0], "goal": [1, 1]}"#),
            "goal: expected 3 numbers [x, y, z] in m, got 2"
        );
        assert_eq!(
            message::<Task>(r#"{"start": [0, 0, 0], "goal": [1, 1, 1], "euler_deg": []}"#),
            "euler_deg: expected 3 numbers [α, β, γ] in degrees, got 0"
        );
        assert_eq!(
            message::<Load>(r#"{"force": [0, 0, 0, "x", null]}"#),
            "force: expected 3 numbers [fx, fy, fz] in N, got 5"
        );
        assert_eq!(
            message::<Load>(r#"{"moment": [0]}"#),
            "moment: expected 3 numbers [mx, my, mz] in N·m, got 1"
        );
        assert_eq!(
            message::<Aabb>(r#"{"min": [0, 0, 0], "max": [1, 1, 1, 1]}"#),
            "max: expected 3 numbers [x, y, z] in m, got 4"
        );
        assert_eq!(
            message::<Platform>(r#"{"mass": 1, "box": [1, 1]}"#),
            "box: expected 3 numbers [x, y, z] in m, got 2"
        );
        assert_eq!(
            message::<Platform>(r#"{"mass": 1, "inertia": [[1, 0, 0], [0, 1, 0]]}"#),
            "inertia: expected 3 rows [[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]] in \
             kg·m², got 2"
        );
        assert_eq!(
            message::<Platform>(r#"{"mass": 1, "inertia": [[1, 0, 0], [0, 1], [0, 0, 1]]}"#),
            "inertia[1]: expected 3 numbers [I_r0, I_r1, I_r2] in kg·m² (a row of the \
             inertia tensor), got 2"
        );
        assert_eq!(
            message::<ConvexSpec>(r#"{"points": [[0, 0, 0], [1, 0, 0, 0]]}"#),
            "points[1]: expected 3 numbers [x, y, z] in m, got 4"
        );
    }

    #[test]
    fn a_wrong_type_says_what_was_expected_and_a_bad_element_is_named() {
        let e = message::<Task>(r#"{"start": "here", "goal": [1, 1, 1]}"#);
        assert!(
            e.starts_with(
                "start: invalid type: string \"here\", expected 3 numbers [x, y, z] in m"
            ),
            "{e}"
        );
        let e = message::<Task>(r#"{"start": [0, "y", 0], "goal": [1, 1, 1]}"#);
        assert!(e.starts_with("start[1]: invalid type: string"), "{e}");
    }

    #[test]
    fn right_counts_read_as_before_and_optional_ones_may_be_absent_or_null() {
        let t: Task = parse_json(r#"{"start": [0, 1, 2], "goal": [3, 4, 5]}"#).unwrap();
        assert_eq!((t.start.z, t.goal.x, t.euler_deg.norm()), (2.0, 3.0, 0.0));
        let p: Platform = parse_json(r#"{"mass": 1, "box": null}"#).unwrap();
        assert_eq!(p.box_size, None);
        let p: Platform = parse_json(r#"{"mass": 1, "box": [1, 2, 3]}"#).unwrap();
        assert_eq!(p.box_size.unwrap().y, 2.0);
        // The inertia reads row by row and writes back the same rows.
        let text = r#"{"mass":1.0,"com":[0.0,0.0,0.0],"inertia":[[1.0,2.0,3.0],[2.0,5.0,6.0],[3.0,6.0,9.0]]}"#;
        let p: Platform = parse_json(text).unwrap();
        let i = p.inertia.unwrap();
        assert_eq!((i[(0, 1)], i[(1, 2)], i[(2, 0)]), (2.0, 6.0, 3.0));
        assert_eq!(serde_json::to_string(&p).unwrap(), text);
        let p: Platform = parse_json(r#"{"mass": 1}"#).unwrap();
        assert!(!serde_json::to_string(&p).unwrap().contains("inertia"));
        let c: ConvexSpec = parse_json(r#"{"points": [[0, 0, 0], [1, 2, 3]]}"#).unwrap();
        assert_eq!(c.points[1].z, 3.0);
        // Serialising writes what reading reads.
        let back: Task = parse_json(&serde_json::to_string(&t).unwrap()).unwrap();
        assert_eq!(back, t);
    }
}
