"""Type stubs of the extension module ``cdpr._cdpr`` (re-exported by ``cdpr``).

Units: m, rad, N, N·m, kg, m/s². A pose is ``[x, y, z, roll, pitch, yaw]`` or
``[x, y, z]``; ``poses`` is an ``(N, 6)`` or ``(N, 3)`` array. Anything numpy reads as
numbers is accepted; a wrong shape or a NaN raises :class:`BadInput` (a ``ValueError``).
"""

import os
from typing import Any, Literal, Optional, Sequence, Tuple, Union, final, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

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

__version__: str

_FloatArray = NDArray[np.float64]
_BoolArray = NDArray[np.bool_]

class BadInput(ValueError):
    """Input cdpr rejects (the CLI's exit status 2), with the CLI's message.

    ``path`` is the JSON path (``robot.cables[3].anchor``) or argument (``poses[7]``) at
    fault, or None.
    """

    path: Optional[str]

class NoSolution(Exception):
    """A well-posed question without an answer (the CLI's exit status 1): no path to the
    goal, no anchors for a segment. The message is the CLI's reason.

    ``status`` is the CLI's status (``timeout``, ``invalid_start``, ``no_path``,
    ``no_anchors``, …) and ``result`` the dict ``--json`` prints.
    """

    status: Optional[str]
    result: dict[str, Any]

@final
class Robot:
    """A robot: cables, platform and motion pattern. Immutable; picklable."""

    def __new__(
        cls,
        anchors: ArrayLike,
        attachments: ArrayLike,
        *,
        mass: float,
        t_min: ArrayLike,
        t_max: ArrayLike,
        ea: Optional[ArrayLike] = None,
        motion: Literal["spatial6", "translational3", "planar3"] = "spatial6",
        com: Optional[ArrayLike] = None,
        box: Optional[ArrayLike] = None,
        box_center: Optional[ArrayLike] = None,
        gravity: Optional[ArrayLike] = None,
        name: str = "robot",
    ) -> Robot:
        """A robot from arrays, validated as a scene file's robot.

        anchors: (m, 3) cable exit points in the world frame, m.
        attachments: (m, 3) attachment points in the platform frame, m.
        mass: platform mass, kg (> 0).
        t_min, t_max: tension bounds, N (one number, or one per cable; 0 <= t_min < t_max).
        ea: axial stiffness E·A, N (one or per cable; default 1e5; only K₂ uses it).
        motion: the motion pattern (6, 3 and 3 degrees of freedom).
        com: centre of mass in the platform frame, m (default 0).
        box: the platform box's side lengths, m (for clearances; default none).
        box_center: the box's centre in the platform frame, m (default the origin).
        gravity: m/s² in the world frame (default (0, 0, -9.81)).
        """

    @staticmethod
    def from_json(text: str) -> Robot:
        """A robot from the JSON of a scene file's ``robot`` section."""

    def to_json(self) -> str:
        """The JSON of a scene file's ``robot`` section."""

    @property
    def name(self) -> str: ...
    @property
    def motion(self) -> str:
        """``spatial6``, ``translational3`` or ``planar3``."""

    @property
    def dof(self) -> int:
        """Degrees of freedom n (6 or 3)."""

    @property
    def cable_count(self) -> int:
        """Number of cables m."""

    @property
    def anchors(self) -> _FloatArray:
        """(m, 3) anchor points in the world frame, m."""

    @property
    def attachments(self) -> _FloatArray:
        """(m, 3) attachment points in the platform frame, m."""

    @property
    def t_min(self) -> _FloatArray:
        """(m,) lower tension bounds, N."""

    @property
    def t_max(self) -> _FloatArray:
        """(m,) upper tension bounds, N."""

    @property
    def ea(self) -> _FloatArray:
        """(m,) axial stiffness E·A, N."""

    @property
    def mass(self) -> float:
        """Platform mass, kg."""

    @property
    def inertia(self) -> _FloatArray:
        """(3, 3) inertia tensor about the centre of mass, platform frame, kg·m².

        The scene's ``robot.platform.inertia``, or its documented default (the solid box's;
        zero without a box). Read-only.
        """

    def with_anchors(self, anchors: ArrayLike) -> Robot:
        """A copy with the anchors moved: (m, 3), m, world frame."""

    def wrench_matrix(self, pose: ArrayLike) -> _FloatArray:
        """The wrench matrix J at ``pose``: (n, m), equilibrium ``J·t + w = 0``.

        Rows: force (N per N of tension), then moment (N·m per N) for spatial6; the kept
        components for the 3-DOF patterns. Raises BadInput where a cable has zero length.
        """

    def lengths(self, pose: ArrayLike) -> _FloatArray:
        """(m,) cable lengths at ``pose``, m."""

    def external_wrench(
        self,
        pose: ArrayLike,
        force: Optional[ArrayLike] = None,
        moment: Optional[ArrayLike] = None,
    ) -> _FloatArray:
        """(n,) external wrench w at ``pose``: gravity plus a load ``force`` (N) and
        ``moment`` (N·m) in the world frame."""

    def stiffness(
        self, pose: ArrayLike, tensions: ArrayLike, unstretched: bool = False
    ) -> dict[str, Any]:
        """The stiffness K = K₁ + K₂ at ``pose`` under ``tensions`` (m values, N, >= 0).

        Returns ``k1``, ``k2``, ``k`` (n × n, twist coordinates: N/m, N and N·m/rad
        blocks), ``k_euler`` (K in Euler-angle coordinates) and the floats
        ``frobenius``, ``spectral``, ``min_eigenvalue``. ``unstretched``: the cable
        spring constant is EA/l₀ with l₀ = l·EA/(EA + t) instead of EA/l.
        """

