#!/usr/bin/env bash
# clang-tidy with the repository's .clang-tidy (naming rules and a few bugprone checks; every
# finding is an error) on the C++ sources changed since a base revision, with the compile
# commands of build/release (configured first when missing).
# Usage: scripts/tidy.sh [BASE]   the .cpp files changed since BASE's merge base with HEAD, plus
#                                 uncommitted changes, and for a changed header under include/
#                                 its .cpp under src/ (default BASE: origin/main, or HEAD~1 when
#                                 origin/main is missing or already holds HEAD, as in CI on main)
#        scripts/tidy.sh --all    every source in the compile database (minutes: not for CI)
# A shallow or single-commit clone without BASE has no parent to compare with: then it says so
# and checks nothing. CLANG_TIDY overrides the clang-tidy binary.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
tidy=${CLANG_TIDY:-clang-tidy}
if ! command -v "$tidy" >/dev/null 2>&1; then
  echo "tidy: $tidy not found (Debian: apt-get install clang-tidy; ./scripts/setup.sh installs it)" >&2
  exit 1
fi
db=build/release
# The sources the compile database knows, relative to the root (generated ones left out).
known_sources() {
  [ -f "$db/compile_commands.json" ] || cmake --preset release >/dev/null
  grep -o '"file": "[^"]*"' "$db/compile_commands.json" | sed -e 's/^"file": "//' -e 's/"$//' \
    -e "s#^$root/##" | grep -v '^build/' | sort -u
}
commit_exists() { git rev-parse --verify -q "$1^{commit}" >/dev/null; }

if [ "${1:-}" = "--all" ]; then
  files=$(known_sources)
  echo "tidy: every source ($(echo "$files" | wc -l) files)"
else
  base=${1:-}
  if [ -z "$base" ]; then
    if commit_exists origin/main && [ "$(git merge-base origin/main HEAD)" != "$(git rev-parse HEAD)" ]; then
      base=origin/main
    elif commit_exists HEAD~1; then
      base=HEAD~1
    else
      why="HEAD has no parent here"
      [ "$(git rev-parse --is-shallow-repository)" = true ] && why="a shallow clone: HEAD's parent was not fetched"
      echo "tidy: skipped: no base revision to compare with ($why); pass one, or --all"
      exit 0
    fi
  fi
  commit_exists "$base" || { echo "tidy: no such revision: $base" >&2; exit 2; }
  if ! from=$(git merge-base "$base" HEAD); then
    echo "tidy: skipped: $base and HEAD share no history here (a shallow clone?); pass another base, or --all"
    exit 0
  fi
  changed=$( (git diff --name-only --diff-filter=ACMR "$from"; git ls-files --others --exclude-standard) | sort -u)
  # A header under include/apfstar/ is checked through its .cpp under src/ (any other .cpp that
  # includes it is checked only when changed itself).
  candidates=$(echo "$changed" | sed -n -e '/\.cpp$/p' -e 's#^include/apfstar/\(.*\)\.hpp$#src/\1.cpp#p' | sort -u)
  files=$(comm -12 <(echo "$candidates") <(known_sources))
  echo "tidy: the sources changed since $(git rev-parse --short "$from") ($base): $(echo "$files" | grep -c . || true) files"
fi
if [ -z "$files" ]; then
  echo "tidy: nothing to check"
  exit 0
fi

# The tests are compiled with g++'s precompiled header (-include .../cmake_pch.hxx, beside its
# .gch), which clang cannot read: a copy of the database includes copies of the headers instead,
# which clang then parses as text.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp "$db/compile_commands.json" "$tmp/compile_commands.json"
n=0
for pch in $(grep -o -- '-include [^ ]*/cmake_pch\.hxx' "$db/compile_commands.json" | sed 's/^-include //' | sort -u); do
  n=$((n + 1))
  cp "$pch" "$tmp/pch$n.hxx"
  sed -i "s#-include $pch #-include $tmp/pch$n.hxx #g" "$tmp/compile_commands.json"
done

# Compiler warnings are g++'s business (clang's differ): -Wno-everything leaves the checks alone.
jobs=$(nproc 2>/dev/null || echo 2)
status=0
echo "$files" | sed "s#^#$root/#" | xargs -P "$jobs" -n 1 "$tidy" -p "$tmp" --quiet --extra-arg=-Wno-everything \
  >"$tmp/out.txt" 2>&1 || status=$?
grep -v -e '^[0-9]* warnings\? generated\.$' -e '^Suppressed [0-9]* warnings' \
  -e '^Use -header-filter=' "$tmp/out.txt" || true
if [ "$status" -ne 0 ]; then
  echo "tidy: FAILED (findings above; .clang-tidy holds the rules)" >&2
  exit 1
fi
echo "tidy: clean"
