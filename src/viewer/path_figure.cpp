#include "apfstar/viewer/path_figure.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "apfstar/core/error.hpp"
#include "apfstar/io/atomic_file.hpp"
#include "apfstar/io/svg_figure.hpp"
#include "apfstar/kinematics/forward.hpp"
#include "markup.hpp"

extern char** environ;

namespace apfstar {
namespace {

// The viewer's colors (viewer/src/palette.js).
constexpr const char* kObstacleColor = "#f0a500";
constexpr const char* kStartColor = "#2ca02c";
constexpr const char* kGoalColor = "#e377c2";

std::string color_of(const ViewPath& p, std::size_t i) {
  return p.color.empty() ? view_palette()[i % view_palette().size()] : p.color;
}

std::string label_of(const ViewPath& p, std::size_t i) {
  if (!p.label.empty()) return p.label;
  return p.planner.empty() ? "path " + std::to_string(i + 1) : p.planner;
}

void require_paths(const std::vector<ViewPath>& paths) {
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (paths[i].path.empty()) throw InputError("path " + std::to_string(i + 1) + ": the path is empty");
  }
}

/// Flange positions along the path, each straight joint segment cut so that no joint moves more
/// than 1 deg between samples (the flange does not move straight when the joints do).
std::vector<Vec3> flange_trace(const ForwardKinematics& fk, const std::vector<Joints>& path) {
  const double max_step = deg_to_rad(1.0);
  std::vector<Vec3> out;
  out.push_back(fk.flange_position(path.front()));
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Joints d = path[k] - path[k - 1];
    const int n = std::clamp(static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / max_step)), 1, 10000);
    for (int s = 1; s <= n; ++s) out.push_back(fk.flange_position(path[k - 1] + (static_cast<double>(s) / n) * d));
  }
  return out;
}

std::vector<Vec3> frame_origins(const ForwardKinematics& fk, const Joints& q) {
  const FrameSet f = fk.frames(q);
  std::vector<Vec3> out;
  for (const Frame& x : f) out.push_back(x.origin_m);
  return out;
}

std::string default_title(const Scenario& s) {
  if (!s.description.empty()) return s.description;
  if (!s.file.empty()) return std::filesystem::path(s.file).filename().string();
  return "apfstar paths";
}

/// A tick label: "-25", "2.5", "0".
std::string tick(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", std::fabs(v) < 1e-9 ? 0.0 : v);
  return b;
}

double nice_step(double span, int ticks) {
  const double raw = span / ticks;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10 * p;
}

}  // namespace

std::string render_path_projections_svg(const Scenario& scenario, const std::vector<ViewPath>& paths,
                                        const std::string& title) {
  require_paths(paths);
  const ForwardKinematics fk(scenario.robot);
  Figure fig;
  fig.title = title;  // render_projections_svg escapes
  // The static figure draws the sphere obstacles; the viewer page draws every shape.
  for (const Obstacle& o : scenario.obstacles) {
    if (const auto* s = std::get_if<Sphere>(&o.shape)) fig.spheres.push_back({*s, kObstacleColor});
  }
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const ViewPath& p = paths[i];
    const std::string color = color_of(p, i);
    std::string label = label_of(p, i);
    if (!p.status.empty()) label += " (" + p.status + ")";
    // The robot (its frame origins) at the final configuration, then the trace over it.
    fig.layers.push_back({FigureLayer::Kind::kLine, frame_origins(fk, p.path.back()), color, "", 1.0});
    fig.layers.push_back({FigureLayer::Kind::kLine, flange_trace(fk, p.path), color, label, 2.0});
  }
  if (!paths.empty()) {
    const Joints& q0 = paths.front().path.front();
    fig.layers.push_back({FigureLayer::Kind::kLine, frame_origins(fk, q0), kStartColor, "", 1.0});
    fig.layers.push_back({FigureLayer::Kind::kPoints, {fk.flange_position(q0)}, kStartColor, "start", 4.0});
    const ViewPath& first = paths.front();
    std::optional<Vec3> goal = first.goal_position_m;
    if (!goal && first.goal_joints) goal = fk.flange_position(*first.goal_joints);
    if (goal) fig.layers.push_back({FigureLayer::Kind::kPoints, {*goal}, kGoalColor, "goal", 4.0});
  } else if (scenario.goal.kind == ConfigSpec::Kind::kPosition) {
    fig.layers.push_back({FigureLayer::Kind::kPoints, {scenario.goal.position_m}, kGoalColor, "goal", 4.0});
  }
  return render_projections_svg(fig);
}

