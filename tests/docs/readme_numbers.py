#!/usr/bin/env python3
"""No result typed into a README: every number in a README's prose that looks
like a measurement must be one that the results hold.

    readme_numbers.py REPO      exit 0 when every README passes, else 1 and a list

What counts as a measurement-like number, in prose (fenced code blocks and
`inline code` are commands and file names, and are skipped):
  - a decimal (0.0295, 2.6), a number in scientific notation (7.7e-12),
  - a percentage (57 %, 1.5%), a factor written onto its number (2.6x, 355x),
  - an integer counting the project's own parts ("30 integrators", "12 experiments").

Such a number passes when it is
  (a) held by a generated result: it equals, to the digits the README shows,
      a number anywhere in results/*/report.json (values, or numbers inside
      their strings); a percentage also matches the fraction it shows; or
  (b) an input of the method it describes: the same value is written as a
      literal in the sources or scenes of the README's own folder, the shared
      experiment scenes, or the scene-key defaults (a step, a tolerance, a
      grid size chosen by the code, not measured by it).
A count of parts must match what the registry lists (`wavetank-cli
integrators` / `models` when a CLI is given), else (a).
Everything else fails: measured numbers belong in REPORT.md, generated from
the data by `./wavetank report`; READMEs describe method and meaning.

A range written "a..b" (as the findings write them) is read as the two
numbers a and b, in READMEs and in report.json strings alike: the dot that
guards against reading a number out of "1.2.3" used to hide both ends of a
range in report.json and the second end in a README.
"""
import json
import math
import os
import re
import subprocess
import sys

NUM = r"[-+]?(?:\d+\.\d+|\d+)(?:[eE][-+]?\d+)?"
TOKEN = re.compile(
    r"(?<![\w.\-/])(?P<num>" + NUM + r")(?:(?P<pct>\s?%)|(?P<fac>x)\b|(?P<count>\s+(?:integrators|methods|models|experiments|scenes|tests|checks))\b)?")
LITERAL = re.compile(r"(?<![\w.])" + NUM + r"(?![\w.])")
RANGE = re.compile(r"(?<=\d)\.\.(?=[-+]?\d)")  # "0.347..0.353": two numbers


def unrange(text):
    return RANGE.sub(" .. ", text)
SOURCE_EXT = (".cpp", ".hpp", ".toml", ".py", ".cmake", ".json")
SHARED_INPUTS = ["experiments/scenes", "experiments/common", "io/scene_keys.cpp", "reference/model_advice.cpp",
                 "integrators", "models"]


def strip_indented_code(text):
    """Drops indented code blocks: 4+ spaces after a blank line (or after
    another code line), not a list item or its continuation."""
    out, in_code, prev_blank, in_list = [], False, True, False
    for line in text.split("\n"):
        blank = not line.strip()
        if re.match(r"\s*([-*+]|\d+\.)\s", line):
            in_list = True
        elif blank:
            pass
        elif not line.startswith(" "):
            in_list = False
        code = line.startswith("    ") and not blank and (in_code or (prev_blank and not in_list))
        in_code = code or (in_code and blank)
        out.append("" if code else line)
        prev_blank = blank
    return "\n".join(out)


def prose(text):
    text = re.sub(r"^```.*?^```", "", text, flags=re.S | re.M)
    text = strip_indented_code(text)
    text = re.sub(r"`[^`\n]*`", "", text)
    text = re.sub(r"\]\([^)]*\)", "]", text)  # link targets
    return unrange(text)


def numbers_in(obj, out):
    if isinstance(obj, bool):
        return
    if isinstance(obj, (int, float)):
        if math.isfinite(obj):
            out.append(float(obj))
    elif isinstance(obj, str):
        out.extend(float(m) for m in LITERAL.findall(unrange(obj)))
    elif isinstance(obj, dict):
        for v in obj.values():
            numbers_in(v, out)
    elif isinstance(obj, list):
        for v in obj:
            numbers_in(v, out)


