#!/usr/bin/env python3
"""coal 3.0.3 (and python-fcl 0.7) on the shapes of cdpr's `benches/collide.rs`.

Usage: python collision.py [--shapes target/peers/collide_shapes.json] [--n 20000] [--reps 7]

`cargo bench -p cdpr-benches --bench collide` writes the shapes and poses it times to
target/peers/collide_shapes.json; this script reads the same file, so both time the same
queries:
  pair/box_capsule, pair/box_cylinder, pair/hull16_hull16: box 0.2 x 0.2 x 0.1 at the
      origin against a capsule / cylinder (r 0.05, length 0.3) or a hull of 16 points
      against another, at 100 poses 0.4-0.6 m away, cycled;
  s1/platform_box: the S1 platform box against the S1 cylinder (r 0.25, axis (0.5, 0.75,
      0.5)-(1.5, 0.75, 0.5)) at 100 poses;
  s1/platform_swept_hull: the hull of the box's 16 vertices at both ends of a 0.015 m step
      (coal: hull prebuilt, and built per query with qhull as cdpr does);
  s1/cable_swept_triangle: cable 1's triangle (anchor, B(S0), B(S1)) against the cylinder;
  set/nearest_box/N: the nearest of N random boxes to the platform box, via coal's
      DynamicAABBTreeCollisionManager.
Timings include the Python call overhead (reported first); medians of --reps runs.
The distances of the first queries are printed next to cdpr's, as a cross-check."""
import argparse, json, os, statistics, sys, time
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
ap = argparse.ArgumentParser()
ap.add_argument("--shapes", default=os.path.join(here, "../../target/peers/collide_shapes.json"))
ap.add_argument("--n", type=int, default=20000)
ap.add_argument("--reps", type=int, default=7)
ap.add_argument("--json", action="store_true", help="print the medians as one JSON object")
a = ap.parse_args()
if not os.path.exists(a.shapes):
    sys.exit(f"{a.shapes} missing: run `cargo bench -p cdpr-benches --bench collide` first")
S = json.load(open(a.shapes))

import coal

results = {}


def bench(name, fn, count):
    out = []
    n = min(a.n, max(count, 2000)) if count > 100 else a.n
    for _ in range(a.reps):
        t0 = time.perf_counter()
        for k in range(n):
            fn(k % count)
        out.append(time.perf_counter() - t0)
    results[name] = statistics.median(out) / n * 1e6


def tf(rot, t):
    return coal.Transform3s(np.asarray(rot, dtype=float), np.asarray(t, dtype=float))


def hull(points):
    v = coal.StdVec_Vec3s()
    for q in points:
        v.append(np.asarray(q, dtype=float))
    return coal.Convex.convexHull(v, False, "")


I = coal.Transform3s()
req = coal.DistanceRequest()
res = coal.DistanceResult()
bench("python loop + call overhead (no-op)", lambda k: None, 100)

# ------------------------------------------------------------------ pairs
hx, hy, hz = S["box_half_extents"]
box = coal.Box(2 * hx, 2 * hy, 2 * hz)
poses = [tf(p["r"], p["t"]) for p in S["pair_poses"]]
cap = coal.Capsule(0.05, 0.3)
cyl = coal.Cylinder(0.05, 0.3)
h1, h2 = hull(S["hull1"]), hull(S["hull2"])
cross = {}
for name, g1, g2 in (("box_capsule", box, cap), ("box_cylinder", box, cyl),
                     ("hull16_hull16", h1, h2)):
    cd = coal.ComputeDistance(g1, g2)

    def f(k, cd=cd):
        res.clear()
        return cd(I, poses[k], req, res)
    bench(f"coal pair/{name}", f, len(poses))
    cross[name] = [f(k) for k in range(3)]
cdpr3 = S["cdpr_first3"]

# ------------------------------------------------------------------ S1
c = S["s1_cylinder"]
ca, cb = np.array(c["a"]), np.array(c["b"])
axis = (cb - ca) / np.linalg.norm(cb - ca)
# coal's cylinder runs along its local z: rotate z onto the axis (here x).
zx = np.cross([0, 0, 1.0], axis)
if np.linalg.norm(zx) < 1e-12:
    R = np.eye(3)
else:
    k_ = zx / np.linalg.norm(zx)
    ang = np.arccos(np.clip(axis[2], -1, 1))
    K = np.array([[0, -k_[2], k_[1]], [k_[2], 0, -k_[0]], [-k_[1], k_[0], 0]])
    R = np.eye(3) + np.sin(ang) * K + (1 - np.cos(ang)) * K @ K
s1cyl = coal.Cylinder(c["radius"], float(np.linalg.norm(cb - ca)))
T_cyl = tf(R, (ca + cb) / 2)
hulls = [hull(h) for h in S["s1_hulls"]]
starts = [tf(np.eye(3), np.mean(np.asarray(h[:8]), axis=0)) for h in S["s1_hulls"]]
def triangle(t):
    # coal has no TriangleP-cylinder distance: a two-faced Convex is the triangle.
    v = coal.StdVec_Vec3s()
    for p in t:
        v.append(np.asarray(p, dtype=float))
    f = coal.StdVec_Triangle()
    f.append(coal.Triangle(0, 1, 2))
    f.append(coal.Triangle(0, 2, 1))
    return coal.Convex(v, f)


