#!/usr/bin/env bash
# Fuzzes HierarchicalController::step() with libFuzzer (clang, ASan + UBSan) for
# SECONDS (default 1800), starting from tests/fuzz/corpus, then merges the inputs
# that add coverage back into tests/fuzz/corpus (minimised). Crashes, if any, land
# in results/fuzz/artifacts/ and the run fails; the log is results/fuzz/fuzz.log.
#   bash scripts/run_fuzzer.sh [SECONDS]
# Needs clang and libclang-rt-14-dev (scripts/setup.sh installs both).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-1800}
out=$root/results/fuzz
build=$root/build-fuzz
mkdir -p "$out/artifacts" "$out/corpus"
cmake -S "$root/tests/fuzz" -B "$build" -DCMAKE_CXX_COMPILER=clang++ > /dev/null
cmake --build "$build" -j"${INHAND_JOBS:-2}"
cp -n "$root"/tests/fuzz/corpus/* "$out/corpus/" 2>/dev/null || true
# fork mode: one worker per job, keeps going after a crash so the whole run is used.
"$build/fuzz_step" -fork="${INHAND_FUZZ_JOBS:-1}" -ignore_crashes=1 -max_total_time="$seconds" \
  -artifact_prefix="$out/artifacts/" "$out/corpus" 2>&1 | tee "$out/fuzz.log" | grep -E "^#[0-9]+: cov|INFO: fuzzed|crash" || true
"$build/fuzz_step" -merge=1 "$root/tests/fuzz/corpus" "$out/corpus" > "$out/merge.log" 2>&1
grep -E "MERGE-OUTER: [0-9]+ new files" "$out/merge.log" || true
echo "corpus: $(ls "$root/tests/fuzz/corpus" | wc -l) inputs in tests/fuzz/corpus"
if ls "$out"/artifacts/crash-* > /dev/null 2>&1; then
  echo "run_fuzzer: crashes found, see $out/artifacts/ (replay: $build/fuzz_step FILE)"
  exit 1
fi
