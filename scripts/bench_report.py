#!/usr/bin/python3
"""Tables and a plot from the benchmark programs' JSON output.

usage: /usr/bin/python3 scripts/bench_report.py DIR [--figure PNG]

DIR holds bench_*.json written with --benchmark_out (scripts/run_benchmarks.sh
does that). Prints, as Markdown: the per-template families (ns per call,
compile-time and run-time sized, double and float), inhand beside KDL with the
ratios, the step() latency distribution with its headroom against a 1 ms loop,
the scaling with fingers and joints, and the heap allocations in the measured
loops. Writes the cost-versus-fingers/joints plot to DIR/scaling.png (and .svg),
or to --figure. Times are medians over the repetitions when there are some.
"""
import glob
import json
import os
import sys

UNIT = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def load(directory):
    rows, context = {}, None
    for path in sorted(glob.glob(os.path.join(directory, "bench_*.json"))):
        with open(path) as f:
            data = json.load(f)
        context = context or data.get("context")
        for b in data["benchmarks"]:
            name = b.get("run_name", b["name"])
            if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
                continue
            if b.get("error_occurred"):
                rows[name] = {"error": b.get("error_message", "error")}
                continue
            entry = dict(b)
            entry["ns"] = b["real_time"] * UNIT[b.get("time_unit", "ns")]
            # a median aggregate overrides the single runs
            if b.get("run_type") == "aggregate" or name not in rows:
                rows[name] = entry
    return rows, context


def fmt(ns):
    if ns is None:
        return "—"
    return "%.0f" % ns if ns >= 100 else "%.1f" % ns


def get(rows, name):
    r = rows.get(name)
    return None if r is None or "error" in r else r


def families(rows):
    keys = {}
    for name in rows:
        parts = name.split("/")
        if len(parts) != 4 or parts[0] in ("KDL", "StepLatency") or parts[1].startswith("gen_"):
            continue
        keys.setdefault((parts[0], parts[1]), {})[(parts[2], parts[3])] = name
    out = ["| family | case | double fixed [ns] | double run-time [ns] | float fixed [ns] | float run-time [ns] |",
           "|---|---|---|---|---|---|"]
    for (family, case) in sorted(keys, key=lambda k: (ORDER.index(k[0]) if k[0] in ORDER else 99, k[1])):
        cells = []
        for col in (("double", "fixed"), ("double", "runtime"), ("float", "fixed"), ("float", "runtime")):
            r = get(rows, keys[(family, case)].get(col, ""))
            cells.append(fmt(r["ns"]) if r else "—")
        out.append("| %s | %s | %s |" % (family, case, " | ".join(cells)))
    return "\n".join(out)


ORDER = ["FK", "ContactJacobians", "KinematicsCycle", "WDLS", "HandIK", "HandIK_svd", "PoseError", "FingerMotion",
         "ForcePlanner", "Composite", "StateMonitor", "Trajectory", "Step"]


def kdl(rows):
    out = ["| row | inhand [ns] | KDL tree [ns] | KDL chains [ns] | KDL tree / inhand | KDL chains / inhand |",
           "|---|---|---|---|---|---|"]
    for row, label in (("fk", "forward kinematics (5 contact frames)"),
                       ("jacobians", "FK + 5 contact Jacobians"),
                       ("wdls", "FK + Jacobians + WDLS (TreeIkSolverVel_wdls)"),
                       ("pipeline", "paper's cycle: tree FK + tree Jacobians + tree WDLS")):
        a = get(rows, "KDL/%s/inhand/shadow_5" % row)
        t = get(rows, "KDL/%s/kdl_tree/shadow_5" % row)
        c = get(rows, "KDL/%s/kdl_chain/shadow_5" % row)
        ratio = lambda x: "%.1f×" % (x["ns"] / a["ns"]) if (x and a) else "—"  # noqa: E731
        out.append("| %s | %s | %s | %s | %s | %s |" % (label, fmt(a and a["ns"]), fmt(t and t["ns"]),
                                                         fmt(c and c["ns"]), ratio(t), ratio(c)))
    s = get(rows, "KDL/pipeline/inhand_step/shadow_5")
    t = get(rows, "KDL/pipeline/kdl_tree/shadow_5")
    if s and t:
        out.append("| inhand's whole `step()` (planner, control law, IK with joint-limit weights, monitor) "
                   "against KDL's cycle | %s | %s | — | %.1f× | — |" % (fmt(s["ns"]), fmt(t["ns"]), t["ns"] / s["ns"]))
    errors = [n for n in rows if n.startswith("KDL/") and "error" in rows[n]]
    for n in errors:
        out.append("\n**%s failed: %s**" % (n, rows[n]["error"]))
    return "\n".join(out)


def latency(rows):
    r = get(rows, "StepLatency/shadow_5/double/fixed/iterations:1") or get(rows, "StepLatency/shadow_5/double/fixed")
    if not r:
        return "(no latency run)"
    out = ["| calls | p50 [ns] | p99 [ns] | p99.9 [ns] | max [ns] | clock [ns] | headroom p50 | headroom p99.9 | headroom max |",
           "|---|---|---|---|---|---|---|---|---|"]
    out.append("| %d | %s | %s | %s | %s | %s | %.0f× | %.0f× | %.1f× |" % (
        r["calls"], fmt(r["p50_ns"]), fmt(r["p99_ns"]), fmt(r["p999_ns"]), fmt(r["max_ns"]), fmt(r["clock_ns"]),
        r["headroom_p50"], r["headroom_p999"], r["headroom_max"]))
    return "\n".join(out)


