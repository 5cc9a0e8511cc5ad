//! CASPR's `<inertia ref="com">` becomes `robot.platform.inertia`: the numbers read here
//! from each shipped model's XML (with roxmltree, not through the importer), the turned
//! axes of the YZ and XZ planar joints, and the refusals.

use crate::common::*;

use cdpr_import::ImportError;
use cdpr_import::caspr::{ImportOptions, import, import_files};
use nalgebra::{Matrix3, Vector3};

/// The `(Ixx, Iyy, Izz, Ixy, Ixz, Iyz)` of the bodies file's `<inertia>`, if it has one.
fn xml_inertia(bodies: &str) -> Option<[f64; 6]> {
    // CASPR's files carry a DOCTYPE line (pointing into CASPR's tree; not loaded).
    let options = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..Default::default()
    };
    let doc = roxmltree::Document::parse_with_options(bodies, options).unwrap();
    let node = doc.descendants().find(|n| n.has_tag_name("inertia"))?;
    assert_eq!(node.attribute("ref"), Some("com"));
    let entry = |name: &str| -> f64 {
        let child = node.children().find(|c| c.has_tag_name(name)).unwrap();
        child.text().unwrap().trim().parse().unwrap()
    };
    Some(["Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"].map(entry))
}

#[test]
fn every_shipped_model_imports_its_inertia() {
    let mut seen = 0;
    for dir in ["IPAnema_1", "NIST_ROBOCRANE", "ACROBOT", "KNTU_planar"] {
        let folder = caspr_dir().join(dir);
        let file = |kind: &str| {
            std::fs::read_dir(&folder)
                .unwrap()
                .map(|e| e.unwrap().path())
                .find(|p| p.to_string_lossy().ends_with(&format!("_{kind}.xml")))
                .unwrap()
        };
        let (bodies, cables) = (file("bodies"), file("cables"));
        let [ixx, iyy, izz, ixy, ixz, iyz] =
            xml_inertia(&std::fs::read_to_string(&bodies).unwrap()).expect(dir);
        let imported = import_files(&bodies, &cables, None, &ImportOptions::default())
            .unwrap_or_else(|e| panic!("{dir}: {e}"));
        let i = imported.scene.robot.platform.inertia.expect(dir);
        // Spatial and PLANAR_XY models keep CASPR's axes: the entries as written.
        let expected = Matrix3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz);
        assert_eq!(i, expected, "{dir}");
        assert_eq!(
            imported.scene.robot.platform.inertia_about_com(),
            expected,
            "{dir}"
        );
        assert!(
            !imported
                .warnings
                .iter()
                .any(|w| w.message.contains("<inertia>")),
            "{dir}: {:?}",
            imported.warnings
        );
        seen += 1;
    }
    assert_eq!(seen, 4);
}

/// A bodies file for `joint` at `q` with `inertia` inserted into its `<physical>`.
fn bodies_with(joint: &str, q: &[f64], inertia: &str) -> String {
    bodies_xml(joint, q, &Vector3::zeros(), &Vector3::zeros()).replace(
        "<end_location>0 0 0</end_location>",
        &format!("<end_location>0 0 0</end_location>\n        {inertia}"),
    )
}

fn inertia_element(reference: &str, e: [f64; 6]) -> String {
    format!(
        r#"<inertia ref="{reference}"><Ixx>{}</Ixx><Iyy>{}</Iyy><Izz>{}</Izz><Ixy>{}</Ixy><Ixz>{}</Ixz><Iyz>{}</Iyz></inertia>"#,
        e[0], e[1], e[2], e[3], e[4], e[5]
    )
}

fn cables() -> String {
    let cables: Vec<XmlCable> = [
        [3.0, 3.0, 3.0],
        [-3.0, 3.0, 3.0],
        [-3.0, -3.0, 3.0],
        [3.0, -3.0, -3.0],
        [3.0, 3.0, -3.0],
        [-3.0, -3.0, -3.0],
    ]
    .iter()
    .map(|a| XmlCable {
        anchor: Vector3::from(*a),
        location: Vector3::from(*a) * 0.02,
        from_com: false,
    })
    .collect();
    cables_xml(&cables)
}

#[test]
fn planar_joints_in_turned_axes_turn_the_tensor_too() {
    // Ixx, Iyy, Izz, Ixy, Ixz, Iyz: distinct, with products.
    let e = [2.0, 3.0, 4.0, 0.1, 0.2, 0.3];
    let caspr = Matrix3::new(e[0], e[3], e[4], e[3], e[1], e[5], e[4], e[5], e[2]);
    let (x, y, z) = (0, 1, 2);
    // cdpr's axis k is CASPR's axis `from[k]` times `sign[k]` (docs/conventions.md):
    // PLANAR_YZ (x', y', z') = (y, z, x); PLANAR_XZ (x', y', z') = (x, z, −y).
    for (joint, from, sign) in [
        ("PLANAR_YZ", [y, z, x], [1.0, 1.0, 1.0]),
        ("PLANAR_XZ", [x, z, y], [1.0, 1.0, -1.0]),
        ("PLANAR_XY", [x, y, z], [1.0, 1.0, 1.0]),
    ] {
        let bodies = bodies_with(joint, &[0.1, 0.2, 0.0], &inertia_element("com", e));
        let imported = import(&bodies, &cables(), &ImportOptions::default())
            .unwrap_or_else(|err| panic!("{joint}: {err}"));
        let i = imported.scene.robot.platform.inertia.unwrap();
        for a in 0..3 {
            for b in 0..3 {
                let expected = sign[a] * sign[b] * caspr[(from[a], from[b])];
                assert_eq!(i[(a, b)], expected, "{joint} [{a}][{b}]: {i}");
            }
        }
    }
}

#[test]
fn another_reference_or_a_missing_entry_is_refused_at_its_line() {
    let e = [1.0, 1.0, 1.0, 0.0, 0.0, 0.0];
    let q = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let bodies = bodies_with("SPATIAL_EULER_XYZ", &q, &inertia_element("joint", e));
    let err = import(&bodies, &cables(), &ImportOptions::default()).unwrap_err();
    assert!(matches!(err, ImportError::Unsupported { .. }), "{err}");
    assert_eq!(err.place().unwrap().line, line_of(&bodies, "<inertia"));
    assert!(err.to_string().contains("ref=\"com\""), "{err}");

    let bodies = bodies_with("SPATIAL_EULER_XYZ", &q, &inertia_element("com", e))
        .replace("<Ixz>0</Ixz>", "");
    let err = import(&bodies, &cables(), &ImportOptions::default()).unwrap_err();
    assert!(err.to_string().contains("missing <Ixz>"), "{err}");
    assert_eq!(err.place().unwrap().line, line_of(&bodies, "<inertia"));

    // A tensor no rigid body has is the scene's error, naming the field.
    let bodies = bodies_with(
        "SPATIAL_EULER_XYZ",
        &q,
        &inertia_element("com", [1.0, 1.0, 5.0, 0.0, 0.0, 0.0]),
    );
    let err = import(&bodies, &cables(), &ImportOptions::default()).unwrap_err();
    assert!(err.to_string().contains("robot.platform.inertia"), "{err}");
    assert_eq!(err.place().unwrap().line, line_of(&bodies, "<inertia"));
    // No <inertia>: none imported (the platform's default applies).
    let bodies = bodies_xml(
        "SPATIAL_EULER_XYZ",
        &q,
        &Vector3::zeros(),
        &Vector3::zeros(),
    );
    let imported = import(&bodies, &cables(), &ImportOptions::default()).unwrap();
    assert_eq!(imported.scene.robot.platform.inertia, None);
}
