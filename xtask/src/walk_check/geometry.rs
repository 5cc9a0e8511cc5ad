//! The re-check's geometry: vectors as arrays, `R = Rz(γ)·Ry(β)·Rx(α)`, the Euclidean
//! projections onto the obstacle shapes and the distances built on them.
//!
//! A `convex` obstacle (the hull of its points) is projected onto exactly by Wolfe's
//! nearest-point algorithm (P. Wolfe, "Finding the nearest point in a polytope", Math.
//! Programming 11, 1976, doi:10.1007/BF01580381) on the explicit point list: no hull is
//! built and no support mapping is used, so it shares nothing with the library's
//! quickhull-and-GJK path (parry) but the answer.

pub(super) type V3 = [f64; 3];

pub(super) fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
pub(super) fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
pub(super) fn scale(a: V3, s: f64) -> V3 {
    [a[0] * s, a[1] * s, a[2] * s]
}
pub(super) fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
pub(super) fn norm(a: V3) -> f64 {
    dot(a, a).sqrt()
}
pub(super) fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
pub(super) fn lerp(a: V3, b: V3, s: f64) -> V3 {
    add(a, scale(sub(b, a), s))
}

/// `R = Rz(γ)·Ry(β)·Rx(α)` as rows.
pub(super) fn rotation(e: V3) -> [V3; 3] {
    let (sa, ca) = e[0].sin_cos();
    let (sb, cb) = e[1].sin_cos();
    let (sg, cg) = e[2].sin_cos();
    [
        [cg * cb, cg * sb * sa - sg * ca, cg * sb * ca + sg * sa],
        [sg * cb, sg * sb * sa + cg * ca, sg * sb * ca - cg * sa],
        [-sb, cb * sa, cb * ca],
    ]
}
pub(super) fn apply(r: &[V3; 3], v: V3) -> V3 {
    [dot(r[0], v), dot(r[1], v), dot(r[2], v)]
}
pub(super) fn apply_t(r: &[V3; 3], v: V3) -> V3 {
    [
        r[0][0] * v[0] + r[1][0] * v[1] + r[2][0] * v[2],
        r[0][1] * v[0] + r[1][1] * v[1] + r[2][1] * v[2],
        r[0][2] * v[0] + r[1][2] * v[1] + r[2][2] * v[2],
    ]
}

/// A convex shape by its Euclidean projection.
#[derive(Debug, Clone)]
pub(super) enum Shape {
    /// Solid cylinder: axis `a → b`, radius.
    Cylinder(V3, V3, f64),
    /// Oriented box: centre, half extents, rotation.
    Cuboid(V3, V3, [V3; 3]),
    /// Ball: centre, radius.
    Ball(V3, f64),
    /// Capsule: axis `a → b`, radius.
    Capsule(V3, V3, f64),
    /// The convex hull of points.
    Hull(Vec<V3>),
}

impl Shape {
    /// The nearest point of the shape to `p` (`p` itself inside).
    pub(super) fn project(&self, p: V3) -> V3 {
        match self {
            Self::Cylinder(a, b, r) => {
                // A product of an interval (axial) and a disc (radial): clamp each.
                let axis = sub(*b, *a);
                let len = norm(axis);
                let u = scale(axis, 1.0 / len);
                let t = dot(sub(p, *a), u);
                let radial = sub(sub(p, *a), scale(u, t));
                let rl = norm(radial);
                let radial = if rl > *r {
                    scale(radial, r / rl)
                } else {
                    radial
                };
                add(add(*a, scale(u, t.clamp(0.0, len))), radial)
            }
            Self::Cuboid(c, h, rot) => {
                let q = apply_t(rot, sub(p, *c));
                let q = [
                    q[0].clamp(-h[0], h[0]),
                    q[1].clamp(-h[1], h[1]),
                    q[2].clamp(-h[2], h[2]),
                ];
                add(*c, apply(rot, q))
            }
            Self::Ball(c, r) => {
                let d = sub(p, *c);
                let l = norm(d);
                if l > *r { add(*c, scale(d, r / l)) } else { p }
            }
            Self::Capsule(a, b, r) => {
                let q = closest_on_segment(p, *a, *b);
                let d = sub(p, q);
                let l = norm(d);
                if l > *r { add(q, scale(d, r / l)) } else { p }
            }
            Self::Hull(points) => project_hull(points, p),
        }
    }

