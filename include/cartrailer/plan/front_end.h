#pragma once
// The planner's global front end: a Hybrid A* search (Dolgov et al. 2010)
// over motion primitives of the vehicle's own model, which finds a
// collision-free, kinematically feasible rough path that the Newton planner
// then polishes (../../docs/planner.md, "Global front end").
//
// A primitive drives the car's rear axle a fixed distance forward or in
// reverse while the steering moves linearly (in distance) from one level of a
// small grid of steering angles to a neighbouring one, so that every path of
// the search has continuous steering and is an exact solution of the model
// (integrated with RK4 sub-steps). States keep their continuous values; the
// closed set is a grid over (x, y, heading and its number of full turns,
// steering level, jackknife angles, direction); headings are continuous (the
// goal region and the heuristic compare them without wrapping). Every sample along a primitive is checked against the limits
// and, with the separating-axis measure of model/geometry.h, against the room
// and the obstacles with the clearance margin (plus a little extra room for
// the polish). The heuristic is, per body, an obstacle-aware shortest
// distance of its axle to its goal position (Dijkstra on a grid whose cells
// are blocked where the axle cannot be), the arc the car needs to turn
// to its goal heading at the smallest turning radius, and per trailer its
// hitch-to-axle length times its heading error (times
// trailer_heading_weight): a trailer's heading turns at most about once per
// hitch-to-axle length driven.
//
// The search stops in a goal region around problem.goal; the polish closes
// the remaining gap. Near the goal, goal shots (a closed-loop analytic
// expansion: the vehicle driven onto the goal's line by a controller, see
// FrontEndOptions::goal_shots) can end the search early.
#include <Eigen/Dense>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "cartrailer/plan/fourier_basis.h"
#include "cartrailer/plan/problem.h"

