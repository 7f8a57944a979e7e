#pragma once
// The calibration mode (paper sections III-B and IV-D) on the simulated
// CATmobile: with the steering held, the car is driven backward and forward
// sinusoidally; the total distances rolled by the two front wheels (front
// road-wheel encoders) give S_l/S_r, and the inverse of eq. (22) (a lookup
// table on [-15, 15] deg) the initial virtual steering angle. The drive is
// driftless: the car ends where it started (up to wheel slip). The drive is
// the calibration mode's upper level on the runtime (sim/runtime.h).
#include <Eigen/Dense>
#include <vector>

#include "cartrailer/estimate/steering_calibration.h"
#include "cartrailer/sim/catmobile.h"
#include "cartrailer/sim/lower_level.h"
#include "cartrailer/sim/runtime.h"

namespace cartrailer {

struct CalibrationOptions {
  LowerLevelConfig lower;
  // Amplitude of the sinusoidal drive (rear-wheel travel), m; period, s;
  // number of back-and-forth cycles.
  double amplitude = 8.0 * 0.0254;
  double period = 4.0;
  int cycles = 3;
  unsigned seed = 1;
  // The clock and the e-stop (sim/runtime.h). The drive runs in simulated
  // time by default; the steering set point is held whatever steer_limit is.
  RuntimeOptions runtime;
  void Validate() const;
};

struct CalibrationRun {
  SteeringCalibrationResult result;  // ratio, estimated steer (rad), inside the table
  double true_steer = 0.0;           // the simulator's true initial angle, rad
  FrontWheelDistances distances;     // total distances, m
  Eigen::VectorXd start_truth;       // true configuration before and after
  Eigen::VectorXd end_truth;
  std::vector<double> t;             // log: time, drive set point, front wheel counts
  std::vector<double> drive_setpoint;
  std::vector<EncoderCounts> counts;  // one per drive period, then the final counts at rest
  RuntimeReport runtime;
};

// x0: the true configuration before the drive, with x0[steer] the angle the
// controller believes (the profile's steer_offset is added to it).
CalibrationRun RunCalibration(const Vehicle& vehicle, const SimProfile& profile, const Eigen::VectorXd& x0,
                              const CalibrationOptions& options);
// The same on any vehicle (`plant`): x0 is what dead reckoning starts from;
// true_steer, start_truth and end_truth come from the plant's simulator, NaN
// without one.
CalibrationRun RunCalibration(const Vehicle& vehicle, RuntimePlant& plant, const Eigen::VectorXd& x0,
                              const CalibrationOptions& options);

}  // namespace cartrailer
