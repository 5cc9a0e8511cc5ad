//! Nearest-neighbour and radius queries over the tree's nodes: a forest of balanced
//! k-d trees under Bentley and Saxe's logarithmic method, so that insertion stays cheap
//! (amortised `O(log² n)`) while queries stay sub-linear (`O(log² n)` expected).
//!
//! Each tree holds a power-of-two number of points; inserting a point makes a tree of one
//! and merges trees of equal size, as a binary counter carries. A tree is built once by
//! median splits along its widest axis, so points that share a coordinate (an RRT\*-APF
//! branch climbing straight toward the goal has constant `x` and `y`) cause no trouble —
//! the reason this is not kiddo, whose buckets overflow when more than their capacity of
//! points share one coordinate on the split axis.
//!
//! Every answer is deterministic: ties in distance go to the smaller index.

use nalgebra::Vector3;

/// One balanced tree: `order[lo..hi]` is a subtree whose root is `order[(lo + hi) / 2]`,
/// split along `axis[(lo + hi) / 2]`.
#[derive(Debug, Clone)]
struct Tree {
    order: Vec<u32>,
    axis: Vec<u8>,
    /// The bounding box of the tree's points, `[lo, hi]`.
    bounds: [[f64; 3]; 2],
}

/// Points in R³ indexed for nearest and radius queries; the index of a point is its
/// insertion rank (0, 1, 2, …).
///
/// # Example
/// ```
/// use cdpr_plan::NearestIndex;
/// use nalgebra::Vector3;
/// let mut index = NearestIndex::new();
/// for i in 0..100 {
///     index.insert(Vector3::new(f64::from(i) * 0.01, 0.0, 0.0));
/// }
/// assert_eq!(index.nearest(&Vector3::new(0.504, 1.0, 0.0)), Some(50));
/// assert_eq!(index.within(&Vector3::new(0.5, 0.0, 0.0), 0.015), vec![49, 50, 51]);
/// ```
#[derive(Debug, Clone)]
pub struct NearestIndex {
    points: Vec<[f64; 3]>,
    trees: Vec<Tree>,
    /// The bounding box of all points, `[lo, hi]`.
    bounds: [[f64; 3]; 2],
}

impl Default for NearestIndex {
    fn default() -> Self {
        Self {
            points: Vec::new(),
            trees: Vec::new(),
            bounds: EMPTY_BOUNDS,
        }
    }
}

const EMPTY_BOUNDS: [[f64; 3]; 2] = [[f64::INFINITY; 3], [f64::NEG_INFINITY; 3]];

fn grow(bounds: &mut [[f64; 3]; 2], p: &[f64; 3]) {
    for k in 0..3 {
        bounds[0][k] = bounds[0][k].min(p[k]);
        bounds[1][k] = bounds[1][k].max(p[k]);
    }
}

/// The squared offsets of `q` from the box `bounds` along each axis (0 where `q` is within
/// the box's range): each is at most the squared coordinate difference of any point in
/// the box (rounding is monotone), so their sum in `x, y, z` order — the order
/// [`NearestIndex::dist2`] sums in — is no more than any of their computed distances.
fn box_offsets(bounds: &[[f64; 3]; 2], q: &[f64; 3]) -> [f64; 3] {
    let mut off = [0.0; 3];
    for k in 0..3 {
        let e = (bounds[0][k] - q[k]).max(q[k] - bounds[1][k]).max(0.0);
        off[k] = e * e;
    }
    off
}

/// The squared distance from `q` to the box `bounds`: no point in it is nearer.
fn box_dist2(bounds: &[[f64; 3]; 2], q: &[f64; 3]) -> f64 {
    let off = box_offsets(bounds, q);
    off[0] + off[1] + off[2]
}

/// The squared distance from `q` to the farthest corner of `bounds`: no point in the box
/// is farther (each coordinate's offset is at most the corner's, and rounding is monotone).
fn box_far2(bounds: &[[f64; 3]; 2], q: &[f64; 3]) -> f64 {
    let mut d = 0.0;
    for k in 0..3 {
        let e = (bounds[0][k] - q[k]).abs().max((q[k] - bounds[1][k]).abs());
        d += e * e;
    }
    d
}

impl NearestIndex {
    /// An empty index.
    pub fn new() -> Self {
        Self::default()
    }

