#pragma once
// Steering calibration from the two front road wheels, paper IV-D.
//
// With the steering held at the virtual-wheel angle x3 and no slip, the car
// turns about an instantaneous centre of rotation (ICR) on the rear-axle line
// and each front wheel's contact point rolls along a circle about it. The
// ratio of the distances rolled by the left and right front wheels, S_l/S_r,
// is a function of x3 alone (paper eq. 22, front-wheel angles eqs. 23-24);
// inverting it through a lookup table gives the steering angle independently
// of the steering encoder. The geometry and the derivation of eq. (22) are in
// ../../docs/calibration.md.
//
// Car frame: origin at the rear-axle midpoint, x forward, y to the left;
// x3 > 0 turns left (counter-clockwise), as StateIndex::kSteer. SI units.
#include <Eigen/Dense>
#include <numbers>
#include <vector>

#include "cartrailer/estimate/encoders.h"

namespace cartrailer {

// Front-end geometry of the car (Fig. 4 of the paper). Defaults: CATmobile.
struct SteeringGeometry {
  // l1: wheelbase, rear axle to the front kingpins' line, metres. > 0.
  // Default 26.5 in.
  double wheelbase = 26.5 * 0.0254;
  // d1: lateral distance from the virtual front wheel (car centreline) to
  // each front wheel's kingpin, metres. >= 0. Default 5.9375 in.
  double kingpin_offset = 5.9375 * 0.0254;
  // d2: lateral offset of each front wheel's contact point outward from its
  // kingpin, along the wheel's axle, metres. 0 <= d2 < l1. Default 1.75 in.
  double wheel_offset = 1.75 * 0.0254;
};

// Throws Error naming the offending field when `geometry` is out of range.
void ValidateSteeringGeometry(const SteeringGeometry& geometry);

// --- Front-wheel kinematics (truth model for the simulator) ---------------

// Everything about the front wheels at virtual steering angle x3.
struct FrontWheelKinematics {
  // Steering angles of the left and right wheels, rad, paper eqs. (23)-(24).
  // Computed with atan2, so they equal eqs. (23)-(24) wherever those
  // denominators are positive (|x3| < atan(l1/d1), 77.4 deg for the
  // CATmobile) and stay continuous beyond (the paper's atan jumps by pi
  // there, which names the same wheel line).
  double steer_left = 0.0;
  double steer_right = 0.0;
  // Kingpins at (l1, +-d1) and contact points (kingpin + d2 along the
  // wheel's outward axle), car frame, metres.
  Eigen::Vector2d kingpin_left = Eigen::Vector2d::Zero();
  Eigen::Vector2d kingpin_right = Eigen::Vector2d::Zero();
  Eigen::Vector2d contact_left = Eigen::Vector2d::Zero();
  Eigen::Vector2d contact_right = Eigen::Vector2d::Zero();
  // Distance rolled by each front wheel per unit distance rolled by the
  // rear-axle midpoint (dS_l/ds, dS_r/ds), > 0; unbounded as |x3| -> pi/2.
  double arc_rate_left = 1.0;
  double arc_rate_right = 1.0;
};

// x3: virtual steering angle, rad, |x3| <= pi/2. Throws Error otherwise.
FrontWheelKinematics ComputeFrontWheelKinematics(const SteeringGeometry& geometry, double x3);

// Distances rolled by the left and right front wheels (metres, signed like
// ds) while the rear-axle midpoint rolls ds with the steering held at x3.
// Exact for any ds (the wheels roll on circles about the ICR, and the ratio
// of arc lengths is the ratio of radii): R_l / d and R_r / d times ds with
// d = l1 / tan(x3), written so that x3 = 0 needs no special case (both
// equal ds there). |x3| < pi/2 (at pi/2 the rear midpoint is the ICR).
struct FrontWheelArcs {
  double left = 0.0;
  double right = 0.0;
};
FrontWheelArcs FrontWheelArcLengths(const SteeringGeometry& geometry, double x3,
                                    double ds_rear_midpoint);

// --- The calibration function, eq. (22) ------------------------------------

// S_l/S_r as a function of x3, paper eq. (22), |x3| <= pi/2. Evaluated in
// the equivalent form (D_l - d2 sin x3) / (D_r + d2 sin x3) with
// D_l,r = sqrt((l1 sin x3)^2 + (l1 cos x3 -+ d1 sin x3)^2), which is smooth
// through x3 = 0 (value 1) and needs no sgn().
double SteeringRatio(const SteeringGeometry& geometry, double x3);

// d(S_l/S_r)/dx3, analytic, |x3| <= pi/2.
double SteeringRatioDerivative(const SteeringGeometry& geometry, double x3);

// Where eq. (22) is invertible: the ratio is strictly decreasing on
// [negative_limit, positive_limit], the interval around 0 bounded by the
// nearest zeros of its derivative (or by -+pi/2 when there is none).
struct SteeringInvertibility {
  // Zero of d(ratio)/dx3 in (0, pi/2] (the ratio's minimum), rad.
  double positive_limit = 0.0;
  // Zero of d(ratio)/dx3 in [-pi/2, 0) (the ratio's maximum), rad, < 0.
  double negative_limit = 0.0;
  // a = min(positive_limit, -negative_limit): eq. (22) is invertible on
  // [-a, a] (paper IV-D reads a ~ 50 deg off its Fig. 5).
  double a = 0.0;
};
// Computed by a 0.1 deg scan of the derivative's sign and bisection to
// machine precision.
SteeringInvertibility ComputeSteeringInvertibility(const SteeringGeometry& geometry);

// One point of the plot of eq. (22) (paper Fig. 5).
struct SteeringRatioSample {
  double x3 = 0.0;     // rad
  double ratio = 1.0;  // S_l/S_r
};
// num_samples >= 2 points evenly spaced on [-pi/2, pi/2], ends included.
std::vector<SteeringRatioSample> SampleSteeringRatio(const SteeringGeometry& geometry,
                                                     int num_samples = 181);

// --- The inverse: lookup table ----------------------------------------------

struct SteeringTableOptions {
  // The table covers x3 in [-max_steer, max_steer], rad, 0 < max_steer < a.
  // Default 15 deg, the CATmobile's hard stops (paper III-A, IV-D).
  double max_steer = 15.0 * std::numbers::pi / 180.0;
  // Number of entries, >= 2, evenly spaced in x3. Default 601 (0.05 deg
  // spacing): linear interpolation of the inverse is then good to
  // 2.6e-7 rad on the CATmobile (bound in steering_calibration.cpp).
  int num_entries = 601;
};

// The inverse of eq. (22) on [-max_steer, max_steer], tabulated.
struct SteeringLookupTable {
  // Ratios S_l/S_r in strictly increasing order, and the x3 (rad) each
  // belongs to (then strictly decreasing). Both of size num_entries.
  std::vector<double> ratio;
  std::vector<double> x3;
};

// Builds the table. Throws Error when an option is out of range or when the
// ratio is not strictly monotone on the table's interval (max_steer >= a).
SteeringLookupTable BuildSteeringLookupTable(const SteeringGeometry& geometry,
                                             const SteeringTableOptions& options = {});

// x3 (rad) for a ratio, by linear interpolation in the table. Outside the
// table's ratio range the end value is returned and *inside (when not null)
// is set false.
double SteerFromRatio(const SteeringLookupTable& table, double ratio, bool* inside);

// --- The calibration estimate ------------------------------------------------

// Total distances rolled by the front wheels during the calibration drive,
// metres (accumulated absolute increments: the drive goes back and forth).
struct FrontWheelDistances {
  double left = 0.0;
  double right = 0.0;
};

// Sums |increment| x K_drv of each front wheel's counts over consecutive
// samples. samples: at least 2, in time order.
FrontWheelDistances AccumulateFrontWheelDistances(const std::vector<EncoderCounts>& samples,
                                                  const EncoderSpec& spec);

struct SteeringCalibrationResult {
  // S_l / S_r measured.
  double ratio = 1.0;
  // Estimated virtual steering angle x3 at the start of the drive, rad (the
  // table's end value when the ratio is outside the table).
  double steer = 0.0;
  // Whether the ratio lies inside the table's range; when false the car's
  // steering is beyond +-max_steer (or the drive slipped) and `steer` is
  // only a bound.
  bool inside_table = false;
};

// The estimate of paper IV-D: ratio = left / right -> table -> x3.
// distances: both finite and > 0 (drive the car before calibrating).
SteeringCalibrationResult EstimateInitialSteer(const SteeringLookupTable& table,
                                               const FrontWheelDistances& distances);

}  // namespace cartrailer
