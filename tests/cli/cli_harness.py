"""The harness of the end-to-end CLI scripts (tests/cli/export.py,
tests/cli/velocity.py): their arguments (CLI SRC WORK) and a fresh WORK
folder, checks that collect every failure instead of stopping at the first,
runs of the command-line program, and the exit status from the checks."""
import os
import shutil
import subprocess
import sys

failures = []
CLI = SRC = WORK = None


def start():
    """CLI, SRC, WORK from the command line; WORK emptied and made."""
    global CLI, SRC, WORK
    CLI, SRC, WORK = sys.argv[1:4]
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    return CLI, SRC, WORK


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAILED:", what, flush=True)


def run(*args):
    """(exit status, stderr) of the CLI with these arguments."""
    p = subprocess.run([CLI] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=300)
    return p.returncode, p.stderr


def run_ok(*args):
    """The CLI with these arguments, which must succeed (else the script stops: what follows needs its output)."""
    rc, err = run(*args)
    assert rc == 0, "%s: exit %d: %s" % (" ".join(args), rc, err)


def finish():
    print("%d failure(s)" % len(failures))
    sys.exit(1 if failures else 0)
