//! Tensions and static feasibility: `cdpr tension`'s object, the vectorised verdicts
//! with their margins, and the vectorised tensions.

use super::{BadInput, Pose, SceneFile, per_pose};
use cdpr_tension::{
    Distribution, Method, Policy, TensionError, TensionProblem, is_feasible_at_pose,
};
use cdpr_workspace::{Condition, StaticFeasibility};
use serde_json::{Value, json};

/// The method named `text` (a [`Method::name`] or alias, `_` read as `-`; default `clip`).
fn method(text: Option<&str>) -> Result<Method, BadInput> {
    text.map_or(Ok(Method::Clip), |t| {
        t.replace('_', "-")
            .parse()
            .map_err(|e| BadInput::at("method", e))
    })
}

/// The policy named `text` (a [`Policy::name`] or alias, `_` read as `-`).
fn policy(text: Option<&str>) -> Result<Option<Policy>, BadInput> {
    text.map(|t| {
        t.replace('_', "-")
            .parse()
            .map_err(|e| BadInput::at("policy", e))
    })
    .transpose()
}

/// What `cdpr tension --json` prints, as its JSON object.
///
/// # Errors
/// A bad method or policy name, a policy that does not fit, a pose where a cable has
/// zero length. An infeasible pose is not an error: its `status` says `infeasible`.
///
/// # Example
/// ```
/// use cdpr_py::core;
/// let scene = core::scene_from_json(cdpr_model::examples::S2_IPANEMA1).unwrap();
/// let pose = core::default_pose(&scene).unwrap();
/// let d = core::tension(&scene, &pose, None, None).unwrap();
/// assert_eq!((d["status"].as_str(), d["redundancy"].as_u64()), (Some("ok"), Some(2)));
/// assert!(d["polygon"].as_array().unwrap().len() >= 3); // r = 2: the tension polygon
/// ```
pub fn tension(
    file: &SceneFile,
    pose: &Pose,
    method_name: Option<&str>,
    policy_name: Option<&str>,
) -> Result<Value, BadInput> {
    let scene = &file.scene;
    let (method, policy) = (method(method_name)?, policy(policy_name)?);
    let ns = match TensionProblem::at_pose(&scene.robot, pose, &scene.load) {
        Ok(ns) => ns,
        Err(e @ TensionError::RankDeficient { .. }) => {
            return Ok(json!({ "status": "rank_deficient", "feasible": false,
                              "pose": pose.to_array(), "error": e.to_string() }));
        }
        Err(e) => return Err(BadInput::at("pose", e)),
    };
    if let (Method::ClosedForm | Method::ImprovedClosedForm, Some(p)) = (method, policy) {
        return Err(BadInput {
            message: format!(
                "policy {}: the {} method picks the tensions itself; policy applies to method pairwise, clip and qp",
                p.name(),
                method.name()
            ),
            path: Some("policy".into()),
        });
    }
    let policy = policy.or_else(|| Policy::default_for_method(method, ns.redundancy()));
    match ns.clone().distribute(method, policy) {
        Ok(d) => Ok(distribution_json(&d, pose)),
        Err(e @ TensionError::ClosedFormFailed { .. }) => {
            let mut v = base_json(&ns, method, pose);
            v["status"] = json!("closed_form_failed");
            v["feasible"] = json!(ns.is_feasible());
            v["tensions"] = Value::Null;
            v["error"] = json!(e.to_string());
            Ok(v)
        }
        Err(e @ TensionError::QpStalled { .. }) => {
            Ok(json!({ "status": "qp_stalled", "pose": pose.to_array(), "error": e.to_string() }))
        }
        Err(e) => Err(BadInput::at("policy/method", e)),
    }
}

fn base_json(ns: &TensionProblem, method: Method, pose: &Pose) -> Value {
    let (t_p, basis) = (ns.null_space().t_particular(), ns.null_space().basis());
    let rows: Vec<Vec<f64>> = basis
        .row_iter()
        .map(|r| r.iter().copied().collect())
        .collect();
    json!({ "pose": pose.to_array(), "method": method.name(), "cables": ns.cable_count(),
            "redundancy": ns.redundancy(), "t_particular": t_p.as_slice(),
            "null_basis": rows, "t_min": ns.t_min().as_slice(), "t_max": ns.t_max().as_slice(),
            "wrench": ns.wrench().as_slice() })
}

fn distribution_json(d: &Distribution, pose: &Pose) -> Value {
    let mut v = base_json(&d.problem, d.method, pose);
    let active: Vec<Value> = d
        .active
        .iter()
        .map(|a| json!({ "cable": a.cable, "bound": a.bound }))
        .collect();
    let extra = json!({
        "status": if d.feasible { "ok" } else { "infeasible" },
        "feasible": d.feasible,
        "policy": d.policy.map(Policy::name),
        "interval": d.interval.map(|iv| [iv.lo, iv.hi]),
        "polygon": d.polygon.as_ref().map(|p| p.vertices.clone()),
        "polygon_area": d.polygon.as_ref().map(|p| p.area()),
        "centroid": d.centroid,
        "lambda": d.lambda.as_ref().map(|l| l.as_slice().to_vec()),
        "tensions": d.tensions.as_ref().map(|t| t.as_slice().to_vec()),
        "active": active,
    });
    if let (Some(o), Value::Object(e)) = (v.as_object_mut(), extra) {
        o.extend(e);
    }
    v
}

