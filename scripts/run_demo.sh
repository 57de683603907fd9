#!/usr/bin/env bash
# README command 1: set up the machine, build, and run the main demo.
# (Until the Simbody experiment lands, the demo is the kinematics example: the
# Shadow hand's fingertip positions and contact Jacobians.)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
"$INHAND_BUILD_DIR/examples/01_kinematics" "$@"