    /// The number of points.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether there is none.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Adds `p` with index `self.len()`.
    pub fn insert(&mut self, p: Vector3<f64>) {
        let id = self.points.len() as u32;
        let q = [p.x, p.y, p.z];
        grow(&mut self.bounds, &q);
        self.points.push(q);
        let mut ids = vec![id];
        while self
            .trees
            .last()
            .is_some_and(|t| t.order.len() == ids.len())
        {
            if let Some(t) = self.trees.pop() {
                ids.extend_from_slice(&t.order);
            }
        }
        let tree = self.build(ids);
        self.trees.push(tree);
    }

    fn build(&self, mut order: Vec<u32>) -> Tree {
        let mut axis = vec![0u8; order.len()];
        let mut bounds = EMPTY_BOUNDS;
        for &i in &order {
            grow(&mut bounds, &self.points[i as usize]);
        }
        self.build_range(&mut order, &mut axis, 0);
        Tree {
            order,
            axis,
            bounds,
        }
    }

    fn build_range(&self, order: &mut [u32], axis: &mut [u8], _depth: usize) {
        let n = order.len();
        if n <= 1 {
            return;
        }
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for &i in order.iter() {
            let p = &self.points[i as usize];
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let mut a = 0;
        for k in 1..3 {
            if hi[k] - lo[k] > hi[a] - lo[a] {
                a = k;
            }
        }
        let mid = n / 2;
        let pts = &self.points;
        order.select_nth_unstable_by(mid, |&x, &y| {
            pts[x as usize][a]
                .total_cmp(&pts[y as usize][a])
                .then(x.cmp(&y))
        });
        axis[mid] = a as u8;
        let (left, right) = order.split_at_mut(mid);
        let (al, ar) = axis.split_at_mut(mid);
        self.build_range(left, al, _depth + 1);
        self.build_range(&mut right[1..], &mut ar[1..], _depth + 1);
    }

    fn dist2(&self, i: u32, q: &[f64; 3]) -> f64 {
        let p = &self.points[i as usize];
        let (dx, dy, dz) = (p[0] - q[0], p[1] - q[1], p[2] - q[2]);
        dx * dx + dy * dy + dz * dz
    }

    /// The index of the point nearest to `q` (Euclidean; ties to the smaller index), or
    /// `None` when empty.
    pub fn nearest(&self, q: &Vector3<f64>) -> Option<usize> {
        let q = [q.x, q.y, q.z];
        let mut best = (f64::INFINITY, u32::MAX);
        for t in &self.trees {
            // A tree whose box is farther than the best cannot hold a nearer point, nor
            // one as near (its box distance would equal the best's, which is not skipped).
            let off = box_offsets(&t.bounds, &q);
            if off[0] + off[1] + off[2] <= best.0 {
                self.nearest_in(t, 0, t.order.len(), &q, off, &mut best);
            }
        }
        (best.1 != u32::MAX).then_some(best.1 as usize)
    }

    /// The search of `order[lo..hi]` given `off`, lower bounds on the squared offsets of
    /// `q` from the subtree's cell along each axis (zero where unknown), whose sum bounds
    /// the squared distance to any of its points (Arya and Mount's incremental
    /// distance): a far child is searched only when its bound is within the best.
    fn nearest_in(
        &self,
        t: &Tree,
        lo: usize,
        hi: usize,
        q: &[f64; 3],
        mut off: [f64; 3],
        best: &mut (f64, u32),
    ) {
        if lo >= hi {
            return;
        }
        let mid = lo + (hi - lo) / 2;
        let i = t.order[mid];
        let d = self.dist2(i, q);
        if d < best.0 || (d == best.0 && i < best.1) {
            *best = (d, i);
        }
        if hi - lo == 1 {
            return;
        }
        let a = t.axis[mid] as usize;
        let diff = q[a] - self.points[i as usize][a];
        let (first, second) = if diff < 0.0 {
            ((lo, mid), (mid + 1, hi))
        } else {
            ((mid + 1, hi), (lo, mid))
        };
        self.nearest_in(t, first.0, first.1, q, off, best);
        // The far cell lies beyond the split plane: along `a`, q is at least |diff| from
        // it; the other axes' offsets are the parent's. Summed afresh in the order
        // `dist2` sums (x, y, z): each term is at most a far point's (rounding is
        // monotone), so `far` never exceeds a far point's computed distance and the
        // pruning loses no point, not even a tie.
        off[a] = diff * diff;
        let far = off[0] + off[1] + off[2];
        if far <= best.0 {
            self.nearest_in(t, second.0, second.1, q, off, best);
        }
    }

    /// The indices of every point within `radius` of `q` (`‖p − q‖ ≤ radius`), in
    /// increasing order.
    pub fn within(&self, q: &Vector3<f64>, radius: f64) -> Vec<usize> {
        let q = [q.x, q.y, q.z];
        let r2 = radius * radius;
        // The ball holds every point (a young tree under RRT*'s radius): all, in order.
        if box_far2(&self.bounds, &q) <= r2 {
            return (0..self.points.len()).collect();
        }
        let mut out = Vec::new();
        for t in &self.trees {
            if box_dist2(&t.bounds, &q) <= r2 {
                self.within_in(t, 0, t.order.len(), &q, r2, &mut out);
            }
        }
        out.sort_unstable();
        out
    }

    fn within_in(
        &self,
        t: &Tree,
        lo: usize,
        hi: usize,
        q: &[f64; 3],
        r2: f64,
        out: &mut Vec<usize>,
    ) {
        if lo >= hi {
            return;
        }
        let mid = lo + (hi - lo) / 2;
        let i = t.order[mid];
        if self.dist2(i, q) <= r2 {
            out.push(i as usize);
        }
        if hi - lo == 1 {
            return;
        }
        let a = t.axis[mid] as usize;
        let diff = q[a] - self.points[i as usize][a];
        if diff <= 0.0 || diff * diff <= r2 {
            self.within_in(t, lo, mid, q, r2, out);
        }
        if diff >= 0.0 || diff * diff <= r2 {
            self.within_in(t, mid + 1, hi, q, r2, out);
        }
    }
}

#[cfg(test)]
mod test {
    use super::*;
    use proptest::prelude::*;

