#include "cartrailer/plan/front_end.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <queue>
#include <sstream>
#include <unordered_set>

#include "cartrailer/model/error.h"
#include "cartrailer/model/geometry.h"
#include "cartrailer/plan/fourier_basis.h"

namespace cartrailer {

std::string ToString(FrontEndStatus status) {
  switch (status) {
    case FrontEndStatus::kFound: return "found";
    case FrontEndStatus::kNoPath: return "no_path";
    case FrontEndStatus::kExpansionLimit: return "expansion_limit";
    case FrontEndStatus::kTimeLimit: return "time_limit";
  }
  return "unknown";
}

void FrontEndOptions::Validate() const {
  auto bad = [](const std::string& field, double v, const std::string& want) {
    std::ostringstream m;
    m << "front_end." << field << " = " << v << " " << want;
    throw Error(m.str());
  };
  if (!(cell_size > 0) || !std::isfinite(cell_size)) bad("cell_size", cell_size, "must be > 0; try 0.25");
  if (heading_bins < 8) bad("heading_bins", heading_bins, "must be >= 8; try 72");
  if (!(jackknife_bin > 0)) bad("jackknife_bin", jackknife_bin, "must be > 0");
  if (steer_levels < 3 || steer_levels % 2 == 0) bad("steer_levels", steer_levels, "must be odd and >= 3");
  if (max_level_change < 1) bad("max_level_change", max_level_change, "must be >= 1");
  if (!(primitive_length > cell_size) || !std::isfinite(primitive_length)) {
    bad("primitive_length", primitive_length, "must be finite and > cell_size");
  }
  if (!(sample_spacing > 0)) bad("sample_spacing", sample_spacing, "must be > 0");
  if (!(standstill_shortest_fraction > 0 && standstill_shortest_fraction <= 0.25)) {
    bad("standstill_shortest_fraction", standstill_shortest_fraction, "must be in (0, 0.25]; try 0.03125");
  }
  if (!(reverse_factor >= 1)) bad("reverse_factor", reverse_factor, "must be >= 1");
  if (!(cusp_cost >= 0) || !(steer_change_cost >= 0)) bad("cusp_cost", cusp_cost, "costs must be >= 0");
  if (!(heuristic_weight >= 1)) bad("heuristic_weight", heuristic_weight, "must be >= 1");
  if (shot_interval < 1) bad("shot_interval", shot_interval, "must be >= 1");
  if (shots_after < 0) bad("shots_after", shots_after, "must be >= 0");
  if (!(shot_radius >= 0) || !std::isfinite(shot_radius)) bad("shot_radius", shot_radius, "must be finite and >= 0");
  if (dubins_shot_cells < 0) bad("dubins_shot_cells", dubins_shot_cells, "must be >= 0");
  if (!(dubins_shot_cell > 0) || !std::isfinite(dubins_shot_cell)) {
    bad("dubins_shot_cell", dubins_shot_cell, "must be finite and > 0; try 0.5");
  }
  if (!(trailer_heading_weight >= 0) || !std::isfinite(trailer_heading_weight)) {
    bad("trailer_heading_weight", trailer_heading_weight, "must be a finite number >= 0");
  }
  if (!(extra_clearance >= 0)) bad("extra_clearance", extra_clearance, "must be >= 0");
  if (!(tighten_angle >= 0)) bad("tighten_angle", tighten_angle, "must be >= 0");
  if (!(goal_position_tolerance > 0)) bad("goal_position_tolerance", goal_position_tolerance, "must be > 0");
  if (!(goal_heading_tolerance > 0)) bad("goal_heading_tolerance", goal_heading_tolerance, "must be > 0");
  if (max_expansions < 1) bad("max_expansions", max_expansions, "must be >= 1");
  if (!(time_limit > 0)) bad("time_limit", time_limit, "must be > 0");
}

Eigen::VectorXd DriveSegment(const Vehicle& vehicle, const Eigen::VectorXd& x0,
                             const FrontEndSegment& seg, int substeps, Eigen::MatrixXd* samples) {
  const int n = vehicle.state_dim();
  if (seg.length == 0) {
    // The wheels turned at standstill: only the steering moves, linearly
    // over the sub-steps.
    Eigen::VectorXd x = x0;
    if (samples) samples->resize(n, substeps);
    for (int i = 0; i < substeps; ++i) {
      x[StateIndex::kSteer] = i + 1 == substeps ? seg.steer_end
                                                : seg.steer_start + (seg.steer_end - seg.steer_start) * (i + 1) / substeps;
      if (samples) samples->col(i) = x;
    }
    return x;
  }
  const double h = seg.length / substeps;
  const double rate = (seg.steer_end - seg.steer_start) / seg.length;  // per unit distance
  Eigen::VectorXd x = x0, f1(n), k1(n), k2(n), k3(n), k4(n), xs(n);
  auto deriv = [&](const Eigen::VectorXd& s, Eigen::VectorXd* k) {
    vehicle.DriveColumn(s, &f1, nullptr);
    *k = seg.direction * f1;
    (*k)[StateIndex::kSteer] = rate;  // d steer / d distance
  };
  if (samples) samples->resize(n, substeps);
  for (int i = 0; i < substeps; ++i) {
    deriv(x, &k1);
    xs = x + 0.5 * h * k1;
    deriv(xs, &k2);
    xs = x + 0.5 * h * k2;
    deriv(xs, &k3);
    xs = x + h * k3;
    deriv(xs, &k4);
    x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    if (samples) samples->col(i) = x;
  }
  // The steering is linear in distance: exact, whatever RK4 rounded.
  x[StateIndex::kSteer] = seg.steer_end;
  if (samples) (*samples)(StateIndex::kSteer, substeps - 1) = seg.steer_end;
  return x;
}

double StabilizingSteer(const Vehicle& vehicle, const Eigen::VectorXd& x, double reference, double steer_cap,
                        const std::vector<double>& jackknife_caps) {
  const int n = vehicle.num_trailers();
  if (n == 0) return 0.0;
  Require(static_cast<int>(jackknife_caps.size()) >= n - 1,
          "StabilizingSteer: jackknife_caps needs one entry per trailer but the last");
  const VehicleParams& p = vehicle.params();
  double ref = reference;
  for (int i = n; i >= 1; --i) {
    const TrailerParams& t = p.trailers[i - 1];
    const double L = t.hitch_to_axle, M = t.hitch_offset;
    // Reversing, per unit distance of body i-1 (curvature kappa):
    //   d beta_i / ds = -(kappa (1 + M cos beta_i / L) - sin beta_i / L),
    // steady at beta_i = r for kappa = sin r / (L + M cos r); the feedback
    // 2 / (L + M) on the error is twice what stabilizes it.
    const double kappa = std::sin(ref) / (L + M * std::cos(ref)) +
                         2.0 / (L + M) * (Vehicle::Jackknife(x, i) - ref);
    if (i == 1) return std::clamp(std::atan(p.wheelbase * kappa), -steer_cap, steer_cap);
    // Body i-1 turning with curvature kappa in steady state: the body before
    // it turns with radius sqrt(R^2 + L'^2 - M'^2) (L', M': body i-1's
    // hitch to axle and hitch offset), at the hitch angle r' with
    // sin r' = kappa' (L' + M' cos r').
    const TrailerParams& lead = p.trailers[i - 2];
    const double Lp = lead.hitch_to_axle, Mp = lead.hitch_offset;
    double kappa_prev = 0.0;
    if (std::abs(kappa) > 1e-12) {
      const double r2 = 1.0 / (kappa * kappa) + Lp * Lp - Mp * Mp;
      kappa_prev = r2 > 0 ? std::copysign(1.0 / std::sqrt(r2), kappa) : std::copysign(1.0 / Lp, kappa);
    }
    // sin r' - kappa' M' cos r' = kappa' L'  <=>  A sin(r' - phi) = kappa' L'.
    const double amplitude = std::hypot(1.0, kappa_prev * Mp);
    const double phi = std::atan2(kappa_prev * Mp, 1.0);
    ref = phi + std::asin(std::clamp(kappa_prev * Lp / amplitude, -1.0, 1.0));
    ref = std::clamp(ref, -jackknife_caps[i - 2], jackknife_caps[i - 2]);
  }
  return 0.0;  // not reached: i == 1 returns
}

namespace {

// Fixed capacity: no heap allocation where the tracker runs (29 trailers).
using TrackerVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 32, 1>;

Eigen::Vector2d Axis(double heading) { return Eigen::Vector2d(std::cos(heading), std::sin(heading)); }

// The steady turn of ReversePathTracker::SteadyTurn into `steady`
// (beta_n, ..., beta_1, delta).
bool SteadyTurnOf(const VehicleParams& p, double curvature, TrackerVector* steady) {
  const int n = static_cast<int>(p.trailers.size());
  steady->setZero(n + 1);
  if (!std::isfinite(curvature)) return false;
  if (curvature == 0.0) return true;
  double k = curvature;  // of body i's heading, per distance along it
  for (int i = n; i >= 1; --i) {
    const TrailerParams& t = p.trailers[i - 1];
    const double L = t.hitch_to_axle, M = t.hitch_offset;
    // Body i's axle on radius 1/|k|; the hitch and the axle of body i - 1
    // on one circle: R_{i-1}^2 + M^2 = R_i^2 + L^2.
    const double r2 = 1.0 / (k * k) + L * L - M * M;
    if (!(r2 > 0)) {
      steady->setZero(n + 1);
      return false;
    }
    const double kp = std::copysign(1.0 / std::sqrt(r2), k);
    const double s = kp * L / std::hypot(1.0, kp * M);
    if (std::abs(s) > 1) {
      steady->setZero(n + 1);
      return false;
    }
    (*steady)[n - i] = std::atan2(kp * M, 1.0) + std::asin(s);
    if (std::abs((*steady)[n - i]) >= 0.5 * M_PI) {  // jackknifed
      steady->setZero(n + 1);
      return false;
    }
    k = kp;
  }
  (*steady)[n] = std::atan(p.wheelbase * k);
  return true;
}

// The last trailer's axle of state x, as Vehicle::BodyPoses places it
// (the same expressions, without its allocation).
Eigen::Vector2d LastAxle(const VehicleParams& p, const Eigen::VectorXd& x) {
  Eigen::Vector2d axle(x[StateIndex::kX], x[StateIndex::kY]);
  for (int i = 1; i <= static_cast<int>(p.trailers.size()); ++i) {
    const TrailerParams& t = p.trailers[i - 1];
    axle -= t.hitch_offset * Axis(x[StateIndex::Heading(i - 1)]) + t.hitch_to_axle * Axis(x[StateIndex::Heading(i)]);
  }
  return axle;
}

// The error state of ReversePathTracker of state x against a reference
// pose (the last axle's position and body heading): (e, psi, beta_n, ...,
// beta_1, delta).
void TrackerError(const VehicleParams& p, const Eigen::VectorXd& x, const Pose& reference, TrackerVector* z) {
  const int n = static_cast<int>(p.trailers.size());
  z->resize(n + 3);
  const Eigen::Vector2d axle = LastAxle(p, x);
  const Eigen::Vector2d left(-std::sin(reference.heading), std::cos(reference.heading));
  (*z)[0] = (axle - reference.position).dot(left);
  (*z)[1] = std::remainder(x[StateIndex::Heading(n)] - reference.heading, 2.0 * M_PI);
  for (int i = n; i >= 1; --i) (*z)[2 + n - i] = Vehicle::Jackknife(x, i);
  (*z)[n + 2] = x[StateIndex::kSteer];
}

// exp(M) by scaling and squaring a Taylor series (M small: a control step).
Eigen::MatrixXd Exponential(const Eigen::MatrixXd& M) {
  const double norm = M.cwiseAbs().rowwise().sum().maxCoeff();
  const int squarings = norm > 0.5 ? static_cast<int>(std::ceil(std::log2(norm / 0.5))) : 0;
  const Eigen::MatrixXd S = M / std::ldexp(1.0, squarings);
  Eigen::MatrixXd term = Eigen::MatrixXd::Identity(M.rows(), M.cols()), sum = term;
  for (int k = 1; k <= 20; ++k) {
    term = term * S / k;
    sum += term;
  }
  for (int k = 0; k < squarings; ++k) sum = sum * sum;
  return sum;
}

}  // namespace

ReversePathTracker::ReversePathTracker(const Vehicle& vehicle, double step, double max_rate,
                                       const std::vector<double>& curvatures,
                                       const std::vector<double>& jackknife_limits)
    : params_(vehicle.params()), step_(step), max_rate_(max_rate) {
  const int n = vehicle.num_trailers();
  Require(n >= 1 && n <= 29, "ReversePathTracker: the vehicle needs 1 to 29 trailers");
  Require(std::isfinite(step) && step > 0, "ReversePathTracker: step must be finite and > 0");
  Require(std::isfinite(max_rate) && max_rate > 0, "ReversePathTracker: max_rate must be finite and > 0");
  Require(!curvatures.empty(), "ReversePathTracker: curvatures must not be empty");
  for (double k : curvatures) Require(std::isfinite(k), "ReversePathTracker: curvatures must be finite");
  Require(jackknife_limits.empty() || static_cast<int>(jackknife_limits.size()) >= n,
          "ReversePathTracker: jackknife_limits needs one entry per trailer (or none)");
  for (double l : jackknife_limits) Require(l > 0, "ReversePathTracker: jackknife_limits must be > 0");
  const int m = n + 3;
  // Bryson's rule: a wheelbase of offset, 0.3 rad of heading, half of each
  // hitch angle's limit (at most pi/2), 0.5 rad of steering and max_rate.
  Eigen::VectorXd q(m);
  q[0] = 1.0 / (params_.wheelbase * params_.wheelbase);
  q[1] = 1.0 / (0.3 * 0.3);
  for (int i = 0; i < n; ++i) {
    // (z holds beta_n first)
    const double limit = jackknife_limits.empty() ? M_PI / 2 : std::min(M_PI / 2, jackknife_limits[n - 1 - i]);
    q[2 + i] = 1.0 / std::pow(0.5 * limit, 2);
  }
  q[m - 1] = 1.0 / (0.5 * 0.5);
  const Eigen::MatrixXd Q = q.asDiagonal();
  const double R = 1.0 / (max_rate * max_rate);
  for (double k : curvatures) {
    TrackerVector steady;
    if (!SteadyTurnOf(params_, k, &steady)) continue;
    // The reference: the circle of curvature k (the line for k = 0)
    // through the origin with heading 0 there, the last axle's reference
    // point; the error state of a full state against it.
    auto error_of = [&](const Eigen::VectorXd& x) {
      Pose ref;  // the nearest point of the circle and its heading
      if (k != 0.0) {
        const Eigen::Vector2d c(0.0, 1.0 / k);
        const Eigen::Vector2d d = LastAxle(params_, x) - c;
        const double angle = std::atan2(d.y(), d.x());
        ref.position = c + std::abs(1.0 / k) * Axis(angle);
        ref.heading = angle + std::copysign(0.5 * M_PI, k);
      }
      TrackerVector z;
      TrackerError(params_, x, ref, &z);
      return Eigen::VectorXd(z);
    };
    // The full state of an error state: the last axle e to the left of the
    // origin, the bodies' headings from psi and the hitch angles.
    auto state_of = [&](const Eigen::VectorXd& z) {
      Eigen::VectorXd x = Eigen::VectorXd::Zero(vehicle.state_dim());
      x[StateIndex::Heading(n)] = z[1];
      for (int i = n; i >= 1; --i) x[StateIndex::Heading(i - 1)] = x[StateIndex::Heading(i)] + z[2 + n - i];
      Eigen::Vector2d axle(0.0, z[0]);
      for (int i = n; i >= 1; --i) {
        const TrailerParams& t = params_.trailers[i - 1];
        axle += t.hitch_to_axle * Axis(x[StateIndex::Heading(i)]) + t.hitch_offset * Axis(x[StateIndex::Heading(i - 1)]);
      }
      x[StateIndex::kX] = axle.x();
      x[StateIndex::kY] = axle.y();
      x[StateIndex::kSteer] = z[m - 1];
      return x;
    };
    // dz/ds reversing with the steering held (the input moves delta alone).
    auto rate = [&](const Eigen::VectorXd& z) {
      const Eigen::VectorXd x = state_of(z);
      Eigen::VectorXd f1;
      vehicle.DriveColumn(x, &f1, nullptr);
      const double eps = 1e-6 * params_.wheelbase;
      return Eigen::VectorXd((error_of(x - eps * f1) - error_of(x + eps * f1)) / (2 * eps));
    };
    Eigen::VectorXd z0 = Eigen::VectorXd::Zero(m);
    z0.segment(2, n + 1) = steady;
    Eigen::MatrixXd A(m, m);
    for (int j = 0; j < m; ++j) {
      Eigen::VectorXd dz = Eigen::VectorXd::Zero(m);
      dz[j] = 1e-5 * (j == 0 ? params_.wheelbase : 1.0);
      A.col(j) = (rate(z0 + dz) - rate(z0 - dz)) / (2 * dz[j]);
    }
    Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(m + 1, m + 1);
    augmented.topLeftCorner(m, m) = A * step;
    augmented(m - 1, m) = step;
    const Eigen::MatrixXd E = Exponential(augmented);
    const Eigen::MatrixXd Ad = E.topLeftCorner(m, m);
    const Eigen::VectorXd Bd = E.topRightCorner(m, 1);
    // The discrete Riccati equation by iteration.
    Eigen::MatrixXd P = Q;
    Eigen::RowVectorXd K = Eigen::RowVectorXd::Zero(m);
    for (int it = 0; it < 100000; ++it) {
      const Eigen::RowVectorXd BtP = Bd.transpose() * P;
      K = (BtP * Ad) / (R + BtP.dot(Bd));
      const Eigen::MatrixXd next = Q + Ad.transpose() * P * (Ad - Bd * K);
      const double change = (next - P).norm();
      P = 0.5 * (next + next.transpose());
      if (change <= 1e-13 * P.norm()) break;
    }
    schedule_.push_back({k, K, (Ad - Bd * K).eigenvalues().cwiseAbs().maxCoeff()});
  }
  Require(!schedule_.empty(), "ReversePathTracker: no curvature of the schedule has a steady turn");
}

bool ReversePathTracker::BacksOntoCircle(double curvature, const std::vector<double>& jackknife_limits,
                                         double steer_limit) const {
  const int n = static_cast<int>(params_.trailers.size());
  Require(static_cast<int>(jackknife_limits.size()) >= n, "BacksOntoCircle: jackknife_limits needs one entry per trailer");
  TrackerVector steady;
  if (!SteadyTurnOf(params_, curvature, &steady) || curvature == 0.0) return false;
  const Vehicle vehicle(params_);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(vehicle.state_dim());
  // The last axle of the straight train at the origin, heading 0; the
  // circle's centre to its left (k > 0) or right.
  Eigen::Vector2d axle = Eigen::Vector2d::Zero();
  for (const TrailerParams& t : params_.trailers) axle.x() += t.hitch_offset + t.hitch_to_axle;
  x[StateIndex::kX] = axle.x();
  const Eigen::Vector2d centre(0.0, 1.0 / curvature);
  const double radius = std::abs(1.0 / curvature);
  std::vector<Pose> poses;
  double turned = 0, last_angle = std::atan2(-centre.y(), -centre.x());
  for (int i = 0; i < 100000 && turned < 2 * M_PI; ++i) {
    vehicle.BodyPoses(x, &poses, nullptr);
    const Eigen::Vector2d d = poses.back().position - centre;
    const double angle = std::atan2(d.y(), d.x());
    turned += std::abs(std::remainder(angle - last_angle, 2 * M_PI));
    last_angle = angle;
    const Pose reference{centre + radius * Axis(angle), angle + std::copysign(0.5 * M_PI, curvature)};
    const double now = x[StateIndex::kSteer];
    const double next = std::clamp(now + SteerRate(x, reference, curvature) * step_, -steer_limit, steer_limit);
    x = DriveSegment(vehicle, x, FrontEndSegment{-1, step_, now, next}, 1);
    for (int t = 1; t <= n; ++t) {
      if (std::abs(Vehicle::Jackknife(x, t)) > jackknife_limits[t - 1]) return false;
    }
  }
  vehicle.BodyPoses(x, &poses, nullptr);
  if (std::abs((poses.back().position - centre).norm() - radius) > 0.05 * params_.wheelbase) return false;
  for (int t = 1; t <= n; ++t) {
    if (std::abs(Vehicle::Jackknife(x, t) - steady[n - t]) > 0.02) return false;
  }
  return true;
}

double ReversePathTracker::closed_loop_radius() const {
  double r = 0;
  for (const Scheduled& g : schedule_) r = std::max(r, g.radius);
  return r;
}

bool ReversePathTracker::SteadyTurn(double curvature, Eigen::VectorXd* steady) const {
  TrackerVector s;
  const bool ok = SteadyTurnOf(params_, curvature, &s);
  *steady = s;
  return ok;
}

double ReversePathTracker::SteerRate(const Eigen::VectorXd& x, const Pose& reference, double curvature) const {
  const int n = static_cast<int>(params_.trailers.size());
  TrackerVector z, steady;
  TrackerError(params_, x, reference, &z);
  SteadyTurnOf(params_, curvature, &steady);
  z.segment(2, n + 1) -= steady;
  // The gain of the scheduled curvature nearest the reference's.
  const Scheduled* g = &schedule_.front();
  for (const Scheduled& c : schedule_) {
    if (std::abs(c.curvature - curvature) < std::abs(g->curvature - curvature)) g = &c;
  }
  return std::clamp(-g->gain.dot(z.transpose()), -max_rate_, max_rate_);
}

double TrainSteerLimit(const Vehicle& vehicle, double steer_limit, const std::vector<double>& jackknife_limits,
                       double fraction) {
  const int n = vehicle.num_trailers();
  Require(static_cast<int>(jackknife_limits.size()) >= n, "TrainSteerLimit: jackknife_limits needs one entry per trailer");
  Require(steer_limit > 0 && steer_limit < M_PI / 2, "TrainSteerLimit: steer_limit must be in (0, pi/2)");
  Require(fraction > 0 && fraction <= 1, "TrainSteerLimit: fraction must be in (0, 1]");
  if (n == 0) return steer_limit;
  const double wb = vehicle.params().wheelbase;
  // Body i - 1's axle turning with curvature k, trailer i settles at the
  // hitch angle r with sin r - k M cos r = k L, and its axle turns with
  // radius sqrt(1 / k^2 + M^2 - L^2) (M: hitch offset, L: hitch to axle).
  auto steady = [&](double kappa) {
    double k = kappa;
    for (int t = 1; t <= n; ++t) {
      const TrailerParams& tp = vehicle.params().trailers[t - 1];
      const double L = tp.hitch_to_axle, M = tp.hitch_offset;
      const double s = k * L / std::hypot(1.0, k * M);
      if (s >= 1) return false;
      const double r = std::atan2(k * M, 1.0) + std::asin(s);
      if (std::abs(r) > fraction * jackknife_limits[t - 1]) return false;
      const double r2 = 1.0 / (k * k) + M * M - L * L;
      if (r2 <= 0) return false;
      k = 1.0 / std::sqrt(r2);
    }
    return true;
  };
  double lo = 0, hi = std::tan(steer_limit) / wb;
  if (steady(hi)) return steer_limit;
  // (steady holds at 0 and, the angles growing with the curvature, up to
  // one curvature: bisection)
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (steady(mid) ? lo : hi) = mid;
  }
  return std::atan(wb * lo);
}

