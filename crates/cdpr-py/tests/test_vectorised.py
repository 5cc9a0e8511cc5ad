"""The vectorised calls against per-pose calls, an independent LP (scipy's linprog) and
themselves under another thread count."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest
from scipy.optimize import linprog

import cdpr
from conftest import FIXTURES, ROOT, fixture, scene_poses


def test_static_feasibility_equals_per_pose_tension(scene):
    """The verdict agrees with `tension`'s (a different algorithm: the polygon or the
    QP) wherever the margin is not within 1e-6 N of zero."""
    poses = scene_poses(scene, 60)
    feasible, margin = cdpr.static_feasibility(scene, poses)
    assert feasible.dtype == np.bool_ and margin.dtype == np.float64
    assert feasible.shape == margin.shape == (60,)
    for i, p in enumerate(poses):
        one_f, one_m = cdpr.static_feasibility(scene, p[None, :])
        assert one_f[0] == feasible[i] and one_m[0] == margin[i]
        if abs(margin[i]) > 1e-6:
            assert cdpr.tension(scene, p, method="qp", policy="nearest-mid")["feasible"] == feasible[i]
    assert np.all(margin[feasible] >= 0) and np.all(margin[~feasible] <= 0)
    f2, none = cdpr.static_feasibility(scene, poses, margin=False)
    assert none is None and np.array_equal(f2, feasible)


def margin_lp(robot, scene, pose):
    """max s s.t. J·t = −w, t_min + s ≤ t ≤ t_max − s, by scipy's HiGHS."""
    j, w = robot.wrench_matrix(pose), scene.external_wrench(pose)
    m = j.shape[1]
    eye = np.eye(m)
    a_ub = np.block([[-eye, np.ones((m, 1))], [eye, np.ones((m, 1))]])
    b_ub = np.concatenate([-robot.t_min, robot.t_max])
    c = np.zeros(m + 1)
    c[-1] = -1.0
    res = linprog(c, A_ub=a_ub, b_ub=b_ub, A_eq=np.hstack([j, np.zeros((j.shape[0], 1))]),
                  b_eq=-w, bounds=[(None, None)] * (m + 1), method="highs")
    assert res.status == 0, res.message
    return -res.fun


@pytest.mark.parametrize("name", ["s2_ipanema1", "s1_story", "s1_paper"])
def test_margin_is_the_lp_optimum(name):
    scene = cdpr.Scene.load(fixture(name))
    poses = scene_poses(scene, 80, seed=5)
    feasible, margin = cdpr.static_feasibility(scene, poses)
    assert feasible.any() and (~feasible).any(), "both sides of the boundary"
    for p, mu in zip(poses, margin):
        ref = margin_lp(scene.robot, scene, p)
        assert abs(mu - ref) <= 1e-6 * max(1.0, abs(ref)), (p, mu, ref)


def test_tensions_equal_per_pose_tension(scene):
    poses = scene_poses(scene, 30)
    for method, policy in [(None, None), ("qp", "min-norm"), ("qp", "nearest-mid")]:
        t = cdpr.tensions(scene, poses, method=method, policy=policy)
        assert t.shape == (30, scene.robot.cable_count)
        for i, p in enumerate(poses):
            d = cdpr.tension(scene, p, method=method, policy=policy)
            if d.get("tensions") is None:
                assert np.isnan(t[i]).all()
            else:
                assert np.array_equal(t[i], d["tensions"])
                # The balance J·t + w = 0 holds (an independent residual).
                r = scene.robot.wrench_matrix(p) @ t[i] + scene.external_wrench(p)
                assert np.abs(r).max() <= 1e-9 * (1 + np.abs(scene.robot.t_max).max())


def test_clearances_equal_per_pose(scene):
    poses = scene_poses(scene, 30)
    c, cc = cdpr.clearances(scene, poses), cdpr.cable_clearances(scene, poses)
    assert c.shape == (30,) and cc.shape == (30, scene.robot.cable_count)
    for i, p in enumerate(poses):
        assert cdpr.clearances(scene, [p])[0] == c[i]
        assert np.array_equal(cdpr.cable_clearances(scene, [p])[0], cc[i])


def test_order_follows_the_input(scene):
    poses = scene_poses(scene, 50, seed=9)
    perm = np.random.default_rng(1).permutation(50)
    f, m = cdpr.static_feasibility(scene, poses)
    fp, mp = cdpr.static_feasibility(scene, poses[perm])
    assert np.array_equal(f[perm], fp) and np.array_equal(m[perm], mp)


def test_three_number_poses_are_zero_orientation():
    scene = cdpr.Scene.load(fixture("s2_ipanema1"))
    xyz = scene_poses(scene, 10)[:, :3]
    six = np.hstack([xyz, np.zeros((10, 3))])
    for f in (cdpr.clearances, cdpr.tensions):
        np.testing.assert_array_equal(f(scene, xyz), f(scene, six))


def test_empty_poses_give_empty_arrays(scene):
    f, m = cdpr.static_feasibility(scene, np.zeros((0, 6)))
    assert f.shape == m.shape == (0,)
    assert cdpr.tensions(scene, np.zeros((0, 3))).shape == (0, scene.robot.cable_count)


SCRIPT = """
import json, sys, numpy as np, cdpr
sys.path.insert(0, sys.argv[1])
from conftest import FIXTURES, scene_poses
out = {}
for f in FIXTURES:
    s = cdpr.Scene.load(f)
    p = scene_poses(s, 200, seed=2)
    fe, m = cdpr.static_feasibility(s, p)
    t = cdpr.tensions(s, p)
    out[f.stem] = [fe.tolist(), m.tolist(), np.nan_to_num(t, nan=-1).tolist(), cdpr.clearances(s, p).tolist()]
print(json.dumps(out))
"""


def test_same_results_on_one_thread_and_on_all():
    def run(threads):
        env = dict(os.environ)
        env.pop("RAYON_NUM_THREADS", None)
        if threads:
            env["RAYON_NUM_THREADS"] = str(threads)
        here = os.path.dirname(__file__)
        p = subprocess.run([sys.executable, "-c", SCRIPT, here], env=env, capture_output=True,
                           text=True, check=True)
        return json.loads(p.stdout)

    assert run(1) == run(None) == run(3)


def test_any_layout_and_dtype_reads_the_same():
    """Fortran order, strides, big-endian, float32 and ints: the same poses, the same
    answers (the contiguous float64 path borrows numpy's buffer, the others copy)."""
    scene = cdpr.Scene.load(fixture("s1_paper"))
    base = np.round(scene_poses(scene, 12), 2)
    ref = cdpr.static_feasibility(scene, base)
    for v in [np.asfortranarray(base), np.repeat(base, 2, axis=0)[::2], base.astype(">f8"),
              base.T.copy().T, np.ascontiguousarray(base[:, :3]).astype(np.float32)]:
        f, m = cdpr.static_feasibility(scene, v)
        expect = cdpr.static_feasibility(scene, np.asarray(v, dtype=np.float64).copy())
        assert np.array_equal(f, expect[0]) and np.array_equal(m, expect[1])
        if v.shape[1] == 6 and v.dtype.itemsize == 8:
            assert np.array_equal(f, ref[0]) and np.array_equal(m, ref[1])
    ints = np.array([[1, 1, 1], [0, 1, 1]])
    np.testing.assert_array_equal(cdpr.clearances(scene, ints), cdpr.clearances(scene, ints * 1.0))
