#!/usr/bin/env python3
"""Killed and concurrent runs never leave a mixed, partial or lost result.

The moments: each run is first timed uninterrupted (its reference result,
T seconds), then started again and sent SIGKILL, SIGTERM or SIGINT at
fractions of T (from before the output directory exists to after the
commit), writing a new target or replacing (--force) an old result. After
each, the target must be either absent (new) or the old result byte for
byte (replace), or a complete result: meta.json parses and carries the
wavetank marker, its manifest lists exactly the files present (every nested
result's too), every .npy header is valid and agrees with snapshots.csv,
and every data file is byte-identical to the reference run's (the runs are
deterministic: a mixed result cannot pass). After SIGTERM/SIGINT nothing
else may remain (no partial directory, no lock) and the exit status is 0
(finished first) or 128 + the signal; after SIGKILL the next run of the
target must remove the dead run's partial directory and succeed. A run
stuck inside one long step segment still ends within the watchdog's grace
after a single SIGTERM. Programs: `simulate`, paper_scene (nested
results) and propagation (experiment programs, --quick).

Concurrency: two writers of one target, the second started at offsets
through the first's run, with and without --force: one writes, the other
is refused (exit 2, "being written by another wavetank run" or "pass
--force"), or with --force after the first finished it replaces it; the
target always ends as exactly one run's complete result.
tests/cli/output_rules.py holds the single-case versions (one refused
second writer, one SIGKILL, stale partials, look-alikes).

usage: kill_test.py CLI BIN_DIR SRC WORK
"""
import hashlib
import json
import os
import shutil
import signal
import struct
import subprocess
import sys
import time

CLI, BIN, SRC, WORK = (os.path.abspath(p) for p in sys.argv[1:5])
SCENE = os.path.join(SRC, "experiments", "scenes", "paper_fig4.toml")
ENV = dict(os.environ, OMP_WAIT_POLICY="passive", WAVETANK_SOURCE=SRC)
FRACTIONS = [0.0, 0.1, 0.35, 0.7, 0.9, 1.05]
failures = []


def fail(what):
    failures.append(what)
    print("FAILED: " + what, flush=True)


def sim_args(t_end, desc):
    snaps = ",".join("%.1f" % (t_end * k / 10) for k in range(11))
    return [CLI, "simulate", SCENE, "--set", "time.t_end=%.1f" % t_end, "--set", "record.snapshots=[%s]" % snaps,
            "--set", 'description="%s"' % desc, "--quiet"]


# files holding wall-clock times (compared by presence only, like meta.json)
VOLATILE = {"meta.json", "summary.csv"}


def data_hashes(d):
    """sha256 of every file (relative path), "present" for those holding dates or wall times."""
    out = {}
    for r, _, fs in os.walk(d):
        for f in fs:
            p = os.path.join(r, f)
            out[os.path.relpath(p, d)] = "present" if f in VOLATILE else \
                hashlib.sha256(open(p, "rb").read()).hexdigest()
    return out


def full_tree(d):
    return {os.path.relpath(os.path.join(r, f), d): hashlib.sha256(open(os.path.join(r, f), "rb").read()).hexdigest()
            for r, _, fs in os.walk(d) for f in fs}


def npy_frames(path):
    raw = open(path, "rb").read()
    if raw[:6] != b"\x93NUMPY":
        raise ValueError("%s: no .npy magic" % path)
    n = struct.unpack("<H", raw[8:10])[0] if raw[6] == 1 else struct.unpack("<I", raw[8:12])[0]
    off = (10 if raw[6] == 1 else 12) + n
    head = raw[off - n:off].decode("latin-1")
    shape = eval(head[head.index("(") : head.index(")") + 1])  # noqa: S307 - our own header, checked below
    count = 1
    for s in shape:
        count *= s
    if "'<f8'" not in head or "False" not in head or len(raw) != off + 8 * count:
        raise ValueError("%s: header %r does not match its %d bytes" % (path, head, len(raw)))
    return shape[0]


def check_complete(d, what):
    """A complete result: marker, exact manifest (nested too), valid .npy agreeing with snapshots.csv."""
    for r, _, fs in os.walk(d):
        if "meta.json" not in fs:
            continue
        try:
            meta = json.load(open(os.path.join(r, "meta.json")))
        except ValueError as e:
            return fail("%s: %s/meta.json does not parse: %s" % (what, r, e))
        if meta.get("written_by") != "wavetank":
            return fail("%s: %s/meta.json lacks the marker" % (what, r))
        present = sorted(os.path.relpath(os.path.join(rr, f), r) for rr, _, ff in os.walk(r) for f in ff)
        if sorted(meta.get("files", [])) != present:
            return fail("%s: %s: manifest %s != files %s" % (what, r, meta.get("files"), present))
        if "heights.npy" in fs:
            try:
                frames = npy_frames(os.path.join(r, "heights.npy"))
                rows = len(open(os.path.join(r, "snapshots.csv")).read().splitlines()) - 1
            except (ValueError, OSError) as e:
                return fail("%s: %s" % (what, e))
            if frames != rows:
                return fail("%s: %s: heights.npy has %d frames, snapshots.csv %d rows" % (what, r, frames, rows))
    return True


