//! The integration tests of `cdpr-import`, one binary: each module is a former
//! `tests/*.rs` file (docs/ARCHITECTURE.md, "Testing": one test binary per crate links
//! the workspace once instead of once per file).

mod common;
mod errors;
mod inertia;
mod models;
mod transform;
