// The files `apfstar bench` writes: bench.json, bench.csv, runs.csv and bench.md.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "apfstar/bench/bench_report.hpp"

namespace apfstar {

/// bench.json (keys in a fixed order).
[[nodiscard]] nlohmann::ordered_json bench_json(const BenchReport& report);
/// One line per row: the JSON row's fields, in its order; empty cells for nulls.
[[nodiscard]] std::string bench_csv(const BenchReport& report);
/// One line per run (scene, kind, planner, repeat, status, success, ...).
[[nodiscard]] std::string bench_runs_csv(const BenchReport& report);
/// The tables (per kind, then overall) and the targets section, as Markdown.
[[nodiscard]] std::string bench_markdown(const BenchReport& report);

}  // namespace apfstar
