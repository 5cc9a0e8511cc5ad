"""The stubs `_cdpr.pyi` describe the module as built: mypy's stubtest compares every
name, signature, default and class of the stub with the runtime module."""

import subprocess
import sys

import pytest


def test_stubs_match_the_module(tmp_path):
    pytest.importorskip("mypy", reason="the stub check needs mypy (.ci/python-test installs it)")
    p = subprocess.run(
        # PyO3 classes are disjoint bases (PEP 800), which the stubs need not spell out.
        [sys.executable, "-m", "mypy.stubtest", "cdpr", "--ignore-disjoint-bases"],
        capture_output=True, text=True, cwd=tmp_path,
    )
    assert p.returncode == 0, p.stdout + p.stderr
    assert "Success" in p.stdout