    pub(super) fn distance(&self, p: V3) -> f64 {
        norm(sub(p, self.project(p)))
    }
}

/// The nearest point of the convex hull of `points` to `p` (`p` to rounding inside), by Wolfe's
/// algorithm on `q_j = points_j − p`: the least-norm point `x` of the hull of the `q_j` is
/// kept as a convex combination of an affinely independent subset `S`; a major cycle adds
/// the point most opposed to `x` (least `x·q_j`) while it improves on `x·x` by more than
/// 1e-14 of the largest `‖q_j‖²`; minor cycles move `x` to the least-norm point of the
/// affine hull of `S` as far as the weights stay non-negative, dropping the point whose
/// weight reaches zero.
pub(super) fn project_hull(points: &[V3], p: V3) -> V3 {
    let q: Vec<V3> = points.iter().map(|v| sub(*v, p)).collect();
    let big = q.iter().map(|v| dot(*v, *v)).fold(0.0f64, f64::max);
    let Some(first) = (0..q.len()).min_by(|&a, &b| dot(q[a], q[a]).total_cmp(&dot(q[b], q[b])))
    else {
        return p;
    };
    let combine = |s: &[usize], w: &[f64]| {
        s.iter()
            .zip(w)
            .fold([0.0; 3], |x, (&j, &wj)| add(x, scale(q[j], wj)))
    };
    let (mut s, mut w) = (vec![first], vec![1.0]);
    let mut x = q[first];
    for _ in 0..1000 {
        let Some(j) = (0..q.len()).min_by(|&a, &b| dot(x, q[a]).total_cmp(&dot(x, q[b]))) else {
            break;
        };
        if dot(x, x) - dot(x, q[j]) <= 1e-14 * big || s.contains(&j) {
            break;
        }
        s.push(j);
        w.push(0.0);
        loop {
            let Some(v) = affine_least_norm(&q, &s) else {
                // Affinely dependent to rounding: keep the last hull point found.
                s.pop();
                w.pop();
                return add(p, x);
            };
            if v.iter().all(|&vi| vi > 0.0) {
                w = v;
                x = combine(&s, &w);
                break;
            }
            // Step towards the affine minimum until a weight reaches zero; drop it.
            let (mut theta, mut drop) = (1.0f64, 0);
            for (k, (&wk, &vk)) in w.iter().zip(&v).enumerate() {
                if vk <= 0.0 {
                    let t = wk / (wk - vk);
                    if t < theta {
                        (theta, drop) = (t, k);
                    }
                }
            }
            for (wk, vk) in w.iter_mut().zip(&v) {
                *wk = (1.0 - theta) * *wk + theta * vk;
            }
            w[drop] = 0.0;
            let mut k = 0;
            while k < s.len() {
                if w[k] <= 0.0 {
                    s.remove(k);
                    w.remove(k);
                } else {
                    k += 1;
                }
            }
            x = combine(&s, &w);
        }
    }
    add(p, x)
}

/// The weights `v` (summing to 1) of the least-norm point of the affine hull of
/// `{q_j : j ∈ s}`: `[QᵀQ 1; 1ᵀ 0]·[v; μ] = [0; 1]` by Gaussian elimination with partial
/// pivoting; `None` when singular.
fn affine_least_norm(q: &[V3], s: &[usize]) -> Option<Vec<f64>> {
    let n = s.len();
    let mut a: Vec<Vec<f64>> = (0..=n)
        .map(|r| {
            let mut row: Vec<f64> = (0..n)
                .map(|c| if r < n { dot(q[s[r]], q[s[c]]) } else { 1.0 })
                .collect();
            row.push(if r < n { 1.0 } else { 0.0 });
            row.push(if r < n { 0.0 } else { 1.0 });
            row
        })
        .collect();
    let size = n + 1;
    let norm_a = a.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    for col in 0..size {
        let piv = (col..size).max_by(|&x, &y| a[x][col].abs().total_cmp(&a[y][col].abs()))?;
        if a[piv][col].abs() <= 1e-13 * norm_a {
            return None;
        }
        a.swap(col, piv);
        let pivot = a[col].clone();
        for (r, row) in a.iter_mut().enumerate() {
            let f = row[col] / pivot[col];
            if r != col && f != 0.0 {
                for (x, p) in row.iter_mut().zip(&pivot).skip(col) {
                    *x -= f * p;
                }
            }
        }
    }
    Some((0..n).map(|r| a[r][size] / a[r][r]).collect())
}

