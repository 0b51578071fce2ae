#include "apfstar/io/svg_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "markup.hpp"

namespace apfstar {
namespace {

constexpr double kPanel = 320.0;  // plot area side, px
constexpr double kMargin = 56.0;  // left/bottom space for ticks
constexpr double kGap = 30.0;
constexpr double kTop = 50.0;

struct Projection {
  int u, v;  // axis indices shown horizontally, vertically
  const char* name_u;
  const char* name_v;
};
constexpr Projection kProjections[3] = {{0, 1, "x", "y"}, {0, 2, "x", "z"}, {1, 2, "y", "z"}};

double nice_step(double span) {
  const double raw = span / 5.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10 * p;
}

}  // namespace

std::string render_projections_svg(const Figure& figure) {
  // A common cubic extent so that the three panels share one scale (no distortion).
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const auto& l : figure.layers) {
    for (const auto& p : l.points_m) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  for (const auto& s : figure.spheres) {
    lo = lo.cwiseMin(s.sphere.center_m - Vec3::Constant(s.sphere.radius_m));
    hi = hi.cwiseMax(s.sphere.center_m + Vec3::Constant(s.sphere.radius_m));
  }
  if (lo.x() > hi.x()) {
    lo = Vec3::Constant(-1);
    hi = Vec3::Constant(1);
  }
  const double span = std::max((hi - lo).maxCoeff(), 1e-6) * 1.08;
  const Vec3 mid = (lo + hi) / 2;
  lo = mid - Vec3::Constant(span / 2);
  const double scale = kPanel / span;
  const double width = 3 * (kMargin + kPanel) + 2 * kGap + 20;
  const double legend_h = 22.0 * static_cast<double>(figure.layers.size() + figure.spheres.size() > 0 ? 1 : 0);
  const double height = kTop + kPanel + kMargin + legend_h + 10;

  std::ostringstream s;
  s.precision(2);
  s << std::fixed;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height << "\" viewBox=\"0 0 "
    << width << " " << height << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << width / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"16\">"
    << io::xml_escape(figure.title) << "</text>\n";
  for (int pi = 0; pi < 3; ++pi) {
    const Projection& pr = kProjections[pi];
    const double x0 = 10 + kMargin + pi * (kMargin + kPanel + kGap);
    const double y0 = kTop;
    auto px = [&](const Vec3& p) { return x0 + (p[pr.u] - lo[pr.u]) * scale; };
    auto py = [&](const Vec3& p) { return y0 + kPanel - (p[pr.v] - lo[pr.v]) * scale; };
    s << "<g>\n<rect x=\"" << x0 << "\" y=\"" << y0 << "\" width=\"" << kPanel << "\" height=\"" << kPanel
      << "\" fill=\"none\" stroke=\"#444\"/>\n";
    const double step = nice_step(span);
    for (int axis = 0; axis < 2; ++axis) {
      const int a = axis == 0 ? pr.u : pr.v;
      for (double t = std::ceil(lo[a] / step) * step; t <= lo[a] + span + 1e-12; t += step) {
        const double off = (t - lo[a]) * scale;
        char lb[32];
        std::snprintf(lb, sizeof lb, "%.2f", std::fabs(t) < 1e-12 ? 0.0 : t);
        if (axis == 0) {
          s << "<line x1=\"" << x0 + off << "\" y1=\"" << y0 + kPanel << "\" x2=\"" << x0 + off << "\" y2=\""
            << y0 + kPanel + 5 << "\" stroke=\"#444\"/>"
            << "<text x=\"" << x0 + off << "\" y=\"" << y0 + kPanel + 18 << "\" text-anchor=\"middle\">" << lb
            << "</text>\n";
        } else {
          s << "<line x1=\"" << x0 - 5 << "\" y1=\"" << y0 + kPanel - off << "\" x2=\"" << x0 << "\" y2=\""
            << y0 + kPanel - off << "\" stroke=\"#444\"/>"
            << "<text x=\"" << x0 - 8 << "\" y=\"" << y0 + kPanel - off + 4 << "\" text-anchor=\"end\">" << lb
            << "</text>\n";
        }
      }
    }
    s << "<text x=\"" << x0 + kPanel / 2 << "\" y=\"" << y0 + kPanel + 36 << "\" text-anchor=\"middle\">" << pr.name_u
      << " (m)</text>\n";
    s << "<text x=\"" << x0 - 44 << "\" y=\"" << y0 + kPanel / 2 << "\" text-anchor=\"middle\" transform=\"rotate(-90 "
      << x0 - 44 << " " << y0 + kPanel / 2 << ")\">" << pr.name_v << " (m)</text>\n";
    for (const auto& sp : figure.spheres) {
      s << "<circle cx=\"" << px(sp.sphere.center_m) << "\" cy=\"" << py(sp.sphere.center_m) << "\" r=\""
        << sp.sphere.radius_m * scale << "\" fill=\"" << sp.color << "\" fill-opacity=\"0.3\" stroke=\"" << sp.color
        << "\"/>\n";
    }
    for (const auto& l : figure.layers) {
      const std::size_t n = l.points_m.size();
      const std::size_t stride = std::max<std::size_t>(
          1, (n + figure.max_points_per_layer - 1) / std::max<std::size_t>(1, figure.max_points_per_layer));
      if (l.kind == FigureLayer::Kind::kLine) {
        s << "<polyline fill=\"none\" stroke=\"" << l.color << "\" stroke-width=\"" << l.size_px << "\" points=\"";
        for (std::size_t i = 0; i < n; i += stride) s << px(l.points_m[i]) << "," << py(l.points_m[i]) << " ";
        if (n > 0) s << px(l.points_m[n - 1]) << "," << py(l.points_m[n - 1]);
        s << "\"/>\n";
      } else {
        s << "<g fill=\"" << l.color << "\">";
        for (std::size_t i = 0; i < n; i += stride) {
          s << "<circle cx=\"" << px(l.points_m[i]) << "\" cy=\"" << py(l.points_m[i]) << "\" r=\"" << l.size_px
            << "\"/>";
        }
        s << "</g>\n";
      }
    }
    s << "</g>\n";
  }
  double lx = 10 + kMargin;
  const double ly = kTop + kPanel + kMargin + 8;
  for (const auto& l : figure.layers) {
    if (l.label.empty()) continue;
    s << "<rect x=\"" << lx << "\" y=\"" << ly - 9 << "\" width=\"14\" height=\"10\" fill=\"" << l.color
      << "\"/><text x=\"" << lx + 20 << "\" y=\"" << ly << "\">" << io::xml_escape(l.label) << "</text>\n";
    lx += 30 + 7.0 * static_cast<double>(l.label.size());
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace apfstar
