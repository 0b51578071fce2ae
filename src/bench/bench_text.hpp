// Number formatting shared by the bench's statistics and writers (private to src/bench).
#pragma once

#include <charconv>
#include <cstdio>
#include <string>

namespace apfstar::bench_text {

inline std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

/// Shortest text that reads back exactly (CSV).
inline std::string exact(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

inline std::string percent(double fraction) { return fmt("%.1f%%", 100.0 * fraction); }

}  // namespace apfstar::bench_text
