//! Distances against closed-form references, to 1e-9: a point, a sphere and a box against
//! a cylinder in its side, cap and rim regions (and inside), and segment–segment.

use cdpr_collide::{Body, ObstacleShape, segment_distance};
use cdpr_model::Pose;
use nalgebra::{Matrix3, Rotation3, Unit, Vector3};

const TOL: f64 = 1e-9;

/// A cylinder given by its axis end points and radius, with its exact signed distance.
struct Cyl {
    a: Vector3<f64>,
    b: Vector3<f64>,
    r: f64,
}

impl Cyl {
    fn s1() -> Self {
        Self {
            a: Vector3::new(0.5, 0.75, 0.5),
            b: Vector3::new(1.5, 0.75, 0.5),
            r: 0.25,
        }
    }

    /// A cylinder with a generic axis, to check the placement of parry's Y-axis cylinder.
    fn tilted() -> Self {
        Self {
            a: Vector3::new(0.1, 0.2, 0.3),
            b: Vector3::new(0.9, -0.4, 1.1),
            r: 0.3,
        }
    }

    fn shape(&self) -> ObstacleShape {
        ObstacleShape::cylinder(self.a, self.b, self.r).unwrap()
    }

    fn center(&self) -> Vector3<f64> {
        (self.a + self.b) * 0.5
    }

    fn axis(&self) -> Vector3<f64> {
        (self.b - self.a).normalize()
    }

    fn half(&self) -> f64 {
        (self.b - self.a).norm() * 0.5
    }

    /// Axial coordinate and radial distance of `p`.
    fn coords(&self, p: &Vector3<f64>) -> (f64, f64) {
        let d = p - self.center();
        let x = d.dot(&self.axis());
        (x, (d - self.axis() * x).norm())
    }

    /// Exact signed distance of a point: outside, the distance to the solid; inside, minus
    /// the distance to the surface.
    fn point_distance(&self, p: &Vector3<f64>) -> f64 {
        let (x, rho) = self.coords(p);
        let dx = x.abs() - self.half();
        let dr = rho - self.r;
        if dx > 0.0 && dr > 0.0 {
            dx.hypot(dr)
        } else {
            dx.max(dr)
        }
    }

    /// A unit vector normal to the axis.
    fn radial(&self, angle: f64) -> Vector3<f64> {
        let u = self.axis();
        let e1 = u.cross(&Vector3::new(0.3, 0.7, -0.2)).normalize();
        let e2 = u.cross(&e1);
        e1 * angle.cos() + e2 * angle.sin()
    }
}

fn point(p: Vector3<f64>) -> Body {
    Body::point(&p).unwrap()
}

/// Deterministic pseudo-random numbers in [0, 1) (a 64-bit LCG), so failures reproduce.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }

    fn rotation(&mut self) -> Matrix3<f64> {
        let axis = Vector3::new(
            self.range(-1.0, 1.0),
            self.range(-1.0, 1.0),
            self.range(-1.0, 1.0),
        );
        Rotation3::from_axis_angle(&Unit::new_normalize(axis), self.range(-3.0, 3.0)).into_inner()
    }
}

/// Points in each region: beside the side, beyond a cap, beyond the rim, and inside.
#[test]
fn point_against_cylinder_in_side_cap_rim_and_inside() {
    let mut rng = Lcg(1);
    for cyl in [Cyl::s1(), Cyl::tilted()] {
        let shape = cyl.shape();
        let (h, r) = (cyl.half(), cyl.r);
        let mut regions = [0usize; 4];
        for _ in 0..400 {
            let region = (rng.next() * 4.0) as usize;
            let (x, rho) = match region {
                0 => (rng.range(-h, h) * 0.99, r + rng.range(1e-4, 0.5)),
                1 => (
                    (h + rng.range(1e-4, 0.5)) * if rng.next() < 0.5 { 1.0 } else { -1.0 },
                    rng.range(0.0, r),
                ),
                2 => (h + rng.range(1e-4, 0.5), r + rng.range(1e-4, 0.5)),
                _ => (rng.range(-h, h) * 0.99, rng.range(0.0, r) * 0.99),
            };
            regions[region] += 1;
            let p = cyl.center() + cyl.axis() * x + cyl.radial(rng.range(0.0, 6.3)) * rho;
            let exact = cyl.point_distance(&p);
            let s = shape.signed_distance(&point(p));
            // Inside too: a point goes through parry's exact point projection.
            let tol = TOL;
            assert!(
                (s.distance - exact).abs() < tol,
                "region {region}: p = {p:?}, got {}, exact {exact}",
                s.distance
            );
            if region < 3 {
                assert!((cyl.point_distance(&s.obstacle_point)).abs() < TOL);
                assert!(((p - s.obstacle_point).norm() - exact).abs() < TOL);
                assert!((s.normal - (p - s.obstacle_point) / exact).norm() < 1e-6);
            }
        }
        assert!(regions.iter().all(|&n| n > 50), "{regions:?}");
    }
}

