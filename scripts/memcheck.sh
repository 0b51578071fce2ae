#!/usr/bin/env bash
# Runs the command-line tests (the cli_* test programs, which spawn the apfstar binary) with every
# apfstar run under valgrind memcheck. A memory error or a definite or possible leak makes that
# run exit 99, which fails its test; valgrind's reports go to build/memcheck/vg.PID.log.
# Usage: scripts/memcheck.sh [gtest filter]   (default: every test of every cli_* program)
set -euo pipefail
cd "$(dirname "$0")/.."
filter="${1:-*}"
programs=$(for f in tests/cli/cli_*_test.cpp; do basename "$f" .cpp; done)
./scripts/build.sh release apfstar $programs >/dev/null
logs="$PWD/build/memcheck"
rm -rf "$logs"
mkdir -p "$logs"
export APFSTAR_WRAPPER="valgrind -q --tool=memcheck --error-exitcode=99 --leak-check=full \
--errors-for-leak-kinds=definite,possible --show-leak-kinds=definite,possible --num-callers=30 \
--log-file=$logs/vg.%p.log"
start=$(date +%s)
status=0
cd build/release/tests  # where ctest runs them
for t in $programs; do
  t="./$t"
  echo "memcheck: $t"
  "$t" --gtest_filter="$filter" --gtest_brief=1 >"$logs/$(basename "$t").out" 2>&1 || {
    status=1
    echo "memcheck: $t FAILED (see $logs/$(basename "$t").out)"
    grep -E '^\[  FAILED  \]|Failure|error' "$logs/$(basename "$t").out" | head -20 || true
  }
done
end=$(date +%s)
runs=$(find "$logs" -name 'vg.*.log' | wc -l)
reports=$(find "$logs" -name 'vg.*.log' -size +0 | wc -l)
echo "memcheck: $runs apfstar runs under valgrind in $((end - start)) s; $reports with a report (in $logs)"
if [ "$reports" -gt 0 ]; then
  find "$logs" -name 'vg.*.log' -size +0 | head -3 | xargs -r head -60
  status=1
fi
exit $status
