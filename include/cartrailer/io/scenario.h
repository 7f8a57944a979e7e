#pragma once
// Scenario files (YAML): the vehicle, the start and goal, the limits, the
// room and obstacles, and the planner's settings. Units are declared in the
// file; the library works in metres and radians, and io converts at the
// boundary. The format is documented in ../../README.md.
#include <Eigen/Dense>
#include <map>
#include <string>
#include <vector>

#include "cartrailer/control/tracking.h"
#include "cartrailer/plan/planner.h"
#include "cartrailer/plan/problem.h"
#include "cartrailer/plan/improve.h"
#include "cartrailer/trajectory/trajectory.h"

namespace cartrailer::io {

struct Units {
  std::string length_name = "meter";
  std::string angle_name = "radian";
  double length = 1.0;  // metres per scenario length unit
  double angle = 1.0;   // radians per scenario angle unit
};

struct InitialGuessSpec {
  // "auto" (the default): the automatic planner's starts (plan/auto_plan.h);
  // a named shape or a coefficients file is tried first, then those.
  std::string shape = "auto";
  double speed_amplitude = 6.0;  // wheelbases per unit s
  double steer_amplitude = 0.0;  // rad
  std::string coefficients_file;  // when set, overrides shape
};

// LQR weights by Bryson's rule from the errors one is willing to accept
// (scenario units): Q_ii = 1 / tolerance_i^2, R likewise, P_N = terminal_factor Q.
struct TrackingSpec {
  double position_tolerance = 1.0 * 0.0254;   // m
  double angle_tolerance = 5.0 * M_PI / 180;  // rad, steer and headings
  double speed_tolerance = 2.0 * 0.0254;      // m/s
  double steer_rate_tolerance = 20.0 * M_PI / 180;  // rad/s
  double terminal_factor = 10.0;
  LqrWeights Weights(int state_dim) const;
};

struct Scenario {
  std::string file;
  std::string name;
  Units units;
  PlanProblem problem;  // SI units
  PlannerOptions planner;
  std::vector<PlanStage> stages;
  InitialGuessSpec initial_guess;
  // planner.time_limit: bounds the whole search (seconds).
  double time_limit = 10.0;
  // planner.fallback: when the scenario's own start fails, try the automatic
  // starts (default true).
  bool fallback = true;
  // planner.rough_path_fit: states (true, the default) fits each rough path
  // of the front end by its states (plan/track_fit.h); inputs (false) by the
  // projection of its inputs alone.
  bool fit_states = true;
  // planner.search_frame: goal (true, the default) runs the front end's
  // searches in a frame turned to the car's goal heading
  // (AutoPlanOptions::search_in_goal_frame); scene (false) in the scene's.
  bool search_in_goal_frame = true;
  TrajectoryOptions trajectory;
  TrackingSpec tracking;
  // 1-based lines of fields that are checked after loading (the resource
  // limits of io/limits.h name them): "planner.steps", "trajectory", ...
  std::map<std::string, int> field_lines;
  // planner: objective, improve_iterations, improve_time_limit (issue 9).
  ImproveOptions improve;
};

// Reads and checks a scenario. Throws Error with "<file>:<line>: <field>:
// <what is wrong and how to fix it>" for every kind of bad input: unknown or
// missing keys, wrong types, NaN, out-of-range values, invalid polygons, a
// start or goal that violates a limit or collides.
Scenario LoadScenario(const std::string& file);

// The same from YAML text (`file` only names it in messages).
Scenario ParseScenario(const std::string& text, const std::string& file);

// Initial coefficients for a scenario (a named shape or a coefficients file;
// for "auto", the forward-backward-forward shape).
Eigen::VectorXd InitialCoefficients(const Scenario& scenario);
// True when the scenario names its own start (a shape or a file).
bool HasGivenGuess(const Scenario& scenario);

// Conversions between the scenario's units and SI, for whole states.
Eigen::VectorXd StateToScenario(const Units& u, const Eigen::VectorXd& x);

}  // namespace cartrailer::io