namespace cartrailer {

struct FrontEndOptions {
  // Lengths are in wheelbases of the problem's vehicle (so the same settings
  // fit a model car and a truck).
  // Position cell of the closed set. > 0.
  double cell_size = 0.25;
  // Heading cells over 2 pi, at least (finer where a primitive turns less). >= 8.
  int heading_bins = 72;
  // Jackknife cell (rad). > 0.
  double jackknife_bin = 10.0 * M_PI / 180.0;
  // Steering levels spread evenly over [-limit, limit] (odd, >= 3); a
  // primitive moves at most `max_level_change` levels.
  int steer_levels = 5;
  int max_level_change = 2;
  // Distance driven by one primitive (halved, then quartered, where the full
  // one collides). > cell_size.
  double primitive_length = 0.6;
  // Reversing with trailers, the primitives are steered by a stabilizing
  // cascade (StabilizingSteer) that holds the last trailer's jackknife angle
  // at one of steer_levels references spread over +-90 % of its limit (at
  // most 60 degrees): open-loop steering levels jackknife within a few
  // primitives, so the search would have to find the stabilizing zig-zag
  // itself (closed-loop primitives as in Ljungqvist et al. 2019). The
  // steering still moves linearly within each sub-step: paths stay exact.
  bool stabilized_reverse = true;
  // At a direction change (and at the start) near walls and obstacles (where
  // fine_near_obstacles makes the closed set finer), the wheels may also turn at
  // standstill to a steering level more than max_level_change away, then
  // hold it over the primitive (shortened as the others where it
  // collides; a segment of length 0, then the primitive): how a driver
  // works a car out of a slot barely longer than it. Not before the
  // stabilized reverse primitives of trailers (they steer by their
  // cascade, from the steering where it is), but after them. The turn
  // costs steer_change_cost per level like a moving one. Where the slot leaves a few centimetres of
  // play, steering that moves only with the wheels rolling cannot change
  // lock between the moves at all: the paper's parallel park, searched
  // from its slot, exhausted its reachable space after 52 expansions.
  // false by default: where a path exists without them, the turns gave
  // more direction changes (AutoPlanOptions::standstill_retry runs a
  // search that exhausted its space again with them).
  bool turn_at_standstill = false;
  // A primitive that collides is tried again halved, down to a quarter of
  // primitive_length; in a search that turns the wheels at standstill, on
  // down to this fraction. A parallel slot 0.12 car lengths longer than the
  // car leaves a few centimetres of roll each way, less than a quarter
  // primitive of the finest level, and every search from such a slot
  // exhausted its space after one expansion (session 25's hostile round: 21
  // of 50 tight parallel parks converged with a quarter, 44 with this).
  // Elsewhere the short moves' nodes can take cells that the path of the
  // full moves needed (the paper's parallel park searched from its slot by
  // the first level turning at standstill: 5966 expansions with a quarter,
  // more than its 15000 with 1/32), so the automatic planner races the
  // search with a quarter beside the one with this (AutoPlanOptions::
  // short_moves_fraction). In (0, 0.25]; 0.25: no shorter moves.
  double standstill_shortest_fraction = 1.0 / 32.0;
  // Collision and limit samples along a primitive, at most this far apart. > 0.
  double sample_spacing = 0.08;
  // Path cost: length (reverse multiplied by reverse_factor), plus cusp_cost
  // per direction change and steer_change_cost per steering level changed.
  double reverse_factor = 1.0;
  double cusp_cost = 2.0;
  double steer_change_cost = 0.05;
  // f = g + heuristic_weight * h (weighted A*: not optimal, much faster).
  double heuristic_weight = 2.0;
  // The trailers' heading term of the heuristic: weight * L_i * |heading
  // error of trailer i|, the largest term over the bodies counts. >= 0 (0:
  // none). Measured on 200 generated docks (docs/planner.md): the coarse
  // search found a path from one end or the other for 154 at 0, 161 at 2,
  // 172 at 3, 181 at 5 (corridors 177 at 0, 178 at 5; mixed 178, 181).
  double trailer_heading_weight = 5.0;
  // Clearance kept beyond the problem's margin where the start and goal
  // allow it, so that the polish starts strictly inside. >= 0.
  double extra_clearance = 0.03;
  // Limits are tightened by these so that the rough path is strictly inside.
  double tighten_angle = 1.0 * M_PI / 180.0;
  // Goal region: every axle within this distance of its goal position and
  // every heading within the angle.
  double goal_position_tolerance = 0.4;
  double goal_heading_tolerance = 12.0 * M_PI / 180.0;
  // Both tolerances grow with the goal's free space: scaled by its
  // clearance beyond the margin over a quarter wheelbase, clamped to
  // [1, 2.5] (heading at most 30 degrees). The polish closes the gap, which
  // is easy in the open: the search stops sooner there. (Shrinking the
  // region at tight goals was tried: the search then failed more often
  // than the polish gained.)
  bool goal_region_by_clearance = true;
  // Near walls and obstacles the closed set is finer (cells 0.5x and 0.2x,
  // headings 2x and 6x, the steering level and direction in the key), so
  // that small moves out of a slot are not merged with their parent. Where
  // the room is small for the vehicle (the paper's dock: 8 x 6.6 wheelbases
  // against a turning radius of 4.7), nearly every state is near a wall and
  // the finer set multiplies the states to expand; false: one cell size
  // everywhere, as in the open (docs/planner.md).
  bool fine_near_obstacles = true;
  // The path found ends with a short segment in its last direction (0.3,
  // 0.15 or 0.075 wheelbases, the longest that is clear, ends in the goal
  // region and steers no faster than max_level_change levels per quarter
  // primitive) that steers linearly to the goal's steering angle, when the
  // last primitive ends more than tighten_angle from it and the goal's
  // angle is within the tightened limit. false: it ends as the search did.
  bool steer_to_goal = true;
  // Goal shots (analytic expansion): at every shot_interval-th expansion
  // after the first shots_after, from the node expanded when its car's axle
  // is within shot_radius (wheelbases) of its goal position, the vehicle is
  // driven onto the goal's line by a controller, in reverse
  // (with trailers: the last trailer steered by its jackknife reference,
  // held by StabilizingSteer) and forward (pure pursuit of the car); a shot
  // that reaches the goal region clear ends the search. false: none.
  bool goal_shots = true;
  int shots_after = 2000;  // expansions before the first shot
  int shot_interval = 5;
  double shot_radius = 6.0;
  // With trailers, also forward shots along Dubins paths (DubinsPaths:
  // every word, at 1.2 and 1.6 times the train's turning radius of
  // TrainSteerLimit with 80 % of the jackknife limits less tighten_angle,
  // shortest first) to the car's goal line a train's length plus a
  // wheelbase before the goal,
  // then along the line: pure pursuit of the path, the trailers settling
  // behind. Words whose net turn ends a full turn from the goal's heading
  // are skipped, and a word is driven only when a cheap filter of its
  // reference passes (a vehicle exactly on it would be clear: the car's
  // centre by half its width, the straight train on the goal's line by
  // half theirs, less a tenth of a wheelbase for the tracking). Tried from
  // the first node expanded in each cell of dubins_shot_cell wheelbases and
  // 30 degrees of the car's pose, for the first dubins_shot_cells such
  // cells within shot_radius wheelbases plus twice the train's length of
  // the goal, from the first expansion on. They find a train's long
  // forward drives in a yard (a U turn onto a goal line between
  // obstacles), where the search fills the basin around the car's goal
  // with bent trains (docs/planner.md). false: none. (PlanAuto turns them
  // off in its searches from the goal: there a forward drive is the train
  // backed all the way.)
  bool dubins_shots = true;
  // With trailers (and stabilized_reverse), also reverse shots along
  // Dubins paths of the last trailer's axle: the last trailer treated as
  // the car, to its goal line a train's length plus a wheelbase before the
  // goal, then along the line, followed by ReversePathTracker (a
  // path-following LQR). The radii: the two smallest of 1.2, 1.6, 2, 2.8
  // and 4 times the radius the last axle turns with at the train's steady
  // turn of dubins_shots, whose circle the tracker backs the straight
  // train onto within the limits (ReversePathTracker::BacksOntoCircle).
  // Tried from the same nodes as the forward Dubins shots, with a cheap
  // filter of the same kind (the last trailer's centre half its width
  // clear along the path, the straight train ahead of it on the goal's
  // line). They find the long reverse of a train into a dock across a
  // yard, which the search alone reaches only after thousands of
  // expansions (docs/planner.md). PlanAuto turns them off in its searches
  // from the goal. false: none.
  bool reverse_dubins_shots = true;
  double dubins_shot_cell = 0.5;  // wheelbases
  int dubins_shot_cells = 500;
  // Search budget.
  int max_expansions = 200000;
  double time_limit = 5.0;  // seconds
  // Checks every field; throws Error naming it.
  void Validate() const;
  bool operator==(const FrontEndOptions&) const = default;
};

// A piece of a front-end path: a drive, or (length 0) the wheels turned
// at standstill from steer_start to steer_end.
struct FrontEndSegment {
  int direction = 1;         // +1 forward, -1 reverse (a turn at standstill: a drive's next to it; unused)
  double length = 0.0;       // distance travelled by the car's rear axle (problem unit), >= 0
  double steer_start = 0.0;  // rad; the steering varies linearly with distance
  double steer_end = 0.0;
};

enum class FrontEndStatus {
  kFound,            // a path into the goal region
  kNoPath,           // the reachable space was exhausted: no path at this resolution
  kExpansionLimit,   // max_expansions reached
  kTimeLimit,        // time_limit reached
};
std::string ToString(FrontEndStatus status);

struct FrontEndResult {
  FrontEndStatus status = FrontEndStatus::kNoPath;
  // The path from problem.start (empty unless found).
  std::vector<FrontEndSegment> segments;
  // State after each segment; column 0 is the start (state_dim x segments+1).
  Eigen::MatrixXd states;
  int nodes_expanded = 0;
  int nodes_generated = 0;
  // Goal shots tried that failed, and that reached the goal (0 or 1).
  int shots_failed = 0;
  int shots_succeeded = 0;
  // Whether the shot that reached the goal followed a Dubins path
  // (FrontEndOptions::dubins_shots or reverse_dubins_shots), and whether
  // it was a reverse one.
  bool dubins_shot = false;
  bool reverse_dubins_shot = false;
  double wall_time_ms = 0.0;
  // Largest distance of an axle from its goal position at the path's end
  // (problem unit), and the largest heading error (rad).
  double goal_gap_position = 0.0;
  double goal_gap_angle = 0.0;
  // The goal region the search stopped in: its position (problem unit) and
  // heading (rad) tolerances, after the scaling by the goal's clearance.
  double goal_region_position = 0.0;
  double goal_region_angle = 0.0;
};

// Searches a path from problem.start to near problem.goal. Throws Error for
// bad options or a start/goal of the wrong size.
FrontEndResult SearchPath(const PlanProblem& problem, const FrontEndOptions& options);

// A problem and what its searches share: the obstacle field and the
// heuristic maps (a distance field and a Dijkstra map per body on up to
// 250000 cells, and the car's pose lattice; 1-33 ms to build on the
// generated scenarios, often more than the search). They depend on the
// problem and the options' tighten_angle alone: searches of one context
// with other options build them once. Copies share one context. Not
// thread-safe: the maps are built on first use, by the search that needs
// them.
class FrontEndContext {
 public:
  // Copies the problem. Throws Error for a start or goal of the wrong size.
  explicit FrontEndContext(const PlanProblem& problem);
  const PlanProblem& problem() const;
  // How many sets of maps were built so far (one per tighten_angle used).
  int maps_built() const;

