//! Reach boxes: the lattice of candidate anchor positions over the box an anchor may move
//! in, shared by the cable-aware planner's checker and the reproduction's maps.

use cdpr_model::Aabb;
use nalgebra::Vector3;

/// The lattice of `grid` points per axis over the box `b`, m: on axis `k` the points
/// `min_k + (max_k − min_k)·j / (grid − 1)`, `j = 0 … grid − 1`, both faces included; a
/// flat axis (`min_k = max_k`), or `grid ≤ 1`, gives the one point `min_k`. In x-major
/// order (x outermost, z innermost), so at most `grid³` points.
///
/// # Example
/// ```
/// use cdpr_model::Aabb;
/// use cdpr_reconfig::reach::lattice;
/// use nalgebra::Vector3;
/// // S1's reach boxes are flat in z: a 3 × 3 lattice in the plane z = 0.
/// let b = Aabb::new(Vector3::zeros(), Vector3::new(1.0, 2.0, 0.0));
/// let points = lattice(&b, 3);
/// assert_eq!(points.len(), 9);
/// assert_eq!(points[0], Vector3::zeros());
/// assert_eq!(points[4], Vector3::new(0.5, 1.0, 0.0));
/// assert_eq!(points[8], Vector3::new(1.0, 2.0, 0.0));
/// assert_eq!(lattice(&b, 1), vec![Vector3::zeros()]);
/// ```
pub fn lattice(b: &Aabb, grid: usize) -> Vec<Vector3<f64>> {
    let grid = grid.max(1);
    let steps = |k: usize| if b.max[k] > b.min[k] { grid } else { 1 };
    let at = |k: usize, j: usize, n: usize| {
        if n == 1 {
            b.min[k]
        } else {
            b.min[k] + (b.max[k] - b.min[k]) * j as f64 / (n - 1) as f64
        }
    };
    let (nx, ny, nz) = (steps(0), steps(1), steps(2));
    let mut points = Vec::with_capacity(nx * ny * nz);
    for jx in 0..nx {
        for jy in 0..ny {
            for jz in 0..nz {
                points.push(Vector3::new(at(0, jx, nx), at(1, jy, ny), at(2, jz, nz)));
            }
        }
    }
    points
}