@final
class Scene:
    """A scene file: robot, load, obstacles, workspace, task, named poses and settings
    (docs/scene-format.md). Immutable; picklable (as its JSON)."""

    @staticmethod
    def load(path: Union[str, os.PathLike[str]]) -> Scene:
        """Reads and validates a scene file; BadInput names the file and JSON path."""

    @staticmethod
    def from_json(text: str) -> Scene:
        """Parses and validates a scene from JSON text."""

    @staticmethod
    def from_robot(
        robot: Robot, force: Optional[ArrayLike] = None, moment: Optional[ArrayLike] = None
    ) -> Scene:
        """A scene of ``robot`` alone, with a load ``force`` (N) and ``moment`` (N·m)."""

    def to_json(self) -> str:
        """The scene file's JSON (parses back to an equal scene)."""

    @property
    def robot(self) -> Robot: ...
    def with_robot(self, robot: Robot) -> Scene:
        """A copy with another robot, validated with the rest of the scene."""

    @property
    def default_pose(self) -> Optional[_FloatArray]:
        """(6,) the first named pose, else the task's start (m, rad), or None."""

    def external_wrench(self, pose: ArrayLike) -> _FloatArray:
        """(n,) gravity and the scene's load at ``pose``: N, N·m."""

def tension(
    scene: Scene,
    pose: Optional[ArrayLike] = None,
    method: Optional[
        Literal["clip", "pairwise", "cui", "qp", "closed-form", "improved-closed-form"]
    ] = None,
    policy: Optional[
        Literal["centroid", "min-norm", "min-sum", "interval-midpoint", "nearest-mid"]
    ] = None,
) -> dict[str, Any]:
    """The tension distribution at ``pose`` (default: the scene's default pose).

    The dict of ``cdpr tension --json``: ``status`` (``ok``, ``infeasible``,
    ``rank_deficient``, ``closed_form_failed``, ``qp_stalled``), ``feasible``,
    ``tensions`` ((m,), N, or None), ``t_particular`` (N), ``null_basis`` ((m, r),
    orthonormal), ``lambda`` (N), ``interval`` (r = 1, N), ``polygon`` ((k, 2) vertices in
    λ-space, N; r = 2 with the polygon methods), ``polygon_area`` (N²), ``centroid`` (N),
    ``active`` (bounds touched), ``t_min``, ``t_max`` (N), ``wrench`` (N, N·m). Method
    default ``clip``; policy default centroid (r = 2), interval midpoint (r = 1),
    min-norm otherwise. Underscores may replace hyphens.
    """

@overload
def static_feasibility(
    scene: Scene, poses: ArrayLike, *, margin: Literal[True] = True
) -> Tuple[_BoolArray, _FloatArray]:
    """Static feasibility at each pose: ``(feasible, margin)``, both (N,).

    ``feasible[i]``: some tensions within ``[t_min, t_max]`` balance gravity and the
    scene's load (``J·t + w = 0``). ``margin[i]`` (N): ``max s`` such that tensions
    within ``[t_min + s, t_max − s]`` balance it — the largest least slack to a bound; >= 0
    where feasible, <= 0 where not (how far the bounds would have to widen), -inf where J
    loses rank; the exact LP optimum of the workspace layer (the numbers of ``cdpr
    workspace`` and :func:`workspace`). ``margin=False``
    skips it (returns None) and is 10 to 35 times faster. The GIL is released; rayon runs
    the poses in parallel; results are in input order and independent of the thread count.
    """

@overload
def static_feasibility(
    scene: Scene, poses: ArrayLike, *, margin: Literal[False]
) -> Tuple[_BoolArray, None]: ...

def tensions(
    scene: Scene,
    poses: ArrayLike,
    method: Optional[str] = None,
    policy: Optional[str] = None,
) -> _FloatArray:
    """(N, m) the tensions :func:`tension` picks at each pose, N; a row of NaN where none
    exist (infeasible, J rank-deficient, a failing closed form) — the one place NaN is an
    answer."""

