#include "sim/calibration_mode.h"

#include <cmath>

#include "model/error.h"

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
  CalibrationRun run;
  run.start_truth = car.truth().x;
  run.true_steer = car.truth().x[StateIndex::kSteer];
  LowerLevel lower(vehicle, options.lower, x0, car.ReadEncoders());
  const double dt = options.lower.period;
  const int ticks = static_cast<int>(std::lround(options.cycles * options.period / dt));
  const double w = 2 * M_PI / options.period;
  Setpoints sp;
  sp.steer = x0[StateIndex::kSteer];  // hold the steering where it is
  for (int tick = 0; tick <= ticks; ++tick) {
    const double t = tick * dt;
    sp.drive_position = options.amplitude * std::sin(w * t);
    sp.drive_rate = options.amplitude * w * std::cos(w * t);
    if (tick == ticks) sp.drive_rate = 0.0;
    const EncoderCounts counts = car.ReadEncoders();
    run.t.push_back(t);
    run.drive_setpoint.push_back(sp.drive_position);
    run.counts.push_back(counts);
    car.WriteMotors(lower.Tick(counts, sp));
    if (profile.ideal_actuators) {
      car.SetIdealTargets((sp.drive_position + sp.drive_rate * dt) / options.lower.encoders.wheel_radius, 0.0);
    }
    car.Advance(dt);
  }
  // Let the car come to rest at the start, then read the final counts.
  sp.drive_position = 0.0;
  sp.drive_rate = 0.0;
  for (int tick = 0; tick < static_cast<int>(1.0 / dt); ++tick) {
    const EncoderCounts counts = car.ReadEncoders();
    car.WriteMotors(lower.Tick(counts, sp));
    if (profile.ideal_actuators) car.SetIdealTargets(0.0, 0.0);
    car.Advance(dt);
  }
  run.counts.push_back(car.ReadEncoders());
  run.end_truth = car.truth().x;
  SteeringGeometry geometry;
  geometry.wheelbase = vehicle.params().wheelbase;
  const SteeringLookupTable table = BuildSteeringLookupTable(geometry);
  run.distances = AccumulateFrontWheelDistances(run.counts, options.lower.encoders);
  run.result = EstimateInitialSteer(table, run.distances);
  return run;
}

}  // namespace cartrailer
