"""A design study on Dask: which anchor layout of the S1 robot statically holds its
platform over most of a fixed grid of poses?

Each layout moves the four anchors of ``fixtures/s1_story.json`` (a 4-cable, 3-DOF
suspended robot, 5 kg platform, tensions 1..300 N, the frame 2 × 1.5 m with z measuring
depth below the anchor plane) to a rectangle of spreads ``sx`` × ``sy`` (m, centred over
the frame) at a height ``h`` above the frame's top (anchor plane ``z = −h``, m). Its score
is the fraction of a fixed pose grid inside the frame's workspace box that is statically
feasible (some tensions within the bounds hold the platform), from one vectorised call
``cdpr.static_feasibility(scene, poses, margin=False)`` per layout.

The sweep runs serially in this process and on a ``dask.distributed`` cluster, in chunks
of layouts, and the two results must be identical (integers: feasible poses per
layout). Every worker runs with ``RAYON_NUM_THREADS=1`` (one core each, or the workers'
thread pools would compete for the same cores).

    python design_study.py --quick          # 100 layouts, CI: LocalCluster(2) vs serial
    python design_study.py                  # 1000 layouts, timings for 1 and 2 workers
    python design_study.py --scheduler tcp://host:8786   # an existing cluster

Runs from any working directory. Exit status 1 when the distributed and serial results
differ.
"""

import argparse
import itertools
import json
import os
import sys
import time
from pathlib import Path

# The serial reference runs on one core, like each worker; set before cdpr first runs.
os.environ.setdefault("RAYON_NUM_THREADS", "1")

import numpy as np  # noqa: E402

import cdpr  # noqa: E402

ROOT = Path(__file__).resolve().parents[3]
DEFAULT_SCENE = ROOT / "fixtures" / "s1_story.json"

FULL = dict(heights=10, spreads_x=10, spreads_y=10, grid=(30, 24, 27), chunk=25)
QUICK = dict(heights=4, spreads_x=5, spreads_y=5, grid=(12, 9, 10), chunk=10)


def layouts(n_h, n_x, n_y):
    """(L, 3) layouts (h, sx, sy) on a grid, m: h ∈ [0, 0.5], sx ∈ [1.6, 2.8],
    sy ∈ [1.2, 2.1]."""
    hs = np.linspace(0.0, 0.5, n_h)
    sxs = np.linspace(1.6, 2.8, n_x)
    sys_ = np.linspace(1.2, 2.1, n_y)
    return np.array(list(itertools.product(hs, sxs, sys_)))


def anchors(layout, centre=(1.0, 0.75)):
    """The four anchors (m) of a layout, in the fixture's cable order (−x−y, +x−y,
    +x+y, −x+y)."""
    h, sx, sy = layout
    cx, cy = centre
    return np.array(
        [
            [cx - sx / 2, cy - sy / 2, -h],
            [cx + sx / 2, cy - sy / 2, -h],
            [cx + sx / 2, cy + sy / 2, -h],
            [cx - sx / 2, cy + sy / 2, -h],
        ]
    )


def pose_grid(scene, n):
    """(N, 3) positions on an n_x × n_y × n_z grid inside the workspace box, 0.1 m from
    its faces (zero orientation: the robot is translational)."""
    box = json.loads(scene.to_json())["workspace"]
    axes = [np.linspace(lo + 0.1, hi - 0.1, k) for lo, hi, k in zip(box["min"], box["max"], n)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)


def feasible_counts(scene, chunk, poses):
    """For each layout of `chunk`, how many of `poses` are statically feasible (int64)."""
    robot = scene.robot
    out = np.empty(len(chunk), dtype=np.int64)
    for i, layout in enumerate(chunk):
        s = scene.with_robot(robot.with_anchors(anchors(layout)))
        feasible, _ = cdpr.static_feasibility(s, poses, margin=False)
        out[i] = np.count_nonzero(feasible)
    return out


def timed_counts(scene, chunk, poses):
    """`feasible_counts` and the CPU seconds the process spent on it (with one rayon
    thread and one task at a time per worker, that is the task's own CPU time)."""
    t0 = time.process_time()
    counts = feasible_counts(scene, chunk, poses)
    return counts, time.process_time() - t0


def chunks(all_layouts, size):
    return [all_layouts[i : i + size] for i in range(0, len(all_layouts), size)]


def serial(scene, all_layouts, poses, size):
    """The sweep in this process: (counts, wall seconds, CPU seconds)."""
    t0 = time.perf_counter()
    out = [timed_counts(scene, c, poses) for c in chunks(all_layouts, size)]
    return np.concatenate([c for c, _ in out]), time.perf_counter() - t0, sum(t for _, t in out)


