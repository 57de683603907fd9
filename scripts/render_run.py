#!/usr/bin/python3
"""Pictures of one paper_experiment run: the hand, the object and the contact forces, without a display.

usage: /usr/bin/python3 scripts/render_run.py RUN_DIR [--out DIR] [--no-animation]
                                              [--speed S] [--fps F] [--friction-cones]

Reads RUN_DIR/geometry.csv and geometry.json (paper_experiment writes them;
--geometry-every K sets the interval) and, if present, RUN_DIR/summary.json
(the phases and the verdict), and writes into DIR (default RUN_DIR):
  keyframe_<n>_<moment>.png  the hand, the object and the contact forces from
                             two viewpoints that frame the hand, at the start,
                             at the hand-over, at the end of each phase and,
                             for a run that failed, at the moment it failed
                             (the drop, else the largest pose error)
  animation.gif              the whole run (one viewpoint) at S times real
                             time (default 1) and F frames a second (default 10)
Fingers are coloured per finger (FF, MF, RF, LF, TH); solid arrows are the
measured normal forces along the measured normals, thin dashed arrows the
simulated total forces on the object, each with its head at the contact
(2 cm per newton); the object is drawn
at its true pose, its estimate (with the camera or tactile-only) as a wire
outline. Needs Debian's python3-matplotlib and python3-pil.
"""
import argparse
import csv
import io
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from poses import rodrigues  # noqa: E402

COLOURS = ["tab:red", "tab:orange", "tab:green", "tab:purple", "tab:blue", "tab:brown", "tab:pink"]
FORCE_SCALE = 0.02  # m per N
VIEWS = [(22, 50), (4, -4)]  # (elevation, azimuth) of the two keyframe viewpoints [deg]


def load(run_dir):
    try:
        with open(os.path.join(run_dir, "geometry.json")) as f:
            meta = json.load(f)
        with open(os.path.join(run_dir, "geometry.csv")) as f:
            rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    except (OSError, ValueError) as e:
        sys.exit(f"render_run: cannot read the geometry log in {run_dir}: {e} "
                 "(paper_experiment writes it unless --geometry-every 0)")
    if not rows:
        sys.exit(f"render_run: {run_dir}/geometry.csv has no rows")
    summary = None
    try:
        with open(os.path.join(run_dir, "summary.json")) as f:
            summary = json.load(f)
    except (OSError, ValueError):
        pass
    return meta, rows, summary


def pose(row, prefix):
    p = np.array([row[prefix + a] for a in "xyz"])
    r = np.array([row[prefix + "r" + a] for a in "xyz"])
    if not (np.all(np.isfinite(p)) and np.all(np.isfinite(r))):
        return None
    return p, (np.array(rodrigues(r)) if np.all(np.isfinite(r)) else np.eye(3))  # no pose given: unrotated


def object_surface(obj, n=18):
    """Points of the object's surface in its own frame: a list of (X, Y, Z) grids or a list of faces."""
    shape = obj["shape"]
    u, v = np.meshgrid(np.linspace(0, 2 * math.pi, 2 * n), np.linspace(0, math.pi, n))
    if shape in ("sphere", "ellipsoid"):
        a = [obj["radius"]] * 3 if shape == "sphere" else obj["semi_axes"]
        return "grid", [(a[0] * np.cos(u) * np.sin(v), a[1] * np.sin(u) * np.sin(v), a[2] * np.cos(v))]
    if shape == "cylinder":
        r, h = obj["radius"], obj["height"]
        uu, zz = np.meshgrid(np.linspace(0, 2 * math.pi, 2 * n), np.linspace(-h / 2, h / 2, 2))
        rr, uc = np.meshgrid(np.linspace(0, r, 2), np.linspace(0, 2 * math.pi, 2 * n))
        side = (r * np.cos(uu), r * np.sin(uu), zz)
        caps = [(rr * np.cos(uc), rr * np.sin(uc), np.full_like(rr, z)) for z in (-h / 2, h / 2)]
        return "grid", [side] + caps
    s = np.array(obj["size"]) / 2  # box
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * s
    faces = [[0, 1, 3, 2], [4, 5, 7, 6], [0, 1, 5, 4], [2, 3, 7, 6], [0, 2, 6, 4], [1, 3, 7, 5]]
    return "faces", [[corners[i] for i in f] for f in faces]


def transform(points, p, R):
    return (R @ np.asarray(points).reshape(-1, 3).T).T + p


