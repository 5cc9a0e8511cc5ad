"""Scene and Robot: built from arrays as from files, JSON and pickle round trips, and the
kinematics against an independent numpy computation."""

import json
import pickle

import numpy as np
import pytest

import cdpr
from conftest import FIXTURES, fixture, scene_poses


def rotation(roll, pitch, yaw):
    """R = Rz(yaw)·Ry(pitch)·Rx(roll)."""
    cx, sx, cy, sy, cz, sz = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return rz @ ry @ rx


def numpy_wrench_matrix(robot, pose):
    """Column i: [u_i; (R·b_i) × u_i], u_i the unit vector from the attachment to the
    anchor; the rows the motion pattern keeps."""
    pose = np.asarray(pose, float)
    if pose.size == 3:
        pose = np.concatenate([pose, np.zeros(3)])
    arms = robot.attachments @ rotation(*pose[3:]).T
    v = robot.anchors - (pose[:3] + arms)
    lengths = np.linalg.norm(v, axis=1)
    u = v / lengths[:, None]
    j = np.vstack([u.T, np.cross(arms, u).T])
    keep = {"spatial6": [0, 1, 2, 3, 4, 5], "translational3": [0, 1, 2], "planar3": [0, 1, 5]}
    return j[keep[robot.motion]], lengths


def test_kinematics_against_numpy(scene):
    for p in scene_poses(scene, 20):
        j, l = numpy_wrench_matrix(scene.robot, p)
        np.testing.assert_allclose(scene.robot.wrench_matrix(p), j, atol=1e-12)
        np.testing.assert_allclose(scene.robot.lengths(p), l, rtol=1e-13)


def test_robot_from_arrays_is_the_file_robot(scene):
    r = scene.robot
    text = json.loads(scene.to_json())["robot"]
    built = cdpr.Robot(
        r.anchors, r.attachments, mass=r.mass, t_min=r.t_min, t_max=r.t_max, ea=r.ea,
        motion=r.motion, com=text["platform"].get("com"), box=text["platform"].get("box"),
        gravity=text["gravity"], name=r.name,
    )
    text.pop("reach", None)
    assert json.loads(built.to_json()) == text
    s = scene.with_robot(built)
    p = scene_poses(scene, 5)
    np.testing.assert_array_equal(cdpr.tensions(s, p), cdpr.tensions(scene, p))


def test_inertia_is_the_scenes_or_the_solid_boxs():
    s = cdpr.Scene.load(fixture("s1_paper"))
    text = json.loads(s.to_json())
    platform = text["robot"]["platform"]
    assert "inertia" not in platform and platform.get("box_center") is None
    a, b, c = platform["box"]
    box = np.diag([b * b + c * c, a * a + c * c, a * a + b * b]) * platform["mass"] / 12
    np.testing.assert_allclose(s.robot.inertia, box, rtol=1e-15)
    given = [[1.0, 0.1, 0.0], [0.1, 2.0, 0.0], [0.0, 0.0, 2.5]]
    platform["inertia"] = given
    t = cdpr.Scene.from_json(json.dumps(text))
    assert t.robot.inertia.tolist() == given
    assert json.loads(t.to_json())["robot"]["platform"]["inertia"] == given
    platform["inertia"] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]  # not PSD
    with pytest.raises(cdpr.BadInput) as e:
        cdpr.Scene.from_json(json.dumps(text))
    assert e.value.path == "robot.platform.inertia"


def test_scalar_bounds_broadcast():
    r = cdpr.Scene.load(fixture("s1_paper")).robot
    b = cdpr.Robot(r.anchors, r.attachments, mass=1.0, t_min=1.0, t_max=300.0,
                   motion="translational3")
    assert b.t_min.tolist() == [1.0] * 4 and b.ea.tolist() == [1e5] * 4
    assert b.dof == 3 and b.cable_count == 4


def test_json_and_pickle_round_trips():
    for f in FIXTURES:
        s = cdpr.Scene.load(f)
        again = cdpr.Scene.from_json(s.to_json())
        assert again.to_json() == s.to_json()
        assert pickle.loads(pickle.dumps(s)).to_json() == s.to_json()
        r = pickle.loads(pickle.dumps(s.robot))
        assert r.to_json() == s.robot.to_json() == cdpr.Robot.from_json(r.to_json()).to_json()


def test_with_anchors_moves_only_the_anchors():
    s = cdpr.Scene.load(fixture("s1_story"))
    a = s.robot.anchors + [0.0, 0.0, -0.3]
    r = s.robot.with_anchors(a)
    np.testing.assert_array_equal(r.anchors, a)
    np.testing.assert_array_equal(r.attachments, s.robot.attachments)
    p = np.array([1.0, 0.75, 1.0])
    # Raising every anchor by 0.3 m is moving the platform down by 0.3 m.
    np.testing.assert_allclose(r.lengths(p), s.robot.lengths(p + [0, 0, 0.3]), rtol=1e-14)


def test_scene_from_robot_carries_the_load():
    s2 = cdpr.Scene.load(fixture("s2_ipanema1"))
    text = json.loads(s2.to_json())
    s = cdpr.Scene.from_robot(s2.robot, force=text["load"]["force"], moment=text["load"]["moment"])
    p = s2.default_pose
    np.testing.assert_array_equal(s.external_wrench(p), s2.external_wrench(p))
    assert cdpr.tension(s, p)["tensions"].tolist() == cdpr.tension(s2)["tensions"].tolist()


def test_stiffness_k2_is_symmetric_and_k_sums():
    s2 = cdpr.Scene.load(fixture("s2_ipanema1"))
    k = s2.robot.stiffness(s2.default_pose, np.full(8, 200.0))
    np.testing.assert_allclose(k["k"], k["k1"] + k["k2"], rtol=1e-14)
    np.testing.assert_allclose(k["k2"], k["k2"].T, atol=1e-9 * np.abs(k["k2"]).max())
    assert k["frobenius"] > 0 and np.isclose(k["frobenius"], np.linalg.norm(k["k"]), rtol=1e-12)


def test_exceptions_are_exported():
    assert issubclass(cdpr.BadInput, ValueError)
    assert issubclass(cdpr.NoSolution, Exception) and not issubclass(cdpr.NoSolution, ValueError)
    assert cdpr.BadInput.__module__ == "cdpr"
