#pragma once
// Time-optimal speed profile along a fixed path (issue 9, part 1): the
// fastest s(t) under velocity limits (first order in ds/dt) and one
// acceleration bound on the car's speed v = u1(s) ds/dt, by reachability
// analysis on a grid of the path parameter (TOPP-RA, Pham & Pham 2018).
// Derivation and the choice of method: ../docs/trajectory_and_lqr.md,
// "Time-optimal retiming".
//
// With q = (ds/dt)^2 the car's acceleration is
//   dv/dt = u1'(s) q + u1(s) q'(s) / 2,
// linear in (q, q'). On each grid interval [s_j, s_{j+1}] the path
// acceleration sddot = (q_{j+1} - q_j) / (2 (s_{j+1} - s_j)) is constant, and
// the bound |dv/dt| <= a is imposed at both ends of the interval; the
// velocity limits are q_j <= max_path_rate_j^2. The backward pass computes
// the largest controllable q_j (one 2-variable LP per interval), the
// forward pass the largest reachable one inside it, which is time-optimal
// for the discretized problem.
#include <Eigen/Dense>
#include <string>

namespace cartrailer {

struct SpeedProfileProblem {
  // Grid s_0 < s_1 < ... < s_J of the path parameter (J >= 1).
  Eigen::VectorXd s;
  // u1(s_j): car speed per unit s (m per unit s), any sign (J+1).
  Eigen::VectorXd speed;
  // u1'(s_j) = d u1 / ds (J+1).
  Eigen::VectorXd speed_slope;
  // Largest ds/dt the first-order limits allow at s_j, 1/s, > 0 (J+1).
  Eigen::VectorXd max_path_rate;
  // Bound on |dv/dt| of the car's speed, m/s^2, > 0.
  double max_acceleration = 0.0;
  // ds/dt at the first and last grid point (0 = at rest). >= 0; lowered to
  // what the limits allow there.
  double start_path_rate = 0.0;
  double end_path_rate = 0.0;
};

enum class SpeedProfileStatus {
  kSuccess,
  // An interval's constraints admit no q_j > 0 and no motion: the path
  // cannot be traversed (both ends of one interval forced to rest).
  kStalled,
};

std::string ToString(SpeedProfileStatus status);

struct SpeedProfile {
  SpeedProfileStatus status = SpeedProfileStatus::kSuccess;
  // q_j = (ds/dt)^2 at s_j, 1/s^2 (J+1).
  Eigen::VectorXd path_rate_squared;
  // Time at which s_j is reached, s (J+1), times[0] = 0.
  Eigen::VectorXd times;
  // Duration times[J], s.
  double duration = 0.0;
};

// Throws Error for inconsistent sizes, a non-increasing grid, non-finite
// values or non-positive limits.
SpeedProfile TimeOptimalSpeedProfile(const SpeedProfileProblem& problem);

// s and ds/dt at time t on a profile slowed uniformly by `slowdown` >= 1
// (q / slowdown^2, times * slowdown): within interval j the path
// acceleration is constant. t is clamped to [0, duration * slowdown].
void EvaluateSpeedProfile(const SpeedProfileProblem& problem, const SpeedProfile& profile,
                          double slowdown, double t, double* s, double* path_rate);

}  // namespace cartrailer
