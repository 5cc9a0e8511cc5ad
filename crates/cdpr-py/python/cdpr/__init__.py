"""cdpr: cable-driven parallel robots from Python.

The Rust library's face in Python, numpy arrays in and out. Units are SI throughout:
positions in m, angles in rad, forces and tensions in N, moments in N·m, masses in kg.
A pose is ``[x, y, z, roll, pitch, yaw]`` (m, rad; ``R = Rz(yaw)·Ry(pitch)·Rx(roll)``) or
``[x, y, z]`` (zero orientation); many poses are an ``(N, 6)`` or ``(N, 3)`` array.

- :class:`Scene` (a scene file: robot, load, obstacles, task, settings) and
  :class:`Robot` (cables, platform, motion pattern), immutable and picklable;
- :func:`tension` at one pose, the dict of ``cdpr tension --json``;
- vectorised over poses, the GIL released and rayon over the poses:
  :func:`static_feasibility`, :func:`tensions`, :func:`clearances`,
  :func:`cable_clearances`; :func:`workspace`, a map over a grid (``cdpr workspace``);
- :func:`plan` and :func:`run`, the dicts of ``cdpr plan|run --json``;
- :class:`BadInput` (a ``ValueError``) and :class:`NoSolution`, with the CLI's messages.

Rayon uses every core unless ``RAYON_NUM_THREADS`` is set before the first call (set it
to 1 in each Dask or multiprocessing worker).
"""

from ._cdpr import (
    BadInput,
    NoSolution,
    Robot,
    Scene,
    __version__,
    cable_clearances,
    clearances,
    plan,
    run,
    static_feasibility,
    tension,
    tensions,
    workspace,
)

__all__ = [
    "BadInput",
    "NoSolution",
    "Robot",
    "Scene",
    "__version__",
    "cable_clearances",
    "clearances",
    "plan",
    "run",
    "static_feasibility",
    "tension",
    "tensions",
    "workspace",
]
