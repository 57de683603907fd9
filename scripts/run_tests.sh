#!/usr/bin/env bash
# README command 2: set up the machine, build, and run the whole test suite
# (unit tests, header self-containment, URDF loading, packaging, the Doxygen
# reference, the fuzz corpus replay, example and benchmark smoke tests, the
# end-to-end simulations, the Python modules' pytest suites, the clang-format
# check), that /usr/bin/python3 imports inhand and inhand_sim, then a second build without
# the simulator (Simbody not searched) under AddressSanitizer +
# UndefinedBehaviorSanitizer (CMakePresets.json "sanitize", build-sanitize/):
# the unit tests, the fuzz corpus and the Eigen-only tutorials. Extra
# arguments go to the first ctest run;
# INHAND_SANITIZE_TESTS=0 skips the sanitizer pass (quicker local iterations).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
ctest --test-dir "$INHAND_BUILD_DIR" --output-on-failure -j"$INHAND_JOBS" "$@"

# The set-up's promise: /usr/bin/python3 imports the modules without PYTHONPATH.
# (inhand_sim only where it was built: with the simulator and the applications.)
if compgen -G "$INHAND_BUILD_DIR/python/inhand.*.so" >/dev/null; then
  modules=inhand
  if compgen -G "$INHAND_BUILD_DIR/python/inhand_sim/_core.*.so" >/dev/null; then modules="inhand, inhand_sim"; fi
  (cd / && env -u PYTHONPATH /usr/bin/python3 -c "import $modules; print('inhand tests: import $modules from', inhand.__file__)")
fi

if [ "${INHAND_SANITIZE_TESTS:-1}" != 0 ]; then
  echo "inhand tests: without the simulator, under ASan + UBSan (build-sanitize/)"
  cd "$INHAND_ROOT"
  cmake --preset sanitize
  cmake --build --preset sanitize -j"$INHAND_JOBS"
  ctest --preset sanitize -j"$INHAND_JOBS"
fi
