//! The integration tests of `cdpr-scene`, one binary: each module is a former
//! `tests/*.rs` file (docs/ARCHITECTURE.md, "Testing": one test binary per crate links
//! the workspace once instead of once per file).

mod scene_files;
mod schema;
