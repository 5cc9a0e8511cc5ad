//! Zeroed `f64` scratch for the small dense kernels (the null space's QR, the QP, the
//! feasibility query): on the stack when it fits, so the common robots (up to a dozen
//! cables) allocate nothing, and on the heap otherwise.

/// Up to `N` values on the stack, more on the heap. Each kernel takes one buffer from
/// it (one call of [`Scratch::zeros`]), so the stack array is zeroed once, when it is made.
pub(crate) struct Scratch<const N: usize> {
    stack: [f64; N],
    heap: Vec<f64>,
}

impl<const N: usize> Scratch<N> {
    /// Zeroed scratch.
    pub(crate) fn new() -> Self {
        Self {
            stack: [0.0; N],
            heap: Vec::new(),
        }
    }

    /// `len` zeros to work in: the stack's first `len` when `len ≤ N`, else the heap.
    pub(crate) fn zeros(&mut self, len: usize) -> &mut [f64] {
        if len <= N {
            &mut self.stack[..len]
        } else {
            self.heap = vec![0.0; len];
            &mut self.heap
        }
    }
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn stack_and_heap_buffers_are_zeroed_and_sized() {
        let mut small = Scratch::<4>::new();
        assert_eq!(small.zeros(3), &[0.0; 3]);
        let mut large = Scratch::<4>::new();
        let big = large.zeros(9);
        assert_eq!(big, &[0.0; 9]);
        assert_eq!(big.len(), 9);
    }
}
