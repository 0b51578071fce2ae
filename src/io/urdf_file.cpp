#include "apfstar/io/urdf_file.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <new>
#include <sstream>
#include <vector>

#include "apfstar/collision/collision_model.hpp"
#include "apfstar/core/error.hpp"
#include "apfstar/geometry/distance.hpp"
#include "apfstar/kinematics/forward.hpp"
#include "robot_fields.hpp"

namespace apfstar {
namespace {

/// Lengths beyond this are not a robot arm (and would overflow the motion bounds' sums).
constexpr double kMaxLength_m = 100.0;

/// Collects urdfdom's console_bridge messages instead of letting them reach stderr: its errors
/// are quoted in our one InputError, its warnings dropped.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!errors.empty()) errors += "; ";
    errors += text;
  }
  std::string errors;
};

urdf::ModelInterfaceSharedPtr parse_model(const std::string& xml, const std::string& name) {
  // console_bridge's handler is process-wide.
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  CapturedLog captured;
  console_bridge::useOutputHandler(&captured);
  urdf::ModelInterfaceSharedPtr model;
  std::string thrown;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::bad_alloc&) {
    // Out of memory is no fault of the file: exit 3, not "not a valid URDF" (docs/errors.md).
    console_bridge::restorePreviousOutputHandler();
    throw;
  } catch (const std::exception& e) {
    thrown = e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    std::string why = !thrown.empty() ? thrown : captured.errors;
    if (why.empty()) why = "urdfdom could not read it";
    throw InputError(name + ": not a valid URDF: " + why);
  }
  return model;
}

/// Raises the reader's errors: "FILE: ELEMENT: WHAT".
struct Reporter {
  std::string file;
  [[noreturn]] void fail(const std::string& element, const std::string& what) const {
    throw InputError(file + ": " + element + ": " + what);
  }
};

bool finite3(double x, double y, double z) { return std::isfinite(x) && std::isfinite(y) && std::isfinite(z); }

Frame pose_frame(const urdf::Pose& pose, const Reporter& report, const std::string& element) {
  const urdf::Vector3& p = pose.position;
  if (!finite3(p.x, p.y, p.z)) report.fail(element, "xyz is not three finite numbers");
  if (Vec3(p.x, p.y, p.z).norm() > kMaxLength_m) {
    report.fail(element, "xyz is more than 100 m from the parent frame");
  }
  const urdf::Rotation& r = pose.rotation;
  const Eigen::Quaterniond quat(r.w, r.x, r.y, r.z);
  if (!finite3(r.x, r.y, r.z) || !std::isfinite(r.w) || std::fabs(quat.norm() - 1.0) > 1e-6) {
    report.fail(element, "rpy is not three finite angles");
  }
  Frame f;
  f.rotation = quat.normalized().toRotationMatrix();
  f.origin_m = Vec3(p.x, p.y, p.z);
  return f;
}

Frame compose(const Frame& a, const Frame& b) { return {a.rotation * b.rotation, a.apply(b.origin_m)}; }

Frame inverse(const Frame& f) {
  const Mat3 back = f.rotation.transpose();
  return {back, -(back * f.origin_m)};
}

const char* joint_type_name(int type) {
  switch (type) {
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    default:
      return "of unknown type";
  }
}

/// A link of the chain and where its frame sits: in frame `frame`'s coordinates (for frame 6,
/// in joint 6's child frame until the tip is known).
struct Placed {
  urdf::LinkConstSharedPtr link;
  int frame = 0;
  Frame in_frame;
};

