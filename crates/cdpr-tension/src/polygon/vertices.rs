//! A polygon's vertex list on the stack: the working buffers of [`clip`](super::clip)
//! and of the allocation-free centroid ([`crate::centroid_tensions_at_pose`]).

/// Vertices that fit in the stack buffer: a convex polygon cut from a robot's `2m`
/// half-planes and the start's four has at most `2m + 4` of them, 20 for the at most 8
/// cables of a redundancy-2 robot (6-DOF with 8 cables, 3-DOF with 5).
pub(crate) const STACK_VERTICES: usize = 24;

/// Up to `CAP` vertices `[λ₁, λ₂]` on the stack; beyond that all of them move to the heap
/// (half-planes given by hand may be many), so that none is lost.
pub(crate) struct Vertices<const CAP: usize> {
    stack: [[f64; 2]; CAP],
    len: usize,
    heap: Vec<[f64; 2]>,
}

impl<const CAP: usize> Vertices<CAP> {
    /// An empty list.
    #[inline(always)]
    pub(crate) fn new() -> Self {
        Self {
            stack: [[0.0; 2]; CAP],
            len: 0,
            heap: Vec::new(),
        }
    }

    /// Empties the list (the heap keeps its capacity).
    #[inline(always)]
    pub(crate) fn clear(&mut self) {
        self.len = 0;
    }

    /// Appends `p`.
    #[inline(always)]
    pub(crate) fn push(&mut self, p: [f64; 2]) {
        if self.len < CAP {
            self.stack[self.len] = p;
        } else {
            if self.len == CAP {
                self.heap.clear();
                self.heap.extend_from_slice(&self.stack);
            }
            self.heap.push(p);
        }
        self.len += 1;
    }

    /// The vertices, in the order pushed.
    #[inline(always)]
    pub(crate) fn as_slice(&self) -> &[[f64; 2]] {
        if self.len <= CAP {
            &self.stack[..self.len]
        } else {
            &self.heap
        }
    }

    /// The vertices, mutable.
    #[inline(always)]
    pub(crate) fn as_mut_slice(&mut self) -> &mut [[f64; 2]] {
        if self.len <= CAP {
            &mut self.stack[..self.len]
        } else {
            &mut self.heap
        }
    }
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn a_full_stack_moves_to_the_heap_in_order_and_clear_starts_over() {
        let mut v = Vertices::<2>::new();
        for k in 0..5 {
            v.push([k as f64, 0.0]);
        }
        let xs: Vec<f64> = v.as_slice().iter().map(|p| p[0]).collect();
        assert_eq!(xs, [0.0, 1.0, 2.0, 3.0, 4.0]);
        v.as_mut_slice()[4][1] = 7.0;
        assert_eq!(v.as_slice()[4], [4.0, 7.0]);
        v.clear();
        assert!(v.as_slice().is_empty());
        for k in 0..3 {
            v.push([0.0, k as f64]);
        }
        assert_eq!(v.as_slice(), &[[0.0, 0.0], [0.0, 1.0], [0.0, 2.0]]);
    }
}
