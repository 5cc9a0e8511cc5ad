//! `cdpr tension SCENE --pose P [--method …] [--policy …]`: the tension distribution —
//! `t_p`, the null-space basis `N`, the feasible interval (r = 1) or tension polygon and
//! its centroid (r = 2), and the chosen tensions.

use super::{Failure, Output, PoseArg, SceneArg, format_matrix, load_scene, pose_json, rows};
use anyhow::anyhow;
use cdpr_tension::{Distribution, Method, Policy, TensionError, TensionProblem};
use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use serde_json::{Value, json};
use std::str::FromStr;

/// Arguments of `cdpr tension`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    scene: SceneArg,
    #[command(flatten)]
    pose: PoseArg,
    /// How the feasible set (or the tensions) is computed.
    #[arg(long, default_value = "clip",
          value_parser = named(&Method::ALL, Method::name, Method::aliases, Method::description))]
    method: Method,
    /// Which feasible tensions to pick. Default: centroid for r = 2, interval midpoint
    /// for r = 1, min-norm otherwise.
    #[arg(long,
          value_parser = named(&Policy::ALL, Policy::name, Policy::aliases, Policy::description))]
    policy: Option<Policy>,
}

/// A parser that offers `all` by name (with aliases and help) and reads the chosen one
/// with `T`'s [`FromStr`]: the tension crate's own names, not a copy of its enums.
fn named<T>(
    all: &[T],
    name: fn(T) -> &'static str,
    aliases: fn(T) -> &'static [&'static str],
    help: fn(T) -> &'static str,
) -> impl TypedValueParser<Value = T>
where
    T: Copy + FromStr + Send + Sync + 'static,
    T::Err: std::error::Error + Send + Sync + 'static,
{
    let values = all.iter().map(|&v| {
        PossibleValue::new(name(v))
            .aliases(aliases(v))
            .help(help(v))
    });
    PossibleValuesParser::new(values).try_map(|s| s.parse::<T>())
}

/// The method a policy works with when the user names none: the exact QP for the
/// policies that are QPs (min-norm, nearest-mid, min-sum), half-plane clipping for the
/// geometric ones (centroid, interval midpoint).
pub fn method_for(policy: Policy) -> Method {
    match policy {
        Policy::MinNorm | Policy::NearestMid | Policy::MinSum => Method::Qp,
        Policy::Centroid | Policy::IntervalMidpoint => Method::Clip,
    }
}

/// What every answer shows, feasible or not.
fn base_json(p: &TensionProblem, method: Method, pose: &cdpr_model::Pose) -> Value {
    json!({
        "pose": pose_json(pose),
        "method": method.name(),
        "cables": p.cable_count(),
        "redundancy": p.redundancy(),
        "t_particular": p.null_space().t_particular().as_slice(),
        "null_basis": rows(p.null_space().basis()),
        "t_min": p.t_min().as_slice(),
        "t_max": p.t_max().as_slice(),
        "wrench": p.wrench().as_slice(),
    })
}

fn distribution_json(d: &Distribution, pose: &cdpr_model::Pose) -> Value {
    let mut v = base_json(&d.problem, d.method, pose);
    let o = v.as_object_mut().expect("an object");
    o.insert(
        "status".into(),
        json!(if d.feasible { "ok" } else { "infeasible" }),
    );
    o.insert("feasible".into(), json!(d.feasible));
    o.insert("policy".into(), json!(d.policy.map(Policy::name)));
    o.insert(
        "interval".into(),
        json!(d.interval.map(|iv| [iv.lo, iv.hi])),
    );
    o.insert(
        "polygon".into(),
        json!(d.polygon.as_ref().map(|p| p.vertices.clone())),
    );
    o.insert(
        "polygon_area".into(),
        json!(d.polygon.as_ref().map(|p| p.area())),
    );
    o.insert("centroid".into(), json!(d.centroid));
    o.insert(
        "lambda".into(),
        json!(d.lambda.as_ref().map(|l| l.as_slice().to_vec())),
    );
    o.insert(
        "tensions".into(),
        json!(d.tensions.as_ref().map(|t| t.as_slice().to_vec())),
    );
    o.insert(
        "active".into(),
        json!(
            d.active
                .iter()
                .map(|a| json!({ "cable": a.cable, "bound": a.bound }))
                .collect::<Vec<_>>()
        ),
    );
    super::absent_if_null(
        v,
        &[
            "policy",
            "interval",
            "polygon",
            "polygon_area",
            "centroid",
            "lambda",
            "tensions",
        ],
    )
}

