//! `cdpr workspace … --reconfigurable`: the reconfigurable workspace on the same grid —
//! per pose `fixed`, `after_reconfiguration`, `none_found` or `proven_none`, and the
//! anchors found (`[]` where none were: the output never holds `null`) — added to the
//! map's JSON and summary.

use super::Failure;
use anyhow::anyhow;
use cdpr_collide::Collider;
use cdpr_model::budget::Budget;
use cdpr_scene::SceneFile;
use cdpr_workspace::reconfigurable::AnchorClearances;
use cdpr_workspace::{
    ConditionName, PositionGrid, Reconfigurability, ReconfigurableWorkspace, SearchSettings,
    WorkspaceError,
};
use serde_json::{Value, json};

/// The conditions the reconfigurable workspace can judge: static feasibility, and
/// optionally interference-freedom.
fn wants_interference(names: &[ConditionName]) -> Result<bool, Failure> {
    if let Some(other) = names
        .iter()
        .find(|n| !matches!(n, ConditionName::Static | ConditionName::Interference))
    {
        return Err(anyhow!(
            "--reconfigurable: supports the conditions static and interference, not `{}`",
            other.name()
        )
        .into());
    }
    if !names.contains(&ConditionName::Static) {
        return Err(anyhow!("--reconfigurable: needs the condition static").into());
    }
    Ok(names.contains(&ConditionName::Interference))
}

/// Maps the reconfigurable workspace over `grid` and adds `reconfigurable` (N names),
/// `anchors` (N entries: m × 3 for `fixed` and `after_reconfiguration`, the empty list `[]`
/// for `none_found` and `proven_none`), `reconfigurable_volume_m3`,
/// `fixed_volume_m3` and `reconfigurable_elapsed_ms` to `json`, a line to `human`.
/// The search takes the scene's `reconfig.seed`; the budget is the map's own, already
/// started (`--time-limit`, `workspace_analysis.time_limit`: one limit for the whole
/// command, not one per part).
///
/// # Errors
/// Bad input (exit 2) for conditions it cannot judge or a scene whose obstacles the
/// collider refuses; no solution (exit 1, status `time_limit`, the reason naming the
/// reconfigurable map) when the budget runs out.
pub fn extend(
    file: &SceneFile,
    grid: &PositionGrid,
    conditions: &[ConditionName],
    budget: &Budget,
    (json, human): (&mut Value, &mut String),
) -> Result<(), Failure> {
    let interference = wants_interference(conditions)?;
    let scene = &file.scene;
    let collider = Collider::from_scene(scene).map_err(|e| anyhow!("obstacles: {e}"))?;
    let clearances = file.clearances();
    let reconfig = file.reconfig_settings();
    let mut w = ReconfigurableWorkspace::new(&scene.robot, &scene.load);
    w.search = SearchSettings {
        seed: reconfig.seed,
        ..SearchSettings::default()
    };
    if interference {
        w.interference = Some(AnchorClearances {
            collider: &collider,
            clearances,
        });
    }
    let start = std::time::Instant::now();
    let map = match w.map(grid, 1e-6, budget) {
        Ok(m) => m,
        Err(e @ WorkspaceError::TimeLimit { .. }) => {
            return Err(Failure::NoSolution {
                reason: e.to_string(),
                json: json!({ "status": "time_limit", "reason": e.to_string() }),
            });
        }
        Err(e) => return Err(anyhow!("{e}").into()),
    };
    let elapsed = start.elapsed().as_secs_f64();
    let classes: Vec<&str> = map.outcomes.iter().map(|o| o.class.name()).collect();
    let anchors: Vec<Value> = map
        .outcomes
        .iter()
        .map(|o| match &o.anchors {
            Some(a) => json!(a.iter().map(|v| [v.x, v.y, v.z]).collect::<Vec<_>>()),
            // No anchors: an empty list (never `null`), the class saying why.
            None => json!([]),
        })
        .collect();
    let count = |c: Reconfigurability| map.outcomes.iter().filter(|o| o.class == c).count();
    if let Value::Object(obj) = json {
        obj.insert("reconfigurable".into(), json!(classes));
        obj.insert("anchors".into(), Value::Array(anchors));
        obj.insert("fixed_volume_m3".into(), json!(map.fixed.volume_m3));
        obj.insert(
            "reconfigurable_volume_m3".into(),
            json!(map.reconfigurable.volume_m3),
        );
        obj.insert("reconfigurable_elapsed_ms".into(), json!(elapsed * 1e3));
    }
    human.push_str(&format!(
        "reconfigurable ({}): volume {:.6} m³ against {:.6} m³ with the initial anchors; \
         {} fixed, {} after reconfiguration, {} none found, {} proven none; {:.3} ms per pose\n",
        if interference {
            "static, interference"
        } else {
            "static"
        },
        map.reconfigurable.volume_m3,
        map.fixed.volume_m3,
        count(Reconfigurability::Fixed),
        count(Reconfigurability::AfterReconfiguration),
        count(Reconfigurability::NoneFound),
        count(Reconfigurability::ProvenNone),
        elapsed * 1e3 / grid.len() as f64,
    ));
    Ok(())
}
