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
