//! The integration tests of `cdpr-workspace`, one binary: each module is a former
//! `tests/*.rs` file (docs/ARCHITECTURE.md, "Testing": one test binary per crate links
//! the workspace once instead of once per file).

mod common;
mod exact_margin;
mod independent_lp;
mod input_checks;
mod interference_brute;
mod orientation_maps;
mod ray_volume;
mod reconfigurable;
mod stiffness_eigen;
