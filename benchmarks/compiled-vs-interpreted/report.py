#!/usr/bin/env python3
# Turns cvi_bench's results.json into report.md: tables (medians, p95, exponent fits, ratios)
# and inline SVG log-log plots. Standard library only.
import json
import math
import sys


def pct(xs, p):
    xs = sorted(x for x in xs if x is not None)
    if not xs:
        return float("nan")
    k = (len(xs) - 1) * p / 100.0
    lo, hi = math.floor(k), math.ceil(k)
    return xs[lo] + (xs[hi] - xs[lo]) * (k - lo)


def med(xs):
    return pct(xs, 50)


def median_at(rows, n, key):
    """Median of rows[*][key] over the rows of the house size n."""
    return med([x.get(key) for x in rows if x["rooms"] == n])


def fit_exponent(ns, ts):
    pts = [(math.log(n), math.log(t)) for n, t in zip(ns, ts) if t and t > 0]
    if len(pts) < 2:
        return float("nan")
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx if sxx else float("nan")


def f(x, d=1):
    return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else ("%.*f" % (d, x))


def svg_loglog(title, series, xlabel, ylabel, w=560, h=340):
    """series: [(name, colour, [(x, y), ...])]"""
    pts = [p for _, _, s in series for p in s if p[1] and p[1] > 0]
    if not pts:
        return ""
    x0, x1 = math.log10(min(p[0] for p in pts)), math.log10(max(p[0] for p in pts))
    y0, y1 = math.floor(math.log10(min(p[1] for p in pts))), math.ceil(math.log10(max(p[1] for p in pts)))
    if x1 == x0:
        x1 += 1
    if y1 == y0:
        y1 += 1
    L, R, T, B = 70, 150, 30, 45

    def X(x):
        return L + (math.log10(x) - x0) / (x1 - x0) * (w - L - R)

    def Y(y):
        return h - B - (math.log10(y) - y0) / (y1 - y0) * (h - T - B)

    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="11">' % (w, h),
           '<text x="%d" y="18" font-size="13">%s</text>' % (L, title)]
    for e in range(int(y0), int(y1) + 1):
        y = Y(10 ** e)
        out.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#ddd"/>' % (L, y, w - R, y))
        out.append('<text x="%d" y="%.1f" text-anchor="end">1e%d</text>' % (L - 5, y + 4, e))
    for e in range(int(math.floor(x0)), int(math.ceil(x1)) + 1):
        if x0 - 1e-9 <= e <= x1 + 1e-9:
            x = X(10 ** e)
            out.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="#ddd"/>' % (x, T, x, h - B))
            out.append('<text x="%.1f" y="%d" text-anchor="middle">1e%d</text>' % (x, h - B + 15, e))
    out.append('<text x="%d" y="%d" text-anchor="middle">%s</text>' % ((L + w - R) / 2, h - 8, xlabel))
    out.append('<text x="14" y="%d" transform="rotate(-90 14 %d)" text-anchor="middle">%s</text>' % (h / 2, h / 2, ylabel))
    for i, (name, colour, s) in enumerate(series):
        s = [p for p in s if p[1] and p[1] > 0]
        if not s:
            continue
        out.append('<polyline fill="none" stroke="%s" stroke-width="2" points="%s"/>' %
                   (colour, " ".join("%.1f,%.1f" % (X(x), Y(y)) for x, y in s)))
        for x, y in s:
            out.append('<circle cx="%.1f" cy="%.1f" r="3" fill="%s"/>' % (X(x), Y(y), colour))
        out.append('<rect x="%d" y="%d" width="12" height="3" fill="%s"/>' % (w - R + 10, T + 14 * i + 4, colour))
        out.append('<text x="%d" y="%d">%s</text>' % (w - R + 26, T + 14 * i + 9, name))
    out.append("</svg>")
    return "\n".join(out)


