//! The platform's inertia tensor: the scene field `robot.platform.inertia` and its checks
//! (each error names the field), and the documented default, the solid box, against its
//! closed form and against a numerical integration over the box.

use cdpr_model::{ModelError, MotionPattern, Platform, Scene, SceneError};
use nalgebra::{Matrix3, Vector3};
use serde_json::{Value, json};

fn s2() -> Value {
    serde_json::from_str(cdpr_model::examples::S2_IPANEMA1).unwrap()
}

/// S2 (spatial6) with `inertia` in its platform, parsed and validated.
fn with_inertia(inertia: Value) -> Result<Scene, SceneError> {
    let mut v = s2();
    v["robot"]["platform"]["inertia"] = inertia;
    Scene::from_json_str(&v.to_string())
}

/// The JSON path and message of a rejected inertia.
fn rejected(inertia: Value) -> (String, String) {
    let e = with_inertia(inertia).expect_err("the inertia should be rejected");
    (e.path().unwrap_or_default(), e.to_string())
}

#[test]
fn a_given_inertia_is_read_row_by_row_and_written_back() {
    let rows = json!([[2.0, -0.1, 0.05], [-0.1, 3.0, 0.2], [0.05, 0.2, 4.0]]);
    let scene = with_inertia(rows.clone()).unwrap();
    let i = scene.robot.platform.inertia.unwrap();
    assert_eq!(
        (i[(0, 1)], i[(0, 2)], i[(1, 2)], i[(2, 2)]),
        (-0.1, 0.05, 0.2, 4.0)
    );
    assert_eq!(scene.robot.platform.inertia_about_com(), i);
    let back: Value = serde_json::from_str(&scene.to_json_string()).unwrap();
    assert_eq!(back["robot"]["platform"]["inertia"], rows);
    assert_eq!(
        Scene::from_json_str(&scene.to_json_string()).unwrap(),
        scene
    );
}

#[test]
fn a_scene_without_inertia_writes_none() {
    for text in [
        cdpr_model::examples::S1_PAPER,
        cdpr_model::examples::S2_IPANEMA1,
    ] {
        let scene = Scene::from_json_str(text).unwrap();
        assert_eq!(scene.robot.platform.inertia, None);
        assert!(!scene.to_json_string().contains("inertia"));
    }
}

#[test]
fn each_check_names_the_field() {
    // 1. Finite and in range, naming the entry.
    let (path, msg) = rejected(json!([
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 1e300],
        [0.0, 1e300, 1.0]
    ]));
    assert_eq!(path, "robot.platform.inertia[1][2]", "{msg}");
    // A wrong shape is a parse error at the field.
    let (path, _) = rejected(json!([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]));
    assert_eq!(path, "robot.platform.inertia");
    // 2. Symmetric.
    let (path, msg) = rejected(json!([[1.0, 0.1, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]));
    assert_eq!(path, "robot.platform.inertia");
    assert!(msg.contains("not symmetric"), "{msg}");
    // 3. Positive semidefinite: diagonal entries alone do not decide it.
    let (path, msg) = rejected(json!([[1.0, 2.0, 0.0], [2.0, 1.0, 0.0], [0.0, 0.0, 1.0]]));
    assert_eq!(path, "robot.platform.inertia");
    assert!(msg.contains("not positive semidefinite"), "{msg}");
    // 4. The triangle inequality of the principal moments (3 > 1 + 1).
    let (path, msg) = rejected(json!([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 3.0]]));
    assert_eq!(path, "robot.platform.inertia");
    assert!(msg.contains("triangle inequality"), "{msg}");
    // ... in principal axes too: diag(1, 1, 3) turned by 45° about x is not diagonal.
    let (c, s) = (
        std::f64::consts::FRAC_1_SQRT_2,
        std::f64::consts::FRAC_1_SQRT_2,
    );
    let r = Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c);
    let turned = r * Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, 3.0)) * r.transpose();
    let rows: Vec<Vec<f64>> = (0..3)
        .map(|k| turned.row(k).iter().copied().collect())
        .collect();
    assert!(turned[(0, 0)] + turned[(1, 1)] >= turned[(2, 2)]); // the diagonal passes
    assert!(rejected(json!(rows)).1.contains("triangle inequality"));
}