double DubinsPath::total() const { return length[0] + length[1] + length[2]; }

std::vector<DubinsPath> DubinsPaths(const Pose& from, const Pose& to, double R) {
  Require(R > 0 && std::isfinite(R), "DubinsPaths: radius must be finite and > 0");
  Require(from.position.allFinite() && to.position.allFinite() && std::isfinite(from.heading) &&
              std::isfinite(to.heading),
          "DubinsPaths: poses must be finite");
  auto left = [](double th) { return Eigen::Vector2d(-std::sin(th), std::cos(th)); };
  // In [0, 2 pi), and 0 for what rounding left within 1e-9 of a full turn
  // (an arc of length 0 is not a loop).
  auto mod2pi = [](double a) {
    a = std::fmod(a, 2 * M_PI);
    if (a < 0) a += 2 * M_PI;
    return a > 2 * M_PI - 1e-9 ? 0.0 : a;
  };
  auto angle = [](const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); };
  std::vector<DubinsPath> paths;
  for (int s1 : {1, -1}) {
    for (int s2 : {1, -1}) {
      // The circles of the first and last turn.
      const Eigen::Vector2d c1 = from.position + s1 * R * left(from.heading);
      const Eigen::Vector2d c2 = to.position + s2 * R * left(to.heading);
      const Eigen::Vector2d v = c2 - c1;
      const double D = v.norm();
      // C S C: the tangent's heading phi and length l. Turning s about a
      // centre c at heading phi, the point is c - s R left(phi); the two
      // points differ by l (cos phi, sin phi).
      double phi = 0, l = 0;
      bool csc = true;
      if (s1 == s2) {
        // (one circle: the tangent has length 0 anywhere on it)
        phi = D > 1e-12 * R ? angle(v) : from.heading;
        l = D > 1e-12 * R ? D : 0.0;
      } else if (D < 2 * R * (1 - 1e-12)) {
        csc = false;
      } else {
        // (circles that touch, up to rounding: a tangent of length 0)
        l = std::sqrt(std::max(0.0, D * D - 4 * R * R));
        phi = angle(v) + s1 * std::atan2(2 * R, l);
      }
      if (csc) {
        paths.push_back({R, {s1, 0, s2}, {R * mod2pi(s1 * (phi - from.heading)), l, R * mod2pi(s2 * (to.heading - phi))}});
      }
      // C C C (s1 == s2): a middle circle of the other turn touching both,
      // on either side.
      if (s1 == s2 && D < 4 * R && D > 1e-12 * R) {
        const Eigen::Vector2d mid = 0.5 * (c1 + c2);
        const Eigen::Vector2d normal = Eigen::Vector2d(-v.y(), v.x()) / D;
        const double h = std::sqrt(4 * R * R - 0.25 * D * D);
        // The heading where a circle of turn s about `centre` passes `point`.
        auto heading_at = [&](const Eigen::Vector2d& centre, const Eigen::Vector2d& point, int s) {
          const Eigen::Vector2d u = (centre - point) / (s * R);  // = left(heading)
          return std::atan2(-u.x(), u.y());
        };
        for (double side : {1.0, -1.0}) {
          const Eigen::Vector2d c3 = mid + side * h * normal;
          const double phi1 = heading_at(c1, 0.5 * (c1 + c3), s1);
          const double phi2 = heading_at(c3, 0.5 * (c3 + c2), -s1);
          paths.push_back({R,
                           {s1, -s1, s1},
                           {R * mod2pi(s1 * (phi1 - from.heading)), R * mod2pi(-s1 * (phi2 - phi1)),
                            R * mod2pi(s1 * (to.heading - phi2))}});
        }
      }
    }
  }
  std::stable_sort(paths.begin(), paths.end(),
                   [](const DubinsPath& a, const DubinsPath& b) { return a.total() < b.total(); });
  return paths;
}

