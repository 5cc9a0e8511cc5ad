"""Every binding against the CLI's `--json` output on the fixtures: the same numbers (to
1e-12), the same statuses, the same messages."""

import numpy as np
import pytest

import cdpr
from conftest import assert_same, fixture, pose_arg, scene_poses

METHODS = ["clip", "pairwise", "qp", "closed-form", "improved-closed-form"]
POLICIES = [None, "centroid", "min-norm", "min-sum", "interval-midpoint", "nearest-mid"]


def poses_for(scene, n=4):
    """The default pose (if any) and `n` seeded poses in the workspace."""
    ps = list(scene_poses(scene, n))
    if scene.default_pose is not None:
        ps.insert(0, scene.default_pose)
    return ps


def test_wrench_matrix_lengths_and_wrench(cli, scene_name, scene):
    for p in poses_for(scene):
        code, out, err = cli("wrench", fixture(scene_name), "--pose", pose_arg(p))
        assert code == 0, err
        assert_same(scene.robot.wrench_matrix(p), out["j"], "j")
        assert_same(scene.robot.lengths(p), out["lengths"], "lengths")
        assert_same(scene.external_wrench(p), out["wrench"], "wrench")
        assert_same(scene.robot.external_wrench(p), out["gravity_wrench"], "gravity")


@pytest.mark.parametrize("unstretched", [False, True])
def test_stiffness(cli, scene_name, scene, unstretched):
    rng = np.random.default_rng(3)
    m = scene.robot.cable_count
    for p in poses_for(scene, 2):
        t = rng.uniform(1.0, 300.0, m)
        args = ["stiffness", fixture(scene_name), "--pose", pose_arg(p), "--tensions", pose_arg(t)]
        if unstretched:
            args += ["--cable-length", "unstretched"]
        code, out, err = cli(*args)
        assert code == 0, err
        k = scene.robot.stiffness(p, t, unstretched=unstretched)
        for key in ["k1", "k2", "k", "k_euler"]:
            assert_same(k[key], out[key], key)
        for key, v in out["measures"].items():
            assert_same(k[key], v, key)


def test_tension_every_method_and_policy(cli, scene_name, scene):
    """The dict is the CLI's object key for key; infeasible and failing closed forms
    included (the CLI exits 1 there and still prints the object)."""
    seen = set()
    for p in poses_for(scene, 3):
        for method in METHODS:
            for policy in POLICIES:
                args = ["tension", fixture(scene_name), "--pose", pose_arg(p), "--method", method]
                if policy:
                    args += ["--policy", policy]
                code, out, err = cli(*args)
                if code == 2:  # the policy does not fit the method or the redundancy
                    with pytest.raises(cdpr.BadInput) as e:
                        cdpr.tension(scene, p, method=method, policy=policy)
                    # The CLI's message, with Python's argument names (`policy`, not `--policy`).
                    assert f"error: {e.value}" == err.replace("--", "")
                    continue
                ours = cdpr.tension(scene, p, method=method, policy=policy)
                assert_same(ours, out, f"{scene_name} {method} {policy}")
                seen.add(out["status"])
    assert "ok" in seen


def test_tension_polygon_for_r2(cli):
    """r = 2 (the IPAnema 1 stand-in): the polygon and its centroid, from [P2]'s method
    and from clipping."""
    scene = cdpr.Scene.load(fixture("s2_ipanema1"))
    for method in ["pairwise", "cui", "clip"]:  # "cui": the old name, still accepted
        d = cdpr.tension(scene, method=method)
        assert d["redundancy"] == 2 and d["polygon"].shape[1] == 2 and len(d["polygon"]) >= 3
        _, out, _ = cli("tension", fixture("s2_ipanema1"), "--method", method)
        assert_same(d["polygon"], out["polygon"])
        assert_same(d["centroid"], out["centroid"])


