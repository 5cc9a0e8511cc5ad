//! A CASPR pose and its imported pose put every attachment at the same world point.
//!
//! Random single-link models are written as CASPR XML, imported, and the imported scene's
//! attachment points at its `q_initial` pose are compared with CASPR's transform written
//! here by hand: `B = r_parent + r(q) + R(q)·b`, with `R = Rx(α)·Ry(β)·Rz(γ)` for
//! SPATIAL_EULER_XYZ and `b` the location from the joint, or `com + location` from the
//! COM. For the YZ and XZ planar joints the scene's axes are the documented turn
//! `(y, z, x)` and `(x, z, −y)` of CASPR's; cable lengths, which no choice of axes
//! changes, are compared too.

use crate::common::*;

use cdpr_import::caspr::{ImportOptions, import};
use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};

/// CASPR's joint transform: the translation and rotation of `q` (CASPR's axes).
fn caspr_transform(joint: &str, q: &[f64]) -> (Vector3<f64>, Matrix3<f64>) {
    match joint {
        "SPATIAL_EULER_XYZ" => (
            Vector3::new(q[0], q[1], q[2]),
            rx(q[3]) * ry(q[4]) * rz(q[5]),
        ),
        "T_XYZ" => (Vector3::new(q[0], q[1], q[2]), Matrix3::identity()),
        "PLANAR_XY" => (Vector3::new(q[0], q[1], 0.0), rz(q[2])),
        "PLANAR_YZ" => (Vector3::new(0.0, q[0], q[1]), rx(q[2])),
        "PLANAR_XZ" => (Vector3::new(q[0], 0.0, q[1]), ry(q[2])),
        other => unreachable!("{other}"),
    }
}

/// The documented axes of the imported scene, as a function of a CASPR vector.
fn to_scene_axes(joint: &str, v: &Vector3<f64>) -> Vector3<f64> {
    match joint {
        "PLANAR_YZ" => Vector3::new(v.y, v.z, v.x),
        "PLANAR_XZ" => Vector3::new(v.x, v.z, -v.y),
        _ => *v,
    }
}

fn vector(range: f64) -> impl Strategy<Value = Vector3<f64>> {
    prop::array::uniform3(-range..range).prop_map(Vector3::from)
}

/// Angles anywhere, with CASPR's gimbal lock (β = ±π/2) and its neighbourhood included.
fn angle() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => -PI..PI,
        1 => Just(FRAC_PI_2),
        1 => Just(-FRAC_PI_2),
        1 => (-1e-7..1e-7f64).prop_map(|d| FRAC_PI_2 + d),
    ]
}

fn joint() -> impl Strategy<Value = &'static str> {
    prop_oneof![
        3 => Just("SPATIAL_EULER_XYZ"),
        1 => Just("T_XYZ"),
        1 => Just("PLANAR_XY"),
        1 => Just("PLANAR_YZ"),
        1 => Just("PLANAR_XZ"),
    ]
}

/// A model: joint, q, COM, parent location and 6 to 8 cables.
fn model() -> impl Strategy<
    Value = (
        &'static str,
        Vec<f64>,
        Vector3<f64>,
        Vector3<f64>,
        Vec<XmlCable>,
    ),
> {
    let cable =
        (vector(4.0), vector(0.4), any::<bool>()).prop_map(|(anchor, location, from_com)| {
            // Anchors well outside the platform's reach, so no cable has zero length.
            let anchor = anchor + anchor.map(|a| 2.0 * a.signum());
            XmlCable {
                anchor,
                location,
                from_com,
            }
        });
    (
        joint(),
        vector(1.0),
        prop::array::uniform3(angle()),
        vector(0.2),
        vector(0.3),
        prop::collection::vec(cable, 6..=8),
    )
        .prop_map(|(joint, p, a, com, parent, cables)| {
            let q = match joint {
                "SPATIAL_EULER_XYZ" => vec![p.x, p.y, p.z, a[0], a[1], a[2]],
                "T_XYZ" => vec![p.x, p.y, p.z],
                _ => vec![p.x, p.y, a[1]],
            };
            (joint, q, com, parent, cables)
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn attachments_land_where_casprs_transform_puts_them(
        (joint, q, com, parent, cables) in model()
    ) {
        let bodies = bodies_xml(joint, &q, &com, &parent);
        let imported = import(&bodies, &cables_xml(&cables), &ImportOptions::default())
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        let scene = &imported.scene;
        let pose = scene.poses[0].pose();
        let kin = scene.robot.kinematics(&pose).unwrap();
        let (t, r) = caspr_transform(joint, &q);
        for (i, c) in cables.iter().enumerate() {
            let b = if c.from_com { com + c.location } else { c.location };
            let world = parent + t + r * b;
            let expected = to_scene_axes(joint, &world);
            let got = kin.attachments.column(i).into_owned();
            prop_assert!(
                (got - expected).norm() < 1e-12,
                "{joint} q = {q:?}, cable {}: {got:?} vs {expected:?}", i + 1
            );
            prop_assert!((scene.robot.cables[i].anchor - to_scene_axes(joint, &c.anchor)).norm() == 0.0);
            let length = (c.anchor - world).norm();
            prop_assert!((kin.lengths[i] - length).abs() < 1e-12, "cable {} length", i + 1);
        }
        // The centre of mass and gravity turn with the axes too.
        let com_world = pose.position + pose.rotation() * scene.robot.platform.com;
        prop_assert!((com_world - to_scene_axes(joint, &(parent + t + r * com))).norm() < 1e-12);
        prop_assert_eq!(scene.robot.gravity, to_scene_axes(joint, &Vector3::new(0.0, 0.0, -9.81)));
    }
}
