"""`wavetank advise` end to end: bad input exits 2; every setup is listed with
its support or the reason; the choice is the cheapest setup predicted to meet
the error; and on every scene of the models experiment its prediction and its
choice agree with what that experiment measured (results/models, committed by
./wavetank report): the predicted error equals the measured one for the
linear models to the bound the experiment states (1 % + 1e-3: nonlinearity of
relative size amplitude / depth), and the cheapest setup it names at each
error level is the measured cheapest on that grid (costs from the same table)
except where an error lies within a factor 2 of the level (the experiment's
borderline rule).

The scene's water (water.g, water.sigma_over_rho, bathymetry.depth) and its
gravity-capillary minimum phase speed against the closed form.

usage: advise.py CLI REPO WORKDIR"""
import csv
import json
import os
import shutil
import subprocess
import sys

cli, repo, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
scenes = os.path.join(repo, "experiments", "models", "scenes")
fails = []


def advise(*args, results=None):
    cmd = [cli, "advise", *args, "--json"] + (["--results", results] if results else [])
    p = subprocess.run(cmd, capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        fails.append(what)


# bad input
rc, _, err = advise(os.path.join(scenes, "basin.toml"), "--error", "-1")
check(rc == 2 and "--error" in err, "a negative --error exits 2 naming the flag")
rc, _, err = advise(os.path.join(work, "none.toml"))
check(rc == 2 and "cannot read scene file" in err, "a missing scene exits 2")
rc, _, err = advise(os.path.join(scenes, "basin.toml"), "--set", "grid.h=-1")
check(rc == 2 and "grid.h" in err, "a bad --set exits 2 naming the key")

# the listing and the choice rule
rc, out, err = advise(os.path.join(scenes, "basin.toml"), "--error", "0.5")
check(rc == 0, "advise basin.toml runs (%s)" % err.strip())
res = json.loads(out) if rc == 0 else {"setups": []}
labels = [s["setup"] for s in res["setups"]]
check(len(labels) >= 2 and len(set(labels)) == len(labels), "every setup listed once")
for s in res["setups"]:
    check(s["supported"] or s.get("reason"), "%s: supported, or the reason" % s["setup"])
meets = [s for s in res["setups"] if s.get("meets")]
if meets and all(isinstance(s.get("cost_s_per_sim_s"), float) for s in meets):
    best = min(meets, key=lambda s: s["cost_s_per_sim_s"])["setup"]
    check(res["choice"] == best, "the choice is the cheapest setup predicted to meet E")
rc, out, _ = advise(os.path.join(scenes, "basin.toml"), "--error", "1e-9")
check(rc == 0 and json.loads(out)["choice"] is None, "no setup meets an error of 1e-9")

# the scene's water constants and the gravity-capillary minimum phase speed.
# Deep water (bathymetry.depth 1000 m: k d > 20 at the minimum, where the
# relation drops tanh): c^2 = g / k + (sigma/rho) k, least at k* = sqrt(g /
# (sigma/rho)), c* = (4 g sigma/rho)^(1/4). The golden section on log k finds
# k* to ~1e-8 (c is flat there: its relative change is quadratic in log k);
# 1e-6 on k and 1e-10 on c leave that room.
for g, sr in ((9.81, 7.28e-5), (1.62, 2.0e-5)):
    rc, out, err = advise(os.path.join(scenes, "basin.toml"), "--set", "water.g=%r" % g,
                          "--set", "water.sigma_over_rho=%r" % sr, "--set", "bathymetry.depth=1000.0")
    w = json.loads(out).get("water", {}) if rc == 0 else {}
    mn = w.get("min_phase_speed") or {}
    ks, cs = (g / sr) ** 0.5, (4 * g * sr) ** 0.25
    check(rc == 0 and w.get("g") == g and w.get("sigma_over_rho") == sr and w.get("depth_m") == 1000.0,
          "advise reports the scene's water.g %g, water.sigma_over_rho %g, bathymetry.depth (%s)" % (g, sr, err.strip()))
    check(abs(mn.get("k_rad_per_m", 0) / ks - 1) < 1e-6 and abs(mn.get("c_m_per_s", 0) / cs - 1) < 1e-10
          and abs(mn.get("wavelength_m", 0) * ks / (2 * 3.141592653589793) - 1) < 1e-6,
          "g %g, sigma/rho %g: minimum phase speed %s, closed form c* = %.9g m/s at k* = %.9g rad/m" % (g, sr, mn, cs, ks))
rc, out, _ = advise(os.path.join(scenes, "basin.toml"), "--set", "water.sigma_over_rho=0.0")
w = json.loads(out).get("water", {}) if rc == 0 else {}
check(rc == 0 and w.get("min_phase_speed", 0) is None and "gravity waves only" in w.get("min_phase_speed_note", ""),
      "gravity only (water.sigma_over_rho = 0): no minimum phase speed, and the note says why")
proc = subprocess.run([cli, "advise", os.path.join(scenes, "basin.toml"), "--set", "bathymetry.depth=1000.0"],
                      capture_output=True, text=True)
check(proc.returncode == 0 and "minimum phase speed" in proc.stdout, "the text output prints the minimum phase speed")

# agreement with the models experiment
table = os.path.join(repo, "results", "models", "models.csv")
if not os.path.exists(table):
    check(False, "results/models/models.csv exists (run ./wavetank report)")
else:
    with open(table, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "completed"]
    only = os.path.join(work, "repo")  # advise reads costs from the experiment's table alone
    os.makedirs(os.path.join(only, "results", "models"))
    shutil.copy(table, os.path.join(only, "results", "models", "models.csv"))
    for scene in sorted({r["scene"] for r in rows}):
        path = os.path.join(scenes, scene + ".toml")
        rc, out, err = advise(path, "--error", "1", results=only)
        check(rc == 0, "advise %s runs (%s)" % (scene, err.strip()))
        if rc != 0:
            continue
        setups = {s["setup"]: s for s in json.loads(out)["setups"]}
        hs = sorted({float(r["h"]) for r in rows if r["scene"] == scene}, reverse=True)
        h_file = hs[0]  # the scene file's own grid is the coarsest the experiment runs
        meas = {r["variant"]: r for r in rows if r["scene"] == scene and float(r["h"]) == h_file}
        if not any(s.get("predicted_err_rel_l2") is not None for s in setups.values()):
            # wave makers, sponges, bathymetry, steps: advise predicts nothing, and says so
            check(all(s.get("prediction") for s in setups.values() if s["supported"]),
                  "%s: no prediction, each supported setup says why" % scene)
            continue
        for v, r in meas.items():
            s = setups.get(v)
            if not s or not s["supported"] or v.startswith("shallow water"):
                continue
            m, p = float(r["err_rel_l2"]), s["predicted_err_rel_l2"]
            check(p is not None and abs(m - p) <= 0.01 * p + 1e-3,
                  "%s %s: advise predicts %s, the experiment measured %.6g" % (scene, v, p, m))
        for level in (0.3, 0.1, 0.03, 0.01, 0.003):
            rc, out, _ = advise(path, "--error", str(level), results=only)
            choice = json.loads(out)["choice"] if rc == 0 else "?"
            ok = [r for r in meas.values() if float(r["err_rel_l2"]) <= level]
            cheapest = min(ok, key=lambda r: float(r["cost_s_per_sim_s"]))["variant"] if ok else None
            near = any(level / 2 < float(r["err_rel_l2"]) < level * 2 for r in meas.values())
            check(choice == cheapest or near,
                  "%s h %g level %g: advise picks %s, the experiment's cheapest is %s" % (
                      scene, h_file, level, choice, cheapest))
if fails:
    sys.exit("%d advise check(s) failed" % len(fails))
