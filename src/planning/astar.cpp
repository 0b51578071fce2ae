// Joint-space lattice A* (Eqs. 22-23), and `astar`: that search from the start to the goal.
#include "apfstar/planning/astar.hpp"

#include <algorithm>
#include <cmath>

#include "apfstar/planning/planner.hpp"
#include "planner_common.hpp"

namespace apfstar {
namespace {

std::uint64_t hash_key(const std::array<std::int32_t, kDof>& k) {
  std::uint64_t h = 0x9E3779B97F4A7C15ull;
  for (const std::int32_t v : k) {
    h ^= static_cast<std::uint32_t>(v);
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 29;
  }
  return h;
}

double chebyshev(const Joints& a, const Joints& b) { return (a - b).cwiseAbs().maxCoeff(); }

}  // namespace

AStarSettings astar_settings(const PlannerSettings& s) {
  AStarSettings a;
  a.step_rad = deg_to_rad(s.astar.step_deg);
  a.weight = s.astar.weight;
  a.full_neighbourhood = s.astar.full_neighbourhood;
  a.max_expansions = s.astar.max_expansions;
  // The straight segment to the target (analytic expansion) is part of the straight-line finish.
  a.connect = s.descent.straight_line_finish ? goal_connect_rule(s) : GoalConnectRule{0, 0.0};
  a.motion = motion_settings(s);
  return a;
}

bool JointAStar::EntryAfter::operator()(const Entry& a, const Entry& b) const {
  // std heap: "a after b" puts the smallest f on top; ties: smaller h, then the older node.
  if (a.f != b.f) return a.f > b.f;
  if (a.h != b.h) return a.h > b.h;
  return a.node > b.node;
}

JointAStar::JointAStar(const CollisionModel& model) : model_(&model) {}

void JointAStar::clear() {
  nodes_.clear();
  open_.clear();
  std::fill(table_.begin(), table_.end(), -1);
}

int JointAStar::find_or_add(const Key& key, const Joints& from, double step_rad) {
  if (table_.empty() || 2 * (nodes_.size() + 1) > table_.size()) {
    // Grow (rarely: the table is kept between searches) and rehash.
    std::vector<std::int32_t> bigger(std::max<std::size_t>(1024, 2 * table_.size()), -1);
    const std::size_t mask = bigger.size() - 1;
    for (std::size_t n = 0; n < nodes_.size(); ++n) {
      std::size_t i = hash_key(nodes_[n].key) & mask;
      while (bigger[i] >= 0) i = (i + 1) & mask;
      bigger[i] = static_cast<std::int32_t>(n);
    }
    table_.swap(bigger);
  }
  const std::size_t mask = table_.size() - 1;
  std::size_t i = hash_key(key) & mask;
  while (table_[i] >= 0) {
    if (nodes_[table_[i]].key == key) return table_[i];
    i = (i + 1) & mask;
  }
  Node n;
  n.key = key;
  for (int j = 0; j < kDof; ++j) n.q[j] = from[j] + step_rad * key[j];
  n.g = std::numeric_limits<double>::infinity();
  n.parent = -1;
  n.closed = false;
  n.blocked = false;
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back(n);
  table_[i] = id;
  return id;
}

void JointAStar::append_chain(int last, std::vector<Joints>& path) const {
  const std::size_t first = path.size();
  for (int n = last; n > 0; n = nodes_[n].parent) path.push_back(nodes_[n].q);  // node 0 is `from`
  std::reverse(path.begin() + static_cast<std::ptrdiff_t>(first), path.end());
}

void JointAStar::append_path_to_nearest(std::vector<Joints>& path) const {
  if (!nodes_.empty()) append_chain(nearest_node_, path);
}

AStarOutcome JointAStar::search(const Joints& from, const Joints& target, const AStarSettings& s, PlanBudget& budget,
                                std::vector<Joints>& path) {
  const CollisionModel& model = *model_;
  const Robot& robot = model.robot();
  const Joints lo = robot.lower_limits();
  const Joints hi = robot.upper_limits();
  const double mu = s.step_rad;
  const double one_step = mu * (1.0 + 1e-9);

  // The move set: axis moves, or all of {-1, 0, 1}^6 \ {0}, over the active joints.
  moves_.clear();
  if (s.full_neighbourhood) {
    for (int code = 0; code < 729; ++code) {
      Key m{};
      int c = code;
      bool ok = true, any = false;
      for (int j = 0; j < kDof; ++j, c /= 3) {
        m[j] = c % 3 - 1;
        if (m[j] != 0) {
          any = true;
          ok = ok && s.active[j];
        }
      }
      if (ok && any) moves_.push_back(m);
    }
  } else {
    for (int j = 0; j < kDof; ++j) {
      if (!s.active[j]) continue;
      for (const int sign : {-1, 1}) {
        Key m{};
        m[j] = sign;
        moves_.push_back(m);
      }
    }
  }

  clear();
  nearest_node_ = 0;
  AStarOutcome out;
  out.nearest = from;
  double nearest_h = chebyshev(from, target);
  const EntryAfter after;
  auto push = [&](int node, double g, double h) {
    open_.push_back({g + s.weight * h, h, node, g});
    std::push_heap(open_.begin(), open_.end(), after);
  };
  auto append_path = [&](int last) {
    append_chain(last, path);
    path.push_back(target);
  };

  const int root = find_or_add(Key{}, from, mu);
  nodes_[root].q = from;
  nodes_[root].g = 0.0;
  push(root, 0.0, nearest_h);
  double goal_g = std::numeric_limits<double>::infinity();
  int goal_parent = -1;
  constexpr int kGoal = -1;  // the target's entries in the open list
  std::int64_t since_try = std::numeric_limits<std::int64_t>::max();

  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), after);
    const Entry e = open_.back();
    open_.pop_back();
    if (e.node == kGoal) {
      if (e.g > goal_g) continue;  // stale
      append_path(goal_parent);
      out.status = AStarOutcome::Status::kReached;
      out.cost_rad = goal_g;
      return out;
    }
    Node& n = nodes_[e.node];
    if (n.closed || e.g > n.g) continue;  // stale entry
    if (out.expansions >= s.max_expansions) {
      out.status = AStarOutcome::Status::kExpansionLimit;
      return out;
    }
    if (!budget.spend()) {
      out.status = AStarOutcome::Status::kBudget;
      return out;
    }
    ++out.expansions;
    n.closed = true;
    const int id = e.node;
    const Joints q = n.q;
    const double g = n.g;
    const double h = e.h;
    if (h < nearest_h) {
      nearest_h = h;
      out.nearest = q;
      nearest_node_ = id;
    }
    // Analytic expansion (optional) and the terminal edge to the target.
    const bool try_now = s.connect.due(since_try, q, target);
    if (try_now) since_try = 0;
    if (since_try < std::numeric_limits<std::int64_t>::max()) ++since_try;
    if (try_now || h <= one_step) {
      const double to_target = (target - q).norm();
      if ((try_now || g + to_target < goal_g) && check_segment(model, q, target, s.motion).collision_free) {
        if (try_now) {
          append_path(id);
          out.status = AStarOutcome::Status::kReached;
          out.cost_rad = g + to_target;
          return out;
        }
        goal_g = g + to_target;
        goal_parent = id;
        open_.push_back({goal_g, 0.0, kGoal, goal_g});
        std::push_heap(open_.begin(), open_.end(), after);
      }
    }
    const Key key = n.key;  // `n` may move when nodes_ grows
    for (const Key& m : moves_) {
      Key k2;
      int moved = 0;
      bool inside = true;
      for (int j = 0; j < kDof; ++j) {
        k2[j] = key[j] + m[j];
        moved += m[j] != 0;
      }
      Joints q2;
      for (int j = 0; j < kDof; ++j) {
        q2[j] = from[j] + mu * k2[j];
        inside = inside && q2[j] >= lo[j] && q2[j] <= hi[j];
      }
      if (!inside) continue;
      const double g2 = g + (moved == 1 ? mu : mu * std::sqrt(static_cast<double>(moved)));
      const int id2 = find_or_add(k2, from, mu);
      Node& n2 = nodes_[id2];
      if (n2.closed || n2.blocked || n2.g <= g2) continue;
      const SegmentCheck c = check_segment(model, q, n2.q, s.motion);
      if (!c.collision_free) {
        if (!c.budget_exhausted && c.stop_t >= 1.0) nodes_[id2].blocked = true;
        continue;
      }
      n2.g = g2;
      n2.parent = id;
      push(id2, g2, chebyshev(n2.q, target));
    }
  }
  out.status = AStarOutcome::Status::kExhausted;
  return out;
}

