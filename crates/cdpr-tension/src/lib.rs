//! Tension distribution of cable-driven parallel robots (SPEC §2).
#![warn(missing_docs)]
