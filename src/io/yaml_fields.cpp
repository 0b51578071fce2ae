#include "yaml_fields.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "apfstar/core/number_text.hpp"

namespace apfstar::io {

std::string Field::where() const {
  const YAML::Mark m = node_.Mark();
  if (path_.empty() && m.line < 0) return file_;  // a value from the command line
  std::string s = file_ + ": " + (path_.empty() ? std::string("(top level)") : path_);
  if (m.line >= 0) s += " (line " + std::to_string(m.line + 1) + ")";
  return s;
}

void Field::fail(const std::string& what) const { throw InputError(where() + ": " + what); }

bool Field::has(const std::string& key) const { return node_.IsMap() && node_[key]; }

Field Field::operator[](const std::string& key) const {
  require_map();
  const std::string sub = path_.empty() ? key : path_ + "." + key;
  const YAML::Node child = node_[key];
  if (!child) fail("missing required key '" + key + "'");
  return Field(file_, sub, child);
}

Field Field::at(std::size_t index) const {
  return Field(file_, path_ + "[" + std::to_string(index) + "]", node_[index]);
}

std::size_t Field::size() const {
  if (!node_.IsSequence()) fail("expected a list");
  return node_.size();
}

void Field::require_map() const {
  if (!node_.IsMap()) fail("expected a mapping of keys to values");
}

std::string Field::key_text(const YAML::Node& key) const {
  if (!key.IsScalar()) Field(file_, path_, key).fail("a key must be a plain name, not a list or mapping");
  return key.Scalar();
}

void Field::only_keys(std::initializer_list<const char*> allowed) const {
  require_map();
  for (const auto& kv : node_) {
    const std::string key = key_text(kv.first);
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      Field(file_, path_.empty() ? key : path_ + "." + key, kv.first)
          .fail("unknown key '" + key + "' (allowed: " + list + ")");
    }
  }
}

double Field::number() const {
  if (!node_.IsScalar()) fail("expected a number");
  const std::string s = node_.Scalar();
  double v = 0.0;
  const std::string too_small = "'" + s + "' is too small (below 2.2e-308: subnormal); use 0 or a normal number";
  try {
    std::size_t used = 0;
    v = std::stod(s, &used);
    if (used != s.size()) throw std::invalid_argument(s);
  } catch (const std::out_of_range&) {
    // strtod's ERANGE: beyond the largest double, or below the smallest normal one.
    char* end = nullptr;
    const double r = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size()) fail("'" + s + "' is not a number");
    if (std::fabs(r) >= 1.0) fail("'" + s + "' is too large (beyond 1.8e308)");
    fail(too_small);
  } catch (const std::exception&) {
    // YAML spellings of infinity and NaN are rejected below with a clearer reason.
    if (s == ".nan" || s == ".NaN" || s == ".NAN" || s == ".inf" || s == "-.inf" || s == ".Inf" || s == "-.Inf" ||
        s == "+.inf") {
      fail("'" + s + "' is not a finite number");
    }
    fail("'" + s + "' is not a number");
  }
  if (!std::isfinite(v)) fail("'" + s + "' is not a finite number");
  if (v != 0.0 && !std::isnormal(v)) fail(too_small);
  return v;
}

namespace {
std::string metres(double v) {
  std::ostringstream m;
  m << v;
  return m.str();
}
}  // namespace

double Field::length_m() const {
  const double v = number();
  if (std::fabs(v) > kMaxCellLengthM) {
    fail(metres(v) + " m is beyond the bound of " + metres(kMaxCellLengthM) +
         " m on coordinates and lengths (a robot cell; docs/file-formats.md)");
  }
  return v;
}

double Field::positive_length_m() const {
  const double v = positive();
  return v > kMaxCellLengthM ? length_m() : v;
}

Vec3 Field::point_m() const {
  (void)numbers(3);  // the shape first: a list of 3 numbers
  return {at(0).length_m(), at(1).length_m(), at(2).length_m()};
}

double Field::positive() const {
  const double v = number();
  if (!(v > 0.0)) fail("must be greater than 0, got " + node_.Scalar());
  return v;
}

int Field::integer(int min_value, int max_value) const {
  const double v = number();
  if (v != std::floor(v)) fail("expected a whole number, got " + node_.Scalar());
  if (v < min_value || v > max_value) {
    fail("must be between " + std::to_string(min_value) + " and " + std::to_string(max_value) + ", got " +
         node_.Scalar());
  }
  return static_cast<int>(v);
}

