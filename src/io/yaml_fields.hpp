// Strict, located reading of YAML fields: every error names the file, the key path and the line.
// Internal to src/io.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apfstar/core/error.hpp"
#include "apfstar/core/types.hpp"

namespace apfstar::io {

/// Where a node sits: "FILE: key.path (line N)".
class Field {
 public:
  Field(std::string file, std::string path, YAML::Node node)
      : file_(std::move(file)), path_(std::move(path)), node_(std::move(node)) {}

  [[nodiscard]] const YAML::Node& node() const { return node_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] std::string where() const;
  [[noreturn]] void fail(const std::string& what) const;

  [[nodiscard]] bool has(const std::string& key) const;
  [[nodiscard]] Field operator[](const std::string& key) const;  ///< required key
  [[nodiscard]] Field at(std::size_t index) const;
  [[nodiscard]] std::size_t size() const;  ///< requires a sequence
  /// Rejects keys outside `allowed` (a typo must not be silently ignored).
  void only_keys(std::initializer_list<const char*> allowed) const;
  void require_map() const;
  /// A mapping's key as text; a key that is itself a list or mapping is an error.
  [[nodiscard]] std::string key_text(const YAML::Node& key) const;

  [[nodiscard]] double number() const;  ///< finite number (0 or normal: subnormals are refused)
  [[nodiscard]] double positive() const;
  /// A coordinate or signed length in metres: a number within +-kMaxCellLengthM.
  [[nodiscard]] double length_m() const;
  /// A positive length or radius in metres, at most kMaxCellLengthM.
  [[nodiscard]] double positive_length_m() const;
  /// A point in metres: 3 numbers, each within +-kMaxCellLengthM.
  [[nodiscard]] Vec3 point_m() const;
  [[nodiscard]] int integer(int min_value, int max_value) const;
  [[nodiscard]] bool boolean() const;
  [[nodiscard]] std::string text() const;
  [[nodiscard]] std::vector<double> numbers(std::size_t expected_count) const;
  [[nodiscard]] Vec3 vec3() const { return vector<3>(); }
  template <int N>
  [[nodiscard]] Eigen::Matrix<double, N, 1> vector() const {
    const std::vector<double> v = numbers(N);
    Eigen::Matrix<double, N, 1> out;
    for (int i = 0; i < N; ++i) out[i] = v[static_cast<std::size_t>(i)];
    return out;
  }

 private:
  std::string file_;
  std::string path_;
  YAML::Node node_;
};

/// A rotation as [w, x, y, z]: of length 1 within 1e-6 (printed values rounded to 7 digits pass;
/// anything farther is a mistake, refused rather than normalised silently), normalised.
[[nodiscard]] Eigen::Quaterniond unit_quaternion(const Field& f);

/// Runs a reader; a yaml-cpp exception that escapes the field checks (a last line of defence)
/// becomes an InputError naming the file and line, never a crash.
template <typename F>
auto guard_yaml(const std::string& name, F&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const YAML::Exception& e) {
    throw InputError(name + ": malformed YAML or JSON (line " + std::to_string(e.mark.line + 1) + "): " + e.msg);
  }
}

/// The largest coordinate, length or radius (m) a scenario or robot file may give: far beyond any
/// robot cell, and small enough that squared distances never overflow (docs/file-formats.md).
inline constexpr double kMaxCellLengthM = 1000.0;

/// Largest file any reader accepts (checked before reading, and while reading a pipe).
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{64} << 20;
/// Largest YAML or JSON text parsed (yaml-cpp holds ~90 bytes per byte of text).
inline constexpr std::size_t kMaxYamlBytes = std::size_t{16} << 20;

/// The whole file as text; unreadable, absent, folder or oversized files raise InputError.
[[nodiscard]] std::string read_text_file(const std::string& file);
/// Parses a whole YAML (or JSON) file; unreadable or malformed files raise InputError.
[[nodiscard]] Field load_yaml_file(const std::string& file);
/// Parses YAML (or JSON) text; a key given twice in any mapping is an error naming it and its line.
[[nodiscard]] Field parse_yaml_text(const std::string& text, const std::string& name);
/// Parses JSON text with nlohmann-json, refusing a key given twice in any object (InputError
/// naming the key path and its line). Syntax errors raise nlohmann::json::parse_error.
[[nodiscard]] nlohmann::json parse_json_unique_keys(const std::string& text, const std::string& name);

}  // namespace apfstar::io
