#!/usr/bin/env python3
"""Properties of runs that no single output shows.

  determinism  the same command twice gives byte-identical results (every
               data file), for fixed-step, fused, adaptive (SUNDIALS, GSL)
               methods, float precision and every reference kind; and 1 and 2
               OpenMP threads (OMP_NUM_THREADS) give byte-identical results on
               a grid large enough for the kernels to use threads (>= 2^16
               nodes): the row-chunked kernels sum each node's forces in the
               same order whatever the chunks. meta.json records the thread
               count (provenance.openmp_threads).
  memory       a run's memory does not grow with its length: peak RSS of a run
               recording 10x more snapshot frames and series rows stays within
               a few MiB of the short run's (the frames go to disk as they
               come: heights.npy grows in the partial directory while it runs).
  unstable     a run that blows up (a force kick, dt far past the stability
               limit, so no automatic energy bound) exits 3, meta.json says
               run.status "unstable", and no file holds a NaN or an infinity
               (series.csv, snapshots.csv, every .npy): the energy overflowing
               while the state is still finite stops it too.
  progress     `simulate` and an experiment draw a progress line (step,
               simulated time, steps/s, ETA) on a terminal (a pseudo-terminal
               here), and none with --quiet or when stderr is a pipe.

usage: properties.py CHECK CLI BIN_DIR SRC WORK
"""
import hashlib
import os
import pty
import shutil
import subprocess
import sys
import time

CHECK = sys.argv[1]
CLI, BIN, SRC, WORK = (os.path.abspath(p) for p in sys.argv[2:6])
SCENE = os.path.join(SRC, "experiments", "scenes", "paper_fig4.toml")
PERIODIC = os.path.join(SRC, "experiments", "scenes", "pretensioned_periodic.toml")
ENV = dict(os.environ, OMP_WAIT_POLICY="passive", WAVETANK_SOURCE=SRC)
failures = []


def fail(what):
    failures.append(what)
    print("FAILED: " + what, flush=True)


def run(args, env=None, what=""):
    p = subprocess.run(args, cwd=WORK, env=env or ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                       timeout=900)
    if p.returncode != 0:
        fail("%s: exit %d: %s" % (what or " ".join(args[:3]), p.returncode, p.stderr[-800:]))
    return p


def hashes(d):
    return {f: hashlib.sha256(open(os.path.join(d, f), "rb").read()).hexdigest()
            for f in sorted(os.listdir(d)) if f != "meta.json"}


def same(a, b, what):
    ha, hb = hashes(a), hashes(b)
    if not ha or ha != hb:
        diff = sorted(f for f in set(ha) | set(hb) if ha.get(f) != hb.get(f))
        fail("%s: %s differ" % (what, diff or "no files"))
        return False
    return True


def determinism():
    small = ["--set", "time.t_end=8.0", "--set", "record.snapshots=[0.0,4.0,8.0]", "--set", "record.normals=true"]
    cases = [("symplectic_euler", []), ("symplectic_euler_fused", []), ("velocity_verlet", []), ("rk4", []),
             ("cvode_bdf", []), ("arkode_erk_dormand_prince", []), ("gsl_rkf45", []),
             ("symplectic_euler", ["--set", 'model.precision="float"']),
             ("implicit_midpoint", ["--set", "grid.nx=12", "--set", "grid.ny=12",
                                    "--set", "disturbance.0.center=[5.5, 5.5]", "--set", "record.probes=[[5.0, 5.0]]"])]
    for case, (integ, extra) in enumerate(cases):
        what = "simulate twice, %s %s" % (integ, " ".join(extra))
        outs = []
        for k in (1, 2):
            d = os.path.join(WORK, "twice_%d_%s_%d" % (case, integ, k))
            run([CLI, "simulate", SCENE, "--integrator", integ, "--quiet", "--out", d] + small + extra, what=what)
            outs.append(d)
        same(outs[0], outs[1], what)
    for kind in ("lattice", "scheme", "membrane", "water", "ocean"):
        outs = []
        for k in (1, 2):
            d = os.path.join(WORK, "ref_%s_%d" % (kind, k))
            run([CLI, "reference", PERIODIC, "--kind", kind, "--quiet", "--out", d], what="reference " + kind)
            outs.append(d)
        same(outs[0], outs[1], "reference --kind %s twice" % kind)
    # threads: 260 x 260 = 67600 nodes >= 2^16, where the kernels run on every thread
    big = ["--set", "grid.nx=260", "--set", "grid.ny=260", "--set", "disturbance.0.center=[100.0, 120.0]",
           "--set", "time.t_end=6.0", "--set", "record.snapshots=[0.0,2.0,6.0]", "--set", "record.normals=true"]
    for case, (integ, extra) in enumerate((("symplectic_euler", []), ("symplectic_euler_fused", []), ("rk4", []),
                         ("symplectic_euler", ["--set", 'model.precision="float"']),
                         ("symplectic_euler", ["--set", 'model.inv_sqrt="fast"']),
                         ("symplectic_euler_fused", ["--set", 'boundary.kind="vertical"', "--set", 'model.kind="height"',
                                                     "--set", 'constraint=[{kind = "vertical", shape = "all"}]']))):
        what = "1 and 2 OpenMP threads, %s %s" % (integ, " ".join(extra))
        outs = []
        for n in (1, 2):
            d = os.path.join(WORK, "threads_%d_%s_%d" % (case, integ, n))
            p = run([CLI, "simulate", SCENE, "--integrator", integ, "--quiet", "--out", d] + big + extra,
                    env=dict(ENV, OMP_NUM_THREADS=str(n)), what=what)
            if p.returncode == 0 and ('"openmp_threads": %d' % n) not in open(os.path.join(d, "meta.json")).read():
                fail("%s: meta.json does not record openmp_threads = %d" % (what, n))
            outs.append(d)
        same(outs[0], outs[1], what)


