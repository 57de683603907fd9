#!/usr/bin/python3
"""What happened in one run, for a failed campaign trial replayed with the demo.

usage: /usr/bin/python3 scripts/plot_failure.py RESULTS_DIR OUT_BASENAME [TITLE]

Reads RESULTS_DIR/log.csv and summary.json (paper_experiment --out
RESULTS_DIR) and writes OUT_BASENAME.png and .svg with three panels over time:
the object's displacement from its pose at release in the reference frame
(x_r, y_r, z_r; gravity along -z_r) [mm], its rotation from that pose (rotation
vector in the reference frame) [rad], and each finger's true normal force [N]
(0 while out of contact). Stage boundaries are marked.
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

FINGERS = ["FF", "MF", "RF", "LF", "TH"]


def main(argv):
    if len(argv) < 3:
        sys.stderr.write(__doc__)
        return 2
    d, out = argv[1], argv[2]
    title = argv[3] if len(argv) > 3 else d
    with open(d + "/summary.json") as f:
        summary = json.load(f)
    ref = summary["reference"]  # columns: x_r, y_r, z_r in the palm frame
    with open(d + "/log.csv") as f:
        rows = list(csv.DictReader(f))
    release = next((r for r in rows if r["phase"] == "1"), rows[0])
    p0 = [float(release["obj_" + a]) for a in "xyz"]
    r0 = rodrigues([float(release["obj_r" + a]) for a in "xyz"])
    t, disp, rot, force, stages = [], [], [], {f: [] for f in range(5)}, []
    last_phase = None
    for r in rows:
        tt = float(r["time"])
        t.append(tt)
        if r["phase"] != last_phase:
            stages.append((tt, r["phase"]))
            last_phase = r["phase"]
        p = [float(r["obj_" + a]) - p0[i] for i, a in enumerate("xyz")]
        disp.append([1e3 * sum(ref[k][i] * p[k] for k in range(3)) for i in range(3)])
        w = log_so3(mat_mul(rodrigues([float(r["obj_r" + a]) for a in "xyz"]), transpose(r0)))
        rot.append([sum(ref[k][i] * w[k] for k in range(3)) for i in range(3)])
        for f in range(5):
            force[f].append(float(r["f%d_true_force" % f]) if r["f%d_true_contact" % f] == "1" else 0.0)
    fig, axes = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    for i, name in enumerate(["x_r", "y_r", "z_r"]):
        axes[0].plot(t, [v[i] for v in disp], label=name)
        axes[1].plot(t, [v[i] for v in rot], label="about " + name)
    for f in range(5):
        if any(force[f]):
            axes[2].plot(t, force[f], label=FINGERS[f], lw=0.8)
    axes[0].set_ylabel("displacement [mm]")
    axes[1].set_ylabel("rotation [rad]")
    axes[2].set_ylabel("true normal force [N]")
    axes[2].set_xlabel("time [s]")
    names = {"0": "grasp (frozen)", "1": "release, stabilise", "2": "task"}
    for ax in axes:
        ax.grid(True)
        ax.legend(fontsize=8, loc="upper left")
        for ts, ph in stages:
            ax.axvline(ts, color="grey", lw=0.8)
    for ts, ph in stages:
        axes[0].text(ts, axes[0].get_ylim()[1], " " + names.get(ph, ph), fontsize=7, va="top")
    end = "dropped at %.3f s" % summary["drop_time"] if summary["dropped"] else "kept"
    axes[0].set_title("%s (%s)" % (title, end))
    fig.tight_layout()
    fig.savefig(out + ".png", dpi=100)
    fig.savefig(out + ".svg")
    print("wrote %s.png and %s.svg" % (out, out))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
