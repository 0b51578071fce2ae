// apfstar ik: inverse kinematics of a position (or a full pose).
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apfstar/core/error.hpp"
#include "apfstar/io/robot_file.hpp"
#include "apfstar/kinematics/inverse.hpp"
#include "apfstar/kinematics/tcp.hpp"
#include "cli.hpp"
#include "json_out.hpp"

namespace apfstar::cli {

void add_ik(CLI::App& app, Action& action) {
  struct Options {
    std::string robot = "irb120";
    std::string position;
    std::string reference_deg = "0,0,0,0,0,0";
    std::string quaternion;
    std::string tcp;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub =
      app.add_subcommand("ik", "Inverse kinematics: every solution within the limits, the preferred one first");
  sub->add_option("--position", o->position, "Flange (or with --tcp the TCP) position X,Y,Z in metres")->required();
  sub->add_option("--quaternion", o->quaternion,
                  "Flange orientation W,X,Y,Z (optional; without it the reference's orientation "
                  "is kept where reachable, see docs/paper-notes.md)");
  sub->add_option("--reference-deg", o->reference_deg,
                  "Reference configuration in degrees; the solution closest to it comes first")
      ->capture_default_str();
  sub->add_option("--robot", o->robot, "Built-in robot name or robot file (YAML, or URDF: *.urdf)")
      ->capture_default_str()
      ->check(path_given());
  sub->add_option("--tcp", o->tcp,
                  "Tool centre point X,Y,Z (or X,Y,Z,W,QX,QY,QZ) in the flange frame: --position and --quaternion "
                  "are then the TCP's");
  sub->add_flag("--json", o->json, "Print JSON: solutions (6-vectors in radians, preferred first)");
  sub->callback([o, &action] {
    action = [o] {
      const Robot robot = load_robot(o->robot);
      const Vec3 p = parse_vec3(o->position, "--position");
      const Joints ref = parse_joints_deg(o->reference_deg, "--reference-deg");
      require_within_limits(robot, ref, "--reference-deg");
      const Frame tcp = o->tcp.empty() ? Frame{} : parse_tcp(o->tcp, "--tcp");
      std::vector<Joints> sols;
      if (!o->quaternion.empty()) {
        const std::vector<double> v = parse_numbers(o->quaternion, 4, "--quaternion");
        Eigen::Quaterniond quat(v[0], v[1], v[2], v[3]);
        if (quat.norm() < 1e-9) throw InputError("--quaternion: the quaternion has zero length");
        if (std::fabs(quat.norm() - 1.0) > 1e-6) {  // as a scenario's orientation: never normalised silently
          std::ostringstream m;
          m.precision(9);
          m << "--quaternion: the quaternion has length " << quat.norm()
            << ", not 1: give a unit quaternion (within 1e-6)";
          throw InputError(m.str());
        }
        quat.normalize();
        Frame pose;
        pose.rotation = quat.toRotationMatrix();
        pose.origin_m = p;
        const Frame flange = flange_pose_for_tcp(pose, tcp);
        sols = solve_pose(robot, flange, ref);
        if (sols.empty()) throw InputError("--quaternion: " + describe_unreachable_pose(robot, flange, ref));
      } else {
        sols = solve_tcp_position(robot, tcp, p, ref);
      }
      if (sols.empty()) {
        throw InputError("--position: " + describe_unreachable(robot, p));
      }
      if (o->json) {
        nlohmann::json out;
        out["solutions"] = nlohmann::json::array();
        for (const Joints& q : sols) out["solutions"].push_back(to_json(q));
        std::cout << out.dump(2) << "\n";
      } else {
        std::cout << sols.size() << " solution(s), degrees, preferred first:\n";
        for (const Joints& q : sols) {
          Eigen::Matrix<double, kDof, 1> d = q * (180.0 / kPi);
          std::cout << "  " << format_vec(d, 4) << "\n";
        }
      }
      return kExitDone;
    };
  });
}

}  // namespace apfstar::cli
