#!/usr/bin/env python3
"""The output rules end to end (io/output_dir.hpp): a run never deletes or
replaces anything it did not write. Drives wavetank-cli, one experiment
binary and run_report.py in a scratch directory.

usage: output_rules.py CLI EXPERIMENT_BIN SRC WORK
"""
import hashlib
import json
import os
import shutil
import signal
import subprocess
import sys
import time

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


def tree(path):
    """{relative path: sha256 or 'dir' or 'link -> x'} of everything under path (or of the file)."""
    if os.path.isfile(path) and not os.path.islink(path):
        return {".": hashlib.sha256(open(path, "rb").read()).hexdigest()}
    out = {}
    for root, dirs, files in os.walk(path):
        for d in dirs:
            out[os.path.relpath(os.path.join(root, d), path)] = "dir"
        for f in files:
            p = os.path.join(root, f)
            out[os.path.relpath(p, path)] = ("link -> " + os.readlink(p)) if os.path.islink(p) else \
                hashlib.sha256(open(p, "rb").read()).hexdigest()
    return out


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


# ---- path rules ---------------------------------------------------------------

@case
def user_file():
    f = os.path.join(OUT, "notes.txt")
    with open(f, "wb") as fh:
        fh.write(b"my notes\x00\x01 keep me\n")
    before = tree(f)
    rc, err = sim(f, "--force")
    expect_refused(rc, err, f, "not a wavetank result directory", "--out an existing file")
    check(tree(f) == before, "the user's file changed")
    check(not siblings(f), "left %s" % siblings(f))


@case
def user_folder():
    d = os.path.join(OUT, "mine")
    os.makedirs(os.path.join(d, "sub"))
    open(os.path.join(d, "a.txt"), "w").write("a")
    open(os.path.join(d, "sub", "b.txt"), "w").write("b")
    before = tree(d)
    rc, err = sim(d, "--force")
    expect_refused(rc, err, d, "not a wavetank result directory", "--out a user folder")
    check(tree(d) == before, "the user's folder changed")
    # a user folder that holds a meta.json of its own is still not a wavetank result
    open(os.path.join(d, "meta.json"), "w").write('{"mine": true}\n')
    before = tree(d)
    rc, err = sim(d, "--force")
    expect_refused(rc, err, d, "wavetank did not write", "--out a folder with a foreign meta.json")
    check(tree(d) == before, "the user's folder changed")


@case
def dot():
    before = tree(os.path.join(WORK, "a"))
    rc, err = sim(".", "--force")
    expect_refused(rc, err, "'.'", "is the current directory", "--out .")
    rc, err = sim("./", "--force")
    expect_refused(rc, err, "'./'", "is the current directory", "--out ./")
    check(tree(os.path.join(WORK, "a")) == before, "the working directory changed")


@case
def dotdot():
    before = tree(WORK)
    rc, err = sim("..", "--force")
    expect_refused(rc, err, "'..'", "parent of the current directory", "--out ..")
    rc, err = sim(os.path.join(OUT, "x", ".."), "--force")
    expect_refused(rc, err, "x/..", "ends in '..'", "--out x/..")
    check(tree(WORK) == before, "the tree changed")


@case
def root():
    rc, err = sim("/", "--force")
    expect_refused(rc, err, "'/'", "filesystem root", "--out /")
    rc, err = sim("//", "--force")
    expect_refused(rc, err, "'//'", "filesystem root", "--out //")


@case
def home():
    open(os.path.join(HOME, ".profile"), "w").write("keep")
    before = tree(HOME)
    rc, err = sim(HOME, "--force")
    expect_refused(rc, err, HOME, "is the home folder", "--out $HOME")
    rc, err = sim(HOME + "/", "--force")
    expect_refused(rc, err, HOME, "is the home folder", "--out $HOME/")
    rc, err = sim(os.path.dirname(HOME), "--force")
    expect_refused(rc, err, os.path.dirname(HOME), "contains the home folder", "--out parent of $HOME")
    check(tree(HOME) == before, "the home folder changed")