Pose DubinsPose(const Pose& from, const DubinsPath& path, double s) {
  Pose q = from;
  double left_to_drive = std::clamp(s, 0.0, path.total());
  for (int k = 0; k < 3 && left_to_drive > 0; ++k) {
    const double d = std::min(left_to_drive, path.length[k]);
    left_to_drive -= d;
    if (path.turn[k] == 0) {
      q.position += d * Eigen::Vector2d(std::cos(q.heading), std::sin(q.heading));
    } else {
      const double dth = path.turn[k] * d / path.radius;
      // About the centre q + turn R left(heading).
      const Eigen::Vector2d l0(-std::sin(q.heading), std::cos(q.heading));
      const Eigen::Vector2d l1(-std::sin(q.heading + dth), std::cos(q.heading + dth));
      q.position += path.turn[k] * path.radius * (l0 - l1);
      q.heading += dth;
    }
  }
  return q;
}

namespace {

// The turn (+1 left, -1 right, 0 straight) of `path` at distance s along it.
int DubinsTurnAt(const DubinsPath& path, double s) {
  double end = 0;
  for (int k = 0; k < 3; ++k) {
    end += path.length[k];
    if (s < end) return path.turn[k];
  }
  return path.turn[2];
}

using Clock = std::chrono::steady_clock;

double WrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

// A distance field and per-body heuristic maps on one grid over the region
// the vehicle can reach.
class Grid {
 public:
  Grid(const PlanProblem& p, double wheelbase) {
    Eigen::Vector2d lo, hi;
    if (p.room) {
      lo = hi = p.room->vertices()[0];
      for (const auto& v : p.room->vertices()) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
    } else {
      double reach = 0;
      const Vehicle& veh = p.vehicle;
      for (int b = 0; b < veh.num_bodies(); ++b) {
        const Footprint fp = veh.BodyFootprint(b);
        reach += fp.front + fp.rear;
        if (b > 0) reach += veh.params().trailers[b - 1].hitch_offset;
      }
      lo = hi = p.start.head(2);
      lo = lo.cwiseMin(p.goal.head<2>());
      hi = hi.cwiseMax(p.goal.head<2>());
      for (const Obstacle& o : p.obstacles) {
        for (const ConvexPolygon& piece : o.pieces) {
          for (const auto& v : piece.vertices()) {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
          }
        }
      }
      const double pad = 2.0 * reach + 4.0 * wheelbase;
      lo.array() -= pad;
      hi.array() += pad;
    }
    const double area = (hi - lo).prod();
    res_ = std::max(0.1 * wheelbase, std::sqrt(area / 250000.0));
    lo_ = lo;
    nx_ = std::max(2, static_cast<int>(std::ceil((hi.x() - lo.x()) / res_)) + 1);
    ny_ = std::max(2, static_cast<int>(std::ceil((hi.y() - lo.y()) / res_)) + 1);
    field_.assign(static_cast<size_t>(nx_) * ny_, 0.0);
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        const Eigen::Vector2d c = Center(i, j);
        double d = std::numeric_limits<double>::infinity();
        if (p.room) {
          for (int e = 0; e < p.room->size(); ++e) {
            d = std::min(d, p.room->EdgeOffset(e) - p.room->EdgeNormal(e).dot(c));
          }
          d = std::max(d, 0.0);
        }
        for (const Obstacle& o : p.obstacles) {
          for (const ConvexPolygon& piece : o.pieces) d = std::min(d, PointDistance(c, piece));
        }
        field_[Index(i, j)] = d;
      }
    }
  }

  double res() const { return res_; }
  const Eigen::Vector2d& lo() const { return lo_; }
  Eigen::Vector2d hi() const { return lo_ + res_ * Eigen::Vector2d(nx_ - 1, ny_ - 1); }
  bool Inside(const Eigen::Vector2d& q) const {
    const Eigen::Vector2d r = (q - lo_) / res_;
    return r.x() >= 0 && r.y() >= 0 && r.x() < nx_ - 1 && r.y() < ny_ - 1;
  }
  // Nearest cell (clamped).
  int CellOf(const Eigen::Vector2d& q) const {
    const int i = std::clamp(static_cast<int>(std::lround((q.x() - lo_.x()) / res_)), 0, nx_ - 1);
    const int j = std::clamp(static_cast<int>(std::lround((q.y() - lo_.y()) / res_)), 0, ny_ - 1);
    return Index(i, j);
  }
  // A lower bound on the distance from q to every obstacle and wall.
  double Clearance(const Eigen::Vector2d& q) const { return field_[CellOf(q)] - 0.7072 * res_; }
  // An upper bound on it.
  double ClearanceAbove(const Eigen::Vector2d& q) const { return field_[CellOf(q)] + 0.7072 * res_; }

  // Shortest 8-connected grid distance to `target` over cells whose
  // clearance is at least `radius` (blocked cells cost 10x, so that the map
  // is finite everywhere and never prunes: it only guides).
  std::vector<double> DistanceMap(const Eigen::Vector2d& target, double radius) const {
    std::vector<double> dist(field_.size(), std::numeric_limits<double>::infinity());
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    const int t = CellOf(target);
    dist[t] = 0;
    open.push({0.0, t});
    static const int di[8] = {1, -1, 0, 0, 1, 1, -1, -1};
    static const int dj[8] = {0, 0, 1, -1, 1, -1, 1, -1};
    while (!open.empty()) {
      const auto [d, c] = open.top();
      open.pop();
      if (d > dist[c]) continue;
      const int i = c % nx_, j = c / nx_;
      for (int k = 0; k < 8; ++k) {
        const int a = i + di[k], b = j + dj[k];
        if (a < 0 || b < 0 || a >= nx_ || b >= ny_) continue;
        const int m = Index(a, b);
        const double step = (k < 4 ? 1.0 : M_SQRT2) * res_ * (field_[m] >= radius ? 1.0 : 10.0);
        if (d + step < dist[m]) {
          dist[m] = d + step;
          open.push({dist[m], m});
        }
      }
    }
    return dist;
  }

 private:
  int Index(int i, int j) const { return j * nx_ + i; }
  Eigen::Vector2d Center(int i, int j) const { return lo_ + res_ * Eigen::Vector2d(i, j); }
  static double PointDistance(const Eigen::Vector2d& q, const ConvexPolygon& poly) {
    double outside = -std::numeric_limits<double>::infinity();
    for (int e = 0; e < poly.size(); ++e) {
      outside = std::max(outside, poly.EdgeNormal(e).dot(q) - poly.EdgeOffset(e));
    }
    if (outside <= 0) return 0.0;
    double d = std::numeric_limits<double>::infinity();
    const auto& v = poly.vertices();
    for (int e = 0; e < poly.size(); ++e) {
      const Eigen::Vector2d a = v[e], b = v[(e + 1) % poly.size()];
      const Eigen::Vector2d ab = b - a;
      const double t = std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      d = std::min(d, (a + t * ab - q).norm());
    }
    return d;
  }

  Eigen::Vector2d lo_;
  double res_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<double> field_;
};

// The car's cost-to-go over (x, y, heading) with the obstacles: Dijkstra
// from the goal pose over arcs at the steering limit and straight, forward
// and reverse, on a coarse lattice (0.5 wheelbases, 10 degrees), a pose
// allowed where the car's centre keeps half its width from everything. It
// knows that turning around takes room, which the per-axle distance maps do
// not: without it the search fills the basin around the goal position with
// every heading.
class PoseHeuristic {
 public:
  // `wheelbase` and `steer_limit` give the body's smallest turning radius;
  // the goal is the body's pose (its axle point and heading).
  PoseHeuristic(const Grid& grid, double wheelbase, double steer_limit, double centre_offset,
                double half_width, const Pose& goal) {
    const Eigen::Vector2d lo = grid.lo(), hi = grid.hi();
    cell_ = std::max(0.5 * wheelbase, std::sqrt((hi - lo).prod() / 4000.0));
    lo_ = lo;
    nx_ = std::max(2, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell_)) + 1);
    ny_ = std::max(2, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell_)) + 1);
    cost_.assign(static_cast<size_t>(nx_) * ny_ * kBins, std::numeric_limits<double>::infinity());
    const double kappa = std::tan(steer_limit) / wheelbase;
    const double bin = 2 * M_PI / kBins;
    const double length = std::max(1.5 * cell_, 1.5 * bin / kappa);
    // The moves from a lattice pose depend on its heading bin alone: each
    // one's displacement, end heading and the end's centre offset, made
    // once per bin (the same expressions as evaluated per pose).
    struct Move {
      double dx, dy, nth, cx, cy;
    };
    std::array<std::array<Move, 6>, kBins> moves;
    for (int hb = 0; hb < kBins; ++hb) {
      const double th = hb * bin;
      int m = 0;
      for (int dir : {1, -1}) {
        for (int k = -1; k <= 1; ++k, ++m) {
          Move& mv = moves[hb][m];
          if (k == 0) {
            mv.dx = dir * length * std::cos(th);
            mv.dy = dir * length * std::sin(th);
            mv.nth = th;
          } else {
            const double dth = dir * k * kappa * length;
            const double R = 1.0 / (k * kappa);
            mv.dx = R * (std::sin(th + dth) - std::sin(th));
            mv.dy = -R * (std::cos(th + dth) - std::cos(th));
            mv.nth = th + dth;
          }
          mv.cx = centre_offset * std::cos(mv.nth);
          mv.cy = centre_offset * std::sin(mv.nth);
        }
      }
    }
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    const int g = Index(goal.position.x(), goal.position.y(), goal.heading);
    if (g < 0) return;
    cost_[g] = 0;
    open.push({0.0, g});
    while (!open.empty()) {
      const auto [d, id] = open.top();
      open.pop();
      if (d > cost_[id]) continue;
      const int hb = id % kBins, cell = id / kBins;
      const double x = lo_.x() + cell_ * (cell % nx_), y = lo_.y() + cell_ * (cell / nx_);
      for (const Move& mv : moves[hb]) {
        const double nx = x + mv.dx, ny = y + mv.dy;
        // The car's centre keeps half its width from everything.
        if (grid.Clearance(Eigen::Vector2d(nx + mv.cx, ny + mv.cy)) < half_width) continue;
        const int n = Index(nx, ny, mv.nth);
        if (n < 0) continue;
        if (d + length < cost_[n]) {
          cost_[n] = d + length;
          open.push({cost_[n], n});
        }
      }
    }
  }

  // Cost-to-go of the car's pose; 0 where the lattice has no value (it is
  // a lower bound in spirit, never a reason to prune).
  double operator()(double x, double y, double th) const {
    const int id = Index(x, y, th);
    if (id < 0 || !std::isfinite(cost_[id])) return 0.0;
    return cost_[id];
  }

 private:
  static constexpr int kBins = 36;
  int Index(double x, double y, double th) const {
    const int i = static_cast<int>(std::lround((x - lo_.x()) / cell_));
    const int j = static_cast<int>(std::lround((y - lo_.y()) / cell_));
    if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return -1;
    int h = static_cast<int>(std::lround(th / (2 * M_PI / kBins))) % kBins;
    if (h < 0) h += kBins;
    return (j * nx_ + i) * kBins + h;
  }
  double cell_ = 1;
  Eigen::Vector2d lo_;
  int nx_ = 0, ny_ = 0;
  std::vector<double> cost_;
};

