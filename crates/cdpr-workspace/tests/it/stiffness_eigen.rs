//! The stiffness condition's least eigenvalue against Cholesky factorisations: with
//! `K_s = (K + Kᵀ)/2` at the policy's tensions, `K_s − (λ − δ)·I` must factor (positive
//! definite) and `K_s − (λ + δ)·I` must not.

use cdpr_model::{Pose, Scene};
use cdpr_reconfig::problem::tension_method;
use cdpr_tension::{Policy, TensionProblem};
use cdpr_workspace::{Condition, StiffnessCondition};
use nalgebra::{DMatrix, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

#[test]
fn the_least_eigenvalue_brackets_positive_definiteness() {
    let scene =
        Scene::from_json_str(include_str!("../../../../fixtures/s2_ipanema1.json")).unwrap();
    let ws = scene.workspace.unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut checked = 0;
    for policy in [Policy::MinNorm, Policy::Centroid] {
        let c = StiffnessCondition::new(&scene.robot, &scene.load, policy, 10.0);
        for _ in 0..200 {
            let p = Vector3::from_fn(|a, _| rng.random_range(ws.min[a]..ws.max[a]));
            let e = Vector3::from_fn(|_, _| rng.random_range(-0.2..0.2));
            let pose = Pose::new(p, e);
            let Some(lambda) = c.min_eigenvalue(&pose) else {
                assert!(!c.evaluate(&pose).feasible);
                continue;
            };
            let problem = TensionProblem::at_pose(&scene.robot, &pose, &scene.load).unwrap();
            let method = tension_method(policy, problem.redundancy());
            let t = problem
                .distribute(method, Some(policy))
                .unwrap()
                .tensions
                .unwrap();
            let k = scene.robot.stiffness(&pose, &t).unwrap().total();
            let sym = (&k + k.transpose()) * 0.5;
            let delta = 1e-7 * sym.norm().max(1.0);
            let shifted = |s: f64| sym.clone() - DMatrix::identity(6, 6) * s;
            assert!(
                shifted(lambda - delta).cholesky().is_some(),
                "{pose}: λ = {lambda}"
            );
            assert!(
                shifted(lambda + delta).cholesky().is_none(),
                "{pose}: λ = {lambda}"
            );
            let v = c.evaluate(&pose);
            assert_eq!(v.margin, lambda - 10.0);
            assert_eq!(v.feasible, lambda >= 10.0);
            checked += 1;
        }
    }
    assert!(checked > 50, "only {checked} poses had feasible tensions");
}
