// The Python module apfstar._core (docs/python.md): the handles and conversions of binding.hpp,
// the exception translation, and the module's registration.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>

#include "apfstar/core/error.hpp"
#include "apfstar/io/robot_file.hpp"
#include "apfstar/io/scenario_problem.hpp"
#include "apfstar/io/urdf_file.hpp"
#include "binding.hpp"

namespace apfstar::python {

RobotHandle::RobotHandle(Robot r, std::vector<SourceFile> files)
    : robot(std::move(r)), fk(robot), sources(std::move(files)) {}

std::shared_ptr<RobotHandle> robot_from_sources(const std::vector<SourceFile>& sources) {
  if (sources.empty()) return std::make_shared<RobotHandle>(irb120());
  const SourceFile& first = sources.front();
  if (!has_urdf_suffix(first.file)) {
    return std::make_shared<RobotHandle>(parse_robot_text(first.text, first.file), sources);
  }
  if (sources.size() > 1) {
    return std::make_shared<RobotHandle>(parse_urdf_text(first.text, first.file, sources[1].text, sources[1].file),
                                         sources);
  }
  return std::make_shared<RobotHandle>(parse_urdf_text(first.text, first.file), sources);
}

ScenarioHandle::ScenarioHandle(Scenario s, std::string scene_name)
    : scenario(std::move(s)),
      name(std::move(scene_name)),
      model(std::make_shared<const CollisionModel>(scenario.robot, scenario.obstacles, scenario.tool)) {}

const Problem* ScenarioHandle::problem_if_possible() const {
  if (!resolved_) {
    try {
      problem_ = resolve_problem(scenario);
    } catch (const InputError& e) {
      error_ = e.what();
    }
    resolved_ = true;
  }
  return problem_ ? &*problem_ : nullptr;
}

const Problem& ScenarioHandle::problem() const {
  if (const Problem* p = problem_if_possible()) return *p;
  throw InputError(error_);
}

namespace {

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

void require_finite(const Array& a, const char* what) {
  const double* d = a.data();
  for (py::ssize_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(d[i])) {
      throw InputError(std::string(what) + ": value " + std::to_string(i) + " is not finite (" + std::to_string(d[i]) +
                       ")");
    }
  }
}

}  // namespace

Joints joints_of(const Array& a, const char* what) {
  if (a.ndim() != 1 || a.shape(0) != kDof) {
    throw InputError(std::string(what) + ": expected 6 joint values (radians, shape (6,)), got shape " + shape_text(a));
  }
  require_finite(a, what);
  return Eigen::Map<const Joints>(a.data());
}

std::vector<Joints> path_of(const Array& a, const char* what) {
  if (a.ndim() != 2 || a.shape(1) != kDof || a.shape(0) < 1) {
    throw InputError(std::string(what) +
                     ": expected a path of N >= 1 configurations (radians, shape (N, 6)), got shape " + shape_text(a));
  }
  require_finite(a, what);
  std::vector<Joints> out(static_cast<std::size_t>(a.shape(0)));
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = Eigen::Map<const Joints>(a.data() + kDof * i);
  return out;
}

Vec3 vec3_of(const Array& a, const char* what) {
  if (a.ndim() != 1 || a.shape(0) != 3) {
    throw InputError(std::string(what) + ": expected a point [x, y, z] (metres, shape (3,)), got shape " +
                     shape_text(a));
  }
  require_finite(a, what);
  return Eigen::Map<const Vec3>(a.data());
}

Frame frame_of(const Array& a, const char* what) {
  if (a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4) {
    throw InputError(std::string(what) + ": expected a 4x4 homogeneous transform (metres), got shape " + shape_text(a));
  }
  require_finite(a, what);
  const auto m = a.unchecked<2>();
  Frame f;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) f.rotation(r, c) = m(r, c);
    f.origin_m[r] = m(r, 3);
  }
  if (m(3, 0) != 0.0 || m(3, 1) != 0.0 || m(3, 2) != 0.0 || m(3, 3) != 1.0) {
    throw InputError(std::string(what) + ": the last row must be [0, 0, 0, 1]");
  }
  const double orthogonality = (f.rotation.transpose() * f.rotation - Mat3::Identity()).cwiseAbs().maxCoeff();
  if (orthogonality > 1e-6 || f.rotation.determinant() < 0.0) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  ": the upper-left 3x3 block is not a rotation (|R^T R - I| = %.3g, det %.6g; within 1e-6, det +1)",
                  orthogonality, f.rotation.determinant());
    throw InputError(std::string(what) + buf);
  }
  return f;
}

