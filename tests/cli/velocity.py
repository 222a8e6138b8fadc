#!/usr/bin/env python3
"""record.velocity end to end: velocities.npy is d positions / dt.

Three results record five snapshots at t0 + {-2d, -d, 0, d, 2d} (times on
the step grid, exact in binary) with positions.npy and velocities.npy: a
spring-mass run (rk4, the full model: in-plane motion too), a shallow-water
run (ssp_rk3, first-order reconstruction on a smooth small bump, so the
right-hand side is smooth in time) and the exact lattice reference. At t0
the recorded velocity is compared with the central differences of the
recorded positions over d and over 2d:
  D(d) = v + d^2 p'''/6 + O(d^4),   D(2d) - D(d) = 3 d^2 p'''/6 + O(d^4),
so |D(d) - v| is about |D(2d) - D(d)| / 3; the test allows half of it (the
O(d^4) rest) plus the rounding of the differences. The step error of the
runs (rk4 at dt = d / 8: (dt / d)^4 smaller than the d^2 term at equal
derivatives) stays below that. A velocity that is not d positions / dt
(zero, another component, another time) misses by the velocity's own size,
far above |D(2d) - D(d)|, which must itself be nonzero (a moving surface).

The same spring-mass run without record.velocity has bitwise the same
positions (recording never changes the run) and writes no velocities.npy.
(wavetank.load reading it back: python/tests/test_wavetank.py.)

usage: velocity.py CLI SRC WORK
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_harness import check, finish, start  # noqa: E402
from cli_harness import run_ok as run  # noqa: E402 - every run here must succeed

CLI, SRC, WORK = start()
EPS = np.finfo(float).eps


def snapshots(t0, d):
    return "record.snapshots=[%r,%r,%r,%r,%r]" % (t0 - 2 * d, t0 - d, t0, t0 + d, t0 + 2 * d)


def load(res):
    P = np.load(os.path.join(res, "positions.npy"))
    V = np.load(os.path.join(res, "velocities.npy"))
    t = np.loadtxt(os.path.join(res, "snapshots.csv"), delimiter=",", skiprows=1, ndmin=2)[:, 1]
    return P, V, t


def check_derivative(label, res, d):
    P, V, t = load(res)
    check(P.shape == V.shape and P.shape[0] == 5, "%s: positions %s, velocities %s" % (label, P.shape, V.shape))
    check(np.allclose(np.diff(t), d, rtol=0, atol=0), "%s: snapshot times %s are not d = %r apart" % (label, t, d))
    D1 = (P[3] - P[1]) / (t[3] - t[1])
    D2 = (P[4] - P[0]) / (t[4] - t[0])
    spread = np.max(np.abs(D2 - D1))
    err = np.max(np.abs(D1 - V[2]))
    rounding = 4 * EPS * np.max(np.abs(P)) / d
    print("%s: max |v| %.3e, |D(d) - v| %.3e, |D(2d) - D(d)| %.3e" % (label, np.max(np.abs(V[2])), err, spread))
    check(spread > 0 and np.max(np.abs(V[2])) > 10 * spread, "%s: the surface does not move" % label)
    check(err <= 0.5 * spread + rounding, "%s: velocities are not d positions / dt (%.3e > %.3e / 2)" % (label, err, spread))
    return P, V


# spring-mass, full model (paper_fig4 on a small grid, pre-tensioned so the
# nodes move in-plane as well)
fig4 = os.path.join(SRC, "experiments", "scenes", "paper_fig4.toml")
dt, d, t0 = 1.0 / 64, 1.0 / 8, 2.0
small = [fig4, "--set", "grid.nx=12", "--set", "grid.ny=10", "--set", "model.s=0.9", "--set", "time.integrator=rk4",
         "--set", "time.dt=%r" % dt, "--set", "time.t_end=%r" % (t0 + 2 * d), "--set", snapshots(t0, d),
         "--set", "record.probes=[]", "--set", "disturbance.0.center=[5.5,4.5]", "--set", "record.positions=true",
         "--quiet"]
SPRING, BARE = os.path.join(WORK, "spring"), os.path.join(WORK, "bare")
run("simulate", *small, "--set", "record.velocity=true", "--out", SPRING)
run("simulate", *small, "--out", BARE)
P, V = check_derivative("spring-mass", SPRING, d)
check(np.any(V[2][..., :2] != 0), "spring-mass: no in-plane velocity (the full model moves in-plane)")
check(np.array_equal(P, np.load(os.path.join(BARE, "positions.npy"))), "recording velocities changed the run")
check(not os.path.exists(os.path.join(BARE, "velocities.npy")), "velocities.npy written without record.velocity")

# shallow water: a smooth bump of 1 cm on 1 m of water
dam = os.path.join(SRC, "experiments", "scenes", "dam_break_dry.toml")
dt, d, t0 = 1.0 / 1024, 1.0 / 64, 0.25
SW = os.path.join(WORK, "sw")
run("simulate", dam, "--set", "model.limiter=first_order", "--set", "disturbance.0.kind=position",
    "--set", "disturbance.0.amplitude=0.01", "--set", "disturbance.0.radius=0.4",
    "--set", "disturbance.0.center=[5.0,0.05]", "--set", "time.dt=%r" % dt,
    "--set", "time.t_end=%r" % (t0 + 2 * d), "--set", snapshots(t0, d), "--set", "record.positions=true",
    "--set", "record.velocity=true", "--quiet", "--out", SW)
P, V = check_derivative("shallow water", SW, d)
check(not np.any(V[..., :2]), "shallow water: the cells do not move in-plane")

# the exact lattice reference: velocities from the exact state
pre = os.path.join(SRC, "experiments", "scenes", "pretensioned_periodic.toml")
dt, d, t0 = 1.0 / 8, 1.0 / 2, 6.0
REF = os.path.join(WORK, "ref")
run("reference", pre, "--kind", "lattice", "--set", "time.dt=%r" % dt, "--set", "time.t_end=%r" % (t0 + 2 * d),
    "--set", snapshots(t0, d), "--set", "record.positions=true", "--set", "record.velocity=true", "--quiet",
    "--out", REF)
check_derivative("lattice reference", REF, d)

finish()
