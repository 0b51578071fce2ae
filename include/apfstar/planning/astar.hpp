// Joint-space A* on a lattice (Eqs. 22-23), toward a target configuration.
//
// Lattice: the nodes are from + mu k, k in Z^6 (mu = astar_step_deg, the paper's 0.5 deg), so
// the search starts exactly at `from`. Neighbours: the 12 single-joint moves +-mu (default), or
// all 3^6 - 1 combinations of {-mu, 0, +mu} (astar_full_neighbourhood). Every edge is certified
// by check_segment before a node is reached through it; nodes outside the joint limits are not
// generated. The closed set and the node table are an open-addressing hash map keyed on the
// integer lattice coordinates k.
//
// Cost: g = the joint path length, sum of Euclidean steps (Eq. 22): mu for an axis move,
// mu sqrt(m) for a move of m joints at once. Heuristic: h = the Chebyshev distance
// max_m |q_m - target_m| (Eq. 23). Every edge costs at least mu and lowers h by at most mu, and
// the last edge to the target costs |q - target|_2 >= |q - target|_inf, so h is consistent
// (hence admissible). Ordering: f = g + w h (weighted A*). w = 1 is the paper's plain A* and
// returns a lattice-optimal path; w > 1 returns a path costing at most w times the optimum
// (Pohl's bound for an admissible h) and expands far fewer nodes; w = 0 is Dijkstra.
//
// Termination: from a node within one lattice step of the target (Chebyshev <= mu) the target
// itself is a neighbour, joined by a certified straight segment of cost |q - target|_2; the
// search ends when the target is taken from the open list (so the w = 1 path is optimal).
// Optionally (connect rule: every N expansions, and at every expansion within a radius) the
// straight segment from the node being expanded to the target is tried and, when certified,
// ends the search at once (Hybrid A*'s "analytic expansion": fast, not optimal).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "apfstar/collision/motion_check.hpp"
#include "apfstar/planning/apf.hpp"
#include "apfstar/planning/budget.hpp"

namespace apfstar {

struct AStarSettings {
  double step_rad = deg_to_rad(0.5);   ///< mu
  double weight = 1.0;                 ///< w of f = g + w h
  bool full_neighbourhood = false;     ///< 3^6 - 1 neighbours instead of 12
  std::int64_t max_expansions = 3000;  ///< for this search
  GoalConnectRule connect{0, 0.0};     ///< analytic expansion toward the target (off: 0, 0)
  std::array<bool, kDof> active{true, true, true, true, true, true};  ///< joints that may move
  MotionCheckSettings motion;
};

/// The planner settings' A* part (mu, w, neighbourhood, expansions, the connect rule, margin).
[[nodiscard]] AStarSettings astar_settings(const PlannerSettings& settings);

struct AStarOutcome {
  enum class Status {
    kReached,         ///< the path to the target was appended
    kExhausted,       ///< the open list ran empty: the target is not reachable on the lattice
    kExpansionLimit,  ///< max_expansions spent
    kBudget,          ///< the shared iteration or time budget spent
  };
  Status status = Status::kExhausted;
  double cost_rad = 0.0;            ///< joint length of the appended path (kReached)
  std::int64_t expansions = 0;      ///< nodes expanded (each is one iteration of the budget)
  Joints nearest = Joints::Zero();  ///< the expanded node closest to the target (Chebyshev)
};

/// Reusable search workspace (node table, open list, hash map): one per planner run; a search
/// clears it without giving its memory back.
class JointAStar {
 public:
  /// Keeps a reference to `model`, which must outlive it.
  explicit JointAStar(const CollisionModel& model);

  /// Searches from `from` (certified free) to `target`; on kReached appends the path (without
  /// `from`, ending exactly at `target`) to `path`.
  AStarOutcome search(const Joints& from, const Joints& target, const AStarSettings& settings, PlanBudget& budget,
                      std::vector<Joints>& path);

  /// After a search: appends the certified lattice path from `from` to the expanded node
  /// closest to the target (AStarOutcome::nearest), without `from`: the partial path of a
  /// failed search.
  void append_path_to_nearest(std::vector<Joints>& path) const;

 private:
  using Key = std::array<std::int32_t, kDof>;
  struct Node {
    Joints q;
    Key key;
    double g;
    int parent;
    bool closed;
    bool blocked;  ///< the configuration itself is in contact
  };
  struct Entry {
    double f;
    double h;
    int node;
    double g;
  };
  struct EntryAfter {
    bool operator()(const Entry& a, const Entry& b) const;
  };

  int find_or_add(const Key& key, const Joints& from, double step_rad);
  void clear();
  void append_chain(int last, std::vector<Joints>& path) const;

  const CollisionModel* model_;
  std::vector<Node> nodes_;
  std::vector<Entry> open_;
  std::vector<std::int32_t> table_;  ///< open addressing, -1 empty, size a power of two
  std::vector<Key> moves_;
  int nearest_node_ = 0;
};

}  // namespace apfstar
