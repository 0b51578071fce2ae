// Any bytes as a URDF robot file (with or without a collision YAML): parsing either succeeds or
// raises InputError; a parsed robot's kinematics, Jacobian and collision model can be evaluated.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "apfstar/collision/collision_model.hpp"
#include "apfstar/core/error.hpp"
#include "apfstar/io/urdf_file.hpp"
#include "apfstar/kinematics/jacobian.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // A NUL byte, when present, splits the input into URDF and collision YAML.
  const std::size_t split = text.find('\0');
  const std::string xml = text.substr(0, split);
  std::optional<std::string> yaml;
  if (split != std::string::npos) yaml = text.substr(split + 1);
  try {
    const apfstar::Robot r = apfstar::parse_urdf_text(xml, "fuzz.urdf", yaml, "fuzz.collision.yaml");
    const apfstar::CollisionModel model(r, {{apfstar::Vec3(0.5, 0, 0.5), 0.1}});
    const apfstar::Joints q = 0.5 * (r.lower_limits() + r.upper_limits());
    (void)model.clearance_m(q);
    const apfstar::ForwardKinematics& fk = model.kinematics();
    (void)apfstar::flange_jacobian(fk, fk.frames(q));
  } catch (const apfstar::InputError&) {
  }
  return 0;
}