// The obstacle field and the heuristic maps of a search: the costly part of
// setting one up (a distance field and a Dijkstra map per body on up to
// 250000 cells, the pose lattice). They depend on the problem and the
// steering limit the search keeps (steer_limit - tighten_angle) alone, so
// searches of one problem with other options share them.
struct SearchMaps {
  SearchMaps(const PlanProblem& p, double tighten_angle) : grid(p, p.vehicle.params().wheelbase) {
    const Vehicle& veh = p.vehicle;
    const double wb = veh.params().wheelbase;
    const double limit = SteerLevelLimit(p, tighten_angle);
    std::vector<Pose> goal_poses;
    veh.BodyPoses(p.goal, &goal_poses, nullptr);
    // Each body's axle to its goal position.
    for (int b = 0; b < veh.num_bodies(); ++b) {
      const Footprint fp = veh.BodyFootprint(b);
      const double r = std::min({0.5 * fp.width, fp.front, fp.rear}) + p.clearance_margin - grid.res();
      distance.push_back(grid.DistanceMap(goal_poses[b].position, std::max(0.0, r)));
    }
    const Footprint car = veh.BodyFootprint(0);
    pose = std::make_unique<PoseHeuristic>(grid, wb, limit, 0.5 * (car.front - car.rear), 0.5 * car.width,
                                           goal_poses[0]);
  }
  // The largest steering level of a search (rad).
  static double SteerLevelLimit(const PlanProblem& p, double tighten_angle) {
    const double steer_max = std::max(1e-3, p.steer_limit - tighten_angle);
    return std::isfinite(p.steer_limit) ? steer_max : 35.0 * M_PI / 180.0;
  }
  Grid grid;
  std::vector<std::vector<double>> distance;
  std::unique_ptr<PoseHeuristic> pose;
};

struct Node {
  Eigen::VectorXd x;
  double g = 0;
  int parent = -1;
  int level = -1;  // steering level (then stabilized references); -1 for the start's own angle
  int direction = 0;
  // The primitive that led here: one linear-steering segment, or the
  // sub-steps of a stabilized reverse primitive (a range of the search's
  // segment pool).
  int first_segment = 0;
  int num_segments = 0;
};

// The closed set: the lowest cost reached per cell and whether it was
// expanded, in an open-addressing table (linear probing, at most half
// full). The keys are mixed already (Search::Key).
struct Cell {
  double g = std::numeric_limits<double>::infinity();
  bool closed = false;
};

class CellTable {
 public:
  CellTable() { Resize(1 << 12); }
  // The cell of `key`, inserted when new. The reference holds until the
  // next insertion.
  Cell& operator[](uint64_t key) {
    if (2 * (size_ + 1) > keys_.size()) Resize(2 * keys_.size());
    size_t i = Slot(key);
    while (used_[i] && keys_[i] != key) i = (i + 1) & mask_;
    if (!used_[i]) {
      used_[i] = 1;
      keys_[i] = key;
      cells_[i] = Cell{};
      ++size_;
    }
    return cells_[i];
  }

 private:
  size_t Slot(uint64_t key) const { return static_cast<size_t>((key * 0x9E3779B97F4A7C15ULL) >> shift_); }
  void Resize(size_t n) {
    std::vector<uint64_t> keys = std::move(keys_);
    std::vector<Cell> cells = std::move(cells_);
    std::vector<uint8_t> used = std::move(used_);
    keys_.assign(n, 0);
    cells_.assign(n, Cell{});
    used_.assign(n, 0);
    mask_ = n - 1;
    shift_ = 64;
    for (size_t m = n; m > 1; m >>= 1) --shift_;
    for (size_t j = 0; j < used.size(); ++j) {
      if (!used[j]) continue;
      size_t i = Slot(keys[j]);
      while (used_[i]) i = (i + 1) & mask_;
      used_[i] = 1;
      keys_[i] = keys[j];
      cells_[i] = cells[j];
    }
  }
  std::vector<uint64_t> keys_;
  std::vector<Cell> cells_;
  std::vector<uint8_t> used_;
  size_t size_ = 0, mask_ = 0;
  int shift_ = 64;
};

class Search {
 public:
  Search(const PlanProblem& p, const FrontEndOptions& o, const SearchMaps& maps)
      : p_(p),
        o_(o),
        veh_(p.vehicle),
        wb_(p.vehicle.params().wheelbase),
        grid_(maps.grid),
        maps_(maps.distance),
        pose_h_(*maps.pose) {
    nb_ = veh_.num_bodies();
    const double limit = SearchMaps::SteerLevelLimit(p, o.tighten_angle);
    for (int l = 0; l < o.steer_levels; ++l) {
      levels_.push_back(limit * (2.0 * l / (o.steer_levels - 1) - 1.0));
    }
    for (int t = 1; t < nb_; ++t) {
      const double lim = p.JackknifeLimit(t);
      jk_limit_.push_back(std::isfinite(lim) ? lim - o.tighten_angle : M_PI - o.tighten_angle);
    }
    r_min_ = wb_ / std::tan(limit);
    // Dubins shots (trailers only): no tighter than the train's steady
    // turns allow (TrainSteerLimit), within the steering's range, and only
    // where the train has a steady turn at all (a jackknife limit within
    // tighten_angle of zero leaves it none).
    const bool steady_turn = nb_ > 1 && limit < 0.5 * M_PI;
    const bool want_reverse = o.reverse_dubins_shots && o.stabilized_reverse;
    if (steady_turn && (o.dubins_shots || want_reverse)) {
      fwd_shot_steer_ = TrainSteerLimit(p.vehicle, limit, jk_limit_, 0.8);
    }
    dubins_shots_ = o.dubins_shots && steady_turn && fwd_shot_steer_ > 1e-6;
    reverse_dubins_shots_ = want_reverse && steady_turn && fwd_shot_steer_ > 1e-6;
    if (reverse_dubins_shots_) {
      // The radius of the last trailer's axle at that steady turn: each
      // axle's radius R_i = sqrt(R_{i-1}^2 + M^2 - L^2) (TrainSteerLimit's
      // steady state; > 0 there, or the turn would not be steady).
      double r2 = std::pow(wb_ / std::tan(fwd_shot_steer_), 2);
      for (const TrailerParams& t : p.vehicle.params().trailers) {
        r2 += t.hitch_offset * t.hitch_offset - t.hitch_to_axle * t.hitch_to_axle;
      }
      reverse_dubins_shots_ = r2 > 0;
      if (reverse_dubins_shots_) rev_shot_radius_ = std::sqrt(r2);
    }
    train_length_ = 0;
    for (const TrailerParams& t : p.vehicle.params().trailers) train_length_ += t.hitch_offset + t.hitch_to_axle;
    // Stabilized reverse primitives (trailers only): references for the
    // last jackknife angle up to 90 % of its limit (reversing, it sets how
    // tight the last trailer turns), caps for the ones before it (80 % of
    // their limits), and the open-loop primitives' largest steering rate.
    stabilized_ = o.stabilized_reverse && nb_ > 1;
    shortest_fraction_ = o.turn_at_standstill ? o.standstill_shortest_fraction : 0.25;
    if (stabilized_) {
      const double last = std::min(0.9 * jk_limit_.back(), 60.0 * M_PI / 180.0);
      for (int l = 0; l < o.steer_levels; ++l) references_.push_back(last * (2.0 * l / (o.steer_levels - 1) - 1.0));
      for (int t = 1; t + 1 < nb_; ++t) jk_caps_.push_back(0.8 * jk_limit_[t - 1]);
    }
    max_rate_ = o.max_level_change * (levels_[1] - levels_[0]) / (o.primitive_length * wb_);
    // The reverse Dubins shots' tracker, at the shots' steps, and their
    // radii: the two smallest of kReverseFactors times the steady turn's
    // radius onto whose circle the tracker backs the straight train within
    // the limits (ReversePathTracker::BacksOntoCircle; by symmetry one
    // side). None where the tracker's linear closed loop is not stable or
    // no radius passes.
    if (reverse_dubins_shots_) {
      std::vector<double> curvatures{0.0};
      for (double factor : kReverseFactors) {
        curvatures.push_back(1.0 / (factor * rev_shot_radius_));
        curvatures.push_back(-1.0 / (factor * rev_shot_radius_));
      }
      tracker_.emplace(veh_, 2 * o.sample_spacing * wb_, max_rate_, curvatures, jk_limit_);
      if (tracker_->closed_loop_radius() < 1) {
        for (double factor : kReverseFactors) {
          if (rev_factors_.size() < 2 &&
              tracker_->BacksOntoCircle(1.0 / (factor * rev_shot_radius_), jk_limit_, levels_.back())) {
            rev_factors_.push_back(factor);
          }
        }
      }
      reverse_dubins_shots_ = !rev_factors_.empty();
    }
    for (int b = 0; b < nb_; ++b) {
      fp_.push_back(veh_.BodyFootprint(b));
      const Footprint& fp = fp_.back();
      half_len_.push_back(0.5 * (fp.front + fp.rear));
      offset_.push_back(0.5 * (fp.front - fp.rear));
      radius_.push_back(std::hypot(0.5 * (fp.front + fp.rear), 0.5 * fp.width));
    }
    for (const Obstacle& ob : p.obstacles) {
      for (const ConvexPolygon& piece : ob.pieces) {
        pieces_.push_back(&piece);
        Eigen::Vector2d lo = piece.vertices()[0], hi = lo;
        for (const auto& v : piece.vertices()) {
          lo = lo.cwiseMin(v);
          hi = hi.cwiseMax(v);
        }
        boxes_.push_back({lo, hi});
      }
    }
    // The extra clearance only where both ends allow it.
    // Where an end has less separating-axis clearance than the margin (the
    // measure is a lower bound on the distance the scenario was checked
    // with), the search keeps what the end has; the polish meets the margin.
    const double goal_clear = ExactClearance(p.goal);
    const double end_clear = std::min(ExactClearance(p.start), goal_clear);
    margin_ = std::min(p.clearance_margin, 0.999 * end_clear) +
              std::clamp(0.5 * (end_clear - p.clearance_margin), 0.0, o.extra_clearance * wb_);
    veh_.BodyPoses(p.goal, &goal_poses_, nullptr);
    // The goal region never holds the start: when the ends are close (a
    // small lateral shift) it shrinks to 30 % of their distance.
    {
      double dp = 0, da = 0;
      GoalGap(p.start, &dp, &da);
      // The polish closes the rest of the gap, which takes room: the region
      // grows where the goal has free space around it (scaled by the goal's
      // clearance beyond the margin against a quarter wheelbase, within
      // [1, 2.5]).
      double scale = 1.0;
      if (o.goal_region_by_clearance) {
        const double slack = goal_clear - p.clearance_margin;
        scale = std::clamp(slack / (0.25 * wb_), 1.0, 2.5);
      }
      pos_tol_ = std::max(0.02 * wb_, std::min(scale * o.goal_position_tolerance * wb_, 0.3 * dp));
      ang_tol_ = std::min(scale * o.goal_heading_tolerance, 30.0 * M_PI / 180);
      if (dp < 0.5 * o.goal_position_tolerance * wb_) ang_tol_ = std::min(ang_tol_, 3.0 * M_PI / 180);
    }
    // Heading cells no coarser than half the turn of a full primitive at the
    // steering limit (a 12-degree car turns 7 degrees in 0.6 wheelbases), and
    // no finer than 1.5 degrees.
    const double turn = o.primitive_length * std::tan(limit);
    const double bin = std::clamp(0.5 * turn, 1.5 * M_PI / 180, 2 * M_PI / o.heading_bins);
    heading_bins_ = static_cast<int>(std::ceil(2 * M_PI / bin));
    max_expansions_ = o.max_expansions;
    out_.status = FrontEndStatus::kExpansionLimit;  // (so far: nothing expanded)
    out_.goal_region_position = pos_tol_;
    out_.goal_region_angle = ang_tol_;
  }