def draw_object(ax, meta, p, R, wire=False):
    kind, parts = object_surface(meta["object"])
    if kind == "faces":
        faces = [transform(f, p, R) for f in parts]
        ax.add_collection3d(Poly3DCollection(faces, facecolor="none" if wire else "lightsteelblue",
                                             edgecolor="dimgray" if wire else "slategray",
                                             alpha=0.6 if wire else 0.35, linewidths=0.6,
                                             linestyles="dashed" if wire else "solid"))
        return
    for X, Y, Z in parts:
        pts = transform(np.stack([X, Y, Z], axis=-1), p, R).reshape(X.shape + (3,))
        if wire:
            ax.plot_wireframe(pts[..., 0], pts[..., 1], pts[..., 2], color="dimgray", linewidth=0.3,
                              linestyle="dashed", rstride=3, cstride=3)
        else:
            ax.plot_surface(pts[..., 0], pts[..., 1], pts[..., 2], color="lightsteelblue", alpha=0.35,
                            linewidth=0, shade=True)


def finger_points(meta, row, f):
    joints = meta["fingers"][f]["joints"]
    pts = [np.array([row[f"f{f}_p{j}_{a}"] for a in "xyz"]) for j in range(joints + 2)]
    return np.array(pts[: joints + 1]), pts[joints + 1]  # links and tip frame; the fingertip sphere's centre


