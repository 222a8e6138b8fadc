#!/usr/bin/env python3
"""Checks that README.md's experiment table lists exactly the experiments of
experiments/experiments.json, in its order, with its one-line questions.

    check_readme_table.py REPO           exit 0 when they agree, else 1 and the expected table
    check_readme_table.py REPO --write   rewrite the table in README.md from the list

The table is the one whose header row is `| experiment | question |`; it
holds names and questions only (findings come from results/REPORT.md).
"""
import json
import os
import sys

HEADER = "| experiment | question |"


def expected_rows(root):
    with open(os.path.join(root, "experiments", "experiments.json")) as f:
        exps = json.load(f)["experiments"]
    return ["| %s | %s |" % (e["name"], e["question"].replace("|", "\\|")) for e in exps]


def table_span(lines):
    """(first row, end) of the table body after HEADER and its |---| line."""
    for i, line in enumerate(lines):
        if line.strip() == HEADER:
            start = i + 2
            end = start
            while end < len(lines) and lines[end].startswith("|"):
                end += 1
            return start, end
    return None


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    root = sys.argv[1]
    readme = os.path.join(root, "README.md")
    with open(readme, encoding="utf-8") as f:
        lines = f.read().split("\n")
    want = expected_rows(root)
    span = table_span(lines)
    if span is None:
        print("README.md: no experiment table (header '%s')" % HEADER, file=sys.stderr)
        return 1
    have = [" ".join(line.split()) for line in lines[span[0]:span[1]]]
    if have == want:
        return 0
    if "--write" in sys.argv[2:]:
        lines[span[0]:span[1]] = want
        with open(readme, "w", encoding="utf-8") as f:
            f.write("\n".join(lines))
        print("README.md: experiment table rewritten from experiments/experiments.json")
        return 0
    for row in have:
        if row not in want:
            print("README.md row not in experiments.json: %s" % row, file=sys.stderr)
    for row in want:
        if row not in have:
            print("experiments.json entry missing from README.md: %s" % row, file=sys.stderr)
    print("README.md's experiment table and experiments/experiments.json disagree; expected:\n%s\n%s\n%s\n"
          "(check_readme_table.py REPO --write rewrites it)" % (HEADER, "|---|---|", "\n".join(want)), file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())
