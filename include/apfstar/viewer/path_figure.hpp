// Static figures of paths (the look of the paper's Figs. 7-9): the flange's trace in the three
// projections x-y, x-z, y-z with the obstacles, start and goal; and the joint angles along each
// path. SVG always; PNG too where Debian's librsvg2-bin (`rsvg-convert`) is installed. Colors are
// the viewer's (view_palette()), so a figure and its view.html agree.
#pragma once

#include <string>
#include <vector>

#include "apfstar/viewer/view_page.hpp"

namespace apfstar {

struct PathFigureOptions {
  std::string name = "path";  ///< files: NAME-projections.svg, NAME-joints.svg (and .png)
  std::string title;          ///< empty: the scenario's description, else its file name
  bool png = true;            ///< also write PNGs when rsvg-convert is on the PATH
};

/// Three projections (x-y, x-z, y-z, metres, one common scale) of each path's flange trace, every
/// straight joint segment subdivided so that no joint moves more than 1 deg between drawn points
/// (display only); obstacles as circles of their radius; the robot's frame origins at the start
/// and at each path's final configuration; start and goal markers; a legend. Paths may be empty.
[[nodiscard]] std::string render_path_projections_svg(const Scenario& scenario, const std::vector<ViewPath>& paths,
                                                      const std::string& title);

/// Joint angles q1..q6 (degrees) of each path against its joint-space arc length (rad, the sum of
/// Euclidean joint steps), six panels, with the robot's joint limits dashed where in range.
[[nodiscard]] std::string render_joint_angles_svg(const Robot& robot, const std::vector<ViewPath>& paths,
                                                  const std::string& title);

/// Writes DIR/NAME-projections.svg and DIR/NAME-joints.svg (DIR created when missing), and their
/// PNGs when options.png and rsvg-convert is installed; each file atomically. Returns the paths
/// of the files written, SVGs first. Raises InputError when DIR is not writable, a path is empty,
/// or rsvg-convert fails.
std::vector<std::string> write_path_figures(const std::string& dir, const Scenario& scenario,
                                            const std::vector<ViewPath>& paths, const PathFigureOptions& options = {});

/// Converts an SVG file to PNG with rsvg-convert (no shell). Returns false, writing nothing, when
/// rsvg-convert is not installed; raises InputError naming the file when it fails. Atomic.
bool convert_svg_to_png(const std::string& svg_file, const std::string& png_file);

}  // namespace apfstar
