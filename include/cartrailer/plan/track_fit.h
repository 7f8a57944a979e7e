#pragma once
// The Newton planner's start from a rough path (plan/front_end.h): Fourier
// coefficients whose integrated path follows the rough path's *states*, not
// only its inputs (../../docs/planner.md, "The fit of the rough path's
// states").
//
// FitCoefficients projects the rough path's speed and steering rate on the
// series. Where the rough path steers faster than the series resolves (a
// quick correction of a tenth of a wheelbase in a corridor), the projection
// smooths the steering, and integrated over a long path that small error in
// heading grows into a drift of tenths of a wheelbase, into the walls the
// rough path kept clear of (generated corridor_31: 0.31 wheelbases after
// 13, where the rough path cleared the walls by 0.04). TrackStates starts
// from that projection and minimizes the states' distance from the rough
// path at the planner's own nodes by Levenberg-Marquardt, with the
// planner's sensitivities: a series path near the rough one in state space
// (corridor_31: 0.008 wheelbases after one iteration).
#include <Eigen/Dense>
#include <vector>

#include "cartrailer/model/vehicle.h"
#include "cartrailer/plan/front_end.h"

namespace cartrailer {

struct TrackFitOptions {
  // Levenberg-Marquardt iterations at most. >= 0 (0: the input fit as it is).
  int max_iterations = 6;
  // Stops once every axle at every sampled node is within this distance of
  // its place on the rough path (wheelbases), or after an iteration that
  // lowered the cost by less than 1 %. > 0.
  double tolerance = 0.01;
  // Every stride-th node is sampled (and the last one; not the start). >= 1.
  int stride = 4;
  // Weight of ||lambda - lambda_0||^2 against the sum of the nodes' squared
  // errors: keeps the normal equations regular. >= 0.
  double regularization = 1e-6;
  // Checks every field; throws Error naming it.
  void Validate() const;
};

struct TrackFitResult {
  // Normalized coefficients (FourierBasis order, 2 * num_terms).
  Eigen::VectorXd coefficients;
  // Accepted iterations.
  int iterations = 0;
  // Largest distance of an axle from its place on the rough path over the
  // sampled nodes (wheelbases): of lambda_0, and of `coefficients`, the
  // iterate (lambda_0 or an accepted one) where it is least: deviation <=
  // initial_deviation always.
  double initial_deviation = 0;
  double deviation = 0;
  double wall_time_ms = 0;
};

// The rough path's states at s_k = k / num_steps, k = 0..num_steps, of the
// parametrization SegmentInputs and FitCoefficients use (state_dim x
// num_steps + 1), driven by DriveSegment from `start` through the segments
// in order (RK4 sub-steps of at most 0.01 length units: the vehicle's own
// model, to 1e-9 of a wheelbase; through a turn at standstill, a segment
// of length 0, the vehicle stands while its steering moves as
// SegmentAt says). Throws Error when start does not fit the
// vehicle, num_steps < 1 or a segment is not as FitCoefficients requires.
Eigen::MatrixXd SegmentStates(const Vehicle& vehicle, const Eigen::VectorXd& start,
                              const std::vector<FrontEndSegment>& segments, int num_steps);

// Minimizes sum_k ||x_k(lambda) - X_k||^2 + regularization ||lambda -
// lambda_0||^2 over the sampled nodes k (every stride-th but the start, and
// the last), X = `reference` (state_dim x N + 1), x_k the planner's RK4
// nodes (PathIntegrator with num_terms = lambda_0.size() / 2 and N steps)
// from `start`. Each trial step costs one sensitivity pass; a rejected one (the
// damping then grows tenfold, at most 6 times an iteration) costs another.
// Never returns coefficients of a higher cost than lambda_0's. `vehicle`,
// `start` and `reference` are normalized by the wheelbase as the planner's
// are. Throws Error when lambda_0 is not finite or not 2 * num_terms
// entries (num_terms odd for InputBasis::kFourier), when start or the
// reference do not fit the vehicle, or for bad options. lambda_0 and the
// result are in `basis`.
TrackFitResult TrackStates(const Vehicle& vehicle, const Eigen::VectorXd& start, const Eigen::MatrixXd& reference,
                           const Eigen::VectorXd& lambda_0, InputBasis basis, const TrackFitOptions& options = {});

// TrackStates with the reference SegmentStates(vehicle, start, segments,
// num_steps); throws Error as both do.
TrackFitResult TrackSegments(const Vehicle& vehicle, const Eigen::VectorXd& start,
                             const std::vector<FrontEndSegment>& segments, const Eigen::VectorXd& lambda_0,
                             int num_steps, InputBasis basis, const TrackFitOptions& options = {});

}  // namespace cartrailer
