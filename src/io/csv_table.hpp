// CSV files of numbers (path.csv, trajectory.csv): a header line, then rows of one finite number
// per header column. Every error names the file, the line and the column. Internal to src/io.
#pragma once

#include <cstddef>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace apfstar::io {

/// `s` without surrounding spaces, tabs and line ends.
[[nodiscard]] std::string_view trimmed(std::string_view s);

/// The pieces of `s` between `sep`s (empty pieces kept; one piece when there is none).
[[nodiscard]] std::vector<std::string> split(const std::string& s, char sep);

/// The whole of `text` as a finite number, with no surrounding whitespace; false otherwise.
[[nodiscard]] bool parse_finite(std::string_view text, double& v);

/// What the readers differ in; the messages are the same.
struct CsvLayout {
  std::string file;            ///< the name every error begins with
  std::string header;          ///< "c1,c2,...": its cells name the columns in errors
  bool header_prefix = false;  ///< accept a header line that only begins with `header`
  bool trim = false;           ///< trim whitespace around lines and cells (else only a '\r')
  std::size_t max_rows = 0;
};

/// Reads the rows one at a time, so that a caller's own check of a row (times that increase)
/// fails before a later line does. A malformed line throws InputError.
class CsvTable {
 public:
  CsvTable(const std::string& text, CsvLayout layout);

  /// Moves to the next row; false at the end (an error if the text had no header).
  [[nodiscard]] bool next();
  [[nodiscard]] std::span<const double> row() const { return values_; }
  /// "FILE: line N" of the current row.
  [[nodiscard]] std::string where() const;

 private:
  CsvLayout layout_;
  std::vector<std::string> columns_;
  std::istringstream in_;
  std::string line_;
  std::vector<std::string_view> cells_;
  std::vector<double> values_;
  int line_no_ = 0;
  std::size_t rows_ = 0;
  bool seen_header_ = false;
};

}  // namespace apfstar::io
