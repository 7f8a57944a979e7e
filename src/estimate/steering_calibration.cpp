#include "cartrailer/estimate/steering_calibration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "cartrailer/model/error.h"

namespace cartrailer {
namespace {

constexpr double kHalfPi = std::numbers::pi / 2.0;

void RequireSteerInRange(double x3, bool closed, const char* where) {
  const bool ok = std::isfinite(x3) && (closed ? std::abs(x3) <= kHalfPi : std::abs(x3) < kHalfPi);
  if (ok) return;
  std::ostringstream msg;
  msg << where << ": x3 = " << x3 << " rad must satisfy |x3| " << (closed ? "<=" : "<")
      << " pi/2; give the virtual steering angle in radians";
  throw Error(msg.str());
}

// The pieces of eq. (22) in the form of the header: with s = sin x3,
// c = cos x3, D_l,r = sqrt((l1 s)^2 + (l1 c -+ d1 s)^2) = |x3| times the
// distance from the ICR to the left/right kingpin (../../docs/calibration.md),
// N = D_l - d2 s = sin|x3| R_l and M = D_r + d2 s = sin|x3| R_r.
struct RatioParts {
  double D_l, D_r, N, M;
};

RatioParts ComputeRatioParts(const SteeringGeometry& g, double x3) {
  const double s = std::sin(x3);
  const double c = std::cos(x3);
  const double l1 = g.wheelbase, d1 = g.kingpin_offset, d2 = g.wheel_offset;
  RatioParts p;
  p.D_l = std::hypot(l1 * s, l1 * c - d1 * s);
  p.D_r = std::hypot(l1 * s, l1 * c + d1 * s);
  p.N = p.D_l - d2 * s;
  p.M = p.D_r + d2 * s;
  return p;
}

// N' M - N M': has the sign of d(ratio)/dx3 (M > 0).
double RatioDerivativeNumerator(const SteeringGeometry& g, double x3) {
  const double s = std::sin(x3), c = std::cos(x3), c2 = std::cos(2.0 * x3);
  const double l1 = g.wheelbase, d1 = g.kingpin_offset, d2 = g.wheel_offset;
  const RatioParts p = ComputeRatioParts(g, x3);
  // D_l^2 = l1^2 - l1 d1 sin 2x3 + d1^2 s^2, D_r^2 = l1^2 + l1 d1 sin 2x3 + d1^2 s^2.
  const double dD_l = (-l1 * d1 * c2 + d1 * d1 * s * c) / p.D_l;
  const double dD_r = (l1 * d1 * c2 + d1 * d1 * s * c) / p.D_r;
  const double dN = dD_l - d2 * c;
  const double dM = dD_r + d2 * c;
  return dN * p.M - p.N * dM;
}

// First zero of the ratio's derivative from 0 towards `direction` * pi/2, or
// direction * pi/2 when the derivative keeps its sign (negative at 0).
double FirstDerivativeZero(const SteeringGeometry& g, double direction) {
  constexpr int kScanSteps = 900;  // 0.1 deg
  const double step = kHalfPi / kScanSteps;
  double lo = 0.0;  // |x3| where the derivative is still negative
  for (int k = 1; k <= kScanSteps; ++k) {
    const double hi = (k == kScanSteps) ? kHalfPi : k * step;
    if (RatioDerivativeNumerator(g, direction * hi) >= 0.0) {
      double a = lo, b = hi;
      // Bisection to machine precision: at most ~60 halvings of 0.1 deg.
      for (int it = 0; it < 200 && b - a > 4.0 * std::numeric_limits<double>::epsilon() * b; ++it) {
        const double m = 0.5 * (a + b);
        if (RatioDerivativeNumerator(g, direction * m) >= 0.0) {
          b = m;
        } else {
          a = m;
        }
      }
      return direction * 0.5 * (a + b);
    }
    lo = hi;
  }
  return direction * kHalfPi;
}

}  // namespace

void ValidateSteeringGeometry(const SteeringGeometry& g) {
  auto fail = [](const char* field, double value, const char* fix) {
    std::ostringstream msg;
    msg << "steering calibration: " << field << " = " << value << "; " << fix;
    throw Error(msg.str());
  };
  if (!(std::isfinite(g.wheelbase) && g.wheelbase > 0.0)) {
    fail("wheelbase", g.wheelbase, "give the car's wheelbase l1 in metres, > 0");
  }
  if (!(std::isfinite(g.kingpin_offset) && g.kingpin_offset >= 0.0)) {
    fail("kingpin_offset", g.kingpin_offset,
         "give d1, the centreline-to-kingpin distance in metres, >= 0");
  }
  if (!(std::isfinite(g.wheel_offset) && g.wheel_offset >= 0.0 &&
        g.wheel_offset < g.wheelbase)) {
    fail("wheel_offset", g.wheel_offset,
         "give d2, the kingpin-to-contact-point offset in metres, in [0, wheelbase)");
  }
}

FrontWheelKinematics ComputeFrontWheelKinematics(const SteeringGeometry& g, double x3) {
  ValidateSteeringGeometry(g);
  RequireSteerInRange(x3, true, "ComputeFrontWheelKinematics");
  const double s = std::sin(x3), c = std::cos(x3);
  const double l1 = g.wheelbase, d1 = g.kingpin_offset, d2 = g.wheel_offset;
  FrontWheelKinematics k;
  // Each wheel is perpendicular to the line from the ICR (0, l1 c/s) to its
  // kingpin; multiplied through by s this is eqs. (23)-(24) with atan2.
  k.steer_left = std::atan2(l1 * s, l1 * c - d1 * s);
  k.steer_right = std::atan2(l1 * s, l1 * c + d1 * s);
  k.kingpin_left = Eigen::Vector2d(l1, d1);
  k.kingpin_right = Eigen::Vector2d(l1, -d1);
  // Outward along each wheel's axle: +y rotated by the wheel's steering
  // angle for the left wheel, -y rotated for the right one.
  k.contact_left =
      k.kingpin_left + d2 * Eigen::Vector2d(-std::sin(k.steer_left), std::cos(k.steer_left));
  k.contact_right =
      k.kingpin_right + d2 * Eigen::Vector2d(std::sin(k.steer_right), -std::cos(k.steer_right));
  const RatioParts p = ComputeRatioParts(g, x3);
  // R_l / |d| = (N / sin|x3|) / (l1 cos x3 / sin|x3|) = N / (l1 cos x3).
  k.arc_rate_left = p.N / (l1 * c);
  k.arc_rate_right = p.M / (l1 * c);
  return k;
}

FrontWheelArcs FrontWheelArcLengths(const SteeringGeometry& g, double x3,
                                    double ds_rear_midpoint) {
  ValidateSteeringGeometry(g);
  RequireSteerInRange(x3, false, "FrontWheelArcLengths");
  if (!std::isfinite(ds_rear_midpoint)) {
    std::ostringstream msg;
    msg << "FrontWheelArcLengths: ds_rear_midpoint = " << ds_rear_midpoint
        << "; give a finite distance in metres";
    throw Error(msg.str());
  }
  const RatioParts p = ComputeRatioParts(g, x3);
  const double per_unit = 1.0 / (g.wheelbase * std::cos(x3));
  return FrontWheelArcs{p.N * per_unit * ds_rear_midpoint, p.M * per_unit * ds_rear_midpoint};
}

double SteeringRatio(const SteeringGeometry& g, double x3) {
  ValidateSteeringGeometry(g);
  RequireSteerInRange(x3, true, "SteeringRatio");
  // Eq. (22): (l1 - sgn d2 sin|x3l|) sin|x3r| / ((l1 + sgn d2 sin|x3r|) sin|x3l|)
  // = R_l / R_r; multiplied through by sin|x3| it is N / M.
  const RatioParts p = ComputeRatioParts(g, x3);
  return p.N / p.M;
}

double SteeringRatioDerivative(const SteeringGeometry& g, double x3) {
  ValidateSteeringGeometry(g);
  RequireSteerInRange(x3, true, "SteeringRatioDerivative");
  const RatioParts p = ComputeRatioParts(g, x3);
  return RatioDerivativeNumerator(g, x3) / (p.M * p.M);
}

SteeringInvertibility ComputeSteeringInvertibility(const SteeringGeometry& g) {
  ValidateSteeringGeometry(g);
  SteeringInvertibility inv;
  inv.positive_limit = FirstDerivativeZero(g, 1.0);
  inv.negative_limit = FirstDerivativeZero(g, -1.0);
  inv.a = std::min(inv.positive_limit, -inv.negative_limit);
  return inv;
}

std::vector<SteeringRatioSample> SampleSteeringRatio(const SteeringGeometry& g, int num_samples) {
  ValidateSteeringGeometry(g);
  if (num_samples < 2) {
    std::ostringstream msg;
    msg << "SampleSteeringRatio: num_samples = " << num_samples << "; give at least 2";
    throw Error(msg.str());
  }
  std::vector<SteeringRatioSample> samples(num_samples);
  for (int k = 0; k < num_samples; ++k) {
    // Clamp the last point: -pi/2 + (n-1) * step may round past pi/2.
    const double x3 = std::clamp(-kHalfPi + k * (2.0 * kHalfPi / (num_samples - 1)), -kHalfPi,
                                 kHalfPi);
    samples[k] = SteeringRatioSample{x3, SteeringRatio(g, x3)};
  }
  return samples;
}

// Interpolation error: x3 = g(r) is the inverse of r(x3); linear
// interpolation between neighbouring entries errs by at most
// h_r^2 max|g''| / 8, with h_r <= max|r'| h (h the x3 spacing) and
// g'' = -r'' / r'^3, i.e. by at most h^2 max|r'|^2 max|r''| / (8 min|r'|^3).
// For the CATmobile on [-15, 15] deg, 0.447 <= |r'| <= 0.611 and
// |r''| <= 0.641 per rad^2, so the bound is 0.334 h^2: with 601 entries
// (h = 0.05 deg = 8.7e-4 rad) below 2.6e-7 rad (1.5e-5 deg).
SteeringLookupTable BuildSteeringLookupTable(const SteeringGeometry& g,
                                             const SteeringTableOptions& options) {
  ValidateSteeringGeometry(g);
  if (!(std::isfinite(options.max_steer) && options.max_steer > 0.0 &&
        options.max_steer < kHalfPi)) {
    std::ostringstream msg;
    msg << "BuildSteeringLookupTable: options.max_steer = " << options.max_steer
        << " rad; give the table's half-range in (0, pi/2) rad (default 15 deg)";
    throw Error(msg.str());
  }
  if (options.num_entries < 2) {
    std::ostringstream msg;
    msg << "BuildSteeringLookupTable: options.num_entries = " << options.num_entries
        << "; give at least 2 (default 601)";
    throw Error(msg.str());
  }
  const int n = options.num_entries;
  SteeringLookupTable table;
  table.ratio.resize(n);
  table.x3.resize(n);
  // Entry k holds x3 from +max_steer down to -max_steer, so that the ratio
  // (decreasing in x3) increases with k.
  for (int k = 0; k < n; ++k) {
    const double x3 = (k == n - 1) ? -options.max_steer
                                   : options.max_steer * (1.0 - 2.0 * k / (n - 1.0));
    table.x3[k] = x3;
    table.ratio[k] = SteeringRatio(g, x3);
  }
  for (int k = 1; k < n; ++k) {
    if (!(table.ratio[k] > table.ratio[k - 1])) {
      const SteeringInvertibility inv = ComputeSteeringInvertibility(g);
      std::ostringstream msg;
      msg << "BuildSteeringLookupTable: eq. (22) is not strictly monotone on [-"
          << options.max_steer << ", " << options.max_steer << "] rad (ratio "
          << table.ratio[k - 1] << " then " << table.ratio[k] << " at x3 = " << table.x3[k]
          << "); give options.max_steer < a = " << inv.a << " rad";
      throw Error(msg.str());
    }
  }
  return table;
}

double SteerFromRatio(const SteeringLookupTable& table, double ratio, bool* inside) {
  const size_t n = table.ratio.size();
  if (n < 2 || table.x3.size() != n) {
    std::ostringstream msg;
    msg << "SteerFromRatio: table has " << n << " ratios and " << table.x3.size()
        << " angles; build it with BuildSteeringLookupTable";
    throw Error(msg.str());
  }
  if (!std::isfinite(ratio)) {
    std::ostringstream msg;
    msg << "SteerFromRatio: ratio = " << ratio << "; give a finite S_l/S_r";
    throw Error(msg.str());
  }
  const bool in = ratio >= table.ratio.front() && ratio <= table.ratio.back();
  if (inside != nullptr) *inside = in;
  if (ratio <= table.ratio.front()) return table.x3.front();
  if (ratio >= table.ratio.back()) return table.x3.back();
  // First entry with ratio > `ratio`: k in [1, n-1].
  const size_t k = static_cast<size_t>(
      std::upper_bound(table.ratio.begin(), table.ratio.end(), ratio) - table.ratio.begin());
  const double t = (ratio - table.ratio[k - 1]) / (table.ratio[k] - table.ratio[k - 1]);
  return table.x3[k - 1] + t * (table.x3[k] - table.x3[k - 1]);
}

FrontWheelDistances AccumulateFrontWheelDistances(const std::vector<EncoderCounts>& samples,
                                                  const EncoderSpec& spec) {
  ValidateEncoderSpec(spec);
  if (samples.size() < 2) {
    std::ostringstream msg;
    msg << "AccumulateFrontWheelDistances: samples has " << samples.size()
        << " entries; give the counts of the whole calibration drive (at least 2)";
    throw Error(msg.str());
  }
  // Paper IV-D: the car goes back and forth, so the total distance is the
  // sum of absolute increments, not the net count.
  std::int64_t left = 0, right = 0;
  for (size_t k = 1; k < samples.size(); ++k) {
    left += std::abs(samples[k].front_left - samples[k - 1].front_left);
    right += std::abs(samples[k].front_right - samples[k - 1].front_right);
  }
  return FrontWheelDistances{spec.K_drv() * static_cast<double>(left),
                             spec.K_drv() * static_cast<double>(right)};
}

SteeringCalibrationResult EstimateInitialSteer(const SteeringLookupTable& table,
                                               const FrontWheelDistances& distances) {
  auto require_positive = [](double value, const char* field) {
    if (std::isfinite(value) && value > 0.0) return;
    std::ostringstream msg;
    msg << "EstimateInitialSteer: distances." << field << " = " << value
        << " m; give the total distance rolled by that front wheel (> 0: drive the car back "
           "and forth first)";
    throw Error(msg.str());
  };
  require_positive(distances.left, "left");
  require_positive(distances.right, "right");
  SteeringCalibrationResult result;
  result.ratio = distances.left / distances.right;
  result.steer = SteerFromRatio(table, result.ratio, &result.inside_table);
  return result;
}

}  // namespace cartrailer
