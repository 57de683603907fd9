#!/usr/bin/env bash
# Sets up a Debian bookworm machine for inhand and builds everything:
#   1. installs the Debian packages that are missing (apt-get; needs root or sudo),
#   2. configures the CMake build in build/ (Release) and builds it,
#   3. makes build/python/ (the Python modules) importable by /usr/bin/python3.
# Idempotent: a second run installs nothing and rebuilds only what changed.
# Sourced or run by scripts/run_demo.sh and scripts/run_tests.sh.
set -euo pipefail

INHAND_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
INHAND_BUILD_DIR=${INHAND_BUILD_DIR:-$INHAND_ROOT/build}
INHAND_JOBS=${INHAND_JOBS:-2}

# Everything the library, its tests, benchmarks and examples need.
packages=(
  build-essential cmake
  libeigen3-dev          # the one dependency of the headers
  libgtest-dev           # unit tests
  libbenchmark-dev       # benchmarks
  libsimbody-dev         # simulation harness (examples, end-to-end tests)
  liborocos-kdl-dev      # cross-checks and benchmarks against KDL
  python3-matplotlib     # the demo's plots (scripts/plot_results.py, run by Debian's /usr/bin/python3)
  libmujoco-dev          # the second physics engine (sim/src/mujoco_engine.cpp, --engine mujoco)
  python3-pil            # the run's animation (scripts/render_run.py writes a GIF)
  liburdfdom-dev         # the optional URDF loader (inhand/io) and its tests
  libcli11-dev           # the applications' command lines (apps/, sim/)
  nlohmann-json3-dev     # the applications' summary.json (writing and reading)
  doxygen                # the API reference (CMake target inhand_docs)
  pkgconf                # the pkg-config packaging test
  clang libclang-rt-14-dev  # the libFuzzer target and its corpus replay
  clang-format-14        # the style check (scripts/check_format.sh, ctest style.clang_format)
  xvfb xauth             # a virtual display for the --visualize test (xvfb-run)
  pybind11-dev python3-pybind11 python3-dev  # the Python modules (python/)
  python3-numpy python3-pytest               # their arrays and their tests
  python3-distributed    # campaigns on a Dask cluster (python3 -m inhand_sim.campaign)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
if [ "${#missing[@]}" -gt 0 ]; then
  echo "inhand setup: installing ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S "$INHAND_ROOT" -B "$INHAND_BUILD_DIR" -DCMAKE_BUILD_TYPE=Release
cmake --build "$INHAND_BUILD_DIR" -j"$INHAND_JOBS"

# The Python modules of build/python/ importable by Debian's /usr/bin/python3
# (import inhand, inhand_sim): a .pth file in its site directory names the
# build tree, as an editable install does.
if compgen -G "$INHAND_BUILD_DIR/python/inhand.*.so" >/dev/null; then
  site=$(/usr/bin/python3 -c 'import sysconfig; print(sysconfig.get_path("platlib"))')
  pth="$site/inhand-build.pth"
  if [ "$(cat "$pth" 2>/dev/null)" != "$INHAND_BUILD_DIR/python" ]; then
    if "${sudo_cmd[@]}" mkdir -p "$site" && echo "$INHAND_BUILD_DIR/python" | "${sudo_cmd[@]}" tee "$pth" >/dev/null; then
      echo "inhand setup: /usr/bin/python3 imports inhand and inhand_sim from $INHAND_BUILD_DIR/python ($pth)"
    else
      echo "inhand setup: could not write $pth; set PYTHONPATH=$INHAND_BUILD_DIR/python"
    fi
  fi
fi
