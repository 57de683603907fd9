#!/usr/bin/python3
"""Plots of one paper_experiment run, after the paper's figures 5-8.

usage: /usr/bin/python3 scripts/plot_results.py RESULTS_DIR

Reads RESULTS_DIR/log.csv and RESULTS_DIR/summary.json and writes, as PNG and
SVG, into RESULTS_DIR:
  fig5_translation   object trajectory in the x-y and z-y planes during the translation
  fig6_euler         Euler angles of the object over the whole run, with the stages marked
  fig7_noise         measured minus true contact force per finger, and the y translation
  fig8_thumb_velocity  force, position and total parts of the thumb's contact velocity
All positions and angles are in the grasp's reference frame (x_r, y_r, z_r; see
docs/simulation.md), relative to the object's pose at release.
Needs Debian's python3-matplotlib (scripts/run_demo.sh installs it).
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from poses import mat_mul, mat_vec, rodrigues, transpose  # noqa: E402

FINGERS = ["FF", "MF", "RF", "LF", "TH"]


def euler_xyz(r):
    """alpha, beta, gamma with R = Rz(gamma) Ry(beta) Rx(alpha)."""
    alpha = math.atan2(r[2][1], r[2][2])
    beta = -math.asin(max(-1.0, min(1.0, r[2][0])))
    gamma = math.atan2(r[1][0], r[0][0])
    return alpha, beta, gamma


def save(fig, out, name):
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, name + "." + ext), dpi=120)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.stderr.write(__doc__)
        return 2
    out = sys.argv[1]
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(out, "log.csv")) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.stderr.write("plot_results.py: empty log\n")
        return 1
    ref = summary["reference"]  # columns x_r, y_r, z_r in the palm frame
    ref_t = transpose(ref)
    col = lambda name: [float(r[name]) for r in rows]  # noqa: E731
    t = col("time")
    phase = [int(float(p)) for p in col("phase")]
    release = next((i for i, p in enumerate(phase) if p >= 1), 0)
    p0 = [float(rows[release][k]) for k in ("obj_x", "obj_y", "obj_z")]
    r0 = rodrigues([float(rows[release][k]) for k in ("obj_rx", "obj_ry", "obj_rz")])

    def rel_position(row, prefix="obj_"):
        p = [float(row[prefix + k]) for k in ("x", "y", "z")]
        return mat_vec(ref_t, [p[i] - p0[i] for i in range(3)])

    def rel_euler(row, prefix="obj_r"):
        r = rodrigues([float(row[prefix + k]) for k in ("x", "y", "z")])
        return euler_xyz(mat_mul(mat_mul(ref_t, mat_mul(r, transpose(r0))), ref))

    pos = [rel_position(r) for r in rows]
    des = [pos[i] if i < release else rel_position(r, "des_") for i, r in enumerate(rows)]
    phases = {p["name"]: p for p in summary["phases"]}
    title = "%s, task %s, noise %.1f mm / %.2f N" % (
        summary["object"], summary["task"], 1e3 * summary["noise"]["position_sigma"], summary["noise"]["force_sigma"])

    # Fig. 5: translation in the x-y and z-y planes.
    tr = phases.get("translate")
    if tr:
        idx = [i for i in range(len(t)) if tr["start"] <= t[i] <= tr["end"]]
        fig, ax = plt.subplots(1, 2, figsize=(9, 4))
        for a, k, name in ((ax[0], 0, "x"), (ax[1], 2, "z")):
            a.plot([1e3 * pos[i][1] for i in idx], [1e3 * pos[i][k] for i in idx], label="object")
            a.plot([1e3 * des[i][1] for i in idx], [1e3 * des[i][k] for i in idx], "--", label="desired")
            a.set_xlabel("y [mm]")
            a.set_ylabel(name + " [mm]")
            a.set_title("%s-y plane" % name)
            a.grid(True)
            a.legend()
        fig.suptitle("Fig. 5 - translation along y: " + title)
        save(fig, out, "fig5_translation")

    # Fig. 6: Euler angles over all phases.
    eul = [rel_euler(r) for r in rows]
    fig, ax = plt.subplots(figsize=(9, 4))
    for k, name in enumerate(("alpha (about x)", "beta (about y)", "gamma (about z)")):
        ax.plot(t, [e[k] for e in eul], label=name)
    ax.plot(t[release:], [rel_euler(r, "des_r")[0] for r in rows[release:]], "k--", lw=0.8, label="alpha desired")
    marks = [(t[0], "stage 0: grasp (frozen)"), (t[release], "stage 1: release")]
    marks += [(p["start"], "stage 2: " + p["name"]) for p in summary["phases"] if p["name"] != "stabilise"]
    for x, label in marks:
        ax.axvline(x, color="gray", lw=0.8)
        ax.text(x, ax.get_ylim()[1], " " + label, rotation=90, va="top", fontsize=7)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("angle [rad]")
    ax.grid(True)
    ax.legend(loc="lower left", fontsize=8)
    ax.set_title("Fig. 6 - Euler angles: " + title)
    save(fig, out, "fig6_euler")

    # Fig. 7: measured minus true contact force per finger, and the y translation.
    fig, ax = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for f, name in enumerate(FINGERS):
        if not any(float(r["f%d_true_contact" % f]) > 0 for r in rows):
            continue
        err = [float(r["f%d_force" % f]) - float(r["f%d_true_force" % f]) if float(r["f%d_valid" % f]) > 0 else float("nan")
               for r in rows]
        ax[0].plot(t, err, lw=0.6, label=name)
    ax[0].set_ylabel("measured - true force [N]")
    ax[0].grid(True)
    ax[0].legend(fontsize=8, ncol=4)
    ax[1].plot(t, [1e3 * p[1] for p in pos], label="object y (true)")
    ax[1].plot(t[release:], [1e3 * d[1] for d in des[release:]], "--", label="desired y")
    ax[1].set_xlabel("time [s]")
    ax[1].set_ylabel("y [mm]")
    ax[1].grid(True)
    ax[1].legend(fontsize=8)
    ax[0].set_title("Fig. 7 - sensing noise and translation: " + title)
    save(fig, out, "fig7_noise")

    # Fig. 8: the thumb's contact velocity, split into its force and position parts.
    span = tr if tr else {"start": t[release], "end": t[-1]}
    idx = [i for i in range(len(t)) if span["start"] <= t[i] <= span["end"]]
    fig, ax = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
    for k, axis in enumerate(("x", "y", "z")):
        for part, style in (("force", "-."), ("pos", "--"), ("total", "-")):
            v = [mat_vec(ref_t, [float(rows[i]["th_u_%s_%s" % (part, a)]) for a in ("x", "y", "z")])[k] for i in idx]
            ax[k].plot([t[i] for i in idx], [1e3 * x for x in v], style, lw=0.8,
                       label={"force": "force part", "pos": "position part", "total": "total"}[part])
        ax[k].set_ylabel("%s [mm/s]" % axis)
        ax[k].grid(True)
    ax[0].legend(fontsize=8, ncol=3)
    ax[2].set_xlabel("time [s]")
    ax[0].set_title("Fig. 8 - thumb contact velocity (reference frame): " + title)
    save(fig, out, "fig8_thumb_velocity")
    print("wrote %s/fig5_translation, fig6_euler, fig7_noise, fig8_thumb_velocity (.png, .svg)" % out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
