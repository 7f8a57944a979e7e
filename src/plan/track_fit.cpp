#include "cartrailer/plan/track_fit.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <string>

#include "cartrailer/model/error.h"
#include "cartrailer/plan/fourier_basis.h"
#include "cartrailer/plan/path_integrator.h"

namespace cartrailer {
namespace {

using Clock = std::chrono::steady_clock;

// RK4 sub-steps of at most this length: far below the rough path's features.
constexpr double kMaxSubstep = 0.01;
// An iteration that lowers the cost by less than this share ends the fit.
constexpr double kStall = 0.01;

// Drives `length` of segment `seg` from `x`, whose steering is the
// segment's at `offset` into it.
Eigen::VectorXd DrivePart(const Vehicle& vehicle, const Eigen::VectorXd& x, const FrontEndSegment& seg,
                          double offset, double length) {
  if (length <= 0) return x;
  if (seg.length == 0) {  // (a turn at standstill: `offset` and `length` are fractions of its turn)
    Eigen::VectorXd y = x;
    y[StateIndex::kSteer] = offset + length >= 1 ? seg.steer_end
                                                 : seg.steer_start + (seg.steer_end - seg.steer_start) * (offset + length);
    return y;
  }
  const double rate = (seg.steer_end - seg.steer_start) / seg.length;
  FrontEndSegment part = seg;
  part.length = length;
  part.steer_start = seg.steer_start + rate * offset;
  part.steer_end = seg.steer_start + rate * (offset + length);
  const int substeps = std::max(1, static_cast<int>(std::ceil(length / kMaxSubstep)));
  return DriveSegment(vehicle, x, part, substeps);
}

std::string Num(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

void TrackFitOptions::Validate() const {
  Require(max_iterations >= 0, "track_fit.max_iterations = " + std::to_string(max_iterations) +
                                   " must be >= 0 (0 keeps the input fit)");
  Require(std::isfinite(tolerance) && tolerance > 0,
          "track_fit.tolerance = " + Num(tolerance) + " must be a finite number > 0 (wheelbases); try 0.01");
  Require(stride >= 1, "track_fit.stride = " + std::to_string(stride) + " must be >= 1");
  Require(std::isfinite(regularization) && regularization >= 0,
          "track_fit.regularization = " + Num(regularization) + " must be a finite number >= 0; try 1e-6");
}

Eigen::MatrixXd SegmentStates(const Vehicle& vehicle, const Eigen::VectorXd& start,
                              const std::vector<FrontEndSegment>& segments, int num_steps) {
  Require(start.size() == vehicle.state_dim() && start.allFinite(),
          "SegmentStates: start must be a finite state of size " + std::to_string(vehicle.state_dim()));
  Require(num_steps >= 1, "SegmentStates: num_steps = " + std::to_string(num_steps) + " must be >= 1");
  Require(!segments.empty(), "SegmentStates: the path has no segments");
  for (size_t i = 0; i < segments.size(); ++i) {
    const FrontEndSegment& sg = segments[i];
    Require(sg.length >= 0 && std::isfinite(sg.length) && (sg.direction == 1 || sg.direction == -1) &&
                std::isfinite(sg.steer_start) && std::isfinite(sg.steer_end),
            "SegmentStates: segment " + std::to_string(i) +
                " needs a finite length >= 0 (0: a turn at standstill), finite steering angles and a direction "
                "of +1 or -1");
  }
  Eigen::MatrixXd states(vehicle.state_dim(), num_steps + 1);
  // The nodes' places along the segments are nondecreasing in s: one pass
  // through the segments, driving from node to node. A drive's progress is
  // the travel into it; a turn at standstill's (length 0) the fraction of
  // its turn, and it is passed once a node lies beyond it.
  Eigen::VectorXd x = start;
  size_t i = 0;
  double into = 0;       // progress into segment i where x is
  double seg_start = 0;  // travel at the start of segment i
  states.col(0) = x;
  for (int k = 1; k <= num_steps; ++k) {
    const double s = static_cast<double>(k) / num_steps;
    const double travel = SegmentTravel(segments, s);
    const SegmentPoint at = SegmentAt(segments, s);
    const bool in_turn = segments[static_cast<size_t>(at.segment)].length == 0;
    while (i + 1 < segments.size()) {
      // A drive is passed by the travel, as ever, and also when the node
      // lies beyond it with a turn in between (the travel stands still
      // through a turn, and ties at its ends are rounding's).
      const bool before = static_cast<int>(i) < at.segment;
      const bool past = segments[i].length == 0
                            ? before
                            : travel > seg_start + segments[i].length ||
                                  (before && (in_turn || segments[i + 1].length == 0));
      if (!past) break;
      x = DrivePart(vehicle, x, segments[i], into, (segments[i].length == 0 ? 1.0 : segments[i].length) - into);
      seg_start += segments[i].length;
      into = 0;
      ++i;
    }
    // (A turn reached by the travel while the node is still in the drive
    // before it, by rounding, has not begun.)
    const double target = segments[i].length == 0
                              ? (static_cast<int>(i) == at.segment ? std::clamp(at.done, into, 1.0) : into)
                              : std::clamp(travel - seg_start, into, segments[i].length);
    x = DrivePart(vehicle, x, segments[i], into, target - into);
    into = target;
    states.col(k) = x;
  }
  return states;
}

TrackFitResult TrackSegments(const Vehicle& vehicle, const Eigen::VectorXd& start,
                             const std::vector<FrontEndSegment>& segments, const Eigen::VectorXd& lambda_0,
                             int num_steps, InputBasis basis, const TrackFitOptions& options) {
  const auto t0 = Clock::now();
  TrackFitResult out = TrackStates(vehicle, start, SegmentStates(vehicle, start, segments, num_steps), lambda_0,
                                   basis, options);
  out.wall_time_ms = 1e3 * std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

TrackFitResult TrackStates(const Vehicle& vehicle, const Eigen::VectorXd& start, const Eigen::MatrixXd& reference,
                           const Eigen::VectorXd& lambda_0, InputBasis kind, const TrackFitOptions& options) {
  const auto t0 = Clock::now();
  options.Validate();
  Require(lambda_0.size() >= 2 && lambda_0.size() % 2 == 0 &&
              (kind == InputBasis::kCosine || (lambda_0.size() / 2) % 2 == 1) && lambda_0.allFinite(),
          "TrackStates: lambda_0 must be finite coefficients of 2 * num_terms entries, num_terms odd for the "
          "Fourier basis");
  Require(start.size() == vehicle.state_dim() && start.allFinite(),
          "TrackStates: start must be a finite state of size " + std::to_string(vehicle.state_dim()));
  Require(reference.rows() == vehicle.state_dim() && reference.cols() >= 2 && reference.allFinite(),
          "TrackStates: the reference must hold finite states (state_dim rows) at num_steps + 1 >= 2 nodes");
  const int num_steps = static_cast<int>(reference.cols()) - 1;
  const int c = static_cast<int>(lambda_0.size());
  const FourierBasis basis(c / 2, kind);
  PathIntegrator integrator(vehicle, basis, num_steps);
  // (node 0 is the start, whatever lambda)
  auto sampled = [&](int k) { return k > 0 && (k % options.stride == 0 || k == num_steps); };
  // The deviation: the largest distance of an axle from its place on the
  // rough path (the steering itself cannot follow a quick correction of
  // the rough path closely, and need not).
  // The reference's axles, once: every evaluation compares with them.
  std::vector<std::vector<Pose>> reference_poses(num_steps + 1);
  for (int k = 0; k <= num_steps; ++k) {
    if (sampled(k)) vehicle.BodyPoses(reference.col(k), &reference_poses[k], nullptr);
  }
  std::vector<Pose> poses;
  auto axle_gap = [&](const Eigen::VectorXd& x, int k) {
    vehicle.BodyPoses(x, &poses, nullptr);
    double gap = 0;
    for (size_t b = 0; b < poses.size(); ++b) {
      gap = std::max(gap, (poses[b].position - reference_poses[k][b].position).norm());
    }
    return gap;
  };
  // Cost, largest error, and when H is not null the Gauss-Newton normal
  // equations H = sum S^T S + reg I, g = sum S^T r + reg (lambda - lambda_0).
  Eigen::MatrixXd H;
  Eigen::VectorXd g, r;
  auto evaluate = [&](const Eigen::VectorXd& lambda, double* deviation, bool normal) {
    double cost = options.regularization * (lambda - lambda_0).squaredNorm();
    double worst = 0;
    if (normal) {
      H.setZero(c, c);
      g = options.regularization * (lambda - lambda_0);
      integrator.IntegrateWithSensitivity(start, lambda,
                                          [&](int k, const Eigen::VectorXd& x, const SensitivityMatrix& S) {
                                            if (!sampled(k)) return;
                                            r = x - reference.col(k);
                                            cost += r.squaredNorm();
                                            worst = std::max(worst, axle_gap(x, k));
                                            H.selfadjointView<Eigen::Lower>().rankUpdate(S.transpose());
                                            g.noalias() += S.transpose() * r;
                                          });
      H = H.selfadjointView<Eigen::Lower>();
      H.diagonal().array() += options.regularization;
    } else {
      Eigen::MatrixXd nodes;
      integrator.Integrate(start, lambda, &nodes);
      for (int k = 0; k <= num_steps; ++k) {
        if (!sampled(k)) continue;
        r = nodes.col(k) - reference.col(k);
        cost += r.squaredNorm();
        worst = std::max(worst, axle_gap(nodes.col(k), k));
      }
    }
    *deviation = worst;
    return cost;
  };
  TrackFitResult out;
  out.coefficients = lambda_0;
  double deviation = 0;
  double cost = evaluate(lambda_0, &deviation, options.max_iterations > 0);
  out.initial_deviation = out.deviation = deviation;
  // Levenberg-Marquardt: the damping mu scales H's diagonal (Marquardt's
  // scaling, invariant to the coefficients' units), shrunk after a step
  // that lowers the cost and grown tenfold after one that does not.
  double mu = 1e-4;
  Eigen::MatrixXd A;
  bool stalled = false;
  Eigen::VectorXd current = lambda_0;
  double current_deviation = deviation;
  while (out.iterations < options.max_iterations && current_deviation > options.tolerance && !stalled) {
    const Eigen::MatrixXd H_at = H;
    const Eigen::VectorXd g_at = g;
    bool accepted = false;
    for (int attempt = 0; attempt < 6 && !accepted; ++attempt) {
      A = H_at;
      A.diagonal() += mu * H_at.diagonal().cwiseMax(1e-12);
      const Eigen::VectorXd trial = current - A.ldlt().solve(g_at);
      double trial_deviation = 0;
      const double trial_cost = trial.allFinite() ? evaluate(trial, &trial_deviation, true) : INFINITY;
      if (trial_cost < cost) {
        accepted = true;
        stalled = trial_cost > (1 - kStall) * cost;
        cost = trial_cost;
        current = trial;
        current_deviation = trial_deviation;
        // (the least squares of every state's error can trade a larger
        // largest axle distance for smaller others: the best by that is kept)
        if (trial_deviation < out.deviation) {
          out.coefficients = trial;
          out.deviation = trial_deviation;
        }
        mu = std::max(1e-8, mu * 0.1);
      } else {
        mu *= 10;
      }
    }
    if (!accepted) break;
    ++out.iterations;
  }
  out.wall_time_ms = 1e3 * std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

}  // namespace cartrailer
