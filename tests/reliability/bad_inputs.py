#!/usr/bin/env python3
"""The bad-input catalogue (bad_inputs.json) run against the programs.

Every case is one command line with the files it needs; it must exit with
the case's status (2 unless it says otherwise), never by a signal, print a
message containing every text of "says", and write nothing: the case's
folder (its fixtures, its --out, HOME, the working directory) is the same
after the run, byte for byte.

usage:
  bad_inputs.py run CLI EXPERIMENT SRC WORK [NAME...]  run the catalogue (or the named cases)
  bad_inputs.py keys --check|--update CLI SRC         the generated key cases against `wavetank keys`

Placeholders in "args" and in fixture contents: @SRC@ (the source tree),
@WORK@ (the case's folder), @OUT@ (@WORK@/out), @RES@ (@WORK@/res, a copy
of a valid result when the case has "result": true), @SCENE@ (the paper's
scene), @BASE@ (tests/reliability/scenes/keys_base.toml).

Fixture contents ("files": {path: spec}): a string (text), or an object:
  {"text": s}                      text
  {"repeat": unit, "times": n, "head": s, "tail": s}  head + unit * n + tail
  {"hex": "93 4e ..."}             raw bytes
  {"npy": dict, "version": [1, 0], "data": n, "len": L}
                                   an .npy file: magic, version, header
                                   length (L, else the dict's), the dict
                                   text padded to 64 bytes, n data bytes
  {"copy": path, "replace": [[old, new], ...], "append": s}
                                   a file of @RES@ (say) with replacements
  {"size": n}                      a sparse file of n bytes
  {"dir": true}                    a folder
  {"absent": true}                 no file here (removed from @RES@)
"""
import json
import os
import re
import shutil
import struct
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "cli"))
from file_tree import tree  # noqa: E402 - the one before/after comparison of the output tests
TABLE = os.path.join(HERE, "bad_inputs.json")


# ---- the generated key cases ------------------------------------------------------

def parse_keys(markdown):
    """Rows of `wavetank keys`: key, type, allowed, the table it is in and
    the overrides its section needs (another model kind or integrator)."""
    rows, table, array, context = [], "", False, {}
    for line in markdown.splitlines():
        if not line.startswith("| ") or line.startswith("| key ") or line.startswith("|---"):
            continue
        cells = [c.strip() for c in line.strip()[1:-1].split(" | ")]
        key = cells[0]
        if key.startswith("**[["):
            table, array, context = key[4:-4], True, {}
        elif key.startswith("**["):
            table, array, context = key[3:-3], False, {}
        elif key.startswith("*kind = "):
            kind = key[len("*kind = "):-1]
            context = {} if kind == "spring_mass" else {"model.kind": kind}
        elif key.startswith("*time.integrator = "):
            context = {"time.integrator": key[len("*time.integrator = "):-1]}
        else:
            rows.append({"key": key, "type": cells[1], "allowed": cells[3], "table": table, "array": array,
                         "context": dict(context)})
    return rows


def bad_values(row):
    """(value in TOML, text the message must hold) for one key."""
    t, allowed = row["type"], row["allowed"]
    out = []
    rng = re.fullmatch(r"in \[(-?[0-9.e+]+), (-?[0-9.e+]+)\]", allowed)

    def outside(integer):
        if allowed in ("> 0",):
            return ["0", "-1"] if integer else ["0.0", "-1.0"]
        if allowed == ">= 0":
            return ["-1"] if integer else ["-1.0"]
        m = re.fullmatch(r">= (-?[0-9]+)", allowed)
        if m:
            return [str(int(m.group(1)) - 1)] if integer else [str(float(m.group(1)) - 1)]
        if rng:
            lo, hi = float(rng.group(1)), float(rng.group(2))
            if integer:
                vals = [str(int(lo) - 1), str(int(hi) + 1)]
                if hi < 4294967297:
                    vals.append("4294967297")  # 2^32 + 1: wraps to 1 when narrowed unchecked
                return vals
            return [repr(lo - 1.0), repr(hi + 1.0)]
        return []

    if t == "float":
        out += [("nan", "must be a finite number"), ("inf", "must be a finite number"),
                ("-inf", "must be a finite number"), ('"text"', "must be a number")]
        out += [(v, "must be " + allowed) for v in outside(False)]
    elif t == "int":
        out += [("3.5", "must be an integer"), ('"text"', "must be an integer"),
                ("99999999999999999999", "must be an integer")]
        out += [(v, "must be " + allowed) for v in outside(True)]
    elif t == "bool":
        out += [("1", "must be true or false"), ('"yes"', "must be true or false")]
    elif t == "string":
        out += [("5", "must be a string")]
        if allowed:
            out += [('"no_such_value"', "is not one of")]
        if row["key"] == "time.integrator":
            out += [('""', "unknown integrator")]
    elif t.endswith(" floats") or t == "float array":
        n = int(t.split()[0]) if t.endswith(" floats") else 1
        out += [("5", "must be an array")]
        if t.endswith(" floats") and n > 1:
            out += [("[1.0]", "must be an array of %d numbers" % n)]
        out += [("[" + ", ".join(["nan"] + ["1.0"] * (n - 1)) + "]", "must be finite")]
        m = re.fullmatch(r"each (.*)", allowed)
        if m:
            bad = "0.0" if m.group(1) == "> 0" else "-1.0"
            out += [("[" + ", ".join([bad] + ["1.0"] * (n - 1)) + "]", "must be " + m.group(1))]
    elif t.startswith("array of "):
        n = int(t.split()[2].split("-")[0])
        out += [("5", "must be an array of arrays"), ("[[1.0]]", "must be an array of %d numbers" % n),
                ("[[" + ", ".join(["nan"] + ["1.0"] * (n - 1)) + "]]", "must be finite")]
    else:
        raise SystemExit("bad_inputs.py: unknown key type %r of %s" % (t, row["key"]))
    return out


