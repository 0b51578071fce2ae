#!/usr/bin/env bash
# Builds the Python module (release preset) and runs a script with it, on the interpreter the module
# is built for (Debian's /usr/bin/python3 unless the build was configured with another
# Python3_EXECUTABLE). Usage: scripts/python.sh SCRIPT.py [ARGS...]   (docs/python.md)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
[ $# -ge 1 ] || { echo "usage: scripts/python.sh SCRIPT.py [ARGS...]" >&2; exit 2; }
"$root/scripts/build.sh" release apfstar_python >&2
python="$(sed -n 's/^Python3_EXECUTABLE:FILEPATH=//p' "$root/build/release/CMakeCache.txt")"
PYTHONPATH="$root/build/release/python${PYTHONPATH:+:$PYTHONPATH}" exec "${python:-/usr/bin/python3}" "$@"
