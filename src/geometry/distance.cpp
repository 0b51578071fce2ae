// The distance kernels are inline in the header (they run in the planner's innermost loop and
// must inline into their callers). This translation unit compiles the header on its own, so a
// missing include or a warning in it breaks the library build, not a distant caller; and it holds
// the one kernel that is not inline, the batch over spheres, built for x86-64 and for AVX2
// (core/cpu_dispatch.hpp).
#include "apfstar/geometry/distance.hpp"

#include <type_traits>

#include "apfstar/core/cpu_dispatch.hpp"

namespace apfstar {

static_assert(std::is_aggregate_v<SegmentClosestPoints>);
static_assert(std::is_aggregate_v<SurfaceDistance>);

APFSTAR_CPU_CLONES
void capsule_sphere_axis2_m2(const CapsuleAxis& axis, const SphereColumns& s, std::size_t first, std::size_t count,
                             double* __restrict axis2_m2) noexcept {
  const CapsuleAxis a = axis;  // a local copy, so the compiler keeps it in registers
  const double* __restrict x = s.x_m.data() + first;
  const double* __restrict y = s.y_m.data() + first;
  const double* __restrict z = s.z_m.data() + first;
  for (std::size_t k = 0; k < count; ++k) axis2_m2[k] = a.squared_distance_m2(x[k], y[k], z[k]);
}

}  // namespace apfstar
