#!/usr/bin/python3
"""The docs/results.md table rows from experiment summaries.

usage: /usr/bin/python3 scripts/results_table.py DIR...

Each DIR holds a summary.json written by examples/07_paper_experiment (the
default translate+rotate task). Prints one Markdown row per DIR: translate y
RMS / max [mm], off-axis [mm], orientation [rad]; rotate RMS / max [rad], other
angles [rad], position [mm]; force RMS over the fingers in contact during the
translation [N]; settle (peak position deviation during stabilisation) [mm];
drop; real-time factor.
"""
import json
import math
import os
import sys


def row(directory):
    with open(os.path.join(directory, "summary.json")) as f:
        s = json.load(f)
    ph = {p["name"]: p for p in s["phases"]}
    tr, ro, st = ph.get("translate"), ph.get("rotate"), ph.get("stabilise")
    noise = s["noise"]
    sensing = "tactile array" if noise.get("tactile_array") else (
        "paper noise" if noise["position_sigma"] > 0 or noise["force_sigma"] > 0 else "exact")
    if s.get("coupled"):
        sensing += ", coupled hand"
    cells = [s["object"], sensing]
    if tr:
        forces = [x for x in tr["rms_force_error"] if x > 0]
        cells += ["%.3f / %.3f" % (1e3 * tr["rms_task"], 1e3 * tr["max_task"]), "%.3f" % (1e3 * tr["max_off_axis"]),
                  "%.3f" % tr["max_angle"]]
    else:
        forces = []
        cells += ["—"] * 3
    if ro:
        cells += ["%.3f / %.3f" % (ro["rms_task"], ro["max_task"]), "%.3f" % ro["max_angle"],
                  "%.2f" % (1e3 * ro["max_position"])]
    else:
        cells += ["—"] * 3
    cells.append("%.3f" % math.sqrt(sum(x * x for x in forces) / len(forces)) if forces else "—")
    cells.append("%.2f" % (1e3 * st["max_position"]) if st else "—")
    cells.append("yes" if s["dropped"] else "no")
    cells.append("%.2f" % s["real_time_factor"])
    return "| " + " | ".join(cells) + " |"


def main(argv):
    if len(argv) < 2:
        sys.stderr.write(__doc__)
        return 2
    for d in argv[1:]:
        print(row(d))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
