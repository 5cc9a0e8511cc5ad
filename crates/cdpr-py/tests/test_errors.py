"""Bad input is a `cdpr.BadInput` (a `ValueError`) naming the argument or JSON path:
NaN, wrong shapes, wrong names — never a crash."""

import numpy as np
import pytest

import cdpr
from conftest import fixture

S2 = cdpr.Scene.load(fixture("s2_ipanema1"))
S1 = cdpr.Scene.load(fixture("s1_paper"))
VECTORISED = [cdpr.static_feasibility, cdpr.tensions, cdpr.clearances, cdpr.cable_clearances]


@pytest.mark.parametrize("f", VECTORISED)
@pytest.mark.parametrize(
    "poses, path, words",
    [
        (np.array([[0.1, 0.1, np.nan, 0, 0, 0]]), "poses[0]", "not finite"),
        (np.array([[0.1, 0.1, 0.8], [0.1, 0.1, np.inf]]), "poses[1]", "not finite"),
        (np.array([[0.1, 0.1, 0.8], [1e200, 0.1, 0.8]]), "poses[1]", "must be in [-10000, 10000] m"),
        (np.array([[0.1, 0.1, 0.8, 0, 0, 1e3]]), "poses[0]", "entry 5: must be in"),
        (np.zeros(6), "poses", "got shape (6,)"),
        (np.zeros((2, 4)), "poses", "got shape (2, 4)"),
        (np.zeros((2, 6, 1)), "poses", "got shape (2, 6, 1)"),
        ([[0.1, 0.2, 0.3], [0.1]], "poses", "not an array of numbers"),
        ("abc", "poses", "not an array of numbers"),
        (None, "poses", "got shape ()"),
        ({"x": 1}, "poses", "not an array of numbers"),
    ],
)
def test_bad_poses(f, poses, path, words):
    with pytest.raises(ValueError) as e:
        f(S2, poses)
    assert isinstance(e.value, cdpr.BadInput)
    assert e.value.path == path and words in str(e.value), str(e.value)


@pytest.mark.parametrize(
    "pose, words",
    [([0.1, 0.2], "got 2"), ([[0.1, 0.2, 0.3]], "got shape (1, 3)"), ([0, 0, float("nan")], "not finite"),
     # 1e200 m would give infinite cable lengths and an all-zero J, not an error.
     ([1e200, 0, 0], "entry 0: must be in [-10000, 10000] m")],
)
def test_bad_single_pose(pose, words):
    for call in [lambda: S2.robot.wrench_matrix(pose), lambda: S2.robot.lengths(pose),
                 lambda: cdpr.tension(S2, pose), lambda: S2.external_wrench(pose)]:
        with pytest.raises(cdpr.BadInput) as e:
            call()
        assert e.value.path == "pose" and words in str(e.value)


def test_zero_length_cable_names_the_pose():
    # The platform's origin where cable 1's attachment meets its anchor.
    r = S1.robot
    p = r.anchors[0] - r.attachments[0]
    poses = np.array([[1.0, 0.75, 1.0], p])
    for f in VECTORISED:
        with pytest.raises(cdpr.BadInput) as e:
            f(S1, poses)
        assert e.value.path == "poses[1]" and "zero length" in str(e.value)
    with pytest.raises(cdpr.BadInput) as e:
        r.wrench_matrix(p)
    assert "cable 1 (robot.cables[0]) has zero length" in str(e.value)


def test_bad_tensions_for_stiffness():
    p = S2.default_pose
    with pytest.raises(cdpr.BadInput, match="expected 8 values"):
        S2.robot.stiffness(p, np.ones(7))
    with pytest.raises(cdpr.BadInput, match="entry 2 must be finite and >= 0"):
        S2.robot.stiffness(p, [1, 1, -1, 1, 1, 1, 1, 1])
    with pytest.raises(cdpr.BadInput, match="entry 0 is not finite"):
        S2.robot.stiffness(p, [np.nan] * 8)


def test_bad_names():
    with pytest.raises(cdpr.BadInput) as e:
        cdpr.tension(S2, method="simplex")
    assert e.value.path == "method" and "expected one of: pairwise, clip, qp" in str(e.value)
    with pytest.raises(cdpr.BadInput) as e:
        cdpr.tensions(S2, [S2.default_pose], policy="biggest")
    assert e.value.path == "policy"
    with pytest.raises(cdpr.BadInput) as e:
        cdpr.tensions(S2, [S2.default_pose], policy="interval-midpoint")
    assert "needs redundancy r = 1" in str(e.value)
    with pytest.raises(cdpr.BadInput, match="mode: unknown `fast`"):
        cdpr.run(S1, mode="fast")
    # The horizon's range is the CLI's --horizon's, whatever the mode.
    for horizon in (0, 100_001):
        with pytest.raises(cdpr.BadInput) as e:
            cdpr.run(S1, mode="look-ahead", horizon=horizon)
        assert e.value.path == "horizon" and f"got {horizon}" in str(e.value)
    with pytest.raises(cdpr.BadInput, match="planner: unknown"):
        cdpr.plan(S1, planner="prm")
    with pytest.raises(cdpr.BadInput, match="shortcut: unknown"):
        cdpr.plan(S1, shortcut="none")
    # Underscores stand for hyphens.
    assert cdpr.tension(S2, method="closed_form", policy=None)["method"] == "closed-form"


def robot_args(**change):
    r = S1.robot
    args = dict(anchors=r.anchors, attachments=r.attachments, mass=1.0, t_min=1.0,
                t_max=300.0, motion="translational3")
    args.update(change)
    return args


@pytest.mark.parametrize(
    "change, path",
    [
        (dict(anchors=np.zeros((4, 2))), "anchors"),
        (dict(attachments=np.zeros((3, 3))), "attachments"),
        (dict(t_min=[1.0, 1.0]), "t_min"),
        (dict(t_max=np.full(4, np.nan)), "t_max"),
        (dict(mass=float("nan")), "mass"),
        (dict(mass=0.0), "robot.platform.mass"),
        (dict(t_min=-1.0), "robot.cables[0].t_min"),
        (dict(t_min=400.0), "robot.cables[0]"),
        (dict(motion="spherical"), "robot.motion"),
        (dict(anchors=np.zeros((2, 3)), attachments=np.zeros((2, 3))), "robot.cables"),
        (dict(gravity=[0, 0]), "gravity"),
        (dict(box=[0.2, 0.2, -0.1]), "robot.platform.box[2]"),
    ],
)
def test_bad_robot(change, path):
    with pytest.raises(cdpr.BadInput) as e:
        cdpr.Robot(**robot_args(**change))
    assert e.value.path == path, str(e.value)


def test_with_anchors_checks_the_count():
    with pytest.raises(cdpr.BadInput, match="expected an \\(m, 3\\) array"):
        S1.robot.with_anchors(np.zeros(3))
    with pytest.raises(cdpr.BadInput, match="expected 4 entries, got 3"):
        S1.robot.with_anchors(np.zeros((3, 3)))


def test_scene_needs_a_pose_when_it_names_none():
    with pytest.raises(cdpr.BadInput, match="pose: not given"):
        cdpr.tension(cdpr.Scene.from_robot(S1.robot))
