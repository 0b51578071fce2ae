#include "apfstar/planning/connect_search.hpp"

#include <algorithm>
#include <utility>

#include "apfstar/kinematics/workspace.hpp"

namespace apfstar {
namespace {

struct Node {
  Joints q;
  int parent;
};

int nearest(const std::vector<Node>& tree, const Joints& q) {
  int best = 0;
  double best_d = (tree[0].q - q).squaredNorm();
  for (std::size_t i = 1; i < tree.size(); ++i) {
    const double d = (tree[i].q - q).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

}  // namespace

bool connect_search(const CollisionModel& model, const Joints& from, const Joints& goal,
                    const ConnectSearchSettings& settings, std::mt19937_64& rng, PlanBudget& budget,
                    std::vector<Joints>& path) {
  const Robot& robot = model.robot();
  std::vector<Node> trees[2] = {{{from, -1}}, {{goal, -1}}};
  // Extends `tree` from its node nearest q toward q by certified steps; returns the last node
  // added (or the nearest, if none) and whether q itself was reached. `greedy`: keep stepping.
  // Returns {-1, false} when the budget is spent.
  auto extend = [&](std::vector<Node>& tree, const Joints& q, bool greedy) -> std::pair<int, bool> {
    int at = nearest(tree, q);
    for (;;) {
      if (!budget.spend()) return {-1, false};
      const Joints d = q - tree[at].q;
      const double length = d.norm();
      const bool last = length <= settings.step_rad;
      const Joints next = last ? q : Joints(tree[at].q + d * (settings.step_rad / length));
      if (!check_segment(model, tree[at].q, next, settings.motion).collision_free) return {at, false};
      tree.push_back({next, at});
      at = static_cast<int>(tree.size()) - 1;
      if (last || !greedy) return {at, last};
    }
  };
  for (int round = 0;; ++round) {
    const int a = round % 2;
    std::vector<Node>& ta = trees[a];
    std::vector<Node>& tb = trees[1 - a];
    Joints sample;
    for (int j = 0; j < kDof; ++j) {
      const DhJoint& jt = robot.joints[j];
      sample[j] = jt.min_rad + (jt.max_rad - jt.min_rad) * unit_uniform(rng());
    }
    const auto [added, reached_sample] = extend(ta, sample, false);
    (void)reached_sample;
    if (added < 0) return false;
    const auto [met, connected] = extend(tb, ta[added].q, true);
    if (met < 0) return false;
    if (!connected) continue;
    // ta: the meeting point back to its root; tb: on from the meeting point to its root.
    std::vector<Joints> joined;
    for (int n = added; n >= 0; n = ta[n].parent) joined.push_back(ta[n].q);
    std::reverse(joined.begin(), joined.end());
    for (int n = tb[met].parent; n >= 0; n = tb[n].parent) joined.push_back(tb[n].q);
    if (a == 1) std::reverse(joined.begin(), joined.end());  // from `from` to `goal`
    path.insert(path.end(), joined.begin() + 1, joined.end());
    return true;
  }
}

}  // namespace apfstar
