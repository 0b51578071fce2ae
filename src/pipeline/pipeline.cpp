#include "apfstar/pipeline/pipeline.hpp"

#include <chrono>

#include "apfstar/registry/planners.hpp"
#include "apfstar/trajectory/shortening.hpp"

namespace apfstar {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TimingSettings timing_settings(const PlannerSettings& settings, double clearance_m) {
  TimingSettings t;
  t.speed_scale = settings.trajectory.speed_scale;
  t.sample_rate_hz = settings.trajectory.sample_rate_hz;
  t.blend_deviation_rad = deg_to_rad(settings.trajectory.blend_deviation_deg);
  t.motion.margin_m = clearance_m;
  return t;
}

void check_trajectory_size(const Problem& problem) {
  const TrajectorySettings& t = problem.settings.trajectory;
  check_trajectory_samples(
      min_duration_s(joint_limits(problem.model->robot(), t.speed_scale), problem.start, problem.goal),
      t.sample_rate_hz, /*at_least=*/true);
}

PipelineResult run_pipeline(const Problem& problem, const PipelineOptions& options) {
  const PlannerSettings& s = problem.settings;
  const CollisionModel& model = *problem.model;
  PipelineResult out;
  out.planner = options.planner ? options.planner(problem) : plan(problem);
  out.times.planning_s = out.planner.planning_time_s;

  auto t0 = std::chrono::steady_clock::now();
  out.raw = measure_path(model, out.planner.path, problem.goal_position_m);
  out.times.measuring_s = seconds_since(t0);
  out.path = out.planner.path;
  out.metrics = out.raw;

  ShorteningOutcome& sh = out.shortening;
  if (!options.shorten) {
    sh.reason = "--raw: the planner's path as found";
  } else if (!out.planner.success() || !out.raw.collision_free) {
    sh.reason = "the planner did not reach the goal: its partial path is reported as found";
  } else {
    t0 = std::chrono::steady_clock::now();
    const ShortenedPath shortened = shorten_path(model, out.planner.path, out.raw, s);
    const PathMetrics m = measure_path(model, shortened.path, problem.goal_position_m);
    out.times.shortening_s = seconds_since(t0);
    if (!m.collision_free) {  // cannot happen (every new segment is certified); never report it
      sh.reason = "the shortened path failed its re-check: the planner's path is reported";
    } else {
      out.path = shortened.path;
      out.metrics = m;
      sh.applied = true;
      sh.shortcut_attempts = s.shortening.shortcut_attempts;
      sh.seed = s.seed;
      sh.smoothing_deviation_deg = s.shortening.smoothing_deviation_deg;
      sh.random_shortcuts = shortened.shortcut.random_accepted;
      sh.greedy_shortcuts = shortened.shortcut.greedy_accepted;
      sh.smoothed_corners = shortened.smoothing.smoothed_corners;
      sh.kept_corners = shortened.smoothing.kept_corners;
      sh.clearance_kept_m = shortened.clearance_kept_m;
    }
  }

  // The blends keep the clearance the shortening kept (the same rule, also for a --raw path).
  out.timing = timing_settings(s, clearance_to_keep_m(out.raw.min_clearance_m, s.shortening, s.clearance_margin_m));
  out.limits = joint_limits(model.robot(), out.timing.speed_scale);
  if (options.time && out.success()) {
    t0 = std::chrono::steady_clock::now();
    out.trajectory = plan_trajectory(model, out.path, out.timing);
    out.times.trajectory_s = seconds_since(t0);
  }
  return out;
}

}  // namespace apfstar
