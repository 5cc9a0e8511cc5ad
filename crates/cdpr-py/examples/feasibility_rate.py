"""How fast is `cdpr.static_feasibility` on the IPAnema 1 stand-in (8 cables, 6-DOF)?

Times the vectorised call on 10⁶ poses (verdicts only, and with margins), beside what a
user would otherwise write: numpy for J and a loop of `scipy.optimize.linprog` per pose
(the feasibility LP, and the margin LP `max s`), timed on a subsample and extrapolated.
The poses are the Kronecker sequence of `benches/static_feasibility.rs` (coordinate k of
pose i is lo_k + (hi_k − lo_k)·frac(i·√p_k), p = 2, 3, 5, 7, 11, 13), so the criterion
figure of `cargo bench -p cdpr-py --bench static_feasibility` is the pure-Rust rate of
the same computation; its `py_core/workspace/s2_static_map_*` row is the pure-Rust rate
of the `cdpr.workspace` row (the map of the scene's workspace box). Runs from any
working directory.

    python feasibility_rate.py [--poses 1000000] [--lp-sample 1000] [--grid 100]
"""

import argparse
import time
from pathlib import Path

import numpy as np
from scipy.optimize import linprog

import cdpr

ROOT = Path(__file__).resolve().parents[3]
LO = np.array([-0.5, -0.5, 0.3, -0.2, -0.2, -0.2])
HI = np.array([0.5, 0.5, 1.3, 0.2, 0.2, 0.2])


def kronecker_poses(n):
    i = np.arange(1, n + 1, dtype=np.float64)[:, None]
    alpha = np.sqrt([2.0, 3.0, 5.0, 7.0, 11.0, 13.0])
    return LO + (HI - LO) * np.modf(i * alpha)[0]


def rotation(roll, pitch, yaw):
    """R = Rz(yaw)·Ry(pitch)·Rx(roll)."""
    cx, sx = np.cos(roll), np.sin(roll)
    cy, sy = np.cos(pitch), np.sin(pitch)
    cz, sz = np.cos(yaw), np.sin(yaw)
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return rz @ ry @ rx


def user_feasible(anchors, attachments, t_min, t_max, w, pose, with_margin):
    """What a user writes: J = [u; (R·b) × u] from numpy, then linprog (HiGHS)."""
    arms = attachments @ rotation(*pose[3:]).T
    v = anchors - (pose[:3] + arms)
    u = v / np.linalg.norm(v, axis=1)[:, None]
    j = np.vstack([u.T, np.cross(arms, u).T])
    m = len(t_min)
    if not with_margin:
        res = linprog(np.zeros(m), A_eq=j, b_eq=-w, bounds=list(zip(t_min, t_max)), method="highs")
        return res.status == 0
    eye, one = np.eye(m), np.ones((m, 1))
    res = linprog(np.r_[np.zeros(m), -1.0], A_ub=np.block([[-eye, one], [eye, one]]),
                  b_ub=np.r_[-t_min, t_max], A_eq=np.hstack([j, np.zeros((6, 1))]), b_eq=-w,
                  bounds=[(None, None)] * (m + 1), method="highs")
    return -res.fun


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--poses", type=int, default=10**6)
    ap.add_argument("--margin-poses", type=int, default=10**6)
    ap.add_argument("--lp-sample", type=int, default=1000)
    ap.add_argument("--grid", type=int, default=100, help="cells per axis of the workspace map")
    args = ap.parse_args()

    scene = cdpr.Scene.load(ROOT / "fixtures" / "s2_ipanema1.json")
    poses = kronecker_poses(args.poses)
    cdpr.static_feasibility(scene, poses[:1000])  # start the thread pool
    rows = []
    t0 = time.perf_counter()
    feasible, _ = cdpr.static_feasibility(scene, poses, margin=False)
    rows.append(("cdpr.static_feasibility, margin=False", args.poses, time.perf_counter() - t0, ""))
    mp = poses[: args.margin_poses]
    t0 = time.perf_counter()
    f2, margin = cdpr.static_feasibility(scene, mp)
    rows.append(("cdpr.static_feasibility (margins)", len(mp), time.perf_counter() - t0, ""))
    assert np.array_equal(f2, feasible[: len(mp)])
    g = args.grid
    t0 = time.perf_counter()
    ws = cdpr.workspace(scene, grid=(g, g, g))
    rows.append((f"cdpr.workspace, static, {g}³ grid (margins + boundary search)", g**3,
                 time.perf_counter() - t0, ""))
    print(f"workspace: feasible fraction {ws['feasible_fraction']:.4f}, "
          f"volume {ws['volume_m3']:.6f} m³")

    r = scene.robot
    w = scene.external_wrench([0, 0, 0, 0, 0, 0])  # gravity and the load; no lever (com = 0)
    assert np.allclose(w, scene.external_wrench(poses[0]))
    sample = poses[: args.lp_sample]
    for with_margin in (False, True):
        t0 = time.perf_counter()
        out = [user_feasible(r.anchors, r.attachments, r.t_min, r.t_max, w, p, with_margin)
               for p in sample]
        dt = time.perf_counter() - t0
        what = "margin LP" if with_margin else "feasibility LP"
        rows.append((f"numpy + linprog loop, {what}", len(sample), dt, "extrapolated"))
        if with_margin:
            err = np.max(np.abs(np.array(out) - margin[: len(sample)]))
            print(f"largest margin difference to linprog over {len(sample)} poses: {err:.2e} N")
        else:
            clear = np.abs(margin[: len(sample)]) > 1e-6
            agree = np.array(out)[clear] == feasible[: len(sample)][clear]
            print(f"verdicts agree with linprog on {agree.sum()} of {clear.sum()} poses away from the boundary")

    print(f"{feasible.mean():.1%} of {args.poses} poses feasible; RAYON_NUM_THREADS as set, "
          f"{cdpr.__version__}")
    print("\n| computation | poses timed | seconds | poses/s | 10⁶ poses (s) |")
    print("|---|---|---|---|---|")
    for name, n, dt, note in rows:
        rate = n / dt
        print(f"| {name} | {n} | {dt:.3f} | {rate:,.0f} | {1e6 / rate:.1f}{' (' + note + ')' if note else ''} |")


if __name__ == "__main__":
    main()
