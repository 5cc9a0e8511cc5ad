//! The CASPR models shipped in `fixtures/caspr/`: each imports, its scene file there is
//! what the importer writes today, and the imported IPAnema 1 has the wrench matrix of
//! `fixtures/s2_ipanema1.json`.

use crate::common::*;

use cdpr_import::caspr::{ImportOptions, JointType, import_files};
use cdpr_model::{MotionPattern, Scene};
use nalgebra::{DMatrix, Vector3};
use std::path::PathBuf;

/// One imported fixture: the scene file and how it is made.
struct Fixture {
    json: &'static str,
    dir: &'static str,
    stem: &'static str,
    cable_set: Option<&'static str>,
    trajectory: Option<&'static str>,
    joint: JointType,
    cables: usize,
}

const FIXTURES: &[Fixture] = &[
    Fixture {
        json: "ipanema1.json",
        dir: "IPAnema_1",
        stem: "IPAnema_1",
        cable_set: None,
        trajectory: None,
        joint: JointType::SpatialEulerXyz,
        cables: 8,
    },
    Fixture {
        json: "ipanema1_iros2016.json",
        dir: "IPAnema_1",
        stem: "IPAnema_1",
        cable_set: Some("IROS_CASPR_2016"),
        trajectory: Some("traj_1"),
        joint: JointType::SpatialEulerXyz,
        cables: 8,
    },
    Fixture {
        json: "kntu_planar.json",
        dir: "KNTU_planar",
        stem: "KNTU_planar",
        cable_set: None,
        trajectory: None,
        joint: JointType::PlanarXy,
        cables: 4,
    },
    Fixture {
        json: "acrobot.json",
        dir: "ACROBOT",
        stem: "ACROBOT",
        cable_set: None,
        trajectory: None,
        joint: JointType::SpatialEulerXyz,
        cables: 8,
    },
    Fixture {
        json: "nist_robocrane.json",
        dir: "NIST_ROBOCRANE",
        stem: "NIST_RoboCrane",
        cable_set: None,
        trajectory: None,
        joint: JointType::SpatialEulerXyz,
        cables: 6,
    },
];

impl Fixture {
    fn file(&self, kind: &str) -> PathBuf {
        caspr_dir()
            .join(self.dir)
            .join(format!("{}_{kind}.xml", self.stem))
    }

    /// The command that writes this fixture.
    fn command(&self) -> String {
        let mut c = format!(
            "cargo run -p cdpr-cli -- import caspr fixtures/caspr/{d}/{s}_bodies.xml \
             fixtures/caspr/{d}/{s}_cables.xml",
            d = self.dir,
            s = self.stem
        );
        if let Some(set) = self.cable_set {
            c.push_str(&format!(" --cable-set {set}"));
        }
        if let Some(t) = self.trajectory {
            c.push_str(&format!(
                " --trajectories fixtures/caspr/{}/{}_trajectories.xml --trajectory {t}",
                self.dir, self.stem
            ));
        }
        c.push_str(&format!(" -o fixtures/caspr/{}", self.json));
        c
    }

    fn import(&self) -> cdpr_import::caspr::Imported {
        let trajectories = self.trajectory.map(|_| self.file("trajectories"));
        let options = ImportOptions {
            cable_set: self.cable_set,
            trajectory: self.trajectory,
            ..Default::default()
        };
        import_files(
            &self.file("bodies"),
            &self.file("cables"),
            trajectories.as_deref(),
            &options,
        )
        .unwrap_or_else(|e| panic!("{}: {e}", self.json))
    }
}

#[test]
fn every_shipped_model_imports_to_its_fixture() {
    for f in FIXTURES {
        let imported = f.import();
        assert_eq!(imported.joint, f.joint, "{}", f.json);
        assert_eq!(imported.scene.robot.cable_count(), f.cables, "{}", f.json);
        assert_eq!(imported.scene.robot.motion, f.joint.motion(), "{}", f.json);
        assert_eq!(imported.scene.poses[0].name, "q_initial", "{}", f.json);
        // EA and the platform box are defaults: one warning each, naming the field.
        for field in ["robot.cables[*].ea", "robot.platform.box"] {
            assert!(
                imported
                    .warnings
                    .iter()
                    .any(|w| w.message.starts_with(field)),
                "{}: no warning about {field}: {:?}",
                f.json,
                imported.warnings
            );
        }
        let path = caspr_dir().join(f.json);
        let stored = Scene::from_file(&path).unwrap_or_else(|e| panic!("{}: {e}", f.json));
        assert_eq!(
            imported.scene,
            stored,
            "{} is stale; regenerate it with `{}`",
            f.json,
            f.command()
        );
        // The file is the scene's own serialisation (plus a newline), so nothing is lost.
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(text.trim_end(), stored.to_json_string(), "{}", f.json);
        assert!(
            stored.notes[0].contains("CASPR") && stored.notes[0].contains("BSD-3-Clause"),
            "{}: the notes cite the source and its licence",
            f.json
        );
    }
}

