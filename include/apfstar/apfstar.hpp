// apfstar in one include, for a program that plans: the robot and its kinematics, the collision
// model and the certified checks, the settings, every planner by name, the pipeline `apfstar plan`
// runs, and the scenario and report files. Link apfstar::io and apfstar::pipeline (find_package
// (apfstar CONFIG) brings the rest). The bench and the viewer page have their own headers.
#pragma once

#include "apfstar/collision/collision_model.hpp"
#include "apfstar/collision/motion_check.hpp"
#include "apfstar/core/error.hpp"
#include "apfstar/core/types.hpp"
#include "apfstar/io/export.hpp"
#include "apfstar/io/report_file.hpp"
#include "apfstar/io/scenario_file.hpp"
#include "apfstar/io/scenario_problem.hpp"
#include "apfstar/kinematics/forward.hpp"
#include "apfstar/kinematics/inverse.hpp"
#include "apfstar/kinematics/jacobian.hpp"
#include "apfstar/pipeline/pipeline.hpp"
#include "apfstar/planning/path_metrics.hpp"
#include "apfstar/planning/path_verdict.hpp"
#include "apfstar/planning/problem.hpp"
#include "apfstar/planning/settings.hpp"
#include "apfstar/registry/planners.hpp"
#include "apfstar/robot/robot.hpp"