def scaling_rows(rows):
    data = {}
    for name, r in rows.items():
        parts = name.split("/")
        if len(parts) == 4 and parts[1].startswith("gen_F") and "error" not in r:
            f, j = parts[1][5:].split("_J")
            data[(parts[0], int(f), int(j), parts[3])] = r["ns"]
    return data


def scaling(rows):
    data = scaling_rows(rows)
    out = ["| hand | fingers | joints | FK [ns] | kinematics cycle [ns] | hand IK [ns] | step() fixed [ns] | step() run-time [ns] |",
           "|---|---|---|---|---|---|---|---|"]
    hands = sorted({(f, j) for (_, f, j, _) in data})
    for f, j in hands:
        def pick(family, sizing=None):
            for s in ([sizing] if sizing else ["fixed", "runtime"]):
                if (family, f, j, s) in data:
                    return data[(family, f, j, s)]
            return None
        out.append("| gen_F%d_J%d | %d | %d | %s | %s | %s | %s | %s |" % (
            f, j, f, f * j, fmt(pick("FK")), fmt(pick("KinematicsCycle")), fmt(pick("HandIK")),
            fmt(pick("Step", "fixed")), fmt(pick("Step", "runtime"))))
    return "\n".join(out)


def allocations(rows):
    fixed_bad, runtime = [], []
    counted = 0
    for name, r in rows.items():
        if "allocs_per_iter" not in r:
            continue
        counted += 1
        if r["allocs_per_iter"] > 0:
            (runtime if "/runtime" in name else fixed_bad).append((name, r["allocs_per_iter"]))
    lines = ["%d benchmarks counted heap allocations in their measured loop." % counted]
    lines.append("compile-time-sized with allocations: %s" %
                 (", ".join("%s (%.2f)" % x for x in fixed_bad) if fixed_bad else "none (0 per call everywhere)"))
    lines.append("run-time-sized with allocations: %s" %
                 (", ".join("%s (%.2f)" % x for x in runtime) if runtime else "none (0 per call everywhere)"))
    return "\n".join(lines), not fixed_bad


def plot(rows, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.stderr.write("bench_report.py: matplotlib missing (Debian: python3-matplotlib), no plot\n")
        return
    data = scaling_rows(rows)
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    styles = {"Step": "o-", "HandIK": "s-", "KinematicsCycle": "^-", "FK": "v-"}
    for family, style in styles.items():
        for sizing, alpha in (("fixed", 1.0), ("runtime", 0.5)):
            pts = sorted((f, ns) for (fam, f, j, s), ns in data.items() if fam == family and j == 4 and s == sizing)
            if pts:
                ax[0].plot([4 * p[0] for p in pts], [p[1] / 1e3 for p in pts], style, alpha=alpha,
                           label="%s (%s)" % (family, sizing))
            pts = sorted((j, ns) for (fam, f, j, s), ns in data.items() if fam == family and f == 3 and s == sizing)
            if pts and sizing == "runtime":
                ax[1].plot([3 * p[0] for p in pts], [p[1] / 1e3 for p in pts], style, label=family)
    ax[0].set_title("2-5 fingers of 4 joints (all in contact)")
    ax[1].set_title("3 fingers of 3-6 joints (run-time sized)")
    for a in ax:
        a.set_xlabel("joints in the hand")
        a.set_ylabel("time per call [µs]")
        a.grid(True, alpha=0.3)
        a.set_ylim(bottom=0)
        a.legend(fontsize=7)
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.splitext(path)[0] + "." + ext, dpi=110)
    plt.close(fig)


def main(argv):
    if len(argv) < 2:
        sys.stderr.write(__doc__)
        return 2
    directory = argv[1]
    figure = os.path.join(directory, "scaling.png")
    if "--figure" in argv:
        figure = argv[argv.index("--figure") + 1]
    rows, context = load(directory)
    if not rows:
        sys.stderr.write("bench_report.py: no bench_*.json in %s\n" % directory)
        return 1
    if context:
        caches = ", ".join("L%d %s %dK" % (c["level"], c["type"][0], c["size"] // 1024) for c in context.get("caches", []))
        print("Machine: %d CPUs at %.0f MHz (%s); library build: %s\n" % (
            context.get("num_cpus", 0), context.get("mhz_per_cpu", 0), caches, context.get("library_build_type", "?")))
    print("## Families (ns per call)\n\n" + families(rows) + "\n")
    print("## inhand beside KDL (Shadow hand, 5 contacts, same inputs, results checked equal)\n\n" + kdl(rows) + "\n")
    print("## step() latency (Shadow, 5 contacts, double, consecutive calls)\n\n" + latency(rows) + "\n")
    print("## Scaling with fingers and joints (generated hands)\n\n" + scaling(rows) + "\n")
    text, ok = allocations(rows)
    print("## Heap allocations in the measured loops\n\n" + text + "\n")
    plot(rows, figure)
    print("plot: %s" % figure)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