def peak_rss_kib(args):
    p = subprocess.Popen(args, cwd=WORK, env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(p.pid, 0)
    p.returncode = os.waitstatus_to_exitcode(status)
    err = p.stderr.read().decode(errors="replace")
    if p.returncode != 0:
        fail("%s: exit %d: %s" % (" ".join(args[:3]), p.returncode, err[-500:]))
    return usage.ru_maxrss


def memory():
    def args(frames, out):
        t_end = frames * 0.4
        snaps = ",".join("%.1f" % (0.4 * k) for k in range(frames + 1))
        scene = os.path.join(WORK, "mem_%d.toml" % frames)
        with open(scene, "w") as f:
            f.write('[grid]\nnx = 100\nny = 100\n[time]\nt_end = %.1f\n[[disturbance]]\ncenter = [49.5, 49.5]\n'
                    '[record]\npositions = false\nsnapshots = [%s]\n' % (t_end, snaps))
        return [CLI, "simulate", scene, "--quiet", "--out", out]
    short = peak_rss_kib(args(200, os.path.join(WORK, "mem_short")))
    # the long run, watched: its heights.npy must grow in the partial directory while it runs
    out = os.path.join(WORK, "mem_long")
    p = subprocess.Popen(args(2000, out), cwd=WORK, env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    grew = 0
    while True:
        pid, status, usage = os.wait4(p.pid, os.WNOHANG)
        if pid:
            break
        for n in os.listdir(WORK):
            if n.startswith("mem_long.partial-"):
                try:
                    grew = max(grew, os.path.getsize(os.path.join(WORK, n, "heights.npy")))
                except OSError:
                    pass
        time.sleep(0.01)
    if os.waitstatus_to_exitcode(status) != 0:
        return fail("the long run failed: %s" % p.stderr.read()[-500:])
    long_rss = usage.ru_maxrss
    frame = 100 * 100 * 8
    print("peak RSS: %d KiB for 200 frames, %d KiB for 2000 frames (%d MiB of frames written); heights.npy reached "
          "%d bytes while the run was going" % (short, long_rss, 2001 * frame >> 20, grew), flush=True)
    if long_rss - short > 16 * 1024:
        fail("memory grows with the run's length: peak RSS %d KiB -> %d KiB for 10x the frames" % (short, long_rss))
    if grew < 10 * frame:
        fail("heights.npy did not grow while the run was going (%d bytes): frames are held in memory" % grew)
    size = os.path.getsize(os.path.join(out, "heights.npy"))
    if size < 2001 * frame or size > 2001 * frame + 4096:
        fail("heights.npy is %d bytes, expected 2001 frames of %d" % (size, frame))


def unstable():
    import array
    import json
    import math
    d = os.path.join(WORK, "blowup")
    args = [CLI, "simulate", SCENE, "--dt", "30", "--set", "time.t_end=300000.0", "--set", 'disturbance.0.kind="force"',
            "--set", "disturbance.0.duration=30.0", "--set", "record.snapshots=[0.0,150000.0,300000.0]",
            "--set", "record.series_dt=30.0", "--set", "record.normals=true", "--quiet", "--out", d]
    p = subprocess.run(args, cwd=WORK, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=600)
    if p.returncode != 3:
        return fail("the blow-up run: exit %d, expected 3: %s" % (p.returncode, p.stderr[-500:]))
    run_meta = json.load(open(os.path.join(d, "meta.json")))["run"]
    if run_meta.get("status") != "unstable" or "unstable at step" not in run_meta.get("message", ""):
        fail("meta.json does not record the instability: %s" % run_meta)
    for f in ("series.csv", "snapshots.csv"):
        text = open(os.path.join(d, f)).read().lower()
        if "nan" in text or "inf" in text:
            fail("%s holds a non-finite value" % f)
    for f in sorted(os.listdir(d)):
        if not f.endswith(".npy"):
            continue
        raw = open(os.path.join(d, f), "rb").read()  # float64 little-endian after the header (no numpy here)
        n = int.from_bytes(raw[8:10], "little") + 10 if raw[6] == 1 else int.from_bytes(raw[8:12], "little") + 12
        values = array.array("d", raw[n:])
        if sys.byteorder != "little":
            values.byteswap()
        if not all(math.isfinite(v) for v in values):
            fail("%s holds a non-finite value" % f)
    print("unstable: %s" % run_meta.get("message"), flush=True)


def on_terminal(args, env=None):
    """Runs args with stdout and stderr on a pseudo-terminal: (exit status, everything it printed)."""
    pid, fd = pty.fork()
    if pid == 0:
        os.chdir(WORK)
        os.execve(args[0], args, dict(ENV, TERM="xterm", **(env or {})))
    out = b""
    while True:
        try:
            chunk = os.read(fd, 65536)
        except OSError:
            break
        if not chunk:
            break
        out += chunk
    _, status = os.waitpid(pid, 0)
    os.close(fd)
    return os.waitstatus_to_exitcode(status), out.decode(errors="replace")


def progress():
    long_run = [CLI, "simulate", SCENE, "--set", "time.t_end=4000.0", "--set", "record.snapshots=[0.0]"]
    rc, text = on_terminal(long_run + ["--out", os.path.join(WORK, "p_tty")])
    if rc != 0:
        fail("simulate on a terminal: exit %d: %s" % (rc, text[-500:]))
    for want in ("[simulate] step ", " of 4000 (", "steps/s", "ETA "):
        if want not in text:
            fail("simulate on a terminal: no %r in its output: %r" % (want, text[-400:]))
    rc, text = on_terminal(long_run + ["--quiet", "--out", os.path.join(WORK, "p_quiet")])
    if rc != 0 or "steps/s" in text:
        fail("simulate --quiet on a terminal: exit %d, printed %r" % (rc, text[-400:]))
    p = run(long_run + ["--out", os.path.join(WORK, "p_pipe")], what="simulate into a pipe")
    if "steps/s" in p.stderr or "\r" in p.stderr:
        fail("simulate with stderr in a pipe drew a progress line: %r" % p.stderr[-400:])
    # paper_scene's quick runs are short: its lines are asked for at once
    exp = [os.path.join(BIN, "paper_scene"), "--quick", "--root", SRC]
    rc, text = on_terminal(exp + ["--out", os.path.join(WORK, "p_exp")], {"WAVETANK_PROGRESS_AFTER": "0"})
    if rc != 0 or "[paper_scene] step " not in text or "ETA " not in text:
        fail("an experiment on a terminal: exit %d, no progress line: %r" % (rc, text[-400:]))
    rc, text = on_terminal(exp + ["--quiet", "--out", os.path.join(WORK, "p_exp_quiet")], {"WAVETANK_PROGRESS_AFTER": "0"})
    if rc != 0 or "steps/s" in text:
        fail("an experiment with --quiet on a terminal: exit %d, printed %r" % (rc, text[-400:]))


shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
{"determinism": determinism, "memory": memory, "unstable": unstable, "progress": progress}[CHECK]()
print("%s: %d failures" % (CHECK, len(failures)))
if not failures:
    shutil.rmtree(WORK, ignore_errors=True)
sys.exit(1 if failures else 0)
