//! The integration tests of `cdpr-reconfig`, one binary: each module is a former
//! `tests/*.rs` file (docs/ARCHITECTURE.md, "Testing": one test binary per crate links
//! the workspace once instead of once per file).

mod budget;
mod cable_aware;
mod certify;
mod pruning;
mod pso;
mod walk;