PlanResult plan_astar(const Problem& problem) {
  const PlannerSettings& s = problem.settings;
  PlanBudget budget(s.budget.max_iterations, s.budget.time_limit_s);
  if (auto bad = detail::check_endpoints(problem, "astar", true)) return *bad;
  PlanResult r;
  r.planner = "astar";
  r.path.push_back(problem.start);
  AStarSettings a = astar_settings(s);
  a.max_expansions = s.budget.max_iterations;  // one search: the whole budget
  JointAStar search(*problem.model);
  const AStarOutcome o = search.search(problem.start, problem.goal, a, budget, r.path);
  const double near = detail::target_distance_m(problem, o.nearest);
  switch (o.status) {
    case AStarOutcome::Status::kReached:
      r.status = PlanStatus::kReached;
      r.message = "reached the goal configuration after " + std::to_string(o.expansions) + " expansions (joint path " +
                  detail::num(o.cost_rad) + " rad)";
      break;
    case AStarOutcome::Status::kExhausted:
      r.status = PlanStatus::kNoPath;
      r.message = "no path on the " + detail::num(s.astar.step_deg) + " deg lattice: the search exhausted " +
                  std::to_string(o.expansions) + " reachable nodes, the nearest " + detail::num(near) +
                  " m from the target";
      break;
    case AStarOutcome::Status::kExpansionLimit:
    case AStarOutcome::Status::kBudget:
      r.status = detail::budget_status(budget);
      r.message = std::string(budget.time_spent() ? "ran out of time" : "ran out of iterations") + " after " +
                  std::to_string(o.expansions) + " expansions, the nearest node " + detail::num(near) +
                  " m from the target";
      break;
  }
  if (!r.success()) search.append_path_to_nearest(r.path);  // the partial path reached
  detail::finish(r, budget);
  return r;
}

}  // namespace apfstar
