#!/usr/bin/env python3
"""Peer for benches/tension.rs (`tension/s2/qp_min_norm_from_j_w`): quadprog on the SAME
S2 tension QP that cdpr solves,

    min ||t||^2  s.t.  J t + w = 0,  t_min <= t <= t_max      (J 6 x 8, S2 at [P2]'s pose)

read from the JSON that `cargo run -p cdpr-tension --example s2_qp_problem -- FILE` writes
(J as rows, w, t_min, t_max, and cdpr's answer t, which quadprog's answer is checked
against).  Timed: the solver call with matrices prebuilt, and building them plus the call.
Each figure is the median over --reps batches of the mean of --batch calls.

Prints one JSON line.  Usage: python qp_tension.py FILE [--reps 31] [--batch 2000]"""
import argparse, json, statistics, time

import numpy as np
import quadprog

ap = argparse.ArgumentParser()
ap.add_argument("file")
ap.add_argument("--reps", type=int, default=31)
ap.add_argument("--batch", type=int, default=2000)
a = ap.parse_args()
doc = json.load(open(a.file))
J = np.array(doc["j"], dtype=float)
w = np.array(doc["w"], dtype=float)
tmin = np.array(doc["t_min"], dtype=float)
tmax = np.array(doc["t_max"], dtype=float)
t_cdpr = np.array(doc["t"], dtype=float)
n, m = J.shape


def build():
    # quadprog: min 1/2 x'Gx - a'x  s.t.  C'x >= b, the first meq rows equalities.
    G = np.eye(m)
    C = np.hstack([J.T, np.eye(m), -np.eye(m)])
    b = np.concatenate([-w, tmin, -tmax])
    return G, np.zeros(m), C, b


G, av, C, b = build()
x = quadprog.solve_qp(G, av, C, b, meq=n)[0]
diff = float(np.max(np.abs(x - t_cdpr)))
residual = float(np.max(np.abs(J @ x + w)))


def timed(fn):
    per = []
    for _ in range(a.reps):
        t0 = time.perf_counter()
        for _ in range(a.batch):
            fn()
        per.append((time.perf_counter() - t0) / a.batch)
    return statistics.median(per)


solve_only = timed(lambda: quadprog.solve_qp(G, av, C, b, meq=n))
build_and_solve = timed(lambda: quadprog.solve_qp(*build(), meq=n))
print(json.dumps({
    "task": "S2 tension QP min |t|^2, J 6x8, [P2] pose and load",
    "peer": "quadprog 0.1.14 (Goldfarb-Idnani, Fortran) via numpy " + np.__version__,
    "solve_only_median_us": solve_only * 1e6,
    "build_and_solve_median_us": build_and_solve * 1e6,
    "max_abs_diff_vs_cdpr_N": diff,
    "max_abs_residual_N": residual,
    "reps": a.reps,
    "batch": a.batch,
}))
