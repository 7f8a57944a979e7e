#pragma once
// The CATmobile of ../shared/paper-experiments.md in SI units, for tests.
#include <cmath>

#include "cartrailer/model/vehicle.h"

namespace cartrailer::test_support {

constexpr double kInch = 0.0254;
inline double Deg(double d) { return d * M_PI / 180.0; }

// num_trailers 0..3: the car, with trailers of the paper's size behind it.
inline Vehicle Catmobile(int num_trailers) {
  VehicleParams p;
  p.wheelbase = 26.5 * kInch;
  p.rear_overhang = 9.0 * kInch;
  p.front_overhang = 12.5 * kInch;
  p.width = 18.5 * kInch;
  for (int i = 0; i < num_trailers; ++i) {
    TrailerParams t;
    t.hitch_offset = (i == 0 ? 9.0 : 6.0) * kInch;
    t.hitch_to_axle = 33.0 * kInch;
    t.rear_overhang = 6.0 * kInch;
    t.width = 22.5 * kInch;
    p.trailers.push_back(t);
  }
  return Vehicle(p);
}

}  // namespace cartrailer::test_support