/// A sphere is a point grown by its radius: the reference is the point's distance minus r.
#[test]
fn sphere_against_cylinder_in_side_cap_and_rim() {
    let mut rng = Lcg(2);
    for cyl in [Cyl::s1(), Cyl::tilted()] {
        let shape = cyl.shape();
        let (h, r) = (cyl.half(), cyl.r);
        for region in 0..3 {
            for _ in 0..100 {
                let radius = rng.range(0.01, 0.2);
                let gap = rng.range(1e-4, 0.3);
                let (x, rho) = match region {
                    0 => (rng.range(-h, h) * 0.99, r + radius + gap),
                    1 => (h + radius + gap, rng.range(0.0, r)),
                    _ => {
                        let a = rng.range(0.1, 1.4);
                        (h + (radius + gap) * a.cos(), r + (radius + gap) * a.sin())
                    }
                };
                let c = cyl.center() + cyl.axis() * x + cyl.radial(rng.range(0.0, 6.3)) * rho;
                let ball = point(c).with_radius(radius).unwrap();
                let s = shape.signed_distance(&ball);
                assert!(
                    (s.distance - gap).abs() < TOL,
                    "region {region}: got {}, exact {gap}",
                    s.distance
                );
                assert!(((s.body_point - c).norm() - radius).abs() < TOL);
            }
        }
    }
}

/// The 12 edges of a box, for the side reference.
fn box_edges(center: &Vector3<f64>, h: &Vector3<f64>, r: &Matrix3<f64>) -> Vec<[Vector3<f64>; 2]> {
    let v = |i: usize| {
        let s = |bit: usize| if i & bit == 0 { -1.0 } else { 1.0 };
        center + r * Vector3::new(s(1) * h.x, s(2) * h.y, s(4) * h.z)
    };
    let mut edges = Vec::new();
    for i in 0..8 {
        for bit in [1, 2, 4] {
            if i & bit == 0 {
                edges.push([v(i), v(i | bit)]);
            }
        }
    }
    edges
}

