//! Number helpers for the hot loops of the solvers.

/// `max(a, b)` for numbers known not to be NaN: a compare and a select, without the
/// NaN handling of `f64::max` that serialises hot loops.
#[inline(always)]
pub(crate) fn fmax(a: f64, b: f64) -> f64 {
    if b > a { b } else { a }
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn fmax_is_the_larger_either_way_round() {
        assert_eq!(fmax(1.0, 2.0), 2.0);
        assert_eq!(fmax(2.0, 1.0), 2.0);
        assert_eq!(fmax(-0.5, -3.0), -0.5);
    }
}
