//! Scene documents shipped inside this crate, for examples and a first try: a downstream
//! user's doctests cannot reach the repository's `fixtures/`. They are copies of the
//! fixtures of the same name (a tidy check keeps them equal, and another keeps every
//! doctest of the workspace on them rather than on `../fixtures`).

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

/// S1's robot with [P1]'s per-segment reconfiguration story: the 4-cable translational
/// robot, its reach boxes and the task the walk reconfigures along
/// (`fixtures/s1_story.json`).
///
/// # Example
/// ```
/// let scene = cdpr_model::Scene::from_json_str(cdpr_model::examples::S1_STORY).unwrap();
/// assert_eq!(scene.robot.cable_count(), 4);
/// assert!(scene.robot.reach.is_some() && scene.task.is_some());
/// ```
pub const S1_STORY: &str = include_str!("../data/s1_story.json");

/// S5: a robot whose anchors move on rails, for the reconfigurable workspace
/// (`fixtures/s5_rails.json`).
///
/// # Example
/// ```
/// let scene = cdpr_model::Scene::from_json_str(cdpr_model::examples::S5_RAILS).unwrap();
/// assert!(scene.robot.reach.is_some());
/// ```
pub const S5_RAILS: &str = include_str!("../data/s5_rails.json");
