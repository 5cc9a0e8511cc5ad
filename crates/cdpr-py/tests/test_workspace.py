"""`cdpr.workspace` against `cdpr workspace --json` on the fixtures with a workspace box:
the same poses, verdicts and margins (to 1e-12), fraction and volume; and its errors."""

import numpy as np
import pytest

import cdpr
from conftest import assert_same, fixture

SCENES = ["s1_story", "s2_ipanema1"]
CASES = [
    ("static", (4, 3, 5), None, None),
    ("static,wrench-closure", (3, 3, 3), None, None),
    ("static", (5, 2, 2), (0.2, 0.2, 0.3, 1.0, 0.9, 1.2), (0.05, -0.1, 0.2)),
]


@pytest.mark.parametrize("name", SCENES)
@pytest.mark.parametrize("conditions,grid,box,orientation", CASES)
def test_workspace_equals_the_cli(cli, name, conditions, grid, box, orientation):
    scene = cdpr.Scene.load(fixture(name))
    args = ["workspace", fixture(name), "--condition", conditions, "--grid", ",".join(map(str, grid))]
    if box is not None:
        args += ["--box", ",".join(repr(v) for v in box)]
    if orientation is not None:
        args += ["--orientation", ",".join(repr(v) for v in orientation)]
    code, out, err = cli(*args)
    assert code == 0, err
    ours = cdpr.workspace(scene, grid=grid, conditions=conditions.split(","), box=box,
                          orientation=orientation)
    assert ours["poses"].shape == (np.prod(grid), 6)
    for key in ["elapsed_ms", "poses_per_second"]:  # timings differ run to run
        assert ours.pop(key) > 0 and out.pop(key) > 0
    assert_same(ours, out, name)
    for c in ours["conditions"].values():
        assert c["feasible"].dtype == np.bool_ and c["margin"].dtype == np.float64
        # The static margin's sign is its verdict.
    static = ours["conditions"]["static"]
    assert np.array_equal(static["feasible"], static["margin"] >= 0)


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
        ({"box": (0, 0, 0, 1, 1, 0)}, "box"),
        ({"box": (0, 0, 0, 1, float("nan"), 1)}, "box"),
        ({"box": (0, 0, 1)}, "box"),
        ({"orientation": (0, 0)}, "orientation"),
    ],
)
def test_workspace_bad_input(kwargs, path):
    scene = cdpr.Scene.load(fixture("s1_story"))
    with pytest.raises(cdpr.BadInput) as e:
        cdpr.workspace(scene, **kwargs)
    assert e.value.path == path, str(e.value)
    assert isinstance(e.value, ValueError)
