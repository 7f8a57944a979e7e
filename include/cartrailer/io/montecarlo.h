#pragma once
// Monte Carlo tracking (issue 11 item 8): a paper experiment driven on a
// simulator profile for many seeds, as `cartrailer simulate --profile P
// --seed N` drives it (the calibration drive first when the actuators are not
// ideal, then the autonomous mode), and the spread of its outcome. Also the
// one place the tests and benchmarks drive a prepared experiment with an
// injected fault.
#include <vector>

#include "cartrailer/control/lqr.h"
#include "cartrailer/io/scenario.h"
#include "cartrailer/io/sim_io.h"
#include "cartrailer/plan/planner.h"
#include "cartrailer/sim/autonomous.h"
#include "cartrailer/sim/catmobile.h"
#include "cartrailer/trajectory/trajectory.h"

namespace cartrailer::io {

// A scenario planned (as `cartrailer plan` does), timed and with its gains.
struct PreparedExperiment {
  Scenario scenario;
  PlanResult plan;
  Trajectory trajectory;
  FiniteHorizonLqrResult gains;
};
// Throws Error when the plan does not converge or the LQR recursion breaks
// down (an experiment that cannot be driven).
PreparedExperiment PrepareExperiment(const Scenario& scenario);

// One closed-loop run on `profile` with slip seed `seed` and, when active,
// `fault` injected, exactly as `cartrailer simulate` runs it.
// `lower` configures the lower level (e.g. front_wheel_distance off: the
// paper's dead reckoning).
AutonomousLog DriveExperiment(const PreparedExperiment& experiment, const SimProfile& profile, unsigned seed,
                              const FaultSpec& fault = {}, const LowerLevelConfig& lower = {});

struct MonteCarloRun {
  unsigned seed = 0;
  SimulationSummary summary;
};

struct MonteCarloSummary {
  std::vector<MonteCarloRun> runs;  // one per seed, in seed order
  int collisions = 0;               // runs whose true footprints touched an obstacle or left the room
  int stopped = 0;                  // runs ended by a stop (a fault detected on a fault-free run)
  // Over the runs, m: the final and the largest position error of the true
  // rear axle against the trajectory, worst and median (the median of an
  // even count is the mean of the middle two).
  double worst_final_error = 0, median_final_error = 0;
  double worst_max_error = 0, median_max_error = 0;
  // The largest deviation / bound ratio of the fault monitor over the runs
  // (drive, steering): the margin of the no-false-positive property.
  double worst_drive_ratio = 0, worst_steer_ratio = 0;
};

// Seeds first_seed .. first_seed + seeds - 1 (seeds >= 1).
MonteCarloSummary RunMonteCarlo(const PreparedExperiment& experiment, const SimProfile& profile, unsigned first_seed,
                                int seeds, const LowerLevelConfig& lower = {});

}  // namespace cartrailer::io
