#pragma once
// The automatic planner: no hand-picked initial guess, no per-scenario
// settings (../../docs/planner.md, "Automatic settings").
//
// 1. The given start (a named guess or coefficients the user chose), if any,
//    with the given stages.
// 2. The global front end (plan/front_end.h), each search rooted at either
//    end. When the goal is the tighter end (a slot, a dock) the search and
//    the Newton polish run on the reversed problem (from the goal out to
//    the start), where a towed trailer is pulled forward and stable, and the
//    polished path is reversed (exactly, in coefficient space: u(s) ->
//    -u(1 - s)) and polished once more in the true direction. The searches
//    of the first two levels (the coarse one, and the same with one cell
//    size everywhere) race from both ends, the tighter end first
//    (raced_levels below); after them the named guesses of 3., then seven
//    steering levels at the same budget, the two first levels with ten
//    times their budget (going on from the raced searches), other primitive
//    sets (seven and nine levels with a greedier heuristic weight), then a
//    finer resolution, each from the tighter end first. When the polish
//    from the start fails after the reversed problem's converged, that path
//    is kept integrated from the goal (PathOrigin::kGoal); a polish that
//    stops next to a solution runs once more aiming at the exact check
//    alone. A search that stopped in a goal region widened by the goal's
//    free space, and whose polish failed, runs once more with the plain
//    region.
// 3. A portfolio of named guesses (forward-backward-forward and sinusoidal,
//    two amplitudes, with and without an obstacle-free first stage), and
//    before them, where the goal is beside the start, a lane change (an
//    S-curve forward and a straight reverse; shift_start below).
// Every start but the last runs with stall detection, so a start that leads
// nowhere costs a few iterations; the whole search is bounded by
// time_limit. Deterministic: the same problem gives the same path.
//
// All of it runs in a frame centred on the start (so coordinates of 1e9 m
// plan like coordinates near the origin) and normalized by the wheelbase.
#include <Eigen/Dense>
#include <vector>

#include "cartrailer/plan/front_end.h"
#include "cartrailer/plan/planner.h"
#include "cartrailer/plan/problem.h"
#include "cartrailer/plan/track_fit.h"

