//! The integration tests of `cdpr-cli`, one binary: each module is a former
//! `tests/*.rs` file (docs/ARCHITECTURE.md, "Testing": one test binary per crate links
//! the workspace once instead of once per file).

mod check_workspace;
mod clearance;
mod cli;
mod common;
mod determinism;
mod import;
mod new_user;
mod plan;
mod plan_cables;
mod plan_rrt_connect;
mod robustness;
mod run;
mod run_margins;
mod tension;
mod view;
mod workspace_cli;
mod workspace_reconfigurable;
