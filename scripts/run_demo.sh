#!/usr/bin/env bash
# README command 1: set up the machine, build, and run the main demo: the
# paper's default experiment (the cylinder grasped while frozen, released and
# stabilised, translated along y and rotated about x by the inhand controller
# in the Simbody harness). Writes results/log.csv, results/summary.json, the
# plots of the paper's Figs. 5-8 (results/fig*.png and .svg), and pictures of
# the run (scripts/render_run.py: results/keyframe_*.png, results/animation.gif).
# Extra arguments go to the demo (see --help), e.g. --object box --noise paper.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
out=${INHAND_RESULTS_DIR:-$INHAND_ROOT/results}
status=0
"$INHAND_BUILD_DIR/apps/paper_experiment" --out "$out" "$@" || status=$?
if [ "$status" -ne 2 ] && [ -f "$out/summary.json" ]; then  # plots unless the command line was refused
  /usr/bin/python3 "$INHAND_ROOT/scripts/plot_results.py" "$out"
  if [ -f "$out/geometry.csv" ]; then  # unless --geometry-every 0
    /usr/bin/python3 "$INHAND_ROOT/scripts/render_run.py" "$out"
  fi
fi
exit "$status"
