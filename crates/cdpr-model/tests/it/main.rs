//! The integration tests of `cdpr-model`, one binary: each module is a former
//! `tests/*.rs` file (docs/ARCHITECTURE.md, "Testing": one test binary per crate links
//! the workspace once instead of once per file).

mod cable_model;
mod forward;
mod k2_ignores_tensions;
mod properties;
mod scene_files;
mod wrench_matrix_direct;
