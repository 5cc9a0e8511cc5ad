//! K₂ = Σ k_i·u_i·u_iᵀ (k_i = EA/l_i) never sees the tensions, while K₁ does: what the
//! reproduction's S2 row used to "check" across the CTFR, here as the test it is.

use cdpr_model::Scene;
use nalgebra::DVector;

#[test]
fn k2_is_the_same_for_any_tensions_and_k1_is_not() {
    let scene =
        Scene::from_json_str(include_str!("../../../../fixtures/s2_ipanema1.json")).unwrap();
    let pose = scene.default_pose().unwrap();
    let m = scene.robot.cables.len();
    let low = DVector::from_element(m, 10.0);
    let high = DVector::from_fn(m, |i, _| 100.0 + 37.0 * i as f64);
    let (a, b) = (
        scene.robot.stiffness(&pose, &low).unwrap(),
        scene.robot.stiffness(&pose, &high).unwrap(),
    );
    assert!((a.k2.clone() - b.k2.clone()).norm() <= 1e-12 * a.k2.norm());
    assert!((a.k1.clone() - b.k1.clone()).norm() > 1e-3 * a.k1.norm());
}
