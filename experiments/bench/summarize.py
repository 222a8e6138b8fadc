#!/usr/bin/python3
"""Target ratios of issue 7 from ONE wavetank_bench JSON run.

usage: summarize.py bench.json [out.md]
Times: cpu_time for one-thread rows (the shared 2-core machine is loaded by
other work; a one-thread kernel's CPU time is its own), real_time for the
two-thread rows and the stream triad (wall time is what threads buy). Run with
--benchmark_repetitions=5 --benchmark_enable_random_interleaving=true the
fastest repetition of each benchmark is used: timings on this shared VM move
by tens of percent within a run (host load), interleaving spreads every
variant over the same disturbances, and interference only adds time.
"""
import json
import sys


def main():
    data = json.load(open(sys.argv[1]))
    # with --benchmark_repetitions the fastest of the (interleaved) repetitions:
    # interference from the shared host only ever adds time, so the minimum
    # estimates the undisturbed cost (medians still moved by 30 % between runs
    # here); both sides of every ratio are treated alike
    groups = {}
    for b in data["benchmarks"]:
        if b.get("run_type", "iteration") == "iteration":
            groups.setdefault(b.get("run_name", b["name"]), []).append(b)
    runs = {k: min(v, key=lambda b: b["real_time"]) for k, v in groups.items()}
    # the median repetition, shown beside the target ratios: how far the
    # verdict depends on the estimator
    med = {k: sorted(v, key=lambda b: b["real_time"])[(len(v) - 1) // 2] for k, v in groups.items()}
    reps = max((b.get("repetitions", 1) for b in data["benchmarks"]), default=1)
    medians = reps > 1

    def find(prefix, table=None):
        for name, b in (runs if table is None else table).items():
            if name.startswith(prefix + "/") or name == prefix:
                return b
        return None

    def t(prefix, wall=False, table=None):
        b = find(prefix, table)
        if b is None:
            return None
        return b["real_time" if wall else "cpu_time"] * {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]

    rows = []

    def row(what, value, target, ok, note=""):
        rows.append((what, value, target, "met" if ok else "NOT met" if ok is not None else "-", note))

    f50 = t("BM_Fused<float>/50/1/0")
    tb50 = t("BM_Textbook/50")
    if f50 and tb50:
        r = tb50 / f50
        row("50x50 float 1 thread: fused vs textbook", f"{r:.1f}x", ">= 14x", r >= 14,
            f"fused {f50*1e6:.1f} us, textbook {tb50*1e6:.1f} us per step")
        r = 4.8e-3 / f50
        row("50x50 float 1 thread: fused vs paper's 4.8 ms", f"{r:.0f}x", ">= 1500x", r >= 1500)
    # the flat-block pass against the first pass's row sweep; the other fused
    # variants: the paper's own model (paper stretch, bit-trick 1/l, exact
    # arithmetic) and the single-pass kernel (approx_step.hpp) with Newton-
    # refined (approximate) or unrefined (estimate) hardware 1/sqrt, 1/x
    rs50 = t("BM_FusedRowSweep<float>/50/1")
    if rs50 and f50:
        row("50x50 float 1 thread: flat-block vs first pass's row sweep", f"{rs50/f50:.2f}x", "-", None,
            f"row sweep {rs50*1e6:.1f} us")
    variants = (("paper's model, exact arithmetic (paper stretch, bit-trick 1/l)", "BM_FusedPaperModel<float>"),
                ("single pass, approximate arithmetic, stable stretch", "BM_FusedApprox<float>"),
                ("single pass, approximate arithmetic, paper stretch", "BM_FusedApproxPaper<float>"),
                ("single pass, estimate arithmetic, stable stretch", "BM_FusedEstimate<float>"),
                ("single pass, estimate arithmetic, paper stretch", "BM_FusedEstimatePaper<float>"))
    tb50m = t("BM_Textbook/50", table=med)
    for what, name in variants:
        tv, tvm = t(f"{name}/50/1"), t(f"{name}/50/1", table=med)
        if tv and tb50:
            r = tb50 / tv
            mnote = f"; median repetitions: {tb50m / tvm:.1f}x" if medians else ""
            row(f"50x50 float 1 thread: fused {what} vs textbook", f"{r:.1f}x", ">= 14x", r >= 14,
                f"{tv*1e6:.2f} us per step{mnote}")
            r = 4.8e-3 / tv
            mnote = f"median repetition: {4.8e-3 / tvm:.0f}x" if medians else ""
            row(f"50x50 float 1 thread: fused {what} vs paper's 4.8 ms", f"{r:.0f}x", ">= 1500x", r >= 1500, mnote)
    # like for like with the paper's 4.8 ms, which was one pass computing the
    # forces, the update, the vertex normals and colours: the single pass plus
    # kernels::FastShade (normals and diffuse colours, float)
    sh50 = t("BM_Shade<float>/50/1")
    for what, name in (("approximate", "BM_FusedApproxPaperShaded<float>"), ("estimate", "BM_FusedEstimatePaperShaded<float>")):
        tv, tvm = t(f"{name}/50/1"), t(f"{name}/50/1", table=med)
        if tv:
            mnote = f"; median repetition: {4.8e-3 / tvm:.0f}x" if medians else ""
            snote = f"; normals and colours alone {sh50*1e6:.2f} us" if sh50 else ""
            row(f"50x50 float 1 thread: the paper's whole per-node pass (single pass, {what} arithmetic, paper "
                "stretch, then normals and colours) vs paper's 4.8 ms", f"{4.8e-3 / tv:.0f}x", "reported", None,
                f"{tv*1e6:.2f} us per step{snote}{mnote}; the 4.8 ms included normals and colours, the rows above do not")
    for n in (50, 1024):
        e1 = t(f"BM_Fused<float>/{n}/1/0")
        for what, name in (("approximate", "BM_FusedApprox<float>"), ("estimate", "BM_FusedEstimate<float>")):
            a1 = t(f"{name}/{n}/1")
            if a1 and e1:
                row(f"{n}^2 fused float, stable stretch: speed gain of the single pass, {what} arithmetic",
                    f"{e1/a1:.2f}x", "reported", None, "against the exact flat-block / row-sweep pass")
    stream2 = find("BM_StreamTriad/2")
    # Past the cache or not is measured, not assumed (a VM's reported cache sizes need not be what a
    # core reaches): the triad over the state's bytes runs at the 3 x 256 MiB triad's rate (within
    # 15 %) only when that working set streams from memory too.
    for n in (1024, 2048, 4096):
        state_bytes = 2 * 3 * n * n * 4  # float [x; v] of the full model
        base_name = f"BM_StreamTriadSized/{n}/2"
        sized = find(base_name)
        base = sized or stream2
        base_label = "same-size triad" if sized else "3 x 256 MiB triad"
        past = bool(sized and stream2 and sized["bytes_per_second"] <= 1.15 * stream2["bytes_per_second"])
        if sized and stream2:
            where = (f"state {state_bytes / 2**20:.0f} MiB; its triad runs at "
                     f"{sized['bytes_per_second'] / stream2['bytes_per_second']:.2f}x the 3 x 256 MiB triad: "
                     + ("memory-bound, a bandwidth test" if past else "cache-resident, not a bandwidth test"))
        else:
            where = f"state {state_bytes / 2**20:.0f} MiB; no same-size triad in this run"
        for what, name in (("exact", "BM_Fused<float>/{n}/2/0"), ("single pass, approximate", "BM_FusedApprox<float>/{n}/2"),
                           ("single pass, approximate, paper stretch", "BM_FusedApproxPaper<float>/{n}/2"),
                           ("single pass, estimate, paper stretch", "BM_FusedEstimatePaper<float>/{n}/2")):
            b = find(name.format(n=n))
            if b and base:
                frac = b["bytes_per_second"] / base["bytes_per_second"]
                bm = find(name.format(n=n), med)
                sm = find(base_name, med) or find("BM_StreamTriad/2", med)
                mnote = (f"; median repetitions: {100 * bm['bytes_per_second'] / sm['bytes_per_second']:.0f}%"
                         if medians and bm and sm else "")
                # the triad counts 3 arrays as STREAM does; the bus also carries the
                # write-allocate read of a[], which the in-place step does not need
                row(f"{n}^2 float 2 threads, {what}: state traffic / {base_label}", f"{100*frac:.0f}%",
                    ">= 80%" if past else "reported", (frac >= 0.8) if past else None,
                    f"{b['bytes_per_second']/1e9:.2f} vs {base['bytes_per_second']/1e9:.2f} GB/s (wall time); "
                    f"{where}{mnote}")
        b = find(f"BM_Fused<float>/{n}/2/0")
        b1 = find(f"BM_Fused<float>/{n}/1/0")
        stream1 = find("BM_StreamTriad/1")
        if b1 and stream1:
            cpu_bps = b1["bytes_per_second"] * b1["real_time"] / b1["cpu_time"]
            row(f"{n}^2 float 1 thread: state traffic (CPU time) / 1-thread triad (wall)", f"{100*cpu_bps/stream1['bytes_per_second']:.0f}%",
                "-", None, f"{cpu_bps/1e9:.2f} GB/s per CPU second")
        if b1 and b:
            row(f"{n}^2 float: 2 threads vs 1 thread (wall)", f"{b1['real_time']/b['real_time']:.2f}x", "-", None)
    for n in (50, 1024):
        rhs, fp = t(f"BM_GenericRhs<float>/{n}/0"), t(f"BM_ForcePass<float>/{n}/0/0")
        if rhs and fp:
            row(f"{n}^2 float: generic RHS (accel) / fused force pass", f"{rhs/fp:.2f}x", "<= 1.3x", rhs / fp <= 1.3)
        d, f = t(f"BM_Fused<double>/{n}/1/0"), t(f"BM_Fused<float>/{n}/1/0")
        if d and f:
            row(f"{n}^2 fused 1 thread: double / float", f"{d/f:.2f}x", "<= 2.2x", d / f <= 2.2)
        ex, fa = t(f"BM_Fused<float>/{n}/1/0"), t(f"BM_Fused<float>/{n}/1/1")
        if ex and fa:
            row(f"{n}^2 fused float: speed gain of fast 1/l", f"{ex/fa:.2f}x", "reported", None)
        ec, nc = t(f"BM_ForcePass<float>/{n}/0/0"), t(f"BM_ForcePass<float>/{n}/0/1")
        if ec and nc:
            row(f"{n}^2 float force pass: node-centric / edge-centric", f"{nc/ec:.2f}x", "keep faster", None,
                "edge-centric kept" if nc >= ec else "node-centric faster!")
        for what, name in (("exact", f"BM_Fused<float>/{n}/1/0"), ("single pass, approximate", f"BM_FusedApprox<float>/{n}/1"),
                           ("single pass, estimate, paper stretch", f"BM_FusedEstimatePaper<float>/{n}/1")):
            b = find(name)
            if b:
                cyc = b["cpu_time"] * {"ns": 1, "us": 1e3, "ms": 1e6}[b["time_unit"]] / b["springs"] * float(
                    data["context"].get("tsc_ghz", "nan"))
                row(f"{n}^2 fused float 1 thread, {what}: cycles per spring", f"{cyc:.2f}", "~1 (issue)", None,
                    "TSC cycles from CPU time")
    # issue 14: each new model's straightforward scalar row against its fast
    # SIMD path in the same run, >= 8x at 50^2 and 1024^2. One thread: CPU
    # times (the SIMD alone); the fast path as it runs at 1024^2 (threads for
    # large grids, here 2): wall times of both rows. Rows are named
    # (clear benchmark, fast benchmark, fast 2-thread benchmark) per model.
    models = (("wave equation, 9-point, flat depth", "BM_WaveEquation<{p}>/{n}/0/0/1", "BM_WaveEquation<{p}>/{n}/1/0/1",
               "BM_WaveEquation<{p}>/{n}/1/0/2"),
              ("wave equation, 9-point, over a bar", "BM_WaveEquation<{p}>/{n}/0/1/1", "BM_WaveEquation<{p}>/{n}/1/1/1",
               "BM_WaveEquation<{p}>/{n}/1/1/2"),
              ("iWave kernel, P = 6", "BM_Iwave<{p}>/{n}/0/1", "BM_Iwave<{p}>/{n}/1/1", "BM_Iwave<{p}>/{n}/1/2"),
              ("shallow water rhs", "BM_SweRhs<{p}>/{n}/0/1", "BM_SweRhs<{p}>/{n}/1/1", "BM_SweRhs<{p}>/{n}/1/2"))
    for n in (50, 1024):
        for what, clear, fast, fast2 in models:
            for prec in ("float", "double"):
                names = [x.format(p=prec, n=n) for x in (clear, fast, fast2)]
                tc, tf = t(names[0]), t(names[1])
                if tc and tf:
                    r = tc / tf
                    tcm, tfm = t(names[0], table=med), t(names[1], table=med)
                    mnote = f"; median repetitions: {tcm / tfm:.1f}x" if medians and tcm and tfm else ""
                    row(f"{n}^2 {prec} {what}: clear / fast, 1 thread", f"{r:.1f}x", ">= 8x", r >= 8,
                        f"clear {tc*1e6:.1f} us, fast {tf*1e6:.1f} us (CPU time){mnote}")
                wc, wf = t(names[0], wall=True), t(names[2], wall=True)
                if n >= 1024 and wc and wf:
                    r = wc / wf
                    tcm, tfm = t(names[0], True, med), t(names[2], True, med)
                    mnote = f"; median repetitions: {tcm / tfm:.1f}x" if medians and tcm and tfm else ""
                    row(f"{n}^2 {prec} {what}: clear (1 thread) / fast (2 threads)", f"{r:.1f}x", ">= 8x", r >= 8,
                        f"clear {wc*1e3:.2f} ms, fast {wf*1e3:.2f} ms (wall time){mnote}")
    e = find("BM_FastInvSqrtError")
    if e:
        row("fast 1/l error, stable stretch: max abs dz after 100 steps", f"{e['height_err_stable']:.2e}", "reported",
            None, f"max abs z {e['height_max']:.2f}; 50x50 float vs exact 1/l")
        row("fast 1/l error, paper stretch: max abs dz after 100 steps", f"{e['height_err_paper']:.2e}", "reported",
            None, "hidden pre-tension changes the waves")
        row("hidden pre-tension at rest (paper stretch), side / diagonal", f"{e['rest_tension_side_float']:.2e} / "
            f"{e['rest_tension_diag_float']:.2e}", "reported", None, "c (1 - D il), units of force")
        for what, key in (("approximate arithmetic, stable stretch", "approx_stable"),
                          ("approximate arithmetic, paper stretch", "approx_paper"),
                          ("estimate arithmetic, stable stretch", "estimate_stable"),
                          ("estimate arithmetic, paper stretch", "estimate_paper")):
            if f"height_err_{key}" in e:
                row(f"single pass, {what}: max abs dz after 100 steps", f"{e['height_err_' + key]:.2e}", "reported",
                    None, "50x50 float vs the exact pass, same model")
        if "rest_tension_side_estimate" in e:
            row("hidden pre-tension at rest, estimate arithmetic (paper stretch), side / diagonal",
                f"{e['rest_tension_side_estimate']:.2e} / {e['rest_tension_diag_estimate']:.2e}", "reported", None,
                "c (1 - D rsqrt14(D^2)), units of force")
    tri = [find(f"BM_StreamTriad/{k}") for k in (1, 2)]
    fl = [find(f"BM_InCacheMulAdd<{p}>") for p in ("float", "double")]
    ctx = data["context"]
    out = [f"Run: {ctx.get('date', '?')} on {ctx.get('host_name', '?')}, {ctx.get('num_cpus', '?')} CPUs, "
           f"TSC {float(ctx.get('tsc_ghz', 'nan')):.3f} GHz, load average {ctx.get('load_avg', '?')}; "
           + (f"fastest of {reps} randomly interleaved repetitions" if medians else "one repetition"), "",
           "Every stepping row: the paper's Table 1 parameters (h 1, m 4, c 7, gamma 0.05, s 1), fixed edges, a "
           "central velocity kick, symplectic Euler at dt 0.4; fused = one pass per step, float unless stated; "
           "exact 1/l unless 'fast 1/l' or the paper's model; the references are the textbook code (double, same "
           "step), the paper's 4.8 ms (Pentium II, 50 x 50) and this run's stream triad.", ""]
    if all(tri) and all(fl):
        out.append(f"Machine limits (same run): stream triad {tri[0]['bytes_per_second']/1e9:.1f} GB/s (1 thread), "
                   f"{tri[1]['bytes_per_second']/1e9:.1f} GB/s (2 threads); in-cache vector mul+add "
                   f"{fl[0]['flops_per_second']/1e9:.1f} GFLOP/s float, {fl[1]['flops_per_second']/1e9:.1f} double "
                   "(wall time).")
        out.append("")
    out.append("| quantity | measured | target | status | note |")
    out.append("|---|---|---|---|---|")
    for r in rows:
        out.append("| " + " | ".join(r) + " |")
    text = "\n".join(out) + "\n"
    print(text)
    if len(sys.argv) > 2:
        open(sys.argv[2], "w").write(text)


if __name__ == "__main__":
    main()
