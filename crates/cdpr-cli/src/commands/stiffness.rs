//! `cdpr stiffness SCENE --pose P [--tensions t1,…,tm|auto]`: K₁, K₂ and K in twist
//! coordinates.

use super::{
    Failure, Output, PoseArg, SceneArg, format_matrix, load_scene, parse_numbers, pose_json, rows,
};
use anyhow::{anyhow, bail};
use cdpr_model::{CableLength, ModelError, Pose, StiffnessMeasure, limits};
use cdpr_scene::SceneFile;
use cdpr_tension::TensionProblem;
use nalgebra::DVector;
use serde_json::json;

/// Arguments of `cdpr stiffness`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    scene: SceneArg,
    #[command(flatten)]
    pose: PoseArg,
    /// Cable tensions in newtons, one per cable: `t1,…,tm`; `auto` (the default): the
    /// tensions the scene's tension policy (`reconfig.tension_policy`) picks at the pose.
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "T1,...,TM|auto",
        default_value = "auto"
    )]
    tensions: String,
    /// Length used in the cable spring constant k = EA / l.
    #[arg(long, value_enum, default_value = "current")]
    cable_length: CableLengthArg,
}

#[derive(Debug, Clone, Copy, clap::ValueEnum)]
enum CableLengthArg {
    /// The current length l.
    Current,
    /// The unstretched length l0 = l·EA/(EA + t).
    Unstretched,
}

/// Runs `cdpr stiffness`.
pub fn run(args: &Args) -> Result<Output, Failure> {
    let file = load_scene(&args.scene.scene)?;
    let scene = &file.scene;
    let pose = args.pose.resolve(scene)?;
    let robot = &scene.robot;
    let t = if args.tensions.trim() == "auto" {
        policy_tensions(&file, &pose)?
    } else {
        parse_tensions(&args.tensions, robot.cable_count())?
    };
    let length = match args.cable_length {
        CableLengthArg::Current => CableLength::Current,
        CableLengthArg::Unstretched => CableLength::Unstretched,
    };
    let k = robot
        .stiffness_with(&pose, &t, length)
        .map_err(|e| match e {
            // The scene's fault, not the pose's.
            ModelError::MissingEa { .. } => {
                anyhow::Error::new(e).context(args.scene.scene.display().to_string())
            }
            e => anyhow::Error::new(e).context(args.pose.blame()),
        })?;
    let total = k.total();
    let euler = k.to_euler();
    let measure = |m| k.try_measure(m).map_err(|e| Failure::BadInput(e.into()));
    let (frobenius, spectral, min_eig) = (
        measure(StiffnessMeasure::Frobenius)?,
        measure(StiffnessMeasure::Spectral)?,
        measure(StiffnessMeasure::MinEigenvalue)?,
    );
    let measures = json!({
        "frobenius": frobenius,
        "spectral": spectral,
        "min_eigenvalue": min_eig,
    });
    let json = json!({
        "status": "ok",
        "pose": pose_json(&pose),
        "tensions": t.as_slice(),
        "coordinates": "twist (dp, dtheta); k_euler uses Euler-angle rates",
        "k1": rows(&k.k1),
        "k2": rows(&k.k2),
        "k": rows(&total),
        "k_euler": rows(&euler.total()),
        "measures": measures,
    });
    let human = format!(
        "stiffness at pose {pose} (twist coordinates):\nK1 (pose stiffness):\n{}K2 (cable stiffness):\n{}K = K1 + K2:\n{}‖K‖_F = {:.6e}, spectral = {:.6e}, min eig (sym) = {:.6e}\n",
        format_matrix(&k.k1),
        format_matrix(&k.k2),
        format_matrix(&total),
        frobenius,
        spectral,
        min_eig,
    );
    Ok(Output { json, human })
}

/// The tensions the scene's tension policy picks at `pose` (`--tensions auto`), with the
/// method that policy works with ([`super::tension::method_for`]).
fn policy_tensions(file: &SceneFile, pose: &Pose) -> Result<DVector<f64>, Failure> {
    let scene = &file.scene;
    let policy = file.reconfig_settings().tension_policy;
    let method = super::tension::method_for(policy);
    let d = TensionProblem::at_pose(&scene.robot, pose, &scene.load)
        .and_then(|p| p.distribute(method, Some(policy)))
        .map_err(|e| Failure::BadInput(anyhow!("--tensions auto at pose {pose}: {e}")))?;
    d.tensions.ok_or_else(|| Failure::NoSolution {
        reason: format!(
            "--tensions auto: no tensions within the bounds balance the wrench at pose {pose} (policy {})",
            policy.name()
        ),
        json: json!({ "status": "infeasible", "feasible": false, "pose": pose_json(pose),
                      "policy": policy.name() }),
    })
}

/// Parses `--tensions`: `m` finite, non-negative numbers (N).
pub fn parse_tensions(text: &str, m: usize) -> anyhow::Result<DVector<f64>> {
    let t = parse_numbers(text, "tensions")?;
    for (i, v) in t.iter().enumerate() {
        if !(0.0..=limits::TENSION.max).contains(v) && *v >= 0.0 {
            bail!(
                "--tensions: entry {} must be in [0, {:e}] N, got {v:e}",
                i + 1,
                limits::TENSION.max
            );
        }
    }
    if t.len() != m {
        bail!(
            "--tensions: expected {m} values (one per cable), got {}",
            t.len()
        );
    }
    if let Some(i) = t.iter().position(|v| *v < 0.0) {
        bail!(
            "--tensions: entry {} is negative; cables can only pull",
            i + 1
        );
    }
    Ok(DVector::from_vec(t))
}