py::array_t<double> to_array(const Joints& q) {
  py::array_t<double> out(kDof);
  std::copy(q.data(), q.data() + kDof, out.mutable_data());
  return out;
}

py::array_t<double> to_array(const Vec3& v) {
  py::array_t<double> out(3);
  std::copy(v.data(), v.data() + 3, out.mutable_data());
  return out;
}

py::array_t<double> path_array(std::size_t rows) {
  return py::array_t<double>({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(kDof)});
}

py::array_t<double> to_array(const std::vector<Joints>& path) {
  py::array_t<double> out = path_array(path.size());
  double* d = out.mutable_data();
  for (const Joints& q : path) d = std::copy(q.data(), q.data() + kDof, d);
  return out;
}

py::array_t<double> to_array(const Frame& f) {
  py::array_t<double> out({4, 4});
  auto m = out.mutable_unchecked<2>();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) m(r, c) = r < 3 ? (c < 3 ? f.rotation(r, c) : f.origin_m[r]) : (c == 3 ? 1.0 : 0.0);
  }
  return out;
}

std::vector<SettingOverride> overrides_of(const py::object& planner, const py::dict& settings) {
  std::vector<SettingOverride> out;
  if (!planner.is_none()) {
    if (!py::isinstance<py::str>(planner)) throw py::type_error("planner: expected a planner name (str) or None");
    out.push_back({"name", planner.cast<std::string>()});
  }
  for (const auto& [k, v] : settings) {
    const std::string key = py::str(k);
    std::string text;
    if (py::isinstance<py::bool_>(v)) {
      text = v.cast<bool>() ? "true" : "false";
    } else if (py::isinstance<py::int_>(v) || PyIndex_Check(v.ptr())) {  // int, numpy integers
      text = py::str(py::int_(py::reinterpret_borrow<py::object>(v)));
    } else if (py::isinstance<py::float_>(v) || py::hasattr(v, "__float__")) {  // float, numpy floats
      text = py::repr(py::float_(py::reinterpret_borrow<py::object>(v)));  // the shortest text that reads back exactly
    } else if (py::isinstance<py::str>(v)) {
      text = v.cast<std::string>();
    } else {
      throw py::type_error("setting " + key + ": expected a bool, int, float or str, got " +
                           std::string(py::str(py::type::of(v).attr("__name__"))));
    }
    out.push_back({key, text});
  }
  return out;
}

Problem problem_with(const ScenarioHandle& scenario, const std::vector<SettingOverride>& overrides) {
  // The command line's order: the settings first (plan applies them to the scenario's planner
  // section before resolving), then the problem.
  PlannerSettings settings = scenario.scenario.planner;
  for (const SettingOverride& o : overrides) {
    apply_planner_setting(settings, o.key, o.value, o.key == "name" ? "--planner" : "--set " + o.key);
  }
  Problem p = scenario.problem();
  p.settings = settings;
  check_trajectory_size(p);
  return p;
}

}  // namespace apfstar::python

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  namespace ap = apfstar::python;
  m.doc() =
      "apfstar: collision-free path planning for 6-axis robots (the APF + A* planner of the paper, OMPL's "
      "baselines), from NumPy. Units: metres, radians, seconds. See docs/python.md.";
  // Bad input (InputError) is a ValueError with the command line's message; anything else a C++
  // function raises becomes a Python exception too (pybind11's defaults: RuntimeError, MemoryError).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const apfstar::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  ap::register_robot(m);
  ap::register_scenario(m);
  ap::register_plan(m);
  ap::register_bench(m);
  m.attr("__version__") = APFSTAR_VERSION;
  m.attr("_source_dir") = APFSTAR_SOURCE_DIR;
}
