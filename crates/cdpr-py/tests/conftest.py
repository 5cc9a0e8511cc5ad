"""Shared fixtures: the repository's scene files and the release `cdpr` binary, built
once per session with cargo, whose `--json` output the bindings are checked against."""

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import cdpr

ROOT = Path(__file__).resolve().parents[3]
FIXTURES = sorted((ROOT / "fixtures").glob("*.json"))


def fixture(name):
    """The path of fixtures/NAME.json."""
    return ROOT / "fixtures" / f"{name}.json"


@pytest.fixture(scope="session")
def cli():
    """Runs the release `cdpr` binary: `cli(*args)` → (exit status, parsed --json, stderr)."""
    subprocess.run(
        ["cargo", "build", "--release", "--quiet", "-p", "cdpr-cli"], cwd=ROOT, check=True
    )
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    binary = target / "release" / "cdpr"

    def run(*args):
        p = subprocess.run(
            [str(binary), *map(str, args), "--json"], capture_output=True, text=True
        )
        body = json.loads(p.stdout) if p.stdout.strip() else None
        return p.returncode, body, p.stderr.strip()

    return run


def pose_arg(pose):
    """A pose as the CLI's `--pose` text (repr keeps every bit of a float)."""
    return ",".join(repr(float(v)) for v in pose)


def assert_same(ours, theirs, where=""):
    """Equal structures, numbers to 1e-12 (relative to max(1, |value|))."""
    if isinstance(theirs, dict):
        assert isinstance(ours, dict), where
        # The CLI's envelope (its JSON schema's version and the units of its keys) is
        # not part of the bindings' dicts.
        theirs = {k: v for k, v in theirs.items() if k not in ("schema_version", "units")}
        assert set(ours) == set(theirs), (where, set(ours) ^ set(theirs))
        for k in theirs:
            assert_same(ours[k], theirs[k], f"{where}.{k}")
    elif isinstance(theirs, list):
        a = ours.tolist() if isinstance(ours, np.ndarray) else ours
        assert isinstance(a, list) and len(a) == len(theirs), where
        for i, (x, y) in enumerate(zip(a, theirs)):
            assert_same(x, y, f"{where}[{i}]")
    elif isinstance(theirs, float) or (
        isinstance(theirs, int) and not isinstance(theirs, bool) and isinstance(ours, float)
    ):
        assert abs(float(ours) - theirs) <= 1e-12 * max(1.0, abs(theirs)), (where, ours, theirs)
    else:
        assert ours == theirs, (where, ours, theirs)


def scene_poses(scene, n=40, seed=0):
    """`n` poses spread over the scene's workspace box (or around its default pose), with
    small angles for 6-DOF robots: a seeded, reproducible set."""
    rng = np.random.default_rng(seed)
    text = json.loads(scene.to_json())
    if "workspace" in text:
        lo, hi = np.array(text["workspace"]["min"]), np.array(text["workspace"]["max"])
    else:
        c = np.asarray(scene.default_pose[:3])
        lo, hi = c - 0.4, c + 0.4
    xyz = rng.uniform(lo, hi, size=(n, 3))
    if scene.robot.motion == "spatial6":
        ang = rng.uniform(-0.15, 0.15, size=(n, 3))
    else:
        ang = np.zeros((n, 3))
    return np.hstack([xyz, ang])


@pytest.fixture(params=[p.stem for p in FIXTURES])
def scene_name(request):
    return request.param


@pytest.fixture
def scene(scene_name):
    return cdpr.Scene.load(fixture(scene_name))
