//! `cdpr batch SCENE POSES.jsonl` (`-` for stdin): one JSON line out per line in, streamed.
//!
//! Each input line is `{"pose": [x, y, z]}` or `{"pose": [x, y, z, roll, pitch, yaw]}`,
//! optionally with `"tensions": [t1, …, tm]` (N). Each output line is
//! `{"line": k, "pose": [...], "j": [[...]], "tensions": [...], "feasible": bool,
//! "stiffness_min_eig": x, "clearance": x}` — `tensions` absent when none are feasible and
//! none were given, `stiffness_min_eig` absent without tensions, `clearance` (m, the least
//! signed distance of the platform and the cables to an obstacle) absent without
//! obstacles — or `{"line": k, "error": "...", "status": "bad_input"}`, and the run goes on.

use super::{load_scene, pose_json, rows};
use anyhow::{Context, anyhow, bail};
use cdpr_collide::Collider;
use cdpr_model::{Pose, Scene, StiffnessMeasure};
use cdpr_tension::{Method, TensionProblem};
use nalgebra::DVector;
use serde_json::{Value, json};
use std::io::{BufRead, BufReader, Write};
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `cdpr batch`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The scene file (JSON; see docs/scene-format.md).
    scene: PathBuf,
    /// The poses, one JSON object per line; `-` reads stdin.
    poses: String,
}

fn numbers(v: &Value, field: &str) -> anyhow::Result<Vec<f64>> {
    let a = v
        .as_array()
        .ok_or_else(|| anyhow!("`{field}`: not an array of numbers"))?;
    a.iter()
        .enumerate()
        .map(|(i, x)| {
            x.as_f64()
                .filter(|x| x.is_finite())
                .ok_or_else(|| anyhow!("`{field}[{i}]`: not a finite number"))
        })
        .collect()
}

fn evaluate(
    scene: &Scene,
    collider: Option<&Collider>,
    k: usize,
    text: &str,
) -> anyhow::Result<Value> {
    let v: Value = serde_json::from_str(text).map_err(|e| anyhow!("not a JSON object: {e}"))?;
    let p = numbers(
        v.get("pose").ok_or_else(|| anyhow!("`pose`: missing"))?,
        "pose",
    )?;
    let pose = match p[..] {
        [x, y, z] => Pose::from_array([x, y, z, 0.0, 0.0, 0.0]),
        [x, y, z, a, b, c] => Pose::from_array([x, y, z, a, b, c]),
        _ => bail!("`pose`: expected 3 or 6 numbers, got {}", p.len()),
    };
    let robot = &scene.robot;
    let j = robot.wrench_matrix(&pose).context("`pose`")?;
    let problem = TensionProblem::at_pose(robot, &pose, &scene.load).context("`pose`")?;
    let (tensions, feasible) = match v.get("tensions") {
        Some(t) => {
            let t = numbers(t, "tensions")?;
            if t.len() != robot.cable_count() {
                bail!(
                    "`tensions`: expected {} values, got {}",
                    robot.cable_count(),
                    t.len()
                );
            }
            let t = DVector::from_vec(t);
            let residual = (j.apply(&t)? + problem.wrench()).norm();
            let inside = robot
                .cables
                .iter()
                .zip(t.iter())
                .all(|(c, t)| *t >= c.t_min && *t <= c.t_max);
            let ok = inside && residual <= 1e-9 * (1.0 + t.norm());
            (Some(t), ok)
        }
        None => {
            let d = problem.distribute(Method::Clip, None).context("`pose`")?;
            (d.tensions.clone().filter(|_| d.feasible), d.feasible)
        }
    };
    let mut out = serde_json::Map::new();
    out.insert("line".into(), json!(k));
    out.insert("pose".into(), pose_json(&pose));
    out.insert("j".into(), rows(&j.to_dmatrix()));
    out.insert("feasible".into(), json!(feasible));
    if let Some(t) = &tensions {
        out.insert("tensions".into(), json!(t.as_slice()));
        let s = robot.stiffness(&pose, t).context("`tensions`")?;
        // A measure that does not converge is this line's error, never a `null`.
        let min_eig = s
            .try_measure(StiffnessMeasure::MinEigenvalue)
            .context("`stiffness_min_eig`")?;
        out.insert("stiffness_min_eig".into(), json!(min_eig));
    }
    if let Some(c) = collider {
        let mut d = c.platform(&pose)?.map(|n| n.distance());
        for n in c.cables(robot, &pose)?.into_iter().flatten() {
            d = Some(d.map_or(n.distance(), |x: f64| x.min(n.distance())));
        }
        if let Some(d) = d {
            out.insert("clearance".into(), json!(d));
        }
    }
    Ok(Value::Object(out))
}

/// Runs `cdpr batch`: exit 0 when every line was read, 2 for a bad scene or file.
pub fn run(args: &Args) -> ExitCode {
    let setup = || -> anyhow::Result<(Scene, Option<Collider>, Box<dyn BufRead>)> {
        let scene = load_scene(&args.scene)?.scene;
        let collider = if scene.obstacles.is_empty() {
            None
        } else {
            Some(Collider::from_scene(&scene).with_context(|| args.scene.display().to_string())?)
        };
        let input: Box<dyn BufRead> = if args.poses == "-" {
            Box::new(BufReader::new(std::io::stdin()))
        } else {
            let f = std::fs::File::open(&args.poses)
                .with_context(|| format!("POSES: cannot open {}", args.poses))?;
            Box::new(BufReader::new(f))
        };
        Ok((scene, collider, input))
    };
    let (scene, collider, input) = match setup() {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: {e:#}");
            return ExitCode::from(2);
        }
    };
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    for (i, line) in input.lines().enumerate() {
        let k = i + 1;
        let value = match line
            .map_err(anyhow::Error::from)
            .and_then(|l| evaluate(&scene, collider.as_ref(), k, &l))
        {
            Ok(v) => v,
            Err(e) => {
                json!({"line": k, "error": format!("line {k}: {e:#}"), "status": "bad_input"})
            }
        };
        if writeln!(out, "{value}").and_then(|_| out.flush()).is_err() {
            return ExitCode::SUCCESS;
        }
    }
    ExitCode::SUCCESS
}
