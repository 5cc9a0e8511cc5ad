//! The re-check's statics: `J` and `w` at a pose from the scene's JSON, and whether
//! tensions within the bounds balance them.

use super::geometry::{V3, add, apply, cross, norm, scale, sub};
use super::{num, vec3};
use serde_json::Value;

/// Whether tensions `t_min ≤ t ≤ t_max` with `J·t + w = 0` exist (`J` as rows): `t = t_p +
/// N·λ` from a reduced row echelon form, then a vertex of the polytope in `λ` (it is
/// bounded, so it has one if it is not empty) sought among the intersections of `r` of the
/// `2m` bound planes.
pub(super) fn tensions_exist(j: &[Vec<f64>], w: &[f64], t_min: &[f64], t_max: &[f64]) -> bool {
    let (n, m) = (j.len(), t_min.len());
    let scale = t_max.iter().fold(1.0f64, |s, x| s.max(x.abs()));
    let mut a: Vec<Vec<f64>> = (0..n)
        .map(|r| {
            let mut row = j[r].clone();
            row.push(-w[r]);
            row
        })
        .collect();
    let mut pivots = Vec::new();
    let mut row = 0;
    for col in 0..m {
        let Some(p) = (row..n).max_by(|&x, &y| a[x][col].abs().total_cmp(&a[y][col].abs())) else {
            break;
        };
        if a[p][col].abs() < 1e-12 {
            continue;
        }
        a.swap(row, p);
        let piv = a[row][col];
        for v in a[row].iter_mut() {
            *v /= piv;
        }
        let pivot_row = a[row].clone();
        for (r, other) in a.iter_mut().enumerate() {
            let f = other[col];
            if r != row && f != 0.0 {
                for (x, p) in other.iter_mut().zip(&pivot_row) {
                    *x -= f * p;
                }
            }
        }
        pivots.push(col);
        row += 1;
        if row == n {
            break;
        }
    }
    if a[row..].iter().any(|r| r[m].abs() > 1e-9 * scale) {
        return false; // J·t = −w has no solution at all
    }
    let free: Vec<usize> = (0..m).filter(|c| !pivots.contains(c)).collect();
    // t = t_p + Σ_f λ_f·n_f: free tensions are λ, pivot tensions follow.
    let mut tp = vec![0.0; m];
    let mut basis = vec![vec![0.0; free.len()]; m];
    for (r, &c) in pivots.iter().enumerate() {
        tp[c] = a[r][m];
        for (k, &f) in free.iter().enumerate() {
            basis[c][k] = -a[r][f];
        }
    }
    for (k, &f) in free.iter().enumerate() {
        basis[f][k] = 1.0;
    }
    let slack = 1e-9 * scale;
    let feasible = |lambda: &[f64]| {
        (0..m).all(|i| {
            let t = tp[i]
                + (0..lambda.len())
                    .map(|k| basis[i][k] * lambda[k])
                    .sum::<f64>();
            t >= t_min[i] - slack && t <= t_max[i] + slack
        })
    };
    let r = free.len();
    if r == 0 {
        return feasible(&[]);
    }
    // Planes `N_i·λ = bound − t_p,i`, r of them at a time.
    let planes: Vec<(usize, f64)> = (0..m)
        .flat_map(|i| [(i, t_min[i] - tp[i]), (i, t_max[i] - tp[i])])
        .collect();
    let mut pick: Vec<usize> = (0..r).collect();
    loop {
        let mut sys: Vec<Vec<f64>> = pick
            .iter()
            .map(|&p| {
                let (i, rhs) = planes[p];
                let mut row = basis[i].clone();
                row.push(rhs);
                row
            })
            .collect();
        if let Some(lambda) = solve(&mut sys) {
            if feasible(&lambda) {
                return true;
            }
        }
        // Next combination of r out of 2m.
        let mut k = r;
        while k > 0 && pick[k - 1] == planes.len() - r + k - 1 {
            k -= 1;
        }
        if k == 0 {
            return false;
        }
        pick[k - 1] += 1;
        for q in k..r {
            pick[q] = pick[q - 1] + 1;
        }
    }
}

/// Solves the square augmented system by Gaussian elimination; `None` when singular.
pub(super) fn solve(a: &mut [Vec<f64>]) -> Option<Vec<f64>> {
    let n = a.len();
    for col in 0..n {
        let p = (col..n).max_by(|&x, &y| a[x][col].abs().total_cmp(&a[y][col].abs()))?;
        if a[p][col].abs() < 1e-12 {
            return None;
        }
        a.swap(col, p);
        let (top, rest) = a.split_at_mut(col + 1);
        let pivot_row = &top[col];
        for other in rest {
            let f = other[col] / pivot_row[col];
            for (x, p) in other.iter_mut().zip(pivot_row).skip(col) {
                *x -= f * p;
            }
        }
    }
    let mut x = vec![0.0; n];
    for r in (0..n).rev() {
        let s: f64 = (r + 1..n).map(|k| a[r][k] * x[k]).sum();
        x[r] = (a[r][n] - s) / a[r][r];
    }
    Some(x)
}

