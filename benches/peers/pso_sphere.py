#!/usr/bin/env python3
"""Peer for benches/reconfig.rs: pyswarms GlobalBestPSO on the 8-D sphere, 40 particles,
100 iterations, the same coefficients as cdpr's `pso/sphere8_pyswarms_coefficients`
bench (w = 0.9, c1 = 0.5, c2 = 0.3, bounds +-5.12).

Prints one JSON line: {"task": ..., "median_s": ..., "runs": ..., "best_cost_median": ...}.
Usage: python pso_sphere.py [--reps 21]"""
import argparse, json, logging, statistics, time

import numpy as np
import pyswarms as ps

ap = argparse.ArgumentParser()
ap.add_argument("--reps", type=int, default=21)
a = ap.parse_args()
logging.disable(logging.CRITICAL)  # pyswarms logs every run at INFO


def sphere(x):  # (n_particles, dim) -> (n_particles,)
    return np.sum(x * x, axis=1)


bounds = (-5.12 * np.ones(8), 5.12 * np.ones(8))
opts = {"c1": 0.5, "c2": 0.3, "w": 0.9}
times, costs = [], []
for r in range(a.reps):
    np.random.seed(r)
    opt = ps.single.GlobalBestPSO(n_particles=40, dimensions=8, options=opts, bounds=bounds)
    t0 = time.perf_counter()
    cost, _ = opt.optimize(sphere, iters=100, verbose=False)
    times.append(time.perf_counter() - t0)
    costs.append(cost)
print(json.dumps({
    "task": "pso 8-D sphere, 40 particles x 100 iterations",
    "peer": f"pyswarms {ps.__version__}",
    "median_s": statistics.median(times),
    "runs": a.reps,
    "best_cost_median": statistics.median(costs),
}))
