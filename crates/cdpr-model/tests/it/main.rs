//! The integration tests of `cdpr-model`, one binary: each module is a former
//! `tests/*.rs` file (docs/ARCHITECTURE.md, "Testing": one test binary per crate links
//! the workspace once instead of once per file).

mod cable_model;
mod external_at_rest;
mod forward;
mod inertia;
mod k2_ignores_tensions;
mod motion_state;
mod properties;
mod scene_files;
mod wrench_matrix_direct;