def held_numbers(root):
    out = []
    rdir = os.path.join(root, "results")
    for name in sorted(os.listdir(rdir)) if os.path.isdir(rdir) else []:
        path = os.path.join(rdir, name, "report.json")
        if os.path.isfile(path):
            with open(path) as f:
                numbers_in(json.load(f), out)
    return out


def literals_under(root, rel):
    vals = set()
    base = os.path.join(root, rel)
    paths = [base] if os.path.isfile(base) else []
    for d, _, files in os.walk(base):
        paths.extend(os.path.join(d, f) for f in files if f.endswith(SOURCE_EXT))
    for p in paths:
        if not p.endswith(SOURCE_EXT):
            continue
        try:
            with open(p, errors="replace") as f:
                vals.update(float(m) for m in LITERAL.findall(f.read()))
        except OSError:
            pass
    return vals


def decimals_of(tok):
    mant = re.split(r"[eE]", tok)[0]
    return len(mant.split(".")[1]) if "." in mant else 0


def shown_equal(tok, x):
    """x rounds to tok at the digits tok shows (half a unit in its last place)."""
    v = float(tok)
    if v == x:
        return True
    exp = int(re.split(r"[eE]", tok)[1]) if re.search(r"[eE]", tok) else 0
    half = 0.5 * 10.0 ** (exp - decimals_of(tok))
    return abs(x - v) <= half * (1 + 1e-9)


def registry_counts(cli):
    counts = {}
    for what in ("integrators", "models"):
        try:
            out = subprocess.run([cli, what, "--json"], capture_output=True, text=True, timeout=60)
            counts[what] = len(json.loads(out.stdout)) if out.returncode == 0 else None
        except (OSError, ValueError, subprocess.TimeoutExpired):
            counts[what] = None
    return counts


def check(root, cli=None):
    held = held_numbers(root)
    shared = set()
    for rel in SHARED_INPUTS:
        shared |= literals_under(root, rel)
    counts = registry_counts(cli) if cli else {}
    readmes = subprocess.run(["git", "-C", root, "ls-files", "*README.md"], capture_output=True,
                             text=True).stdout.split()
    bad = []
    for rel in readmes:
        with open(os.path.join(root, rel)) as f:
            text = prose(f.read())
        inputs = shared | literals_under(root, os.path.dirname(rel) or "__none__")
        for lineno, line in enumerate(text.splitlines(), 1):
            for m in TOKEN.finditer(line):
                tok = m.group("num")
                count = m.group("count")
                measured_like = ("." in tok or "e" in tok.lower() or m.group("pct") or m.group("fac") or count)
                if not measured_like:
                    continue
                if count:
                    noun = count.strip()
                    if noun in counts and counts[noun] is not None and float(tok) == counts[noun]:
                        continue
                    if any(shown_equal(tok, x) for x in held):
                        continue
                    bad.append((rel, lineno, m.group(0).strip(), "a count of %s that the registry does not give" % noun))
                    continue
                if m.group("pct"):
                    if any(shown_equal(tok, x) or shown_equal(tok, 100 * x) for x in held) or float(tok) in inputs:
                        continue
                elif any(shown_equal(tok, x) for x in held) or float(tok) in inputs:
                    continue
                bad.append((rel, lineno, m.group(0).strip(), "not in any results/*/report.json nor an input of the method"))
    return bad


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    root = os.path.abspath(sys.argv[1])
    cli = sys.argv[2] if len(sys.argv) > 2 else None
    bad = check(root, cli)
    for rel, line, tok, why in bad:
        print("%s:%d: %s: %s" % (rel, line, tok, why))
    if bad:
        print("%d typed numbers in READMEs; put findings in report.json (they reach REPORT.md) and describe "
              "method and meaning in the README" % len(bad))
        sys.exit(1)
    print("readme numbers: every measurement-like number is held by a report.json or is an input")


if __name__ == "__main__":
    main()
