// The Python module `cartrailer` (README "Python"): the pipeline of
// io/pipeline.h and the vehicle model, with numpy arrays for everything
// indexed. Values are those of the C++ structs: SI (m, rad, s) inside the
// library; Scenario.length_unit converts to the scenario file's unit (the
// paper's experiments are in inches). Bad input raises cartrailer.Error.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <string>

#include "cartrailer/io/pipeline.h"
#include "cartrailer/io/scenario.h"
#include "cartrailer/model/error.h"
#include "cartrailer/model/geometry.h"
#include "cartrailer/model/vehicle.h"

namespace py = pybind11;
namespace ct = cartrailer;

namespace {

// Eigen::MatrixXd is column-major; numpy keeps it as given (a copy, owned by
// Python), shape (rows, cols).
py::dict PlanDict(const ct::io::Scenario& s, const ct::io::ScenarioPlan& sp) {
  const ct::PlanResult& r = sp.result;
  py::dict d;
  d["status"] = ct::ToString(r.status);
  d["converged"] = sp.converged();
  d["iterations"] = r.iterations;
  d["wall_time_ms"] = r.wall_time_ms;
  d["goal_error_position"] = r.goal_error_position;  // m
  d["goal_error_angle"] = r.goal_error_angle;        // rad
  d["min_clearance"] = sp.check.min_clearance;       // m, exact check at nodes and half-way points
  d["clearance_margin"] = s.problem.clearance_margin;  // m
  d["steer_excess"] = sp.check.steer_excess;          // rad, <= 0 within the limit
  d["jackknife_excess"] = sp.check.jackknife_excess;  // rad, <= 0 within the limits
  d["collided"] = sp.check.collided;
  // plan.json's max_violation: the largest excess over any limit or the
  // margin, in the scenario's units (0 when the exact check passes).
  d["max_violation"] = std::max({0.0, sp.check.steer_excess / s.units.angle, sp.check.jackknife_excess / s.units.angle,
                                 (s.problem.clearance_margin - sp.check.min_clearance) / s.units.length});
  d["nodes"] = r.nodes;              // state_dim x (N+1), m and rad
  d["midpoints"] = r.midpoints;      // state_dim x N
  d["inputs"] = r.inputs;            // 2 x (N+1): speed dx/ds (m), steer_rate dsteer/ds (rad)
  d["coefficients"] = r.coefficients;  // 2M, normalized (wheelbases per unit s)
  d["integrated_from"] = ct::ToString(r.origin);  // "start" or "goal" (the nodes' first or last column is exact)
  d["message"] = r.message;
  py::list attempts;
  for (const ct::PlanAttempt& a : r.attempts) {
    py::dict ad;
    ad["kind"] = a.kind;
    ad["status"] = ct::ToString(a.status);
    ad["iterations"] = a.iterations;
    ad["wall_time_ms"] = a.wall_time_ms;
    ad["detail"] = a.detail;
    ad["search"] = a.search;  // a front-end start's search ("found", "no_path", ...), "" for the others
    attempts.append(ad);
  }
  d["attempts"] = attempts;
  return d;
}

}  // namespace