    fn brute_nearest(pts: &[Vector3<f64>], q: &Vector3<f64>) -> usize {
        let mut best = (f64::INFINITY, 0);
        for (i, p) in pts.iter().enumerate() {
            let d = (p - q).norm_squared();
            if d < best.0 {
                best = (d, i);
            }
        }
        best.1
    }

    #[test]
    fn many_points_sharing_two_coordinates_do_not_overflow() {
        // A straight APF branch: x and y constant.
        let mut index = NearestIndex::new();
        for i in 0..1000 {
            index.insert(Vector3::new(1.0, 0.75, 0.15 + f64::from(i) * 0.001));
        }
        assert_eq!(index.nearest(&Vector3::new(1.0, 0.75, 0.6501)), Some(500));
        assert_eq!(index.within(&Vector3::new(1.0, 0.75, 0.5), 0.0015).len(), 3);
    }

    proptest! {
        #[test]
        fn queries_match_brute_force(
            pts in prop::collection::vec((0.0..1.0f64, 0.0..1.0f64, 0.0..1.0f64), 1..200),
            q in (0.0..1.0f64, 0.0..1.0f64, 0.0..1.0f64),
            r in 0.0..0.5f64,
        ) {
            let pts: Vec<_> = pts.into_iter().map(|(x, y, z)| Vector3::new(x, y, z)).collect();
            let q = Vector3::new(q.0, q.1, q.2);
            let mut index = NearestIndex::new();
            for p in &pts {
                index.insert(*p);
            }
            // The very node, ties to the smaller index (the pruning loses no tie).
            prop_assert_eq!(index.nearest(&q), Some(brute_nearest(&pts, &q)));
            let expect: Vec<usize> = (0..pts.len()).filter(|&i| (pts[i] - q).norm_squared() <= r * r).collect();
            prop_assert_eq!(index.within(&q, r), expect);
            // A radius about the whole cloud: every point, in order.
            prop_assert_eq!(index.within(&q, 2.0), (0..pts.len()).collect::<Vec<_>>());
        }

        #[test]
        fn lattice_ties_go_to_the_smaller_index(
            cells in prop::collection::vec((0..5u8, 0..5u8, 0..5u8), 1..150),
            q in (0..9u8, 0..9u8, 0..9u8),
            r in 0..6u8,
        ) {
            // Points on a 0.25 m lattice, repeated and in any order; queries on the
            // half-lattice: many exact ties in distance, on the split planes too.
            let pts: Vec<_> = cells
                .into_iter()
                .map(|(x, y, z)| Vector3::new(f64::from(x), f64::from(y), f64::from(z)) * 0.25)
                .collect();
            let q = Vector3::new(f64::from(q.0), f64::from(q.1), f64::from(q.2)) * 0.125;
            let r = f64::from(r) * 0.125;
            let mut index = NearestIndex::new();
            for p in &pts {
                index.insert(*p);
            }
            prop_assert_eq!(index.nearest(&q), Some(brute_nearest(&pts, &q)));
            let expect: Vec<usize> = (0..pts.len()).filter(|&i| (pts[i] - q).norm_squared() <= r * r).collect();
            prop_assert_eq!(index.within(&q, r), expect);
        }
    }
}
