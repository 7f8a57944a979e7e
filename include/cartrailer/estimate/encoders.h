#pragma once
// The CATmobile's encoders (paper III-A, ../../docs/calibration.md) and the
// constants that turn their counts into SI lengths and angles.
//
// Counts are raw, cumulative, signed quadrature counts (x4 decoding), exactly
// as the counter/timer cards report them; the estimators only ever use
// differences of counts, so the zero of each counter is arbitrary.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <sstream>
#include <vector>

#include "cartrailer/model/error.h"

namespace cartrailer {

// One sample of every encoder, read at the same instant (every 5 ms on the
// CATmobile, paper III-B).
struct EncoderCounts {
  // Left rear road wheel: positive when the car drives forward. Paper's theta(k).
  std::int64_t drive = 0;
  // Steering servo output shaft, 1:1 to the virtual front wheel: positive
  // when the steering angle (StateIndex::kSteer) increases, i.e. towards a
  // left (counter-clockwise) turn. Paper's phi(k).
  std::int64_t steer = 0;
  // Front road wheels: positive when the wheel rolls forward. Used by the
  // steering calibration (paper IV-D).
  std::int64_t front_left = 0;
  std::int64_t front_right = 0;
  // One per trailer, front to back (size = Vehicle::num_trailers()). Sign
  // convention: count i increases with the jackknife angle
  // heading(i-1) - heading(i) (Vehicle::Jackknife, 1-based i).
  std::vector<std::int64_t> jackknife;
};

// Resolution of the encoders and the road-wheel radius. Defaults are the
// CATmobile's (../../../shared/paper-experiments.md): 1000-line road-wheel and
// steering code wheels and 500-line jackknife code wheels, all with x4
// decoding, and a 5.5 in wheel radius.
struct EncoderSpec {
  // Counts per revolution of every road wheel (drive and both front wheels). > 0.
  int road_counts_per_rev = 4000;
  // Counts per revolution of the virtual front wheel (servo shaft, 1:1). > 0.
  int steer_counts_per_rev = 4000;
  // Counts per revolution of each jackknife (hitch) angle. > 0.
  int jackknife_counts_per_rev = 2000;
  // Rolling radius of the road wheels, metres. > 0. Default 5.5 in.
  double wheel_radius = 5.5 * 0.0254;

  // K_drv of paper IV-C: metres rolled per road-wheel count, 2 pi r / counts.
  double K_drv() const { return 2.0 * std::numbers::pi * wheel_radius / road_counts_per_rev; }
  // K_str of paper IV-C: radians of virtual steering angle per steering count.
  double K_str() const { return 2.0 * std::numbers::pi / steer_counts_per_rev; }
  // Radians of jackknife angle per jackknife count.
  double K_jack() const { return 2.0 * std::numbers::pi / jackknife_counts_per_rev; }
};

// Throws Error naming the offending field of `spec` when it is out of range.
inline void ValidateEncoderSpec(const EncoderSpec& spec) {
  auto require_positive_count = [](int value, const char* field) {
    if (value > 0) return;
    std::ostringstream msg;
    msg << "encoders: " << field << " = " << value
        << " must be > 0; give the counts per revolution after x4 decoding (e.g. 4000)";
    throw Error(msg.str());
  };
  require_positive_count(spec.road_counts_per_rev, "road_counts_per_rev");
  require_positive_count(spec.steer_counts_per_rev, "steer_counts_per_rev");
  require_positive_count(spec.jackknife_counts_per_rev, "jackknife_counts_per_rev");
  if (!(std::isfinite(spec.wheel_radius) && spec.wheel_radius > 0.0)) {
    std::ostringstream msg;
    msg << "encoders: wheel_radius = " << spec.wheel_radius
        << " must be finite and > 0; give the road-wheel rolling radius in metres (5.5 in = "
           "0.1397 m)";
    throw Error(msg.str());
  }
}

}  // namespace cartrailer