/// Reads joint `j` (revolute) into the chain's slot and the robot's limits.
void read_revolute(const urdf::Joint& j, const Frame& origin, const Reporter& report, ChainJoint& out,
                   DhJoint& limits) {
  const std::string element = "joint '" + j.name + "'";
  const urdf::Vector3& a = j.axis;
  if (!finite3(a.x, a.y, a.z)) report.fail(element + " <axis>", "xyz is not three finite numbers");
  const Vec3 axis(a.x, a.y, a.z);
  if (!(axis.norm() > 1e-9)) report.fail(element + " <axis>", "the axis is the zero vector");
  if (j.mimic) report.fail(element + " <mimic>", "apfstar needs six independent joints");
  if (!j.limits) report.fail(element, "a revolute joint needs <limit lower upper velocity>");
  const urdf::JointLimits& l = *j.limits;
  if (!std::isfinite(l.lower) || !std::isfinite(l.upper)) {
    report.fail(element + " <limit>", "lower and upper must be finite numbers");
  }
  if (!(l.lower < l.upper)) report.fail(element + " <limit>", "lower must be below upper");
  if (l.upper - l.lower > 4.0 * 2.0 * kPi) {
    report.fail(element + " <limit>", "a joint range wider than 1440 deg is not plausible");
  }
  if (!std::isfinite(l.velocity) || !(l.velocity > 0)) {
    report.fail(element + " <limit>", "velocity must be a positive number (rad/s)");
  }
  if (l.velocity < io::kMinVelocityRadS || l.velocity > io::kMaxVelocityRadS) {
    std::ostringstream m;
    m << "velocity must be between " << io::kMinVelocityRadS << " and " << io::kMaxVelocityRadS << " rad/s, got "
      << l.velocity;
    report.fail(element + " <limit>", m.str());
  }
  out.origin = origin;
  out.axis = axis.normalized();
  limits.name = j.name;
  limits.min_rad = l.lower;
  limits.max_rad = l.upper;
  limits.max_velocity_rad_s = l.velocity;
}

/// Capsules from the <collision> cylinders and spheres, in the robot's frames.
void read_collision(const std::vector<Placed>& chain, const Frame& tip, const Reporter& report, bool need_moving,
                    bool need_base, Robot& r) {
  std::vector<LinkCapsule> base;
  std::map<std::string, int> names;
  for (const Placed& p : chain) {
    if (p.frame == 0 ? !need_base : !need_moving) continue;
    std::vector<urdf::CollisionSharedPtr> elements = p.link->collision_array;
    if (elements.empty() && p.link->collision) elements.push_back(p.link->collision);
    // Frame 6 is joint 6's child times the tip.
    const Frame place = p.frame == kDof ? compose(inverse(tip), p.in_frame) : p.in_frame;
    for (std::size_t k = 0; k < elements.size(); ++k) {
      const urdf::Collision& c = *elements[k];
      const std::string element = "link '" + p.link->name + "' <collision>";
      if (!c.geometry) report.fail(element, "no <geometry>");
      const Frame local = compose(place, pose_frame(c.origin, report, element + " <origin>"));
      double radius = 0, half = 0;
      if (c.geometry->type == urdf::Geometry::CYLINDER) {
        const auto& g = static_cast<const urdf::Cylinder&>(*c.geometry);
        radius = g.radius;
        half = 0.5 * g.length;
        if (!std::isfinite(g.length) || !(g.length >= 0) || g.length > kMaxLength_m) {
          report.fail(element + " <cylinder>", "length must be a number in [0, 100] m");
        }
      } else if (c.geometry->type == urdf::Geometry::SPHERE) {
        radius = static_cast<const urdf::Sphere&>(*c.geometry).radius;
      } else {
        report.fail(element, std::string("a ") + (c.geometry->type == urdf::Geometry::BOX ? "box" : "mesh") +
                                 " cannot be a capsule: use cylinders or spheres, or give the "
                                 "capsules in the collision YAML beside the URDF");
      }
      if (!std::isfinite(radius) || !(radius > 0) || radius > kMaxLength_m) {
        report.fail(element, "radius must be a positive number up to 100 m");
      }
      // URDF cylinders run along the collision frame's z, centred on its origin; the capsule
      // over the same segment contains the cylinder.
      const Vec3 along = local.rotation.col(2) * half;
      LinkCapsule cap{c.name.empty() ? p.link->name : c.name, p.frame, local.origin_m - along, local.origin_m + along,
                      radius};
      if (p.frame == 0) {
        base.push_back(cap);
        continue;
      }
      const int seen = names[cap.name]++;
      if (seen > 0) cap.name.append("_").append(std::to_string(seen + 1));
      r.capsules.push_back(cap);
    }
  }
  if (need_base) {
    if (base.size() > 1) {
      report.fail("link '" + chain.front().link->name + "'",
                  "the fixed base holds " + std::to_string(base.size()) +
                      " collision shapes; apfstar's base is one column (give base_column in the "
                      "collision YAML)");
    }
    r.base_column = base.empty() ? io::default_base_column() : base.front();
  }
}

