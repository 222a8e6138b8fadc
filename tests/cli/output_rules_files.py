"""The output-rules cases of the programs that write one file or a result
of their own: mesh's PLY, compare's table, view's screenshot, an experiment
binary and run_report.py's REPORT.md (registered into output_rules.py's run)."""
import json
import os
import sys

from output_rules_harness import (CLI, EXP, OUT, SCENE, SRC, WORK, case, check, expect_refused, fresh_result,
                                  refused_unchanged, run, siblings, sim, valid_result)


# ---- mesh ---------------------------------------------------------------------

@case
def mesh_file():
    d = fresh_result("r_mesh")
    foreign = os.path.join(OUT, "mine.ply")
    open(foreign, "w").write("ply\nformat ascii 1.0\ncomment made by me\nend_header\n")
    refused_unchanged(foreign, [CLI, "mesh", d, "--snapshot", "1", "--out", foreign, "--force"],
                      "not a PLY file written by wavetank", "mesh onto a foreign PLY")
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
    refused_unchanged(mine, [CLI, "compare", d, d, "--out", mine, "--force"], "not a table written by wavetank compare",
                      "compare --out a user's CSV")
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
    refused_unchanged(shot, [CLI, "view", SCENE, "--frames", "1", "--screenshot", shot, "--force"],
                      "not a PNG file written by wavetank", "view --screenshot a user's PNG")


# ---- experiments and the report ---------------------------------------------------

@case
def experiment_binary():
    d = os.path.join(OUT, "mine_exp")
    os.makedirs(d)
    open(os.path.join(d, "data.csv"), "w").write("1,2\n")
    refused_unchanged(d, [EXP, "--quick", "--force", "--root", SRC, "--out", d], "not a wavetank result directory",
                      "experiment onto a user folder")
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
    refused_unchanged(report, py, "not written by ./wavetank report", "run_report.py onto a foreign REPORT.md")
    os.unlink(report)
    rc, err = run(py)
    check(rc == 0, "run_report.py --no-run on an empty results/: exit %d: %s" % (rc, err))
    first = open(report).read()
    check(first.startswith("# wavetank results\n"), "REPORT.md header: %r" % first[:80])
    rc, err = run(py)
    check(rc == 0, "run_report.py replacing its own REPORT.md: exit %d: %s" % (rc, err))
    check(sorted(os.listdir(results)) == ["REPORT.md"], "left %s" % os.listdir(results))