  // Expands at most `expansions` more nodes (never more than
  // max_expansions in all) and for at most `seconds` of this call; false
  // once the search has ended (found, exhausted, out of budget or time).
  // The same search run in slices or at once expands the same nodes in the
  // same order: a slice only truncates the A* loop.
  bool Continue(int expansions, double seconds) {
    if (ended_) return false;
    const auto t0 = Clock::now();
    if (!started_) {
      started_ = true;
      nodes_.reserve(1 << 14);
      segment_pool_.reserve(1 << 15);
      Node root;
      root.x = p_.start;
      nodes_.push_back(root);
      open_.push({Heuristic(root.x), 0});
    }
    const double budget_ms = 1e3 * std::min(seconds, o_.time_limit);
    const int stop_at = static_cast<int>(std::min<long long>(
        static_cast<long long>(out_.nodes_expanded) + std::max(0, expansions), max_expansions_));
    while (goal_node_ < 0 && !open_.empty()) {
      if (out_.nodes_expanded >= max_expansions_) {
        out_.status = FrontEndStatus::kExpansionLimit;
        ended_ = true;
        break;
      }
      if (out_.nodes_expanded >= stop_at) break;  // the slice is spent
      if ((out_.nodes_expanded & 63) == 0) {
        const double call_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        if (elapsed_ms_ + call_ms > 1e3 * o_.time_limit || call_ms > budget_ms) {
          out_.status = FrontEndStatus::kTimeLimit;
          ended_ = true;
          break;
        }
      }
      Expand();
    }
    elapsed_ms_ += std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (goal_node_ >= 0) {
      out_.status = FrontEndStatus::kFound;
      ended_ = true;
      const auto t1 = Clock::now();
      Finish();
      elapsed_ms_ += std::chrono::duration<double, std::milli>(Clock::now() - t1).count();
    } else if (open_.empty()) {
      out_.status = FrontEndStatus::kNoPath;
      ended_ = true;
    } else if (!ended_) {
      out_.status = FrontEndStatus::kExpansionLimit;  // so far
    }
    out_.goal_region_position = pos_tol_;
    out_.goal_region_angle = ang_tol_;
    out_.wall_time_ms = elapsed_ms_;
    return !ended_;
  }

  const FrontEndResult& result() const { return out_; }
  bool ended() const { return ended_; }
  int max_expansions() const { return max_expansions_; }
  // A larger budget for a search that ran out of its own: the search goes
  // on as if it had had that budget from the start.
  void RaiseBudget(int max_expansions) {
    if (max_expansions <= max_expansions_) return;
    max_expansions_ = max_expansions;
    if (ended_ && out_.status == FrontEndStatus::kExpansionLimit && goal_node_ < 0 && !open_.empty()) {
      ended_ = false;
    }
  }

 private:
  // One A* expansion: the best open node's successors.
  void Expand() {
    const int id = open_.top().second;
    open_.pop();
    Cell& cell = cells_[Key(nodes_[id])];
    if (id != 0 && cell.closed) return;
    cell.closed = true;
    ++out_.nodes_expanded;
    const bool line_shot = out_.nodes_expanded > o_.shots_after &&
                           (out_.nodes_expanded - o_.shots_after - 1) % o_.shot_interval == 0;
    // A Dubins shot once per coarse cell of the car's pose (the shots of
    // neighbouring poses fail alike; the first of each is the one worth
    // its cost).
    bool dubins_shot = false;
    if (o_.goal_shots && (dubins_shots_ || reverse_dubins_shots_) &&
        static_cast<int>(dubins_tried_.size()) < o_.dubins_shot_cells &&
        (nodes_[id].x.head<2>() - goal_poses_[0].position).norm() <= o_.shot_radius * wb_ + 2.0 * train_length_) {
      const Eigen::VectorXd& x = nodes_[id].x;
      const double cell = o_.dubins_shot_cell * wb_;
      const uint64_t ix = CellIndex(x[StateIndex::kX] - p_.start[StateIndex::kX], cell);
      const uint64_t iy = CellIndex(x[StateIndex::kY] - p_.start[StateIndex::kY], cell);
      const uint64_t ih = CellIndex(x[StateIndex::Heading(0)], M_PI / 6);
      dubins_shot = dubins_tried_.insert(ix | (iy << 16) | (ih << 32)).second;
    }
    if (o_.goal_shots && (line_shot || dubins_shot) && Shot(id, line_shot, dubins_shot)) {
      return;
    }
    // (nodes_ grows below: the current node's fields are copied.)
    struct {
      const Eigen::VectorXd& x;
      double g;
      int level, direction;
    } current{current_x_ = nodes_[id].x, nodes_[id].g, nodes_[id].level, nodes_[id].direction};
    // Adds the successor reached by `segs` (ending in `end`); true when it
    // is in the goal region.
    auto consider = [&](int dir, int level, double steer_change, const FrontEndSegment* segs, int num_segs,
                        const Eigen::VectorXd& end) {
      Node next;
      next.x = end;
      next.parent = id;
      next.level = level;
      next.direction = dir;
      double length = 0;
      for (int k = 0; k < num_segs; ++k) length += segs[k].length;
      next.g = current.g + length * (dir < 0 ? o_.reverse_factor : 1.0) +
               (current.direction != 0 && current.direction != dir ? o_.cusp_cost * wb_ : 0.0) +
               steer_change * o_.steer_change_cost * wb_;
      Cell& c = cells_[Key(next)];
      if (c.closed || c.g <= next.g) return false;
      c.g = next.g;
      next.first_segment = static_cast<int>(segment_pool_.size());
      next.num_segments = num_segs;
      for (int k = 0; k < num_segs; ++k) segment_pool_.push_back(segs[k]);
      nodes_.push_back(std::move(next));
      ++out_.nodes_generated;
      const int nid = static_cast<int>(nodes_.size()) - 1;
      // (The poses once for the goal test and the heuristic.)
      veh_.BodyPoses(nodes_[nid].x, &poses_, nullptr);
      double gap_position, gap_angle;
      GoalGapOfPoses(&gap_position, &gap_angle);
      if (gap_position <= pos_tol_ && gap_angle <= ang_tol_) {
        goal_node_ = nid;
        return true;
      }
      open_.push({nodes_[nid].g + o_.heuristic_weight * HeuristicOfPoses(nodes_[nid].x), nid});
      return false;
    };
    const double level_step = levels_[1] - levels_[0];
    for (int dir : {1, -1}) {
      if (dir < 0 && stabilized_) {
        // Reversing with trailers: the stabilized primitives.
        for (int k = 0; k < o_.steer_levels && goal_node_ < 0; ++k) {
          for (double fraction : {1.0, 0.5, 0.25}) {
            if (DriveStabilized(current.x, references_[k], fraction * o_.primitive_length * wb_, &stabilized_segs_,
                                &end_)) {
              const double change = std::abs(end_[StateIndex::kSteer] - current.x[StateIndex::kSteer]) / level_step;
              consider(dir, o_.steer_levels + k, change, stabilized_segs_.data(),
                       static_cast<int>(stabilized_segs_.size()), end_);
              break;
            }
          }
        }
        continue;
      }
      for (int to = 0; to < o_.steer_levels; ++to) {
        if (current.level >= 0 && current.level < o_.steer_levels &&
            std::abs(to - current.level) > o_.max_level_change) {
          continue;
        }
        if ((current.level < 0 || current.level >= o_.steer_levels) &&
            std::abs(levels_[to] - current.x[StateIndex::kSteer]) > o_.max_level_change * level_step + 1e-12) {
          continue;
        }
        // Shortened primitives where the full one collides: tight slots
        // need small moves (halved down to a quarter, or, turning the
        // wheels at standstill, to standstill_shortest_fraction).
        for (double fraction = 1.0; fraction >= shortest_fraction_; fraction *= 0.5) {
          FrontEndSegment seg{dir, fraction * o_.primitive_length * wb_, current.x[StateIndex::kSteer], levels_[to]};
          if (Drive(current.x, seg, &end_)) {
            const double change = current.level >= 0 && current.level < o_.steer_levels
                                      ? std::abs(to - current.level)
                                      : std::abs(levels_[to] - current.x[StateIndex::kSteer]) / level_step;
            consider(dir, to, std::max(change, current.level < 0 ? 1.0 : 0.0), &seg, 1, end_);
            break;
          }
        }
        if (goal_node_ >= 0) break;
      }
      if (goal_node_ >= 0) break;
      // At a direction change near walls and obstacles, the wheels may
      // also turn at standstill to a level further than max_level_change
      // away, held over the primitive (FrontEndOptions::turn_at_standstill).
      // (After a stabilized reverse primitive, whose steering is the
      // cascade's, from its actual angle; the stabilized reverse primitives
      // themselves start where the steering is.)
      // (From the start too, which has no direction yet: a car parked with
      // its wheels at full lock in a slot too short to roll them back.)
      if (o_.turn_at_standstill && current.direction != dir && Nearness(current.x) > 0) {
        const double steer = current.x[StateIndex::kSteer];
        for (int to = 0; to < o_.steer_levels && goal_node_ < 0; ++to) {
          if (std::abs(levels_[to] - steer) <= o_.max_level_change * level_step + 1e-12) continue;
          stand_x_ = current.x;
          stand_x_[StateIndex::kSteer] = levels_[to];
          for (double fraction = 1.0; fraction >= shortest_fraction_; fraction *= 0.5) {
            const FrontEndSegment segs[2] = {{dir, 0.0, steer, levels_[to]},
                                             {dir, fraction * o_.primitive_length * wb_, levels_[to], levels_[to]}};
            if (Drive(stand_x_, segs[1], &end_)) {
              consider(dir, to, std::abs(levels_[to] - steer) / level_step, segs, 2, end_);
              break;
            }
          }
        }
      }
      if (goal_node_ >= 0) break;
    }
  }

