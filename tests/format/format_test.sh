#!/usr/bin/env bash
# Every C++ file of the repository is formatted as .clang-format says (clang-format 14, Debian's).
# Fails naming each file that differs and how to fix it; exit 77 (skipped) without clang-format.
# Usage: format_test.sh SOURCE_DIR
set -euo pipefail
cd "$1"
if ! command -v clang-format >/dev/null 2>&1; then
  echo "*** SKIPPED: clang-format is not installed (run ./scripts/setup.sh)" >&2
  exit 77
fi
# The tracked files in a clone; every C++ file under the source folders in an unpacked copy.
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files -- '*.cpp' '*.hpp')
else
  mapfile -t files < <(find src include apps bench tests fuzz examples python \( -name '*.cpp' -o -name '*.hpp' \))
fi
bad=()
for f in "${files[@]}"; do
  [ -f "$f" ] || continue
  if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then bad+=("$f"); fi
done
if [ "${#bad[@]}" -gt 0 ]; then
  echo "format_test: ${#bad[@]} of ${#files[@]} files differ from .clang-format:" >&2
  printf '  %s\n' "${bad[@]}" >&2
  echo "fix: clang-format -i ${bad[*]}" >&2
  exit 1
fi
echo "format_test: all ${#files[@]} C++ files match .clang-format"