/// Side region. The box is dropped beside the cylinder at a random orientation; the exact
/// distance is the least distance from an edge of the box to the axis segment, minus the
/// radius, when that closest axis point is interior. Also the degenerate case of an edge
/// parallel to the axis (the S1 platform under the S1 cylinder), where GJK alone stops
/// 2e-8 short.
#[test]
fn box_against_cylinder_side() {
    let mut rng = Lcg(3);
    let h = Vector3::new(0.1, 0.1, 0.05);
    for cyl in [Cyl::s1(), Cyl::tilted()] {
        let shape = cyl.shape();
        let mut checked = 0;
        for k in 0..300 {
            let rot = if k % 2 == 0 {
                rng.rotation()
            } else {
                // Edges parallel to the axis: rotate about it.
                let about = Rotation3::from_axis_angle(
                    &Unit::new_normalize(cyl.axis()),
                    rng.range(-3.0, 3.0),
                );
                let align = Rotation3::rotation_between(&Vector3::x(), &cyl.axis())
                    .unwrap_or_else(Rotation3::identity);
                (about * align).into_inner()
            };
            let dir = cyl.radial(rng.range(0.0, 6.3));
            let x = rng.range(-0.5, 0.5) * cyl.half();
            // Put the box's support point towards the axis at the wanted gap.
            let gap = rng.range(1e-3, 0.3);
            let body0 = Body::cuboid(&Vector3::zeros(), &h, &rot).unwrap();
            let lowest = body0.support(&-dir);
            let center = cyl.center() + cyl.axis() * x + dir * (cyl.r + gap) - lowest;
            let body = Body::cuboid(&center, &h, &rot).unwrap();
            let (best, t) = box_edges(&center, &h, &rot)
                .iter()
                .map(|[p, q]| {
                    let d = segment_distance(p, q, &cyl.a, &cyl.b);
                    (d.distance, d.t)
                })
                .min_by(|a, b| a.0.total_cmp(&b.0))
                .unwrap();
            if !(1e-6..1.0 - 1e-6).contains(&t) {
                continue;
            }
            checked += 1;
            let exact = best - cyl.r;
            let s = shape.signed_distance(&body);
            assert!(
                (s.distance - exact).abs() < TOL,
                "case {k}: got {}, exact {exact}, error {:e}",
                s.distance,
                s.distance - exact
            );
            assert!(cyl.point_distance(&s.obstacle_point).abs() < TOL);
        }
        assert!(checked > 250, "{checked}");
    }
}

/// Cap region: the box's lowest vertex along the axis faces the cap inside its disk; the
/// distance is that vertex's height above the cap plane. Also a face parallel to the cap.
#[test]
fn box_against_cylinder_cap() {
    let mut rng = Lcg(4);
    let h = Vector3::new(0.1, 0.1, 0.05);
    for cyl in [Cyl::s1(), Cyl::tilted()] {
        let shape = cyl.shape();
        for k in 0..200 {
            let rot = if k % 2 == 0 {
                rng.rotation()
            } else {
                Rotation3::rotation_between(&Vector3::z(), &cyl.axis())
                    .unwrap()
                    .into_inner()
            };
            let gap = rng.range(1e-3, 0.3);
            let body0 = Body::cuboid(&Vector3::zeros(), &h, &rot).unwrap();
            let lowest = body0.support(&-cyl.axis());
            let on_cap = cyl.center()
                + cyl.axis() * cyl.half()
                + cyl.radial(rng.range(0.0, 6.3)) * rng.range(0.0, 0.05);
            let center = on_cap + cyl.axis() * gap - lowest;
            let body = Body::cuboid(&center, &h, &rot).unwrap();
            let s = shape.signed_distance(&body);
            assert!(
                (s.distance - gap).abs() < TOL,
                "case {k}: got {}, exact {gap}",
                s.distance
            );
        }
    }
}

/// Rim region: a box vertex points at the rim along a direction between the cap's and
/// the side's normals, and the box lies beyond the plane normal to that direction through
/// the vertex; the distance is the vertex–rim distance.
#[test]
fn box_against_cylinder_rim() {
    let mut rng = Lcg(5);
    let h = Vector3::new(0.1, 0.1, 0.05);
    for cyl in [Cyl::s1(), Cyl::tilted()] {
        let shape = cyl.shape();
        for _ in 0..200 {
            let radial = cyl.radial(rng.range(0.0, 6.3));
            let sign = if rng.next() < 0.5 { 1.0 } else { -1.0 };
            let rim = cyl.center() + cyl.axis() * (sign * cyl.half()) + radial * cyl.r;
            let a = rng.range(0.05, 1.5);
            let out = (cyl.axis() * (sign * a.cos()) + radial * a.sin()).normalize();
            let corner = Vector3::new(-h.x, -h.y, h.z);
            let rot = Rotation3::rotation_between(&corner, &-out)
                .unwrap()
                .into_inner();
            let gap = rng.range(1e-3, 0.3);
            let center = rim + out * gap - rot * corner;
            let body = Body::cuboid(&center, &h, &rot).unwrap();
            let s = shape.signed_distance(&body);
            assert!(
                (s.distance - gap).abs() < TOL,
                "got {}, exact {gap}",
                s.distance
            );
            assert!((s.obstacle_point - rim).norm() < 1e-6);
        }
    }
}

