#!/usr/bin/env bash
# The installed package (issue 15): cmake --install into a fresh prefix, then, from another folder,
# the installed apfstar reproduces the paper, and examples/consumer builds against the package
# and prints Experiment II's certified path.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$(cd "$1" && pwd)"
src="$(cd "$2" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
for f in bin/apfstar include/apfstar/registry/planners.hpp lib/cmake/apfstar/apfstarConfig.cmake \
         share/apfstar/scenarios/paper-experiment-2.yaml share/apfstar/robots/irb120.yaml; do
  [ -e "$prefix/$f" ] || { echo "install_test: $f was not installed" >&2; exit 1; }
done

mkdir "$work/elsewhere"
cd "$work/elsewhere"
"$prefix/bin/apfstar" paper --quiet --repeats 1 --out paper >/dev/null
[ -s paper/paper.json ] || { echo "install_test: the installed apfstar paper wrote no paper.json" >&2; exit 1; }
"$prefix/bin/apfstar" plan "$prefix/share/apfstar/scenarios/paper-experiment-2.yaml" --no-view --out exp2 >/dev/null

cmake -S "$src/examples/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/consumer" -j2 >/dev/null
out="$("$work/consumer/plan_experiment_2" "$prefix/share/apfstar/scenarios/paper-experiment-2.yaml")"
echo "$out"
grep -q "certified collision-free: yes" <<<"$out" || { echo "install_test: the consumer's path is not certified" >&2; exit 1; }
echo "install_test: ok"
