//! Scratch for the small dense kernels (the null space's QR, the QP, the feasibility
//! query): on the stack when it fits, so the common robots (up to a dozen cables)
//! allocate nothing, and on the heap otherwise.

/// Up to `N` values of `T` on the stack, more on the heap. Each kernel takes one buffer
/// from it (one call of [`Scratch::slice`]), so the stack array is filled once, when it
/// is made.
pub(crate) struct Scratch<T: Copy, const N: usize> {
    fill: T,
    stack: [T; N],
    heap: Vec<T>,
}

impl<T: Copy, const N: usize> Scratch<T, N> {
    /// Scratch whose every value is `fill` (inlined, so that a constant `fill` such as
    /// `0.0` becomes one block fill of the stack array).
    #[inline(always)]
    pub(crate) fn new(fill: T) -> Self {
        Self {
            fill,
            stack: [fill; N],
            heap: Vec::new(),
        }
    }

    /// `len` values `fill` to work in: the stack's first `len` when `len ≤ N`, else the
    /// heap.
    #[inline(always)]
    pub(crate) fn slice(&mut self, len: usize) -> &mut [T] {
        if len <= N {
            &mut self.stack[..len]
        } else {
            self.heap = vec![self.fill; len];
            &mut self.heap
        }
    }
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn stack_and_heap_buffers_are_filled_and_sized() {
        let mut small = Scratch::<f64, 4>::new(0.0);
        assert_eq!(small.slice(3), &[0.0; 3]);
        let mut large = Scratch::<usize, 4>::new(7);
        let big = large.slice(9);
        assert_eq!(big, &[7; 9]);
        let mut rows = Scratch::<[f64; 2], 4>::new([1.0, 2.0]);
        assert_eq!(rows.slice(5), &[[1.0, 2.0]; 5]);
    }
}