  // A goal shot (the analytic expansion of Dolgov et al. 2010; closed-loop
  // as the primitives of Ljungqvist et al. 2019): from node `id`, within
  // shot_radius of the goal, the vehicle is driven by a controller that
  // steers it onto the goal's line, and the shot succeeds when it enters
  // the goal region with every sample valid. Reversing with trailers, the
  // last trailer's axle is steered onto its goal line by a look-ahead point
  // on the line, 1.5 of its hitch lengths nearer the goal than the axle's
  // projection (so that it converges onto the line rather than aims at a
  // point it may not reach straight): its heading error sets the
  // reference of its jackknife angle (reversing at a steady angle r, the
  // last trailer turns by -sin r / (L + M cos r) per distance), which the
  // stabilizing cascade holds (StabilizingSteer). Forward, the car's axle
  // is steered onto its goal line by pure pursuit of the same kind of
  // point, and the trailers follow. Each sub-step steers linearly, at most
  // at the primitives' steering rate: the shot is a path of the model like
  // any primitive. On success the goal node holds the shot's segments.
  bool Shot(int id, bool line_shot, bool dubins_shot) {
    const Eigen::VectorXd x0 = nodes_[id].x;
    veh_.BodyPoses(x0, &poses_, nullptr);
    // (poses_ is overwritten by every shot driven below)
    const Pose car = poses_[0];
    // The last trailer's axle as it moves in reverse (heading turned by pi).
    const Pose last_back{poses_[nb_ - 1].position, poses_[nb_ - 1].heading + M_PI};
    const double dist = (car.position - goal_poses_[0].position).norm();
    if (dist > o_.shot_radius * wb_ + (dubins_shot ? 2.0 * train_length_ : 0.0)) return false;
    // 0: reversing onto the last trailer's goal line; 1: forward onto the
    // car's goal line; 2: forward along a Dubins path to the car's goal line
    // a train's length before the goal; 3: reversing along a Dubins path of
    // the last trailer's axle to its goal line a train's length before the
    // goal.
    dubins_paths_.clear();
    rev_paths_.clear();
    const double lead = train_length_ + wb_;
    Pose pre = goal_poses_[0];
    pre.position -= lead * Eigen::Vector2d(std::cos(pre.heading), std::sin(pre.heading));
    Pose pre_back = goal_poses_[nb_ - 1];
    pre_back.position += lead * Eigen::Vector2d(std::cos(pre_back.heading), std::sin(pre_back.heading));
    pre_back.heading += M_PI;
    // Every word at each factor times the turning radius (forward 1.2 and
    // 1.6; reversing rev_factors_), shortest first for each (the shortest
    // often clips an obstacle its neighbour misses), but
    // those whose net turn ends a full turn (or more) from the goal's
    // heading: headings are continuous, and such a shot cannot end in the
    // goal region.
    auto words = [](const Pose& from, const Pose& to, double radius, std::vector<DubinsPath>* out,
                    const std::vector<double>& factors) {
      for (double factor : factors) {
        for (const DubinsPath& path : DubinsPaths(from, to, factor * radius)) {
          if (std::abs(DubinsPose(from, path, path.total()).heading - to.heading) < M_PI) out->push_back(path);
        }
      }
    };
    if (dubins_shot && dubins_shots_) words(car, pre, wb_ / std::tan(fwd_shot_steer_), &dubins_paths_, {1.2, 1.6});
    if (dubins_shot && reverse_dubins_shots_) {
      words(last_back, pre_back, rev_shot_radius_, &rev_paths_, rev_factors_);
    }
    const int num_forward = static_cast<int>(dubins_paths_.size());
    const int num_attempts = 2 + num_forward + static_cast<int>(rev_paths_.size());
    for (int attempt = 0; attempt < num_attempts; ++attempt) {
      const int mode = attempt < 2 ? attempt : (attempt < 2 + num_forward ? 2 : 3);
      const int dir = mode == 0 || mode == 3 ? -1 : 1;
      if (mode == 0 && !stabilized_) continue;  // reversing without trailers: the search's own primitives
      if (mode < 2 && (!line_shot || dist > o_.shot_radius * wb_)) continue;
      const int body = dir < 0 ? nb_ - 1 : 0;
      const Pose& goal = goal_poses_[body];
      const Eigen::Vector2d eg(std::cos(goal.heading), std::sin(goal.heading));
      double lookahead = 1.5 * wb_;
      if (dir < 0) {
        const TrailerParams& t = veh_.params().trailers.back();
        lookahead = 1.5 * (t.hitch_to_axle + t.hitch_offset);
      }
      double budget = 1.5 * dist + wb_;
      if (mode == 2) {
        if (!DubinsReference(car, dubins_paths_[attempt - 2], lead + pos_tol_ + 2.0 * wb_, lead, false)) continue;
        budget = ref_length_ - 1.5 * wb_;
      } else if (mode == 3) {
        if (!DubinsReference(last_back, rev_paths_[attempt - 2 - num_forward], lead + pos_tol_ + 2.0 * wb_, lead,
                             true)) {
          continue;
        }
        // (the car drives further than the last trailer's axle in a turn:
        // the trailers' axles are slower there)
        budget = 1.5 * ref_length_;
      }
      Eigen::VectorXd x = x0, next;
      shot_segs_.clear();
      double driven = 0;
      const int steps = Steps(budget);
      const double h = budget / steps;
      bool ok = false;
      double best_gap = std::numeric_limits<double>::infinity(), best_driven = 0;
      Eigen::VectorXd best_x;
      size_t best_count = 0;
      int near = 0;  // modes 2 and 3: the reference point nearest the axle (searched forward)
      // poses_ holds x's body poses at the top of every step (GoalGap below
      // places next's, which becomes x).
      veh_.BodyPoses(x, &poses_, nullptr);
      for (int i = 0; i < steps; ++i) {
        const Eigen::Vector2d p = poses_[body].position;
        // Along the line: reversing, the goal is behind the last trailer
        // (a > 0 ahead of it); forward, ahead of the car.
        const double a = dir < 0 ? (p - goal.position).dot(eg) : (goal.position - p).dot(eg);
        // (past the goal; a Dubins shot may pass the goal's line before
        // its path ends there)
        if (a < -pos_tol_ && (mode < 2 || near >= ref_goal_index_)) break;
        const double heading = poses_[body].heading;
        double steer;
        if (mode == 0) {
          const Eigen::Vector2d target = goal.position + (a - lookahead) * eg;
          const Eigen::Vector2d to = target - p;
          // The heading that moves the axle (backwards) toward the target.
          const double wanted = to.norm() > 1e-9 * wb_ ? std::atan2(-to.y(), -to.x()) : goal.heading;
          const double error = WrapAngle(wanted - heading);
          const double reference = std::clamp(-2.0 * error, references_.front(), references_.back());
          steer = StabilizingSteer(veh_, x, reference, levels_.back(), jk_caps_);
        } else if (mode == 3) {
          // The last trailer's axle follows the reference (ReversePathTracker).
          AdvanceNearest(p, &near);
          const double rate = tracker_->SteerRate(x, Pose{reference_[near], ref_heading_[near]}, ref_curvature_[near]);
          steer = x[StateIndex::kSteer] + rate * h;
        } else {
          Eigen::Vector2d target;
          if (mode == 1) {
            target = goal.position - (a - lookahead) * eg;
          } else {
            target = PursuitTarget(p, lookahead, &near);
          }
          const Eigen::Vector2d to = target - p;
          const double alpha = WrapAngle(std::atan2(to.y(), to.x()) - heading);
          const double ld = std::max(to.norm(), 0.25 * wb_);
          steer = std::atan(2.0 * wb_ * std::sin(alpha) / ld);
          if (mode == 2) steer = std::clamp(steer, -fwd_shot_steer_, fwd_shot_steer_);
        }
        const double now = x[StateIndex::kSteer];
        const double target_steer =
            std::clamp(std::clamp(steer, now - max_rate_ * h, now + max_rate_ * h), levels_.front(), levels_.back());
        const FrontEndSegment seg{dir, h, now, target_steer};
        if (!Drive(x, seg, &next)) break;
        // In the goal region the shot goes on while it gets closer (the
        // gap in units of the region's tolerances), and ends where it was
        // closest: the polish then has little left to close.
        double gap_position, gap_angle;
        GoalGap(next, &gap_position, &gap_angle);
        const double gap = std::max(gap_position / pos_tol_, gap_angle / ang_tol_);
        if (ok && gap >= best_gap) break;
        shot_segs_.push_back(seg);
        x = next;
        driven += h;
        if (gap <= 1.0) {
          ok = true;
          best_gap = gap;
          best_x = x;
          best_count = shot_segs_.size();
          best_driven = driven;
        }
      }
      if (!ok) continue;
      x = best_x;
      shot_segs_.resize(best_count);
      driven = best_driven;
      Node goal_node;
      goal_node.x = x;
      goal_node.parent = id;
      goal_node.level = -1;
      goal_node.direction = dir;
      goal_node.g = nodes_[id].g + driven;
      goal_node.first_segment = static_cast<int>(segment_pool_.size());
      goal_node.num_segments = static_cast<int>(shot_segs_.size());
      segment_pool_.insert(segment_pool_.end(), shot_segs_.begin(), shot_segs_.end());
      nodes_.push_back(std::move(goal_node));
      goal_node_ = static_cast<int>(nodes_.size()) - 1;
      ++out_.shots_succeeded;
      out_.dubins_shot = mode >= 2;
      out_.reverse_dubins_shot = mode == 3;
      return true;
    }
    ++out_.shots_failed;
    return false;
  }

  // A Dubins shot's reference: `path` from `from`, then a straight of
  // `extend` along the goal's line, sampled every ref_spacing_ (0.05-0.15
  // wheelbases) into reference_; ref_length_ is its length and
  // ref_goal_index_ the sample where `path` ends. False, as soon as it is
  // known, where a cheap filter rejects it before anything is driven: a
  // vehicle exactly on the reference would collide. Up to the goal (`lead`,
  // a train's length plus a wheelbase, after `path` ends, and the goal
  // region's radius), the car's centre must keep half the car's width from
  // every obstacle and stay inside the room, and on the last wheelbase
  // before the goal the trailers straight behind the car half theirs (a
  // body's rectangle holds the disc of half its width about its centre;
  // the distances are the field's upper bounds), less a tenth of a
  // wheelbase for the tracking, which cuts corners.
  // Reversing (`reverse`), `from` and `path` are the last trailer's axle
  // moving backwards (headings turned by pi): its centre is checked along
  // the path, and on the last wheelbase before the goal the bodies
  // straight ahead of it.
  bool DubinsReference(const Pose& from, const DubinsPath& path, double extend, double lead, bool reverse) {
    const double total = path.total();
    const int n = std::max(1, static_cast<int>(std::lround(total / (0.1 * wb_))));
    ref_spacing_ = std::max(total / n, 0.05 * wb_);
    ref_length_ = total + extend;
    reference_.clear();
    ref_heading_.clear();
    ref_curvature_.clear();
    const double slack = 0.1 * wb_;
    auto clear = [&](const Eigen::Vector2d& c, int body) {
      return (!p_.room || grid_.Inside(c)) && grid_.ClearanceAbove(c) >= 0.5 * fp_[body].width - slack;
    };
    // The body that follows the path, and its axis against the motion's.
    const int body = reverse ? nb_ - 1 : 0;
    const double sign = reverse ? -1.0 : 1.0;
    for (int k = 0; k <= n; ++k) {
      const Pose q = DubinsPose(from, path, k * ref_spacing_);
      if (!clear(q.position + sign * offset_[body] * Axis(q.heading), body)) return false;
      reference_.push_back(q.position);
      if (reverse) {
        // The body's heading is the motion's turned by pi, and its
        // curvature along the body's heading the motion's negated.
        ref_heading_.push_back(q.heading - M_PI);
        ref_curvature_.push_back(-DubinsTurnAt(path, k * ref_spacing_) / path.radius);
      }
    }
    ref_goal_index_ = n;
    const Pose end = DubinsPose(from, path, total);
    const Eigen::Vector2d e = Axis(end.heading);
    const Eigen::Vector2d axis = sign * e;  // the bodies' axis on the goal's line
    const int m = static_cast<int>(std::ceil(extend / ref_spacing_));
    for (int k = 1; k <= m; ++k) {
      const double along = k * ref_spacing_;
      const Eigen::Vector2d q = end.position + along * e;
      reference_.push_back(q);
      if (reverse) {
        ref_heading_.push_back(end.heading - M_PI);
        ref_curvature_.push_back(0.0);
      }
      if (along > lead + pos_tol_) continue;  // past the goal: driven only while it gets closer
      if (!clear(q + offset_[body] * axis, body)) return false;
      if (along < train_length_) continue;
      Eigen::Vector2d axle = q;
      if (!reverse) {
        for (int b = 1; b < nb_; ++b) {
          const TrailerParams& t = veh_.params().trailers[b - 1];
          axle -= (t.hitch_offset + t.hitch_to_axle) * axis;
          if (!clear(axle + offset_[b] * axis, b)) return false;
        }
      } else {
        for (int b = nb_ - 1; b >= 1; --b) {
          const TrailerParams& t = veh_.params().trailers[b - 1];
          axle += (t.hitch_offset + t.hitch_to_axle) * axis;
          if (!clear(axle + offset_[b - 1] * axis, b - 1)) return false;
        }
      }
    }
    return true;
  }

  // The reference sample nearest an axle at p, searched forward from
  // *near (at most 40 samples on) and kept there.
  void AdvanceNearest(const Eigen::Vector2d& p, int* near) const {
    const int last = static_cast<int>(reference_.size()) - 1;
    const int window = std::min(last, *near + 40);
    for (int k = *near + 1; k <= window; ++k) {
      if ((reference_[k] - p).squaredNorm() < (reference_[*near] - p).squaredNorm()) *near = k;
    }
  }

  // Pure pursuit's target on reference_ for an axle at p: the sample
  // `lookahead` past the nearest one (AdvanceNearest).
  Eigen::Vector2d PursuitTarget(const Eigen::Vector2d& p, double lookahead, int* near) const {
    AdvanceNearest(p, near);
    const int last = static_cast<int>(reference_.size()) - 1;
    return reference_[std::min(last, *near + static_cast<int>(std::lround(lookahead / ref_spacing_)))];
  }

  // The path of a search that found one: the chain of primitives to the
  // goal node, the steering segment, and the states.
  void Finish() {
    std::vector<int> chain;
    for (int id = goal_node_; id > 0; id = nodes_[id].parent) chain.push_back(id);
    std::reverse(chain.begin(), chain.end());
    for (int id : chain) {
      const Node& n = nodes_[id];
      out_.segments.insert(out_.segments.end(), segment_pool_.begin() + n.first_segment,
                           segment_pool_.begin() + n.first_segment + n.num_segments);
    }
    if (o_.steer_to_goal && !out_.segments.empty()) AppendSteerToGoal(nodes_[goal_node_].x, &out_.segments);
    // The state after every segment, driven as the search drove it (the
    // same RK4 steps: the same numbers).
    out_.states.resize(veh_.state_dim(), static_cast<int>(out_.segments.size()) + 1);
    out_.states.col(0) = p_.start;
    for (size_t i = 0; i < out_.segments.size(); ++i) {
      out_.states.col(static_cast<int>(i) + 1) =
          DriveSegment(veh_, out_.states.col(static_cast<int>(i)), out_.segments[i], Steps(out_.segments[i].length));
    }
    const Eigen::VectorXd end = out_.states.rightCols(1);
    GoalGap(end, &out_.goal_gap_position, &out_.goal_gap_angle);
  }