def main():
    src, dst = sys.argv[1], sys.argv[2]
    command = sys.argv[3] if len(sys.argv) > 3 else ""
    r = json.load(open(src))
    md = ["# Compiled vs interpreted plans — results", ""]
    if command:
        md += ["Reproduced with:", "", "```", command, "```", ""]

    # (a) per attempt
    att = [a for a in r["attempts"] if not a.get("cold")]
    rooms = sorted({a["rooms"] for a in att})
    md += ["## (a) Per attempt on the paper's scenarios", "",
           "%d scenarios of the paper recipe (seed 1), the offline model's C++ plan and Python program for each, "
           "run alternately in one process. C++ = compile (warm PCH, -O0) + ORC link + run in a zygote worker; "
           "Python = fork from the zygote + exec /usr/bin/python3 + imports (networkx) + exec + run. Wall-clock ms. "
           "The first C++ compile of the process (PCH load) is excluded here and shown under (c)." % len(att), "",
           "| rooms | n | C++ median | C++ p95 | Python median | Python p95 | Python / C++ (median) | C++ compile | C++ link+run | Python start-up+imports | Python run |",
           "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for n in rooms + ["all"]:
        rows = [a for a in att if n == "all" or a["rooms"] == n]
        c = [a.get("cpp_total_ms") for a in rows]
        p = [a.get("py_total_ms") for a in rows]
        md.append("| %s | %d | %s | %s | %s | %s | **%s×** | %s | %s | %s | %s |" % (
            n, len(rows), f(med(c)), f(pct(c, 95)), f(med(p)), f(pct(p, 95)), f(med(p) / med(c), 2),
            f(med([a.get("cpp_compile_ms") for a in rows])),
            f(med([(a.get("cpp_total_ms") or 0) - (a.get("cpp_compile_ms") or 0) for a in rows])),
            f(med([a.get("py_startup_ms") for a in rows])), f(med([a.get("py_run_ms") for a in rows]))))
    agree = sum(1 for a in att if a.get("cpp_ok") and a.get("py_ok") and
                ((a.get("cpp_cost") is None and a.get("py_cost") is None) or
                 (a.get("cpp_cost") is not None and a.get("py_cost") is not None and
                  abs(a["cpp_cost"] - a["py_cost"]) <= 1e-9 * max(1, abs(a["cpp_cost"])))))
    md += ["", "Both ok with the same cost (or both infeasible): %d / %d." % (agree, len(att)), ""]
    series = [("C++ median", "#1f77b4", [(n, med([a.get("cpp_total_ms") for a in att if a["rooms"] == n])) for n in rooms]),
              ("Python median", "#d62728", [(n, med([a.get("py_total_ms") for a in att if a["rooms"] == n])) for n in rooms])]
    md += [svg_loglog("Per attempt: wall ms vs rooms", series, "rooms", "ms"), ""]

    # (c) warm vs cold
    warm = r.get("warm_python", {})
    cold_cpp = [a for a in r["attempts"] if a.get("cold")]
    md += ["## (c) Cold and warm", "",
           "| mode | per attempt, median ms | p95 ms | note |", "|---|---:|---:|---|"]
    md.append("| C++ cold (first attempt of a process) | %s | – | Zygote::start %s ms + Compiler::create %s ms happen once before it |" % (
        f(cold_cpp[0].get("cpp_total_ms")) if cold_cpp else "–", f(r.get("zygote_start_ms")), f(r.get("compiler_create_ms"))))
    md.append("| C++ warm (zygote + cached PCH) | %s | %s | compile + link + sandboxed run |" % (
        f(med([a.get("cpp_total_ms") for a in att])), f(pct([a.get("cpp_total_ms") for a in att], 95))))
    md.append("| Python cold (sandboxed, fresh interpreter) | %s | %s | fork + exec + import networkx every attempt |" % (
        f(med([a.get("py_total_ms") for a in att])), f(pct([a.get("py_total_ms") for a in att], 95))))
    if warm:
        wt = warm["attempt_ms"][1:]
        md.append("| Python warm (one long-lived interpreter, not sandboxed) | %s | %s | import networkx paid once: %s ms |" % (
            f(med(wt), 2), f(pct(wt, 95), 2), f(warm.get("import_ms"))))
    md.append("")

    # (b) scale
    sc = r.get("scale", [])
    sizes = sorted({s["rooms"] for s in sc})
    base_c, base_p = r.get("cpp_baseline_rss_kb", 0), r.get("py_baseline_rss_kb", 0)

    def agg(n, key):
        return median_at(sc, n, key)

    md += ["## (b) Scale: the same plan logic on generated houses", "",
           "Grid-like floor (⌈√n⌉ wide, a door east and south) plus n/10 random doors between nearby rooms, weights "
           "uniform in [1, 10), ~1%% of rooms avoided and ~1%% of eastward moves forbidden, start R0, goal R(n-1); "
           "the house is generated *inside* the plan from a seed (splitmix64, identical draws in both languages, so both "
           "build the same house and find the same cost). C++: nsp::Graph + nsp::solve; Python: nx.Graph, constrained "
           "DiGraph, nx.dijkstra_path. Times are measured by the plans themselves (build = create_graph, solve = "
           "solve_problem), medians of the repetitions; peak memory is the worker's max RSS (rusage), also shown above "
           "the baseline of the same plan on a 2-room house (C++ %d MiB: the zygote image with LLVM; Python %d MiB: "
           "interpreter + networkx)." % (base_c // 1024, base_p // 1024), "",
           "| rooms | C++ -O0 build+solve ms | C++ -O2 build+solve ms | Python build+solve ms | Python / C++-O2 | C++ -O2 RSS MiB (above base) | Python RSS MiB (above base) | mem ratio (above base) | costs agree |",
           "|---:|---:|---:|---:|---:|---:|---:|---:|:---:|"]
    tot = {}
    for n in sizes:
        c0 = agg(n, "o0_build_ms") + agg(n, "o0_solve_ms")
        c2 = agg(n, "o2_build_ms") + agg(n, "o2_solve_ms")
        p = agg(n, "py_build_ms") + agg(n, "py_solve_ms")
        tot[n] = (c0, c2, p)
        rc, rp = agg(n, "o2_rss_kb"), agg(n, "py_rss_kb")
        ok = all(s.get("o2_cost") is not None and s.get("py_cost") is not None and
                 abs(s["o2_cost"] - s["py_cost"]) <= 1e-9 * s["py_cost"] for s in sc if s["rooms"] == n)
        md.append("| %d | %s | %s | %s | **%s×** | %s (%s) | %s (%s) | %s | %s |" % (
            n, f(c0), f(c2), f(p), f(p / c2, 1), f(rc / 1024), f((rc - base_c) / 1024), f(rp / 1024),
            f((rp - base_p) / 1024), f((rc - base_c) / max(1, rp - base_p), 2), "yes" if ok else "NO"))
    ex = [fit_exponent(sizes, [tot[n][i] for n in sizes]) for i in range(3)]
    exm = [fit_exponent(sizes, [agg(n, k) - b for n in sizes]) for k, b in (("o2_rss_kb", base_c), ("py_rss_kb", base_p))]
    md += ["", "Growth (least-squares slope of log time vs log rooms): C++ -O0 n^%s, C++ -O2 n^%s, Python n^%s; "
           "memory above baseline: C++ n^%s, Python n^%s." % (f(ex[0], 2), f(ex[1], 2), f(ex[2], 2), f(exm[0], 2), f(exm[1], 2)), ""]
    md += ["Split by stage (medians, ms):", "", "| rooms | C++-O2 build | C++-O2 solve | Python build | Python solve |", "|---:|---:|---:|---:|---:|"]
    for n in sizes:
        md.append("| %d | %s | %s | %s | %s |" % (n, f(agg(n, "o2_build_ms")), f(agg(n, "o2_solve_ms")), f(agg(n, "py_build_ms")), f(agg(n, "py_solve_ms"))))
    md += ["", svg_loglog("Scale: plan run time (build + solve) vs rooms",
                          [("C++ -O0", "#9ecae1", [(n, tot[n][0]) for n in sizes]),
                           ("C++ -O2", "#1f77b4", [(n, tot[n][1]) for n in sizes]),
                           ("Python+NetworkX", "#d62728", [(n, tot[n][2]) for n in sizes])], "rooms", "ms"), "",
           svg_loglog("Scale: peak RSS above baseline vs rooms",
                      [("C++ -O2", "#1f77b4", [(n, (agg(n, "o2_rss_kb") - base_c) / 1024) for n in sizes]),
                       ("Python+NetworkX", "#d62728", [(n, (agg(n, "py_rss_kb") - base_p) / 1024) for n in sizes])], "rooms", "MiB"), ""]
    md += ["### -O0 vs -O2: when does optimisation pay for its compile time?", "",
           "| rooms | compile -O0 ms | compile -O2 ms | extra compile | run saved by -O2 | -O2 pays off |", "|---:|---:|---:|---:|---:|:---:|"]
    for n in sizes:
        k0, k2 = agg(n, "o0_compile_ms"), agg(n, "o2_compile_ms")
        saved = tot[n][0] - tot[n][1]
        md.append("| %d | %s | %s | %s | %s | %s |" % (n, f(k0), f(k2), f(k2 - k0), f(saved), "yes" if saved > k2 - k0 else "no"))
    md.append("")

    # (b') tours at scale
    tr = r.get("tour_scale", [])
    tsizes = sorted({t["rooms"] for t in tr})
    if tsizes:
        def tagg(n, key):
            return median_at(tr, n, key)

        md += ["### Tours at scale (heuristic: exact is out of reach)", "",
               "The same houses, task: a closed walk from R0 through every room (rooms may repeat; no constraints). "
               "C++: `nsp::tour` (metric closure, nearest neighbour + 2-opt + Or-opt, then branch-and-bound improving it) "
               "with an explicit 200 ms improvement budget — an anytime heuristic, so its time is that setting plus the "
               "closure. Python: `nx.approximation.traveling_salesman_problem(..., method=greedy_tsp)` (all-pairs "
               "Dijkstra, complete graph, greedy), run to completion. Both walks are real (hop by hop); cost = sum of "
               "door weights. Medians of the repetitions. Larger sizes are left out: both need the all-pairs closure "
               "(n² entries: 10⁸ at 10⁴ rooms, beyond the memory limits for NetworkX's dict-of-dicts).", "",
               "| rooms | C++ build+solve ms | Python build+solve ms | Python / C++ time | C++ tour cost | Python tour cost | Python cost / C++ cost | C++ RSS MiB | Python RSS MiB | both ok |",
               "|---:|---:|---:|---:|---:|---:|---:|---:|---:|:---:|"]
        for n in tsizes:
            c = tagg(n, "o0_build_ms") + tagg(n, "o0_solve_ms")
            p = tagg(n, "py_build_ms") + tagg(n, "py_solve_ms")
            ok = all(t.get("o0_ok") and t.get("py_ok") for t in tr if t["rooms"] == n)
            md.append("| %d | %s | %s | %s× | %s | %s | %s | %s | %s | %s |" % (
                n, f(c), f(p), f(p / c, 2), f(tagg(n, "o0_cost"), 1), f(tagg(n, "py_cost"), 1),
                f(tagg(n, "py_cost") / tagg(n, "o0_cost"), 3), f(tagg(n, "o0_rss_kb") / 1024),
                f(tagg(n, "py_rss_kb") / 1024), "yes" if ok else "NO"))
        md.append("")
    open(dst, "w").write("\n".join(md) + "\n")


if __name__ == "__main__":
    main()
