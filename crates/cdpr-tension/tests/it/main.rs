//! The integration tests of `cdpr-tension`, one binary: each module is a former
//! `tests/*.rs` file (docs/ARCHITECTURE.md, "Testing": one test binary per crate links
//! the workspace once instead of once per file).

mod common;
mod properties;
mod s2;