def leftovers(target):
    d, b = os.path.split(target)
    return sorted(n for n in os.listdir(d) if n.startswith(b + ".partial") or n == b + ".wavetank-lock")


def timed_run(args, cwd):
    t0 = time.time()
    p = subprocess.run(args, cwd=cwd, env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                       timeout=600)
    if p.returncode != 0:
        raise SystemExit("reference run failed (%d): %s" % (p.returncode, p.stderr[-2000:]))
    return time.time() - t0


def killed_runs(label, make_args, work):
    """make_args(out, force, old) -> argv (old: a different run's, whose result the replace cases
    replace). Kill sweeps for a new target and for a replace."""
    os.makedirs(work)
    ref = os.path.join(work, "reference")
    T = timed_run(make_args(ref, False, False), work)
    ref_data = data_hashes(ref)
    old = os.path.join(work, "old")
    timed_run(make_args(old, False, True), work)
    if data_hashes(old) == ref_data:
        raise SystemExit("%s: the old run's result does not differ from the new one's" % label)
    print("%s: an uninterrupted run takes %.2f s" % (label, T), flush=True)
    n = 0
    interrupted = {}  # signal -> runs it ended before they finished (the sweep must hit some)
    for sig in (signal.SIGKILL, signal.SIGTERM, signal.SIGINT):
        for mode in (("new", "replace") if sig != signal.SIGINT else ("new",)):
            for frac in FRACTIONS:
                n += 1
                what = "%s %s %s at %.2f T" % (label, signal.Signals(sig).name, mode, frac)
                target = os.path.join(work, "t%d" % n)
                before = None
                if mode == "replace":
                    shutil.copytree(old, target, symlinks=True)
                    before = full_tree(target)
                p = subprocess.Popen(make_args(target, mode == "replace", False), cwd=work, env=ENV,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
                time.sleep(frac * T)
                if p.poll() is None:
                    p.send_signal(sig)
                try:
                    _, err = p.communicate(timeout=60)
                except subprocess.TimeoutExpired:
                    p.kill()
                    fail("%s: still running 60 s after the signal" % what)
                    continue
                rc = p.returncode
                if rc in (128 + sig, -sig):
                    interrupted[sig] = interrupted.get(sig, 0) + 1
                if os.path.exists(target):
                    if before is not None and full_tree(target) == before:
                        pass  # the old result, untouched
                    elif check_complete(target, what) is True and data_hashes(target) != ref_data:
                        fail("%s: the result differs from the uninterrupted run's (mixed?)" % what)
                elif mode == "replace":
                    fail("%s: the old result is gone" % what)
                if sig == signal.SIGKILL:
                    if rc not in (0, -signal.SIGKILL):
                        fail("%s: exit %d" % (what, rc))
                    # the next run removes the dead run's partial and succeeds
                    q = subprocess.run(make_args(target, True, False), cwd=work, env=ENV, stdout=subprocess.DEVNULL,
                                       stderr=subprocess.PIPE, text=True, timeout=600)
                    if q.returncode != 0:
                        fail("%s: the run after it failed (%d): %s" % (what, q.returncode, q.stderr[-500:]))
                    elif check_complete(target, what + ", then rerun") is True and data_hashes(target) != ref_data:
                        fail("%s, then rerun: the result differs from the reference" % what)
                    if leftovers(target):
                        fail("%s, then rerun: left %s" % (what, leftovers(target)))
                else:
                    if rc not in (0, 128 + sig, -sig):
                        fail("%s: exit %d, expected 0 or %d: %s" % (what, rc, 128 + sig, err[-300:]))
                    if leftovers(target):
                        fail("%s: left %s" % (what, leftovers(target)))
    for sig in (signal.SIGKILL, signal.SIGTERM, signal.SIGINT):
        if not interrupted.get(sig):
            fail("%s: no %s arrived before the run finished: the sweep tested nothing" % (label, signal.Signals(sig).name))
    print("%s: %d killed runs checked, %s interrupted before the end" %
          (label, n, ", ".join("%d by %s" % (k, signal.Signals(s).name) for s, k in sorted(interrupted.items()))),
          flush=True)


def watchdog(work):
    """One SIGTERM ends a run stuck inside one very long step segment (no series row, no snapshot)."""
    os.makedirs(work)
    target = os.path.join(work, "stuck")
    args = [CLI, "simulate", SCENE, "--set", "time.t_end=1e12", "--set", "time.max_steps=9000000000000",
            "--set", "record.series_dt=1e12", "--set", "record.snapshots=[]", "--max-output", "1TiB", "--quiet",
            "--out", target]
    p = subprocess.Popen(args, cwd=work, env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    time.sleep(1.0)
    if p.poll() is not None:
        return fail("watchdog: the stuck run ended by itself (%d): %s" % (p.returncode, p.stderr.read()[-300:]))
    t0 = time.time()
    p.send_signal(signal.SIGTERM)
    try:
        p.wait(timeout=30)
    except subprocess.TimeoutExpired:
        p.kill()
        return fail("watchdog: a single SIGTERM did not end the run within 30 s")
    took = time.time() - t0
    if p.returncode != -signal.SIGTERM:
        fail("watchdog: exit %d, expected death by SIGTERM" % p.returncode)
    if took > 15:
        fail("watchdog: the run took %.1f s to end" % took)
    if os.path.exists(target):
        fail("watchdog: the stuck run left a final directory")
    print("watchdog: one SIGTERM ended a run stuck in one segment after %.1f s" % took, flush=True)


def concurrent(work):
    os.makedirs(work)
    refs = {}
    for who in ("first", "second"):
        d = os.path.join(work, "ref_" + who)
        timed_run(sim_args(1500.0 if who == "first" else 1000.0, who) + ["--out", d], work)
        refs[who] = data_hashes(d)
    t0 = time.time()
    timed_run(sim_args(1500.0, "first") + ["--out", os.path.join(work, "timing")], work)
    T = time.time() - t0
    n = 0
    for force in (False, True):
        for frac in (0.0, 0.02, 0.2, 0.5, 0.9, 1.2):
            n += 1
            what = "two writers, second at %.2f T%s" % (frac, " with --force" if force else "")
            target = os.path.join(work, "c%d" % n)
            a = subprocess.Popen(sim_args(1500.0, "first") + ["--out", target], cwd=work, env=ENV,
                                 stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            time.sleep(frac * T)
            b = subprocess.Popen(sim_args(1000.0, "second") + ["--out", target] + (["--force"] if force else []),
                                 cwd=work, env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            _, ea = a.communicate(timeout=600)
            _, eb = b.communicate(timeout=600)
            ok = {who: rc == 0 for who, rc in (("first", a.returncode), ("second", b.returncode))}
            for who, rc, err in (("first", a.returncode, ea), ("second", b.returncode, eb)):
                if rc not in (0, 2):
                    fail("%s: the %s writer exited %d: %s" % (what, who, rc, err[-300:]))
                if rc == 2 and "being written by another wavetank run" not in err and "pass --force" not in err:
                    fail("%s: the %s writer was refused for another reason: %s" % (what, who, err[-300:]))
            if not any(ok.values()):
                fail("%s: neither writer wrote" % what)
                continue
            if check_complete(target, what) is not True:
                continue
            meta = json.load(open(os.path.join(target, "meta.json")))
            winner = meta["scene"]["description"]
            if data_hashes(target) != refs.get(winner):
                fail("%s: the result is not %s's complete result (mixed)" % (what, winner))
            if ok["first"] and ok["second"] and winner != "second":
                fail("%s: both finished, the later (--force) one must be the result, found %s's" % (what, winner))
            if not ok[winner]:
                fail("%s: the result is %s's, which did not succeed" % (what, winner))
            if leftovers(target):
                fail("%s: left %s" % (what, leftovers(target)))
    print("concurrency: %d pairs of writers checked" % n, flush=True)


shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
killed_runs("simulate", lambda out, force, old: sim_args(1000.0 if old else 1500.0, "old" if old else "killed") +
            ["--out", out] + (["--force"] if force else []), os.path.join(WORK, "simulate"))
for exp, other in (("paper_scene", "propagation"), ("propagation", "paper_scene")):
    # the result a replace replaces: the other experiment's
    killed_runs(exp, lambda out, force, old, exp=exp, other=other: [os.path.join(BIN, other if old else exp), "--quick",
                "--root", SRC, "--out", out] + (["--force"] if force else []), os.path.join(WORK, exp))
watchdog(os.path.join(WORK, "watchdog"))
concurrent(os.path.join(WORK, "concurrent"))
print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
