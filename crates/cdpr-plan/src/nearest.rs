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
/// split along `axis[(lo + hi) / 2]`, its points inside `bounds[(lo + hi) / 2]`.
#[derive(Debug, Clone)]
struct Tree {
    order: Vec<u32>,
    axis: Vec<u8>,
    /// The bounding box `[lo, hi]` of each subtree's points, at its root's place.
    bounds: Vec<[[f64; 3]; 2]>,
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

/// The squared distance from `q` to the box `bounds` (0 inside), summed in `x, y, z`
/// order as [`NearestIndex::dist2`] sums: each axis's term is at most the squared
/// coordinate difference of any point in the box (rounding is monotone), so no point in
/// it has a smaller computed distance.
fn box_dist2(bounds: &[[f64; 3]; 2], q: &[f64; 3]) -> f64 {
    let mut d = 0.0;
    for k in 0..3 {
        let e = (bounds[0][k] - q[k]).max(q[k] - bounds[1][k]).max(0.0);
        d += e * e;
    }
    d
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
        let mut bounds = vec![EMPTY_BOUNDS; order.len()];
        self.build_range(&mut order, &mut axis, &mut bounds);
        Tree {
            order,
            axis,
            bounds,
        }
    }

    fn build_range(&self, order: &mut [u32], axis: &mut [u8], bounds: &mut [[[f64; 3]; 2]]) {
        let n = order.len();
        if n == 0 {
            return;
        }
        let mut b = EMPTY_BOUNDS;
        for &i in order.iter() {
            grow(&mut b, &self.points[i as usize]);
        }
        if n == 1 {
            bounds[0] = b;
            return;
        }
        let [lo, hi] = b;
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
        bounds[mid] = b;
        let (left, right) = order.split_at_mut(mid);
        let (al, ar) = axis.split_at_mut(mid);
        let (bl, br) = bounds.split_at_mut(mid);
        self.build_range(left, al, bl);
        self.build_range(&mut right[1..], &mut ar[1..], &mut br[1..]);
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
            self.nearest_in(t, 0, t.order.len(), &q, &mut best);
        }
        (best.1 != u32::MAX).then_some(best.1 as usize)
    }

    /// The search of the subtree `order[lo..hi]`: skipped when its bounding box is
    /// farther than the best (then every point in it is: not even a tie is lost), else
    /// its root, then the child on `q`'s side of the split first.
    fn nearest_in(&self, t: &Tree, lo: usize, hi: usize, q: &[f64; 3], best: &mut (f64, u32)) {
        if lo >= hi {
            return;
        }
        let mid = lo + (hi - lo) / 2;
        if box_dist2(&t.bounds[mid], q) > best.0 {
            return;
        }
        let i = t.order[mid];
        let d = self.dist2(i, q);
        if d < best.0 || (d == best.0 && i < best.1) {
            *best = (d, i);
        }
        if hi - lo == 1 {
            return;
        }
        let a = t.axis[mid] as usize;
        if q[a] < self.points[i as usize][a] {
            self.nearest_in(t, lo, mid, q, best);
            self.nearest_in(t, mid + 1, hi, q, best);
        } else {
            self.nearest_in(t, mid + 1, hi, q, best);
            self.nearest_in(t, lo, mid, q, best);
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
            self.within_in(t, 0, t.order.len(), &q, r2, &mut out);
        }
        out.sort_unstable();
        out
    }

    /// The subtree `order[lo..hi]`'s points within `√r2` of `q`: none when its bounding
    /// box is farther, all when its farthest corner is within.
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
        let b = &t.bounds[mid];
        if box_dist2(b, q) > r2 {
            return;
        }
        if box_far2(b, q) <= r2 {
            out.extend(t.order[lo..hi].iter().map(|&i| i as usize));
            return;
        }
        let i = t.order[mid];
        if self.dist2(i, q) <= r2 {
            out.push(i as usize);
        }
        self.within_in(t, lo, mid, q, r2, out);
        self.within_in(t, mid + 1, hi, q, r2, out);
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
