#!/usr/bin/python3
"""The object pose of one paper_experiment run: true, the controller's estimate and the camera's frames.

usage: /usr/bin/python3 scripts/plot_estimate.py RESULTS_DIR [--out BASENAME]

Reads RESULTS_DIR/log.csv of a run with the object estimator (--camera or
--tactile-only: the est_* columns; with the camera also cam_*) and writes
BASENAME.png (default RESULTS_DIR/estimate): the object's position (x, y, z
in the palm frame) and rotation vector (rx, ry, rz) after the grasp, each
relative to its true value at the hand-over, true (line), estimated (dashed)
and the camera's delivered frames (dots, at their capture time); and the
estimate's error (position [mm], angle [rad]) over time.
Needs Debian's python3-matplotlib.
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from poses import angle_between  # noqa: E402

AXES = ["x", "y", "z"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("results_dir")
    parser.add_argument("--out", help="output basename (default RESULTS_DIR/estimate)")
    args = parser.parse_args()
    path = os.path.join(args.results_dir, "log.csv")
    try:
        with open(path) as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"plot_estimate: cannot read {path}: {e.strerror}")
    if not rows or "est_x" not in rows[0]:
        sys.exit(f"plot_estimate: {path} has no est_* columns (run with --camera or --tactile-only)")
    rows = [r for r in rows if int(float(r["phase"])) > 0]
    if not rows:
        sys.exit(f"plot_estimate: {path} has no cycle after the grasp")
    camera = "cam_x" in rows[0]
    t = [float(r["time"]) for r in rows]
    t0 = t[0]
    t = [x - t0 for x in t]
    first = rows[0]

    def series(prefix, names, scale):
        return [[scale * (float(r[prefix + n]) - float(first["obj_" + n])) for r in rows] for n in names]

    true_p = series("obj_", AXES, 1e3)
    est_p = series("est_", AXES, 1e3)
    true_r = series("obj_", ["r" + a for a in AXES], 1.0)
    est_r = series("est_", ["r" + a for a in AXES], 1.0)
    frames = [r for r in rows if camera and float(r["cam_new"]) > 0]
    cam_t = [float(r["cam_stamp"]) - t0 for r in frames]
    cam_p = [[1e3 * (float(r["cam_" + a]) - float(first["obj_" + a])) for r in frames] for a in AXES]
    cam_r = [[float(r["cam_r" + a]) - float(first["obj_r" + a]) for r in frames] for a in AXES]
    err_p = [1e3 * math.dist([float(r["est_" + a]) for a in AXES], [float(r["obj_" + a]) for a in AXES]) for r in rows]
    err_r = [angle_between([float(r["est_r" + a]) for a in AXES], [float(r["obj_r" + a]) for a in AXES]) for r in rows]

    fig, ax = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
    colours = ["tab:red", "tab:green", "tab:blue"]
    for k, a in enumerate(AXES):
        ax[0].plot(t, true_p[k], color=colours[k], label=f"{a} true")
        ax[0].plot(t, est_p[k], color=colours[k], linestyle="--", label=f"{a} estimate")
        ax[1].plot(t, true_r[k], color=colours[k], label=f"r{a} true")
        ax[1].plot(t, est_r[k], color=colours[k], linestyle="--", label=f"r{a} estimate")
        if frames:
            ax[0].plot(cam_t, cam_p[k], ".", color=colours[k], markersize=3, alpha=0.5)
            ax[1].plot(cam_t, cam_r[k], ".", color=colours[k], markersize=3, alpha=0.5)
    ax[0].set_ylabel("position − hand-over [mm]")
    ax[1].set_ylabel("rotation vector − hand-over [rad]")
    ax[0].legend(fontsize=7, ncol=3, loc="upper left")
    ax[1].legend(fontsize=7, ncol=3, loc="upper left")
    ax[2].plot(t, err_p, color="tab:purple", label="position error [mm]")
    ax2 = ax[2].twinx()
    ax2.plot(t, err_r, color="tab:orange", label="angle error [rad]")
    ax[2].set_ylabel("estimate − true [mm]", color="tab:purple")
    ax2.set_ylabel("estimate − true [rad]", color="tab:orange")
    ax[2].set_xlabel("time after the grasp [s]")
    source = "camera frames (dots) fused" if camera else "tactile-only (no camera)"
    ax[0].set_title(f"object pose: true (line), the controller's estimate (dashed); {source}")
    fig.tight_layout()
    out = args.out or os.path.join(args.results_dir, "estimate")
    fig.savefig(out + ".png", dpi=110)
    print(f"plot_estimate: wrote {out}.png ({len(rows)} cycles, {len(frames)} camera frames)")


if __name__ == "__main__":
    main()