bool Field::boolean() const {
  if (!node_.IsScalar()) fail("expected true or false");
  const std::string s = node_.Scalar();
  if (s == "true" || s == "True" || s == "yes") return true;
  if (s == "false" || s == "False" || s == "no") return false;
  fail("expected true or false, got '" + s + "'");
}

std::string Field::text() const {
  if (!node_.IsScalar()) fail("expected a text value");
  return node_.Scalar();
}

std::vector<double> Field::numbers(std::size_t expected_count) const {
  if (!node_.IsSequence()) fail("expected a list of " + std::to_string(expected_count) + " numbers");
  if (node_.size() != expected_count) {
    fail("expected " + std::to_string(expected_count) + " numbers, got " + std::to_string(node_.size()));
  }
  std::vector<double> out;
  out.reserve(expected_count);
  for (std::size_t i = 0; i < expected_count; ++i) out.push_back(at(i).number());
  return out;
}

namespace {
std::string mib(std::uintmax_t bytes) {
  return number_text(static_cast<double>(bytes) / (1024.0 * 1024.0), 3) + " MiB";
}
}  // namespace

namespace {

/// Refuses a key given twice in any mapping of the document (yaml-cpp keeps both entries; a
/// lookup finds the first while other YAML tools take the last: the same file would mean two
/// things). Walks every node once: a node reached again through an alias is skipped.
void check_unique_keys(const YAML::Node& root, const std::string& name) {
  struct Item {
    YAML::Node node;
    std::string path;
  };
  std::vector<Item> todo{{root, ""}};
  std::set<std::pair<int, int>> seen;  // (position, type) of the containers walked
  while (!todo.empty()) {
    const Item item = std::move(todo.back());
    todo.pop_back();
    const YAML::Node& n = item.node;
    if (!n.IsMap() && !n.IsSequence()) continue;
    const YAML::Mark m = n.Mark();
    if (m.pos >= 0 && !seen.insert({m.pos, static_cast<int>(n.Type())}).second) continue;
    const std::string prefix = item.path.empty() ? "" : item.path + ".";
    if (n.IsSequence()) {
      for (std::size_t i = 0; i < n.size(); ++i) todo.push_back({n[i], item.path + "[" + std::to_string(i) + "]"});
      continue;
    }
    std::unordered_map<std::string, int> first_line;
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) continue;  // Field::key_text refuses it where it is read
      const std::string key = kv.first.Scalar();
      const int line = kv.first.Mark().line + 1;
      const auto [it, fresh] = first_line.emplace(key, line);
      if (!fresh) {
        Field(name, prefix + key, kv.first)
            .fail("the key '" + key + "' is given twice (first on line " + std::to_string(it->second) +
                  "); give each key once");
      }
      todo.push_back({kv.second, prefix + key});
    }
  }
}

/// An iterator over the text that records how far the JSON parser has read (for line numbers).
struct TrackingIterator {
  using iterator_category = std::forward_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;
  const char* at = nullptr;
  const char** read_to = nullptr;
  reference operator*() const {
    *read_to = at;
    return *at;
  }
  TrackingIterator& operator++() {
    ++at;
    return *this;
  }
  TrackingIterator operator++(int) {
    TrackingIterator old = *this;
    ++at;
    return old;
  }
  bool operator==(const TrackingIterator& o) const { return at == o.at; }
  bool operator!=(const TrackingIterator& o) const { return at != o.at; }
};

/// nlohmann-json's DOM builder, also remembering each object's keys: a key given twice stops the
/// parse (nlohmann would keep the last value silently).
class UniqueKeysSax : public nlohmann::detail::json_sax_dom_parser<nlohmann::json> {
  using Base = nlohmann::detail::json_sax_dom_parser<nlohmann::json>;

 public:
  UniqueKeysSax(nlohmann::json& result, const std::string& text, const char** read_to)
      : Base(result, /*allow_exceptions=*/true), text_(text), read_to_(read_to) {}

