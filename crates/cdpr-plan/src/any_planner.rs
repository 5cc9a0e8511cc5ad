//! The planner a scene's `planner.algorithm` names, chosen at run time: [`AnyPlanner`].
//!
//! An enum over the implementors of [`Planner`] rather than a `Box<dyn Planner>`: the set
//! of algorithms is closed and known here ([`PlannerAlgorithm`]), so the choice costs a
//! match, not an allocation and a virtual call per query; the planner stays `Clone` and
//! `Debug`; and what one algorithm alone offers (the trees' edges) stays reachable.
//! Everything above — [`crate::run_planner`], the class choice, the success rate, the
//! cable-aware planning of `cdpr-reconfig` — is generic over [`Planner`] and runs any of
//! them; a new algorithm is a variant here and in [`PlannerAlgorithm`].

use crate::algorithm::PlannerAlgorithm;
use crate::path::Path;
use crate::planner::{Planner, PlannerStats, PlannerStatus};
use crate::problem::ProblemDefinition;
use crate::rrt_connect::RrtConnect;
use crate::rrt_star::RrtStar;
use crate::settings::PlannerSettings;
use crate::space::StateSpace;
use crate::termination::Termination;
use crate::validity::{MotionValidator, StateValidityChecker};
use nalgebra::Vector3;

/// The planner `settings.algorithm` names, over checker `C`.
///
/// # Example
/// ```
/// use cdpr_model::Aabb;
/// use cdpr_plan::*;
/// use nalgebra::Vector3;
/// let ws = Aabb::new(Vector3::zeros(), Vector3::repeat(1.0));
/// let world = SphereWorld::new(ws.clone(), vec![], 0.05, 0.01);
/// let problem = ProblemDefinition::new(Vector3::repeat(0.2), Vector3::repeat(0.8), 0.02);
/// let settings = PlannerSettings::default().with_algorithm(PlannerAlgorithm::RrtConnect);
/// let mut planner = AnyPlanner::new(StateSpace::new(ws, Vector3::zeros()), world, problem, settings);
/// assert!(matches!(planner, AnyPlanner::RrtConnect(_)));
/// assert_eq!(planner.name(), "rrt_connect");
/// assert!(planner.solve(&Termination::Iterations(100)).is_exact());
/// let path = planner.solution().unwrap();
/// assert_eq!((path.waypoints[0], *path.waypoints.last().unwrap()), (Vector3::repeat(0.2), Vector3::repeat(0.8)));
/// assert!(path.length() >= 0.6 * 3f64.sqrt() - 1e-12); // no shorter than the straight line
/// ```
#[derive(Debug, Clone)]
#[non_exhaustive]
pub enum AnyPlanner<C> {
    /// RRT\*-APF or plain RRT\*.
    RrtStar(RrtStar<C>),
    /// RRT-Connect.
    RrtConnect(RrtConnect<C>),
}

impl<C: StateValidityChecker + MotionValidator> AnyPlanner<C> {
    /// The planner of `settings.algorithm` for `problem` in `space` with `checker`.
    pub fn new(
        space: StateSpace,
        checker: C,
        problem: ProblemDefinition,
        settings: PlannerSettings,
    ) -> Self {
        match settings.algorithm {
            PlannerAlgorithm::RrtStarApf | PlannerAlgorithm::RrtStar => {
                Self::RrtStar(RrtStar::new(space, checker, problem, settings))
            }
            PlannerAlgorithm::RrtConnect => {
                Self::RrtConnect(RrtConnect::new(space, checker, problem, settings))
            }
        }
    }

    /// The tree's (RRT-Connect: both trees') edges `(parent, child)` as positions, m.
    pub fn edges(&self) -> Vec<(Vector3<f64>, Vector3<f64>)> {
        match self {
            Self::RrtStar(p) => p.edges(),
            Self::RrtConnect(p) => p.edges(),
        }
    }
}

/// `$p.$method($args)` on whichever planner it is.
macro_rules! each {
    ($self:expr, $p:ident => $e:expr) => {
        match $self {
            AnyPlanner::RrtStar($p) => $e,
            AnyPlanner::RrtConnect($p) => $e,
        }
    };
}

impl<C: StateValidityChecker + MotionValidator> Planner for AnyPlanner<C> {
    type Checker = C;

    fn solve(&mut self, termination: &Termination) -> PlannerStatus {
        each!(self, p => p.solve(termination))
    }

    fn solution(&self) -> Option<Path> {
        each!(self, p => p.solution())
    }

    fn stats(&self) -> &PlannerStats {
        each!(self, p => p.stats())
    }

    fn name(&self) -> &'static str {
        each!(self, p => p.name())
    }

    fn checker(&self) -> &C {
        each!(self, p => Planner::checker(p))
    }

    fn space(&self) -> &StateSpace {
        each!(self, p => Planner::space(p))
    }

    fn problem(&self) -> &ProblemDefinition {
        each!(self, p => Planner::problem(p))
    }

    fn settings(&self) -> &PlannerSettings {
        each!(self, p => Planner::settings(p))
    }
}
