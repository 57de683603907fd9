#!/usr/bin/python3
"""The rotate task's angle about x_r, planned and measured, for runs side by side.

usage: /usr/bin/python3 scripts/plot_feedforward.py OUT_BASENAME LABEL=RESULTS_DIR...

Each RESULTS_DIR is a `paper_experiment --task rotate --out RESULTS_DIR`
run of the same trial (e.g. without and with --feedforward). Writes
OUT_BASENAME.png and .svg with two panels over the task: the rotation about
x_r from the pose at the task's start, the plan's and each run's [rad], and
each run's tracking error about x_r, measured minus planned [rad].
Needs Debian's python3-matplotlib.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from poses import log_so3, mat_mul, rodrigues, transpose  # noqa: E402


def about_x(rows, ref, key, r0):
    """Rotation from r0 about x_r of the poses in columns KEY_rx.. [rad]."""
    out = []
    for r in rows:
        w = log_so3(mat_mul(rodrigues([float(r[key + "_r" + a]) for a in "xyz"]), transpose(r0)))
        out.append(sum(ref[k][0] * w[k] for k in range(3)))
    return out


def main(argv):
    if len(argv) < 3 or any("=" not in a for a in argv[2:]):
        sys.stderr.write(__doc__)
        return 2
    out = argv[1]
    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    planned_drawn = False
    for spec in argv[2:]:
        label, d = spec.split("=", 1)
        with open(d + "/summary.json") as f:
            summary = json.load(f)
        ref = summary["reference"]  # columns: x_r, y_r, z_r in the palm frame
        with open(d + "/log.csv") as f:
            rows = [r for r in csv.DictReader(f) if r["phase"] == "2"]
        if not rows:
            sys.stderr.write("%s: no task phase in the log\n" % d)
            return 1
        r0 = rodrigues([float(rows[0]["des_r" + a]) for a in "xyz"])
        t = [float(r["time"]) - float(rows[0]["time"]) for r in rows]
        want = about_x(rows, ref, "des", r0)
        got = about_x(rows, ref, "obj", r0)
        if not planned_drawn:
            axes[0].plot(t, want, "k--", lw=1.2, label="planned")
            planned_drawn = True
        rms = summary["phases"][-1]["rms_task"]
        axes[0].plot(t, got, lw=1, label="%s (RMS error %.3f rad)" % (label, rms))
        axes[1].plot(t, [g - w for g, w in zip(got, want)], lw=1, label=label)
    axes[0].set_ylabel("rotation about x_r [rad]")
    axes[1].set_ylabel("error about x_r [rad]")
    axes[1].set_xlabel("time from the task's start [s]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(out + "." + ext, dpi=110)
    print("wrote %s.png and %s.svg" % (out, out))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