#[test]
fn every_file_in_the_caspr_fixtures_is_covered_and_licensed() {
    let dir = caspr_dir();
    assert!(
        dir.join("LICENSE").is_file(),
        "CASPR's licence travels with its files"
    );
    let mut seen = Vec::new();
    for entry in std::fs::read_dir(&dir).unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().into_owned();
        if name.ends_with(".json") {
            assert!(
                FIXTURES.iter().any(|f| f.json == name),
                "fixtures/caspr/{name} is not made by any entry of FIXTURES"
            );
            seen.push(name);
        } else if dir.join(&name).is_dir() {
            assert!(
                FIXTURES.iter().any(|f| f.dir == name),
                "fixtures/caspr/{name}/ is imported by no fixture"
            );
        }
    }
    assert_eq!(seen.len(), FIXTURES.len(), "{seen:?}");
}

#[test]
fn the_iros_cable_set_holds_traj_1_statically() {
    // CASPR pairs traj_1 with the larger IROS_CASPR_2016 frame; its points must be there.
    let f = &FIXTURES[1];
    let scene = f.import().scene;
    let names: Vec<&str> = scene.poses.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["q_initial", "traj_1 point 1", "traj_1 point 2"]);
    // Point 1 is q = (-1, -0.5, 1.5, 0.2, -0.4, 0.1): the pose has the same rotation.
    let pose = scene.poses[1].pose();
    let caspr = rx(0.2) * ry(-0.4) * rz(0.1);
    assert!((pose.rotation() - caspr).norm() < 1e-14);
    assert_eq!(pose.position, Vector3::new(-1.0, -0.5, 1.5));
}

#[test]
fn the_imported_ipanema_has_the_s2_wrench_matrix() {
    // fixtures/s2_ipanema1.json's notes: its geometry (anchors and attachments) is
    // IPAnema 1's from CASPR's model files; its mass (1 kg vs 25 kg), tension limits
    // (10..1000 N vs CASPR's 0..720 N), EA and load are [P2]'s or ours. So the
    // geometry, and with it the wrench matrix, must agree; the wrenches need not.
    let s2 = Scene::from_file(&fixtures_dir().join("s2_ipanema1.json")).unwrap();
    let imported = FIXTURES[0].import().scene;
    assert_eq!(s2.robot.motion, MotionPattern::Spatial6);
    for (i, (a, b)) in s2
        .robot
        .cables
        .iter()
        .zip(&imported.robot.cables)
        .enumerate()
    {
        assert_eq!(a.anchor, b.anchor, "cable {}", i + 1);
        assert_eq!(a.attachment, b.attachment, "cable {}", i + 1);
    }
    assert_eq!(s2.robot.cable_count(), imported.robot.cable_count());

    let s2_pose = s2.default_pose().unwrap();
    let at_s2 = |robot: &cdpr_model::Robot| robot.wrench_matrix(&s2_pose).unwrap().to_dmatrix();
    assert_eq!(at_s2(&s2.robot), at_s2(&imported.robot), "at [P2]'s pose");

    // CASPR poses, through the importer's conversion, against the wrench matrix written
    // in CASPR's convention by hand: columns [u; (R·b) × u], R = Rx(α)·Ry(β)·Rz(γ).
    for q in [
        [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        [0.1, 0.1, 0.8, 0.0873, 0.0873, 0.0873],
        [-0.5, 0.3, 1.2, 0.3, -0.6, 1.0],
        [0.2, -0.2, 0.9, -0.25, 0.4, -2.8],
    ] {
        let pose = JointType::SpatialEulerXyz.pose(&q, &Vector3::zeros());
        let ours = s2.robot.wrench_matrix(&pose).unwrap().to_dmatrix();
        let theirs = caspr_wrench_matrix(&s2.robot, &q);
        assert!(
            (&ours - &theirs).abs().max() < 1e-12,
            "q = {q:?}: largest gap {:e}",
            (&ours - &theirs).abs().max()
        );
    }
}

/// The 6 × m wrench matrix at CASPR coordinates `q`, moments about the joint point.
fn caspr_wrench_matrix(robot: &cdpr_model::Robot, q: &[f64; 6]) -> DMatrix<f64> {
    let r = rx(q[3]) * ry(q[4]) * rz(q[5]);
    let p = Vector3::new(q[0], q[1], q[2]);
    let mut j = DMatrix::zeros(6, robot.cable_count());
    for (i, c) in robot.cables.iter().enumerate() {
        let arm = r * c.attachment;
        let l = c.anchor - (p + arm);
        let u = l / l.norm();
        let m = arm.cross(&u);
        for k in 0..3 {
            j[(k, i)] = u[k];
            j[(k + 3, i)] = m[k];
        }
    }
    j
}
