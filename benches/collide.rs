//! cdpr-collide: one convex pair, the S1 platform's swept hull and a cable's swept triangle
//! against the S1 cylinder, the platform box against boxes and cylinders sharing an axis
//! with it (the prism closed form), and a BVH set of 1…1000 random boxes. Targets (issue 4): a
//! convex pair ≤ 1 µs, 1000 boxes ≤ 10 µs per query.
//!
//! The shapes and poses are written to `target/peers/collide_shapes.json`, which
//! `benches/peers/collision.py` reads to time coal (and python-fcl) on the same queries.

use cdpr_benches::fixture;
use cdpr_collide::{
    Body, CollideError, DistanceRoutine, ObstacleSet, ObstacleShape, PlatformShape, SweepOptions,
    cable,
};
use cdpr_model::Pose;
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use nalgebra::{Matrix3, Rotation3, Vector3};
use std::fmt::Write as _;
use std::hint::black_box;

/// A 64-bit LCG, so the shapes are the same on every run.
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
    fn unit(&mut self) -> Vector3<f64> {
        loop {
            let v = Vector3::new(
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
            );
            if (0.1..1.0).contains(&v.norm()) {
                return v.normalize();
            }
        }
    }
    fn rotation(&mut self) -> Matrix3<f64> {
        Rotation3::new(self.unit() * self.range(0.0, std::f64::consts::PI)).into_inner()
    }
}

const NPOSE: usize = 100;

fn json_vec(v: &Vector3<f64>) -> String {
    format!("[{:.17e}, {:.17e}, {:.17e}]", v.x, v.y, v.z)
}

fn json_mat(m: &Matrix3<f64>) -> String {
    let rows: Vec<String> = (0..3)
        .map(|i| json_vec(&Vector3::new(m[(i, 0)], m[(i, 1)], m[(i, 2)])))
        .collect();
    format!("[{}]", rows.join(", "))
}