namespace cartrailer {

struct AutoPlanOptions {
  // Bounds everything (seconds). > 0.
  double time_limit = 10.0;
  // Stall window of every start but the last (PlannerOptions::stall_window).
  int stall_window = 12;
  // Iteration cap of each automatic start (never above
  // PlannerOptions::max_iterations; the given start has exactly that).
  int max_iterations = 150;
  // Resolutions of the front end, coarse first (lengths in wheelbases).
  std::vector<FrontEndOptions> front_end_levels = DefaultFrontEndLevels();
  // The first raced_levels levels race: their searches from both ends take
  // turns, each expanding up to race_slice nodes in all in the first round
  // and twice as many in each round after, up to its own budget, and the
  // first search to end is used first (FrontEndSearch). Which search finds
  // a path first varies from scene to scene: where the first level's search
  // spends its whole budget and finds nothing, another often finds a path
  // in a few hundred expansions (measured on 115 generated docks and 104
  // corridors, docs/planner.md). Deterministic: turns are counted in
  // expansions. The levels after them, and the named guesses, follow in
  // turn; a later level that repeats a raced one with a larger budget goes
  // on from it. 0: every level in turn, the named guesses after the first.
  // A first slice of 500 (2000 until session 23): where the second level
  // finds its path in a few hundred expansions, the first no longer spends
  // 2000 (30-40 ms) before it; on the first 60 of seven generated families
  // the median plans were 5-12 % faster, with 982 -> 972 direction changes
  // (docs/planner.md, session 23).
  int raced_levels = 2;
  int race_slice = 500;
  // A rough path whose polish did not converge, and which ended more than
  // this fraction of its goal region away from the goal (position, or a
  // heading), has its search run once more (once per level and end) in the
  // plain region (not widened by the goal's free space) with its
  // tolerances, or the widened region's when smaller, scaled by this
  // fraction, and goal shots from the first expansion
  // (FrontEndOptions::shots_after = 0). [0, 1); 0: no such retry.
  double tight_region = 0.5;
  // A search that exhausted its reachable space (FrontEndStatus::kNoPath)
  // runs once more turning the wheels at standstill at its direction
  // changes near obstacles (FrontEndOptions::turn_at_standstill), with the
  // retries above: a slot so tight that the steering cannot change lock
  // while the wheels roll (the paper's parallel park from its slot: no path
  // after 52 expansions, a path after 5966 with the turns). Only then: on
  // 600 generated docks, parallel parks and parking lots, turning at every
  // direction change near obstacles gave 6 % more direction changes (17 %
  // in the parking lots) for 1 % shorter paths (docs/planner.md). In the
  // race (raced_levels) the exhausted search is replaced by that one.
  bool standstill_retry = true;
  // ... when it exhausted its space within this share of its budget: a
  // slot the car cannot roll out of is exhausted within a few hundred
  // expansions (52, 68 and 340 in the slots of docs/planner.md); a search
  // that wandered over most of its budget (a hostile test's dead-end bay
  // with two trailers: 126000 of 150000) ran the same again for 3.8 s
  // with the turns, to no avail. [0, 1].
  double standstill_retry_share = 0.25;
  // When a search turning the wheels at standstill, with the finer cells
  // near obstacles (FrontEndOptions::fine_near_obstacles), exhausted its
  // space too (within that share of its budget), the level with the
  // finest cells runs first after the race and the named guesses: the long
  // coarse searches (150000 expansions, 2 s each) cannot enter the slot
  // either. A parallel park 4.7 in longer than the car at each end, at 12
  // degrees: the fine level found its path (turning at standstill) after
  // 6.2 s of other searches. (One cell size everywhere exhausts a corridor
  // a few cells wide, where the finest level first cost 7 generated
  // corridors and mixed scenes 1-3 s each.) The finest of the levels that
  // do not turn the wheels at standstill from the start runs first, and the
  // finest of those that do (the tight level) second. And when a search with one cell
  // size everywhere exhausted its space within that share of its budget
  // from the start and from the goal, the finest level that turns the
  // wheels at standstill from the start (the default levels' last, the
  // tight one) runs first: a van turning round in a street 1.15-1.25 of its
  // lengths wide (session 22's hostile round: 5 -> 7 of 9 converge; 3 of
  // the 1200 generated plans change).
  bool finest_first_when_exhausted = true;
  // The named guesses (after the race, and in it: named_in_race).
  bool named_guesses = true;
  // The named guesses also take turns with the race (raced_levels): one
  // after each of its rounds from this one on (1: after the first), while
  // its searches still run. Where the search cannot resolve the maneuver
  // (a train of two trailers shifted sideways by less than a lattice cell
  // in a corridor: 1.1 s of racing for no path), a guess then converges
  // after a few rounds; where the race finds its path in its first rounds,
  // nothing changes. From the fourth, about 7500 expansions per search
  // with race_slice 500 (the second with 2000, 6000: after the first, a
  // guess that did not converge delayed the paper's parallel park, its
  // path found in the third round, by 174 ms). From the second round of
  // 500, the guesses that stalled there delayed the slowest streets by
  // 130-190 ms.
  // 0: none in the race, they come after it. >= 0.
  int named_in_race = 4;
  // false: only the given start (the paper's method, for reproducing it);
  // with no given start, the automatic starts still run.
  bool fallback = true;
  // The end `given` is integrated from (PlanResult::origin of the plan it
  // came from): a plan reused from its coefficients.
  PathOrigin given_origin = PathOrigin::kStart;
  // A rough path polished in the reversed problem whose path does not
  // converge again integrated from the start is kept integrated from the
  // goal (PathOrigin::kGoal). false: such a start fails.
  bool origin_at_goal = true;
  // A polish of a rough path that stops next to a solution (goal within 1 %
  // of a wheelbase, no true violation) runs once more without the sweep
  // allowance (PlannerOptions::sweep_allowance), aiming at the exact check
  // alone. false: it does not.
  bool exact_check_aim = true;
  // A polish of a rough path that fails away from a solution (not next to
  // one as above) runs once more from the same fit with the non-saturating
  // penalty (PenaltyShape::kQuadratic), whose gradient still points out of a
  // deep penetration, and if that fails once more without the sweep
  // allowance. false: neither runs.
  bool deep_penalty_retry = true;
  // The first polish of each rough path takes the sign-preserving Newton
  // step (SpeedStep::kSignPreserving): the rough path's direction changes
  // are the search's, and the minimum-norm step adds back-and-forth wiggles
  // while it closes the goal gap. The retries above, the given and the
  // named starts keep the paper's step. false: every polish takes it.
  bool sign_preserving_polish = true;
  // The front end's searches run in a frame turned so that the car's goal
  // heading is 0 (and centred on the start): the closed set's cells and
  // heading bins, the distance field's grid and the pose lattice then turn
  // with the scene, so that a scene and its rotated copy are searched
  // alike, with the cells aligned with the goal's slot. The rough path
  // (its primitives) is the same in any frame. false: the scene's frame.
  bool search_in_goal_frame = true;
  // A goal within the first front-end level's plain goal region of the
  // start, at most half as far to the side as ahead or behind, is tried
  // first with one segment from the start to it, polished (attempt kind
  // "direct"). false: the searches from the start.
  bool direct_start = true;
  // A goal beside the start (every heading within the first front-end
  // level's goal heading tolerance of the start's, the car's axle at most
  // shift_start_max wheelbases to the side and at least twice as far to the
  // side as ahead or behind) is tried, with the named guesses and before
  // them, as a lane change: an S-curve forward, with a straight reverse
  // before it where it does not fit ahead and one after it back to the
  // goal, polished (attempt kind "shift"). false: not tried.
  bool shift_start = true;
  // >= 0.
  double shift_start_max = 1.0;
  // A raced search that exhausted its space is replaced in the race by the
  // same search turning the wheels at standstill (standstill_retry) twice:
  // with colliding moves halved down to a quarter primitive, and on down to
  // this fraction of one (FrontEndOptions::standstill_shortest_fraction,
  // which the other searches turning at standstill take from their
  // levels). In (0, 0.25]; 0.25: the second is not raced.
  double short_moves_fraction = 1.0 / 32.0;
  // The first polish of each rough path takes the non-saturating penalty
  // (PenaltyShape::kQuadratic) too: where the fit of a rough path cuts into
  // an obstacle deeper than the paper's penalty sees, the paper's penalty
  // stalls for tens of iterations before the retry above converges in one
  // or two. false: the first polish takes PlannerOptions::penalty_shape.
  bool quadratic_polish = true;

