#include "csv_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <utility>

#include "apfstar/core/error.hpp"

namespace apfstar::io {
std::string_view trimmed(std::string_view s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string_view::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

namespace {

void split(std::string_view s, std::vector<std::string_view>& out) {
  out.clear();
  for (;;) {
    const auto comma = s.find(',');
    out.push_back(s.substr(0, comma));
    if (comma == std::string_view::npos) return;
    s.remove_prefix(comma + 1);
  }
}

}  // namespace

bool parse_finite(std::string_view text, double& v) {
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v);
  return r.ec == std::errc() && r.ptr == end && std::isfinite(v);
}

CsvTable::CsvTable(const std::string& text, CsvLayout layout) : layout_(std::move(layout)), in_(text) {
  split(layout_.header, cells_);
  columns_.assign(cells_.begin(), cells_.end());
  values_.resize(columns_.size());
}

std::string CsvTable::where() const { return layout_.file + ": line " + std::to_string(line_no_); }

bool CsvTable::next() {
  while (std::getline(in_, line_)) {
    ++line_no_;
    std::string_view line = line_;
    if (layout_.trim) {
      line = trimmed(line);
    } else if (!line.empty() && line.back() == '\r') {
      line.remove_suffix(1);
    }
    if (line.empty()) continue;
    if (!seen_header_) {
      if (layout_.header_prefix ? !line.starts_with(layout_.header) : line != layout_.header)
        throw InputError(where() + ": expected the header '" + layout_.header + "'");
      seen_header_ = true;
      continue;
    }
    if (rows_ >= layout_.max_rows)
      throw InputError(layout_.file + ": more than " + std::to_string(layout_.max_rows) + " rows");
    // Counted before splitting: a hostile line of millions of commas allocates nothing.
    const auto n_cells = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
    if (n_cells != columns_.size()) {
      throw InputError(where() + ": expected " + std::to_string(columns_.size()) + " values, got " +
                       std::to_string(n_cells));
    }
    split(line, cells_);
    for (std::size_t c = 0; c < cells_.size(); ++c) {
      if (!parse_finite(layout_.trim ? trimmed(cells_[c]) : cells_[c], values_[c])) {
        throw InputError(where() + ", column " + columns_[c] + ": '" + std::string(cells_[c]) +
                         "' is not a finite number");
      }
    }
    ++rows_;
    return true;
  }
  if (!seen_header_) throw InputError(layout_.file + ": empty file, expected the header '" + layout_.header + "'");
  return false;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  for (;;) {
    const auto next = s.find(sep, pos);
    out.push_back(s.substr(pos, next == std::string::npos ? std::string::npos : next - pos));
    if (next == std::string::npos) return out;
    pos = next + 1;
  }
}

}  // namespace apfstar::io
