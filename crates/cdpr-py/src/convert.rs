//! Python values in and out: anything numpy reads as numbers (lists, tuples, arrays of any
//! dtype) for poses and arrays, with their shapes and finiteness checked here so that a
//! wrong input is a `cdpr.BadInput` (a `ValueError`) naming the argument, never a crash;
//! numpy arrays and plain Python values out.

use crate::core::{self, Pose};
use crate::errors::OrRaise;
use nalgebra::DMatrix;
use numpy::ndarray::Array2;
use numpy::{AllowTypeChange, IntoPyArray, PyArray1, PyArray2, PyArrayLikeDyn};
use pyo3::IntoPyObjectExt;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde_json::Value;

fn bad(what: &str, message: impl std::fmt::Display) -> core::BadInput {
    core::BadInput {
        message: format!("{what}: {message}"),
        path: Some(what.to_owned()),
    }
}

fn shape_text(shape: &[usize]) -> String {
    let dims: Vec<String> = shape.iter().map(usize::to_string).collect();
    format!(
        "({}{})",
        dims.join(", "),
        if shape.len() == 1 { "," } else { "" }
    )
}

/// `f` of `obj` read as a float64 array: its shape and its entries in row-major order
/// (borrowed from numpy when the array is C-contiguous float64, else copied).
///
/// # Errors
/// `cdpr.BadInput` naming `what` when numpy cannot read it as numbers; `f`'s errors.
pub fn with_array<R>(
    obj: &Bound<'_, PyAny>,
    what: &str,
    f: impl FnOnce(&[usize], &[f64]) -> PyResult<R>,
) -> PyResult<R> {
    let a: PyArrayLikeDyn<'_, f64, AllowTypeChange> = obj
        .extract()
        .map_err(|e| bad(what, format!("not an array of numbers ({e})")))
        .or_raise(obj.py())?;
    let view = a.as_array();
    match view.as_slice() {
        Some(data) => f(view.shape(), data),
        None => f(view.shape(), &view.iter().copied().collect::<Vec<_>>()),
    }
}

