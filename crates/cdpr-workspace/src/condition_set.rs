//! The conditions a map is asked for, built from their names: the one place a
//! [`ConditionName`] becomes a [`Condition`] (`cdpr workspace` and the Python binding both
//! build theirs here).

use crate::closure::WrenchClosure;
use crate::condition::Condition;
use crate::error::WorkspaceError;
use crate::interference::Interference;
use crate::settings::ConditionName;
use crate::static_feasibility::{StaticFeasibility, WrenchFeasibility, WrenchSet};
use crate::stiffness::StiffnessCondition;
use cdpr_collide::{Clearances, CollideError, Collider};
use cdpr_model::{Load, Robot, Scene};
use cdpr_tension::Policy;

/// What the conditions are built from (a scene file's parts and a caller's overrides).
#[derive(Debug, Clone, Copy)]
pub struct ConditionInputs<'a> {
    /// The robot.
    pub robot: &'a Robot,
    /// The load besides gravity (N, N·m).
    pub load: &'a Load,
    /// The tension policy of `stiffness` (the scene's `reconfig.tension_policy`).
    pub tension_policy: Policy,
    /// The least eigenvalue of `K` that `stiffness` asks for, N/m.
    pub stiffness_threshold: f64,
    /// The wrench set of `wrench-feasible` (needed only by it).
    pub wrench_set: Option<&'a WrenchSet>,
    /// The scene's obstacles and platform for `interference` (needed only by it; see
    /// [`ConditionSet::collider`]).
    pub collider: Option<&'a Collider>,
    /// The clearances of `interference`, m.
    pub clearances: Clearances,
}

/// The named conditions, built once, in the order named.
pub struct ConditionSet<'a> {
    names: Vec<ConditionName>,
    built: Vec<Box<dyn Condition + 'a>>,
}

impl std::fmt::Debug for ConditionSet<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ConditionSet")
            .field("names", &self.names)
            .finish()
    }
}

impl<'a> ConditionSet<'a> {
    /// The collider `interference` needs, built from `scene` only when `names` holds it.
    ///
    /// # Errors
    /// The scene's platform box or obstacles cannot be turned into shapes.
    pub fn collider(
        names: &[ConditionName],
        scene: &Scene,
    ) -> Result<Option<Collider>, CollideError> {
        if names.contains(&ConditionName::Interference) {
            Collider::from_scene(scene).map(Some)
        } else {
            Ok(None)
        }
    }

    /// Builds every condition of `names`; `field` names the list in errors
    /// (`field[k]`).
    ///
    /// # Errors
    /// [`WorkspaceError::ConditionNeeds`] when `wrench-feasible` has no wrench set,
    /// `interference` no collider or `stiffness` a cable without `ea`; the wrench set's own errors
    /// ([`WrenchSet::vertices`]).
    ///
    /// ```
    /// use cdpr_model::Scene;
    /// use cdpr_tension::Policy;
    /// use cdpr_workspace::{Condition, ConditionName, StaticFeasibility};
    /// use cdpr_workspace::condition_set::{ConditionInputs, ConditionSet};
    /// let scene = Scene::from_json_str(cdpr_model::examples::S1_STORY).unwrap();
    /// let inputs = ConditionInputs {
    ///     robot: &scene.robot, load: &scene.load, tension_policy: Policy::MinNorm,
    ///     stiffness_threshold: 0.0, wrench_set: None, collider: None,
    ///     clearances: cdpr_collide::Clearances { platform: 0.0, cable: 0.0, cable_pair: 0.0 },
    /// };
    /// let names = [ConditionName::Stiffness, ConditionName::Static];
    /// let set = ConditionSet::new(&names, "conditions", &inputs).unwrap();
    /// let pose = scene.default_pose().unwrap();
    /// let c = set.conditions();
    /// assert_eq!((c[0].name(), c[1].name()), ("stiffness", "static"));
    /// assert_eq!(c[1].evaluate(&pose), StaticFeasibility::new(&scene.robot, &scene.load).evaluate(&pose));
    /// let e = ConditionSet::new(&[ConditionName::Static, ConditionName::WrenchFeasible], "conditions", &inputs);
    /// assert!(e.unwrap_err().to_string().starts_with("conditions[1]: wrench-feasible needs a wrench set"));
    /// ```
    pub fn new(
        names: &[ConditionName],
        field: &str,
        inputs: &ConditionInputs<'a>,
    ) -> Result<Self, WorkspaceError> {
        let i = *inputs;
        let needs =
            |k: usize, condition: ConditionName, what: String| WorkspaceError::ConditionNeeds {
                field: format!("{field}[{k}]"),
                condition,
                what,
            };
        let mut built: Vec<Box<dyn Condition + 'a>> = Vec::with_capacity(names.len());
        for (k, &name) in names.iter().enumerate() {
            built.push(match name {
                ConditionName::Static => Box::new(StaticFeasibility::new(i.robot, i.load)),
                ConditionName::WrenchClosure => Box::new(WrenchClosure::new(i.robot)),
                ConditionName::Stiffness => {
                    // Without every EA there is no K: a map of stand-in margins would
                    // say nothing, so refuse (as `cdpr stiffness` does).
                    if let Some(c) = i.robot.cables.iter().position(|c| c.ea.is_none()) {
                        let what = format!("`robot.cables[{c}].ea` (K needs every cable's EA)");
                        return Err(needs(k, name, what));
                    }
                    Box::new(StiffnessCondition::new(
                        i.robot,
                        i.load,
                        i.tension_policy,
                        i.stiffness_threshold,
                    ))
                }
                ConditionName::WrenchFeasible => {
                    let set = i
                        .wrench_set
                        .ok_or_else(|| needs(k, name, "a wrench set".into()))?;
                    Box::new(WrenchFeasibility::new(i.robot, i.load, set)?)
                }
                ConditionName::Interference => {
                    let c = i
                        .collider
                        .ok_or_else(|| needs(k, name, "the scene's collider".into()))?;
                    Box::new(Interference::new(i.robot, c, i.clearances))
                }
            });
        }
        Ok(ConditionSet {
            names: names.to_vec(),
            built,
        })
    }

    /// The names, in order.
    pub fn names(&self) -> &[ConditionName] {
        &self.names
    }

    /// The conditions, in the order named.
    pub fn conditions(&self) -> Vec<&dyn Condition> {
        self.built
            .iter()
            .map(|c| c.as_ref() as &dyn Condition)
            .collect()
    }
}