def sphere_points(c, r, n=10):
    u, v = np.meshgrid(np.linspace(0, 2 * math.pi, n), np.linspace(0, math.pi, n // 2 + 1))
    return c[0] + r * np.cos(u) * np.sin(v), c[1] + r * np.sin(u) * np.sin(v), c[2] + r * np.cos(v)


def draw_palm(ax, meta):
    palm = meta["palm"]
    y0, y1 = palm["face_y"], palm["face_y"] + palm["thickness"]
    (x0, x1), (z0, z1) = palm["x"], palm["z"]
    faces = []
    for y in (y0, y1):
        faces.append([[x0, y, z0], [x1, y, z0], [x1, y, z1], [x0, y, z1]])
    ax.add_collection3d(Poly3DCollection(faces, facecolor="silver", edgecolor="gray", alpha=0.35, linewidths=0.5))


def draw_frame(ax, meta, row, cones=None):
    draw_palm(ax, meta)
    true_pose = pose(row, "obj_")
    if true_pose:
        draw_object(ax, meta, *true_pose)
    est = pose(row, "est_")
    if est:
        draw_object(ax, meta, *est, wire=True)
    for f, finger in enumerate(meta["fingers"]):
        colour = COLOURS[f % len(COLOURS)]
        links, centre = finger_points(meta, row, f)
        ax.plot(links[:, 0], links[:, 1], links[:, 2], "-o", color=colour, linewidth=3, markersize=3)
        ax.plot_surface(*sphere_points(centre, finger["fingertip_radius"]), color=colour, alpha=0.25, linewidth=0)
        if row[f"f{f}_m_valid"] > 0:
            p = np.array([row[f"f{f}_m_p{a}"] for a in "xyz"])
            n = np.array([row[f"f{f}_m_n{a}"] for a in "xyz"])
            d = FORCE_SCALE * row[f"f{f}_m_force"] * n
            ax.quiver(*(p - d), *d, color=colour, linewidth=2.5, arrow_length_ratio=0.3, zorder=10)  # its head at the contact
        if row[f"f{f}_t_contact"] > 0:
            p = np.array([row[f"f{f}_t_p{a}"] for a in "xyz"])
            d = FORCE_SCALE * np.array([row[f"f{f}_t_f{a}"] for a in "xyz"])
            ax.quiver(*(p - d), *d, color=colour, linewidth=0.8, linestyle="dashed", arrow_length_ratio=0.2)
            if cones is not None:
                draw_cone(ax, p, np.array([row[f"f{f}_t_n{a}"] for a in "xyz"]), cones, colour)


def draw_cone(ax, p, n, mu, colour, height=0.012):
    """The friction cone at p about the normal n (opening atan mu), pointing into the object."""
    n = n / (np.linalg.norm(n) or 1)
    a = np.cross(n, [1, 0, 0] if abs(n[0]) < 0.9 else [0, 1, 0])
    a /= np.linalg.norm(a)
    b = np.cross(n, a)
    for k in range(12):
        phi = 2 * math.pi * k / 12
        e = p + height * (n + mu * (math.cos(phi) * a + math.sin(phi) * b))
        ax.plot([p[0], e[0]], [p[1], e[1]], [p[2], e[2]], color=colour, linewidth=0.3, alpha=0.6)


def bounds(meta, rows):
    """A cube that holds every finger and the object over the run."""
    pts = []
    for row in rows[:: max(1, len(rows) // 50)]:
        for f in range(len(meta["fingers"])):
            pts.extend(finger_points(meta, row, f)[0])
        p = pose(row, "obj_")
        if p:
            pts.append(p[0])
    pts = np.array(pts)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    centre, half = (lo + hi) / 2, max(hi - lo) / 2 + 0.015
    return centre, half


def setup_axes(ax, centre, half, view, title=None):
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=view[0], azim=view[1])
    ax.set_xlabel("x [m]", fontsize=7)
    ax.set_ylabel("y [m]", fontsize=7)
    ax.set_zlabel("z [m]", fontsize=7)
    ax.tick_params(labelsize=6)
    if title:
        ax.set_title(title, fontsize=9)


def nearest(rows, t):
    return min(range(len(rows)), key=lambda i: abs(rows[i]["time"] - t))


def keyframes(rows, summary):
    """(label, row index) of the moments to draw."""
    moments = [("start", 0)]
    handover = next((i for i, r in enumerate(rows) if r["phase"] > 0), None)
    if handover is not None:
        moments.append(("hand-over", handover))
    if summary:
        for p in summary.get("phases", []):
            moments.append((f"end of {p['name']}", nearest(rows, p["end"])))
        verdict = summary.get("verdict", {})
        if summary.get("dropped"):
            moments.append(("dropped", nearest(rows, summary.get("drop_time", rows[-1]["time"]))))
        elif verdict and not verdict.get("pass", True):
            errors = []
            for i, r in enumerate(rows):
                o, d = pose(r, "obj_"), pose(r, "des_")
                errors.append(np.linalg.norm(o[0] - d[0]) if o and d else -1)
            moments.append(("failed: largest pose error", int(np.argmax(errors))))
    else:
        moments.append(("end", len(rows) - 1))
    seen, out = set(), []
    for label, i in moments:
        if (label, i) not in seen:
            seen.add((label, i))
            out.append((label, i))
    return out


def render_keyframe(meta, row, label, centre, half, path, cones):
    fig = plt.figure(figsize=(10, 5))
    for k, view in enumerate(VIEWS):
        ax = fig.add_subplot(1, 2, k + 1, projection="3d")
        draw_frame(ax, meta, row, cones)
        setup_axes(ax, centre, half, view)
    names = ", ".join(f"{f['name']}" for f in meta["fingers"])
    fig.suptitle(f"{label}: t = {row['time']:.2f} s — {meta['object']['shape']}; fingers {names} "
                 f"(arrows: measured normal force, dashed: simulated force, {FORCE_SCALE * 100:.0f} cm/N)",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def render_animation(meta, rows, centre, half, path, speed, fps):
    from PIL import Image  # Debian python3-pil

    step = max(1, round(speed / fps / max(1e-9, rows[1]["time"] - rows[0]["time"]))) if len(rows) > 1 else 1
    frames = []
    fig = plt.figure(figsize=(5.5, 5))
    for row in rows[::step]:
        fig.clf()
        ax = fig.add_subplot(1, 1, 1, projection="3d")
        draw_frame(ax, meta, row)
        setup_axes(ax, centre, half, VIEWS[0], f"t = {row['time']:.2f} s (phase {int(row['phase'])})")
        buffer = io.BytesIO()
        fig.savefig(buffer, format="png", dpi=70)
        buffer.seek(0)
        frames.append(Image.open(buffer).convert("P", palette=Image.ADAPTIVE))
    plt.close(fig)
    frames[0].save(path, save_all=True, append_images=frames[1:], duration=int(1000 / fps), loop=0)
    return len(frames)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run_dir")
    parser.add_argument("--out", help="output folder (default RUN_DIR)")
    parser.add_argument("--no-animation", action="store_true", help="keyframes only")
    parser.add_argument("--speed", type=float, default=1.0, help="animation speed, times real time (default 1)")
    parser.add_argument("--fps", type=float, default=10.0, help="animation frames per second (default 10)")
    parser.add_argument("--friction-cones", action="store_true",
                        help="draw the friction cones of the simulated contacts (mu from summary.json)")
    args = parser.parse_args()
    if not (args.speed > 0 and args.fps > 0):
        sys.exit("render_run: --speed and --fps need positive values")
    meta, rows, summary = load(args.run_dir)
    out = args.out or args.run_dir
    os.makedirs(out, exist_ok=True)
    cones = None
    if args.friction_cones:
        try:
            cones = summary["parameters"]["sim"]["contact"]["static_friction"]
        except (TypeError, KeyError):
            cones = 1.0
    centre, half = bounds(meta, rows)
    written = []
    for n, (label, i) in enumerate(keyframes(rows, summary)):
        name = "".join(c if c.isalnum() else "_" for c in label).strip("_")
        path = os.path.join(out, f"keyframe_{n}_{name}.png")
        render_keyframe(meta, rows[i], label, centre, half, path, cones)
        written.append(path)
    if not args.no_animation:
        path = os.path.join(out, "animation.gif")
        count = render_animation(meta, rows, centre, half, path, args.speed, args.fps)
        written.append(f"{path} ({count} frames)")
    print("render_run: wrote " + ", ".join(written))


if __name__ == "__main__":
    main()