std::string render_joint_angles_svg(const Robot& robot, const std::vector<ViewPath>& paths, const std::string& title) {
  require_paths(paths);
  constexpr double kW = 380, kH = 150, kLeft = 64, kTop = 56, kGapX = 76, kGapY = 44, kMaxPoints = 4000;
  const double width = kLeft + 2 * kW + kGapX + 20;
  const double bottom = kTop + 3 * kH + 2 * kGapY;  // of the last row of panels
  const double height = bottom + 84;
  // x: cumulative joint-space length (rad) of each path.
  std::vector<std::vector<double>> s(paths.size());
  double s_max = 0.0;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const auto& q = paths[i].path;
    s[i].assign(q.size(), 0.0);
    for (std::size_t k = 1; k < q.size(); ++k) s[i][k] = s[i][k - 1] + (q[k] - q[k - 1]).norm();
    s_max = std::max(s_max, s[i].back());
  }
  if (!(s_max > 0)) s_max = 1.0;

  std::ostringstream o;
  o.precision(2);
  o << std::fixed;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height << "\" viewBox=\"0 0 "
    << width << " " << height << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << width / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"16\">" << io::xml_escape(title)
    << "</text>\n";
  for (int j = 0; j < kDof; ++j) {
    const int column = j % 2;  // two panels a row
    const int row = j / 2;
    const double x0 = kLeft + column * (kW + kGapX);
    const double y0 = kTop + row * (kH + kGapY);
    double lo = 1e300, hi = -1e300;
    for (const ViewPath& p : paths) {
      for (const Joints& q : p.path) {
        lo = std::min(lo, rad_to_deg(q[j]));
        hi = std::max(hi, rad_to_deg(q[j]));
      }
    }
    if (paths.empty()) {
      lo = rad_to_deg(robot.joints[j].min_rad);
      hi = rad_to_deg(robot.joints[j].max_rad);
    }
    const double pad = std::max(0.1 * (hi - lo), 2.0);
    lo -= pad;
    hi += pad;
    auto px = [&](double v) { return x0 + v / s_max * kW; };
    auto py = [&](double deg) { return y0 + kH - (deg - lo) / (hi - lo) * kH; };
    o << "<g>\n<rect x=\"" << x0 << "\" y=\"" << y0 << "\" width=\"" << kW << "\" height=\"" << kH
      << "\" fill=\"none\" stroke=\"#444\"/>\n";
    o << "<text x=\"" << x0 + 6 << "\" y=\"" << y0 + 16 << "\" font-weight=\"bold\">q" << j + 1 << " (deg)</text>\n";
    const double ys = nice_step(hi - lo, 4);
    for (double t = std::ceil(lo / ys) * ys; t <= hi; t += ys) {
      o << "<line x1=\"" << x0 - 4 << "\" y1=\"" << py(t) << "\" x2=\"" << x0 << "\" y2=\"" << py(t)
        << "\" stroke=\"#444\"/><text x=\"" << x0 - 7 << "\" y=\"" << py(t) + 4 << "\" text-anchor=\"end\">" << tick(t)
        << "</text>\n";
    }
    const double xs = nice_step(s_max, 5);
    for (double t = 0; t <= s_max + 1e-12; t += xs) {
      o << "<line x1=\"" << px(t) << "\" y1=\"" << y0 + kH << "\" x2=\"" << px(t) << "\" y2=\"" << y0 + kH + 4
        << "\" stroke=\"#444\"/><text x=\"" << px(t) << "\" y=\"" << y0 + kH + 16 << "\" text-anchor=\"middle\">"
        << tick(t) << "</text>\n";
    }
    for (const double limit : {robot.joints[j].min_rad, robot.joints[j].max_rad}) {
      const double d = rad_to_deg(limit);
      if (d > lo && d < hi) {
        o << "<line x1=\"" << x0 << "\" y1=\"" << py(d) << "\" x2=\"" << x0 + kW << "\" y2=\"" << py(d)
          << "\" stroke=\"#888\" stroke-dasharray=\"5,4\"/>\n";
      }
    }
    for (std::size_t i = 0; i < paths.size(); ++i) {
      const auto& q = paths[i].path;
      const std::size_t n = q.size();
      const std::size_t stride =
          std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(static_cast<double>(n) / kMaxPoints)));
      o << "<polyline fill=\"none\" stroke=\"" << color_of(paths[i], i) << "\" stroke-width=\"1.6\" points=\"";
      for (std::size_t k = 0; k < n; k += stride) o << px(s[i][k]) << "," << py(rad_to_deg(q[k][j])) << " ";
      o << px(s[i][n - 1]) << "," << py(rad_to_deg(q[n - 1][j])) << "\"/>\n";
    }
    o << "</g>\n";
  }
  const double axis_y = bottom + 36;
  o << "<text x=\"" << width / 2 << "\" y=\"" << axis_y
    << "\" text-anchor=\"middle\">joint-space path length (rad)</text>\n";
  double lx = kLeft;
  const double ly = axis_y + 26;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    std::string label = label_of(paths[i], i);
    if (!paths[i].status.empty()) label += " (" + paths[i].status + ")";
    o << "<rect x=\"" << lx << "\" y=\"" << ly - 9 << "\" width=\"14\" height=\"10\" fill=\"" << color_of(paths[i], i)
      << "\"/><text x=\"" << lx + 20 << "\" y=\"" << ly << "\">" << io::xml_escape(label) << "</text>\n";
    lx += 34 + 7.0 * static_cast<double>(label.size());
  }
  o << "<text x=\"" << lx << "\" y=\"" << ly << "\" fill=\"#666\">dashed: joint limits</text>\n";
  o << "</svg>\n";
  return o.str();
}

