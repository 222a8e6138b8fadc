#!/usr/bin/env python3
"""`wavetank sweep` end to end, without a scheduler: the sweep file's
refusals (exit 2 naming the key, nothing run, no directory made), the
expansion (Cartesian product, zipped axes, deterministic ids, inline base,
model.kind), --jobs, --shard slices that add up to the whole sweep, resuming
after a killed run, the output rules of the sweep directory, --slurm's job
script (its command run here once per array task) and --merge.

usage: sweep_test.py CLI SRC WORK
"""
import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import time

CLI, SRC, WORK = sys.argv[1:4]
SCENE = os.path.join(SRC, "experiments", "scenes", "pretensioned_periodic.toml")
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
ENV = dict(os.environ, OMP_WAIT_POLICY="passive")
failures = []


def run(*args, timeout=300):
    p = subprocess.run([CLI, "sweep", *args], capture_output=True, text=True, env=ENV, cwd=WORK, timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def sweep_file(name, body):
    path = os.path.join(WORK, name + ".toml")
    with open(path, "w") as f:
        f.write(body)
    return path


# a small sweep: 2 integrators x 3 steps on the 32 x 32 linear lattice, cut short
BASE = f'''name = "small"
scene = "{SCENE}"
[set]
"time.t_end" = 4.0
"record.snapshots" = [0.0, 2.0, 4.0]
'''
SMALL = sweep_file("small", BASE + '''
[[axis]]
key = "time.integrator"
values = ["symplectic_euler", "rk4"]
[[axis]]
key = "time.dt"
values = [0.05, 0.1, 0.2]
[compare]
reference = "lattice"
''')


def table(d):
    with open(os.path.join(d, "merged.csv")) as f:
        return list(csv.DictReader(f))


# ---- refusals: exit 2, the key named, nothing made -------------------------------
bad = {
    "unknown top-level key": ("axes = 3\n" + BASE, "axes: unknown key (known here"),
    "unknown axis key": (BASE + '[[axis]]\nkey = "time.dt"\nvalues = [0.1]\nstep = 2\n', "axis[0].step"),
    "unknown scene key on an axis": (BASE + '[[axis]]\nkey = "time.dtt"\nvalues = [0.1]\n', "dtt"),
    "a value out of range, refused up front": (
        BASE + '[[axis]]\nkey = "time.dt"\nvalues = [0.1, -0.1]\n', "time.dt"),
    "an unknown integrator": (BASE + '[[axis]]\nkey = "time.integrator"\nvalues = ["rk4", "rk5"]\n', "rk5"),
    "zipped values of the wrong length": (
        BASE + '[[axis]]\nkeys = ["grid.nx", "grid.ny"]\nvalues = [[16, 16], [20]]\n', "values[1]"),
    "a key on two axes": (
        BASE + '[[axis]]\nkey = "time.dt"\nvalues = [0.1]\n[[axis]]\nkey = "time.dt"\nvalues = [0.2]\n', "two axes"),
    "an empty axis": (BASE + '[[axis]]\nkey = "time.dt"\nvalues = []\n', "values"),
    "a reference kind that is not one": (BASE + '[compare]\nreference = "exact"\n', "compare.reference"),
    "an unknown [set] key": (BASE.replace('"time.t_end"', '"time.t_ennd"'), "t_ennd"),
    "no scene": ('[[axis]]\nkey = "time.dt"\nvalues = [0.1]\n', "scene"),
    "a scene file that is not there": (BASE.replace(SCENE, SCENE + ".missing"), "scene"),
}
for what, (body, named) in bad.items():
    path = sweep_file("bad", body)
    out = os.path.join(WORK, "bad_out")
    rc, _, err = run(path, "--out", out)
    check(rc == 2 and named in err and not os.path.exists(out), f"{what}: rc {rc}, '{named}' in: {err.strip()}")
for args, named in [(["--shard", "3/3"], "--shard"), (["--shard", "x"], "--shard"), (["--jobs", "0"], "--jobs"), (["--threads", "0"], "--threads"),
                    (["--merge", os.path.join(WORK, "nothing")], "sweep.json")]:
    rc, _, err = run(SMALL, "--out", os.path.join(WORK, "o"), *args) if args[0] != "--merge" else run(*args)
    check(rc == 2 and named in err, f"{args}: rc {rc}: {err.strip()}")

# ---- expansion -------------------------------------------------------------------
rc, listing, err = run(SMALL, "--list")
ids = [line.split("\t")[0] for line in listing.splitlines()]
check(rc == 0 and len(ids) == 6 and len(set(ids)) == 6, f"--list: 6 distinct runs: {rc} {ids} {err}")
check(ids[0] == "integrator=symplectic_euler,dt=0.05" and ids[-1] == "integrator=rk4,dt=0.2",
      f"ids from the axis values, the last axis fastest: {ids}")
check(run(SMALL, "--list")[1] == listing, "--list is deterministic")
INLINE = sweep_file("inline", '''name = "inline"
[scene.grid]
nx = 12
ny = 12
[scene.model]
m = 4.0
[scene.time]
dt = 0.1
t_end = 1.0
[scene.record]
snapshots = [0.0, 1.0]
[[scene.disturbance]]
kind = "velocity"
center = [6.0, 6.0]
amplitude = 0.01
[[axis]]
key = "model.kind"
values = ["spring_mass", "wave_equation"]
[[axis]]
keys = ["grid.nx", "grid.ny"]
values = [[12, 12], [14, 18]]
''')
inline_out = os.path.join(WORK, "inline_out")
rc, _, err = run(INLINE, "--out", inline_out, "--jobs", "2")
check(rc == 0, f"inline base, model.kind and a zipped grid axis: {rc} {err}")
rc, _, err = run("--merge", inline_out)
rows = table(inline_out) if rc == 0 else []
check([(r["model"], r["grid.nx"], r["grid.ny"]) for r in rows] ==
      [("spring_mass", "12", "12"), ("spring_mass", "14", "18"), ("wave_equation", "12", "12"),
       ("wave_equation", "14", "18")], f"each run's model and grid as its axis values say: {rows}")
for r in rows:
    with open(os.path.join(inline_out, "runs", r["run_id"], "meta.json")) as f:
        sc = json.load(f)["scene"]
    check(sc["grid"]["nx"] == int(r["grid.nx"]) and sc["grid"]["ny"] == int(r["grid.ny"]),
          f"{r['run_id']}: the resolved scene holds the run's grid")

# ---- local run, shards, resume, merge --------------------------------------------
local = os.path.join(WORK, "local")
rc, _, err = run(SMALL, "--out", local, "--jobs", "2")
check(rc == 0 and sorted(os.listdir(os.path.join(local, "runs"))) == sorted(ids), f"--jobs 2 ran every run: {err}")
check(run("--merge", local)[0] == 0, "merge of a complete sweep exits 0")
full = table(local)
check([r["run_id"] for r in full] == ids and all(r["status"] == "completed" for r in full), "one row per run")
for r in full:  # the table's figures are the run's own files'
    with open(os.path.join(local, "runs", r["run_id"], "errors.csv")) as f:
        last = list(csv.DictReader(f))[-1]
    check(float(r["rel_l2_last"]) == float(last["rel_l2"]) and r["snapshots"] == "3",
          f"{r['run_id']}: rel_l2_last is errors.csv's last row")
    check(float(r["dt"]) == float(r["time.dt"]) and r["integrator"] == r["time.integrator"], "meta = axis values")
# a higher-order method is closer to the exact lattice at the same step (rk4 order 4, symplectic Euler order 1)
by = {(r["time.integrator"], r["time.dt"]): float(r["rel_l2_last"]) for r in full}
check(all(by[("rk4", dt)] < by[("symplectic_euler", dt)] for dt in ("0.05", "0.1", "0.2")),
      f"rk4 beats symplectic Euler against the exact lattice at every step: {by}")

threaded = os.path.join(WORK, "threaded")
rc, _, err = run(SMALL, "--out", threaded, "--threads", "2")
run("--merge", threaded)
check(rc == 0 and open(os.path.join(threaded, "merged.csv")).read() == open(os.path.join(local, "merged.csv")).read(),
      f"two threads a run give the same table as one: {err}")

mtimes = {i: os.stat(os.path.join(local, "runs", i, "meta.json")).st_mtime_ns for i in ids}
rc, _, err = run(SMALL, "--out", local, "--jobs", "2")
check(rc == 0 and "0 completed, 6 already complete" in err, f"a rerun skips complete runs: {err}")
check(all(os.stat(os.path.join(local, "runs", i, "meta.json")).st_mtime_ns == m for i, m in mtimes.items()),
      "a rerun leaves complete runs untouched")

sharded = os.path.join(WORK, "sharded")
seen = []
for k in range(4):
    before = set(os.listdir(os.path.join(sharded, "runs"))) if os.path.isdir(os.path.join(sharded, "runs")) else set()
    rc, _, err = run(SMALL, "--out", sharded, "--shard", f"{k}/4")
    after = set(os.listdir(os.path.join(sharded, "runs")))
    check(rc == 0, f"shard {k}/4: {err}")
    check(sorted(after - before) == sorted(ids[k::4]), f"shard {k}/4 ran runs {k}, {k}+4, ...: {after - before}")
    seen += sorted(after - before)
    if k == 1:
        check(run("--merge", sharded)[0] == 3, "merge of a half-run sweep exits 3")
        check(sum(r["status"] == "missing" for r in table(sharded)) == 2, "missing runs are rows marked missing")
check(sorted(seen) == sorted(ids), "the shards together are the sweep, each run once")
run("--merge", sharded)
check(open(os.path.join(sharded, "merged.csv")).read() == open(os.path.join(local, "merged.csv")).read(),
      "the sharded sweep's table equals the --jobs 2 one")

# --slurm: the array script; each task's command run here with its task id
sl = os.path.join(WORK, "slurm")
rc, out, err = run(SMALL, "--out", sl, "--slurm", "--shards", "3", "--sbatch=--partition=debug")
script = out.strip()
text = open(script).read() if rc == 0 else ""
check(rc == 0 and "#SBATCH --array=0-2" in text and "#SBATCH --partition=debug" in text and
      '--shard "${SLURM_ARRAY_TASK_ID}/3"' in text and not os.path.exists(os.path.join(sl, "runs")),
      f"--slurm writes the array script and runs nothing: {rc} {err}")
for args, named in [(["--out", os.path.join(WORK, "with space")], "whitespace"),
                    (["--out", os.path.join(WORK, "s2"), "--sbatch=--x\n#SBATCH --y"], "--sbatch")]:
    rc, _, err = run(SMALL, "--slurm", *args)
    check(rc == 2 and named in err and not os.path.exists(args[1]), f"--slurm {args}: {rc} {err}")
for k in range(3):
    p = subprocess.run(["bash", script], env=dict(ENV, SLURM_ARRAY_TASK_ID=str(k)), capture_output=True, text=True)
    check(p.returncode == 0, f"array task {k}: {p.stderr}")
run("--merge", sl)
check(open(os.path.join(sl, "merged.csv")).read() == open(os.path.join(local, "merged.csv")).read(),
      "the array's table equals the local one")

# ---- a killed run counts as not done; the rerun finishes it ----------------------
# one run of a few seconds of stepping (128 x 128, 2000 steps), killed just after it starts
SLOW = sweep_file("slow", f'''name = "slow"
scene = "{SCENE}"
[set]
"grid.nx" = 128
"grid.ny" = 128
"time.t_end" = 400.0
"record.snapshots" = [0.0, 400.0]
[[axis]]
key = "time.dt"
values = [0.2]
''')
slow_out = os.path.join(WORK, "slow")
runs_dir = os.path.join(slow_out, "runs")


def wait_for_partial():
    deadline = time.time() + 60
    while time.time() < deadline and not (os.path.isdir(runs_dir) and
                                          any(".partial-" in n for n in os.listdir(runs_dir))):
        time.sleep(0.02)


# SIGTERM to the sweep alone: it passes the signal on, its run removes its partial directory
p = subprocess.Popen([CLI, "sweep", SLOW, "--out", slow_out], env=ENV, cwd=WORK, stderr=subprocess.PIPE, text=True)
wait_for_partial()
p.send_signal(signal.SIGTERM)
_, err = p.communicate(timeout=60)
check(p.returncode == 128 + signal.SIGTERM and os.listdir(runs_dir) == [],
      f"SIGTERM: exit 143, the run's partial removed: {p.returncode} {os.listdir(runs_dir)} {err}")
# the run's own process, as --jobs starts it (killing the sweep's process group would leave the
# run a zombie where nothing reaps orphans, e.g. a container, and a zombie's partial counts as alive)
p = subprocess.Popen([CLI, "sweep", SLOW, "--out", slow_out, "--run-one", "dt=0.2", "--quiet"], env=ENV, cwd=WORK,
                     stderr=subprocess.DEVNULL)
wait_for_partial()
p.send_signal(signal.SIGKILL)  # no chance to clean up
p.wait()
left = os.listdir(runs_dir)
check(left and "dt=0.2" not in left, f"a run killed early leaves no result, only its partial directory: {left}")
check(run("--merge", slow_out)[0] == 3 and table(slow_out)[0]["status"] == "missing", "the killed run is missing")
rc, _, err = run(SLOW, "--out", slow_out)
check(rc == 0 and "1 completed" in err and os.listdir(runs_dir) == ["dt=0.2"],
      f"the rerun runs it again and removes the stale partial: {os.listdir(runs_dir)} {err}")
check(run("--merge", slow_out)[0] == 0 and table(slow_out)[0]["status"] == "completed", "then it is complete")
with open(SLOW, "a") as f:
    f.write("# changed\n")
rc, _, err = run(SLOW, "--out", slow_out)
check(rc == 2 and "another sweep" in err, f"a changed sweep file is refused on the old directory: {rc} {err}")

# ---- the sweep directory's output rules -----------------------------------------
foreign = os.path.join(WORK, "foreign")
os.makedirs(foreign)
open(os.path.join(foreign, "notes.txt"), "w").write("mine\n")
rc, _, err = run(SMALL, "--out", foreign)
check(rc == 2 and "did not write" in err and os.listdir(foreign) == ["notes.txt"], f"a foreign directory: {err}")
rc, _, err = run(INLINE, "--out", local)
check(rc == 2 and "another sweep" in err, f"another sweep's directory is refused: {err}")

# every example sweep file under experiments/ expands and validates as written
examples = os.path.join(SRC, "experiments", "sweeps")
for name in sorted(os.listdir(examples)):
    if name.endswith(".toml"):
        rc, out, err = run(os.path.join(examples, name), "--list")
        check(rc == 0 and out.strip(), f"experiments/sweeps/{name}: {rc} {err}")

if failures:
    print(f"{len(failures)} failure(s)")
    sys.exit(1)
print("sweep: all checks passed")
