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
# The Python module, when the build has it: installed where the prefix's python3 finds it
# (PREFIX/lib/python3.X/dist-packages for Debian's; docs/python.md), imported from elsewhere, with
# its data from PREFIX/share/apfstar.
if [ -d "$build/python/apfstar" ]; then
  python="$(sed -n 's/^Python3_EXECUTABLE:FILEPATH=//p' "$build/CMakeCache.txt")"
  site="$(sed -n 's/^APFSTAR_PYTHON_INSTALL_DIR:STRING=//p' "$build/CMakeCache.txt")"
  [ -e "$prefix/$site/apfstar/__init__.py" ] && [ -e "$prefix/$site/apfstar/__init__.pyi" ] ||
    { echo "install_test: the Python package was not installed in $prefix/$site" >&2; exit 1; }
  out="$(PYTHONPATH="$prefix/$site" "$python" "$src/examples/python/plan_experiment_2.py")"
  echo "$out" | head -3
  grep -q "certified collision-free: yes" <<<"$out" || { echo "install_test: the Python example's path is not certified" >&2; exit 1; }
  PYTHONPATH="$prefix/$site" "$python" -c "
import apfstar, sys
assert apfstar.__file__.startswith('$prefix/'), apfstar.__file__
assert apfstar.data_path('scenarios/paper-experiment-2.yaml').startswith('$prefix/share/apfstar/'), apfstar.data_path('scenarios')
" || { echo "install_test: the installed module is not the one imported, or its data is not the prefix's" >&2; exit 1; }
fi
echo "install_test: ok"