 private:
  // The goal region holds the axles' positions and headings, not the
  // steering: the last primitive may end steered hard (a level of the
  // grid) where the goal's steering is another. The polish would then turn
  // the wheel back at the very end of the path, where the speed is small
  // and a truncated series moves little without wiggling. So a short last
  // segment in the last direction steers to the goal's angle linearly,
  // when it is clear and still ends in the goal region (the longest of
  // 0.3, 0.15 and 0.075 wheelbases that does), no steeper than the
  // search's steepest primitive (max_level_change levels over a quarter
  // primitive) and within the tightened steering limit like every
  // primitive. A gap of at most tighten_angle is left to the polish.
  void AppendSteerToGoal(const Eigen::VectorXd& end, std::vector<FrontEndSegment>* segs) {
    const double goal_steer = p_.goal[StateIndex::kSteer];
    const double steer = end[StateIndex::kSteer];
    if (std::abs(goal_steer - steer) <= o_.tighten_angle || std::abs(goal_steer) > levels_.back()) return;
    Eigen::VectorXd next;
    for (double length : {0.3, 0.15, 0.075}) {
      if (std::abs(goal_steer - steer) > 4 * max_rate_ * length * wb_ * (1 + 1e-12)) break;
      const FrontEndSegment seg{segs->back().direction, length * wb_, steer, goal_steer};
      if (Drive(end, seg, &next) && InGoal(next)) {
        segs->push_back(seg);
        return;
      }
    }
  }

  // Drives a primitive, checking every sample; false when it violates.
  // RK4 steps of twice the sample spacing; the state half-way (x + h/2 k1,
  // second order) is checked too, so samples are sample_spacing apart.
  int Steps(double length) const {
    return std::max(1, static_cast<int>(std::ceil(length / (2 * o_.sample_spacing * wb_))));
  }

  // A stabilized reverse primitive of `length`: sub-steps of at most twice
  // the sample spacing, each with the steering moving linearly toward the
  // cascade's command (at most the open-loop primitives' steering rate).
  bool DriveStabilized(const Eigen::VectorXd& x0, double reference, double length,
                       std::vector<FrontEndSegment>* segs, Eigen::VectorXd* end) {
    const int steps = Steps(length);
    const double h = length / steps;
    Eigen::VectorXd& x = stab_x_;
    x = x0;
    segs->clear();
    for (int i = 0; i < steps; ++i) {
      const double steer = x[StateIndex::kSteer];
      const double cmd = StabilizingSteer(veh_, x, reference, levels_.back(), jk_caps_);
      const double target = std::clamp(cmd, steer - max_rate_ * h, steer + max_rate_ * h);
      const FrontEndSegment seg{-1, h, steer, std::clamp(target, levels_.front(), levels_.back())};
      if (!Drive(x, seg, &stab_next_)) return false;
      segs->push_back(seg);
      x = stab_next_;
    }
    *end = x;
    return true;
  }

  // RK4 along `seg` in sub-steps of at most twice the sample spacing, every
  // half step tested (Valid). The heading cosines and sines are evaluated
  // at x0 and turned from each sub-step's start to its three other stages
  // and its end (HeadingCosSin::Turn: over a primitive's at most four
  // sub-steps they stay within a few units in the last place of the
  // headings'; the stabilized primitives and the goal shots drive each
  // sub-step as a segment of its own); the two midpoints share the
  // steering's tangent (the steering is the same at both).
  bool Drive(const Eigen::VectorXd& x0, const FrontEndSegment& seg, Eigen::VectorXd* end) {
    const int steps = Steps(seg.length);
    const double h = seg.length / steps;
    const double rate = (seg.steer_end - seg.steer_start) / seg.length;
    auto deriv = [&](const HeadingCosSin& t, double tan_steer, Eigen::VectorXd* k) {
      veh_.DriveColumn(t.cos.data(), t.sin.data(), tan_steer, &f1_);
      *k = seg.direction * f1_;
      (*k)[StateIndex::kSteer] = rate;
    };
    x_ = x0;
    trig_.Set(x_, nb_);
    for (int i = 0; i < steps; ++i) {
      deriv(trig_, std::tan(x_[StateIndex::kSteer]), &k1_);
      xs_ = x_ + 0.5 * h * k1_;
      trig_mid_.Turn(trig_, x_, xs_, nb_);
      if (!Valid(xs_, trig_mid_)) return false;
      const double tan_mid = std::tan(xs_[StateIndex::kSteer]);
      deriv(trig_mid_, tan_mid, &k2_);
      xs_ = x_ + 0.5 * h * k2_;  // (its steering is the first midpoint's)
      trig_mid_.Turn(trig_, x_, xs_, nb_);
      deriv(trig_mid_, tan_mid, &k3_);
      xs_ = x_ + h * k3_;
      trig_mid_.Turn(trig_, x_, xs_, nb_);
      deriv(trig_mid_, std::tan(xs_[StateIndex::kSteer]), &k4_);
      xs_ = x_ + (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
      if (i + 1 == steps) xs_[StateIndex::kSteer] = seg.steer_end;
      trig_mid_.Turn(trig_, x_, xs_, nb_);
      x_.swap(xs_);
      std::swap(trig_, trig_mid_);
      if (!Valid(x_, trig_)) return false;
    }
    *end = x_;
    return true;
  }

  bool Valid(const Eigen::VectorXd& x) {
    trig_valid_.Set(x, nb_);
    return Valid(x, trig_valid_);
  }

  // `t`: x's heading cosines and sines.
  bool Valid(const Eigen::VectorXd& x, const HeadingCosSin& t) {
    for (int b = 1; b < nb_; ++b) {
      if (std::abs(Vehicle::Jackknife(x, b)) > jk_limit_[b - 1]) return false;
    }
    // The bodies' poses as Vehicle::BodyPoses places them (the same
    // expressions): this test runs at every sample of every primitive.
    Pose pose;
    pose.position = x.head<2>();
    Eigen::Vector2d axis(t.cos[0], t.sin[0]);
    for (int b = 0; b < nb_; ++b) {
      if (b > 0) {
        const TrailerParams& tr = veh_.params().trailers[b - 1];
        const Eigen::Vector2d front_axis = axis;
        axis = Eigen::Vector2d(t.cos[b], t.sin[b]);
        pose.position = pose.position - tr.hitch_offset * front_axis - tr.hitch_to_axle * axis;
      }
      pose.heading = x[StateIndex::Heading(b)];
      const Eigen::Vector2d c = pose.position + offset_[b] * axis;
      if (p_.room && !grid_.Inside(c)) return false;
      if (grid_.Clearance(c) >= radius_[b] + margin_) continue;  // clear by the field
      if (p_.room && FootprintOutside(pose, axis, fp_[b], *p_.room, nullptr) > -margin_) return false;
      const double reach = radius_[b] + margin_;
      for (size_t k = 0; k < pieces_.size(); ++k) {
        const auto& [lo, hi] = boxes_[k];
        if (c.x() + reach < lo.x() || c.x() - reach > hi.x() || c.y() + reach < lo.y() ||
            c.y() - reach > hi.y()) {
          continue;
        }
        if (FootprintGap(pose, axis, fp_[b], *pieces_[k], nullptr) < margin_) return false;
      }
    }
    return true;
  }

  double ExactClearance(const Eigen::VectorXd& x) {
    veh_.BodyPoses(x, &poses_, nullptr);
    double c = std::numeric_limits<double>::infinity();
    for (int b = 0; b < nb_; ++b) {
      if (p_.room) c = std::min(c, -FootprintOutside(poses_[b], fp_[b], *p_.room, nullptr));
      for (const ConvexPolygon* piece : pieces_) c = std::min(c, FootprintGap(poses_[b], fp_[b], *piece, nullptr));
    }
    return c;
  }

  double Heuristic(const Eigen::VectorXd& x) {
    veh_.BodyPoses(x, &poses_, nullptr);
    return HeuristicOfPoses(x);
  }

  // Heuristic with poses_ holding x's body poses already.
  double HeuristicOfPoses(const Eigen::VectorXd& x) {
    double h = 0;
    for (int b = 0; b < nb_; ++b) {
      h = std::max(h, maps_[b][grid_.CellOf(poses_[b].position)]);
    }
    // Headings are continuous (a goal of 270 degrees from 0 is three
    // quarters of a turn counter-clockwise, not a quarter clockwise): the
    // turn still to make is the plain difference, not the wrapped one.
    const double turn = std::abs(x[StateIndex::Heading(0)] - p_.goal[StateIndex::Heading(0)]);
    h = std::max(h, pose_h_(x[StateIndex::kX], x[StateIndex::kY], x[StateIndex::Heading(0)]));
    h = std::max(h, r_min_ * turn);
    // A trailer's heading turns by at most about its heading error per
    // hitch-to-axle length driven (d theta_i / ds = sin(beta_i) / L_i plus
    // the hitch offset's term): aligning a trailer takes distance.
    for (int t = 1; t < nb_ && o_.trailer_heading_weight > 0; ++t) {
      const double error = std::abs(x[StateIndex::Heading(t)] - p_.goal[StateIndex::Heading(t)]);
      h = std::max(h, o_.trailer_heading_weight * veh_.params().trailers[t - 1].hitch_to_axle * error);
    }
    return h;
  }

  void GoalGap(const Eigen::VectorXd& x, double* position, double* angle) {
    veh_.BodyPoses(x, &poses_, nullptr);
    GoalGapOfPoses(position, angle);
  }

  // GoalGap with poses_ holding the state's body poses already.
  void GoalGapOfPoses(double* position, double* angle) const {
    *position = 0;
    *angle = 0;
    for (int b = 0; b < nb_; ++b) {
      *position = std::max(*position, (poses_[b].position - goal_poses_[b].position).norm());
      // (continuous headings: a path that turned the other way round ends a
      // full turn away from the goal, not at it)
      *angle = std::max(*angle, std::abs(poses_[b].heading - goal_poses_[b].heading));
    }
  }

  bool InGoal(const Eigen::VectorXd& x) {
    double pos, ang;
    GoalGap(x, &pos, &ang);
    return pos <= pos_tol_ && ang <= ang_tol_;
  }

  // Near walls and obstacles the closed set is finer (cells 0.5x and 0.2x,
  // headings 2x and 6x): squeezing out of a slot takes moves far smaller than the open-space
  // cell, which a uniform grid would merge into one cell and prune.
  // 0 in the open, 1 near a wall or obstacle, 2 where the car's bounding
  // circle touches one (the car may still be clear: it is not a circle).
  int Tightness(const Eigen::VectorXd& x) const {
    if (!o_.fine_near_obstacles) return 0;
    return Nearness(x);
  }

  // Tightness whether or not the closed set is finer there.
  int Nearness(const Eigen::VectorXd& x) const {
    const Eigen::Vector2d axis(std::cos(x[StateIndex::Heading(0)]), std::sin(x[StateIndex::Heading(0)]));
    const Eigen::Vector2d c = x.head<2>() + offset_[0] * axis;
    const double slack = grid_.Clearance(c) - radius_[0] - margin_;
    return slack < 0 ? 2 : (slack < 0.3 * wb_ ? 1 : 0);
  }

  // The 16-bit cell of `value` on a grid of `cell`, offset so that small
  // negative values stay distinct.
  static uint64_t CellIndex(double value, double cell) {
    return static_cast<uint64_t>(std::floor(value / cell) + 32768) & 0xFFFF;
  }

  uint64_t Key(const Node& n) const {
    const Eigen::VectorXd& x = n.x;
    const int tight = Tightness(x);
    static constexpr double kCellFactor[3] = {1.0, 0.5, 0.2};
    static constexpr int kHeadingFactor[3] = {1, 2, 6};
    const double cell = o_.cell_size * wb_ * kCellFactor[tight];
    const int bins = heading_bins_ * kHeadingFactor[tight];
    const uint64_t ix = CellIndex(x[StateIndex::kX] - p_.start[StateIndex::kX], cell);
    const uint64_t iy = CellIndex(x[StateIndex::kY] - p_.start[StateIndex::kY], cell);
    const double wrapped = WrapAngle(x[StateIndex::Heading(0)]);
    const double th = wrapped + M_PI;
    const uint64_t ih = static_cast<uint64_t>(std::floor(th / (2 * M_PI) * bins)) % bins;
    // Each field mixed in by a bijective step (odd multiply, xor-shift):
    // unlike packing into bit fields, nothing overflows with three
    // trailers; distinct cells collide with probability ~ n^2 / 2^64.
    uint64_t key = 0;
    auto mix = [&key](uint64_t v) {
      key = (key ^ v) * 0x9E3779B97F4A7C15ULL;
      key ^= key >> 29;
    };
    mix(ix | (iy << 16) | (ih << 32));
    // The car heading's number of full turns (its winding, which steps at
    // +-pi like the heading cell): a pose reached a full turn further is
    // another state of the continuous-heading problem (its goal is a full
    // turn away), not a duplicate to prune.
    mix(static_cast<uint64_t>(std::lround((x[StateIndex::Heading(0)] - wrapped) / (2 * M_PI)) + 1024));
    mix(static_cast<uint64_t>(tight));
    // In the open the steering level and direction stay out of the key
    // (as in Dolgov et al.): otherwise every basin of the heuristic is
    // filled fifteen times over. Near obstacles they are in it.
    if (tight > 0) {
      mix(static_cast<uint64_t>(n.level + 1));
      mix(static_cast<uint64_t>(n.direction + 1));
    }
    const double jk_bin = o_.jackknife_bin * (tight > 0 ? 1.0 : 2.0);
    for (int t = 1; t < nb_; ++t) {
      mix(static_cast<uint64_t>(std::floor((Vehicle::Jackknife(x, t) + M_PI) / jk_bin)));
    }
    return key;
  }

  const PlanProblem& p_;
  const FrontEndOptions& o_;
  const Vehicle& veh_;
  double wb_;
  const Grid& grid_;
  int nb_ = 1;
  int heading_bins_ = 72;
  double pos_tol_ = 0, ang_tol_ = 0;
  double margin_ = 0;
  double r_min_ = 1;
  double fwd_shot_steer_ = 1, train_length_ = 0;
  std::vector<Eigen::Vector2d> reference_;
  double ref_spacing_ = 1, ref_length_ = 0;
  int ref_goal_index_ = 0;
  bool dubins_shots_ = false, reverse_dubins_shots_ = false;
  static constexpr std::array<double, 5> kReverseFactors{1.2, 1.6, 2.0, 2.8, 4.0};
  double rev_shot_radius_ = 1;
  std::vector<double> rev_factors_;
  std::optional<ReversePathTracker> tracker_;
  // Reversing, the reference's body heading and curvature at each sample.
  std::vector<double> ref_heading_, ref_curvature_;
  std::vector<DubinsPath> dubins_paths_, rev_paths_;
  std::unordered_set<uint64_t> dubins_tried_;
  bool stabilized_ = false;
  double shortest_fraction_ = 0.25;  // of primitive_length (FrontEndOptions::standstill_shortest_fraction)
  std::vector<double> references_, jk_caps_;
  double max_rate_ = 1;
  std::vector<double> levels_, jk_limit_;
  std::vector<Footprint> fp_;
  std::vector<double> half_len_, offset_, radius_;
  std::vector<const ConvexPolygon*> pieces_;
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> boxes_;
  std::vector<Pose> poses_, goal_poses_;
  const std::vector<std::vector<double>>& maps_;
  const PoseHeuristic& pose_h_;
  std::vector<Node> nodes_;
  Eigen::VectorXd x_, xs_, f1_, k1_, k2_, k3_, k4_;
  HeadingCosSin trig_, trig_mid_, trig_valid_;
  // The A* state, kept between slices.
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open_;
  CellTable cells_;
  std::vector<FrontEndSegment> segment_pool_;
  // Scratch of an expansion.
  Eigen::VectorXd current_x_, end_, stab_x_, stab_next_, stand_x_;
  std::vector<FrontEndSegment> stabilized_segs_, shot_segs_;
  FrontEndResult out_;
  int goal_node_ = -1;
  int max_expansions_ = 0;
  bool started_ = false, ended_ = false;
  double elapsed_ms_ = 0;
};

}  // namespace