def test_clearances(cli, scene_name, scene):
    ps = np.array(poses_for(scene, 4))
    platform = cdpr.clearances(scene, ps)
    cables = cdpr.cable_clearances(scene, ps)
    for i, p in enumerate(ps):
        code, out, err = cli("clearance", fixture(scene_name), "--pose", pose_arg(p))
        assert code == 0, err
        # No obstacles: the CLI's "unbounded", the array's +inf.
        if out["platform"] in (None, "unbounded"):
            assert np.isinf(platform[i])
        else:
            assert_same(platform[i], out["platform"])
        for c, d in enumerate(out["cables"]):
            if d in (None, "unbounded"):
                assert np.isinf(cables[i, c])
            else:
                assert_same(cables[i, c], d)


TASKS = ["s1_paper", "s1_reconfigurable", "s1_story", "s3_blocked", "s4_clutter", "s6_column"]


@pytest.mark.parametrize("name", TASKS)
@pytest.mark.parametrize("planner", [None, "rrt-star"])
def test_plan(cli, name, planner):
    scene = cdpr.Scene.load(fixture(name))
    args = ["plan", fixture(name), "--seed", 7] + (["--planner", planner] if planner else [])
    code, out, err = cli(*args)
    try:
        ours = cdpr.plan(scene, seed=7, planner=planner)
        assert code == 0, err
    except cdpr.NoSolution as e:
        assert code == 1 and err == f"no solution: {e}"
        ours = e.result
    ours.pop("elapsed_ms"), out.pop("elapsed_ms")
    # The CLI's scene_fingerprint (for `cdpr view`) is not computed by the bindings, nor
    # its unused_settings (about the file as written; the bindings take a loaded scene).
    out.pop("scene_fingerprint", None)
    out.pop("unused_settings", None)
    assert_same(ours, out, name)


@pytest.mark.parametrize("name", ["s1_story", "s1_paper", "s1_reconfigurable"])
@pytest.mark.parametrize("mode", ["paper", "look-ahead"])
def test_run(cli, name, mode):
    scene = cdpr.Scene.load(fixture(name))
    code, out, err = cli("run", fixture(name), "--mode", mode)
    try:
        ours = cdpr.run(scene, mode=mode)
        assert code == 0, err
    except cdpr.NoSolution as e:
        assert code == 1, err
        assert err == f"no solution: {e}"
        assert e.status == out["status"]
        ours = e.result
    out.pop("scene_fingerprint", None)  # as in test_plan
    out.pop("unused_settings", None)
    assert_same(ours, out, f"{name} {mode}")


def test_no_task_is_bad_input(cli):
    code, _, err = cli("plan", fixture("s2_ipanema1"))
    assert code == 2
    with pytest.raises(cdpr.BadInput) as e:
        cdpr.plan(cdpr.Scene.load(fixture("s2_ipanema1")))
    assert err == f"error: {fixture('s2_ipanema1')}: {e.value}"


@pytest.mark.parametrize(
    "text, path",
    [
        ('{"robot": {"nmae": "x"}}', "robot.nmae"),
        ('{"robot": 1}', "robot"),
        ("[]", "(the document)"),
        (fixture("s1_paper").read_text().replace('"t_min": 1.0', '"t_min": -1.0', 1),
         "robot.cables[0].t_min"),
        (fixture("s1_paper").read_text().replace('"mass": 1.0', '"mass": 0.0', 1),
         "robot.platform.mass"),
    ],
)
def test_scene_errors_are_the_clis(cli, tmp_path, text, path):
    f = tmp_path / "broken.json"
    f.write_text(text)
    code, _, err = cli("check", f)
    assert code == 2
    with pytest.raises(cdpr.BadInput) as e:
        cdpr.Scene.load(f)
    assert err == f"error: {e.value}"
    assert e.value.path == path
    with pytest.raises(ValueError) as e2:
        cdpr.Scene.from_json(text)
    assert f"{f}: {e2.value}" == str(e.value)


def test_missing_file_is_the_clis(cli, tmp_path):
    f = tmp_path / "nowhere.json"
    code, _, err = cli("check", f)
    with pytest.raises(cdpr.BadInput) as e:
        cdpr.Scene.load(f)
    assert code == 2 and err == f"error: {e.value}" and e.value.path is None
