#include "apfstar/baselines/ompl_planner.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

#include "apfstar/collision/motion_check.hpp"
#include "apfstar/core/number_text.hpp"
#include "apfstar/planning/path_verdict.hpp"

namespace apfstar {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

std::string num(double v) { return number_text(v, 3); }

Joints to_joints(const ob::State* state) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  Joints q;
  for (int i = 0; i < kDof; ++i) q[i] = s->values[i];
  return q;
}

void from_joints(const Joints& q, ob::State* state) {
  auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  for (int i = 0; i < kDof; ++i) s->values[i] = q[i];
}

/// What the checkers share: the model, the thresholds and the motion-check count (atomic: OMPL's
/// PRM checks from two threads).
struct CheckContext {
  const CollisionModel* model = nullptr;
  MotionCheckSettings motion;
  double floor_m = 0.0;  ///< a valid state's clearance exceeds this (margin + contact tolerance)
  std::atomic<std::int64_t> motion_checks{0};
};

class ClearanceValidity final : public ob::StateValidityChecker {
 public:
  ClearanceValidity(const ob::SpaceInformationPtr& si, const CheckContext& ctx)
      : ob::StateValidityChecker(si), ctx_(&ctx) {
    specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
  }
  bool isValid(const ob::State* state) const override {
    return si_->satisfiesBounds(state) && ctx_->model->clearance_m(to_joints(state)) > ctx_->floor_m;
  }
  double clearance(const ob::State* state) const override { return ctx_->model->clearance_m(to_joints(state)); }

 private:
  const CheckContext* ctx_;
};

class CertifiedMotion final : public ob::MotionValidator {
 public:
  CertifiedMotion(const ob::SpaceInformationPtr& si, CheckContext& ctx) : ob::MotionValidator(si), ctx_(&ctx) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    ctx_->motion_checks.fetch_add(1, std::memory_order_relaxed);
    // (MotionValidator's valid_/invalid_ statistics are not kept: they are not thread-safe.)
    if (!si_->satisfiesBounds(s2)) return false;
    return check_segment(*ctx_->model, to_joints(s1), to_joints(s2), ctx_->motion).collision_free;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    ctx_->motion_checks.fetch_add(1, std::memory_order_relaxed);
    const Joints a = to_joints(s1);
    const Joints b = to_joints(s2);
    if (si_->satisfiesBounds(s2) && check_segment(*ctx_->model, a, b, ctx_->motion).collision_free) return true;
    const double t = ompl_detail::last_valid_fraction(*ctx_->model, a, b, ctx_->motion);
    if (last_valid.first != nullptr) from_joints(a + t * (b - a), last_valid.first);
    last_valid.second = t;
    return false;
  }

 private:
  CheckContext* ctx_;
};

/// Deterministic nonzero 32-bit seed for OMPL from our 64-bit seed (splitmix64's finaliser).
std::uint_fast32_t ompl_seed(std::uint64_t seed) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  const auto s = static_cast<std::uint32_t>(z);
  return s == 0 ? 1u : s;
}

ob::PlannerPtr make_planner(const std::string& name, const ob::SpaceInformationPtr& si, const PlannerSettings& s) {
  if (name == "rrt-connect") {
    auto p = std::make_shared<og::RRTConnect>(si);
    if (s.ompl.range_rad > 0) p->setRange(s.ompl.range_rad);
    return p;
  }
  if (name == "prm") return std::make_shared<og::PRM>(si);
  if (name == "rrt-star") {
    auto p = std::make_shared<og::RRTstar>(si);
    if (s.ompl.range_rad > 0) p->setRange(s.ompl.range_rad);
    return p;
  }
  if (name == "bit-star") return std::make_shared<og::BITstar>(si);
  return nullptr;
}

std::vector<Joints> to_path(const og::PathGeometric& path) {
  std::vector<Joints> out;
  out.reserve(path.getStateCount());
  for (unsigned int i = 0; i < path.getStateCount(); ++i) out.push_back(to_joints(path.getState(i)));
  return out;
}

