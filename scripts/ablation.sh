#!/usr/bin/env bash
# The ablation table of docs/planners.md ("Variants"): `apfstar bench` on the generated bench
# scenes with the robust method, with each of its departures from the paper switched back to the
# paper's value alone, and with variant=paper. Measures the planners' own paths (--raw).
# The budget is in iterations (MAX_ITERATIONS), with a time limit far above it, so that the counts
# do not depend on the machine's load.
# Usage: scripts/ablation.sh   (COUNT=20 SEED=7 MAX_ITERATIONS=5000 TIME_LIMIT_S=60 BINARY=build/release/apfstar)
# Writes out/ablation/<config>/bench.json and prints the markdown table on stdout.
set -euo pipefail
cd "$(dirname "$0")/.."
count="${COUNT:-20}"
seed="${SEED:-7}"
limit="${TIME_LIMIT_S:-60}"
iterations="${MAX_ITERATIONS:-5000}"
binary="${BINARY:-build/release/apfstar}"
out=out/ablation
mkdir -p "$out"

# name | planner | settings (space-separated KEY=VALUE)
configs=(
  "robust|apf-astar|"
  "surface_distances=0|apf-astar|surface_distances=0"
  "repel_links=0|apf-astar|repel_links=0"
  "repel_self=0|apf-astar|repel_self=0"
  "normalised_step=0|apf-astar|normalised_step=0"
  "astar_full_neighbourhood=1|apf-astar|astar_full_neighbourhood=1"
  "astar_weight=1|apf-astar|astar_weight=1"
  "straight_line_finish=0|apf-astar|straight_line_finish=0"
  "fallback_after_failed_escapes=0|apf-astar|fallback_after_failed_escapes=0"
  "variant=paper|apf-astar|variant=paper"
  "robust|apf|"
  "surface_distances=0|apf|surface_distances=0"
  "classical_jacobian=0|apf|classical_jacobian=0"
  "variant=paper|apf|variant=paper"
)
if [ "${TABLE_ONLY:-0}" = 1 ]; then configs=(); fi  # re-print the table of the last run
for c in "${configs[@]}"; do
  IFS='|' read -r name planner settings <<<"$c"
  dir="$out/$planner-${name//=/-}"
  args=(--set "max_iterations=$iterations")
  for kv in $settings; do args+=(--set "$kv"); done
  status=0
  "$binary" bench --count "$count" --seed "$seed" --planners "$planner" --time-limit-s "$limit" --raw --quiet \
    --out "$dir" "${args[@]}" >/dev/null || status=$?
  if [ "$status" -gt 1 ]; then
    echo "ablation: apfstar bench failed for $planner $name (exit $status)" >&2
    exit "$status"
  fi
  echo "$name|$planner|$dir" >>"$out/configs.txt.new"
done
[ -f "$out/configs.txt.new" ] && mv "$out/configs.txt.new" "$out/configs.txt"

python3 - "$out/configs.txt" "$count" "$seed" "$limit" "$iterations" <<'PY'
import json, statistics, sys
configs = [line.rstrip("\n").split("|") for line in open(sys.argv[1], encoding="utf-8")]
count, seed, limit, iterations = sys.argv[2:6]
kinds = None
print(f"`scripts/ablation.sh`: `apfstar bench --count {count} --seed {seed} --time-limit-s {limit} --raw "
      f"--set max_iterations={iterations}`, "
      "one departure switched at a time (success per kind; over all kinds the median planning time, the "
      "median raw flange path of the successes and the median target error of all runs).\n")
rows = []
for name, planner, folder in configs:
    j = json.load(open(folder + "/bench.json", encoding="utf-8"))
    runs = j["runs"]
    if kinds is None:
        kinds = list(dict.fromkeys(r["kind"] for r in runs))
        print("| planner | setting | " + " | ".join(kinds) + " | all | median time (s) | median path (m) | median target error (m) |")
        print("|---|---|" + "---:|" * (len(kinds) + 4))
    cells = []
    for k in kinds:
        ks = [r for r in runs if r["kind"] == k]
        cells.append(f"{sum(r['success'] for r in ks)}/{len(ks)}")
    ok = [r for r in runs if r["success"]]
    t = statistics.median(r["time_s"] for r in runs)
    p = statistics.median(r["path_length_m"] for r in ok) if ok else float("nan")
    e = statistics.median(r["target_error_m"] for r in runs)
    print(f"| {planner} | {name} | " + " | ".join(cells) + f" | {len(ok)}/{len(runs)} | {t:.3g} | {p:.3f} | {e:.3g} |")
PY
