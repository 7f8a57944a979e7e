#pragma once
// The library's pipeline entry points over a loaded scenario: what the CLI's
// subcommands do, without files. Loading and writing files stays in io's
// other headers.
#include <nlohmann/json.hpp>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "cartrailer/control/lqr.h"
#include "cartrailer/io/calibration_file.h"
#include "cartrailer/io/limits.h"
#include "cartrailer/io/scenario.h"
#include "cartrailer/io/sim_io.h"
#include "cartrailer/plan/path_check.h"
#include "cartrailer/plan/improve.h"
#include "cartrailer/plan/planner.h"
#include "cartrailer/sim/autonomous.h"
#include "cartrailer/trajectory/trajectory.h"

namespace cartrailer::io {

struct PlanScenarioOptions {
  // Bounds the whole search (front end and every start) in seconds; <= 0
  // takes the scenario's planner.time_limit.
  double time_limit = 0.0;
};

struct ScenarioPlan {
  PlanResult result;   // the plan (or the best iterate, when not converged)
  PathCheck check;     // the exact check at nodes and half-way points
  nlohmann::json json;  // plan.json
  // Said on stderr by the commands, and in plan.json's "warnings": e.g. an
  // integration too coarse for the path (plan.json "integration_error").
  std::vector<std::string> warnings;
  bool converged() const { return result.status == PlanStatus::kConverged; }
};

// The scenario's path improvement (planner: objective, ...) of a plan,
// measured against the scenario's trajectory limits (objective time).
ImproveResult ImproveScenarioPlan(const Scenario& scenario, const PlanResult& plan);
// plan.json's "objective": name, status, cost history, trials, accepted.
nlohmann::json ImproveJson(const ImproveResult& improved, const ImproveOptions& options);

// Plans `scenario` as `cartrailer plan` does (Plan, then ImprovePlan).
ScenarioPlan PlanScenario(const Scenario& scenario, const PlanScenarioOptions& options = {});

// The timed trajectory of a plan and its LQR tracking gains (paper III-C and
// eq. 15), as `cartrailer simulate` makes them.
struct TrajectoryAndGains {
  Trajectory trajectory;          // set points every trajectory.set_point_interval
  FiniteHorizonLqrResult gains;   // K_k, one per set-point interval
  double trajectory_ms = 0.0;     // wall time of GenerateTrajectory
  double gains_ms = 0.0;          // wall time of ComputeTrackingGains
  bool ok() const { return gains.status == LqrStatus::kSuccess; }
};

// GenerateTrajectory(plan, s.trajectory), then (after `check_memory`, when
// given, has seen the trajectory: io/limits.h's CheckSimulateMemory throws
// Error there) ComputeTrackingGains with s.tracking's weights. The plan's
// status is not checked. A broken-down LQR recursion is gains.status (see
// ok()), never an exception.
TrajectoryAndGains MakeTrajectory(const Scenario& s, const PlanResult& plan,
                                  std::optional<std::size_t> max_memory = std::nullopt);

struct SimulateScenarioOptions {
  // Simulator profile: "nominal" or "realistic" (sim/catmobile.h).
  std::string profile = "nominal";
  // Seed of the simulator's random slip and of the calibration drive.
  unsigned seed = 1;
  // When set, this plan is driven as given (e.g. an earlier run's); else
  // PlanScenario(s) plans it.
  std::optional<PlanResult> plan;
  // When set, an earlier calibration result (ReadCalibrationFile): the
  // controller believes its estimate and the simulated car's true angle is
  // the one calibrated. Else a profile with non-ideal actuators runs the
  // calibration drive first (paper IV-D).
  std::optional<CalibrationFile> calibration;
  // When not empty (and `calibration` is not set), a calibration.json read
  // with ReadCalibrationFile once the gains are made.
  std::string calibration_file;
  // The closed loop's options (runtime clock, lower level, settle time);
  // seed, true_start and believed_steer_offset are set from the above.
  AutonomousOptions autonomous;
  // CheckSimulateMemory's bound in bytes (bad input beyond it).
  std::size_t max_memory = kDefaultMaxMemory;
};

enum class SimulationStatus {
  kSimulated,         // driven; summary, log and summary_json are set
  kPlanNotConverged,  // plan holds the best iterate; nothing was driven
  kGainsFailed,       // the LQR recursion broke down at gains.failed_step; nothing was driven
};
const char* ToString(SimulationStatus status);

struct SimulationResult {
  SimulationStatus status = SimulationStatus::kPlanNotConverged;
  PlanResult plan;
  PathCheck plan_check;          // CheckPlan(s, plan)
  bool plan_given = false;       // options.plan was driven
  double plan_ms = 0.0;          // wall time of planning (0 when given)
  Trajectory trajectory;         // empty unless the plan converged
  FiniteHorizonLqrResult gains;
  double trajectory_ms = 0.0, gains_ms = 0.0, simulate_ms = 0.0;  // wall times
  SimProfile profile;            // the profile driven
  bool calibrated = false;       // a calibration (drive or file) set the start
  double calibration_estimate = 0.0;  // rad; 0 when not calibrated
  double calibration_error = 0.0;     // estimate minus truth, rad; 0 when not calibrated
  AutonomousLog log;             // one row per lower-level period
  SimulationSummary summary;     // errors and clearance of the true motion
  // summary.json of `cartrailer simulate` (wall_time_ms.total covers this
  // call; plan_reused is false: reuse is the CLI's).
  nlohmann::json summary_json;
  bool collided() const { return summary.clearance.collided; }
};

// Plans (or takes options.plan), makes the trajectory and gains, runs the
// calibration drive when the profile needs it and no calibration is given,
// drives the closed loop and summarizes it, as `cartrailer simulate` does,
// without files. Bad input (an unknown profile, a trajectory beyond
// max_memory) throws Error; numerical failures are `status`.
SimulationResult SimulateScenario(const Scenario& s, const SimulateScenarioOptions& options = {});

}  // namespace cartrailer::io