def key_cases(cli):
    md = subprocess.run([cli, "keys"], stdout=subprocess.PIPE, check=True, text=True).stdout
    cases = []
    for row in parse_keys(md):
        if row["array"]:
            override, shown = "%s.0.%s" % (row["table"], row["key"]), "%s[0].%s" % (row["table"], row["key"])
        else:
            override = shown = row["key"]
        ctx = []
        for k, v in sorted(row["context"].items()):
            ctx += ["--set", '%s="%s"' % (k, v)]
        for value, says in bad_values(row):
            tag = re.sub(r"[^A-Za-z0-9.]+", "_", value.replace("-", "minus")).strip("_") or "empty"
            name = "key.%s%s.%s" % (shown, "" if not row["context"] else "." + "_".join(row["context"].values()), tag)
            cases.append({"name": name, "generated": True,
                          "args": ["simulate", "@BASE@"] + ctx + ["--set", "%s=%s" % (override, value),
                                                                   "--out", "@OUT@", "--quiet"],
                          "says": [shown, says]})
    names = [c["name"] for c in cases]
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        raise SystemExit("bad_inputs.py: duplicate generated names %s" % sorted(dup))
    return cases


def keys_command(mode, cli):
    table = json.load(open(TABLE))
    hand = [c for c in table["cases"] if not c.get("generated")]
    gen = key_cases(cli)
    if mode == "--check":
        have = [c for c in table["cases"] if c.get("generated")]
        if have != gen:
            missing = sorted({c["name"] for c in gen} - {c["name"] for c in have})
            extra = sorted({c["name"] for c in have} - {c["name"] for c in gen})
            print("the generated key cases of %s differ from `wavetank keys` (missing %s, stale %s, or changed): "
                  "regenerate them with `tests/reliability/bad_inputs.py keys --update CLI SRC`"
                  % (TABLE, missing[:10], extra[:10]))
            return 1
        print("%d generated key cases match `wavetank keys`" % len(gen))
        return 0
    table["cases"] = hand + gen
    with open(TABLE + ".tmp", "w") as f:
        json.dump(table, f, indent=1)
        f.write("\n")
    os.replace(TABLE + ".tmp", TABLE)
    print("%d hand-written and %d generated cases in %s" % (len(hand), len(gen), TABLE))
    return 0


# ---- running the catalogue ----------------------------------------------------------

def subst(s, env):
    for k, v in env.items():
        s = s.replace("@%s@" % k, v)
    return s


def npy_bytes(spec):
    dict_text = spec["dict"]
    major, minor = spec.get("version", [1, 0])
    prefix = 10 if major == 1 else 12
    body = dict_text + " " * ((64 - (prefix + len(dict_text) + 1) % 64) % 64) + "\n"
    length = spec.get("len", len(body))
    head = b"\x93NUMPY" + bytes([major, minor]) + (struct.pack("<H", length) if major == 1
                                                    else struct.pack("<I", length))
    return head + body.encode("latin-1") + b"\0" * spec.get("data", 0)


def write_fixture(path, spec, env):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    if isinstance(spec, str):
        spec = {"text": spec}
    if spec.get("absent"):
        os.unlink(path)  # a file a result lacks
        return
    if spec.get("dir"):
        if os.path.isfile(path):
            os.unlink(path)  # a folder where a result has a file
        os.makedirs(path, exist_ok=True)
        return
    if "size" in spec:
        with open(path, "wb") as f:
            f.truncate(spec["size"])
        return
    if "text" in spec:
        data = subst(spec["text"], env).encode("utf-8", "surrogateescape")
    elif "repeat" in spec:
        data = (spec.get("head", "") + spec["repeat"] * spec["times"] + spec.get("tail", "")).encode()
    elif "hex" in spec:
        data = bytes.fromhex(spec["hex"])
    elif "npy" in spec:
        data = npy_bytes(spec["npy"])
    elif "copy" in spec:
        data = open(subst(spec["copy"], env), "rb").read()
        for old, new in spec.get("replace", []):
            if old.encode() not in data:
                raise SystemExit("fixture %s: %r not in %s" % (path, old, spec["copy"]))
            data = data.replace(old.encode(), new.encode(), 1)
        data += spec.get("append", "").encode()
    else:
        raise SystemExit("fixture %s: unknown spec %s" % (path, spec))
    with open(path, "wb") as f:
        f.write(data)


