#!/usr/bin/env bash
# Line coverage of inhand's headers by the fuzz corpus (tests/fuzz/corpus): builds
# the corpus replay with clang's source-based coverage, runs every input once and
# prints llvm-cov's per-file report for include/inhand/ (docs/notes/fuzzing.md
# quotes it). Needs clang and llvm-cov/llvm-profdata (Debian: clang, llvm-14).
#   bash scripts/fuzz_coverage.sh
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$root/build-fuzz-cov
mkdir -p "$build"
flags=(-std=c++17 -O1 -fprofile-instr-generate -fcoverage-mapping -I"$root/include" -I/usr/include/eigen3)
clang++ "${flags[@]}" "$root/tests/fuzz/fuzz_step.cpp" "$root/tests/fuzz/replay_main.cpp" -o "$build/replay_cov"
LLVM_PROFILE_FILE="$build/corpus.profraw" "$build/replay_cov" "$root/tests/fuzz/corpus"
llvm-profdata merge -sparse "$build/corpus.profraw" -o "$build/corpus.profdata"
llvm-cov report "$build/replay_cov" -instr-profile="$build/corpus.profdata" \
  "$root"/include/inhand/control/*.hpp "$root"/include/inhand/ik/*.hpp \
  "$root"/include/inhand/kinematics/*.hpp "$root"/include/inhand/core/*.hpp
