"""`cdpr.workspace` against `cdpr workspace --json` on the fixtures with a workspace box:
the same poses, verdicts and margins (to 1e-12), fraction and volume; and its errors."""

import json

import numpy as np
import pytest

import cdpr
from conftest import assert_same, fixture

SCENES = ["s1_story", "s2_ipanema1"]
CASES = [
    ("static", (4, 3, 5), None, None),
    ("static,wrench-closure", (3, 3, 3), None, None),
    ("static", (5, 2, 2), (0.2, 0.2, 0.3, 1.0, 0.9, 1.2), (0.05, -0.1, 0.2)),
    ("stiffness", (3, 2, 3), None, None),
    ("interference,static", (4, 3, 3), None, None),
]


def numbers(v):
    """Numbers as the CLI's comma-separated text (repr keeps every bit)."""
    return ",".join(repr(float(x)) for x in v)


def compare(cli, name, grid, conditions, box=None, orientation=None, **kwargs):
    """`cdpr.workspace(...)` equals `cdpr workspace ... --json` (to 1e-12); returns ours."""
    scene = cdpr.Scene.load(fixture(name))
    args = ["workspace", fixture(name), "--condition", conditions, "--grid", ",".join(map(str, grid))]
    if box is not None:
        args += ["--box", numbers(box)]
    if orientation is not None:
        args += ["--orientation", numbers(orientation)]
    if "wrench_box" in kwargs:
        args += ["--wrench-box", numbers(kwargs["wrench_box"])]
    if "wrench_vertices" in kwargs:
        args += ["--wrench-vertices", ";".join(numbers(v) for v in kwargs["wrench_vertices"])]
    if "stiffness_threshold" in kwargs:
        args += ["--stiffness-threshold", repr(kwargs["stiffness_threshold"])]
    code, out, err = cli(*args)
    assert code == 0, err
    ours = cdpr.workspace(scene, grid=grid, conditions=conditions.split(","), box=box,
                          orientation=orientation, **kwargs)
    assert ours["poses"].shape == (np.prod(grid), 6)
    for key in ["elapsed_ms", "poses_per_second"]:  # timings differ run to run
        assert ours.pop(key) > 0 and out.pop(key) > 0
    out.pop("scene_fingerprint")  # the CLI's provenance, not part of the dict
    assert_same(ours, out, name)
    return ours


@pytest.mark.parametrize("name", SCENES)
@pytest.mark.parametrize("conditions,grid,box,orientation", CASES)
def test_workspace_equals_the_cli(cli, name, conditions, grid, box, orientation):
    ours = compare(cli, name, grid, conditions, box, orientation)
    for k, c in ours["conditions"].items():
        assert c["feasible"].dtype == np.bool_ and c["margin"].dtype == np.float64
        # The margin's sign is the verdict (wrench closure asks for more than 1e-12).
        if k != "wrench-closure":
            assert np.array_equal(c["feasible"], c["margin"] >= 0)
    every = np.logical_and.reduce([c["feasible"] for c in ours["conditions"].values()])
    assert np.array_equal(ours["feasible"], every)


# Wrench sets in the robot's wrench coordinates: 3 for s1 (translational), 6 for s2.
WRENCHES = {
    "s1_story": {"wrench_box": (-4.0, -4.0, -6.0, 4.0, 4.0, 6.0)},
    "s2_ipanema1": {"wrench_vertices": [(0, 0, -20, 0, 0, 0), (5, 0, 0, 0, 0, 1.5),
                                        (-5, 0, 0, 0, 0, -1.5), (0, 5, 0, 1, 0, 0)]},
}


@pytest.mark.parametrize("name", SCENES)
def test_wrench_feasible_equals_the_cli(cli, name):
    ours = compare(cli, name, (4, 3, 3), "wrench-feasible,static", **WRENCHES[name])
    # The map's verdict is the conjunction of the two.
    wf, st = (ours["conditions"][c]["feasible"] for c in ("wrench-feasible", "static"))
    assert np.array_equal(ours["feasible"], wf & st)


@pytest.mark.parametrize("name", SCENES)
def test_stiffness_threshold_equals_the_cli(cli, name):
    low = compare(cli, name, (3, 3, 2), "stiffness")
    high = compare(cli, name, (3, 3, 2), "stiffness", stiffness_threshold=2500.0)
    # The margin is λ_min − threshold where K exists.
    a, b = low["conditions"]["stiffness"]["margin"], high["conditions"]["stiffness"]["margin"]
    defined = low["conditions"]["stiffness"]["feasible"]
    assert np.allclose(a[defined] - b[defined], 2500.0, rtol=0, atol=1e-9)


def test_every_cli_condition_together_equals_the_cli(cli):
    ours = compare(cli, "s1_story", (3, 3, 3),
                   "static,wrench-feasible,wrench-closure,interference,stiffness",
                   **WRENCHES["s1_story"])
    assert len(ours["conditions"]) == 5


