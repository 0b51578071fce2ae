// Static path figures: the three projections with obstacles and traces, the joint-angle panels,
// and the files (SVG always, PNG where rsvg-convert is installed), written atomically.
#include "apfstar/viewer/path_figure.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "apfstar/core/error.hpp"
#include "apfstar/io/scenario_problem.hpp"
#include "apfstar/planning/problem.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

namespace fs = std::filesystem;
using test::error_of;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

bool rsvg_installed() {
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "";
  std::size_t start = 0;
  while (start <= p.size()) {
    const std::size_t end = std::min(p.find(':', start), p.size());
    if (::access((p.substr(start, end - start) + "/rsvg-convert").c_str(), X_OK) == 0) return true;
    start = end + 1;
  }
  return false;
}

struct Fixture {
  Scenario scenario = load_scenario(test::source_path("scenarios/paper-experiment-2.yaml"));
  std::vector<ViewPath> paths;
  Fixture() {
    const Problem p = resolve_problem(scenario);
    ViewPath straight;
    straight.planner = "apf";
    straight.status = "local_minimum";
    straight.path = {p.start, 0.5 * (p.start + p.goal)};
    straight.goal_joints = p.goal;
    ViewPath through;
    through.label = "modified APF & A*";
    through.path = {p.start, p.start + Joints::Constant(0.3), p.goal};
    paths = {straight, through};
  }
};

TEST(PathFigure, ProjectionsShowObstaclesTracesStartAndGoal) {
  const Fixture f;
  const std::string svg = render_path_projections_svg(f.scenario, f.paths, "Experiment <II>");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("Experiment &lt;II&gt;"), std::string::npos);
  EXPECT_EQ(count(svg, "fill-opacity=\"0.3\""), 3 * f.scenario.obstacles.size());  // each obstacle, 3 panels
  // Per panel: per path its trace and the robot's frame origins at its end; the start robot.
  EXPECT_EQ(count(svg, "<polyline"), 3u * (2 * f.paths.size() + 1));
  EXPECT_NE(svg.find(">apf (local_minimum)<"), std::string::npos);
  EXPECT_NE(svg.find(">modified APF &amp; A*<"), std::string::npos);
  EXPECT_NE(svg.find(">start<"), std::string::npos);
  EXPECT_NE(svg.find(">goal<"), std::string::npos);
  EXPECT_NE(svg.find(view_palette()[0]), std::string::npos);
  EXPECT_NE(svg.find(view_palette()[1]), std::string::npos);
}

TEST(PathFigure, TheTraceFollowsTheFlangeBetweenWaypoints) {
  // One segment turning joint 1 by 90 deg: drawn with at least 90 points (1 deg each), not 2.
  const Fixture f;
  ViewPath v;
  v.path = {Joints::Zero(), (Joints() << kPi / 2, 0, 0, 0, 0, 0).finished()};
  const std::string svg = render_path_projections_svg(f.scenario, {v}, "t");
  const auto a = svg.find("stroke-width=\"2.00\" points=\"");
  ASSERT_NE(a, std::string::npos);
  const std::string points = svg.substr(a, svg.find("\"/>", a) - a);
  EXPECT_GE(count(points, ","), 91u);
}

TEST(PathFigure, JointAnglesHaveSixPanelsOneLinePerPath) {
  const Fixture f;
  const std::string svg = render_joint_angles_svg(f.scenario.robot, f.paths, "joints");
  for (int j = 1; j <= kDof; ++j) EXPECT_NE(svg.find(">q" + std::to_string(j) + " (deg)<"), std::string::npos);
  EXPECT_EQ(count(svg, "<polyline"), kDof * f.paths.size());
  EXPECT_NE(svg.find("joint-space path length (rad)"), std::string::npos);
  // Without paths: six empty panels over each joint's range.
  const std::string none = render_joint_angles_svg(f.scenario.robot, {}, "none");
  EXPECT_EQ(count(none, "<polyline"), 0u);
  EXPECT_NE(none.find(">q6 (deg)<"), std::string::npos);
}

TEST(PathFigure, WritesSvgAndPngAtomically) {
  const Fixture f;
  const fs::path dir = fs::path(test::temp_dir("path_figure")) / "new";
  PathFigureOptions o;
  o.name = "experiment-2";
  const std::vector<std::string> files = write_path_figures(dir.string(), f.scenario, f.paths, o);
  ASSERT_GE(files.size(), 2u);
  EXPECT_EQ(files[0], (dir / "experiment-2-projections.svg").string());
  EXPECT_EQ(files[1], (dir / "experiment-2-joints.svg").string());
  if (rsvg_installed()) {
    ASSERT_EQ(files.size(), 4u);
    for (int k = 2; k < 4; ++k) {
      std::ifstream in(files[k], std::ios::binary);
      char sig[8] = {};
      in.read(sig, 8);
      EXPECT_EQ(std::string(sig + 1, 3), "PNG") << files[k];
    }
  } else {
    std::cout << "rsvg-convert not installed: no PNG (install librsvg2-bin)\n";
    EXPECT_EQ(files.size(), 2u);
  }
  for (const std::string& file : files) EXPECT_GT(fs::file_size(file), 1000u) << file;
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  }
  fs::remove_all(dir.parent_path());
}

TEST(PathFigure, RejectsEmptyPathsAndUnwritableFolders) {
  const Fixture f;
  ViewPath empty;
  EXPECT_EQ(error_of([&] { (void)write_path_figures("/tmp", f.scenario, {empty}); }), "path 1: the path is empty");
  EXPECT_NE(
      error_of([&] { (void)write_path_figures("/proc/apfstar-no", f.scenario, f.paths); }).find("/proc/apfstar-no"),
      std::string::npos);
}

TEST(PathFigure, PngConversionOfAMissingFileFailsWithItsName) {
  if (!rsvg_installed()) GTEST_SKIP() << "rsvg-convert not installed";
  EXPECT_NE(error_of([] { (void)convert_svg_to_png("/nonexistent/a.svg", "/tmp/apfstar-a.png"); }).find("a.svg"),
            std::string::npos);
  EXPECT_FALSE(fs::exists("/tmp/apfstar-a.png"));
}

}  // namespace
}  // namespace apfstar
