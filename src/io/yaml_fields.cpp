#include "yaml_fields.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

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
  try {
    std::size_t used = 0;
    v = std::stod(s, &used);
    if (used != s.size()) throw std::invalid_argument(s);
  } catch (const std::exception&) {
    // YAML spellings of infinity and NaN are rejected below with a clearer reason.
    if (s == ".nan" || s == ".NaN" || s == ".NAN" || s == ".inf" || s == "-.inf" || s == ".Inf" ||
        s == "-.Inf" || s == "+.inf") {
      fail("'" + s + "' is not a finite number");
    }
    fail("'" + s + "' is not a number");
  }
  if (!std::isfinite(v)) fail("'" + s + "' is not a finite number");
  return v;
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
    fail("must be between " + std::to_string(min_value) + " and " + std::to_string(max_value) +
         ", got " + node_.Scalar());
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
    fail("expected " + std::to_string(expected_count) + " numbers, got " +
         std::to_string(node_.size()));
  }
  std::vector<double> out;
  out.reserve(expected_count);
  for (std::size_t i = 0; i < expected_count; ++i) out.push_back(at(i).number());
  return out;
}

namespace {
std::string mib(std::uintmax_t bytes) {
  std::ostringstream s;
  s.precision(3);
  s << static_cast<double>(bytes) / (1024.0 * 1024.0) << " MiB";
  return s.str();
}
}  // namespace

Field parse_yaml_text(const std::string& text, const std::string& name) {
  if (text.size() > kMaxYamlBytes) {
    throw InputError(name + ": " + mib(text.size()) + " of YAML or JSON, more than the limit of " +
                     mib(kMaxYamlBytes));
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(name + ": not valid YAML or JSON (line " + std::to_string(e.mark.line + 1) +
                     "): " + e.msg);
  }
  Field f(name, "", root);
  if (!root.IsMap()) f.fail("expected a mapping at the top level");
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
    throw InputError(file + ": the file is " + mib(size) + ", more than the limit of " +
                     mib(kMaxInputFileBytes) + " for an input file");
  }
  std::string text;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxInputFileBytes) {
      throw InputError(file + ": more than the limit of " + mib(kMaxInputFileBytes) +
                       " for an input file");
    }
  }
  if (in.bad()) throw InputError(file + ": error while reading the file");
  return text;
}

Field load_yaml_file(const std::string& file) { return parse_yaml_text(read_text_file(file), file); }

}  // namespace apfstar::io
