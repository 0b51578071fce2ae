#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <limits>
#include <new>
#include <sstream>
#include <system_error>
#include <vector>

#include "apfstar/core/error.hpp"
#include "apfstar/kinematics/tcp.hpp"
#include "cli.hpp"

namespace apfstar::cli {

namespace fs = std::filesystem;

const CLI::Validator& path_given() {
  static const CLI::Validator v(
      [](std::string& value) -> std::string {
        return value.empty() ? "the path is empty (an unset variable?); give a file or folder name" : "";
      },
      "", "PATH_GIVEN");
  return v;
}

const CLI::Validator& whole_seed() {
  static const CLI::Validator v(
      [](std::string& value) -> std::string {
        std::uint64_t seed = 0;
        const char* end = value.data() + value.size();
        const bool digits = !value.empty() && value.find_first_not_of("0123456789") == std::string::npos;
        const auto r = std::from_chars(value.data(), end, seed);
        if (digits && r.ec == std::errc() && r.ptr == end) return "";
        return "must be a whole number between 0 and " + std::to_string(std::numeric_limits<std::uint64_t>::max()) +
               ", got '" + value + "'";
      },
      "", "WHOLE_SEED");
  return v;
}

namespace {

/// "Q is a symbolic link to 'T', which does not exist" when Q is a dangling link, else "".
std::string dangling_link(const fs::path& q) {
  std::error_code ec;
  if (!fs::is_symlink(fs::symlink_status(q, ec)) || fs::exists(fs::status(q, ec))) return "";
  const fs::path target = fs::read_symlink(q, ec);
  return "is a symbolic link to '" + target.string() + "', which does not exist";
}

}  // namespace

void check_output_folder(const std::string& dir) {
  const fs::path p(dir);
  if (const std::string d = dangling_link(p); !d.empty()) {
    throw InputError(dir + ": " + d + " (a dangling link); remove it or give another output folder");
  }
  // From the folder up to its first existing ancestor: that one must be a writable folder.
  for (fs::path q = p;;) {
    std::error_code ec;
    const fs::file_status st = fs::status(q, ec);
    if (fs::exists(st)) {
      const bool self = q == p;
      if (!fs::is_directory(st)) {
        throw InputError(dir + ": cannot create the output folder (" +
                         (self ? std::string("a file of that name exists") : q.string() + " is not a folder") + ")");
      }
      if (::access(q.c_str(), W_OK | X_OK) != 0) {
        throw InputError(dir + (self ? ": the output folder is not writable"
                                     : ": cannot create the output folder (" + q.string() + " is not writable)"));
      }
      return;
    }
    if (st.type() != fs::file_type::not_found) {
      throw InputError(dir + ": cannot create the output folder (" + q.string() + ": " + ec.message() + ")");
    }
    if (const std::string d = dangling_link(q); !d.empty()) {
      throw InputError(dir + ": cannot create the output folder (" + q.string() + " " + d + ")");
    }
    const fs::path up = q.has_relative_path() ? q.parent_path() : q;
    if (up == q || up.empty()) {
      if (q.is_absolute() || q == ".") return;  // the root: cannot be missing
      q = ".";
    } else {
      q = up;
    }
  }
}

void check_output_file(const std::string& file) {
  const fs::path p(file);
  if (const std::string d = dangling_link(p); !d.empty()) {
    throw InputError(file + ": " + d + " (a dangling link); remove it or give another output file");
  }
  std::error_code ec;
  if (fs::is_directory(p, ec)) throw InputError(file + ": is a folder, not a file");
  // The file is written as NAME.tmp.PID beside it, then renamed (docs/errors.md, "Nothing lost"):
  // ".tmp." and up to 10 digits must fit in the system's longest file name too.
  constexpr std::size_t kLongest = NAME_MAX - 15;
  if (const std::size_t n = p.filename().string().size(); n > kLongest) {
    throw InputError(file + ": the file name is " + std::to_string(n) + " bytes long, more than the " +
                     std::to_string(kLongest) + " this system allows for an output file (with its temporary " +
                     "NAME.tmp.PID)");
  }
  check_output_folder(p.has_parent_path() ? p.parent_path().string() : ".");
}

int run_guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << "apfstar: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "apfstar: error: out of memory (exit 3: not a mistake in the input; docs/errors.md, "
                 "\"Internal errors\")\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    // A last line of defence: never an abort (docs/errors.md, "Internal errors").
    std::cerr << "apfstar: error: internal error: " << e.what() << "\n";
    return kExitInternal;
  } catch (...) {
    std::cerr << "apfstar: error: internal error: an unknown exception\n";
    return kExitInternal;
  }
}

Frame parse_tcp(const std::string& text, const std::string& option) {
  const std::size_t commas = static_cast<std::size_t>(std::count(text.begin(), text.end(), ','));
  const std::vector<double> v = parse_numbers(text, commas >= 4 ? 7 : 3, option);
  Frame tcp;
  tcp.origin_m = Vec3(v[0], v[1], v[2]);
  if (!(tcp.origin_m.norm() <= kMaxTcpOffsetM)) {
    std::ostringstream m;
    m << option << ": the tool centre point is " << tcp.origin_m.norm() << " m from the flange, more than the bound of "
      << kMaxTcpOffsetM << " m";
    throw InputError(m.str());
  }
  if (v.size() == 7) {
    const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
    if (std::fabs(q.norm() - 1.0) > 1e-6) {
      std::ostringstream m;
      m.precision(9);
      m << option << ": the quaternion has length " << q.norm() << ", not 1: give a unit quaternion (within 1e-6)";
      throw InputError(m.str());
    }
    tcp.rotation = q.normalized().toRotationMatrix();
  }
  return tcp;
}

std::vector<double> parse_numbers(const std::string& text, std::size_t expected, const std::string& option) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && item[used] == ' ') ++used;
    if (item.empty() || used != item.size()) {
      throw InputError(option + ": '" + item + "' is not a number");
    }
    if (!std::isfinite(v)) throw InputError(option + ": '" + item + "' is not a finite number");
    out.push_back(v);
  }
  if (!text.empty() && text.back() == ',') throw InputError(option + ": trailing comma in '" + text + "'");
  if (out.size() != expected) {
    throw InputError(option + ": expected " + std::to_string(expected) + " comma-separated numbers, got " +
                     std::to_string(out.size()) + " in '" + text + "'");
  }
  return out;
}

Joints parse_joints_deg(const std::string& text, const std::string& option) {
  const std::vector<double> v = parse_numbers(text, kDof, option);
  Joints q;
  for (int i = 0; i < kDof; ++i) q[i] = deg_to_rad(v[static_cast<std::size_t>(i)]);
  return q;
}

Vec3 parse_vec3(const std::string& text, const std::string& option) {
  const std::vector<double> v = parse_numbers(text, 3, option);
  return {v[0], v[1], v[2]};
}

void require_within_limits(const Robot& robot, const Joints& q, const std::string& where) {
  const int i = robot.first_joint_outside_limits(q, 1e-12);
  if (i < 0) return;
  const DhJoint& j = robot.joints[i];
  std::ostringstream m;
  m << where << ": joint " << (i + 1) << " = " << rad_to_deg(q[i]) << " deg is outside its limits ["
    << rad_to_deg(j.min_rad) << ", " << rad_to_deg(j.max_rad) << "] deg";
  throw InputError(m.str());
}

}  // namespace apfstar::cli