/// TinyXML (under urdfdom) reads past the end of a multi-byte UTF-8 sequence cut short by the end
/// of the text or by a NUL, so the text must be NUL-free UTF-8 before any XML parsing. And urdfdom
/// hands the text it cannot read to console_bridge as a printf format: a '%' in an attribute
/// ("%n") writes through a wild pointer (found by urdf_fuzz). No URDF element needs a '%', so one
/// outside a comment is refused.
void require_utf8(const std::string& xml, const Reporter& report) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(xml[i]); };
  bool in_comment = false;
  for (std::size_t i = 0; i < xml.size();) {
    const unsigned char b = byte(i);
    if (!in_comment && xml.compare(i, 4, "<!--") == 0) in_comment = true;
    if (in_comment && xml.compare(i, 3, "-->") == 0) in_comment = false;
    if (b == '%' && !in_comment) {
      report.fail("byte " + std::to_string(i + 1),
                  "a '%' outside a comment (urdfdom would pass it to printf-style logging)");
    }
    const std::size_t n = b < 0x80                 ? 1
                          : b >= 0xC2 && b <= 0xDF ? 2
                          : b >= 0xE0 && b <= 0xEF ? 3
                          : b >= 0xF0 && b <= 0xF4 ? 4
                                                   : 0;
    bool ok = b != 0 && n > 0 && i + n <= xml.size();
    for (std::size_t k = 1; ok && k < n; ++k) ok = (byte(i + k) & 0xC0) == 0x80;
    if (!ok) {
      report.fail("byte " + std::to_string(i + 1),
                  b == 0 ? "a NUL byte; URDF is text" : "not UTF-8 text (an XML file's encoding)");
    }
    i += n;
  }
}

/// urdfdom ties a joint's child link to its parent before it checks the tree, and when the links
/// form a cycle and the check then fails, it cannot free them. So the joints' parent/child graph
/// is checked first (with TinyXML, urdfdom's own XML reader): one parent per link, no cycle.
void reject_cycles(const std::string& xml, const Reporter& report) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  const TiXmlElement* robot = doc.Error() ? nullptr : doc.FirstChildElement("robot");
  if (!robot) return;                                                    // urdfdom says why
  std::map<std::string, std::pair<std::string, std::string>> parent_of;  // child: parent, joint
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const TiXmlElement* parent = j->FirstChildElement("parent");
    const TiXmlElement* child = j->FirstChildElement("child");
    const char* joint = j->Attribute("name");
    const char* parent_link = parent ? parent->Attribute("link") : nullptr;
    const char* child_link = child ? child->Attribute("link") : nullptr;
    if (!joint || !parent_link || !child_link) continue;  // urdfdom names the joint
    const auto [at, fresh] = parent_of.emplace(child_link, std::make_pair(parent_link, joint));
    if (!fresh) {
      report.fail("joint '" + std::string(joint) + "'", "link '" + at->first + "' is already the child of joint '" +
                                                            at->second.second + "'; a link has one parent");
    }
  }
  for (const auto& [child, parent] : parent_of) {
    std::string at = parent.first;
    for (std::size_t steps = 0; steps < parent_of.size(); ++steps) {
      if (at == child) {
        report.fail("joint '" + parent.second + "'",
                    "link '" + child + "' is its own ancestor (the joints form a cycle)");
      }
      const auto up = parent_of.find(at);
      if (up == parent_of.end()) break;
      at = up->second.first;
    }
  }
}

/// urdfdom's links hold their child links and joints by shared_ptr, and it accepts a link made
/// its own descendant: such a cycle would never be freed. Cut every link's ties on the way out.
struct CutTies {
  urdf::ModelInterface& model;
  ~CutTies() {
    for (auto& entry : model.links_) {
      entry.second->child_links.clear();
      entry.second->child_joints.clear();
      entry.second->parent_joint.reset();
    }
  }
};

