#include "cartrailer/sim/calibration_mode.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cartrailer/model/error.h"

namespace cartrailer {

void CalibrationOptions::Validate() const {
  lower.Validate();
  Require(std::isfinite(amplitude) && amplitude > 0, "calibration: amplitude must be > 0");
  Require(std::isfinite(period) && period > 0, "calibration: period must be > 0 s");
  Require(cycles >= 1, "calibration: cycles must be >= 1");
}

CalibrationRun RunCalibration(const Vehicle& vehicle, const SimProfile& profile, const Eigen::VectorXd& x0,
                              const CalibrationOptions& options) {
  options.Validate();
  SimulatedCatmobile car(vehicle, profile, options.lower.encoders, x0, options.seed);
  SimulatedPlant plant(car, options.lower.encoders.wheel_radius, x0[StateIndex::kSteer]);
  return RunCalibration(vehicle, plant, x0, options);
}

CalibrationRun RunCalibration(const Vehicle& vehicle, RuntimePlant& plant, const Eigen::VectorXd& x0,
                              const CalibrationOptions& options) {
  options.Validate();
  const SimulatedCatmobile* simulator = plant.simulator();
  const auto truth = [&]() -> Eigen::VectorXd {
    if (simulator) return simulator->truth().x;
    return Eigen::VectorXd::Constant(vehicle.state_dim(), std::numeric_limits<double>::quiet_NaN());
  };
  CalibrationRun run;
  run.start_truth = truth();
  run.true_steer = run.start_truth[StateIndex::kSteer];
  LowerLevel lower(vehicle, options.lower, x0, plant.ReadEncoders());
  const double dt = options.lower.period;
  const int ticks = static_cast<int>(std::lround(options.cycles * options.period / dt));
  const int rest_ticks = static_cast<int>(1.0 / dt);
  const double w = 2 * M_PI / options.period;
  run.t.reserve(ticks + 1);
  run.drive_setpoint.reserve(ticks + 1);
  run.counts.reserve(ticks + 2);
  // The test pattern (upper level, every period): the drive position follows
  // A sin(w t) with its rate, the steering is held where it is; then the car
  // comes to rest at the start for 1 s.
  Setpoints initial;
  initial.steer = x0[StateIndex::kSteer];  // hold the steering where it is
  UpperLevel upper;
  upper.interval = dt;
  upper.update = [&](double t, const LowerSnapshot&, SharedState& shared) {
    const long tick = std::lround(t / dt);
    SetpointCommand command;
    command.set_drive_position = true;
    if (tick < ticks) {
      command.setpoints.drive_position = options.amplitude * std::sin(w * t);
      command.setpoints.drive_rate = options.amplitude * w * std::cos(w * t);
    } else if (tick == ticks) {
      command.setpoints.drive_position = options.amplitude * std::sin(w * t);
    }  // else at rest at the start
    shared.Send(command);
  };
  auto observe = [&](const TickRecord& r) {
    if (r.tick > ticks) return;
    run.t.push_back(r.t);
    run.drive_setpoint.push_back(r.setpoints.drive_position);
    run.counts.push_back(*r.counts);
  };
  RuntimeOptions runtime = options.runtime;
  runtime.steer_limit = std::max(runtime.steer_limit, std::abs(initial.steer));  // hold it, whatever it is
  run.runtime = RunRuntime(lower, plant, initial, upper, observe, ticks + 1 + rest_ticks, runtime);
  // The final counts, at rest.
  run.counts.push_back(plant.ReadEncoders());
  run.end_truth = truth();
  SteeringGeometry geometry;
  geometry.wheelbase = vehicle.params().wheelbase;
  const SteeringLookupTable table = BuildSteeringLookupTable(geometry);
  run.distances = AccumulateFrontWheelDistances(run.counts, options.lower.encoders);
  run.result = EstimateInitialSteer(table, run.distances);
  return run;
}

}  // namespace cartrailer
