// The Monte Carlo workspace against a one-by-one recomputation of the same seeded samples.
#include "apfstar/kinematics/workspace.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "apfstar/kinematics/forward.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

TEST(Workspace, EverySampleIsTheFlangeOfTheSeededConfigurationAndTheBoundsTheirExtremes) {
  const Robot robot = irb120();
  const ForwardKinematics fk(robot);
  // Counts around the batch sizes (the FK's 4 and the sampler's 256), and one long run.
  for (const std::int64_t samples :
       {std::int64_t{1}, std::int64_t{3}, std::int64_t{255}, std::int64_t{257}, std::int64_t{test::scaled(20000)}}) {
    std::vector<Vec3> points;
    std::vector<std::int64_t> progress;
    WorkspaceCallbacks cb;
    cb.on_point = [&](std::int64_t k, const Vec3& p) {
      ASSERT_EQ(k, static_cast<std::int64_t>(points.size()));
      points.push_back(p);
    };
    cb.on_progress = [&](std::int64_t done) { progress.push_back(done); };
    cb.progress_every = 100;
    const WorkspaceBounds b = sample_workspace(robot, samples, 11, cb);
    ASSERT_EQ(static_cast<std::int64_t>(points.size()), samples);
    EXPECT_EQ(b.samples, samples);
    EXPECT_EQ(static_cast<std::int64_t>(progress.size()), samples / 100);
    for (std::size_t i = 0; i < progress.size(); ++i) EXPECT_EQ(progress[i], 100 * static_cast<std::int64_t>(i + 1));

    // Independent: the documented mapping of mt19937_64, one configuration at a time.
    std::mt19937_64 rng(11);
    Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
    double reach = 0.0;
    for (std::int64_t k = 0; k < samples; ++k) {
      Joints q;
      for (int i = 0; i < kDof; ++i) {
        const double lo_rad = robot.joints[i].min_rad, hi_rad = robot.joints[i].max_rad;
        q[i] = lo_rad + (hi_rad - lo_rad) * unit_uniform(rng());
      }
      const Vec3 p = fk.frames(q)[kDof].origin_m;
      ASSERT_EQ(points[static_cast<std::size_t>(k)], p) << samples << " " << k;
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
      reach = std::max(reach, (p - Vec3(0, 0, robot.joints[0].d_m)).norm());
    }
    EXPECT_EQ(b.min_m, lo);
    EXPECT_EQ(b.max_m, hi);
    EXPECT_EQ(b.max_reach_m, reach);
  }
}

}  // namespace
}  // namespace apfstar
