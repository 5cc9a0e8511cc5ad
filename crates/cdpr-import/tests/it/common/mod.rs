//! Helpers shared by the import tests: the fixture folders, CASPR's elementary rotations
//! written out independently of the crate, and CASPR XML built from numbers.
// Each test file compiles this module on its own and uses only some of it.
#![allow(dead_code)]

use nalgebra::{Matrix3, Vector3};
use std::path::PathBuf;

/// `fixtures/`.
pub fn fixtures_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures")
}

/// `fixtures/caspr/`.
pub fn caspr_dir() -> PathBuf {
    fixtures_dir().join("caspr")
}

/// Rotation about x by `a`.
pub fn rx(a: f64) -> Matrix3<f64> {
    Matrix3::new(1.0, 0.0, 0.0, 0.0, a.cos(), -a.sin(), 0.0, a.sin(), a.cos())
}

/// Rotation about y by `a`.
pub fn ry(a: f64) -> Matrix3<f64> {
    Matrix3::new(a.cos(), 0.0, a.sin(), 0.0, 1.0, 0.0, -a.sin(), 0.0, a.cos())
}

/// Rotation about z by `a`.
pub fn rz(a: f64) -> Matrix3<f64> {
    Matrix3::new(a.cos(), -a.sin(), 0.0, a.sin(), a.cos(), 0.0, 0.0, 0.0, 1.0)
}

/// Numbers as CASPR writes them: separated by spaces, in full precision.
pub fn words(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:?}"))
        .collect::<Vec<_>>()
        .join(" ")
}

/// A bodies file with one link.
pub fn bodies_xml(
    joint: &str,
    q_initial: &[f64],
    com: &Vector3<f64>,
    parent: &Vector3<f64>,
) -> String {
    format!(
        r#"<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE bodies_system SYSTEM "../../../../templates/bodies.dtd">
<bodies_system>
  <links display_range="-5 5 -5 5 -5 5" view_angle="-37 32">
    <link_rigid num="1" name="test link">
      <joint type="{joint}" q_initial="{q}"/>
      <physical>
        <mass>2.5</mass>
        <com_location>{com}</com_location>
        <end_location>0 0 0</end_location>
      </physical>
      <parent>
        <num>0</num>
        <location>{parent}</location>
      </parent>
    </link_rigid>
  </links>
</bodies_system>
"#,
        q = words(q_initial),
        com = words(com.as_slice()),
        parent = words(parent.as_slice()),
    )
}

/// One cable as written in a cables file.
#[derive(Debug, Clone)]
pub struct XmlCable {
    pub anchor: Vector3<f64>,
    pub location: Vector3<f64>,
    pub from_com: bool,
}

/// A cables file with one set `s` of these cables (limits 1..500 N).
pub fn cables_xml(cables: &[XmlCable]) -> String {
    let mut body = String::new();
    for (i, c) in cables.iter().enumerate() {
        body.push_str(&format!(
            r#"    <cable_ideal name="cable {n}" attachment_reference="{r}">
      <properties>
        <force_min>1</force_min>
        <force_max>500</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>{a}</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>{b}</location>
        </attachment>
      </attachments>
    </cable_ideal>
"#,
            n = i + 1,
            r = if c.from_com { "com" } else { "joint" },
            a = words(c.anchor.as_slice()),
            b = words(c.location.as_slice()),
        ));
    }
    format!(
        "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<cables default_cable_set=\"s\">\n  <cable_set id=\"s\">\n{body}  </cable_set>\n</cables>\n"
    )
}

/// The 1-based line of the first occurrence of `needle` in `text`.
pub fn line_of(text: &str, needle: &str) -> u32 {
    let at = text
        .find(needle)
        .unwrap_or_else(|| panic!("`{needle}` not in the text"));
    u32::try_from(text[..at].lines().count().max(1)).unwrap()
        + u32::from(text[..at].ends_with('\n'))
}
