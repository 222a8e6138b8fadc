"""What the output tests compare before and after a run: every entry under a
folder (or one file) by content, so that a run that changed, added or
removed anything is seen (tests/cli/output_rules.py,
tests/reliability/bad_inputs.py)."""
import hashlib
import os

SPARSE_LIMIT = 8 << 20  # larger fixtures are sparse files: compared by size, not read through


def _entry(p):
    if os.path.islink(p):
        return "link -> " + os.readlink(p)
    if os.path.getsize(p) > SPARSE_LIMIT:
        return "size %d" % os.path.getsize(p)
    with open(p, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def tree(path):
    """{relative path: sha256, 'dir', 'link -> x' or 'size n'} of everything under path (or of the file)."""
    if os.path.isfile(path) and not os.path.islink(path):
        return {".": _entry(path)}
    out = {}
    for root, dirs, files in os.walk(path):
        for d in dirs:
            out[os.path.relpath(os.path.join(root, d), path)] = "dir"
        for f in files:
            p = os.path.join(root, f)
            out[os.path.relpath(p, path)] = _entry(p)
    return out