def test_the_binding_knows_every_condition_the_cli_knows(cli):
    # The CLI lists its conditions when it meets an unknown one.
    code, _, err = cli("workspace", fixture("s1_story"), "--condition", "nonsense")
    assert code == 2, err
    known = err.split("(known: ")[1].split(")")[0].split(", ")
    assert "stiffness" in known and "interference" in known, err
    scene = cdpr.Scene.load(fixture("s1_story"))
    for c in known:
        out = cdpr.workspace(scene, grid=(2, 1, 1), conditions=[c], **WRENCHES["s1_story"])
        assert list(out["conditions"]) == [c]


def test_workspace_margins_equal_the_vectorised_call():
    scene = cdpr.Scene.load(fixture("s2_ipanema1"))
    ours = cdpr.workspace(scene, grid=(3, 4, 3))
    feasible, margin = cdpr.static_feasibility(scene, ours["poses"])
    static = ours["conditions"]["static"]
    assert np.array_equal(feasible, static["feasible"])
    assert np.allclose(margin, static["margin"], rtol=0, atol=1e-12)
    assert 0 < ours["feasible_fraction"] <= 1


@pytest.mark.parametrize(
    "kwargs,path",
    [
        ({"grid": (2, 0, 2)}, "grid[1]"),
        ({"conditions": ["static", "nonsense"]}, "conditions[1]"),
        ({"box": (0, 0, 1, 1, 1, 0)}, "box"),
        ({"box": (-1e308, 0, 0, 1e308, 1, 1)}, "box.min[0]"),
        ({"orientation": (0, 100.0, 0)}, "orientation[1]"),
        ({"conditions": ["wrench-feasible"], "wrench_vertices": np.zeros((0, 3))},
         "wrench_vertices"),
        ({"box": (0, 0, 0, 1, float("nan"), 1)}, "box"),
        ({"box": (0, 0, 1)}, "box"),
        ({"orientation": (0, 0)}, "orientation"),
        ({"conditions": ["wrench-feasible"]}, "conditions[0]"),
        ({"conditions": ["wrench-feasible"], "wrench_box": (1, 2, 3)}, "wrench_box"),
        ({"conditions": ["wrench-feasible"], "wrench_box": (0, 0, 1e300, 0, 0, 0)},
         "wrench_box[2]"),
        ({"conditions": ["wrench-feasible"], "wrench_vertices": [(0, 0, 0), (-2e10, 0, 0)]},
         "wrench_vertices[1][0]"),
        ({"conditions": ["wrench-feasible"], "wrench_vertices": [(0, 0)]}, "wrench_vertices[0]"),
        ({"conditions": ["stiffness"], "stiffness_threshold": -1.0}, "stiffness_threshold"),
        ({"conditions": ["static", "stiffness"], "box": (0, 0, 0, 1, 1, 1), "grid": (1, 1, 1),
          "wrench_box": (1, 2, 3, 4, 5, 6), "wrench_vertices": [(0, 0, 0)]}, "wrench_vertices"),
    ],
)
def test_workspace_bad_input(kwargs, path):
    scene = cdpr.Scene.load(fixture("s1_story"))
    with pytest.raises(cdpr.BadInput) as e:
        cdpr.workspace(scene, **kwargs)
    assert e.value.path == path, str(e.value)
    assert isinstance(e.value, ValueError)


def test_a_flat_box_is_one_layer_as_in_the_cli(cli):
    # Flat in z, as a planar scene's box: one layer of poses, volume 0, the CLI's verdicts.
    box = (0.2, 0.2, 0.9, 1.8, 1.3, 0.9)
    ours = compare(cli, "s1_story", (4, 3, 1), "static", box)
    assert np.all(ours["poses"][:, 2] == 0.9) and ours["volume_m3"] == 0.0
    many = cdpr.workspace(cdpr.Scene.load(fixture("s1_story")), grid=(4, 3, 5), box=box)
    assert many["poses"].shape == (12, 6)


def test_stiffness_refuses_a_cable_without_ea_as_the_cli_does(cli, tmp_path):
    text = json.loads(fixture("s1_story").read_text())
    del text["robot"]["cables"][2]["ea"]
    path = tmp_path / "no_ea.json"
    path.write_text(json.dumps(text))
    code, _, err = cli("workspace", path, "--condition", "static,stiffness", "--grid", "2,2,2")
    assert code == 2 and "robot.cables[2].ea" in err, err
    with pytest.raises(cdpr.BadInput) as e:
        cdpr.workspace(cdpr.Scene.load(path), grid=(2, 2, 2), conditions=["static", "stiffness"])
    assert e.value.path == "conditions[1]" and "robot.cables[2].ea" in str(e.value)