// A problem and the maps of its searches, by the tighten angle they were
// built for.
struct FrontEndContext::Impl {
  explicit Impl(const PlanProblem& p) : problem(p) {}
  const SearchMaps& Maps(double tighten_angle) {
    for (const auto& [angle, maps] : built) {
      if (angle == tighten_angle) return *maps;
    }
    built.emplace_back(tighten_angle, std::make_unique<SearchMaps>(problem, tighten_angle));
    return *built.back().second;
  }
  PlanProblem problem;
  std::vector<std::pair<double, std::unique_ptr<SearchMaps>>> built;
};

FrontEndContext::FrontEndContext(const PlanProblem& problem) {
  const int n = problem.vehicle.state_dim();
  Require(problem.start.size() == n && problem.start.allFinite(), "front end: start must be a finite state");
  Require(problem.goal.size() == n && problem.goal.allFinite(), "front end: goal must be a finite state");
  impl_ = std::make_shared<Impl>(problem);
}

const PlanProblem& FrontEndContext::problem() const { return impl_->problem; }

int FrontEndContext::maps_built() const { return static_cast<int>(impl_->built.size()); }

// The search with its own copy of the options and a share of the context
// (Search keeps references into both).
struct FrontEndSearch::Impl {
  Impl(std::shared_ptr<FrontEndContext::Impl> c, const FrontEndOptions& o)
      : context(std::move(c)), options(o), search(context->problem, options, context->Maps(o.tighten_angle)) {}
  std::shared_ptr<FrontEndContext::Impl> context;
  FrontEndOptions options;
  Search search;
};

FrontEndSearch::FrontEndSearch(const PlanProblem& problem, const FrontEndOptions& options)
    : FrontEndSearch(FrontEndContext(problem), options) {}

FrontEndSearch::FrontEndSearch(const FrontEndContext& context, const FrontEndOptions& options) {
  options.Validate();
  impl_ = std::make_unique<Impl>(context.impl_, options);
}

FrontEndSearch::~FrontEndSearch() = default;
FrontEndSearch::FrontEndSearch(FrontEndSearch&&) noexcept = default;
FrontEndSearch& FrontEndSearch::operator=(FrontEndSearch&&) noexcept = default;

bool FrontEndSearch::Continue(int expansions, double seconds) {
  Require(expansions >= 0, "FrontEndSearch::Continue: expansions must be >= 0");
  Require(seconds >= 0, "FrontEndSearch::Continue: seconds must be >= 0");
  return impl_->search.Continue(expansions, seconds);
}

bool FrontEndSearch::ended() const { return impl_->search.ended(); }

const FrontEndResult& FrontEndSearch::result() const { return impl_->search.result(); }

const FrontEndOptions& FrontEndSearch::options() const { return impl_->options; }

int FrontEndSearch::max_expansions() const { return impl_->search.max_expansions(); }

void FrontEndSearch::RaiseBudget(int max_expansions) {
  Require(max_expansions >= 1, "FrontEndSearch::RaiseBudget: max_expansions must be >= 1");
  impl_->search.RaiseBudget(max_expansions);
}

FrontEndResult SearchPath(const PlanProblem& problem, const FrontEndOptions& options) {
  FrontEndSearch search(problem, options);
  search.Continue(options.max_expansions, std::numeric_limits<double>::infinity());
  return search.result();
}

namespace {

// Runs of one direction: [first, last) segment indices, length, s share.
// A segment of length 0 (the wheels turned at standstill) is a run of its
// own, direction 0, whose share of s is that of a drive of
// kStandstillLength per radian the wheels turn (plus the floor share).
struct Run {
  int first = 0, last = 0;
  int direction = 1;  // 0: the wheels turned at standstill
  double length = 0;  // distance driven; for direction 0, the share's equivalent
  double s0 = 0, ds = 0;
};

// Segment-length units (wheelbases in the planner) per radian of steering
// turned at standstill, for its share of s: at the CATmobile's 30 deg/s
// and 6 in/s, a radian of steering takes as long as 0.43 wheelbases of
// driving.
constexpr double kStandstillLength = 0.5;

bool Standing(const FrontEndSegment& seg) { return seg.length == 0; }

std::vector<Run> Runs(const std::vector<FrontEndSegment>& segs) {
  std::vector<Run> runs;
  for (int i = 0; i < static_cast<int>(segs.size()); ++i) {
    if (Standing(segs[i])) {
      runs.push_back({i, i + 1, 0, kStandstillLength * std::abs(segs[i].steer_end - segs[i].steer_start), 0.0, 0.0});
      continue;
    }
    if (runs.empty() || runs.back().direction != segs[i].direction) {
      runs.push_back({i, i, segs[i].direction, 0.0, 0.0, 0.0});
    }
    runs.back().last = i + 1;
    runs.back().length += segs[i].length;
  }
  double total = 0;
  for (const Run& r : runs) total += r.length;
  // Every run gets at least a little of s, so that short reversals are
  // still resolved by the series.
  const double floor_share = runs.empty() ? 0.0 : 0.15 * total / runs.size();
  double sum = 0;
  for (const Run& r : runs) sum += r.length + floor_share;
  double s = 0;
  for (Run& r : runs) {
    r.s0 = s;
    r.ds = sum > 0 ? (r.length + floor_share) / sum : 1.0 / runs.size();
    s += r.ds;
  }
  return runs;
}

// The run s falls in, and the fraction of it done: sigma - sin(2 pi
// sigma) / (2 pi) of sigma = (s - s0) / ds, so that every run starts and
// ends at rest.
int RunAt(const std::vector<Run>& runs, double s, double* sigma, double* done) {
  int r = 0;
  while (r + 1 < static_cast<int>(runs.size()) && s >= runs[r + 1].s0) ++r;
  *sigma = std::clamp((s - runs[r].s0) / runs[r].ds, 0.0, 1.0);
  *done = *sigma - std::sin(2 * M_PI * *sigma) / (2 * M_PI);
  return r;
}

// The segment of a drive's run that `dist` into the run falls in, and the
// run's distance before it (*acc).
int SegmentOfRun(const std::vector<FrontEndSegment>& segs, const Run& run, double dist, double* acc) {
  *acc = 0;
  int k = run.first;
  while (k + 1 < run.last && dist > *acc + segs[k].length) {
    *acc += segs[k].length;
    ++k;
  }
  return k;
}

}  // namespace

Eigen::Vector2d SegmentInputs(const std::vector<FrontEndSegment>& segs, double s) {
  const std::vector<Run> runs = Runs(segs);
  if (runs.empty()) return Eigen::Vector2d::Zero();
  double sigma, done;
  const Run& run = runs[RunAt(runs, s, &sigma, &done)];
  const double rise = 1 - std::cos(2 * M_PI * sigma);  // d done / ds = rise / ds
  if (run.direction == 0) {
    const FrontEndSegment& seg = segs[run.first];
    return Eigen::Vector2d(0.0, (seg.steer_end - seg.steer_start) * rise / run.ds);
  }
  double acc;
  const int k = SegmentOfRun(segs, run, run.length * done, &acc);
  const double speed = run.length * rise / run.ds;  // d dist / ds
  const double steer_per_dist = (segs[k].steer_end - segs[k].steer_start) / segs[k].length;
  return Eigen::Vector2d(run.direction * speed, steer_per_dist * speed);
}

double SegmentTravel(const std::vector<FrontEndSegment>& segs, double s) {
  const std::vector<Run> runs = Runs(segs);
  if (runs.empty()) return 0.0;
  double sigma, done;
  const int r = RunAt(runs, s, &sigma, &done);
  double before = 0;
  for (int i = 0; i < r; ++i) before += runs[i].direction == 0 ? 0.0 : runs[i].length;
  return runs[r].direction == 0 ? before : before + runs[r].length * done;
}

SegmentPoint SegmentAt(const std::vector<FrontEndSegment>& segs, double s) {
  const std::vector<Run> runs = Runs(segs);
  Require(!runs.empty(), "SegmentAt: the path has no segments");
  double sigma, done;
  const Run& run = runs[RunAt(runs, s, &sigma, &done)];
  if (run.direction == 0) return {run.first, done};
  const double dist = run.length * done;
  double acc;
  const int k = SegmentOfRun(segs, run, dist, &acc);
  return {k, std::clamp(dist - acc, 0.0, segs[k].length)};
}

Eigen::VectorXd FitCoefficients(const std::vector<FrontEndSegment>& segs, int num_terms, InputBasis kind) {
  FourierBasis basis(num_terms, kind);
  Require(!segs.empty(), "FitCoefficients: the path has no segments");
  for (const FrontEndSegment& sg : segs) {
    Require(sg.length >= 0 && std::isfinite(sg.length) && (sg.direction == 1 || sg.direction == -1) &&
                std::isfinite(sg.steer_start) && std::isfinite(sg.steer_end),
            "FitCoefficients: every segment needs a finite length >= 0 (0: the wheels turned at standstill), "
            "finite steering angles and a direction of +1 or -1");
  }
  return basis.Project([&](double s) { return SegmentInputs(segs, s); });
}

}  // namespace cartrailer
