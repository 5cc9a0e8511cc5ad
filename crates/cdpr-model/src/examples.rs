//! Two scene documents shipped inside this crate, for examples and a first try: a
//! downstream user's doctests cannot reach the repository's `fixtures/`. They are copies
//! of `fixtures/s1_paper.json` and `fixtures/s2_ipanema1.json` (a tidy check keeps them
//! equal).

/// S1 of [P1] as printed: a reconfigurable 4-cable, translational robot under a cylinder,
/// with a task (docs/conventions.md, "The reproduction scenarios").
///
/// # Example
/// ```
/// let scene = cdpr_model::Scene::from_json_str(cdpr_model::examples::S1_PAPER).unwrap();
/// assert_eq!((scene.robot.cable_count(), scene.obstacles.len()), (4, 1));
/// ```
pub const S1_PAPER: &str = include_str!("../data/s1_paper.json");

/// S2 of [P2]: the 8-cable, 6-DOF IPAnema 1 geometry at [P2]'s pose and load.
///
/// # Example
/// ```
/// let scene = cdpr_model::Scene::from_json_str(cdpr_model::examples::S2_IPANEMA1).unwrap();
/// assert_eq!((scene.robot.cable_count(), scene.robot.dof()), (8, 6));
/// ```
pub const S2_IPANEMA1: &str = include_str!("../data/s2_ipanema1.json");
