#include "cartrailer/io/pipeline.h"

#include <sstream>

#include <chrono>
#include <cmath>

#include "cartrailer/control/tracking.h"
#include "cartrailer/io/plan_io.h"
#include "cartrailer/plan/auto_plan.h"
#include "cartrailer/sim/calibration_mode.h"

namespace cartrailer::io {

namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The whole path's integration error, estimated by step doubling: the same
// inputs integrated with twice the steps (RK4's global error falls 16-fold
// when the step halves, so the difference is the coarse path's error within
// 7 %), at the coarse nodes: the largest position difference of the rear
// axle (problem units) and of an angle (steering, headings; rad).
std::pair<double, double> IntegrationError(const Scenario& s, const PlanResult& r) {
  if (r.nodes.cols() < 2 || r.coefficients.size() == 0) return {0.0, 0.0};
  PlannerOptions fine = s.planner;
  fine.num_steps = 2 * (static_cast<int>(r.nodes.cols()) - 1);
  PlanResult f = r;
  FillPathCentred(s.problem, fine, &f);
  double position = 0, angle = 0;
  for (int k = 0; k < r.nodes.cols(); ++k) {
    const Eigen::VectorXd d = f.nodes.col(2 * k) - r.nodes.col(k);
    position = std::max(position, d.head<2>().norm());
    angle = std::max(angle, d.tail(d.size() - 2).cwiseAbs().maxCoeff());
  }
  return {position, angle};
}

}  // namespace

ImproveResult ImproveScenarioPlan(const Scenario& s, const PlanResult& plan) {
  ImproveOptions options = s.improve;
  options.max_speed = s.trajectory.max_speed;
  options.max_steer_rate = s.trajectory.max_steer_rate;
  if (plan.origin == PathOrigin::kGoal) {
    // The reversed problem, where this path is integrated from its start:
    // the corrections stay there.
    ImproveResult r = ImprovePlan(s.problem.Reversed(), s.stages, s.planner, ReversedPlan(plan), options);
    r.plan = ReversedPlan(r.plan);
    return r;
  }
  return ImprovePlan(s.problem, s.stages, s.planner, plan, options);
}

nlohmann::json ImproveJson(const ImproveResult& r, const ImproveOptions& options) {
  // Costs are in wheelbases (length, cusps_and_length) or seconds (time).
  return {{"name", ToString(options.objective)}, {"status", ToString(r.status)}, {"history", r.objective},
          {"trials", r.trials}, {"accepted", r.accepted}, {"shortened", r.shortened},
          {"wall_time_ms", r.wall_time_ms}, {"trials_ms", r.trials_ms},
          {"second_order_corrections", r.corrections},
          {"cleanup",
           {{"accepted", r.cleaned},
            {"wall_time_ms", r.cleanup_ms},
            {"merges_ms", r.merges_ms},
            {"cusps_before", r.cusps_before},
            {"cusps_after", r.cusps_after},
            {"merges_tried", r.merges_tried},
            {"merges_accepted", r.merges_accepted},
            {"merges_screened", r.merges_screened}}}};
}