def clearances(scene: Scene, poses: ArrayLike) -> _FloatArray:
    """(N,) the platform box's signed distance to the nearest obstacle, m (negative =
    overlapping, inf without obstacles), as ``cdpr clearance``'s ``platform``."""

def cable_clearances(scene: Scene, poses: ArrayLike) -> _FloatArray:
    """(N, m) each cable's signed distance to the nearest obstacle, m, as ``cdpr
    clearance``'s ``cables``."""

def workspace(
    scene: Scene,
    grid: Optional[Tuple[int, int, int]] = None,
    conditions: Optional[Sequence[str]] = None,
    box: Optional[ArrayLike] = None,
    orientation: Optional[ArrayLike] = None,
    wrench_box: Optional[ArrayLike] = None,
    wrench_vertices: Optional[ArrayLike] = None,
    stiffness_threshold: Optional[float] = None,
) -> dict[str, Any]:
    """The workspace map of ``conditions`` over a grid, as ``cdpr workspace --json``.

    ``conditions``: names that must all hold — ``"static"`` (tensions within the bounds
    balance gravity and the load), ``"wrench-feasible"`` (they balance every wrench of a
    set), ``"wrench-closure"``, ``"interference"`` (no cable or platform collision) and
    ``"stiffness"``; default the scene's ``workspace_analysis.conditions``, else
    ``["static"]``. ``grid``: cells ``(nx, ny, nz)`` (default ``workspace_analysis.grid``,
    else ``(10, 10, 10)``), one pose at each cell centre, index ``i + nx·(j + ny·k)``.
    ``box``: ``(xmin, ymin, zmin, xmax, ymax, zmax)`` in m, default the scene's
    ``workspace``. ``orientation``: roll, pitch, yaw of every pose in rad (default
    ``workspace_analysis.orientation``, else zero). ``wrench_box``: the n lower, then the
    n upper bounds of the wrench set of ``wrench-feasible`` (N, N·m); ``wrench_vertices``:
    its vertices, (k, n) (N, N·m); default ``workspace_analysis.wrench_set``.
    ``stiffness_threshold``: the least eigenvalue of K that ``stiffness`` asks for, N/m
    (default ``workspace_analysis.stiffness_threshold``, else 0).

    The dict: ``poses`` ((N, 6), m and rad), ``conditions`` ({name: {``"feasible"``: bool
    (N,), ``"margin"``: float (N,)}}; margins in N for ``static`` — the largest least slack
    of the balancing tensions to their bounds, >= 0 exactly where feasible — and
    ``wrench-feasible`` (the least over the set's vertices), N per unit null vector for
    ``wrench-closure``, m for ``interference`` (the least clearance beyond the scene's),
    N/m for ``stiffness`` (λ_min(K) − threshold)), ``feasible`` (bool (N,), all hold),
    ``feasible_fraction`` (cells where all hold), ``volume_m3`` (m³, the feasible length
    of every x line, its ends bracketed to ``workspace_analysis.tolerance``, default 1e-6
    m, times the cell's y–z area), ``elapsed_ms``, ``poses_per_second``, ``status``, ``map`` (``"position"``).
    Raises BadInput for a zero cell count (``grid[i]``), an empty or non-finite box, an
    unknown condition (``conditions[i]``), ``wrench-feasible`` without a wrench set or
    with wrenches of the wrong length, a threshold out of range; NoSolution when
    ``workspace_analysis.time_limit`` runs out. The GIL is released; rayon maps the grid.
    """

def plan(
    scene: Scene,
    seed: Optional[int] = None,
    planner: Optional[Literal["rrt-star-apf", "rrt-star", "rrt-connect"]] = None,
    shortcut: Optional[Literal["greedy", "taut"]] = None,
) -> dict[str, Any]:
    """Plans the scene's task (``cdpr plan``); arguments override the scene's settings.

    The dict of ``cdpr plan --json``: ``status``, ``raw_path`` and ``path`` ((k, 3), m),
    ``path_length`` (m), ``min_clearance`` (m), ``cost_history`` ((j, 2): iteration,
    m), ``iterations``, ``tree_size``, ``elapsed_ms``, ``taut_candidates`` and, for a
    taut path, ``taut_choice`` (the homotopy class chosen), … Raises NoSolution (with this
    dict in ``result``) when no path reaches the goal. Same seed, same path.
    """

def run(
    scene: Scene,
    mode: Literal["paper", "look-ahead"] = "paper",
    horizon: int = 40,
    planner: Optional[Literal["rrt-star-apf", "rrt-star", "rrt-connect"]] = None,
    seed: Optional[int] = None,
) -> dict[str, Any]:
    """Plan, discretise, walk and reconfigure (``cdpr run``).

    The dict of ``cdpr run --json``: ``path`` and ``points`` (m; points are 6-vectors),
    ``reconfigurations``, ``final_anchors`` ((m, 3), m) and ``segments`` (per segment:
    anchors, tensions in N, clearances in m, the search). Raises NoSolution when no path
    or no anchors are found.
    """
