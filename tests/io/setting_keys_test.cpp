// The flat keys of a scenario's `planner:` section and `--set` reach the nested settings of each
// planner and stage: every key its own member, in range, switches as 0/1 or false/true.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "apfstar/core/error.hpp"
#include "apfstar/io/scenario_file.hpp"
#include "apfstar/planning/settings.hpp"

namespace apfstar {
namespace {

/// Every key's value in `s`, as a number (text keys: 0 or 1 for "is apf-astar").
std::map<std::string, double> values(PlannerSettings& s) {
  std::map<std::string, double> v;
  for (const SettingKey& k : planner_setting_keys()) {
    if (k.text) v[k.key] = k.text(s) == "apf-astar" ? 1.0 : 0.0;
    if (k.real) v[k.key] = k.real(s);
    if (k.integer) v[k.key] = static_cast<double>(k.integer(s));
    if (k.unsigned_integer) v[k.key] = static_cast<double>(k.unsigned_integer(s));
    if (k.boolean) v[k.key] = k.boolean(s) ? 1.0 : 0.0;
  }
  return v;
}

TEST(SettingKeys, EachKeyHasExactlyOneAccessorAndAUniqueName) {
  std::set<std::string> names;
  for (const SettingKey& k : planner_setting_keys()) {
    EXPECT_TRUE(names.insert(k.key).second) << k.key;
    const int accessors = (k.text != nullptr) + (k.real != nullptr) + (k.integer != nullptr) +
                          (k.unsigned_integer != nullptr) + (k.boolean != nullptr);
    EXPECT_EQ(accessors, 1) << k.key;
  }
  EXPECT_EQ(names.size(), 41u) << "the keys of docs/file-formats.md and docs/planners.md";
}

TEST(SettingKeys, EachKeyChangesItsOwnValueAndNoOther) {
  for (const SettingKey& k : planner_setting_keys()) {
    if (k.text) continue;
    PlannerSettings s;
    const std::map<std::string, double> before = values(s);
    // A value in range that differs from the default: the other end of the range from it.
    const double old = before.at(k.key);
    double v = old == k.max_value ? k.min_value : k.max_value;
    if (k.kind == SettingKey::Kind::kReal) v = old == k.min_value ? 0.5 * (k.min_value + k.max_value) : k.min_value;
    char text[64];
    std::snprintf(text, sizeof text, "%.17g", v);
    apply_planner_setting(s, k.key, text, "--set");
    const std::map<std::string, double> after = values(s);
    for (const auto& [key, value] : after) {
      if (key == k.key) {
        EXPECT_EQ(value, v) << key;
      } else {
        EXPECT_EQ(value, before.at(key)) << "setting " << k.key << " changed " << key;
      }
    }
  }
}

TEST(SettingKeys, SwitchesTakeZeroOneFalseTrueAndNothingElse) {
  for (const char* key :
       {"repel_self", "astar_full_neighbourhood", "ompl_simplify", "ompl_first_solution", "surface_distances",
        "repel_links", "normalised_step", "classical_jacobian", "straight_line_finish"}) {
    PlannerSettings s;
    const SettingKey* k = nullptr;
    for (const SettingKey& c : planner_setting_keys()) {
      if (std::string(c.key) == key) k = &c;
    }
    ASSERT_NE(k, nullptr) << key;
    ASSERT_NE(k->boolean, nullptr) << key;
    for (const auto& [text, value] :
         std::map<std::string, bool>{{"0", false}, {"1", true}, {"false", false}, {"true", true}}) {
      apply_planner_setting(s, key, text, "--set");
      EXPECT_EQ(k->boolean(s), value) << key << "=" << text;
    }
    for (const char* bad : {"2", "-1", "0.5", "yes please"}) {
      EXPECT_THROW(apply_planner_setting(s, key, bad, "--set"), InputError) << key << "=" << bad;
    }
  }
}

TEST(SettingKeys, ScenarioSectionReachesTheNestedSettings) {
  const Scenario sc = parse_scenario_text(
      "start: {joints_deg: [0, 0, 0, 0, 0, 0]}\n"
      "goal: {joints_deg: [10, 0, 0, 0, 0, 0]}\n"
      "planner: {name: astar, max_iterations: 77, astar_step_deg: 1.5, astar_full_neighbourhood: true,\n"
      "          repel_self: 0, speed_scale: 0.5, smoothing_deviation_deg: 2, tabu_radius_deg: 7}\n",
      "s.yaml");
  const PlannerSettings& p = sc.planner;
  EXPECT_EQ(p.name, "astar");
  EXPECT_EQ(p.budget.max_iterations, 77);
  EXPECT_EQ(p.astar.step_deg, 1.5);
  EXPECT_TRUE(p.astar.full_neighbourhood);
  EXPECT_FALSE(p.field.repel_self);
  EXPECT_EQ(p.trajectory.speed_scale, 0.5);
  EXPECT_EQ(p.shortening.smoothing_deviation_deg, 2.0);
  EXPECT_EQ(p.escape.tabu_radius_deg, 7.0);
  EXPECT_EQ(p.descent.step_deg, 2.0) << "untouched: the paper's lambda";
}

}  // namespace
}  // namespace apfstar