ScenarioPlan PlanScenario(const Scenario& s, const PlanScenarioOptions& options) {
  ScenarioPlan out;
  AutoPlanOptions a;
  a.time_limit = options.time_limit > 0 ? options.time_limit : s.time_limit;
  a.fallback = s.fallback;
  if (!s.fit_states) a.track_fit.max_iterations = 0;
  a.search_in_goal_frame = s.search_in_goal_frame;
  PlanResult planned;
  // The scenario's stages go with its own guess; the automatic planner's
  // starts use their own (one stage, or an obstacle-free one first).
  if (!HasGivenGuess(s) && s.stages.size() > 1) {
    out.warnings.push_back("planner.stages: " + std::to_string(s.stages.size()) +
                           " stages are planned only from a named initial_guess (shape or coefficients); with "
                           "initial_guess auto they are not used");
  }
  if (HasGivenGuess(s)) {
    const Eigen::VectorXd given = InitialCoefficients(s);
    planned = PlanAuto(s.problem, s.stages, &given, s.planner, a);
  } else {
    planned = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
  }
  const ImproveResult improved = ImproveScenarioPlan(s, planned);
  out.result = improved.plan;
  // The automatic planner's record stays with the improved plan.
  out.result.attempts = planned.attempts;
  out.result.front_end = planned.front_end;
  out.result.message = planned.message;
  FillPathCentred(s.problem, s.planner, &out.result);
  out.check = CheckPlan(s, out.result);
  out.json = PlanJson(s, out.result, out.check);
  // The exact check holds at the nodes and half-way points of the
  // integration the planner used. With too few steps (planner.steps) the
  // nodes are not a motion of the vehicle: warned when the integration's
  // own error (each step against two half steps, summed along the path)
  // eats a quarter of the clearance margin (a thousandth of a wheelbase
  // without one) or 0.5 degrees. The whole path integrated again with twice
  // the steps is reported too; where it differs much more, the dynamics
  // grow the error (trailers in reverse), as they grow any deviation of a
  // real vehicle driven open loop, and no step count removes that.
  const auto [position, angle] = IntegrationError(s, out.result);
  const IntegrationErrorEstimate local = LocalIntegrationError(s.problem, s.planner, out.result);
  const double L0 = s.problem.vehicle.params().wheelbase;
  out.json["integration_error"] = {{"position", position / s.units.length},
                                   {"angle", angle / s.units.angle},
                                   {"local_position", local.position / s.units.length},
                                   {"local_angle", local.angle / s.units.angle}};
  const double position_bound = std::max(0.25 * s.problem.clearance_margin, 1e-3 * L0);
  const double angle_bound = 0.5 * M_PI / 180;
  // (of a converged path only: a best iterate that ended far from the goal
  // is not worth refining)
  if (out.converged() && (local.position > position_bound || local.angle > angle_bound)) {
    // RK4: the summed local error falls as N^-4.
    const int steps = static_cast<int>(out.result.nodes.cols()) - 1;
    const double excess = std::max(local.position / position_bound, local.angle / angle_bound);
    const int suggested = 100 * static_cast<int>(std::ceil(1.2 * steps * std::pow(excess, 0.25) / 100));
    std::ostringstream w;
    w << "planner.steps = " << steps << " is too few for this path: each step against two half steps, the "
      << "integration's errors add up to " << local.position / s.units.length << " " << s.units.length_name
      << " and " << local.angle * 180 / M_PI << " degrees along it, so the path checked is not quite a motion of "
      << "the vehicle; raise planner.steps to about " << suggested;
    out.warnings.push_back(w.str());
  }
  // Headings are continuous: a goal heading a turn or more from the
  // start's is a maneuver of that many turns, which a user who means the
  // same heading (360 for 0) does not want.
  const int h0 = StateIndex::Heading(0);
  const double turns = (s.problem.goal[h0] - s.problem.start[h0]) / (2 * M_PI);
  if (std::abs(turns) >= 1.0 - 1e-9) {
    // (whole turns, 359.99999999 degrees of round-off being one)
    const double whole = std::abs(turns - std::round(turns)) < 1e-9 ? std::round(turns) : std::trunc(turns);
    std::ostringstream w;
    w.precision(4);
    w << "goal.heading[0] is " << std::abs(turns) << " turns " << (turns > 0 ? "counter-clockwise" : "clockwise")
      << " from start.heading[0]: headings are continuous (360 degrees is a turn more, not the same "
      << "heading), so the car turns that far; for the same pose with fewer turns give goal.heading[0] = "
      << (s.problem.goal[h0] - 2 * M_PI * whole) / s.units.angle << " " << s.units.angle_name
      << (s.problem.vehicle.num_trailers() > 0 ? " (and its trailers' alike)" : "");
    out.warnings.push_back(w.str());
  } else if (std::abs(turns) > 0.5 + 1e-9) {
    // More than half a turn: the long way round (270 written for -90 is a
    // three-quarter loop), which may be meant (a roundabout) but often is not.
    std::ostringstream w;
    w.precision(6);
    const double degrees = std::abs(turns) * 360;
    w << "goal.heading[0] is " << degrees << " degrees " << (turns > 0 ? "counter-clockwise" : "clockwise")
      << " from start.heading[0]: headings are continuous, so the car turns that far, the long way round "
      << "(as a winding road or a roundabout may need); if that is not meant, for the short way (" << 360 - degrees << " degrees " << (turns > 0 ? "clockwise" : "counter-clockwise")
      << ") give goal.heading[0] = " << (s.problem.goal[h0] - 2 * M_PI * (turns > 0 ? 1 : -1)) / s.units.angle << " "
      << s.units.angle_name << (s.problem.vehicle.num_trailers() > 0 ? " (and its trailers' alike)" : "");
    out.warnings.push_back(w.str());
  }
  out.json["warnings"] = out.warnings;
  out.json["objective"] = ImproveJson(improved, s.improve);
  return out;
}

TrajectoryAndGains MakeTrajectory(const Scenario& s, const PlanResult& plan,
                                  std::optional<std::size_t> max_memory) {
  TrajectoryAndGains out;
  auto t0 = std::chrono::steady_clock::now();
  out.trajectory = GenerateTrajectory(s.problem.vehicle, plan, s.trajectory);
  out.trajectory_ms = MsSince(t0);
  // Before the gains and the log, the two allocations that grow with the
  // trajectory's length.
  if (max_memory) CheckSimulateMemory(s, out.trajectory, *max_memory);
  t0 = std::chrono::steady_clock::now();
  out.gains = ComputeTrackingGains(s.problem.vehicle, out.trajectory,
                                   s.tracking.Weights(s.problem.vehicle.state_dim()));
  out.gains_ms = MsSince(t0);
  return out;
}

const char* ToString(SimulationStatus status) {
  switch (status) {
    case SimulationStatus::kSimulated: return "simulated";
    case SimulationStatus::kPlanNotConverged: return "plan_not_converged";
    case SimulationStatus::kGainsFailed: return "gains_failed";
  }
  return "unknown";
}