fn collide(c: &mut Criterion) {
    let mut rng = Lcg(7);
    let mut json = String::from("{\n");

    // ------------------------------------------------ convex pairs (as collision_bench.py)
    // Box 0.2 × 0.2 × 0.1 at the origin against a capsule / cylinder (r 0.05, length 0.3,
    // axis along the local z of the pose, as coal's) and hull16 against hull16, the second
    // shape at 100 poses 0.4–0.6 m away with random rotations.
    let half = Vector3::new(0.1, 0.1, 0.05);
    let boxed = Body::cuboid(&Vector3::zeros(), &half, &Matrix3::identity()).unwrap();
    let poses: Vec<(Vector3<f64>, Matrix3<f64>)> = (0..NPOSE)
        .map(|_| (rng.unit() * rng.range(0.4, 0.6), rng.rotation()))
        .collect();
    let cloud = |rng: &mut Lcg| -> Vec<Vector3<f64>> {
        (0..16)
            .map(|_| {
                Vector3::new(
                    rng.range(-0.08, 0.08),
                    rng.range(-0.08, 0.08),
                    rng.range(-0.08, 0.08),
                )
            })
            .collect()
    };
    let pts1 = cloud(&mut rng);
    let pts2 = cloud(&mut rng);
    let axis_ends = |(t, r): &(Vector3<f64>, Matrix3<f64>)| {
        let e = r * Vector3::z() * 0.15;
        (t - e, t + e)
    };
    type AxisShape = fn(Vector3<f64>, Vector3<f64>, f64) -> Result<ObstacleShape, CollideError>;
    let along_axes = |shape: AxisShape| -> Vec<ObstacleShape> {
        poses
            .iter()
            .map(|p| {
                let (a, b) = axis_ends(p);
                shape(a, b, 0.05).unwrap()
            })
            .collect()
    };
    let cylinders = along_axes(ObstacleShape::cylinder);
    let capsules = along_axes(ObstacleShape::capsule);
    let hulls: Vec<ObstacleShape> = poses
        .iter()
        .map(|(t, r)| {
            let pts: Vec<_> = pts2.iter().map(|p| t + r * p).collect();
            ObstacleShape::convex(&pts).unwrap()
        })
        .collect();
    let hull1 = Body::hull(&pts1).unwrap();
    let _ = write!(
        json,
        "\"pair_poses\": [{}],\n\"hull1\": [{}],\n\"hull2\": [{}],\n",
        poses
            .iter()
            .map(|(t, r)| format!("{{\"t\": {}, \"r\": {}}}", json_vec(t), json_mat(r)))
            .collect::<Vec<_>>()
            .join(", "),
        pts1.iter().map(json_vec).collect::<Vec<_>>().join(", "),
        pts2.iter().map(json_vec).collect::<Vec<_>>().join(", "),
    );
    let cross: Vec<String> = (0..3)
        .map(|k| {
            format!(
                "[{:.15}, {:.15}, {:.15}]",
                capsules[k].signed_distance(&boxed).distance,
                cylinders[k].signed_distance(&boxed).distance,
                hulls[k].signed_distance(&hull1).distance
            )
        })
        .collect();
    let _ = writeln!(json, "\"cdpr_first3\": [{}],", cross.join(", "));

    let mut group = c.benchmark_group("collide/pair");
    for (name, obstacles, body) in [
        ("box_capsule", &capsules, &boxed),
        ("box_cylinder", &cylinders, &boxed),
        ("hull16_hull16", &hulls, &hull1),
    ] {
        let mut k = 0;
        group.bench_function(name, |b| {
            b.iter(|| {
                k = (k + 1) % NPOSE;
                obstacles[k].signed_distance(black_box(body))
            })
        });
    }
    group.finish();

    // ------------------------------------------------ S1: platform hull, cable triangle
    let scene = fixture("s1_paper.json").scene;
    let cylinder = ObstacleShape::from_spec(&scene.obstacles[0], "obstacles[0]").unwrap();
    let platform = PlatformShape::from_robot(&scene.robot).unwrap();
    let options = SweepOptions::default();
    // Motions of one planner step (0.015 m) near the cylinder, below and beside it.
    let motions: Vec<(Pose, Pose)> = (0..NPOSE)
        .map(|_| {
            let p = Vector3::new(
                rng.range(0.6, 1.4),
                rng.range(0.3, 1.2),
                rng.range(0.85, 1.1),
            );
            let a = Pose::from_position(p);
            (a, Pose::from_position(p + rng.unit() * 0.015))
        })
        .collect();
    let robot = &scene.robot;
    let mut hull_json = Vec::new();
    let mut tri_json = Vec::new();
    for (a, b) in &motions {
        let pts: Vec<String> = [a, b]
            .iter()
            .flat_map(|pose| {
                platform
                    .vertices()
                    .into_iter()
                    .map(move |v| json_vec(&(pose.position + v)))
            })
            .collect();
        hull_json.push(format!("[{}]", pts.join(", ")));
        let b0 = a.position + robot.cables[0].attachment;
        let b1 = b.position + robot.cables[0].attachment;
        tri_json.push(format!(
            "[{}, {}, {}]",
            json_vec(&robot.cables[0].anchor),
            json_vec(&b0),
            json_vec(&b1)
        ));
    }
    let _ = writeln!(
        json,
        "\"s1_cylinder\": {{\"a\": [0.5, 0.75, 0.5], \"b\": [1.5, 0.75, 0.5], \"radius\": 0.25}},\n\"s1_hulls\": [{}],\n\"s1_triangles\": [{}],",
        hull_json.join(", "),
        tri_json.join(", ")
    );
    let s1_first: Vec<String> = motions[..3]
        .iter()
        .map(|(from, to)| {
            format!(
                "[{:.15}, {:.15}, {:.15}]",
                cylinder
                    .signed_distance(&platform.at(from).unwrap())
                    .distance,
                platform
                    .swept(from, to, &options)
                    .unwrap()
                    .signed_distance(&cylinder)
                    .distance,
                cable::swept_by_platform(robot, 0, from, to, &options)
                    .unwrap()
                    .signed_distance(&cylinder)
                    .distance
            )
        })
        .collect();
    let _ = writeln!(json, "\"s1_cdpr_first3\": [{}],", s1_first.join(", "));
    let mut group = c.benchmark_group("collide/s1");
    let mut k = 0;
    group.bench_function("platform_box", |b| {
        b.iter(|| {
            k = (k + 1) % NPOSE;
            cylinder.signed_distance(&platform.at(black_box(&motions[k].0)).unwrap())
        })
    });
    group.bench_function("platform_swept_hull", |b| {
        b.iter(|| {
            k = (k + 1) % NPOSE;
            let (from, to) = &motions[k];
            let swept = platform
                .swept(black_box(from), black_box(to), &options)
                .unwrap();
            swept.signed_distance(&cylinder)
        })
    });
    group.bench_function("cable_swept_triangle", |b| {
        b.iter(|| {
            k = (k + 1) % NPOSE;
            let (from, to) = &motions[k];
            let swept =
                cable::swept_by_platform(robot, 0, black_box(from), black_box(to), &options)
                    .unwrap();
            swept.signed_distance(&cylinder)
        })
    });
    let rotating: Vec<(Pose, Pose)> = motions
        .iter()
        .map(|(a, b)| (*a, Pose::new(b.position, Vector3::new(0.0, 0.0, 0.1))))
        .collect();
    group.bench_function("platform_swept_hull_rotating_0.1rad", |b| {
        b.iter(|| {
            k = (k + 1) % NPOSE;
            let (from, to) = &rotating[k];
            let swept = platform
                .swept(black_box(from), black_box(to), &options)
                .unwrap();
            swept.signed_distance(&cylinder)
        })
    });
    group.finish();

    // ------------------------------------------------ prisms along a shared axis
    // The planner's axis-aligned platform box (S1's, 0.2 × 0.2 × 0.1) against S4-like boxes
    // turned about z only (half sides 0.05–0.3 m) and S3-like cylinders along x (radius
    // 0.05–0.3 m), 0.1–0.6 m away: the closed form of `distance/prism.rs`, and the path it
    // replaced (GJK, the cylinder's side/cap/rim forms) on the same pairs.
    // Their own generator: the set benchmarks below keep their shapes.
    let mut prng = Lcg(11);
    let turned: Vec<ObstacleShape> = (0..NPOSE)
        .map(|_| {
            let h = Vector3::new(
                prng.range(0.05, 0.3),
                prng.range(0.05, 0.3),
                prng.range(0.05, 0.3),
            );
            let gamma = prng.range(-std::f64::consts::PI, std::f64::consts::PI);
            let r = Rotation3::from_euler_angles(0.0, 0.0, gamma).into_inner();
            let c = prng.unit() * (h.norm() + 0.2 + prng.range(0.1, 0.6));
            ObstacleShape::cuboid(c, h, r).unwrap()
        })
        .collect();
    let along_x: Vec<ObstacleShape> = (0..NPOSE)
        .map(|_| {
            let r = prng.range(0.05, 0.3);
            let c = prng.unit() * (r + 0.2 + prng.range(0.1, 0.6));
            let e = Vector3::x() * prng.range(0.2, 1.0);
            ObstacleShape::cylinder(c - e, c + e, r).unwrap()
        })
        .collect();
    let mut group = c.benchmark_group("collide/prism");
    for (name, obstacles) in [
        ("box_box_about_z", &turned),
        ("box_cylinder_along_x", &along_x),
    ] {
        let mut k = 0;
        group.bench_function(name, |b| {
            b.iter(|| {
                k = (k + 1) % NPOSE;
                obstacles[k].signed_distance_by(black_box(&boxed), DistanceRoutine::PrismFirst)
            })
        });
        group.bench_function(format!("{name}_without_prism"), |b| {
            b.iter(|| {
                k = (k + 1) % NPOSE;
                obstacles[k].signed_distance(black_box(&boxed))
            })
        });
    }
    group.finish();

    // ------------------------------------------------ obstacle sets of random boxes
    // Boxes (half sides 0.02–0.1 m, random orientation) in a cube whose side grows with
    // the count so the density stays that of 1000 boxes in 10 m³; the query is the S1
    // platform box at random poses in the same cube.
    let mut group = c.benchmark_group("collide/set");
    let mut sets_json = Vec::new();
    for n in [1usize, 10, 100, 1000] {
        let side = (f64::from(n as u32) / 100.0).cbrt().max(0.5) * 2.0;
        let mut specs = Vec::new();
        let obstacles: Vec<ObstacleShape> = (0..n)
            .map(|_| {
                let c = Vector3::new(
                    rng.range(0.0, side),
                    rng.range(0.0, side),
                    rng.range(0.0, side),
                );
                let h = Vector3::new(
                    rng.range(0.02, 0.1),
                    rng.range(0.02, 0.1),
                    rng.range(0.02, 0.1),
                );
                let r = rng.rotation();
                specs.push(format!(
                    "{{\"c\": {}, \"h\": {}, \"r\": {}}}",
                    json_vec(&c),
                    json_vec(&h),
                    json_mat(&r)
                ));
                ObstacleShape::cuboid(c, h, r).unwrap()
            })
            .collect();
        let set = ObstacleSet::new(obstacles);
        let queries: Vec<(Vector3<f64>, Matrix3<f64>)> = (0..NPOSE)
            .map(|_| {
                (
                    Vector3::new(
                        rng.range(0.0, side),
                        rng.range(0.0, side),
                        rng.range(0.0, side),
                    ),
                    rng.rotation(),
                )
            })
            .collect();
        let bodies: Vec<Body> = queries
            .iter()
            .map(|(t, r)| Body::cuboid(t, &half, r).unwrap())
            .collect();
        let first: Vec<String> = bodies[..3]
            .iter()
            .map(|b| format!("{:.15}", set.nearest(b).unwrap().distance()))
            .collect();
        sets_json.push(format!(
            "{{\"n\": {n}, \"boxes\": [{}], \"queries\": [{}], \"cdpr_first3\": [{}]}}",
            specs.join(", "),
            queries
                .iter()
                .map(|(t, r)| format!("{{\"t\": {}, \"r\": {}}}", json_vec(t), json_mat(r)))
                .collect::<Vec<_>>()
                .join(", "),
            first.join(", ")
        ));
        let mut k = 0;
        group.bench_with_input(BenchmarkId::new("nearest_box", n), &n, |b, _| {
            b.iter(|| {
                k = (k + 1) % NPOSE;
                set.nearest(black_box(&bodies[k]))
            })
        });
        if n <= 100 {
            group.bench_with_input(BenchmarkId::new("brute_force_box", n), &n, |b, _| {
                b.iter(|| {
                    k = (k + 1) % NPOSE;
                    set.nearest_brute_force(black_box(&bodies[k]))
                })
            });
        }
    }
    group.finish();
    let _ = write!(
        json,
        "\"box_half_extents\": {},\n\"sets\": [{}]\n}}\n",
        json_vec(&half),
        sets_json.join(",\n")
    );

    let dir = cdpr_benches::target_dir().join("peers");
    if std::fs::create_dir_all(&dir).is_ok() {
        let _ = std::fs::write(dir.join("collide_shapes.json"), json);
    }
}

criterion_group!(benches, collide);
criterion_main!(benches);
