#!/usr/bin/env bash
# Fails (exit 1) when a C++ file of the project differs from what clang-format
# (Debian's clang-format-14, style in .clang-format) makes of it, and prints the
# files and the first lines of their diffs. Run by ctest as style.clang_format.
# Usage: scripts/check_format.sh [--fix]   (--fix rewrites the files in place)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
clang_format=${CLANG_FORMAT:-$(command -v clang-format-14 || command -v clang-format || true)}
if [ -z "$clang_format" ]; then
  echo "check_format: clang-format-14 not found (Debian: apt-get install clang-format-14)" >&2
  exit 2
fi
mapfile -t files < <(git ls-files -- '*.hpp' '*.cpp' '*.h' '*.cc' ':!:tests/fuzz/corpus/*' 2>/dev/null ||
                     find include sim apps examples tests benchmarks -name '*.[ch]pp')
if [ "${1:-}" = "--fix" ]; then
  "$clang_format" -i "${files[@]}"
  exit 0
fi
bad=0
for f in "${files[@]}"; do
  [ -f "$f" ] || continue
  if ! diff_out=$("$clang_format" "$f" | diff -u "$f" - ); then
    echo "check_format: $f is not clang-formatted:"
    printf '%s\n' "$diff_out" | head -20
    bad=$((bad + 1))
  fi
done
if [ "$bad" -gt 0 ]; then
  echo "check_format: $bad of ${#files[@]} files differ; scripts/check_format.sh --fix formats them" >&2
  exit 1
fi
echo "check_format: ${#files[@]} files clang-formatted"
