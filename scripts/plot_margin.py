#!/usr/bin/python3
"""Success rate against the friction margin, for campaigns side by side.

usage: /usr/bin/python3 scripts/plot_margin.py DIR=LABEL [DIR=LABEL...] [--at-max F] --out FIGURE_BASENAME

Reads DIR/trials.csv of each campaign (apps/campaign). Each trial's
friction margin is mu_s * 6 N / (m g), read from its --friction and --mass:
the fingers' grip of the paper's 1 N (three fingers and the thumb's balancing
3 N) that friction turns into a hold, over the weight. With --at-max F it is
the margin the campaign's holdability check uses, mu_s F r / (m g), with r
the trial's grip_share_ratio (the grasp's shares scaled until the largest is
F newtons; trials without a grasp are left out). Writes
FIGURE_BASENAME.png and .svg: (left) the success rate per margin bin, the
trials in each bin on the bars; (right) each campaign's successes, drops and
tracking failures per object.
Needs Debian's python3-matplotlib.
"""
import csv
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

BINS = [(0, 1.5, "< 1.5"), (1.5, 2, "1.5-2"), (2, 3, "2-3"), (3, 5, "3-5"), (5, float("inf"), ">= 5")]
AT_MAX = [0.0]  # --at-max F (0: the margin at the paper's 1 N)
OBJECTS = ["sphere", "cylinder", "box", "ellipsoid"]


def margin(row):
    mass = float(re.search(r"--mass (\S+)", row["args"]).group(1))
    mu = float(re.search(r"--friction ([^,\s]+),", row["args"]).group(1))
    if AT_MAX[0] > 0:
        return mu * AT_MAX[0] * float(row.get("grip_share_ratio") or 0) / (mass * 9.81)
    return mu * 6.0 / (mass * 9.81)


def main(argv):
    if "--out" not in argv or len(argv) < 4:
        sys.stderr.write(__doc__)
        return 2
    k = argv.index("--out")
    specs, out = argv[1:k], argv[k + 1]
    if "--at-max" in specs:
        j = specs.index("--at-max")
        AT_MAX[0] = float(specs[j + 1])
        specs = specs[:j] + specs[j + 2:]
    campaigns = []
    for spec in specs:
        d, _, label = spec.partition("=")
        with open(d + "/trials.csv") as f:
            rows = list(csv.DictReader(f))
        if AT_MAX[0] > 0:
            rows = [r for r in rows if float(r.get("grip_share_ratio") or 0) > 0]
        campaigns.append((label or d, rows))
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.5))
    width = 0.8 / len(campaigns)
    for i, (label, rows) in enumerate(campaigns):
        xs, ys, ns = [], [], []
        for j, (lo, hi, _) in enumerate(BINS):
            sel = [r for r in rows if lo <= margin(r) < hi]
            xs.append(j + (i - (len(campaigns) - 1) / 2) * width)
            ys.append(100.0 * sum(r["success"] == "1" for r in sel) / len(sel) if sel else 0.0)
            ns.append(len(sel))
        total = sum(r["success"] == "1" for r in rows)
        bars = ax1.bar(xs, ys, width, label="%s: %d/%d" % (label, total, len(rows)))
        for b, n in zip(bars, ns):
            ax1.text(b.get_x() + b.get_width() / 2, b.get_height() + 1, str(n), ha="center", fontsize=7)
    ax1.set_xticks(range(len(BINS)))
    ax1.set_xticklabels([b[2] for b in BINS])
    ax1.set_xlabel("friction margin at 1 N: mu * 6 N / (m g)" if AT_MAX[0] <= 0 else
                   "friction margin at %g N per finger: mu * %g N * shares / (m g)" % (AT_MAX[0], AT_MAX[0]))
    ax1.set_ylabel("success [%] (trials per bin on the bars)")
    ax1.set_ylim(0, 140)
    ax1.set_yticks(range(0, 101, 20))
    ax1.axhline(95, color="grey", lw=0.8, ls="--")
    ax1.legend(fontsize=8, loc="upper left")
    for i, (label, rows) in enumerate(campaigns):
        for j, obj in enumerate(OBJECTS):
            sel = [r for r in rows if r["object"] == obj]
            x = j + (i - (len(campaigns) - 1) / 2) * width
            succeeded = sum(r["success"] == "1" for r in sel)
            dropped = sum(r["success"] != "1" and r["reason"] == "dropped" for r in sel)
            bottom = 0
            for n, colour in ((succeeded, "tab:green"), (dropped, "tab:red"),
                              (len(sel) - succeeded - dropped, "tab:orange")):
                ax2.bar(x, n, width, bottom=bottom, color=colour, edgecolor="white")
                bottom += n
            ax2.text(x, bottom + 0.5, label, ha="center", fontsize=6, rotation=90)
    ax2.set_xticks(range(len(OBJECTS)))
    ax2.set_xticklabels(OBJECTS)
    ax2.set_ylabel("trials")
    peak = max(sum(r["object"] == obj for r in rows) for _, rows in campaigns for obj in OBJECTS)
    ax2.set_ylim(0, max(95, 1.45 * peak))
    ax2.legend(["success", "dropped", "tracking or grasp"], fontsize=8, loc="upper center", ncol=3)
    fig.tight_layout()
    fig.savefig(out + ".png", dpi=110)
    fig.savefig(out + ".svg")
    print("wrote %s.png and %s.svg" % (out, out))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
