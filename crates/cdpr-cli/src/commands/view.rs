//! `cdpr view SCENE [--plan [PLAN.json]] [--run RUN.json] [--workspace WS.json] [-o FILE]`:
//! one self-contained HTML page that shows the robot in 3-D — frame, anchors and reach
//! boxes, platform, obstacles, cables coloured by tension (red where closer than D_min to
//! an obstacle), the paths, the reconfigurations along a run, and a workspace map as a
//! point cloud.
//!
//! The page embeds three.js (bundled, `src/view/three.min.js`), the viewer script
//! (`src/view/viewer.js`) and one JSON blob with everything it shows, computed here:
//! the page draws numbers, it does not compute them. `plan` and `run` files must carry the
//! fingerprint of this scene ([`super::fingerprint`]).

mod inputs;
mod page;
mod timeline;

use super::fingerprint::scene_fingerprint;
use super::{Failure, Output, SceneArg, load_scene};
use anyhow::{Context, anyhow};
use cdpr_collide::Collider;
use serde_json::json;
use std::path::{Path, PathBuf};

/// Arguments of `cdpr view`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    scene: SceneArg,
    /// The output of `cdpr plan SCENE --json`; `--plan` without a file plans here.
    #[arg(long, value_name = "PLAN.json")]
    plan: Option<Option<PathBuf>>,
    /// The output of `cdpr run SCENE --json`: the platform follows its points and the
    /// anchors move where it reconfigured them.
    #[arg(long, value_name = "RUN.json")]
    run: Option<PathBuf>,
    /// A workspace map (`poses`, `conditions`, optional `reconfigurable`), shown as a
    /// point cloud.
    #[arg(long, value_name = "WS.json")]
    workspace: Option<PathBuf>,
    /// The page to write (default: SCENE-view.html beside the scene).
    #[arg(short = 'o', long, value_name = "FILE")]
    output: Option<PathBuf>,
}

/// `dir/name-view.html` for `dir/name.json`.
fn default_output(scene: &Path) -> PathBuf {
    let stem = scene
        .file_stem()
        .map_or_else(|| "scene".into(), |s| s.to_string_lossy().into_owned());
    scene.with_file_name(format!("{stem}-view.html"))
}

/// Runs `cdpr view`.
pub fn run(args: &Args) -> Result<Output, Failure> {
    let file = &args.scene.scene;
    let doc = load_scene(file)?;
    let fingerprint = scene_fingerprint(&doc);
    let scene = doc.scene.clone();
    let cables = scene.robot.cable_count();
    let plan = match &args.plan {
        None => None,
        Some(None) => Some(inputs::plan_here(&doc, file)?),
        Some(Some(p)) => Some(inputs::read_plan(p, &fingerprint)?),
    };
    let run = args
        .run
        .as_deref()
        .map(|p| inputs::read_run(p, &fingerprint, &scene.robot))
        .transpose()?;
    let map = args
        .workspace
        .as_deref()
        .map(|p| inputs::read_workspace(p, &fingerprint))
        .transpose()?;
    let collider = Collider::from_scene(&scene).map_err(|e| anyhow!("{}: {e}", file.display()))?;
    let settings = timeline::Settings::of(&doc);
    let timeline = match (&run, &plan) {
        (Some(run), _) => timeline::Timeline::from_run(&scene.robot, run),
        (None, Some(plan)) if plan.path.is_some() => {
            timeline::Timeline::from_path(&scene, plan.path.as_deref().unwrap_or_default())
        }
        _ => timeline::Timeline::at_pose(&scene),
    };
    let evaluated = timeline.evaluate(&scene, &collider, &settings);
    let blob = page::Blob {
        scene: &scene,
        scene_file: file,
        fingerprint: &fingerprint,
        plan: plan.as_ref(),
        run: run.as_ref(),
        map: map.as_ref(),
        timeline: &timeline,
        evaluated,
        settings: &settings,
    }
    .to_json();
    let html = page::html(&scene.robot.name, &blob);
    let out = args.output.clone().unwrap_or_else(|| default_output(file));
    std::fs::write(&out, &html).with_context(|| format!("cannot write {}", out.display()))?;
    let summary = &blob["summary"];
    let json = json!({
        "status": "ok",
        "file": out.display().to_string(),
        "bytes": html.len(),
        "cables": cables,
        "obstacles": summary["obstacles"],
        "path_points": summary["pathPoints"],
        "reconfigurations": summary["reconfigurations"],
        "workspace_points": summary["workspacePoints"],
        "scene_fingerprint": fingerprint,
    });
    let human = format!("{} ({} kB)\n", out.display(), html.len().div_ceil(1024));
    Ok(Output { json, human })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_page_lies_beside_the_scene() {
        assert_eq!(
            default_output(Path::new("fixtures/s1_story.json")),
            PathBuf::from("fixtures/s1_story-view.html")
        );
        assert_eq!(
            default_output(Path::new("robot")),
            PathBuf::from("robot-view.html")
        );
    }
}