def distributed(client, scene, all_layouts, poses, size):
    """The sweep on `client`'s cluster: the scene (pickled as its JSON) and the poses
    broadcast once, one task per chunk, results gathered in submission order."""
    scene_f, poses_f = client.scatter([scene, poses], broadcast=True)
    # Warm up: every worker imports cdpr and starts its thread pool before the clock.
    client.run(lambda: cdpr.static_feasibility(scene, poses[:1], margin=False))
    t0 = time.perf_counter()
    futures = [client.submit(timed_counts, scene_f, c, poses_f, pure=False)
               for c in chunks(all_layouts, size)]
    out = client.gather(futures)
    wall = time.perf_counter() - t0
    return np.concatenate([c for c, _ in out]), wall, sum(t for _, t in out)


def local_cluster(workers):
    from dask.distributed import Client, LocalCluster

    cluster = LocalCluster(
        n_workers=workers,
        threads_per_worker=1,
        processes=True,
        dashboard_address=None,
        env={"RAYON_NUM_THREADS": "1"},
    )
    return cluster, Client(cluster)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="100 layouts, a coarse grid, 2 workers")
    ap.add_argument("--scene", type=Path, default=DEFAULT_SCENE, help="a 4-cable scene file")
    ap.add_argument("--workers", default=None, help="LocalCluster sizes to time, e.g. 1,2")
    ap.add_argument("--scheduler", default=None,
                    help="the address of a running scheduler (tcp://host:8786) instead")
    ap.add_argument("--out", type=Path, default=None, help="write the results as JSON here")
    args = ap.parse_args(argv)

    cfg = QUICK if args.quick else FULL
    scene = cdpr.Scene.load(args.scene)
    all_layouts = layouts(cfg["heights"], cfg["spreads_x"], cfg["spreads_y"])
    poses = pose_grid(scene, cfg["grid"])
    n_l, n_p = len(all_layouts), len(poses)
    print(f"{n_l} layouts × {n_p} poses ({n_l * n_p:.3g} evaluations), chunks of {cfg['chunk']}")

    reference, t_serial, cpu = serial(scene, all_layouts, poses, cfg["chunk"])
    rows = [("serial (this process, 1 thread)", 1, t_serial, cpu)]
    same = True
    if args.scheduler:
        from dask.distributed import Client

        with Client(args.scheduler) as client:
            n = len(client.scheduler_info()["workers"])
            counts, t, cpu = distributed(client, scene, all_layouts, poses, cfg["chunk"])
        rows.append((f"cluster at {args.scheduler}", n, t, cpu))
        same &= np.array_equal(counts, reference)
    else:
        sizes = [2] if args.quick else [1, 2]
        if args.workers:
            sizes = [int(w) for w in args.workers.split(",")]
        for w in sizes:
            cluster, client = local_cluster(w)
            try:
                counts, t, cpu = distributed(client, scene, all_layouts, poses, cfg["chunk"])
            finally:
                client.close()
                cluster.close()
            rows.append((f"LocalCluster, {w} worker{'s' if w > 1 else ''}", w, t, cpu))
            same &= np.array_equal(counts, reference)

    fraction = reference / n_p
    best = int(np.argmax(fraction))
    h, sx, sy = all_layouts[best]
    print(f"best layout: h = {h:.3f} m, sx = {sx:.3f} m, sy = {sy:.3f} m: "
          f"{fraction[best]:.1%} of the grid feasible (worst {fraction.min():.1%})")
    print("\n| run | workers | wall time (s) | wall per layout (ms) | CPU per layout (ms) "
          "| speed-up vs serial |")
    print("|---|---|---|---|---|---|")
    for name, w, t, cpu in rows:
        print(f"| {name} | {w or ''} | {t:.3f} | {1e3 * t / n_l:.3f} | {1e3 * cpu / n_l:.3f} "
              f"| {t_serial / t:.2f} |")
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"\n{os.cpu_count()} cores, load average {load:.2f} at the end")
    by_workers = {w: t for _, w, t, _ in rows[1:]}
    if 1 in by_workers and 2 in by_workers:
        print(f"\nspeed-up from 1 to 2 workers: {by_workers[1] / by_workers[2]:.2f}")
    print(f"\ndistributed results identical to the serial run: {same}")
    if args.out:
        args.out.write_text(json.dumps({
            "layouts": all_layouts.tolist(), "poses": n_p, "feasible": reference.tolist(),
            "timings": [{"run": n, "workers": w, "seconds": t, "cpu_seconds": c}
                        for n, w, t, c in rows],
            "identical": bool(same),
        }))
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
