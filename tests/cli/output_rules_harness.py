"""The harness of the output-rules test (output_rules.py and its file cases,
output_rules_files.py): the scratch layout (HOME, the working directory and
the outputs in their own folders), the case list, running the programs and
the checks every case makes.

usage (through output_rules.py): output_rules.py CLI EXPERIMENT_BIN SRC WORK
"""
import json
import os
import shutil
import subprocess
import sys
import time

from file_tree import tree  # noqa: F401 - re-exported to the case files

CLI, EXP, SRC, WORK = sys.argv[1:5]
SCENE = os.path.join(SRC, "experiments", "scenes", "paper_fig4.toml")
QUICK = ["--set", "time.t_end=4.0", "--set", "record.snapshots=[0.0,4.0]", "--quiet"]
# a run that takes a few seconds: long enough to be overlapped or killed
LONG = ["--set", "time.t_end=20000.0", "--set", "record.snapshots=[0.0,20000.0]", "--quiet"]

shutil.rmtree(WORK, ignore_errors=True)
HOME = os.path.join(WORK, "h", "home")    # HOME points here for every run
CWD = os.path.join(WORK, "a", "b", "c")   # every run starts here
OUT = os.path.join(WORK, "out")           # where the outputs go
for d in (HOME, CWD, OUT):
    os.makedirs(d)
ENV = dict(os.environ, HOME=HOME, OMP_WAIT_POLICY="passive", WAVETANK_SOURCE=SRC)

cases = []


def case(fn):
    cases.append(fn)
    return fn


class Fail(Exception):
    pass


def check(cond, what):
    if not cond:
        raise Fail(what)


def run(args, cwd=CWD):
    p = subprocess.run(args, cwd=cwd, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                       timeout=300)
    return p.returncode, p.stderr


def sim(out, *extra, cwd=CWD):
    return run([CLI, "simulate", SCENE] + QUICK + ["--out", out] + list(extra), cwd=cwd)


def siblings(target):
    """Partial directories, temporary files and locks of target."""
    d, b = os.path.split(target)
    return sorted(n for n in os.listdir(d) if n.startswith(b + ".partial") or n == b + ".wavetank-lock")


def expect_refused(rc, err, path_text, rule_text, what):
    check(rc == 2, "%s: exit %d, expected 2 (%s)" % (what, rc, err.strip()))
    check(path_text in err, "%s: message does not name %r: %s" % (what, path_text, err.strip()))
    check(rule_text in err, "%s: message does not say %r: %s" % (what, rule_text, err.strip()))


def valid_result(d, what):
    meta = json.load(open(os.path.join(d, "meta.json")))
    check(meta.get("written_by") == "wavetank", "%s: meta.json lacks the marker" % what)
    listed = sorted(meta.get("files", []))
    present = sorted(os.path.relpath(os.path.join(r, f), d) for r, _, fs in os.walk(d) for f in fs)
    check(listed == present, "%s: manifest %s != files %s" % (what, listed, present))
    for f in ("series.csv", "snapshots.csv", "heights.npy", "meta.json"):
        check(os.path.isfile(os.path.join(d, f)), "%s: missing %s" % (what, f))
    check(not siblings(d), "%s: left %s" % (what, siblings(d)))
    return meta


def fresh_result(name):
    d = os.path.join(OUT, name)
    rc, err = sim(d)
    check(rc == 0, "setting up %s: exit %d: %s" % (name, rc, err))
    return d


def read_or_empty(path):
    try:
        return open(path).read()
    except OSError:
        return ""


def wait_for(cond, what, limit=60.0):
    t0 = time.time()
    while not cond():
        check(time.time() - t0 < limit, "timed out waiting for " + what)
        time.sleep(0.02)


def refused_unchanged(path, args, rule, what):
    """Runs args (whose --out is path, with --force) and checks it is refused
    naming path and rule, and that path is as it was."""
    before = tree(path)
    rc, err = run(args)
    expect_refused(rc, err, path, rule, what)
    check(tree(path) == before, what + ": the user's file changed")


def run_cases():
    failed = 0
    for fn in cases:
        try:
            fn()
            print("case %s: ok" % fn.__name__, flush=True)
        except Fail as e:
            failed += 1
            print("case %s: FAILED: %s" % (fn.__name__, e), flush=True)
        except Exception as e:  # noqa: BLE001 - report and go on with the other cases
            failed += 1
            print("case %s: ERROR: %r" % (fn.__name__, e), flush=True)
    print("%d of %d cases passed" % (len(cases) - failed, len(cases)))
    return 1 if failed else 0
