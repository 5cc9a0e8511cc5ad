#!/usr/bin/env python3
"""Peer for benches/workspace.rs (`workspace/*_margins_1000_poses`): what a user would
write without cdpr — a loop of scipy.optimize.linprog, one LP per pose, for the static
feasibility margin on the SAME grid poses,

    max s  s.t.  J t + w = 0,  t_min + s <= t <= t_max - s      (variables t, s)

read from the JSON that `cargo run --release -p cdpr-benches --example workspace_problems
-- FILE` writes (J, w per pose, the bounds, and cdpr's margin, which linprog's is checked
against).  Timed: the loop of linprog calls with J and w prebuilt (building J in numpy is
not counted, so the peer is favoured).  The figure is the time for 1000 poses, from the
median of --reps passes over --poses poses (default all 1000).

Prints one JSON line.  Usage: python linprog_workspace.py FILE [--reps 3] [--poses 1000]"""
import argparse, json, statistics, time

import numpy as np
import scipy
from scipy.optimize import linprog

ap = argparse.ArgumentParser()
ap.add_argument("file")
ap.add_argument("--reps", type=int, default=3)
ap.add_argument("--poses", type=int, default=1000)
a = ap.parse_args()
doc = json.load(open(a.file))


def margin(J, w, tmin, tmax):
    n, m = J.shape
    c = np.zeros(m + 1)
    c[m] = -1.0
    a_eq = np.hstack([J, np.zeros((n, 1))])
    eye = np.eye(m)
    ones = np.ones((m, 1))
    a_ub = np.vstack([np.hstack([-eye, ones]), np.hstack([eye, ones])])
    b_ub = np.concatenate([-tmin, tmax])
    res = linprog(c, A_ub=a_ub, b_ub=b_ub, A_eq=a_eq, b_eq=-w,
                  bounds=[(None, None)] * (m + 1), method="highs")
    return res.x[m] if res.status == 0 else float("nan")


out = {"peer": "scipy.optimize.linprog (HiGHS) " + scipy.__version__ + ", one LP per pose"}
for tag, prob in doc.items():
    tmin = np.array(prob["t_min"], dtype=float)
    tmax = np.array(prob["t_max"], dtype=float)
    poses = prob["poses"][: a.poses]
    js = [np.array(p["j"], dtype=float) for p in poses]
    ws = [np.array(p["w"], dtype=float) for p in poses]
    ours = np.array([p["margin"] for p in poses])
    theirs = np.array([margin(J, w, tmin, tmax) for J, w in zip(js, ws)])
    ok = np.isfinite(theirs)
    per = []
    for _ in range(a.reps):
        t0 = time.perf_counter()
        for J, w in zip(js, ws):
            margin(J, w, tmin, tmax)
        per.append((time.perf_counter() - t0) / len(poses))
    med = statistics.median(per)
    out[tag] = {
        "scene": prob["scene"],
        "poses": len(poses),
        "per_pose_us": med * 1e6,
        "per_1000_poses_ms": med * 1e6,
        "poses_per_second": 1.0 / med,
        "solved": int(ok.sum()),
        "max_margin_difference_n": float(np.max(np.abs(theirs[ok] - ours[ok]))) if ok.any() else None,
        "verdicts_agree": int(np.sum((theirs[ok] >= 0) == (ours[ok] >= 0))),
    }
print(json.dumps(out))
