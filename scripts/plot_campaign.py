#!/usr/bin/python3
"""Plots of a reliability campaign (apps/campaign).

usage: /usr/bin/python3 scripts/plot_campaign.py CAMPAIGN_DIR [CAMPAIGN_DIR...] --out FIGURE_BASENAME

Reads CAMPAIGN_DIR/trials.csv of each campaign and writes FIGURE_BASENAME.png
and .svg: (left) the success rate per fault class and noise level with the
number of trials on each bar; (right) every trial's tracking error as a fraction
of its success bound (1 = the bound), by task, failures marked — drops are drawn
at the top.
Needs Debian's python3-matplotlib.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FAULTS = ["none", "stale", "impulse", "mass", "stuck"]
TASKS = ["translate", "rotate", "waypoints"]


def main(argv):
    if "--out" not in argv or len(argv) < 4:
        sys.stderr.write(__doc__)
        return 2
    k = argv.index("--out")
    dirs, out = argv[1:k], argv[k + 1]
    rows = []
    for d in dirs:
        with open(d + "/trials.csv") as f:
            rows += list(csv.DictReader(f))
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.5))
    levels = sorted({r["noise"] for r in rows})
    width = 0.8 / max(1, len(levels))
    for i, lv in enumerate(levels):
        xs, ys, ns = [], [], []
        for j, fault in enumerate(FAULTS):
            sel = [r for r in rows if r["fault"] == fault and r["noise"] == lv]
            if not sel:
                continue
            xs.append(j + (i - (len(levels) - 1) / 2) * width)
            ys.append(100.0 * sum(r["success"] == "1" for r in sel) / len(sel))
            ns.append(len(sel))
        bars = ax1.bar(xs, ys, width, label="noise %sx" % lv)
        for b, n in zip(bars, ns):
            ax1.text(b.get_x() + b.get_width() / 2, b.get_height() + 1, str(n), ha="center", fontsize=7)
    ax1.set_xticks(range(len(FAULTS)))
    ax1.set_xticklabels(FAULTS)
    ax1.set_ylim(0, 110)
    ax1.set_ylabel("success [%] (number of trials above the bar)")
    ax1.set_title("success by fault and noise level")
    ax1.axhline(95, color="grey", lw=0.5, ls="--")
    ax1.axhline(85, color="grey", lw=0.5, ls=":")
    ax1.legend(fontsize=8, loc="lower left")

    for j, task in enumerate(TASKS):
        for r in rows:
            if r["task"] != task:
                continue
            ok = r["success"] == "1"
            try:
                ratio = float(r["metric"]) / float(r["bound"]) if float(r["bound"]) > 0 else 5.0
            except ValueError:
                ratio = 5.0
            if r["dropped"] == "1" or r["reason"].startswith("crash") or r["reason"].startswith("grasp"):
                ratio = 5.0
            x = j + ((int(r["trial"]) * 0.618034) % 1.0) * 0.6 - 0.3
            ax2.scatter([x], [min(ratio, 5.0)], s=10, color="tab:blue" if ok else "tab:red",
                        marker="o" if ok else "x")
    ax2.axhline(1.0, color="grey", lw=0.8, ls="--")
    ax2.set_yscale("log")
    ax2.set_ylim(0.01, 6)
    ax2.set_xticks(range(len(TASKS)))
    ax2.set_xticklabels(TASKS)
    ax2.set_ylabel("tracking RMS / success bound (5 = dropped)")
    ax2.set_title("every trial (red x: failed)")
    fig.tight_layout()
    fig.savefig(out + ".png", dpi=110)
    fig.savefig(out + ".svg")
    print("wrote %s.png and %s.svg" % (out, out))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