def make_result(cli, src, work):
    """A small valid result (positions and normals) the result-reading cases corrupt copies of."""
    res = os.path.join(work, "_result")
    shutil.rmtree(res, ignore_errors=True)
    p = subprocess.run([cli, "simulate", os.path.join(HERE, "scenes", "keys_base.toml"), "--set",
                        "record.normals=true", "--out", res, "--quiet"], stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        raise SystemExit("cannot make the result the cases read: %s" % p.stderr)
    return res


def run_case(case, programs, src, work, result):
    cdir = os.path.join(work, "cases", re.sub(r"[^A-Za-z0-9_.-]", "_", case["name"]))
    shutil.rmtree(cdir, ignore_errors=True)
    for d in ("cwd", "home"):
        os.makedirs(os.path.join(cdir, d))
    env = {"SRC": src, "WORK": cdir, "OUT": os.path.join(cdir, "out"), "RES": os.path.join(cdir, "res"),
           "SCENE": os.path.join(src, "experiments", "scenes", "paper_fig4.toml"),
           "BASE": os.path.join(HERE, "scenes", "keys_base.toml")}
    if case.get("result"):
        shutil.copytree(result, env["RES"])
    for rel, spec in case.get("files", {}).items():
        write_fixture(os.path.join(cdir, subst(rel, env)), spec, env)
    before = tree(cdir)
    args = [programs[case.get("program", "cli")]] + [subst(a, env) for a in case["args"]]
    penv = dict(os.environ, HOME=os.path.join(cdir, "home"), OMP_WAIT_POLICY="passive", WAVETANK_SOURCE=src)
    for k, v in case.get("env", {}).items():
        penv[k] = subst(v, env)
    try:
        p = subprocess.run([a.encode("utf-8", "surrogateescape") for a in args], cwd=os.path.join(cdir, "cwd"),
                           env=penv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=120)
    except subprocess.TimeoutExpired:
        return "timed out (a hang)"
    text = (p.stdout + p.stderr).decode("utf-8", "replace")
    want = case.get("exit", 2)
    problems = []
    if p.returncode < 0:
        problems.append("killed by signal %d" % -p.returncode)
    elif p.returncode != want:
        problems.append("exit %d, expected %d" % (p.returncode, want))
    for s in case.get("says", []):
        if subst(s, env) not in text:
            problems.append("the message does not say %r" % subst(s, env))
    after = tree(cdir)
    if after != before:
        changed = sorted(k for k in set(before) | set(after) if before.get(k) != after.get(k))
        problems.append("wrote or changed %s" % changed[:5])
    if problems:
        return "; ".join(problems) + "\n      output: " + text.strip()[-600:].replace("\n", "\n      ")
    shutil.rmtree(cdir, ignore_errors=True)
    return None


def run_command(cli, exp, src, work, only):
    cli, exp, src, work = (os.path.abspath(p) for p in (cli, exp, src, work))
    table = json.load(open(TABLE))
    cases = table["cases"]
    names = [c["name"] for c in cases]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        print("duplicate case names: %s" % dup)
        return 1
    if only:
        cases = [c for c in cases if c["name"] in only]
    os.makedirs(work, exist_ok=True)
    shutil.rmtree(os.path.join(work, "cases"), ignore_errors=True)
    result = make_result(cli, src, work)
    failed = 0
    for c in cases:
        why = run_case(c, {"cli": cli, "experiment": exp}, src, work, result)
        if why:
            failed += 1
            print("case %s: FAILED: %s" % (c["name"], why), flush=True)
    gen = sum(1 for c in cases if c.get("generated"))
    print("%d of %d cases passed (%d hand-written, %d generated from `wavetank keys`)"
          % (len(cases) - failed, len(cases), len(cases) - gen, gen))
    return 1 if failed else 0


if __name__ == "__main__":
    if len(sys.argv) >= 6 and sys.argv[1] == "run":
        sys.exit(run_command(*sys.argv[2:6], set(sys.argv[6:])))
    if len(sys.argv) == 5 and sys.argv[1] == "keys" and sys.argv[2] in ("--check", "--update"):
        sys.exit(keys_command(sys.argv[2], sys.argv[3]))
    print(__doc__)
    sys.exit(2)