pub(super) fn closest_on_segment(p: V3, a: V3, b: V3) -> V3 {
    let d = sub(b, a);
    let l2 = dot(d, d);
    let s = if l2 > 0.0 {
        (dot(sub(p, a), d) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    lerp(a, b, s)
}

/// The least of a convex `f` over `[0, 1]`: golden-section search to 1e-12, ends included.
pub(super) fn golden_min(f: impl Fn(f64) -> f64) -> f64 {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    let (mut x1, mut x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
    let (mut f1, mut f2) = (f(x1), f(x2));
    while hi - lo > 1e-12 {
        if f1 <= f2 {
            hi = x2;
            (x2, f2) = (x1, f1);
            x1 = hi - g * (hi - lo);
            f1 = f(x1);
        } else {
            lo = x1;
            (x1, f1) = (x2, f2);
            x2 = lo + g * (hi - lo);
            f2 = f(x2);
        }
    }
    f(0.0).min(f(1.0)).min(f1).min(f2)
}

/// The distance from the segment `p q` to `shape` (convex along the segment).
pub(super) fn segment_distance(p: V3, q: V3, shape: &Shape) -> f64 {
    golden_min(|s| shape.distance(lerp(p, q, s)))
}

/// The distance between the segments `p q` and `a b`: the distance to a segment is
/// convex along the other.
pub(super) fn segment_segment(p: V3, q: V3, a: V3, b: V3) -> f64 {
    golden_min(|s| {
        let x = lerp(p, q, s);
        norm(sub(x, closest_on_segment(x, a, b)))
    })
}

/// The distance between the box (centre, half extents, rotation) and `shape`, by
/// alternating projections (converging to a closest pair of two disjoint convex sets,
/// and from above: every iterate's distance is at least the true one).
pub(super) fn box_distance(c: V3, h: V3, rot: &[V3; 3], shape: &Shape) -> f64 {
    let platform = Shape::Cuboid(c, h, *rot);
    let mut x = c;
    let mut best = f64::INFINITY;
    for _ in 0..20_000 {
        let y = shape.project(x);
        let x1 = platform.project(y);
        let d = norm(sub(x1, y));
        let moved = norm(sub(x1, x));
        best = best.min(d);
        x = x1;
        if moved < 1e-14 {
            break;
        }
    }
    best
}

/// The length of the segment `p q` (world) inside the box shrunk by 1e-9 m (a cable tied
/// to a corner touches the box there).
pub(super) fn length_inside(p: V3, q: V3, c: V3, h: V3, rot: &[V3; 3]) -> f64 {
    let (a, b) = (apply_t(rot, sub(p, c)), apply_t(rot, sub(q, c)));
    let d = sub(b, a);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for k in 0..3 {
        let (lo, hi) = (-h[k] + 1e-9, h[k] - 1e-9);
        if d[k] == 0.0 {
            if a[k] <= lo || a[k] >= hi {
                return 0.0;
            }
        } else {
            let (u, v) = ((lo - a[k]) / d[k], (hi - a[k]) / d[k]);
            t0 = t0.max(u.min(v));
            t1 = t1.min(u.max(v));
        }
    }
    if t1 > t0 { (t1 - t0) * norm(d) } else { 0.0 }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_hull_of_a_cube_projects_as_the_box_does() {
        // The eight corners of [−1, 1]³ and points inside, against the box's clamp.
        let mut points: Vec<V3> = (0..8)
            .map(|k| [0, 1, 2].map(|a| if k >> a & 1 == 1 { 1.0 } else { -1.0 }))
            .collect();
        points.extend([[0.0; 3], [0.5, -0.2, 0.9], [-0.99, 0.99, 0.0]]);
        let hull = Shape::Hull(points);
        let cube = Shape::Cuboid([0.0; 3], [1.0; 3], rotation([0.0; 3]));
        // A fixed linear congruential sequence: faces, edges, corners and the inside.
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 6.0 - 3.0
        };
        for _ in 0..2000 {
            let p = [next(), next(), next()];
            let (a, b) = (hull.project(p), cube.project(p));
            assert!(norm(sub(a, b)) < 1e-12, "{p:?}: {a:?} vs {b:?}");
        }
    }

    #[test]
    fn a_tetrahedron_is_reached_at_its_face_edge_and_vertex() {
        let hull = Shape::Hull(vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ]);
        // Off the slanted face's centre, below an edge of the base, beyond the origin.
        let face = hull.project([1.0, 1.0, 1.0]);
        assert!(norm(sub(face, [1.0 / 3.0; 3])) < 1e-14, "{face:?}");
        let d = hull.distance([0.5, 0.5, -1.0]);
        assert!((d - 1.0).abs() < 1e-14, "{d}");
        assert!((hull.distance([-1.0, -1.0, -1.0]) - 3f64.sqrt()).abs() < 1e-14);
        // Inside: zero to rounding (the weights of four vertices).
        assert!(hull.distance([0.1, 0.2, 0.3]) < 1e-15);
        // A segment passing over the slanted face, parallel to it at 0.5 m.
        let n = 1.0 / 3f64.sqrt();
        let (p, q) = (
            add([0.5, 0.5, 0.0], scale([n; 3], 0.5)),
            add([0.0, 0.5, 0.5], scale([n; 3], 0.5)),
        );
        let d = segment_distance(p, q, &hull);
        assert!((d - 0.5).abs() < 1e-9, "{d}");
    }

    #[test]
    fn the_distances_are_right_on_known_cases() {
        let cyl = Shape::Cylinder([0.0; 3], [1.0, 0.0, 0.0], 0.25);
        // Beside the side, beyond a cap, off a rim.
        assert!((cyl.distance([0.5, 1.0, 0.0]) - 0.75).abs() < 1e-12);
        assert!((cyl.distance([-2.0, 0.1, 0.0]) - 2.0).abs() < 1e-12);
        assert!((cyl.distance([2.0, 0.0, 1.25]) - 2f64.sqrt()).abs() < 1e-12);
        // A segment passing over it, and a box under it.
        let d = segment_distance([-1.0, 0.0, 1.0], [2.0, 0.0, 1.0], &cyl);
        assert!((d - 0.75).abs() < 1e-9, "{d}");
        let r = rotation([0.0; 3]);
        let d = box_distance([0.5, 0.0, -0.5], [0.1, 0.1, 0.05], &r, &cyl);
        assert!((d - 0.2).abs() < 1e-12, "{d}");
        // A box turned 45° about z, corner towards a ball.
        let r = rotation([0.0, 0.0, std::f64::consts::FRAC_PI_4]);
        let d = box_distance(
            [0.0; 3],
            [0.1, 0.1, 0.1],
            &r,
            &Shape::Ball([1.0, 0.0, 0.0], 0.5),
        );
        assert!((d - (0.5 - 0.1 * 2f64.sqrt())).abs() < 1e-9, "{d}");
        // Skew segments one apart, and a cable through a box's middle.
        assert!(
            (segment_segment(
                [-1.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [0.0, -1.0, 1.0],
                [0.0, 1.0, 1.0]
            ) - 1.0)
                .abs()
                < 1e-9
        );
        let inside = length_inside(
            [-1.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0; 3],
            [0.1; 3],
            &rotation([0.0; 3]),
        );
        assert!((inside - 0.2).abs() < 1e-8);
    }
}
