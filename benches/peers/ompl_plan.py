#!/usr/bin/env python3
"""OMPL 2.0.1 (PyPI `ompl`) RRT* on cdpr's planning scenes, the peer of
`cargo bench -p cdpr-benches --bench plan`.

Usage: python ompl_plan.py [--runs N] [--budget S] [--resolution M] [--json] [SCENE ...]
(default scenes: fixtures/s1_paper.json, s3_blocked.json, s4_clutter.json).

Clearance rule -- the same as cdpr-plan's CdprChecker: the platform BOX (robot.platform.box,
at the task's orientation) must keep an exact signed distance >= x_lower = planner.band[0]
to every obstacle (coal 3.0.3's GJK distance; an AABB gap test skips far obstacles first),
and its reference point must stay in the scene's workspace (OMPL's state bounds). Motions are
checked by OMPL's DiscreteMotionValidator every --resolution metres (default 0.002 m);
cdpr checks the exact swept hull instead, which is at least as strict.

Per scene and planner it reports medians over --runs seeds: time to the first exact
solution (RRT*: the objective's cost threshold set to 1e9, so solve() returns at the first
solution, as ompl_cylinder.py does), its length, the length after simplifySolution(), and
for RRT* the length after a --budget second run. A Python validity checker costs several
microseconds per call, so the validity-check count is reported beside the wall time."""
import argparse, json, math, os, statistics, time
import numpy as np
import coal
from ompl import base as ob, geometric as og, util as ou

here = os.path.dirname(os.path.abspath(__file__))
fixtures = os.path.join(here, "../../fixtures")


def rot(euler):
    a, b, g = euler
    ca, sa, cb, sb, cg, sg = math.cos(a), math.sin(a), math.cos(b), math.sin(b), math.cos(g), math.sin(g)
    rx = np.array([[1, 0, 0], [0, ca, -sa], [0, sa, ca]])
    ry = np.array([[cb, 0, sb], [0, 1, 0], [-sb, 0, cb]])
    rz = np.array([[cg, -sg, 0], [sg, cg, 0], [0, 0, 1]])
    return rz @ ry @ rx


def rot_z_to(d):
    """A rotation taking +z to the unit vector d (coal's cylinder axis is its local z)."""
    z = np.array([0.0, 0.0, 1.0])
    v = np.cross(z, d)
    c = float(np.dot(z, d))
    if np.linalg.norm(v) < 1e-12:
        return np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    k = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    return np.eye(3) + k + k @ k * (1.0 / (1.0 + c))


class Scene:
    def __init__(self, path):
        s = json.load(open(path))
        self.name = os.path.basename(path)
        self.ws = (s["workspace"]["min"], s["workspace"]["max"])
        self.start, self.goal = s["task"]["start"], s["task"]["goal"]
        self.R = rot([math.radians(x) for x in s["task"].get("euler_deg", [0, 0, 0])])
        self.x_lower = s.get("planner", {}).get("band", [0.01, 0.02])[0]
        self.goal_radius = s.get("planner", {}).get("goal_radius", 0.02)
        sx, sy, sz = s["robot"]["platform"]["box"]
        self.platform = coal.Box(sx, sy, sz)
        # platform AABB half extents at its orientation
        self.ph = np.abs(self.R) @ np.array([sx, sy, sz]) / 2
        self.keep = []
        self.obs = []  # (geometry, transform, aabb_lo, aabb_hi)
        for o in s.get("obstacles", []):
            (kind, spec), = o.items()
            if kind == "cylinder":
                a, b, r = np.array(spec["a"]), np.array(spec["b"]), spec["radius"]
                h = np.linalg.norm(b - a)
                Rc = rot_z_to((b - a) / h)
                g, T = coal.Cylinder(r, h), coal.Transform3s(Rc, (a + b) / 2)
                lo, hi = np.minimum(a, b) - r, np.maximum(a, b) + r
            elif kind == "box":
                c, he = np.array(spec["center"]), np.array(spec["half_extents"])
                Rb = rot([math.radians(x) for x in spec.get("euler_deg", [0, 0, 0])])
                g, T = coal.Box(*(2 * he)), coal.Transform3s(Rb, c)
                e = np.abs(Rb) @ he
                lo, hi = c - e, c + e
            elif kind == "sphere":
                c, r = np.array(spec["center"]), spec["radius"]
                g, T = coal.Sphere(r), coal.Transform3s(np.eye(3), c)
                lo, hi = c - r, c + r
            else:
                raise SystemExit(f"{self.name}: obstacle kind {kind} not supported by this peer")
            self.keep.append(g)  # ComputeDistance keeps raw pointers: keep g alive
            self.obs.append((coal.ComputeDistance(self.platform, g), T, lo.tolist(), hi.tolist()))
        self.req, self.res = coal.DistanceRequest(), coal.DistanceResult()
        self.checks = 0

    def clearance(self, p):
        """Exact signed distance of the platform box at p to the nearest obstacle."""
        self.checks += 1
        T = coal.Transform3s(self.R, np.array(p))
        best = math.inf
        ph = self.ph
        for cd, To, lo, hi in self.obs:
            gap2 = 0.0
            for k in range(3):
                d = max(lo[k] - (p[k] + ph[k]), (p[k] - ph[k]) - hi[k], 0.0)
                gap2 += d * d
            if gap2 > 0 and math.sqrt(gap2) >= min(best, self.x_lower):
                continue
            self.res.clear()
            d = cd(T, To, self.req, self.res)
            best = min(best, d)
            if best < self.x_lower:
                return best
        return best

    def is_valid(self, state):
        return self.clearance((state[0], state[1], state[2])) >= self.x_lower