SimulationResult SimulateScenario(const Scenario& s, const SimulateScenarioOptions& options) {
  const auto t_all = std::chrono::steady_clock::now();
  SimulationResult r;
  // Bad input before any work.
  r.profile = ProfileByName(options.profile);
  // The simulated car is the CATmobile with the scenario's dimensions. Its
  // steering hard stops are the CATmobile's (+-15 deg) or, for a vehicle
  // planned to steer further, 2 deg beyond the scenario's steering limit:
  // a vehicle whose limit is 30 deg steers that far.
  const double vehicle_stops = s.problem.steer_limit + 2.0 * M_PI / 180.0;
  const bool wider_stops = std::isfinite(vehicle_stops) && vehicle_stops > r.profile.steer_hard_stop;
  if (wider_stops) r.profile.steer_hard_stop = vehicle_stops;
  const SimProfile& profile = r.profile;
  if (options.plan) {
    r.plan = *options.plan;
    r.plan_given = true;
  } else {
    const auto t0 = std::chrono::steady_clock::now();
    r.plan = PlanScenario(s).result;
    r.plan_ms = MsSince(t0);
  }
  r.plan_check = CheckPlan(s, r.plan);
  if (r.plan.status != PlanStatus::kConverged) {
    r.status = SimulationStatus::kPlanNotConverged;
    return r;
  }
  TrajectoryAndGains tg = MakeTrajectory(s, r.plan, options.max_memory);
  r.trajectory = std::move(tg.trajectory);
  r.gains = std::move(tg.gains);
  r.trajectory_ms = tg.trajectory_ms;
  r.gains_ms = tg.gains_ms;
  if (r.gains.status != LqrStatus::kSuccess) {
    r.status = SimulationStatus::kGainsFailed;
    return r;
  }
  const auto t0 = std::chrono::steady_clock::now();
  AutonomousOptions a = options.autonomous;
  a.seed = options.seed;
  // (The lower level's set-point clamp is the CATmobile's stops too.)
  if (wider_stops) a.runtime.steer_limit = std::max(a.runtime.steer_limit, profile.steer_hard_stop);
  // As on the real car (paper IV-D), a run with mismatches starts with the
  // calibration drive, whose estimate of the initial steering angle the
  // controller then believes.
  std::optional<CalibrationFile> calibration = options.calibration;
  if (!calibration && !options.calibration_file.empty()) {
    calibration = ReadCalibrationFile(options.calibration_file);
  }
  if (calibration) {
    // An earlier `calibrate -o DIR` result: the controller believes its
    // estimate, and the simulated car's true angle is the one calibrated.
    const CalibrationFile& f = *calibration;
    a.believed_steer_offset = f.estimate - r.trajectory.x_d(StateIndex::kSteer, 0);
    a.true_start = r.trajectory.x_d.col(0);
    a.true_start[StateIndex::kSteer] = f.truth - profile.steer_offset;
    r.calibrated = true;
    r.calibration_estimate = f.estimate;
    r.calibration_error = f.estimate - f.truth;
  } else if (!profile.ideal_actuators) {
    CalibrationOptions co;
    co.seed = options.seed;
    const CalibrationRun cal = RunCalibration(s.problem.vehicle, profile, r.trajectory.x_d.col(0), co);
    a.believed_steer_offset = cal.result.steer - r.trajectory.x_d(StateIndex::kSteer, 0);
    // The simulator adds the profile's steering offset to its start angle.
    a.true_start = cal.end_truth;
    a.true_start[StateIndex::kSteer] -= profile.steer_offset;
    r.calibrated = true;
    r.calibration_estimate = cal.result.steer;
    r.calibration_error = cal.result.steer - cal.true_steer;
  }
  r.log = RunAutonomous(s.problem.vehicle, r.trajectory, r.gains, profile, a);
  r.simulate_ms = MsSince(t0);
  r.summary = Summarize(s, r.log);
  r.status = SimulationStatus::kSimulated;

  nlohmann::json& j = r.summary_json;
  j = SummaryJson(s, r.summary);
  j["profile"] = profile.name;
  j["seed"] = options.seed;
  j["plan_reused"] = false;
  j["calibrated"] = r.calibrated;
  j["calibration_estimate_deg"] = r.calibration_estimate * 180 / M_PI;
  j["calibration_error_deg"] = r.calibration_error * 180 / M_PI;
  j["plan_iterations"] = r.plan.iterations;
  j["duration_s"] = r.trajectory.duration;
  j["path_length"] = PathLength(r.plan) / s.units.length;
  j["cusps"] = CountCusps(r.plan);
  j["retiming"] = cartrailer::ToString(s.trajectory.retiming);
  j["set_points"] = r.trajectory.num_points();
  j["wall_time_ms"] = {{"plan", r.plan_ms}, {"trajectory", r.trajectory_ms}, {"gains", r.gains_ms},
                       {"simulate", r.simulate_ms}, {"total", MsSince(t_all)}};
  return r;
}

}  // namespace cartrailer::io
