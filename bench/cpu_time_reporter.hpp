// A console reporter that also keeps each run's CPU time, for the benchmark programs that print
// ratios against a baseline (FCL) measured in the same process.
#pragma once

#include <benchmark/benchmark.h>

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace apfstar::bench {

class CpuTimeReporter : public benchmark::ConsoleReporter {
 public:
  CpuTimeReporter() : benchmark::ConsoleReporter(OO_Tabular) {}  // no colour codes in logs

  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.error_occurred || run.run_type != Run::RT_Iteration || run.iterations == 0) continue;
      cpu_s_[run.benchmark_name()] = run.cpu_accumulated_time / static_cast<double>(run.iterations);
    }
    ConsoleReporter::ReportRuns(runs);
  }

  /// CPU seconds per iteration of the benchmark `name` (with its arguments, as printed); 0 when it
  /// did not run.
  [[nodiscard]] double cpu_s(const std::string& name) const {
    const auto it = cpu_s_.find(name);
    return it == cpu_s_.end() ? 0.0 : it->second;
  }
  /// CPU ns per query of a benchmark whose every iteration runs `queries` queries.
  [[nodiscard]] double ns_per_query(const std::string& name, std::size_t queries) const {
    return cpu_s(name) * 1e9 / static_cast<double>(queries);
  }

 private:
  std::map<std::string, double> cpu_s_;
};

/// The main() of a benchmark program that prints ratios: runs the benchmarks the command line
/// selects through a CpuTimeReporter, then summary(reporter). Exit 1 on unknown arguments.
template <class Summary>
int run_and_summarize(int argc, char** argv, Summary&& summary) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  CpuTimeReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  summary(reporter);
  benchmark::Shutdown();
  return 0;
}

}  // namespace apfstar::bench
