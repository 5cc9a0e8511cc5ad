//! # cdpr-scene
//!
//! The scene file as one document (docs/scene-format.md, `docs/scene-format.md`): [`SceneFile`] is the
//! model's [`Scene`](cdpr_model::Scene) — the robot and its world — with the settings
//! sections of the layers that have one, each of the type its layer defines:
//! `planner` is [`cdpr_plan::PlannerSettings`], `reconfig` is
//! [`cdpr_reconfig::ReconfigSettings`].
//!
//! The document is read in one pass with JSON paths, an unknown field anywhere is an
//! error naming it, and the whole is validated, model first. The clearance thresholds,
//! whose homes are spread over two sections, come out together as
//! [`SceneFile::clearances`]. The command-line tool and the repository's tasks load every
//! scene through this crate; a library user of a lower layer can read the model's part
//! with `cdpr_model::Scene::from_json_str` and build the settings in code.
//!
//! A new section (e.g. a workspace analysis's settings) is a field of [`SceneFile`] and of
//! its private `Document`, a call in [`SceneFile::validate`], and its description in
//! `docs/scene-format.md`.
#![warn(missing_docs)]

pub mod scene_file;

pub use scene_file::SceneFile;
