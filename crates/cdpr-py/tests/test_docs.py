"""The example of docs/python.md runs and prints what it says."""

import re
import subprocess
import sys

from conftest import ROOT


def test_docs_example_runs():
    doc = (ROOT / "docs" / "python.md").read_text()
    code = re.search(r"## Example\n\n```python\n(.*?)```", doc, re.S).group(1)
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                         text=True, check=True).stdout.splitlines()
    assert out[0].startswith("ok (4, 2) [264.45"), out
    assert out[-1].endswith("of the poses hold [P2]'s load"), out
