//! The integration tests of `cdpr-collide`, one binary: each module is a former
//! `tests/*.rs` file (docs/ARCHITECTURE.md, "Testing": one test binary per crate links
//! the workspace once instead of once per file).

mod analytic;
mod box_center;
mod oriented;
mod prism;
mod properties;
