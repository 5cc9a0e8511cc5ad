//! Shared set-up for the criterion benchmarks: the fixtures, loaded once.
#![warn(missing_docs)]

use cdpr_model::{Pose, Scene};
use cdpr_scene::SceneFile;
use std::path::PathBuf;

/// The repository's `fixtures/` folder.
pub fn fixtures_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../fixtures")
}

/// The workspace's target folder: `CARGO_TARGET_DIR` if set, else `target/` (where
/// criterion writes too, and where `cargo xtask bench` reads).
pub fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target"))
}

/// Loads `fixtures/NAME` or panics with the reason (benchmarks only).
pub fn fixture(name: &str) -> SceneFile {
    let file = fixtures_dir().join(name);
    SceneFile::from_file(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()))
}

/// The S2 robot and \[P2\]'s analysis pose.
pub fn s2() -> (Scene, Pose) {
    let scene = fixture("s2_ipanema1.json").scene;
    let pose = scene.default_pose().expect("S2 names its analysis pose");
    (scene, pose)
}
