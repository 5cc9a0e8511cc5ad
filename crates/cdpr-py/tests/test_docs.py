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
    # The first print is what the doc's comment says it is: the status, the polygon's
    # shape, and the first and last tensions to two decimals (read from the doc, not
    # copied here). numpy may wrap the array over several lines.
    said = re.search(r"# (\w+) (\(\d+, \d+\)) \[([\d.]+) … ([\d.]+)\] N", code)
    assert said, code
    status, shape, first, last = said.groups()
    text = " ".join(out)
    head, _, rest = text.partition("[")
    assert head.strip() == f"{status} {shape}", out
    printed = [float(x) for x in rest.partition("]")[0].split()]
    assert len(printed) == 8, out
    assert (f"{printed[0]:.2f}", f"{printed[-1]:.2f}") == (first, last), (out, first, last)
    assert out[-1].endswith("of the poses hold [P2]'s load"), out