tris = [triangle(t) for t in S["s1_triangles"]]
platform = coal.Box(2 * hx, 2 * hy, 2 * hz)
cd_box = coal.ComputeDistance(platform, s1cyl)


def s1_box(k):
    res.clear()
    return cd_box(starts[k], T_cyl, req, res)


def s1_hull(k):
    res.clear()
    return coal.distance(hulls[k], I, s1cyl, T_cyl, req, res)


def s1_hull_built(k):
    res.clear()
    return coal.distance(hull(S["s1_hulls"][k]), I, s1cyl, T_cyl, req, res)


def s1_tri(k):
    res.clear()
    return coal.distance(tris[k], I, s1cyl, T_cyl, req, res)


def s1_tri_built(k):
    res.clear()
    return coal.distance(triangle(S["s1_triangles"][k]), I, s1cyl, T_cyl, req, res)


bench("coal s1/platform_box", s1_box, len(starts))
bench("coal s1/platform_swept_hull (prebuilt hull)", s1_hull, len(hulls))
bench("coal s1/platform_swept_hull (qhull per query)", s1_hull_built, len(hulls))
bench("coal s1/cable_swept_triangle (prebuilt)", s1_tri, len(tris))
bench("coal s1/cable_swept_triangle (built per query)", s1_tri_built, len(tris))
s1_first = {"platform_box": [s1_box(k) for k in range(3)],
            "platform_swept_hull": [s1_hull(k) for k in range(3)],
            "cable_swept_triangle": [s1_tri(k) for k in range(3)]}

# ------------------------------------------------------------------ sets
set_first = {}
for st in S["sets"]:
    n = st["n"]
    mgr = coal.DynamicAABBTreeCollisionManager()
    objs = [coal.CollisionObject(coal.Box(2 * b["h"][0], 2 * b["h"][1], 2 * b["h"][2]),
                                 tf(b["r"], b["c"])) for b in st["boxes"]]
    for o in objs:
        mgr.registerObject(o)
    mgr.setup()
    qs = [coal.CollisionObject(coal.Box(2 * hx, 2 * hy, 2 * hz), tf(q["r"], q["t"]))
          for q in st["queries"]]
    cb_ = coal.DistanceCallBackDefault()

    def f(k, mgr=mgr, qs=qs, cb_=cb_):
        cb_.data.clear()
        mgr.distance(qs[k], cb_)
        return cb_.data.result.min_distance
    bench(f"coal set/nearest_box/{n}", f, len(qs))
    set_first[n] = ([f(k) for k in range(3)], st["cdpr_first3"])

# ------------------------------------------------------------------ python-fcl (pairs)
try:
    import fcl
    fbox = fcl.Box(2 * hx, 2 * hy, 2 * hz)
    for name, g2 in (("box_capsule", fcl.Capsule(0.05, 0.3)),
                     ("box_cylinder", fcl.Cylinder(0.05, 0.3))):
        o1 = fcl.CollisionObject(fbox, fcl.Transform())
        o2 = fcl.CollisionObject(g2, fcl.Transform())
        FT = [fcl.Transform(np.asarray(p["r"]), np.asarray(p["t"])) for p in S["pair_poses"]]
        freq = fcl.DistanceRequest(gjk_solver_type=fcl.GJKSolverType.GST_INDEP)
        fres = fcl.DistanceResult()

        def g(k, o1=o1, o2=o2, FT=FT, freq=freq, fres=fres):
            o2.setTransform(FT[k])
            return fcl.distance(o1, o2, freq, fres)
        bench(f"python-fcl pair/{name}", g, len(FT))
except ImportError:
    pass

if a.json:
    print(json.dumps(results))
else:
    print(f"coal {coal.__version__}, shapes from {os.path.relpath(a.shapes)}, "
          f"{a.reps} reps (median, including Python call overhead)")
    for k, us in results.items():
        print(f"  {k:52s} {us:8.2f} us/query")
    print("distance cross-check, first 3 queries (coal | cdpr):")
    for i, name in enumerate(("box_capsule", "box_cylinder", "hull16_hull16")):
        print(f"  pair/{name}: {np.round(cross[name], 6)} | "
              f"{np.round([cdpr3[k][i] for k in range(3)], 6)}")
    for i, (name, v) in enumerate(s1_first.items()):
        print(f"  s1/{name}: {np.round(v, 6)} | "
              f"{np.round([S['s1_cdpr_first3'][k][i] for k in range(3)], 6)}")
    for n, (mine, theirs) in set_first.items():
        print(f"  set/{n}: {np.round(mine, 6)} | {np.round(theirs, 6)}")
