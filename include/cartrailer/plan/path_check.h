#pragma once
// Exact checks of a path against a problem's limits, room and obstacles, at
// given configurations (the planner's nodes and the points half-way between).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "cartrailer/plan/problem.h"

namespace cartrailer {

struct PathCheck {
  // Largest steering / jackknife excess over the limit (rad); <= 0 means within.
  double steer_excess = -1e300;
  double jackknife_excess = -1e300;
  // Smallest exact clearance of any body to the room's walls and to any
  // obstacle (length unit); negative when a body sticks out or overlaps.
  double min_clearance = 1e300;
  double min_wall_clearance = 1e300;
  double min_obstacle_clearance = 1e300;
  // Configuration index of the smallest clearance.
  int worst_index = -1;
  // True when a body overlaps an obstacle or leaves the room.
  bool collided = false;
  // Exact body-to-piece distances computed (the others were screened out).
  int measured = 0;
};

// `configurations` holds states as columns. With `screen_above` (>= 0) an
// obstacle piece that a bound proves at least that far from a body is not
// measured either: a decision, for the planner's convergence test against
// its margin. The obstacle and overall clearances (and worst_index) are
// then exact wherever they are below screen_above and otherwise only known
// to be >= it; every other figure, and `collided`, is exact either way.
// Throws Error when screen_above < 0 or is NaN, or when a configuration is
// not finite (naming its column): a diverged path has no clearance to report.
PathCheck CheckPath(const PlanProblem& problem, const Eigen::MatrixXd& configurations,
                    double screen_above = 1e300);

// The first violated limit of one configuration as a message ("" when it
// satisfies every limit and keeps `margin` from walls and obstacles).
std::string DescribeViolation(const PlanProblem& problem, const Eigen::VectorXd& x, double margin);

}  // namespace cartrailer
