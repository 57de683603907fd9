#!/usr/bin/env bash
# README command 2: set up the machine, build, and run the whole test suite
# (unit tests, header self-containment, packaging, example and benchmark smoke tests).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
ctest --test-dir "$INHAND_BUILD_DIR" --output-on-failure -j"$INHAND_JOBS" "$@"
