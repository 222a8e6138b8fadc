#!/usr/bin/env python3
"""A/B timing of two wavetank_bench binaries in one run, for a change that
must not slow the kernels down (timings on the shared VM drift by tens of
percent between runs, so only ratios taken close together mean anything).

    ab_compare.py OLD_BENCH NEW_BENCH --filter REGEX [--rounds 6] [--repetitions 5]

Each round runs OLD and NEW one after the other, in the order A B in even
rounds and B A in odd ones (A B B A ...), each with the same filter and
--benchmark_repetitions; a run's time for a benchmark is its fastest
repetition (real time). The per-round ratio NEW / OLD is taken within the
round, so slow phases of the host cancel; printed are the median ratio over
the rounds, their range, and the medians of the fastest times. Ratios below
1 mean NEW is faster. Needs only the Python standard library.
"""
import argparse
import json
import statistics
import subprocess
import sys


def run(binary, flt, reps):
    out = subprocess.run(
        [binary, f"--benchmark_filter={flt}", f"--benchmark_repetitions={reps}", "--benchmark_format=json"],
        check=True, capture_output=True, text=True).stdout
    best = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        name = b["run_name"]
        t = b["real_time"]  # in the benchmark's unit (us for the grid benchmarks)
        best[name] = min(t, best.get(name, float("inf")))
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--filter", required=True)
    ap.add_argument("--rounds", type=int, default=6)
    ap.add_argument("--repetitions", type=int, default=5)
    a = ap.parse_args()
    ratios, t_old, t_new = {}, {}, {}
    for r in range(a.rounds):
        order = [("old", a.old), ("new", a.new)] if r % 2 == 0 else [("new", a.new), ("old", a.old)]
        res = {tag: run(b, a.filter, a.repetitions) for tag, b in order}
        for name in res["old"]:
            if name not in res["new"]:
                continue
            ratios.setdefault(name, []).append(res["new"][name] / res["old"][name])
            t_old.setdefault(name, []).append(res["old"][name])
            t_new.setdefault(name, []).append(res["new"][name])
        print(f"round {r + 1}/{a.rounds} done", file=sys.stderr)
    w = max(len(n) for n in ratios)
    print(f"{'benchmark':{w}s}  new/old median [min, max] over {a.rounds} rounds   old us   new us")
    for name in sorted(ratios):
        q = ratios[name]
        print(f"{name:{w}s}  {statistics.median(q):.3f} [{min(q):.3f}, {max(q):.3f}]"
              f"   {statistics.median(t_old[name]):8.3f} {statistics.median(t_new[name]):8.3f}")


if __name__ == "__main__":
    main()
