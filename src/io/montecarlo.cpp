#include "cartrailer/io/montecarlo.h"

#include <algorithm>

#include "cartrailer/control/tracking.h"
#include "cartrailer/io/pipeline.h"
#include "cartrailer/model/error.h"
#include "cartrailer/sim/calibration_mode.h"

namespace cartrailer::io {

PreparedExperiment PrepareExperiment(const Scenario& scenario) {
  PreparedExperiment e{scenario, PlanScenario(scenario).result, {}, {}};
  if (e.plan.status != PlanStatus::kConverged) {
    throw Error(scenario.name + ": the plan did not converge (" + std::string(ToString(e.plan.status)) +
                "); nothing to drive");
  }
  const Vehicle& v = e.scenario.problem.vehicle;
  e.trajectory = GenerateTrajectory(v, e.plan, e.scenario.trajectory);
  e.gains = ComputeTrackingGains(v, e.trajectory, e.scenario.tracking.Weights(v.state_dim()));
  if (e.gains.status != LqrStatus::kSuccess) {
    throw Error(scenario.name + ": the LQR recursion broke down at set point " + std::to_string(e.gains.failed_step) +
                "; check the tracking weights");
  }
  return e;
}

AutonomousLog DriveExperiment(const PreparedExperiment& e, const SimProfile& profile, unsigned seed,
                              const FaultSpec& fault, const LowerLevelConfig& lower) {
  const Vehicle& v = e.scenario.problem.vehicle;
  const Trajectory& tr = e.trajectory;
  AutonomousOptions options;
  options.seed = seed;
  options.fault = fault;
  options.lower = lower;
  if (!profile.ideal_actuators) {
    // The calibration drive (paper IV-D), whose estimate of the initial
    // steering angle the controller then believes: as `simulate` does.
    CalibrationOptions co;
    co.seed = seed;
    const CalibrationRun cal = RunCalibration(v, profile, tr.x_d.col(0), co);
    options.believed_steer_offset = cal.result.steer - tr.x_d(StateIndex::kSteer, 0);
    options.true_start = cal.end_truth;
    options.true_start[StateIndex::kSteer] -= profile.steer_offset;  // the simulator adds it back
  }
  return RunAutonomous(v, tr, e.gains, profile, options);
}

namespace {

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

MonteCarloSummary RunMonteCarlo(const PreparedExperiment& e, const SimProfile& profile, unsigned first_seed,
                                int seeds, const LowerLevelConfig& lower) {
  Require(seeds >= 1, "Monte Carlo: seeds must be >= 1");
  MonteCarloSummary out;
  std::vector<double> finals, maxes;
  for (int i = 0; i < seeds; ++i) {
    const unsigned seed = first_seed + static_cast<unsigned>(i);
    const AutonomousLog log = DriveExperiment(e, profile, seed, {}, lower);
    MonteCarloRun run{seed, Summarize(e.scenario, log)};
    if (run.summary.clearance.collided) ++out.collisions;
    if (log.runtime.stop != StopReason::kNone) ++out.stopped;
    finals.push_back(run.summary.final_position_error);
    maxes.push_back(run.summary.max_position_error);
    out.worst_drive_ratio = std::max(out.worst_drive_ratio, log.runtime.worst_drive_ratio);
    out.worst_steer_ratio = std::max(out.worst_steer_ratio, log.runtime.worst_steer_ratio);
    out.runs.push_back(std::move(run));
  }
  out.worst_final_error = *std::max_element(finals.begin(), finals.end());
  out.worst_max_error = *std::max_element(maxes.begin(), maxes.end());
  out.median_final_error = Median(finals);
  out.median_max_error = Median(maxes);
  return out;
}

}  // namespace cartrailer::io