fn human(d: &Distribution, pose: &cdpr_model::Pose) -> String {
    let p = &d.problem;
    let mut s = format!(
        "tension distribution at pose {pose}: {} cables, redundancy r = {}, method {}{}\n",
        p.cable_count(),
        p.redundancy(),
        d.method.name(),
        d.policy
            .map(|p| format!(", policy {}", p.name()))
            .unwrap_or_default()
    );
    let list = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x:.4}"))
            .collect::<Vec<_>>()
            .join(" ")
    };
    let (t_p, basis) = (p.null_space().t_particular(), p.null_space().basis());
    s.push_str(&format!("wrench w: {}\n", list(p.wrench().as_slice())));
    s.push_str(&format!("t_particular (N): {}\n", list(t_p.as_slice())));
    if p.redundancy() > 0 {
        s.push_str(&format!(
            "null-space basis N ({} x {}):\n{}",
            basis.nrows(),
            basis.ncols(),
            format_matrix(basis)
        ));
    }
    if let Some(iv) = &d.interval {
        s.push_str(&format!(
            "feasible interval: [{:.4}, {:.4}] N\n",
            iv.lo, iv.hi
        ));
    }
    if let Some(poly) = &d.polygon {
        s.push_str(&format!(
            "tension polygon: {} vertices, area {:.4} N^2\n",
            poly.vertices.len(),
            poly.area()
        ));
        for v in &poly.vertices {
            s.push_str(&format!("  [{:.4}, {:.4}]\n", v[0], v[1]));
        }
    }
    if let Some(c) = d.centroid {
        s.push_str(&format!("centroid: [{:.4}, {:.4}] N\n", c[0], c[1]));
    }
    match &d.tensions {
        Some(t) => s.push_str(&format!("tensions (N): {}\n", list(t.as_slice()))),
        None => s.push_str("infeasible: no tensions within the bounds balance the wrench\n"),
    }
    s
}

/// Runs `cdpr tension`.
pub fn run(args: &Args) -> Result<Output, Failure> {
    let file = load_scene(&args.scene.scene)?;
    let scene = &file.scene;
    let pose = args.pose.resolve(scene)?;
    let method = args.method;
    let ns = match TensionProblem::at_pose(&scene.robot, &pose, &scene.load) {
        Ok(ns) => ns,
        Err(e @ TensionError::RankDeficient { .. }) => {
            return Err(Failure::NoSolution {
                reason: e.to_string(),
                json: json!({ "status": "rank_deficient", "feasible": false,
                              "pose": pose_json(&pose), "error": e.to_string() }),
            });
        }
        Err(e) => return Err(Failure::BadInput(anyhow!("{}: {e}", args.pose.blame()))),
    };
    if let (Method::ClosedForm | Method::ImprovedClosedForm, Some(p)) = (method, args.policy) {
        return Err(Failure::BadInput(anyhow!(
            "--policy {}: the {} method picks the tensions itself; --policy applies to --method pairwise, clip and qp",
            p.name(),
            method.name()
        )));
    }
    let policy = args
        .policy
        .or_else(|| Policy::default_for_method(method, ns.redundancy()));
    match ns.clone().distribute(method, policy) {
        Ok(d) if d.feasible => Ok(Output {
            json: distribution_json(&d, &pose),
            human: human(&d, &pose),
        }),
        Ok(d) => Err(Failure::NoSolution {
            reason: format!(
                "no tensions within the bounds balance the wrench at pose {pose} (method {})",
                method.name()
            ),
            json: distribution_json(&d, &pose),
        }),
        Err(e @ TensionError::ClosedFormFailed { .. }) => {
            let mut v = base_json(&ns, method, &pose);
            let o = v.as_object_mut().expect("an object");
            o.insert("status".into(), json!("closed_form_failed"));
            o.insert("feasible".into(), json!(ns.is_feasible()));
            o.insert("error".into(), json!(e.to_string()));
            Err(Failure::NoSolution {
                reason: e.to_string(),
                json: v,
            })
        }
        Err(e @ TensionError::QpStalled { .. }) => Err(Failure::NoSolution {
            reason: e.to_string(),
            json: json!({ "status": "qp_stalled", "pose": pose_json(&pose), "error": e.to_string() }),
        }),
        Err(e) => Err(Failure::BadInput(anyhow!("--policy/--method: {e}"))),
    }
}