 private:
  friend class FrontEndSearch;
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

// The same search, run in slices: several searches can then take turns
// (the automatic planner races them, plan/auto_plan.h), and a search that
// ran out of its budget can go on with a larger one. A search run in
// slices expands the same nodes in the same order as SearchPath with the
// same budget, and ends with the same result (the time limits aside).
// Keeps its own copy of the options.
class FrontEndSearch {
 public:
  // Throws Error as SearchPath does. Nothing is expanded yet.
  FrontEndSearch(const PlanProblem& problem, const FrontEndOptions& options);
  // A search of the context's problem, sharing its maps (built here when
  // this is the first search with options.tighten_angle). The search keeps
  // the context alive.
  FrontEndSearch(const FrontEndContext& context, const FrontEndOptions& options);
  ~FrontEndSearch();
  FrontEndSearch(FrontEndSearch&&) noexcept;
  FrontEndSearch& operator=(FrontEndSearch&&) noexcept;

  // Expands at most `expansions` more nodes (never past max_expansions()
  // in all). A call that runs longer than `seconds`, or a search that runs
  // longer than options.time_limit over all its calls, ends the search
  // with kTimeLimit (seconds = 0 ends it at once): the time is a safety
  // bound, slices are counted in expansions. Returns true while the search
  // can go on: not found, the reachable space not exhausted, budget and
  // time left. Throws Error for a negative argument.
  bool Continue(int expansions, double seconds);
  bool ended() const;
  // The result so far: status kExpansionLimit while the search can go on;
  // segments and states once found. nodes_expanded and wall_time_ms count
  // every slice.
  const FrontEndResult& result() const;
  const FrontEndOptions& options() const;
  int max_expansions() const;
  // A larger budget (options.max_expansions is the first): a search that
  // ended on its budget goes on, as if it had had the larger one from the
  // start. A smaller one is ignored. Throws Error when < 1.
  void RaiseBudget(int max_expansions);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The state after driving `segment` from `x` (RK4 with `substeps` equal
// steps of the distance; a segment of length 0 moves the steering alone,
// linearly over the sub-steps); `samples`, when not null, receives the
// state after every sub-step as columns (substeps columns).
Eigen::VectorXd DriveSegment(const Vehicle& vehicle, const Eigen::VectorXd& x,
                             const FrontEndSegment& segment, int substeps,
                             Eigen::MatrixXd* samples = nullptr);

// The steering (rad) that holds a reversing vehicle's last jackknife angle at
// `reference` (rad): a cascade from the last trailer forward. Reversing,
// the hitch angle beta_i obeys d beta_i / ds = -(kappa (1 + M_i cos beta_i /
// L_i) - sin beta_i / L_i) per unit distance of the body before it (kappa its
// curvature; L: hitch to axle, M: hitch offset), which is steady at beta_i = r
// for kappa = sin r / (L_i + M_i cos r); the command is that curvature plus
// 2 / (L_i + M_i) times the error (twice the gain that stabilizes it). The
// car turns it into steering; a trailer into the hitch angle that gives it
// that curvature in steady state, the next stage's reference, clamped to
// +-jackknife_caps[i - 2]. The steering is clamped to +-steer_cap. With no
// trailers it returns 0. Throws Error when jackknife_caps has fewer than
// n - 1 entries.
double StabilizingSteer(const Vehicle& vehicle, const Eigen::VectorXd& x, double reference, double steer_cap,
                        const std::vector<double>& jackknife_caps);

// A path-following controller for a train reversing along a reference
// path of its last trailer's axle (as the closed-loop reversing controllers
// of Ljungqvist et al. 2019): a discrete LQR gain on the linearized error
// dynamics about the steady turns of a few curvatures (gain scheduling),
// plus the steady turn of the reference's curvature as feedforward.
//
// The error state is z = (e, psi, beta_n, ..., beta_1, delta) less its
// steady value: e the last trailer's axle's offset to the left of the
// reference point along the reference's heading, psi its heading's error,
// beta_i the hitch angles and delta the steering angle; the input is the
// steering's rate per unit distance driven by the car's rear axle. The
// linear model is the vehicle's own (its drive column reversed,
// differentiated at each steady turn by central differences), held over
// steps of `step` (the distance of one control step) exactly (a matrix
// exponential); the weights follow Bryson's rule: a wheelbase of offset,
// 0.3 rad of heading, half of each hitch angle's limit (jackknife_limits,
// one per trailer; pi/2 without) and 0.5 rad of steering against
// `max_rate` of steering rate (tighter weights saturated the steering in
// the transient into a tight turn, and the train jackknifed). At a
// reference curvature k (of the reference heading per unit distance along
// it; k > 0 turning left as seen along the trailer's heading) the steady
// state is the train's steady turn there (TrainSteerLimit's relations,
// last trailer first), or the straight train where no steady turn has
// that curvature.
class ReversePathTracker {
 public:
  // Gains scheduled at `curvatures` (those with a steady turn; the
  // nearest one's gain is used). Throws Error when the vehicle has no
  // trailers (or more than 29), step or max_rate is not finite and > 0, a
  // curvature is not finite, jackknife_limits is short or not > 0, or no
  // curvature has a steady turn. Keeps a copy of the vehicle's parameters.
  ReversePathTracker(const Vehicle& vehicle, double step, double max_rate,
                     const std::vector<double>& curvatures = {0.0},
                     const std::vector<double>& jackknife_limits = {});
  // The steering rate for state x against the reference pose (the last
  // trailer's axle position and its body heading there, rad) of curvature
  // k, clamped to +-max_rate. Allocates nothing.
  double SteerRate(const Eigen::VectorXd& x, const Pose& reference, double curvature) const;
  // The steady hitch angles (beta_n first) and steering angle of the
  // turn of curvature k; false (and the straight train's zeros) where no
  // steady turn has it with every hitch angle under pi/2.
  bool SteadyTurn(double curvature, Eigen::VectorXd* steady) const;
  // Whether the tracker, reversing from the straight train (wheels
  // straight) on the tangent, brings its last axle onto the circle of `curvature` through
  // it within a turn (the axle within 0.05 wheelbases of the circle
  // and every hitch angle within 0.02 rad of the steady turn's) while
  // every hitch angle stays within jackknife_limits (one per trailer) and
  // with the steering clamped to +-steer_limit: a closed-loop simulation
  // of the model at the tracker's steps (RK4, DriveSegment). Throws Error
  // when jackknife_limits is short.
  bool BacksOntoCircle(double curvature, const std::vector<double>& jackknife_limits, double steer_limit) const;
  // A scheduled gain K (1 x (n + 3)): the rate is -K (z - z_steady).
  struct Scheduled {
    double curvature;
    Eigen::RowVectorXd gain;
    double radius;  // the discrete linear closed loop's spectral radius (< 1: stable)
  };
  const std::vector<Scheduled>& schedule() const { return schedule_; }
  // The largest closed-loop spectral radius of the schedule.
  double closed_loop_radius() const;

 private:
  VehicleParams params_;
  double step_, max_rate_;
  std::vector<Scheduled> schedule_;
};

// The tightest steering angle, at most steer_limit (rad, in (0, pi/2)),
// whose steady forward turn keeps every hitch angle within `fraction` of
// its limit (jackknife_limits[t - 1], rad, one per trailer): driving
// forward at a constant steering angle, each trailer settles onto its
// steady angle. steer_limit itself without trailers. Throws Error when
// jackknife_limits is short or an argument is out of range.
double TrainSteerLimit(const Vehicle& vehicle, double steer_limit, const std::vector<double>& jackknife_limits,
                       double fraction);

// A forward path of curvature at most 1 / radius: three pieces, each an arc
// of `radius` (turn +1 left, -1 right) or a straight (turn 0), of the given
// lengths (>= 0).
struct DubinsPath {
  double radius = 1.0;
  std::array<int, 3> turn{};
  std::array<double, 3> length{};
  double total() const;
};

// The paths of Dubins' (1957) six words from `from` to `to` (LSL, RSR, LSR,
// RSL, LRL, RLR: each that exists for these poses, one LRL and one RLR per
// side of the middle circle), shortest first; the shortest forward path of
// curvature at most 1 / radius is the first. Throws Error when radius is
// not finite and > 0 or a pose is not finite.
std::vector<DubinsPath> DubinsPaths(const Pose& from, const Pose& to, double radius);

// The pose after driving `path` from `from` a distance s (clamped to
// [0, path.total()]); headings continuous (not wrapped).
Pose DubinsPose(const Pose& from, const DubinsPath& path, double s);

// Normalized Fourier coefficients (FourierBasis order, 2 * num_terms) whose
// inputs follow `segments` (lengths in wheelbases) on s in [0, 1]: each run
// of one direction gets a share of s proportional to its length (a turn
// at standstill, a run of its own, that of half a wheelbase per radian
// turned: at the CATmobile's limits a radian takes as long as 0.43
// wheelbases of driving; every run also gets 0.15 of the mean length),
// the distance along a run (the steering of a turn) follows
// l(sigma) = D (sigma - sin(2 pi sigma) / (2 pi)) so that the speed is zero
// at every cusp and at both ends, and the steering rate is the segment's
// steering change per distance times that speed. The least-squares fit on a
// uniform grid of s (discrete orthogonality makes it a projection), in
// `basis`. The steering stays continuous: it is the integral of the fitted
// rate.
Eigen::VectorXd FitCoefficients(const std::vector<FrontEndSegment>& segments, int num_terms, InputBasis basis);

// The inputs of FitCoefficients before the fit, at s: (dx/ds, dsteer/ds).
Eigen::Vector2d SegmentInputs(const std::vector<FrontEndSegment>& segments, double s);

// The distance the car's rear axle has travelled along `segments` (forward
// and reverse both count) at s in [0, 1] of that parametrization: the
// integral of |SegmentInputs(s)[0]|, in closed form.
double SegmentTravel(const std::vector<FrontEndSegment>& segments, double s);

// Where s in [0, 1] of that parametrization falls on `segments`: the
// segment, and how much of it is done: the distance driven into it, or for
// a turn at standstill the fraction of its turn. Throws Error for no
// segments.
struct SegmentPoint {
  int segment = 0;
  double done = 0.0;
};
SegmentPoint SegmentAt(const std::vector<FrontEndSegment>& segments, double s);

}  // namespace cartrailer
