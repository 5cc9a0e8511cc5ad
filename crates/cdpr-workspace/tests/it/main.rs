//! The integration tests of `cdpr-workspace`, one binary: each module is a former
//! `tests/*.rs` file (docs/ARCHITECTURE.md, "Testing": one test binary per crate links
//! the workspace once instead of once per file).

mod common;
mod exact_margin;
mod independent_lp;
mod input_checks;
mod interference_brute;
mod no_allocation;
mod orientation_maps;
mod ray_volume;
mod reconfigurable;
mod stiffness_eigen;

/// Counts the allocator calls (allocations, reallocations, frees) made on each thread
/// inside [`allocator_calls`] ([`no_allocation`]'s tests); a pass-through elsewhere.
#[global_allocator]
static ALLOCATOR: assert_no_alloc::AllocDisabler = assert_no_alloc::AllocDisabler;

/// The allocator calls `f` makes on this thread (others' calls do not count, so tests
/// running beside it cannot disturb the count).
pub fn allocator_calls(f: impl FnOnce()) -> u32 {
    assert_no_alloc::reset_violation_count();
    assert_no_alloc::assert_no_alloc(f);
    assert_no_alloc::violation_count()
}
