#!/usr/bin/env bash
# README command 1: set up the machine, build, and run the main demo: the
# paper's default experiment (the cylinder grasped while frozen, released and
# stabilised, translated along y and rotated about x by the inhand controller
# in the Simbody harness). Writes results/log.csv and results/summary.json.
# Extra arguments go to the demo (see --help), e.g. --object box --noise paper.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
"$INHAND_BUILD_DIR/examples/03_paper_experiment" --out "${INHAND_RESULTS_DIR:-results}" "$@"
