#pragma once
// A planning problem: the vehicle, its start and goal, and the feasible region
// (steering and jackknife limits, the room, the obstacles).
#include <Eigen/Dense>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cartrailer/model/geometry.h"
#include "cartrailer/model/vehicle.h"

namespace cartrailer {

// An obstacle: a union of convex pieces.
struct Obstacle {
  std::string name;
  std::vector<ConvexPolygon> pieces;
};

struct PlanProblem {
  Vehicle vehicle{VehicleParams{1.0, 0.0, 0.0, 1.0, {}}};
  Eigen::VectorXd start;  // state_dim
  Eigen::VectorXd goal;   // state_dim
  // |steer| <= steer_limit (rad), > 0.
  double steer_limit = std::numeric_limits<double>::infinity();
  // |jackknife(i)| <= jackknife_limits[i-1] (rad); empty or infinity = none.
  std::vector<double> jackknife_limits;
  // Every body must stay inside (convex). Unset = unbounded floor.
  std::optional<ConvexPolygon> room;
  // Every body must stay clear of every obstacle by clearance_margin.
  std::vector<Obstacle> obstacles;
  // Clearance the plan keeps from walls and obstacles (length unit), >= 0.
  double clearance_margin = 0.0;

  // Multiplies every length by `factor`.
  PlanProblem Scaled(double factor) const;
  // The same problem turned by `angle` (rad, counter-clockwise) about the
  // origin: positions, headings, room and obstacles.
  PlanProblem Rotated(double angle) const;
  // The same maneuver the other way: start and goal swapped.
  PlanProblem Reversed() const {
    PlanProblem out = *this;
    std::swap(out.start, out.goal);
    return out;
  }
  double JackknifeLimit(int trailer) const {
    return trailer - 1 < static_cast<int>(jackknife_limits.size())
               ? jackknife_limits[trailer - 1]
               : std::numeric_limits<double>::infinity();
  }
};

}  // namespace cartrailer