PYBIND11_MODULE(cartrailer, m) {
  m.doc() = "cartrailer: plan, time and track maneuvers of a car towing 0..n trailers (CATmobile)";
  // numpy at import time: pybind11 would import it at the first array
  // returned (about 0.1 s inside the first plan() call).
  py::module_::import("numpy");
  static py::exception<ct::Error> error(m, "Error", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ct::Error& e) {
      error(e.what());
    }
  });

  py::class_<ct::Vehicle>(m, "Vehicle")
      .def_property_readonly("state_dim", &ct::Vehicle::state_dim)
      .def_property_readonly("num_trailers", &ct::Vehicle::num_trailers)
      .def_property_readonly("state_names", &ct::Vehicle::StateNames)
      .def_property_readonly("wheelbase", [](const ct::Vehicle& v) { return v.params().wheelbase; })
      .def(
          "rhs",
          [](const ct::Vehicle& v, const Eigen::VectorXd& x, const Eigen::Vector2d& u) {
            ct::Require(x.size() == v.state_dim(), [&] {
              return "Vehicle.rhs: x has " + std::to_string(x.size()) + " entries; give state_dim = " +
                     std::to_string(v.state_dim());
            });
            return v.Derivative(x, u);
          },
          py::arg("x"), py::arg("u"), "xdot = f(x) u (paper eq. 1), u = (speed, steer_rate)")
      .def(
          "footprints",
          [](const ct::Vehicle& v, const Eigen::VectorXd& x) {
            ct::Require(x.size() == v.state_dim(), [&] {
              return "Vehicle.footprints: x has " + std::to_string(x.size()) +
                     " entries; give state_dim = " + std::to_string(v.state_dim());
            });
            std::vector<ct::Pose> poses;
            v.BodyPoses(x, &poses, nullptr);
            // (num_bodies, 4, 2): the corners of every body's rectangle, car first.
            py::array_t<double> out({v.num_bodies(), 4, 2});
            auto o = out.mutable_unchecked<3>();
            for (int b = 0; b < v.num_bodies(); ++b) {
              const auto corners = ct::FootprintCorners(poses[b], v.BodyFootprint(b));
              for (int c = 0; c < 4; ++c) {
                o(b, c, 0) = corners[c].x();
                o(b, c, 1) = corners[c].y();
              }
            }
            return out;
          },
          py::arg("x"), "corners of every body's footprint, shape (num_bodies, 4, 2), m");

  py::class_<ct::io::Scenario>(m, "Scenario")
      .def_readonly("name", &ct::io::Scenario::name)
      .def_property_readonly("vehicle", [](const ct::io::Scenario& s) { return s.problem.vehicle; })
      .def_property_readonly("start", [](const ct::io::Scenario& s) { return s.problem.start; })
      .def_property_readonly("goal", [](const ct::io::Scenario& s) { return s.problem.goal; })
      .def_property_readonly("length_unit", [](const ct::io::Scenario& s) { return s.units.length; },
                             "metres per unit of the scenario file")
      .def_property_readonly("length_name", [](const ct::io::Scenario& s) { return s.units.length_name; });

  m.def(
      "load_scenario", [](const std::string& path) { return ct::io::LoadScenario(path); }, py::arg("path"),
      "Loads a scenario YAML file (README \"Scenario files\")");

  m.def(
      "plan",
      [](const ct::io::Scenario& s, std::optional<double> time_limit) {
        ct::io::PlanScenarioOptions o;
        if (time_limit) o.time_limit = *time_limit;
        ct::io::ScenarioPlan sp;
        double pipeline_ms = 0.0;
        {
          // The plan runs without the GIL: other Python threads go on.
          py::gil_scoped_release release;
          const auto t0 = std::chrono::steady_clock::now();
          sp = ct::io::PlanScenario(s, o);
          pipeline_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        }
        py::dict d = PlanDict(s, sp);
        // Wall time of the C++ call alone: a Python caller's own timing minus
        // this is the binding's overhead (python/call_overhead.py).
        d["pipeline_ms"] = pipeline_ms;
        return d;
      },
      py::arg("scenario"), py::arg("time_limit") = py::none(),
      "Plans as `cartrailer plan` does; returns a dict (status, iterations, wall_time_ms, goal errors, "
      "min_clearance, attempts, nodes, inputs, coefficients, integrated_from)");

  m.def(
      "simulate",
      [](const ct::io::Scenario& s, const std::string& profile, unsigned seed) {
        ct::io::SimulateScenarioOptions o;
        o.profile = profile;
        o.seed = seed;
        ct::io::SimulationResult r;
        {
          py::gil_scoped_release release;
          r = ct::io::SimulateScenario(s, o);
        }
        py::dict d;
        d["status"] = ct::io::ToString(r.status);
        d["plan_status"] = ct::ToString(r.plan.status);
        d["plan_iterations"] = r.plan.iterations;
        d["profile"] = r.profile.name;
        d["collided"] = r.collided();
        d["max_position_error"] = r.summary.max_position_error;      // m
        d["final_position_error"] = r.summary.final_position_error;  // m
        d["max_heading_error"] = r.summary.max_heading_error;        // rad
        d["max_jackknife_error"] = r.summary.max_jackknife_error;    // rad
        d["final_estimate_error"] = r.summary.final_estimate_error;  // m
        d["min_clearance"] = r.summary.clearance.min_clearance;      // m
        d["calibrated"] = r.calibrated;
        d["calibration_error"] = r.calibration_error;  // rad
        d["duration"] = r.trajectory.duration;         // s
        d["wall_time_ms"] = py::dict(py::arg("plan") = r.plan_ms, py::arg("trajectory") = r.trajectory_ms,
                                     py::arg("gains") = r.gains_ms, py::arg("simulate") = r.simulate_ms);
        d["t"] = Eigen::VectorXd(
            Eigen::Map<const Eigen::VectorXd>(r.log.t.data(), static_cast<Eigen::Index>(r.log.t.size())));
        d["x_desired"] = r.log.x_desired;      // state_dim x rows
        d["x_estimated"] = r.log.x_estimated;
        d["x_true"] = r.log.x_true;
        d["commands"] = r.log.commands;        // 6 x rows (see sim/autonomous.h)
        d["summary"] = py::module_::import("json").attr("loads")(r.summary_json.dump());
        return d;
      },
      py::arg("scenario"), py::arg("profile") = "nominal", py::arg("seed") = 1u,
      "Plans, times, makes the LQR gains and drives the simulated CATmobile as `cartrailer simulate` does "
      "(no files); returns a dict of the summary figures and the log's arrays");
}
