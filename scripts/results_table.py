#!/usr/bin/python3
"""The docs/results.md table rows from experiment summaries.

usage: /usr/bin/python3 scripts/results_table.py DIR...
       /usr/bin/python3 scripts/results_table.py --pose DIR...
       /usr/bin/python3 scripts/results_table.py --engines DIR...

Each DIR holds a summary.json written by apps/paper_experiment. For the
default translate+rotate task it prints one Markdown row per DIR: translate y
RMS / max [mm], off-axis [mm], orientation [rad]; rotate RMS / max [rad], other
angles [rad], position [mm]; force RMS over the fingers in contact during the
translation [N]; settle (peak position deviation during stabilisation) [mm];
drop; real-time factor.

With --settle: object, sensing; during stabilisation, peak and final
position deviation from the release pose [mm], peak and final orientation
deviation [rad].

With --pose (the hold and waypoints tasks, tracked as a whole pose): object,
sensing, task; position error RMS / max [mm]; orientation error RMS / max
[rad]; force RMS over the fingers in contact [N]; settle [mm]; drop; real-time
factor.

With --engines (docs/simulation.md, the default task): object, engine,
sensing; translate y RMS / max [mm]; rotate RMS / max [rad]; force RMS during
the translation [N]; drop; wall time of the whole run [s]; real-time factor
of the run and of its slowest phase (the grasp included).
"""
import json
import math
import os
import sys


def load(directory):
    with open(os.path.join(directory, "summary.json")) as f:
        return json.load(f)


def sensing(s):
    noise = s["noise"]
    name = "tactile array" if noise.get("tactile_array") else (
        "paper noise" if noise["position_sigma"] > 0 or noise["force_sigma"] > 0 else "exact")
    if s.get("coupled"):
        name += ", coupled hand"
    return name


def force_rms(phase):
    forces = [x for x in phase["rms_force_error"] if x > 0] if phase else []
    return "%.3f" % math.sqrt(sum(x * x for x in forces) / len(forces)) if forces else "—"


def finish(s, st, cells):
    """The columns every row ends with (settle, drop, real-time factor), joined."""
    cells.append("%.2f" % (1e3 * st["max_position"]) if st else "—")
    cells.append("yes" if s["dropped"] else "no")
    cells.append("%.2f" % s["real_time_factor"])
    return "| " + " | ".join(cells) + " |"


def pose_row(directory):
    s = load(directory)
    ph = {p["name"]: p for p in s["phases"]}
    task = next((p for p in s["phases"] if p["name"] in ("hold", "waypoints")), None)
    cells = [s["object"], sensing(s), task["name"] if task else s.get("task", "?")]
    if task:
        cells += ["%.3f / %.3f" % (1e3 * task["rms_position"], 1e3 * task["max_position"]),
                  "%.4f / %.4f" % (task["rms_angle"], task["max_angle"])]
    else:
        cells += ["—"] * 2
    cells.append(force_rms(task))
    return finish(s, ph.get("stabilise"), cells)


def settle_row(directory):
    s = load(directory)
    st = next((p for p in s["phases"] if p["name"] == "stabilise"), None)
    cells = [s["object"], sensing(s)]
    if st:
        cells += ["%.2f / %.2f" % (1e3 * st["max_position"], 1e3 * st["final_position"]),
                  "%.4f / %.4f" % (st["max_angle"], st["final_angle"])]
    else:
        cells += ["—"] * 2
    return "| " + " | ".join(cells) + " |"


def row(directory):
    s = load(directory)
    ph = {p["name"]: p for p in s["phases"]}
    tr, ro = ph.get("translate"), ph.get("rotate")
    cells = [s["object"], sensing(s)]
    if tr:
        cells += ["%.3f / %.3f" % (1e3 * tr["rms_task"], 1e3 * tr["max_task"]), "%.3f" % (1e3 * tr["max_off_axis"]),
                  "%.3f" % tr["max_angle"]]
    else:
        cells += ["—"] * 3
    if ro:
        cells += ["%.3f / %.3f" % (ro["rms_task"], ro["max_task"]), "%.3f" % ro["max_angle"],
                  "%.2f" % (1e3 * ro["max_position"])]
    else:
        cells += ["—"] * 3
    cells.append(force_rms(tr))
    return finish(s, ph.get("stabilise"), cells)


def engine_row(directory):
    s = load(directory)
    ph = {p["name"]: p for p in s["phases"]}
    tr, ro = ph.get("translate"), ph.get("rotate")
    cells = [s["object"], s.get("engine", "simbody"), sensing(s)]
    cells.append("%.3f / %.3f" % (1e3 * tr["rms_task"], 1e3 * tr["max_task"]) if tr else "—")
    cells.append("%.4f / %.4f" % (ro["rms_task"], ro["max_task"]) if ro else "—")
    cells.append(force_rms(tr))
    cells.append("yes" if s["dropped"] else "no")
    cells.append("%.2f" % s["wall_seconds"])
    slowest = min([s["grasp_real_time_factor"]] + [p["real_time_factor"] for p in s["phases"]])
    cells.append("%.1f / %.1f" % (s["real_time_factor"], slowest))
    return "| " + " | ".join(cells) + " |"


def main(argv):
    if len(argv) < 2:
        sys.stderr.write(__doc__)
        return 2
    mode = argv[1] if argv[1] in ("--pose", "--settle", "--engines") else None
    make = {"--pose": pose_row, "--settle": settle_row, "--engines": engine_row, None: row}[mode]
    for d in argv[2:] if mode else argv[1:]:
        print(make(d))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