#[test]
fn the_checks_admit_what_bodies_have_within_the_tolerance() {
    // A thin plate sits on the triangle inequality's boundary (Izz = Ixx + Iyy); printed to
    // six digits it may break it by rounding.
    assert!(
        with_inertia(json!([
            [0.3333333, 0.0, 0.0],
            [0.0, 0.6666666, 0.0],
            [0.0, 0.0, 1.0]
        ]))
        .is_ok()
    );
    assert!(with_inertia(json!([[1.0, 1e-8, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])).is_ok());
    // A point mass (zero) and a rod (0, I, I).
    assert!(with_inertia(json!([[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]])).is_ok());
    assert!(with_inertia(json!([[0.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0]])).is_ok());
}

#[test]
fn only_spatial_robots_are_held_to_the_triangle_inequality() {
    // CASPR's planar models give Ixx = Iyy = 0 and only Izz.
    let planar = Platform::new(5.0, Vector3::zeros())
        .with_inertia(Matrix3::from_diagonal(&Vector3::new(0.0, 0.0, 0.1)));
    assert!(planar.validate(MotionPattern::Planar3).is_ok());
    assert!(planar.validate(MotionPattern::Translational3).is_ok());
    let e = planar.validate(MotionPattern::Spatial6).unwrap_err();
    assert!(
        matches!(&e, ModelError::Invalid { path, .. } if path == "robot.platform.inertia"),
        "{e}"
    );
    // Positive semidefiniteness holds for every pattern.
    let negative = Platform::new(5.0, Vector3::zeros())
        .with_inertia(Matrix3::from_diagonal(&Vector3::new(0.0, 0.0, -0.1)));
    for motion in [MotionPattern::Planar3, MotionPattern::Translational3] {
        assert!(negative.validate(motion).is_err());
    }
}

#[test]
fn the_default_is_the_solid_box_in_closed_form() {
    let (m, a, b, c) = (3.0, 0.4, 0.3, 0.1);
    let p = Platform::new(m, Vector3::zeros()).with_box(Vector3::new(a, b, c));
    let i = p.inertia_about_com();
    let closed = [
        m / 12.0 * (b * b + c * c),
        m / 12.0 * (a * a + c * c),
        m / 12.0 * (a * a + b * b),
    ];
    for k in 0..3 {
        assert!(
            (i[(k, k)] - closed[k]).abs() <= 1e-15 * closed[k],
            "{k}: {i}"
        );
        for l in (0..3).filter(|&l| l != k) {
            assert_eq!(i[(k, l)], 0.0);
        }
    }
    // Without a box the platform is a point mass.
    assert_eq!(
        Platform::new(m, Vector3::new(0.1, 0.0, 0.0)).inertia_about_com(),
        Matrix3::zeros()
    );
}

/// `∫ (‖r‖²·𝟙 − r·rᵀ) dm` over a uniform box of `mass` and `size` centred at `center`,
/// `r` measured from `point`, by the midpoint rule on `n³` cells.
fn integrated(
    mass: f64,
    size: &Vector3<f64>,
    center: &Vector3<f64>,
    point: &Vector3<f64>,
    n: usize,
) -> Matrix3<f64> {
    let h = size / n as f64;
    let dm = mass / (n * n * n) as f64;
    let mut sum = Matrix3::zeros();
    for i in 0..n {
        for j in 0..n {
            for k in 0..n {
                let cell = Vector3::new(i as f64 + 0.5, j as f64 + 0.5, k as f64 + 0.5);
                let x = center - size / 2.0 + h.component_mul(&cell) - point;
                sum += (Matrix3::identity() * x.norm_squared() - x * x.transpose()) * dm;
            }
        }
    }
    sum
}

#[test]
fn the_default_agrees_with_a_numerical_integration_about_the_centre_of_mass() {
    let size = Vector3::new(0.4, 0.3, 0.1);
    let n = 48;
    for (com, center) in [
        (Vector3::zeros(), Vector3::zeros()),
        (Vector3::new(0.05, -0.02, 0.1), Vector3::new(0.0, 0.0, 0.03)),
    ] {
        let p = Platform::new(2.0, com)
            .with_box(size)
            .with_box_center(center);
        let numeric = integrated(2.0, &size, &center, &com, n);
        let i = p.inertia_about_com();
        // The midpoint rule's error on ∫x² is a relative 1/n² of the box's own part.
        let tol = 2.0 / (n * n) as f64 * i.amax();
        assert!((i - numeric).amax() <= tol, "{i} vs {numeric}");
        // The second-moment matrix ½·tr(I)·𝟙 − I is ∫ r·rᵀ dm: m·(diag(a², b², c²)/12 + d·dᵀ).
        let d = center - com;
        let sigma = Matrix3::identity() * (i.trace() / 2.0) - i;
        let expected = Matrix3::from_diagonal(&size.component_mul(&size)) * (2.0 / 12.0)
            + d * d.transpose() * 2.0;
        assert!((sigma - expected).amax() <= 1e-15, "{sigma} vs {expected}");
        p.validate(MotionPattern::Spatial6).unwrap();
    }
}