/// Makes the path start and end exactly at start and goal (OMPL copies the states, so this only
/// removes rounding), appending the goal through a certified segment if OMPL stopped short.
bool pin_endpoints(std::vector<Joints>& path, const Problem& p, const CheckContext& ctx) {
  if (path.empty()) return false;
  if ((path.front() - p.start).cwiseAbs().maxCoeff() > 1e-12) return false;
  path.front() = p.start;
  const double gap = (path.back() - p.goal).cwiseAbs().maxCoeff();
  if (gap <= 1e-12) {
    path.back() = p.goal;
    return true;
  }
  if (!check_segment(*ctx.model, path.back(), p.goal, ctx.motion).collision_free) return false;
  path.push_back(p.goal);
  return true;
}

}  // namespace

namespace ompl_detail {

double last_valid_fraction(const CollisionModel& model, const Joints& a, const Joints& b,
                           const MotionCheckSettings& settings) {
  const SegmentCheck full = check_segment(model, a, b, settings);
  if (full.collision_free) return 1.0;
  double lo = 0.0;
  double hi = full.stop_t;
  constexpr int kBisections = 16;
  for (int k = 0; k < kBisections && hi - lo > 1e-9; ++k) {
    // Just below the contact first: usually most of the way is free.
    const double t = k == 0 ? 0.98 * hi : 0.5 * (lo + hi);
    if (check_segment(model, a, Joints(a + t * (b - a)), settings).collision_free) {
      lo = t;
    } else {
      hi = t;
    }
  }
  return lo;
}

}  // namespace ompl_detail

const std::vector<std::string>& ompl_planner_names() {
  static const std::vector<std::string> names = {"rrt-connect", "prm", "rrt-star", "bit-star"};
  return names;
}

bool is_ompl_planner(const std::string& name) {
  const auto& n = ompl_planner_names();
  return std::find(n.begin(), n.end(), name) != n.end();
}

