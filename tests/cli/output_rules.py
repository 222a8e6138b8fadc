#!/usr/bin/env python3
"""The output rules end to end (io/output_dir.hpp): a run never deletes or
replaces anything it did not write. Drives wavetank-cli, one experiment
binary and run_report.py in a scratch directory. The cases of result
directories are here; those of single files, experiments and the report are
in output_rules_files.py; the harness is output_rules_harness.py.

usage: output_rules.py CLI EXPERIMENT_BIN SRC WORK
"""
import json
import os
import shutil
import signal
import subprocess
import sys

from output_rules_harness import (CLI, CWD, ENV, HOME, LONG, OUT, SCENE, SRC, WORK, case, check, expect_refused,
                                  fresh_result, read_or_empty, run, run_cases, siblings, sim, tree, valid_result,
                                  wait_for)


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
    # "killed before it was marked", io/output_partials.cpp), which is not what this case checks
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


import output_rules_files  # noqa: E402,F401 - registers the file, experiment and report cases after these

sys.exit(run_cases())