Robot parse(const std::string& xml, const std::string& name, const std::optional<std::string>& collision_yaml,
            const std::string& collision_name) {
  const Reporter report{name};
  require_utf8(xml, report);
  reject_cycles(xml, report);
  const urdf::ModelInterfaceSharedPtr model = parse_model(xml, name);
  const CutTies cut{*model};
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) report.fail("<robot>", "no root link");

  Robot r;
  r.name = model->getName();
  JointChain chain;
  std::vector<Placed> placed{{root, 0, Frame{}}};
  int revolute = 0;
  Frame here;  // the current link in the coordinates of frame `revolute`
  urdf::LinkConstSharedPtr link = root;
  while (!link->child_joints.empty()) {
    if (link->child_joints.size() > 1) {
      report.fail("link '" + link->name + "'", "branches into joints '" + link->child_joints[0]->name + "' and '" +
                                                   link->child_joints[1]->name + "'; apfstar reads a serial chain");
    }
    const urdf::Joint& j = *link->child_joints[0];
    const std::string element = "joint '" + j.name + "'";
    const Frame origin = pose_frame(j.parent_to_joint_origin_transform, report, element + " <origin>");
    if (j.type == urdf::Joint::FIXED) {
      here = compose(here, origin);  // folded into the next joint (or the tip)
    } else if (j.type == urdf::Joint::REVOLUTE) {
      if (revolute == kDof) report.fail(element, "a seventh revolute joint; apfstar plans for six");
      read_revolute(j, compose(here, origin), report, chain.joints[revolute], r.joints[revolute]);
      ++revolute;
      here = Frame{};
    } else {
      report.fail(element, std::string("the joint is ") + joint_type_name(j.type) +
                               "; apfstar reads six revolute joints with limits (fixed joints are "
                               "folded in)");
    }
    link = model->getLink(j.child_link_name);
    if (!link) report.fail(element, "no child link");
    for (const Placed& p : placed) {
      if (p.link == link) report.fail(element, "leads back to link '" + link->name + "' (a cycle)");
    }
    placed.push_back({link, revolute, here});
  }
  if (revolute != kDof) {
    report.fail("<robot>", "the chain from link '" + root->name + "' to link '" + link->name + "' has " +
                               std::to_string(revolute) + " revolute joints; apfstar needs six");
  }
  chain.tip = here;
  r.chain = chain;

  // The collision YAML beside the URDF, when there is one, overrides what it gives.
  bool yaml_capsules = false, yaml_base = false, yaml_pairs = false;
  std::optional<io::Field> yaml;
  if (collision_yaml) {
    yaml = io::parse_yaml_text(*collision_yaml, collision_name);
    yaml->only_keys({"capsules", "base_column", "self_collision", "max_acceleration_deg_s2", "max_acceleration"});
    yaml_capsules = yaml->has("capsules");
    yaml_base = yaml->has("base_column");
    yaml_pairs = yaml->has("self_collision");
  }
  read_collision(placed, chain.tip, report, !yaml_capsules, !yaml_base, r);
  for (DhJoint& j : r.joints) j.max_acceleration_rad_s2 = deg_to_rad(720.0);  // as robot files
  if (yaml) {
    if (yaml_capsules) io::read_capsules((*yaml)["capsules"], r);
    if (yaml_base) r.base_column = io::read_base_column((*yaml)["base_column"]);
    const bool deg = yaml->has("max_acceleration_deg_s2"), rad = yaml->has("max_acceleration");
    if (deg && rad) yaml->fail("give either 'max_acceleration' or 'max_acceleration_deg_s2', not both");
    if (deg || rad) {
      const io::Field f = (*yaml)[deg ? "max_acceleration_deg_s2" : "max_acceleration"];
      const std::vector<double> v = f.numbers(kDof);
      for (int i = 0; i < kDof; ++i) {
        if (!(v[i] > 0)) f.fail("accelerations must be positive");
        r.joints[i].max_acceleration_rad_s2 = io::rate_in_range(
            f.at(static_cast<std::size_t>(i)), deg, io::kMinAccelerationRadS2, io::kMaxAccelerationRadS2, "/s^2");
      }
    }
    if (yaml_pairs) io::read_self_collision((*yaml)["self_collision"], r);
  }
  if (static_cast<int>(r.capsules.size()) > kMaxCapsules - 2) {
    report.fail("<robot>", std::to_string(r.capsules.size()) + " collision capsules; apfstar holds " +
                               std::to_string(kMaxCapsules - 2));
  }
  return r;
}

}  // namespace

std::string urdf_collision_file(const std::string& urdf_file) {
  std::string stem = urdf_file;
  if (stem.size() >= 5) {
    std::string ext = stem.substr(stem.size() - 5);
    for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (ext == ".urdf") stem.resize(stem.size() - 5);
  }
  return stem + ".collision.yaml";
}

Robot parse_urdf_text(const std::string& xml, const std::string& name, const std::optional<std::string>& collision_yaml,
                      const std::string& collision_name) {
  return io::guard_yaml(collision_name, [&] { return parse(xml, name, collision_yaml, collision_name); });
}

Robot load_urdf_file(const std::string& file) {
  const std::string xml = io::read_text_file(file);
  const std::string yaml_file = urdf_collision_file(file);
  std::error_code ec;
  if (std::filesystem::exists(yaml_file, ec)) {
    return parse_urdf_text(xml, file, io::read_text_file(yaml_file), yaml_file);
  }
  return parse_urdf_text(xml, file);
}

}  // namespace apfstar
