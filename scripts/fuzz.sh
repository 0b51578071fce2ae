#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for SECONDS (default 600).
# Usage: scripts/fuzz.sh [SECONDS] [target...]   targets: scenario robot path cli urdf
# New inputs go to build/fuzz/corpus/NAME (the committed seeds in fuzz/corpus/NAME are not
# touched); crashes are written to build/fuzz/crash-NAME-* and make the script fail.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-600}"
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(scenario robot path cli urdf)
CXX=clang++ cmake -S . -B build/fuzz -DAPFSTAR_FUZZ=ON -DAPFSTAR_SANITIZE=ON -DAPFSTAR_BUILD_TESTS=OFF \
  -DAPFSTAR_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build/fuzz -j"$(nproc)" --target $(printf '%s_fuzz ' "${targets[@]}")
status=0
for t in "${targets[@]}"; do
  mkdir -p "build/fuzz/corpus/$t"
  echo "fuzz: $t for ${seconds}s"
  if ! "build/fuzz/fuzz/${t}_fuzz" "build/fuzz/corpus/$t" "fuzz/corpus/$t" -max_total_time="$seconds" \
      -max_len=65536 -artifact_prefix="build/fuzz/crash-$t-" -print_final_stats=1 2>"build/fuzz/$t.log"; then
    echo "fuzz: $t FOUND A CRASH, see build/fuzz/$t.log and build/fuzz/crash-$t-*"
    status=1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "build/fuzz/$t.log" || true
done
exit $status