  // The fit of each rough path (plan/track_fit.h): the series whose
  // integrated states follow the rough path's, from the projection of its
  // inputs. max_iterations 0: the projection alone.
  TrackFitOptions track_fit;

  static std::vector<FrontEndOptions> DefaultFrontEndLevels();
  void Validate() const;
};

// Plans from problem.start to problem.goal. `given`, when not null, is tried
// first with `stages`; the automatic starts use one stage with every
// obstacle (or an obstacle-free stage first, for the named guesses). Returns
// the first converged plan, or the best iterate over every start (lowest
// goal error plus violation) with `message` saying which part failed; its
// status is kTimeLimit when time_limit ran out (the message then gives
// the best iterate's own).
// Throws Error for bad input as Plan does.
PlanResult PlanAuto(const PlanProblem& problem, const std::vector<PlanStage>& stages,
                    const Eigen::VectorXd* given, const PlannerOptions& options,
                    const AutoPlanOptions& auto_options);

// FillPath (plan/planner.h) in the frame centred on problem.start, shifted
// back: the one way every plan's path is computed from its coefficients,
// so that a plan reused from its coefficients is the same to the last bit.
void FillPathCentred(const PlanProblem& problem, const PlannerOptions& options, PlanResult* result);

// The problem shifted by `offset` (every position plus offset).
PlanProblem Translated(const PlanProblem& problem, const Eigen::Vector2d& offset);

}  // namespace cartrailer