bool convert_svg_to_png(const std::string& svg_file, const std::string& png_file) {
  const std::string tmp = png_file + ".tmp." + std::to_string(::getpid());
  std::vector<std::string> args = {"rsvg-convert", "--background-color", "white", "--output", tmp, svg_file};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, "rsvg-convert", nullptr, nullptr, argv.data(), environ);
  if (rc == ENOENT) return false;
  if (rc != 0) throw InputError(png_file + ": cannot run rsvg-convert (error " + std::to_string(rc) + ")");
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      std::remove(tmp.c_str());
      throw InputError(png_file + ": lost track of rsvg-convert");
    }
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::remove(tmp.c_str());
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127) return false;  // not installed
    throw InputError(png_file + ": rsvg-convert failed on " + svg_file);
  }
  if (std::rename(tmp.c_str(), png_file.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError(png_file + ": cannot move the finished file into place");
  }
  return true;
}

std::vector<std::string> write_path_figures(const std::string& dir, const Scenario& scenario,
                                            const std::vector<ViewPath>& paths, const PathFigureOptions& options) {
  const std::string title = options.title.empty() ? default_title(scenario) : options.title;
  const std::string projections = render_path_projections_svg(scenario, paths, title);
  const std::string joints = render_joint_angles_svg(scenario.robot, paths, title + ": joint angles");
  ensure_directory(dir);
  const std::string base = (dir.empty() ? std::string(".") : dir) + "/" + options.name;
  std::vector<std::string> written = {base + "-projections.svg", base + "-joints.svg"};
  write_file_atomically(written[0], projections);
  write_file_atomically(written[1], joints);
  if (options.png) {
    for (int k = 0; k < 2; ++k) {
      const std::string png = written[k].substr(0, written[k].size() - 4) + ".png";
      if (!convert_svg_to_png(written[k], png)) break;
      written.push_back(png);
    }
  }
  return written;
}

}  // namespace apfstar