PlanResult plan_ompl(const Problem& problem) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed_s = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const PlannerSettings& settings = problem.settings;
  const CollisionModel& model = *problem.model;
  const Robot& robot = model.robot();

  PlanResult r;
  r.planner = settings.name;
  r.path = {problem.start};
  auto done = [&](PlanStatus status, std::string message) {
    r.status = status;
    r.message = std::move(message);
    r.planning_time_s = elapsed_s();
    return r;
  };

  CheckContext ctx;
  ctx.model = &model;
  ctx.motion.margin_m = settings.clearance_margin_m;
  ctx.floor_m = settings.clearance_margin_m + ctx.motion.contact_tolerance_m;

  if (!is_ompl_planner(settings.name)) return done(PlanStatus::kNoPath, "unknown OMPL planner '" + settings.name + "'");
  if (const int j = robot.first_joint_outside_limits(problem.start, 1e-9); j >= 0) {
    return done(PlanStatus::kBlocked,
                "the start configuration has joint " + std::to_string(j + 1) + " outside its limits");
  }
  if (const ClosestPair c = model.closest(problem.start); !(c.distance_m > ctx.floor_m)) {
    return done(PlanStatus::kBlocked, "the start configuration is in collision (" + model.describe(c) + ", clearance " +
                                          num(c.distance_m) + " m)");
  }
  if (const int j = robot.first_joint_outside_limits(problem.goal, 1e-9); j >= 0) {
    return done(PlanStatus::kNoPath,
                "the goal configuration has joint " + std::to_string(j + 1) + " outside its limits");
  }
  if (const ClosestPair c = model.closest(problem.goal); !(c.distance_m > ctx.floor_m)) {
    return done(PlanStatus::kNoPath, "the goal configuration is in collision (" + model.describe(c) + ", clearance " +
                                         num(c.distance_m) + " m)");
  }

  // Before anything that owns an RNG exists (see the header: seeding).
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(ompl_seed(settings.seed));

  auto space = std::make_shared<ob::RealVectorStateSpace>(kDof);
  ob::RealVectorBounds bounds(kDof);
  for (int i = 0; i < kDof; ++i) {
    // Clamp-tolerant: endpoints within 1e-9 rad of a limit are accepted above.
    bounds.setLow(i, std::min(robot.joints[i].min_rad, std::min(problem.start[i], problem.goal[i])));
    bounds.setHigh(i, std::max(robot.joints[i].max_rad, std::max(problem.start[i], problem.goal[i])));
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<ClearanceValidity>(si, ctx));
  si->setMotionValidator(std::make_shared<CertifiedMotion>(si, ctx));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  {
    ob::ScopedState<> start(space), goal(space);
    from_joints(problem.start, start.get());
    from_joints(problem.goal, goal.get());
    pdef->setStartAndGoalStates(start, goal);
  }
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  if (settings.ompl.first_solution) {
    objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  }
  pdef->setOptimizationObjective(objective);

  ob::PlannerPtr planner = make_planner(settings.name, si, settings);
  planner->setProblemDefinition(pdef);
  planner->setup();

  const double budget_s = std::max(0.0, settings.budget.time_limit_s - elapsed_s());
  const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(budget_s));
  const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;
  const bool approximate = status == ob::PlannerStatus::APPROXIMATE_SOLUTION;

  if (!exact) {
    r.iterations = ctx.motion_checks.load();
    std::string text = settings.name + " found no path within the " + num(settings.budget.time_limit_s) +
                       " s budget (OMPL: " + status.asString() + ")";
    if (approximate && pdef->getSolutionPath()) {
      auto* found = pdef->getSolutionPath()->as<og::PathGeometric>();
      std::vector<Joints> partial = to_path(*found);
      if (!partial.empty() && (partial.front() - problem.start).cwiseAbs().maxCoeff() <= 1e-12 &&
          check_path(model, partial, ctx.motion).collision_free) {
        partial.front() = problem.start;
        r.path = std::move(partial);
        text += "; the path is its approximate solution, " +
                num((model.kinematics().flange_position(r.path.back()) - problem.goal_position_m).norm()) +
                " m from the target";
      }
    }
    return done(PlanStatus::kTimeBudget, text);
  }

  auto* found = pdef->getSolutionPath()->as<og::PathGeometric>();
  std::vector<Joints> raw = to_path(*found);
  const std::size_t raw_states = raw.size();
  std::vector<Joints> path;
  bool simplified = false;
  if (settings.ompl.simplify) {
    og::PathGeometric copy(*found);
    og::PathSimplifier simplifier(si);
    const double left_s = std::max(0.0, settings.budget.time_limit_s - elapsed_s());
    simplifier.simplify(copy, ob::timedPlannerTerminationCondition(left_s), true);
    path = to_path(copy);
    simplified = pin_endpoints(path, problem, ctx) && !certification_failure(problem, path);
  }
  std::string note;
  if (!simplified) {
    if (settings.ompl.simplify) note = " (its simplified path failed certification: kept as found)";
    path = std::move(raw);
    if (!pin_endpoints(path, problem, ctx) || certification_failure(problem, path)) {
      r.iterations = ctx.motion_checks.load();
      return done(PlanStatus::kNoPath, settings.name +
                                           "'s path failed re-certification (a collision or a wrong "
                                           "endpoint): not returned");
    }
  }
  r.iterations = ctx.motion_checks.load();
  r.path = std::move(path);
  return done(PlanStatus::kReached,
              settings.name + " reached the goal: " + std::to_string(r.path.size()) + " waypoints" +
                  (simplified ? " after simplification (" + std::to_string(raw_states) + " as found)" : "") + note +
                  ", every segment certified");
}

}  // namespace apfstar