  bool null() { return value() && Base::null(); }
  bool boolean(bool v) { return value() && Base::boolean(v); }
  bool number_integer(nlohmann::json::number_integer_t v) { return value() && Base::number_integer(v); }
  bool number_unsigned(nlohmann::json::number_unsigned_t v) { return value() && Base::number_unsigned(v); }
  bool number_float(nlohmann::json::number_float_t v, const std::string& s) {
    return value() && Base::number_float(v, s);
  }
  bool string(std::string& v) { return value() && Base::string(v); }
  bool binary(nlohmann::json::binary_t& v) { return value() && Base::binary(v); }
  bool start_object(std::size_t n) {
    if (!value()) return false;
    frames_.push_back({false, 0, {}, {}});
    return Base::start_object(n);
  }
  bool end_object() {
    frames_.pop_back();
    return Base::end_object();
  }
  bool start_array(std::size_t n) {
    if (!value()) return false;
    frames_.push_back({true, 0, {}, {}});
    return Base::start_array(n);
  }
  bool end_array() {
    frames_.pop_back();
    return Base::end_array();
  }
  bool key(std::string& k) {
    Frame& f = frames_.back();
    f.current_key = k;
    const int here = line();
    const auto [it, fresh] = f.key_lines.emplace(k, here);
    if (!fresh) {
      duplicate_ = path() + " (line " + std::to_string(here) + "): the key '" + k + "' is given twice (first on line " +
                   std::to_string(it->second) + "); give each key once";
      return false;
    }
    return Base::key(k);
  }
  [[nodiscard]] const std::string& duplicate() const { return duplicate_; }

 private:
  struct Frame {
    bool is_array;
    std::size_t index;
    std::string current_key;
    std::unordered_map<std::string, int> key_lines;
  };
  bool value() {
    if (!frames_.empty() && frames_.back().is_array) ++frames_.back().index;
    return true;
  }
  int line() {
    const char* to = *read_to_ ? *read_to_ : text_.data();
    lines_ += static_cast<int>(std::count(text_.data() + counted_, to, '\n'));
    counted_ = static_cast<std::size_t>(to - text_.data());
    return lines_ + 1;
  }
  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) {
      if (f.is_array) {
        p.append("[").append(std::to_string(f.index - 1)).append("]");
      } else {
        p.append(p.empty() ? "" : ".").append(f.current_key);
      }
    }
    return p;
  }
  const std::string& text_;
  const char** read_to_;
  std::vector<Frame> frames_;
  std::size_t counted_ = 0;
  int lines_ = 0;
  std::string duplicate_;
};

}  // namespace

nlohmann::json parse_json_unique_keys(const std::string& text, const std::string& name) {
  nlohmann::json root;
  const char* read_to = nullptr;
  UniqueKeysSax sax(root, text, &read_to);
  const TrackingIterator first{text.data(), &read_to}, last{text.data() + text.size(), &read_to};
  const bool ok = nlohmann::json::sax_parse(first, last, &sax);
  if (!ok && !sax.duplicate().empty()) throw InputError(name + ": " + sax.duplicate());
  return root;
}

Field parse_yaml_text(const std::string& text, const std::string& name) {
  if (text.size() > kMaxYamlBytes) {
    throw InputError(name + ": " + mib(text.size()) + " of YAML or JSON, more than the limit of " + mib(kMaxYamlBytes));
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(name + ": not valid YAML or JSON (line " + std::to_string(e.mark.line + 1) + "): " + e.msg);
  }
  Field f(name, "", root);
  if (!root.IsMap()) f.fail("expected a mapping at the top level");
  check_unique_keys(root, name);
  return f;
}

std::string read_text_file(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw InputError(file + ": is a folder, not a file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file + ": cannot open the file for reading");
  // Refuse absurd sizes before reading (bounded memory); a pipe or device reports no size.
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (!ec && size > kMaxInputFileBytes) {
    throw InputError(file + ": the file is " + mib(size) + ", more than the limit of " + mib(kMaxInputFileBytes) +
                     " for an input file");
  }
  std::string text;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxInputFileBytes) {
      throw InputError(file + ": more than the limit of " + mib(kMaxInputFileBytes) + " for an input file");
    }
  }
  if (in.bad()) throw InputError(file + ": error while reading the file");
  return text;
}

Field load_yaml_file(const std::string& file) { return parse_yaml_text(read_text_file(file), file); }

namespace {
/// How far from 1 a quaternion's length may be (rounding of printed values), else it is refused.
constexpr double kQuaternionUnitTolerance = 1e-6;
}  // namespace

Eigen::Quaterniond unit_quaternion(const Field& o) {
  const auto q = o.vector<4>();
  if (q.norm() < 1e-9) o.fail("the quaternion [w, x, y, z] has zero length");
  // A quaternion far from unit length is a mistake (a typo, or an axis given as the
  // quaternion), not something to normalise silently.
  if (std::fabs(q.norm() - 1.0) > kQuaternionUnitTolerance) {
    std::ostringstream m;
    m.precision(9);
    m << "the quaternion [w, x, y, z] has length " << q.norm() << ", not 1: give a unit quaternion (within 1e-6)";
    o.fail(m.str());
  }
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
}

}  // namespace apfstar::io
