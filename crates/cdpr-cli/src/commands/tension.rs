//! `cdpr tension SCENE --pose P [--method …] [--policy …]`: the tension distribution —
//! `t_p`, the null-space basis `N`, the feasible interval (r = 1) or tension polygon and
//! its centroid (r = 2), and the chosen tensions.

use super::{Failure, Output, PoseArg, SceneArg, format_matrix, load_scene, pose_json, rows};
use anyhow::anyhow;
use cdpr_tension::{Distribution, Method, NullSpace, Policy, TensionError, distribute};
use serde_json::{Value, json};

/// Arguments of `cdpr tension`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    scene: SceneArg,
    #[command(flatten)]
    pose: PoseArg,
    /// How the feasible set (or the tensions) is computed.
    #[arg(long, value_enum, default_value = "clip")]
    method: MethodArg,
    /// Which feasible tensions to pick. Default: centroid for r = 2, interval midpoint
    /// for r = 1, min-norm otherwise.
    #[arg(long, value_enum)]
    policy: Option<PolicyArg>,
}

#[derive(Debug, Clone, Copy, clap::ValueEnum)]
enum MethodArg {
    /// P2's polygon: pairwise line intersections ordered by Graham's scan (r = 2).
    Cui,
    /// The polygon by half-plane clipping (r = 2).
    Clip,
    /// The exact QP (dual active set), any redundancy.
    Qp,
    /// The closed-form method (may fail while tensions exist).
    ClosedForm,
    /// The improved closed-form method of Pott et al.
    ImprovedClosedForm,
}

#[derive(Debug, Clone, Copy, clap::ValueEnum)]
enum PolicyArg {
    /// The polygon's centroid (P2 eqs. 30-31).
    Centroid,
    /// The least 2-norm of the tensions.
    MinNorm,
    /// The least sum of the tensions.
    MinSum,
    /// The midpoint of the feasible interval (r = 1).
    IntervalMidpoint,
    /// The tensions nearest to the middle of the bounds.
    NearestMid,
}

impl From<MethodArg> for Method {
    fn from(m: MethodArg) -> Self {
        match m {
            MethodArg::Cui => Method::Cui,
            MethodArg::Clip => Method::Clip,
            MethodArg::Qp => Method::Qp,
            MethodArg::ClosedForm => Method::ClosedForm,
            MethodArg::ImprovedClosedForm => Method::ImprovedClosedForm,
        }
    }
}

impl From<PolicyArg> for Policy {
    fn from(p: PolicyArg) -> Self {
        match p {
            PolicyArg::Centroid => Policy::Centroid,
            PolicyArg::MinNorm => Policy::MinNorm,
            PolicyArg::MinSum => Policy::MinSum,
            PolicyArg::IntervalMidpoint => Policy::IntervalMidpoint,
            PolicyArg::NearestMid => Policy::NearestMid,
        }
    }
}

/// What every answer shows, feasible or not.
fn base_json(ns: &NullSpace, method: Method, pose: &cdpr_model::Pose) -> Value {
    json!({
        "pose": pose_json(pose),
        "method": method.name(),
        "cables": ns.cable_count(),
        "redundancy": ns.redundancy(),
        "t_particular": ns.t_particular.as_slice(),
        "null_basis": rows(&ns.basis),
        "t_min": ns.t_min.as_slice(),
        "t_max": ns.t_max.as_slice(),
        "wrench": ns.wrench.as_slice(),
    })
}

fn distribution_json(d: &Distribution, pose: &cdpr_model::Pose) -> Value {
    let mut v = base_json(&d.null_space, d.method, pose);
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
    let ns = &d.null_space;
    let mut s = format!(
        "tension distribution at pose {pose}: {} cables, redundancy r = {}, method {}{}\n",
        ns.cable_count(),
        ns.redundancy(),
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
    s.push_str(&format!("wrench w: {}\n", list(ns.wrench.as_slice())));
    s.push_str(&format!(
        "t_particular (N): {}\n",
        list(ns.t_particular.as_slice())
    ));
    if ns.redundancy() > 0 {
        s.push_str(&format!(
            "null-space basis N ({} x {}):\n{}",
            ns.basis.nrows(),
            ns.basis.ncols(),
            format_matrix(&ns.basis)
        ));
    }
    if let Some(iv) = &d.interval {
        s.push_str(&format!(
            "feasible interval: [{:.4}, {:.4}] N\n",
            iv.lo, iv.hi
        ));
    }
    if let Some(p) = &d.polygon {
        s.push_str(&format!(
            "tension polygon: {} vertices, area {:.4} N^2\n",
            p.vertices.len(),
            p.area()
        ));
        for v in &p.vertices {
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
    let method = Method::from(args.method);
    let ns = match NullSpace::at_pose(&scene.robot, &pose, &scene.load) {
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
    match distribute(ns.clone(), method, args.policy.map(Policy::from)) {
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
