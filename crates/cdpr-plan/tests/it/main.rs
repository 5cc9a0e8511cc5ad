//! The integration tests of `cdpr-plan`, one binary: each module is a former
//! `tests/*.rs` file (docs/ARCHITECTURE.md, "Testing": one test binary per crate links
//! the workspace once instead of once per file).

mod class_choice;
mod exact_clearance;
mod motion_certificate;
mod near_memo;
mod plan;
mod rrt_connect;
mod scaled_defaults;
mod success;
mod taut;