def make_setup(sc, resolution):
    space = ob.RealVectorStateSpace(3)
    bounds = ob.RealVectorBounds(3)
    for i in range(3):
        bounds.setLow(i, sc.ws[0][i])
        bounds.setHigh(i, sc.ws[1][i])
    space.setBounds(bounds)
    ss = og.SimpleSetup(space)
    ss.setStateValidityChecker(sc.is_valid)
    s, g = space.allocState(), space.allocState()
    for i in range(3):
        s[i], g[i] = sc.start[i], sc.goal[i]
    ss.setStartAndGoalStates(s, g, sc.goal_radius)
    si = ss.getSpaceInformation()
    si.setStateValidityCheckingResolution(resolution / space.getMaximumExtent())
    ss.setOptimizationObjective(ob.PathLengthOptimizationObjective(si))
    return ss, si


def run_once(sc, name, budget, resolution):
    ss, si = make_setup(sc, resolution)
    ss.getOptimizationObjective().setCostThreshold(ob.Cost(1e9))
    ss.setPlanner(getattr(og, name)(si))
    ss.setup()
    sc.checks = 0
    pdef = ss.getProblemDefinition()
    ptc = ob.plannerOrTerminationCondition(ob.timedPlannerTerminationCondition(budget),
                                           ob.exactSolnPlannerTerminationCondition(pdef))
    t0 = time.perf_counter()
    ss.solve(ptc)
    t_first = time.perf_counter() - t0
    ok = ss.haveExactSolutionPath()
    length = ss.getSolutionPath().length() if ok else math.nan
    checks = sc.checks
    ss.simplifySolution(0.2)
    simp = ss.getSolutionPath().length() if ok else math.nan
    full = None
    if name == "RRTstar":
        ss2, si2 = make_setup(sc, resolution)
        ss2.setPlanner(og.RRTstar(si2))
        ss2.setup()
        ss2.solve(budget)
        full = ss2.getSolutionPath().length() if ss2.haveExactSolutionPath() else math.nan
    return dict(ok=ok, t_first_ms=t_first * 1e3, length=length, simplified=simp,
                checks=checks, budget_length=full)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scenes", nargs="*")
    ap.add_argument("--runs", type=int, default=7)
    ap.add_argument("--budget", type=float, default=1.0)
    ap.add_argument("--resolution", type=float, default=0.002)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    scenes = a.scenes or [os.path.join(fixtures, f) for f in
                          ("s1_paper.json", "s3_blocked.json", "s4_clutter.json")]
    ou.setLogLevel(ou.LOG_ERROR)
    ou.RNG.setSeed(12345)
    out = {}
    for path in scenes:
        sc = Scene(path)
        for name in ("RRTstar", "RRTConnect"):
            runs = [run_once(sc, name, a.budget, a.resolution) for _ in range(a.runs)]
            med = lambda k: statistics.median(r[k] for r in runs if r[k] is not None and not math.isnan(r[k])) \
                if any(r[k] is not None and not math.isnan(r[k]) for r in runs) else math.nan
            res = dict(solved=sum(r["ok"] for r in runs), runs=a.runs, t_first_ms=med("t_first_ms"),
                       length=med("length"), simplified=med("simplified"), checks=med("checks"))
            if name == "RRTstar":
                res["budget_s"] = a.budget
                res["budget_length"] = med("budget_length")
            out[f"{sc.name}/{name}"] = res
            if not a.json:
                line = (f"{sc.name:16} {name:10} solved {res['solved']}/{a.runs}; first solution "
                        f"{res['t_first_ms']:.2f} ms ({res['checks']:.0f} validity checks), length "
                        f"{res['length']:.4f} m, after simplifySolution {res['simplified']:.4f} m")
                if name == "RRTstar":
                    line += f"; after a {a.budget:g} s run {res['budget_length']:.4f} m"
                print(line, flush=True)
    if a.json:
        print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
