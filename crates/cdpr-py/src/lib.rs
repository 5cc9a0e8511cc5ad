//! # cdpr-py
//!
//! The Python face of cdpr: the extension module `cdpr._cdpr`, re-exported by the Python
//! package `cdpr` (`python/cdpr/__init__.py`, stubs in `_cdpr.pyi`). Built by maturin
//! (`pip install ./crates/cdpr-py`).
//!
//! - [`core`]: every call into the cdpr library crates, plain Rust on Rust types (the
//!   one module to re-point when a library API moves);
//! - [`convert`]: numpy arrays and Python values in and out, with the shape and NaN
//!   checks (a clear `ValueError`, never a crash);
//! - [`errors`]: `cdpr.BadInput` (a `ValueError`) and `cdpr.NoSolution`;
//! - [`classes`]: `cdpr.Scene` and `cdpr.Robot`;
//! - [`functions`]: `tension`, the vectorised `static_feasibility`, `tensions`,
//!   `clearances`, `cable_clearances` (rayon, the GIL released), `workspace` (the
//!   workspace maps), `plan` and `run`.
//!
//! Units are the library's: m, rad, N, N·m, kg.
#![warn(missing_docs)]

pub mod classes;
pub mod convert;
pub mod core;
pub mod errors;
pub mod functions;

use pyo3::prelude::*;

/// The extension module `cdpr._cdpr`.
#[pymodule]
#[pyo3(name = "_cdpr")]
fn cdpr_extension(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("BadInput", py.get_type::<errors::BadInput>())?;
    m.add("NoSolution", py.get_type::<errors::NoSolution>())?;
    m.add_class::<classes::Scene>()?;
    m.add_class::<classes::Robot>()?;
    functions::register(m)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    /// The PyO3 layer names no cdpr library crate: every call goes through `core`, the
    /// one folder to re-point when a library API moves.
    #[test]
    fn only_core_calls_the_library_crates() {
        let src = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
        let mut offenders = Vec::new();
        for entry in std::fs::read_dir(&src).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "rs") {
                let text = std::fs::read_to_string(&path).unwrap();
                let crates = [
                    "model",
                    "tension",
                    "collide",
                    "plan",
                    "reconfig",
                    "workspace",
                ];
                if crates.iter().any(|c| text.contains(&format!("cdpr_{c}"))) {
                    offenders.push(path.display().to_string());
                }
            }
        }
        assert!(src.join("core/mod.rs").is_file());
        assert!(offenders.is_empty(), "outside src/core/: {offenders:?}");
    }
}
