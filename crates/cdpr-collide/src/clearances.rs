//! The least distances a cable robot keeps, in one value for every layer that measures
//! distances against them: the platform to the obstacles (`x_lower`), each cable to the
//! obstacles (`D_min`), and cable to cable.
//!
//! Each threshold has one home in the scene file, which the layer that defines it reads:
//! `x_lower` is the lower edge of the planner's band (`planner.band[0]`, read by
//! `cdpr_plan::PlannerSettings::x_lower`), `D_min` is `reconfig.d_min` and the
//! cable–cable distance `reconfig.cable_clearance` (`D_min` when absent, read by
//! `cdpr_reconfig::ReconfigSettings::cable_pair_clearance`). `cdpr_scene::SceneFile::clearances`
//! gathers the three from those homes into a [`Clearances`], for the code that needs
//! more than one layer's (the reproduction, the workspace analysis); nothing else keeps
//! a copy.

/// The three clearance thresholds, m.
///
/// # Example
/// ```
/// use cdpr_collide::Clearances;
/// // [P1]'s x_lower, and D_min for both the cables' kinds of distance.
/// let c = Clearances { platform: 0.01, cable: 0.02, cable_pair: 0.02 };
/// assert!(c.platform < c.cable);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clearances {
    /// `x_lower`: the least signed distance from the platform to any obstacle, m.
    pub platform: f64,
    /// `D_min`: the least distance from any cable (segment or swept triangle) to any
    /// obstacle, m.
    pub cable: f64,
    /// The least distance between two cables, m.
    pub cable_pair: f64,
}