@case
def cwd_ancestor():
    before = tree(WORK)
    a = os.path.join(WORK, "a")
    for out, shown in ((a, a), (a + "/", a), ("../../../a", "../../../a"), (os.path.join(a, "b"), os.path.join(a, "b")), (CWD, CWD)):
        rc, err = sim(out, "--force")
        expect_refused(rc, err, shown, "current directory", "--out %s (cwd %s)" % (out, CWD))
    link = os.path.join(OUT, "link_to_a")
    os.symlink(a, link)
    rc, err = sim(link, "--force")
    expect_refused(rc, err, "resolves to " + a, "contains the current directory", "--out a symlink to an ancestor")
    os.unlink(link)
    check(tree(WORK) == before, "the tree changed")


# ---- replacing wavetank results -------------------------------------------------

@case
def existing_result():
    d = fresh_result("r_existing")
    before = tree(d)
    rc, err = sim(d)
    expect_refused(rc, err, d, "pass --force", "--out an existing result without --force")
    check(tree(d) == before, "the result changed without --force")
    meta0 = json.load(open(os.path.join(d, "meta.json")))
    rc, err = run([CLI, "simulate", SCENE, "--set", "time.t_end=8.0", "--set", "record.snapshots=[0.0,4.0,8.0]",
                   "--quiet", "--out", d, "--force"])
    check(rc == 0, "--force on an existing result: exit %d: %s" % (rc, err))
    meta = valid_result(d, "replaced result")
    check(meta["scene"]["time"]["t_end"] == 8.0 and meta0["scene"]["time"]["t_end"] == 4.0,
          "the result was not replaced")
    check(tree(d) != before, "nothing changed with --force")
    # the same through `reference`
    rc, err = run([CLI, "reference", os.path.join(SRC, "experiments", "scenes", "pretensioned_periodic.toml"),
                   "--kind", "lattice", "--quiet", "--out", d])
    expect_refused(rc, err, d, "pass --force", "reference onto an existing result")


@case
def user_file_in_result():
    d = fresh_result("r_added")
    open(os.path.join(d, "my_analysis.txt"), "w").write("mine")
    before = tree(d)
    rc, err = sim(d, "--force")
    expect_refused(rc, err, "my_analysis.txt", "refused even with --force", "result with a user-added file")
    check(tree(d) == before, "the result or the user's file changed")
    os.unlink(os.path.join(d, "my_analysis.txt"))
    os.makedirs(os.path.join(d, "empty_user_dir"))
    rc, err = sim(d, "--force")
    expect_refused(rc, err, "empty_user_dir/", "refused even with --force", "result with a user-added folder")
    check(os.path.isdir(os.path.join(d, "empty_user_dir")), "the user's folder is gone")


@case
def legacy_result():
    d = os.path.join(OUT, "r_legacy")
    os.makedirs(d)
    json.dump({"provenance": {"git_revision": "0123abc"}, "kind": "simulation"}, open(os.path.join(d, "meta.json"), "w"))
    open(os.path.join(d, "series.csv"), "w").write("t\n")
    before = tree(d)
    rc, err = sim(d)
    expect_refused(rc, err, d, "before result manifests", "legacy result without --force")
    check(tree(d) == before, "the legacy result changed")
    rc, err = sim(d, "--force")
    check(rc == 0, "legacy result with --force: exit %d: %s" % (rc, err))
    valid_result(d, "result replacing a legacy one")


# ---- exclusion and interrupted runs ---------------------------------------------

