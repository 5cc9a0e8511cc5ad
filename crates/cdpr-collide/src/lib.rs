//! # cdpr-collide
//!
//! Signed distances for cable-driven parallel robots (work in progress).
#![warn(missing_docs)]
