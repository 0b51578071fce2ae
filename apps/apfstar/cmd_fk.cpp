// apfstar fk: forward kinematics of one configuration.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "apfstar/io/robot_file.hpp"
#include "apfstar/kinematics/forward.hpp"
#include "apfstar/kinematics/tcp.hpp"
#include "cli.hpp"
#include "json_out.hpp"

namespace apfstar::cli {

void add_fk(CLI::App& app, Action& action) {
  struct Options {
    std::string robot = "irb120";
    std::string joints_deg;
    std::string tcp;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("fk", "Forward kinematics: flange pose and the origins of frames 0..6");
  sub->add_option("--joints-deg", o->joints_deg, "Joint angles A,B,C,D,E,F in degrees")->required();
  sub->add_option("--robot", o->robot, "Built-in robot name or robot file (YAML, or URDF: *.urdf)")
      ->capture_default_str()
      ->check(path_given());
  sub->add_option("--tcp", o->tcp,
                  "Tool centre point X,Y,Z (or X,Y,Z,W,QX,QY,QZ) in the flange frame: also print its pose");
  sub->add_flag("--json", o->json,
                "Print JSON: position (flange [x,y,z]), frames (origins 0..6); with --tcp tcp_position and "
                "tcp_quaternion_wxyz");
  sub->callback([o, &action] {
    action = [o] {
      const Robot robot = load_robot(o->robot);
      const Joints q = parse_joints_deg(o->joints_deg, "--joints-deg");
      require_within_limits(robot, q, "--joints-deg");
      const FrameSet f = ForwardKinematics(robot).frames(q);
      const Frame& flange = f[kDof];
      const Eigen::Quaterniond quat(flange.rotation);
      std::optional<Frame> tcp;
      if (!o->tcp.empty()) tcp = tcp_pose(ForwardKinematics(robot), parse_tcp(o->tcp, "--tcp"), q);
      if (o->json) {
        nlohmann::json out;
        out["position"] = to_json(flange.origin_m);
        out["rotation"] = to_json(flange.rotation);
        out["quaternion_wxyz"] = {quat.w(), quat.x(), quat.y(), quat.z()};
        out["frames"] = nlohmann::json::array();
        for (const Frame& fr : f) out["frames"].push_back(to_json(fr.origin_m));
        if (tcp) {
          const Eigen::Quaterniond tq(tcp->rotation);
          out["tcp_position"] = to_json(tcp->origin_m);
          out["tcp_quaternion_wxyz"] = {tq.w(), tq.x(), tq.y(), tq.z()};
        }
        std::cout << out.dump(2) << "\n";
      } else {
        std::cout << "flange position (m): " << format_vec(flange.origin_m) << "\n"
                  << "flange quaternion (w,x,y,z): " << quat.w() << " " << quat.x() << " " << quat.y() << " "
                  << quat.z() << "\n";
        if (tcp) {
          const Eigen::Quaterniond tq(tcp->rotation);
          std::cout << "TCP position (m): " << format_vec(tcp->origin_m) << "\n"
                    << "TCP quaternion (w,x,y,z): " << tq.w() << " " << tq.x() << " " << tq.y() << " " << tq.z()
                    << "\n";
        }
        for (int i = 0; i <= kDof; ++i) {
          std::cout << "frame " << i << " origin (m): " << format_vec(f[i].origin_m) << "\n";
        }
      }
      return kExitDone;
    };
  });
}

}  // namespace apfstar::cli
