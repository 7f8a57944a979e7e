#include "cartrailer/trajectory/time_optimal.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "cartrailer/model/error.h"

namespace cartrailer {
namespace {

std::string Num(double value) {
  std::ostringstream out;
  out.precision(9);
  out << value;
  return out.str();
}

// One half-plane alpha q_j + beta q_{j+1} <= gamma of an interval's
// constraint polygon in (q_j, q_{j+1}).
struct HalfPlane {
  double alpha = 0, beta = 0, gamma = 0;
  // Holds up to roundoff relative to the terms' size.
  bool Holds(double x, double y) const {
    const double lhs = alpha * x + beta * y;
    return lhs <= gamma + 1e-10 * (std::abs(alpha * x) + std::abs(beta * y) + std::abs(gamma));
  }
};

constexpr int kRows = 8;

// The polygon of interval j: 0 <= q_j <= x_max, 0 <= q_{j+1} <= y_max and
// the acceleration bound at both ends (rows 4-7):
//   |u1_j sddot + u1'_j q_j| <= a,  |u1_{j+1} sddot + u1'_{j+1} q_{j+1}| <= a,
// sddot = (q_{j+1} - q_j) / (2 h).
std::array<HalfPlane, kRows> IntervalPolygon(const SpeedProfileProblem& p, int j, double x_max,
                                             double y_max) {
  const double h = p.s[j + 1] - p.s[j];
  const double a = p.max_acceleration;
  // Start: (u1'_j - u1_j / 2h) q_j + (u1_j / 2h) q_{j+1}.
  const double start_x = p.speed_slope[j] - p.speed[j] / (2 * h);
  const double start_y = p.speed[j] / (2 * h);
  // End: (-u1_{j+1} / 2h) q_j + (u1_{j+1} / 2h + u1'_{j+1}) q_{j+1}.
  const double end_x = -p.speed[j + 1] / (2 * h);
  const double end_y = p.speed[j + 1] / (2 * h) + p.speed_slope[j + 1];
  return {{{-1, 0, 0},
           {1, 0, x_max},
           {0, -1, 0},
           {0, 1, y_max},
           {start_x, start_y, a},
           {-start_x, -start_y, a},
           {end_x, end_y, a},
           {-end_x, -end_y, a}}};
}

// max q_j over the polygon (a 2-variable LP: the optimum is a vertex, and
// (0, 0) is always feasible, so the answer is >= 0).
double LargestControllable(const std::array<HalfPlane, kRows>& poly) {
  double best = 0.0;
  for (int i = 0; i < kRows; ++i) {
    for (int k = i + 1; k < kRows; ++k) {
      const HalfPlane& P = poly[i];
      const HalfPlane& Q = poly[k];
      const double det = P.alpha * Q.beta - P.beta * Q.alpha;
      const double scale = std::abs(P.alpha * Q.beta) + std::abs(P.beta * Q.alpha);
      if (!(std::abs(det) > 1e-14 * scale)) continue;
      const double x = (P.gamma * Q.beta - P.beta * Q.gamma) / det;
      const double y = (P.alpha * Q.gamma - P.gamma * Q.alpha) / det;
      if (!(x > best)) continue;
      bool feasible = true;
      for (const HalfPlane& r : poly) feasible = feasible && r.Holds(x, y);
      if (feasible) best = x;
    }
  }
  return best;
}

// max q_{j+1} over the polygon at q_j = x (x controllable, so some q_{j+1}
// is feasible; roundoff may leave the interval empty by a hair, then its
// lower end is taken).
double LargestReachable(const std::array<HalfPlane, kRows>& poly, double x) {
  double lower = 0.0, upper = poly[3].gamma;
  for (int i = 4; i < kRows; ++i) {
    const HalfPlane& r = poly[i];
    double rhs = r.gamma - r.alpha * x;
    // q_j is controllable: a small negative slack is roundoff.
    if (rhs < 0 && rhs > -1e-10 * (std::abs(r.gamma) + std::abs(r.alpha * x))) rhs = 0;
    if (r.beta > 0) upper = std::min(upper, rhs / r.beta);
    if (r.beta < 0) lower = std::max(lower, rhs / r.beta);
  }
  const double y_max = poly[3].gamma;
  return std::clamp(std::max(lower, std::min(upper, y_max)), 0.0, y_max);
}

}  // namespace

std::string ToString(SpeedProfileStatus status) {
  switch (status) {
    case SpeedProfileStatus::kSuccess:
      return "success";
    case SpeedProfileStatus::kStalled:
      return "stalled";
  }
  return "unknown";
}

SpeedProfile TimeOptimalSpeedProfile(const SpeedProfileProblem& p) {
  const int J = static_cast<int>(p.s.size()) - 1;
  Require(J >= 1, "time-optimal profile: the grid has " + std::to_string(J + 1) +
                      " points; give at least 2");
  Require(p.speed.size() == J + 1 && p.speed_slope.size() == J + 1 &&
              p.max_path_rate.size() == J + 1,
          "time-optimal profile: speed, speed_slope and max_path_rate must have one entry per "
          "grid point (" + std::to_string(J + 1) + ")");
  Require(p.s.allFinite() && p.speed.allFinite() && p.speed_slope.allFinite(),
          "time-optimal profile: s, speed or speed_slope holds a non-finite value");
  for (int j = 0; j < J; ++j) {
    Require(p.s[j + 1] > p.s[j], "time-optimal profile: the grid must increase; s[" +
                                     std::to_string(j + 1) + "] = " + Num(p.s[j + 1]) +
                                     " <= s[" + std::to_string(j) + "] = " + Num(p.s[j]));
  }
  for (int j = 0; j <= J; ++j) {
    Require(std::isfinite(p.max_path_rate[j]) && p.max_path_rate[j] > 0,
            "time-optimal profile: max_path_rate[" + std::to_string(j) + "] = " +
                Num(p.max_path_rate[j]) + " must be finite and > 0");
  }
  Require(std::isfinite(p.max_acceleration) && p.max_acceleration > 0,
          "time-optimal profile: max_acceleration = " + Num(p.max_acceleration) +
              " must be finite and > 0");
  Require(std::isfinite(p.start_path_rate) && p.start_path_rate >= 0 &&
              std::isfinite(p.end_path_rate) && p.end_path_rate >= 0,
          "time-optimal profile: start_path_rate = " + Num(p.start_path_rate) +
              " and end_path_rate = " + Num(p.end_path_rate) + " must be finite and >= 0");

  Eigen::VectorXd q_max = p.max_path_rate.array().square();
  q_max[0] = std::min(q_max[0], p.start_path_rate * p.start_path_rate);
  q_max[J] = std::min(q_max[J], p.end_path_rate * p.end_path_rate);

  // Backward pass: controllable sets K_j = [0, hi_j] (convex and holding 0,
  // since (0, 0) satisfies every interval's rows).
  Eigen::VectorXd hi(J + 1);
  hi[J] = q_max[J];
  for (int j = J - 1; j >= 0; --j) {
    hi[j] = LargestControllable(IntervalPolygon(p, j, q_max[j], hi[j + 1]));
  }
  // Forward pass: the largest reachable q_{j+1} inside K_{j+1}.
  SpeedProfile out;
  out.path_rate_squared.resize(J + 1);
  out.times.resize(J + 1);
  out.path_rate_squared[0] = hi[0];
  out.times[0] = 0.0;
  for (int j = 0; j < J; ++j) {
    const double x = out.path_rate_squared[j];
    const double y = LargestReachable(IntervalPolygon(p, j, q_max[j], hi[j + 1]), x);
    out.path_rate_squared[j + 1] = y;
    // Constant sddot on the interval: dt = 2 h / (sdot_j + sdot_{j+1}).
    const double rates = std::sqrt(x) + std::sqrt(y);
    if (!(rates > 0)) {
      out.status = SpeedProfileStatus::kStalled;
      out.times.tail(J - j).setConstant(out.times[j]);
      out.duration = out.times[j];
      return out;
    }
    out.times[j + 1] = out.times[j] + 2 * (p.s[j + 1] - p.s[j]) / rates;
  }
  out.duration = out.times[J];
  return out;
}

void EvaluateSpeedProfile(const SpeedProfileProblem& p, const SpeedProfile& profile,
                          double slowdown, double t, double* s, double* path_rate) {
  const int J = static_cast<int>(p.s.size()) - 1;
  const double u = std::clamp(t / slowdown, 0.0, profile.duration);
  // Interval j with times[j] <= u < times[j+1] (the last one at the end).
  const auto it = std::upper_bound(profile.times.data(), profile.times.data() + J + 1, u);
  const int j = std::clamp(static_cast<int>(it - profile.times.data()) - 1, 0, J - 1);
  const double h = p.s[j + 1] - p.s[j];
  const double q0 = profile.path_rate_squared[j], q1 = profile.path_rate_squared[j + 1];
  const double rate0 = std::sqrt(q0);
  const double accel = (q1 - q0) / (2 * h);
  const double tau = u - profile.times[j];
  // In unslowed time; slowing by c divides ds/dt by c.
  *s = std::clamp(p.s[j] + rate0 * tau + 0.5 * accel * tau * tau, p.s[j], p.s[j + 1]);
  *path_rate = std::max(0.0, rate0 + accel * tau) / slowdown;
}

}  // namespace cartrailer