/// Segments built around a known common perpendicular (interior closest points), and
/// point–segment cases (an end point closest).
#[test]
fn segment_segment_against_constructed_references() {
    let mut rng = Lcg(6);
    for _ in 0..500 {
        let p = Vector3::new(
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
        );
        let n = Vector3::new(
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
        )
        .normalize();
        let d = rng.range(0.0, 0.5);
        let q = p + n * d;
        let e1 = n.cross(&Vector3::new(0.2, -0.5, 0.9)).normalize();
        let e2 = n.cross(&e1);
        let a1 = rng.range(0.0, 6.3);
        let a2 = a1 + rng.range(0.2, 2.9);
        let u1 = e1 * a1.cos() + e2 * a1.sin();
        let u2 = e1 * a2.cos() + e2 * a2.sin();
        let (s0, s1) = (rng.range(0.05, 1.0), rng.range(0.05, 1.0));
        let (t0, t1) = (rng.range(0.05, 1.0), rng.range(0.05, 1.0));
        let r = segment_distance(
            &(p - u1 * s0),
            &(p + u1 * s1),
            &(q - u2 * t0),
            &(q + u2 * t1),
        );
        assert!((r.distance - d).abs() < TOL, "{} vs {d}", r.distance);
        assert!((r.p - p).norm() < 1e-7 && (r.q - q).norm() < 1e-7);

        // The second segment beyond the first's end: the distance is the end's distance to
        // the second segment's line when that foot is interior.
        let end = p + u1 * s1;
        let off = n * rng.range(0.1, 0.5) + u1 * rng.range(0.1, 0.5);
        let foot = end + off;
        let dir = off.cross(&u1).normalize();
        let r = segment_distance(
            &(p - u1 * s0),
            &end,
            &(foot - dir * 0.3),
            &(foot + dir * 0.4),
        );
        // Closest pair: `end` and its projection onto the second line, which is `foot`
        // when `off ⟂ dir` (it is) and the first segment's direction points away.
        assert!((r.distance - off.norm()).abs() < TOL);
        assert!((r.s - 1.0).abs() < 1e-12);
    }
    // Parallel and collinear segments, and points.
    let z = Vector3::zeros();
    let x = Vector3::x();
    let r = segment_distance(
        &z,
        &x,
        &Vector3::new(2.0, 0.0, 0.0),
        &Vector3::new(3.0, 0.0, 0.0),
    );
    assert!((r.distance - 1.0).abs() < TOL);
    let r = segment_distance(
        &z,
        &z,
        &Vector3::new(0.5, 1.0, 0.0),
        &Vector3::new(0.5, -1.0, 0.0),
    );
    assert!((r.distance - 0.5).abs() < TOL);
    let r = segment_distance(&z, &z, &x, &x);
    assert!((r.distance - 1.0).abs() < TOL);
}

/// The platform of S1 under the S1 cylinder at an S1-like pose: edges parallel to the axis,
/// the case where GJK alone is 2e-8 off.
#[test]
fn s1_platform_under_the_cylinder_is_exact() {
    let cyl = Cyl::s1().shape();
    let h = Vector3::new(0.1, 0.1, 0.05);
    for k in 0..100 {
        let y = 0.75 + 0.6 * (f64::from(k) / 100.0 - 0.5);
        let pose = Pose::from_array([1.2, y, 1.0, 0.0, 0.0, 0.0]);
        let body = Body::cuboid(&pose.position, &h, &pose.rotation()).unwrap();
        // Rectangle (y ± 0.1, z from 0.95) against the circle (0.75, 0.5), radius 0.25.
        let qy = 0.75f64.clamp(y - 0.1, y + 0.1);
        let exact = (0.75 - qy).hypot(0.5 - 0.95) - 0.25;
        let s = cyl.signed_distance(&body);
        assert!(
            (s.distance - exact).abs() < TOL,
            "y = {y}: {} vs {exact}",
            s.distance
        );
    }
}
