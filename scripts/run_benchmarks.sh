#!/usr/bin/env bash
# The benchmark command: set up the machine, build (Release), run every
# library benchmark program (Google Benchmark; repetitions, medians) with JSON
# output into results/benchmarks/, then print the tables (families, KDL
# ratios, step() latency and headroom, scaling, allocations) and write the
# scaling plot: scripts/bench_report.py. docs/performance.md holds a run.
# Environment: INHAND_BENCH_MIN_TIME (default 0.2 s per benchmark),
# INHAND_BENCH_REPETITIONS (default 3); extra arguments go to every program
# (e.g. --benchmark_filter=Step).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
out=${INHAND_RESULTS_DIR:-$INHAND_ROOT/results}/benchmarks
mkdir -p "$out"
rm -f "$out"/bench_*.json
for name in kinematics ik control controller scaling kdl; do
  program="$INHAND_BUILD_DIR/benchmarks/bench_$name"
  if [ ! -x "$program" ]; then
    echo "run_benchmarks: $program not built (see the CMake output)" >&2
    continue
  fi
  echo "== bench_$name"
  "$program" --benchmark_min_time="${INHAND_BENCH_MIN_TIME:-0.2}" \
    --benchmark_repetitions="${INHAND_BENCH_REPETITIONS:-3}" --benchmark_report_aggregates_only=true \
    --benchmark_out="$out/bench_$name.json" --benchmark_out_format=json "$@"
done
/usr/bin/python3 "$INHAND_ROOT/scripts/bench_report.py" "$out" | tee "$out/report.md"