/// One cable of the scene.
pub(super) struct Cable {
    pub(super) attachment: V3,
    pub(super) t_min: f64,
    pub(super) t_max: f64,
}

/// The robot's statics: `J`'s spatial column `[u ; r × u]` per cable, the rows the motion
/// pattern keeps, and the spatial wrench `(m·g + f, (R·c) × m·g + μ)`.
pub(super) struct Statics {
    rows: &'static [usize],
    mass: f64,
    gravity: V3,
    com: V3,
    force: V3,
    moment: V3,
}

impl Statics {
    pub(super) fn read(scene: &Value) -> Result<Self, String> {
        let robot = &scene["robot"];
        let rows: &'static [usize] = match robot["motion"].as_str() {
            Some("spatial6") => &[0, 1, 2, 3, 4, 5],
            Some("translational3") => &[0, 1, 2],
            Some("planar3") => &[0, 1, 5],
            other => return Err(format!("robot.motion: {other:?}")),
        };
        let gravity = robot
            .get("gravity")
            .map_or(Ok([0.0, 0.0, -9.81]), |g| vec3(g, "robot.gravity"))?;
        let load = &scene["load"];
        let or_zero = |v: Option<&Value>, w: &str| v.map_or(Ok([0.0; 3]), |v| vec3(v, w));
        Ok(Self {
            rows,
            mass: num(&robot["platform"]["mass"], "robot.platform.mass")?,
            gravity,
            com: or_zero(robot["platform"].get("com"), "robot.platform.com")?,
            force: or_zero(load.get("force"), "load.force")?,
            moment: or_zero(load.get("moment"), "load.moment")?,
        })
    }

    /// `J` (rows) and `w` at the pose `(p, R)` with anchors `anchors`.
    pub(super) fn at(
        &self,
        p: V3,
        rot: &[V3; 3],
        anchors: &[V3],
        cables: &[Cable],
    ) -> (Vec<Vec<f64>>, Vec<f64>) {
        let cols: Vec<[f64; 6]> = cables
            .iter()
            .zip(anchors)
            .map(|(c, a)| {
                let r = apply(rot, c.attachment);
                let l = sub(*a, add(p, r));
                let u = scale(l, 1.0 / norm(l));
                let mo = cross(r, u);
                [u[0], u[1], u[2], mo[0], mo[1], mo[2]]
            })
            .collect();
        let weight = scale(self.gravity, self.mass);
        let f = add(weight, self.force);
        let mu = add(cross(apply(rot, self.com), weight), self.moment);
        let full = [f[0], f[1], f[2], mu[0], mu[1], mu[2]];
        let j = self
            .rows
            .iter()
            .map(|&k| cols.iter().map(|c| c[k]).collect())
            .collect();
        (j, self.rows.iter().map(|&k| full[k]).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tensions_exist_only_within_the_bounds() {
        // Two opposed cables along x and one each along y and z: t₃ = 5, t₄ = 9.81 N.
        let j = vec![
            vec![1.0, -1.0, 0.0, 0.0],
            vec![0.0, 0.0, 1.0, 0.0],
            vec![0.0, 0.0, 0.0, 1.0],
        ];
        let w = [0.0, -5.0, -9.81];
        assert!(tensions_exist(&j, &w, &[1.0; 4], &[10.0; 4]));
        assert!(!tensions_exist(&j, &w, &[1.0; 4], &[9.0; 4]));
        assert!(!tensions_exist(&j, &w, &[6.0; 4], &[10.0; 4]));
        // r = 2: three cables in a plane plus one more, all feasible or not by the bounds.
        let j = vec![
            vec![1.0, -1.0, 0.0, 1.0, -1.0],
            vec![0.0, 0.0, 1.0, 0.0, 0.0],
            vec![0.0, 0.0, 0.0, 1.0, 1.0],
        ];
        assert!(tensions_exist(
            &j,
            &[0.0, -5.0, -4.0],
            &[1.0; 5],
            &[10.0; 5]
        ));
        assert!(!tensions_exist(
            &j,
            &[0.0, -5.0, -1.0],
            &[1.0; 5],
            &[10.0; 5]
        ));
    }
}
