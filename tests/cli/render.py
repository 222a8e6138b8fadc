#!/usr/bin/env python3
"""`wavetank render RESULT --mp4 OUT` end to end: the video holds one frame
per snapshot (ffprobe counts the decoded frames), its frames are not blank,
and the refusals exit 2 leaving nothing: an existing OUT without --force, a
file wavetank did not write even with --force, a directory that is not a
wavetank result, a result with no snapshots, no ffmpeg on PATH, odd sizes.

usage: render.py CLI SRC WORK
"""
import os
import shutil
import subprocess
import sys

CLI, SRC, WORK = sys.argv[1:4]
SCENE = os.path.join(SRC, "experiments", "scenes", "paper_fig4.toml")
SMALL = ["--set", "grid.nx=16", "--set", "grid.ny=12", "--set", "model.s=0.9", "--set", "time.t_end=6.0",
         "--set", "record.probes=[]", "--set", "disturbance.0.center=[7.5,5.5]", "--quiet"]
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAILED:", what, flush=True)


def run(*args, env=None):
    p = subprocess.run([CLI] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=300,
                       env=env)
    return p.returncode, p.stderr


def frames(path):
    p = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                        "stream=nb_read_frames", "-of", "csv=p=0", path], stdout=subprocess.PIPE, text=True)
    return int(p.stdout.strip()) if p.returncode == 0 and p.stdout.strip().isdigit() else -1


if not shutil.which("ffmpeg") or not shutil.which("ffprobe"):
    print("RENDER_TEST_SKIPPED: no ffmpeg/ffprobe on PATH")
    sys.exit(0)
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
RES = os.path.join(WORK, "res")
snaps = "[0.0,1.0,2.0,3.0,4.0,5.0,6.0]"
rc, err = run("simulate", SCENE, *SMALL, "--set", "record.snapshots=" + snaps, "--out", RES)
assert rc == 0, err
S = 7

out = os.path.join(WORK, "run.mp4")
rc, err = run("render", RES, "--mp4", out, "--width", "320", "--height", "240", "--fps", "5")
check(rc == 0, "render: exit %d: %s" % (rc, err))
check(frames(out) == S, "ffprobe counts %d frames, the result has %d snapshots" % (frames(out), S))
# the middle frame decoded: the shaded surface, not one flat colour
p = subprocess.run(["ffmpeg", "-v", "error", "-i", out, "-vf", "select=eq(n\\,3)", "-vframes", "1", "-f", "rawvideo",
                    "-pix_fmt", "gray", "-"], stdout=subprocess.PIPE)
check(p.returncode == 0 and len(p.stdout) == 320 * 240 and len(set(p.stdout)) > 16,
      "frame 3 is blank or missing (%d bytes, %d levels)" % (len(p.stdout), len(set(p.stdout))))
before = open(out, "rb").read()
rc, err = run("render", RES, "--mp4", out, "--width", "320", "--height", "240")
check(rc == 2 and "--force" in err and open(out, "rb").read() == before, "existing OUT: %d %s" % (rc, err))
rc, err = run("render", RES, "--mp4", out, "--width", "320", "--height", "240", "--force")
check(rc == 0 and frames(out) == S, "render --force over its own video: %d %s" % (rc, err))

foreign = os.path.join(WORK, "foreign.mp4")
open(foreign, "w").write("a user's file\n")
rc, err = run("render", RES, "--mp4", foreign, "--force")
check(rc == 2 and open(foreign).read() == "a user's file\n", "a foreign file replaced: %d %s" % (rc, err))

empty = os.path.join(WORK, "empty")
rc, err = run("simulate", SCENE, *SMALL, "--set", "record.snapshots=[]", "--out", empty)
if rc == 0:
    rc, err = run("render", empty, "--mp4", os.path.join(WORK, "e.mp4"))
    check(rc == 2 and "no snapshots" in err, "a result with no snapshots: %d %s" % (rc, err))
else:
    print("(a scene with no snapshots is refused by simulate: %s)" % err.strip())
notres = os.path.join(WORK, "notres")
os.makedirs(notres)
rc, err = run("render", notres, "--mp4", os.path.join(WORK, "n.mp4"))
check(rc == 2 and "meta.json" in err, "not a result: %d %s" % (rc, err))
# no ffmpeg: a PATH holding nothing but an empty folder
nopath = os.path.join(WORK, "nopath")
os.makedirs(nopath)
rc, err = run("render", RES, "--mp4", os.path.join(WORK, "p.mp4"), env=dict(os.environ, PATH=nopath))
check(rc == 2 and "ffmpeg" in err, "no ffmpeg: %d %s" % (rc, err))
rc, err = run("render", RES, "--mp4", os.path.join(WORK, "o.mp4"), "--width", "321")
check(rc == 2 and "even" in err, "odd width: %d %s" % (rc, err))
left = sorted(f for f in os.listdir(WORK) if f not in ("res", "run.mp4", "foreign.mp4", "empty", "notres", "nopath"))
check(not left, "refused renders left %s" % left)

print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