/// `obj` read as a float64 array: its shape and its entries in row-major order.
///
/// # Errors
/// As [`with_array`].
pub fn array(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<(Vec<usize>, Vec<f64>)> {
    with_array(obj, what, |shape, data| Ok((shape.to_vec(), data.to_vec())))
}

/// A vector of finite numbers, `len` of them when given.
///
/// # Errors
/// `cdpr.BadInput` for another shape or a NaN or infinite entry.
pub fn vector(obj: &Bound<'_, PyAny>, what: &str, len: Option<usize>) -> PyResult<Vec<f64>> {
    let (shape, data) = array(obj, what)?;
    let check = || {
        if shape.len() != 1 || len.is_some_and(|n| n != shape[0]) {
            let want = len.map_or("a vector".into(), |n| format!("a vector of {n}"));
            return Err(bad(
                what,
                format!("expected {want}, got shape {}", shape_text(&shape)),
            ));
        }
        match data.iter().position(|v| !v.is_finite()) {
            Some(i) => Err(bad(what, format!("entry {i} is not finite"))),
            None => Ok(data.clone()),
        }
    };
    check().or_raise(obj.py())
}

/// A `k × 3` array of finite points (m).
///
/// # Errors
/// `cdpr.BadInput` for another shape or a NaN or infinite entry.
pub fn points(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<[f64; 3]>> {
    let (shape, data) = array(obj, what)?;
    let check = || {
        if shape.len() != 2 || shape[1] != 3 {
            let msg = format!("expected an (m, 3) array, got shape {}", shape_text(&shape));
            return Err(bad(what, msg));
        }
        if let Some(i) = data.iter().position(|v| !v.is_finite()) {
            return Err(bad(&format!("{what}[{}][{}]", i / 3, i % 3), "not finite"));
        }
        Ok(data.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect())
    };
    check().or_raise(obj.py())
}

/// Per-cable numbers: a vector of `m`, or one number for every cable.
///
/// # Errors
/// `cdpr.BadInput` for another length or a NaN or infinite entry.
pub fn per_cable(obj: &Bound<'_, PyAny>, what: &str, m: usize) -> PyResult<Vec<f64>> {
    let (shape, data) = array(obj, what)?;
    match (shape.is_empty(), data.first()) {
        (true, Some(v)) if v.is_finite() => Ok(vec![*v; m]),
        (true, _) => Err(bad(what, "not finite")).or_raise(obj.py()),
        _ => vector(obj, what, Some(m)),
    }
}

/// One pose: `[x, y, z, roll, pitch, yaw]` (m, rad) or `[x, y, z]`.
///
/// # Errors
/// `cdpr.BadInput` for another shape or a NaN or infinite entry.
pub fn pose(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Pose> {
    let (shape, data) = array(obj, what)?;
    if shape.len() != 1 {
        let msg = format!(
            "expected a pose of 3 or 6 numbers, got shape {}",
            shape_text(&shape)
        );
        return Err(bad(what, msg)).or_raise(obj.py());
    }
    core::pose(&data, what).or_raise(obj.py())
}

/// An `(N, 6)` or `(N, 3)` array of poses; row `i` is named `poses[i]` in errors.
///
/// # Errors
/// `cdpr.BadInput` for another shape or a NaN or infinite entry.
pub fn poses(obj: &Bound<'_, PyAny>) -> PyResult<Vec<Pose>> {
    let py = obj.py();
    with_array(obj, "poses", |shape, data| {
        if shape.len() != 2 || !(shape[1] == 3 || shape[1] == 6) {
            let msg = format!(
                "expected an (N, 6) or (N, 3) array (x, y, z[, roll, pitch, yaw]), got shape {}",
                shape_text(shape)
            );
            return Err(bad("poses", msg)).or_raise(py);
        }
        let width = shape[1];
        // Name the first bad row without formatting a name for every good one.
        if let Some(i) = data.iter().position(|v| !v.is_finite()) {
            let msg = format!("entry {} is not finite", i % width);
            return Err(bad(&format!("poses[{}]", i / width), msg)).or_raise(py);
        }
        // A row out of range is named again with its index (formatted only then).
        data.chunks_exact(width)
            .enumerate()
            .map(|(k, row)| {
                core::pose(row, "poses").or_else(|_| core::pose(row, &format!("poses[{k}]")))
            })
            .collect::<Result<_, _>>()
            .or_raise(py)
    })
}

/// A vector as a 1-D float64 array.
pub fn vec_out(py: Python<'_>, v: Vec<f64>) -> Bound<'_, PyArray1<f64>> {
    v.into_pyarray(py)
}

/// A matrix as a 2-D float64 array (rows as numpy rows).
pub fn matrix_out<'py>(py: Python<'py>, m: &DMatrix<f64>) -> Bound<'py, PyArray2<f64>> {
    Array2::from_shape_fn((m.nrows(), m.ncols()), |(i, j)| m[(i, j)]).into_pyarray(py)
}

/// Rows of `width` numbers as an `(N, width)` float64 array.
pub fn rows_out(py: Python<'_>, flat: Vec<f64>, width: usize) -> Bound<'_, PyArray2<f64>> {
    let n = flat.len().checked_div(width).unwrap_or(0);
    Array2::from_shape_vec((n, width), flat)
        .expect("flat holds n · width numbers")
        .into_pyarray(py)
}

/// A JSON value as Python: `None`, `bool`, `int`, `float`, `str`, `list`, `dict`.
///
/// # Errors
/// Only when Python cannot allocate.
pub fn value_to_py(py: Python<'_>, v: &Value) -> PyResult<Py<PyAny>> {
    match v {
        Value::Null => Ok(py.None()),
        Value::Bool(b) => b.into_py_any(py),
        Value::Number(n) => match (n.as_u64(), n.as_i64()) {
            (Some(u), _) => u.into_py_any(py),
            (_, Some(i)) => i.into_py_any(py),
            _ => n.as_f64().unwrap_or(f64::NAN).into_py_any(py),
        },
        Value::String(s) => s.into_py_any(py),
        Value::Array(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(value_to_py(py, item)?)?;
            }
            list.into_py_any(py)
        }
        Value::Object(map) => {
            let dict = PyDict::new(py);
            // A key whose value does not apply is absent, as in the CLI's JSON (never
            // None), so both read the same.
            for (k, item) in map.iter().filter(|(_, item)| !item.is_null()) {
                dict.set_item(k, value_to_py(py, item)?)?;
            }
            dict.into_py_any(py)
        }
    }
}

/// A JSON object as a `dict`, the entries named in `arrays` (when not null) as float64
/// numpy arrays.
///
/// # Errors
/// Only when Python cannot allocate or numpy cannot be imported.
pub fn dict_with_arrays<'py>(
    py: Python<'py>,
    v: &Value,
    arrays: &[&str],
) -> PyResult<Bound<'py, PyDict>> {
    let dict = value_to_py(py, v)?.into_bound(py).cast_into::<PyDict>()?;
    let asarray = py.import("numpy")?.getattr("asarray")?;
    for key in arrays {
        if let Some(item) = dict.get_item(key)?
            && !item.is_none()
        {
            dict.set_item(key, asarray.call1((item, "float64"))?)?;
        }
    }
    Ok(dict)
}