/// Static feasibility at every pose: whether tensions within the bounds balance the
/// scene's gravity and load (`is_feasible_at_pose`), and with `with_margin` the margin
/// `μ = max { s : J·t + w = 0, t_min + s ≤ t ≤ t_max − s }` in N, the largest least slack
/// to a bound over the balancing tensions (≥ 0 where feasible, ≤ 0 where not: how much
/// the bounds would have to widen): the workspace layer's exact margin
/// (`cdpr_workspace::StaticFeasibility`, the same numbers as `cdpr workspace`), moved to
/// 0 in the rare case that its sign and the verdict disagree (within the verdict's
/// tolerance, 1e-12 × the scale); `−∞` where `J` loses rank.
///
/// # Errors
/// A pose at which a cable has zero length (as `cdpr tension`, exit 2).
///
/// # Example
/// ```
/// use cdpr_py::core;
/// let scene = core::scene_from_json(cdpr_model::examples::S2_IPANEMA1).unwrap();
/// let inside = core::default_pose(&scene).unwrap();
/// let far = core::pose(&[0.1, 0.1, 5.0], "pose").unwrap(); // 5 m down: the cables cannot hold it
/// let out = core::static_feasibility(&scene, &[inside, far], true).unwrap();
/// assert!(out[0].0 && out[0].1 > 0.0);
/// assert!(!out[1].0 && out[1].1 < 0.0);
/// ```
pub fn static_feasibility(
    file: &SceneFile,
    poses: &[Pose],
    with_margin: bool,
) -> Result<Vec<(bool, f64)>, BadInput> {
    let (scene, robot) = (&file.scene, &file.scene.robot);
    let condition = StaticFeasibility::new(robot, &scene.load);
    per_pose(poses, |p| {
        let feasible = match is_feasible_at_pose(robot, p, &scene.load) {
            Ok(f) => f,
            Err(TensionError::RankDeficient { .. }) => return Ok((false, f64::NEG_INFINITY)),
            Err(e) => return Err(e.to_string()),
        };
        if !with_margin {
            return Ok((feasible, 0.0));
        }
        let margin = condition.evaluate(p).margin;
        Ok((
            feasible,
            if feasible {
                margin.max(0.0)
            } else {
                margin.min(0.0)
            },
        ))
    })
}

/// The tensions of [`tension`] at every pose (`m` per pose, N), `None` where none exist
/// (infeasible, rank-deficient `J`, a failing closed form).
///
/// # Errors
/// As [`tension`], naming the pose (`poses[i]`).
///
/// # Example
/// ```
/// use cdpr_py::core;
/// let scene = core::scene_from_json(cdpr_model::examples::S1_STORY).unwrap();
/// let poses = [core::pose(&[1.0, 0.75, 1.0], "p").unwrap(), core::pose(&[1.0, 0.75, 1e-3], "p").unwrap()];
/// let t = core::tensions(&scene, &poses, None, None).unwrap();
/// assert_eq!(t[0].as_ref().map(Vec::len), Some(4));
/// assert!(t[1].is_none()); // 1 mm below the anchors: flat cables cannot hold 5 kg
/// ```
pub fn tensions(
    file: &SceneFile,
    poses: &[Pose],
    method_name: Option<&str>,
    policy_name: Option<&str>,
) -> Result<Vec<Option<Vec<f64>>>, BadInput> {
    let (method, policy) = (method(method_name)?, policy(policy_name)?);
    // A policy that does not fit the robot fails at every pose alike: say so once.
    let settings_error = |e: &TensionError| {
        matches!(
            e,
            TensionError::Redundancy { .. } | TensionError::Unsupported { .. }
        )
    };
    let out = per_pose(poses, |p| {
        let scene = &file.scene;
        let d = TensionProblem::at_pose(&scene.robot, p, &scene.load)
            .and_then(|problem| problem.distribute(method, policy));
        match d {
            Ok(d) => Ok(Ok(d.tensions.map(|t| t.as_slice().to_vec()))),
            Err(e) if settings_error(&e) => Ok(Err(e.to_string())),
            Err(
                TensionError::RankDeficient { .. }
                | TensionError::ClosedFormFailed { .. }
                | TensionError::QpStalled { .. },
            ) => Ok(Ok(None)),
            Err(e) => Err(e.to_string()),
        }
    })?;
    out.into_iter()
        .map(|r| r.map_err(|e| BadInput::at("policy/method", e)))
        .collect()
}