@case
def concurrent_writer():
    d = os.path.join(OUT, "r_concurrent")
    first = subprocess.Popen([CLI, "simulate", SCENE] + LONG + ["--out", d], cwd=CWD, env=ENV,
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    lock = d + ".wavetank-lock"
    wait_for(lambda: os.path.exists(lock) and open(lock).read().strip() == str(first.pid), "the first run's lock")
    rc, err = sim(d, "--force")
    expect_refused(rc, err, d, "is being written by another wavetank run (pid %d)" % first.pid, "second writer")
    check(first.poll() is None, "the first run finished before the second writer was refused (make LONG longer)")
    _, err1 = first.communicate(timeout=300)
    check(first.returncode == 0, "the first run failed after the second writer: %s" % err1)
    meta = valid_result(d, "the first run's result")
    check(meta["scene"]["time"]["t_end"] == 20000.0, "the result is not the first run's")


@case
def killed_run_and_stale_partial():
    d = os.path.join(OUT, "r_killed")
    p = subprocess.Popen([CLI, "simulate", SCENE] + LONG + ["--out", d], cwd=CWD, env=ENV,
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    partial_prefix = os.path.basename(d) + ".partial-%d-" % p.pid
    # the marker, not only the directory: a kill between the two leaves an unmarked partial (removed as
    # "killed before it was marked", io/output_dir.cpp), which is not what this case checks
    wait_for(lambda: any(n.startswith(partial_prefix) and "\ntarget " in read_or_empty(os.path.join(OUT, n, ".wavetank-partial"))
                         for n in os.listdir(OUT)), "the run's marked partial directory")
    p.send_signal(signal.SIGKILL)
    p.wait()
    check(not os.path.exists(d), "SIGKILL left a final directory")
    partials = [n for n in os.listdir(OUT) if n.startswith(partial_prefix)]
    check(len(partials) == 1, "expected one partial, found %s" % partials)
    stale = os.path.join(OUT, partials[0])
    check(os.path.isfile(os.path.join(stale, ".wavetank-partial")), "the partial is not marked")
    # an unmarked look-alike, which must be left alone
    unmarked = d + ".partial-x"
    os.makedirs(unmarked)
    open(os.path.join(unmarked, "keep.txt"), "w").write("keep")
    before = tree(unmarked)
    rc, err = sim(d)
    check(rc == 0, "the run after a killed one: exit %d: %s" % (rc, err))
    check("removed stale partial directory %s left by pid %d" % (stale, p.pid) in err,
          "no message about the stale partial: %s" % err)
    check(not os.path.exists(stale), "the stale partial is still there")
    check(tree(unmarked) == before, "the unmarked partial changed")
    check(unmarked in err, "the unmarked partial is not mentioned: %s" % err)
    shutil.rmtree(unmarked)
    valid_result(d, "the result after a killed run")


@case
def killed_replace_keeps_old_result():
    d = fresh_result("r_killed_replace")
    before = tree(d)
    p = subprocess.Popen([CLI, "simulate", SCENE] + LONG + ["--out", d, "--force"], cwd=CWD, env=ENV,
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    prefix = os.path.basename(d) + ".partial-%d-" % p.pid
    wait_for(lambda: any(n.startswith(prefix) for n in os.listdir(OUT)), "the run's partial directory")
    p.send_signal(signal.SIGKILL)
    p.wait()
    check(tree(d) == before, "a killed --force run changed the old result")


# ---- mesh ---------------------------------------------------------------------

@case
def mesh_file():
    d = fresh_result("r_mesh")
    foreign = os.path.join(OUT, "mine.ply")
    open(foreign, "w").write("ply\nformat ascii 1.0\ncomment made by me\nend_header\n")
    before = tree(foreign)
    rc, err = run([CLI, "mesh", d, "--snapshot", "1", "--out", foreign, "--force"])
    expect_refused(rc, err, foreign, "not a PLY file written by wavetank", "mesh onto a foreign PLY")
    check(tree(foreign) == before, "the user's PLY changed")
    ply = os.path.join(OUT, "snap.ply")
    rc, err = run([CLI, "mesh", d, "--snapshot", "1", "--out", ply, "--ascii"])
    check(rc == 0, "mesh to a new file: exit %d: %s" % (rc, err))
    check("comment written by wavetank" in open(ply, errors="replace").read(400), "the PLY lacks the marker")
    rc, err = run([CLI, "mesh", d, "--snapshot", "1", "--out", ply])
    expect_refused(rc, err, ply, "pass --force", "mesh onto its own PLY without --force")
    rc, err = run([CLI, "mesh", d, "--snapshot", "0", "--out", ply, "--force"])
    check(rc == 0, "mesh --force onto its own PLY: exit %d: %s" % (rc, err))
    check(not siblings(ply), "left %s" % siblings(ply))
    for out, rule in ((d, "is a directory"), (OUT + "/new.ply/", "ends in '/'"), ("/", "filesystem root")):
        rc, err = run([CLI, "mesh", d, "--snapshot", "1", "--out", out, "--force"])
        expect_refused(rc, err, out.rstrip("/") or "/", rule, "mesh --out " + out)
    valid_result(d, "the result a mesh was written beside")


@case
def compare_and_screenshot_files():
    d = fresh_result("r_cmp")
    mine = os.path.join(OUT, "table.csv")
    open(mine, "w").write("my,own,table\n")
    before = tree(mine)
    rc, err = run([CLI, "compare", d, d, "--out", mine, "--force"])
    expect_refused(rc, err, mine, "not a table written by wavetank compare", "compare --out a user's CSV")
    check(tree(mine) == before, "the user's CSV changed")
    table = os.path.join(OUT, "cmp.csv")
    rc, err = run([CLI, "compare", d, d, "--out", table])
    check(rc == 0, "compare --out a new file: exit %d: %s" % (rc, err))
    rc, err = run([CLI, "compare", d, d, "--out", table])
    expect_refused(rc, err, table, "pass --force", "compare --out its own table without --force")
    rc, err = run([CLI, "compare", d, d, "--out", table, "--force"])
    check(rc == 0, "compare --out its own table with --force: exit %d: %s" % (rc, err))
    # view's screenshot: refused before any window opens (no display needed)
    shot = os.path.join(OUT, "picture.png")
    open(shot, "wb").write(b"\x89PNG\r\n\x1a\nnot ours")
    before = tree(shot)
    rc, err = run([CLI, "view", SCENE, "--frames", "1", "--screenshot", shot, "--force"])
    expect_refused(rc, err, shot, "not a PNG file written by wavetank", "view --screenshot a user's PNG")
    check(tree(shot) == before, "the user's PNG changed")


# ---- experiments and the report ---------------------------------------------------

@case
def experiment_binary():
    d = os.path.join(OUT, "mine_exp")
    os.makedirs(d)
    open(os.path.join(d, "data.csv"), "w").write("1,2\n")
    before = tree(d)
    t0 = time.time()
    rc, err = run([EXP, "--quick", "--force", "--root", SRC, "--out", d])
    expect_refused(rc, err, d, "not a wavetank result directory", "experiment onto a user folder")
    check(tree(d) == before, "the user's folder changed")
    e = os.path.join(OUT, "exp")
    rc, err = run([EXP, "--quick", "--root", SRC, "--out", e])
    check(rc == 0, "experiment to a new directory: exit %d: %s" % (rc, err[-2000:]))
    meta = json.load(open(os.path.join(e, "meta.json")))
    check(meta.get("written_by") == "wavetank" and "meta.json" in meta.get("files", []), "experiment meta.json")
    listed = sorted(meta["files"])
    present = sorted(os.path.relpath(os.path.join(r, f), e) for r, _, fs in os.walk(e) for f in fs)
    check(listed == present, "experiment manifest %s != files %s" % (listed, present))
    nested = [os.path.dirname(f) for f in listed if f.endswith("/meta.json")]
    for n in nested:  # paper_scene: its cases are result directories of their own
        valid_result(os.path.join(e, n), "nested result " + n)
    rc, err = run([EXP, "--quick", "--root", SRC, "--out", e])
    expect_refused(rc, err, e, "pass --force", "experiment onto its result without --force")
    rc, err = run([EXP, "--quick", "--root", SRC, "--out", e, "--force"])
    check(rc == 0, "experiment --force onto its result: exit %d: %s" % (rc, err[-2000:]))
    for rel in nested:  # a nested result is also replaced only with --force
        rc, err = sim(os.path.join(e, rel))
        expect_refused(rc, err, rel, "pass --force", "simulate onto a nested result")


@case
def report_md():
    root = os.path.join(WORK, "report_root")
    results = os.path.join(root, "results")
    os.makedirs(results)
    report = os.path.join(results, "REPORT.md")
    py = [sys.executable, os.path.join(SRC, "experiments", "run_report.py"), "--build", os.path.join(WORK, "nobuild"),
          "--root", root, "--no-run"]
    open(report, "w").write("# my own report\n\nnotes I wrote\n")
    before = tree(report)
    rc, err = run(py)
    expect_refused(rc, err, report, "not written by ./wavetank report", "run_report.py onto a foreign REPORT.md")
    check(tree(report) == before, "the foreign REPORT.md changed")
    os.unlink(report)
    rc, err = run(py)
    check(rc == 0, "run_report.py --no-run on an empty results/: exit %d: %s" % (rc, err))
    first = open(report).read()
    check(first.startswith("# wavetank results\n"), "REPORT.md header: %r" % first[:80])
    rc, err = run(py)
    check(rc == 0, "run_report.py replacing its own REPORT.md: exit %d: %s" % (rc, err))
    check(sorted(os.listdir(results)) == ["REPORT.md"], "left %s" % os.listdir(results))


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
sys.exit(1 if failed else 0)
