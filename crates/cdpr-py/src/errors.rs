//! The two exceptions: `cdpr.BadInput` (a `ValueError`: the CLI's exit status 2) with the
//! JSON path or argument at fault in `.path`, and `cdpr.NoSolution` (the CLI's exit
//! status 1) with the CLI's `--json` object in `.result` and its `status` in `.status`.

use crate::convert::value_to_py;
use crate::core;
use pyo3::exceptions::{PyException, PyValueError};
use pyo3::prelude::*;

pyo3::create_exception!(
    cdpr,
    BadInput,
    PyValueError,
    "Input cdpr rejects: the CLI's message; `.path` is the JSON path or argument at fault (or None)."
);

pyo3::create_exception!(
    cdpr,
    NoSolution,
    PyException,
    "A well-posed question without an answer (no path, no anchors): the CLI's message; `.status` and `.result` (the CLI's --json object)."
);

/// `cdpr.BadInput` with `.path`.
pub fn bad_input(py: Python<'_>, e: core::BadInput) -> PyErr {
    let err = BadInput::new_err(e.message);
    // Setting an attribute on a fresh exception instance cannot fail.
    let _ = err.value(py).setattr("path", e.path);
    err
}

/// `cdpr.BadInput` or `cdpr.NoSolution`.
pub fn failure(py: Python<'_>, f: core::Failure) -> PyErr {
    match f {
        core::Failure::BadInput(e) => bad_input(py, e),
        core::Failure::NoSolution(n) => {
            let err = NoSolution::new_err(n.message);
            let value = err.value(py);
            let _ = value.setattr("status", n.result["status"].as_str());
            if let Ok(result) = value_to_py(py, &n.result) {
                let _ = value.setattr("result", result);
            }
            err
        }
    }
}

/// Maps a core result's error into the Python exception.
pub trait OrRaise<T> {
    /// The value, or the exception for the error.
    fn or_raise(self, py: Python<'_>) -> PyResult<T>;
}

impl<T> OrRaise<T> for Result<T, core::BadInput> {
    fn or_raise(self, py: Python<'_>) -> PyResult<T> {
        self.map_err(|e| bad_input(py, e))
    }
}

impl<T> OrRaise<T> for Result<T, core::Failure> {
    fn or_raise(self, py: Python<'_>) -> PyResult<T> {
        self.map_err(|e| failure(py, e))
    }
}
