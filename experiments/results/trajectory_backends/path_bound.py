#!/usr/bin/env python3
"""The fastest any trajectory could fly a run's path until T_M80 (README's "Why not 0.85 m/s").

For each run folder of `scx explore` (summary.json, trajectory.csv): the flown positions until
T_M80, resampled every 5 cm; the curvature at each sample from the points 0.2 m before and after
it (Menger); the speed capped by v_max and by sqrt(a_max / kappa); a forward pass from rest and a
backward pass to rest with |dv/dt| <= a_max. The tangential and centripetal accelerations are each
allowed a_max (not both within a_max) and yaw is ignored: an upper bound on the speed.
    python3 path_bound.py out/trajectory_backends/runs/sc_explorer_continuous__continuous__w0__seed*
"""
import csv
import json
import math
import sys

V_MAX, A_MAX, STEP, HALF_WINDOW = 1.0, 1.0, 0.05, 4


def resample(points, step):
    out = [points[0]]
    for b in points[1:]:
        a = out[-1]
        d = math.dist(a, b)
        while d >= step:
            a = tuple(a[k] + (b[k] - a[k]) * step / d for k in range(3))
            out.append(a)
            d = math.dist(a, b)
    return out


def menger(a, b, c):
    ab, bc, ac = math.dist(a, b), math.dist(b, c), math.dist(a, c)
    if ab * bc * ac == 0.0:
        return 0.0
    u = [b[k] - a[k] for k in range(3)]
    w = [c[k] - b[k] for k in range(3)]
    cross = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
    return 2.0 * math.hypot(*cross) / (ab * bc * ac)


for run in sys.argv[1:]:
    t_m80 = json.load(open(run + "/summary.json"))["time_to"]["M80"]
    rows = [r for r in csv.DictReader(open(run + "/trajectory.csv")) if t_m80 and float(r["time_s"]) <= t_m80]
    q = resample([(float(r["x"]), float(r["y"]), float(r["z"])) for r in rows], STEP)
    n = len(q)
    v = [V_MAX] * n
    for i in range(HALF_WINDOW, n - HALF_WINDOW):
        kappa = menger(q[i - HALF_WINDOW], q[i], q[i + HALF_WINDOW])
        if kappa > 0.0:
            v[i] = min(V_MAX, math.sqrt(A_MAX / kappa))
    v[0] = v[-1] = 0.0
    for i in range(1, n):
        v[i] = min(v[i], math.sqrt(v[i - 1] ** 2 + 2.0 * A_MAX * STEP))
    for i in range(n - 2, -1, -1):
        v[i] = min(v[i], math.sqrt(v[i + 1] ** 2 + 2.0 * A_MAX * STEP))
    time = sum(2.0 * STEP / (v[i - 1] + v[i]) for i in range(1, n) if v[i - 1] + v[i] > 0.0)
    length = STEP * (n - 1)
    print(f"{run}: {length:.1f} m until T_M80 = {t_m80:.0f} s, flown {length / t_m80:.3f} m/s, "
          f"bound {length / time:.3f} m/s")
