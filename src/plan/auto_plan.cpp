#include "cartrailer/plan/auto_plan.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>

#include "cartrailer/model/error.h"
#include "cartrailer/model/geometry.h"

namespace cartrailer {

std::vector<FrontEndOptions> AutoPlanOptions::DefaultFrontEndLevels() {
  // Budgets in expansions, not seconds, so that the same scenario gives the
  // same path on a loaded machine. No clock of their own: only the whole
  // run's planner.time_limit bounds them (a per-search limit of a few
  // seconds cut the 150000-expansion search short on a slow, sanitized
  // build, and the plan then depended on the machine).
  FrontEndOptions coarse;
  coarse.max_expansions = 15000;
  coarse.time_limit = std::numeric_limits<double>::infinity();
  // Then the same budget with other primitive sets and weights: which
  // search finds a path first varies from scene to scene (measured on the
  // generated families, docs/planner.md), so diversity at a small budget
  // each beats one search with a larger one.
  // The coarse search with one cell size everywhere: where nearly every
  // state is near a wall (a small room for the vehicle) the finer closed set
  // there multiplies the states. Coarse search alone, from each end, on 100
  // generated docks and 60 corridors: a rough path for 96 and 55 (89 and 53
  // with the finer set), and for 4 of 7 variants of the paper's dock and
  // double-trailer experiments (none with the finer set; docs/planner.md).
  FrontEndOptions uniform = coarse;
  uniform.fine_near_obstacles = false;
  FrontEndOptions seven = coarse;
  seven.steer_levels = 7;
  FrontEndOptions seven_greedy = seven;
  seven_greedy.heuristic_weight = 3.0;
  FrontEndOptions nine_greedy = seven_greedy;
  nine_greedy.steer_levels = 9;
  // The coarse search again with ten times the budget: of the benchmark's
  // scenarios where no search found a path, the coarse one from the
  // tighter end finds one within 26000-144000 expansions (docs/planner.md).
  FrontEndOptions coarse_long = coarse;
  coarse_long.max_expansions = 150000;
  // One cell size everywhere with the long budget, before the long coarse
  // search: of the benchmark's 7 failures where no search found a path, it
  // finds one for 5 within 19000-84000 expansions (docs/planner.md).
  FrontEndOptions uniform_long = uniform;
  uniform_long.max_expansions = 150000;
  FrontEndOptions fine = coarse;
  fine.max_expansions = 40000;
  fine.cell_size = 0.15;
  fine.primitive_length = 0.35;
  fine.heading_bins = 96;
  fine.jackknife_bin = 6.0 * M_PI / 180.0;
  fine.steer_levels = 7;
  fine.max_level_change = 2;
  fine.extra_clearance = 0.01;
  fine.goal_position_tolerance = 0.25;
  fine.goal_heading_tolerance = 8.0 * M_PI / 180.0;
  // Spaces little larger than the vehicle (a van turning round in a
  // street 1.15-1.25 of its lengths, a dozen moves of a few degrees each):
  // one cell size everywhere of a tenth of a wheelbase, 144 heading bins,
  // primitives of a quarter wheelbase, the wheels turned at standstill
  // from the start. Last; where a search exhausted its space turning the
  // wheels at standstill, right after the finest of the others
  // (finest_first_when_exhausted). Of the session 22 hostile round's four
  // vans whose every search found nothing, it finds a path for two in
  // 12000-21000 expansions (docs/planner.md).
  FrontEndOptions tight = uniform;
  tight.max_expansions = 40000;
  tight.cell_size = 0.1;
  tight.heading_bins = 144;
  tight.primitive_length = 0.25;
  tight.turn_at_standstill = true;
  return {coarse, uniform, seven, uniform_long, coarse_long, seven_greedy, nine_greedy, fine, tight};
}

void AutoPlanOptions::Validate() const {
  Require(time_limit > 0 && std::isfinite(time_limit),
          "planner.time_limit = " + std::to_string(time_limit) + " must be > 0 seconds; try 10");
  Require(stall_window >= 0, "auto planner: stall_window must be >= 0");
  Require(raced_levels >= 0, "auto planner: raced_levels must be >= 0 (0: every level in turn)");
  Require(named_in_race >= 0, "auto planner: named_in_race must be >= 0 (0: the named guesses after the race)");
  Require(race_slice >= 1, "auto planner: race_slice must be >= 1 expansion");
  Require(shift_start_max >= 0, "auto planner: shift_start_max must be >= 0 wheelbases");
  Require(short_moves_fraction > 0 && short_moves_fraction <= 0.25,
          "auto planner: short_moves_fraction must be in (0, 0.25] of a primitive (0.25: no search with shorter moves)");
  Require(standstill_retry_share >= 0 && standstill_retry_share <= 1,
          "auto planner: standstill_retry_share must be in [0, 1]");
  Require(max_iterations >= 1, "auto planner: max_iterations must be >= 1");
  Require(tight_region >= 0 && tight_region < 1,
          "auto planner: tight_region must be in [0, 1) (0: no retry in a tight goal region)");
  for (const FrontEndOptions& o : front_end_levels) o.Validate();
  track_fit.Validate();
}

PlanProblem Translated(const PlanProblem& p, const Eigen::Vector2d& offset) {
  PlanProblem out = p;
  out.start.head(2) += offset;
  out.goal.head(2) += offset;
  if (out.room) out.room = out.room->Translated(offset);
  for (Obstacle& o : out.obstacles) {
    for (ConvexPolygon& piece : o.pieces) piece = piece.Translated(offset);
  }
  return out;
}

void FillPathCentred(const PlanProblem& problem, const PlannerOptions& options, PlanResult* result) {
  const Eigen::Vector2d origin = problem.start.head<2>();
  FillPath(Translated(problem, -origin), options, result);
  result->nodes.row(StateIndex::kX).array() += origin.x();
  result->nodes.row(StateIndex::kY).array() += origin.y();
  result->midpoints.row(StateIndex::kX).array() += origin.x();
  result->midpoints.row(StateIndex::kY).array() += origin.y();
}

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Smallest separating-axis clearance of a configuration to walls and
// obstacles (the room first), +infinity in free space.
double EndClearance(const PlanProblem& p, const Eigen::VectorXd& x) {
  std::vector<Pose> poses;
  p.vehicle.BodyPoses(x, &poses, nullptr);
  double c = std::numeric_limits<double>::infinity();
  for (int b = 0; b < p.vehicle.num_bodies(); ++b) {
    const Footprint fp = p.vehicle.BodyFootprint(b);
    if (p.room) c = std::min(c, -FootprintOutside(poses[b], fp, *p.room, nullptr));
    for (const Obstacle& o : p.obstacles) {
      for (const ConvexPolygon& piece : o.pieces) c = std::min(c, FootprintGap(poses[b], fp, piece, nullptr));
    }
  }
  return c;
}

// How far a failed result is from a solution: the best residual norm of its
// last stage (goal error and penalties, normalized).
double Badness(const PlanResult& r) {
  if (r.stages.empty() || r.stages.back().history.empty()) return std::numeric_limits<double>::infinity();
  double best = std::numeric_limits<double>::infinity();
  for (const IterationRecord& it : r.stages.back().history) best = std::min(best, it.residual_norm);
  return best;
}

// Direction changes between the drives (a turn at standstill, length 0,
// is not one).
int Cusps(const std::vector<FrontEndSegment>& segs) {
  int c = 0, last = 0;
  for (const FrontEndSegment& s : segs) {
    if (s.length == 0) continue;
    c += last != 0 && s.direction != last;
    last = s.direction;
  }
  return c;
}

class Portfolio {
 public:
  Portfolio(const PlanProblem& problem, const PlannerOptions& options, const AutoPlanOptions& a)
      : options_(options), auto_(a), t0_(Clock::now()) {
    // The frame centred on the start: only differences of positions matter
    // to the planner, and they keep their digits there.
    origin_ = problem.start.head<2>();
    local_ = Translated(problem, -origin_);
    polish_ = options;
    if (a.sign_preserving_polish) polish_.speed_step = SpeedStep::kSignPreserving;
    if (a.quadratic_polish) polish_.penalty_shape = PenaltyShape::kQuadratic;
  }

  double Remaining() const { return auto_.time_limit - Seconds(t0_, Clock::now()); }

  // Runs Plan on the local problem (or its reverse) with the time left.
  PlanResult Run(const PlanProblem& p, const std::vector<PlanStage>& stages, const Eigen::VectorXd& lambda,
                 bool stall, int max_iterations, const PlannerOptions* with = nullptr) {
    PlannerOptions o = with ? *with : options_;
    o.time_limit = std::max(1e-3, Remaining());
    o.stall_window = stall ? auto_.stall_window : 0;
    if (max_iterations > 0) o.max_iterations = std::min(max_iterations, options_.max_iterations);
    return Plan(p, stages, lambda, o);
  }

  // The polish of a rough path. When it stops next to a solution (the goal
  // within 1 % of a wheelbase and no true limit or margin violated at the
  // nodes) its residual is the sweep allowance's: the aim of clearing the
  // margin by the corners' travel to the half-way points as well, which a
  // slot as tight as the margin does not leave room for. From its best
  // iterate the polish then runs once more aiming at the exact check alone
  // (every node and half-way point keeps the margin), which is what
  // converged means either way. When it fails away from a solution, the
  // same fit runs again with the non-saturating penalty (below). The first
  // run takes the sign-preserving step (polish_), the retries the paper's:
  // they recover polishes that the first run's step lost (docs/planner.md).
  PlanResult Polish(const PlanProblem& p, const std::vector<PlanStage>& stages, const Eigen::VectorXd& lambda,
                    std::ostringstream* detail) {
    PlanResult r = Run(p, stages, lambda, true, auto_.max_iterations, &polish_);
    if (r.status == PlanStatus::kConverged || Remaining() <= 0 || r.stages.empty()) return r;
    bool near = false;
    for (const IterationRecord& it : r.stages.back().history) {
      near = near || (it.goal_error < 0.01 && it.violation <= 0.0);
    }
    // The iterations and time of retries that failed count toward the
    // result returned, so that an attempt's figures are all it cost.
    int spent_iterations = 0;
    double spent_ms = 0;
    auto spend = [&](const PlanResult& retry) {
      spent_iterations += retry.iterations;
      spent_ms += retry.wall_time_ms;
    };
    auto failed = [&]() {
      r.iterations += spent_iterations;
      r.wall_time_ms += spent_ms;
      return r;
    };
    if (near && auto_.exact_check_aim && options_.sweep_allowance) {
      PlannerOptions exact = options_;
      exact.sweep_allowance = false;
      PlanResult again = Run(p, stages, r.coefficients, true, auto_.max_iterations, &exact);
      if (again.status == PlanStatus::kConverged) {
        again.iterations += r.iterations;
        again.wall_time_ms += r.wall_time_ms;
        *detail << ", " << ToString(r.status) << " next to a solution after " << r.iterations
                << " iterations, then converged aiming at the exact check alone";
        return again;
      }
      spend(again);
    }
    // Far from a solution with the paper's penalty, whose gradient vanishes
    // in a deep penetration (the fit of a long rough path can cut a corner
    // by a fraction of a wheelbase): the same fit once more with the
    // non-saturating one.
    if (near || !auto_.deep_penalty_retry || options_.penalty_shape != PenaltyShape::kExponential ||
        Remaining() <= 0) {
      return failed();
    }
    PlannerOptions deep = options_;
    deep.penalty_shape = PenaltyShape::kQuadratic;
    // With the first polish already on the non-saturating penalty and the
    // paper's step (quadratic_polish without sign_preserving_polish) this
    // run would repeat it: straight to the one without the sweep allowance.
    const bool repeat = polish_.penalty_shape == deep.penalty_shape && polish_.speed_step == deep.speed_step;
    PlanResult again = repeat ? r : Run(p, stages, lambda, true, auto_.max_iterations, &deep);
    // And without the sweep allowance, whose gradient freezes the corners'
    // speeds: in a corridor a margin wide the first Newton step can find no
    // descent with it.
    bool without_sweep = false;
    if (again.status != PlanStatus::kConverged && options_.sweep_allowance && Remaining() > 0) {
      deep.sweep_allowance = false;
      if (!repeat) spend(again);
      again = Run(p, stages, lambda, true, auto_.max_iterations, &deep);
      without_sweep = true;
    }
    if (again.status != PlanStatus::kConverged) {
      if (!(repeat && !without_sweep)) spend(again);
      return failed();
    }
    again.iterations += r.iterations + spent_iterations;
    again.wall_time_ms += r.wall_time_ms + spent_ms;
    // (With quadratic_polish the first polish had the non-saturating
    // penalty already: the retry differs by the paper's step.)
    *detail << ", " << ToString(r.status) << " after " << r.iterations << " iterations, then converged "
            << (polish_.penalty_shape == PenaltyShape::kQuadratic ? "with the paper's step and"
                                                                  : "with")
            << " the non-saturating penalty" << (without_sweep ? " aiming at the exact check alone" : "");
    return again;
  }

  // Records an attempt; keeps the result when it is the best so far.
  // `keep` false: a result of the reversed problem, which is never the best
  // iterate (it is a path from the goal).
  bool Record(PlanResult r, const std::string& kind, const std::string& detail, bool keep = true,
              const std::string& search = "") {
    PlanAttempt a;
    a.kind = kind;
    a.search = search;
    a.status = r.status;
    a.iterations = r.iterations;
    a.wall_time_ms = r.wall_time_ms;
    a.detail = detail;
    attempts_.push_back(a);
    const bool converged = r.status == PlanStatus::kConverged;
    if (!keep) return false;
    const double bad = converged ? -1.0 : Badness(r);
    if (!have_best_ || bad < best_badness_) {
      best_ = std::move(r);
      best_badness_ = bad;
      have_best_ = true;
    }
    return converged;
  }

  // One front-end start. When its search stopped in a goal region widened
  // by the goal's free space and the polish did not converge from there, the
  // search runs once more with the plain region: a rough path that ends
  // nearer the goal, for a few more expansions.
  bool FrontEnd(bool from_goal, const FrontEndOptions& level, int level_index, double budget) {
    bool widened = false;
    if (FrontEndOnce(from_goal, level, level_index, budget, &widened)) return true;
    return Retries(widened, from_goal, level, level_index);
  }

  // After a search whose rough path's polish did not converge: the plain
  // goal region when it had stopped in a widened one, then (once per level
  // and end) the tight region when the rough path ended far from the goal.
  // `standstill` false: a raced search that exhausted its space, which
  // the race replaces with its search turning at standstill (Race).
  bool Retries(bool widened, bool from_goal, const FrontEndOptions& level, int level_index,
               bool standstill = true) {
    if (standstill && Standstill(from_goal, level, level_index)) return true;
    if (PlainRegion(widened, from_goal, level, level_index)) return true;
    return TightRegion(from_goal, level, level_index);
  }

  // The search once more turning the wheels at standstill at its direction
  // changes near obstacles (FrontEndOptions::turn_at_standstill), when the
  // last search of this level and end exhausted its reachable space
  // (AutoPlanOptions::standstill_retry), with its own retries.
  bool Standstill(bool from_goal, const FrontEndOptions& level, int level_index) {
    const auto it = std::find(exhausted_.begin(), exhausted_.end(), std::make_pair(from_goal, level_index));
    if (!auto_.standstill_retry || Remaining() <= 0 || it == exhausted_.end() || level.turn_at_standstill) {
      return false;
    }
    exhausted_.erase(it);
    FrontEndOptions turning = level;
    turning.turn_at_standstill = true;
    bool widened = false;
    if (FrontEndOnce(from_goal, turning, level_index, Remaining(), &widened, " (turning the wheels at standstill)")) {
      return true;
    }
    if (PlainRegion(widened, from_goal, turning, level_index)) return true;
    return TightRegion(from_goal, turning, level_index);
  }

  bool PlainRegion(bool widened, bool from_goal, const FrontEndOptions& level, int level_index) {
    if (!widened || Remaining() <= 0) return false;
    FrontEndOptions plain = level;
    plain.goal_region_by_clearance = false;
    return RegionRetry(from_goal, plain, level_index, "");
  }

  // A search of a level once more in another goal region: its exhausting
  // the space says nothing the level's own search did not (Standstill).
  bool RegionRetry(bool from_goal, const FrontEndOptions& options, int level_index, const std::string& note) {
    region_retry_ = true;
    const bool converged = FrontEndOnce(from_goal, options, level_index, Remaining(), nullptr, note);
    region_retry_ = false;
    return converged;
  }

  // The search once more with its goal region's tolerances scaled by
  // AutoPlanOptions::tight_region and goal shots from its first expansion,
  // when the last rough path (of this level and end) was not polished and
  // ended more than that fraction of its region away from the goal, in
  // position or in a heading: the polish has the gap to close among the
  // obstacles, and with two trailers an 8-12 degree gap of the last one is
  // a maneuver of its own. The shots are how a search enters a small region.
  bool TightRegion(bool from_goal, const FrontEndOptions& level, int level_index) {
    const double f = auto_.tight_region;
    if (f <= 0 || Remaining() <= 0 || !last_gap_.valid || last_gap_.from_goal != from_goal ||
        last_gap_.level != level_index) {
      return false;
    }
    last_gap_.valid = false;
    if (!(last_gap_.position > f * last_gap_.region_position || last_gap_.angle > f * last_gap_.region_angle)) {
      return false;
    }
    FrontEndOptions tight = level;
    tight.goal_region_by_clearance = false;
    tight.goal_position_tolerance = f * std::min(last_gap_.region_position, level.goal_position_tolerance);
    tight.goal_heading_tolerance = f * std::min(last_gap_.region_angle, level.goal_heading_tolerance);
    tight.goal_shots = true;
    tight.shots_after = 0;
    return RegionRetry(from_goal, tight, level_index, " (tight goal region)");
  }

  // A level's options for a search from one end. From the goal (the
  // reversed problem) no Dubins shots: driven forward there, they are the
  // train backed all the way in the problem itself (a U turn of three
  // trailers in reverse for 900 inches, where the forward drive is 740);
  // and reversing there, the train driven forward along a path planned
  // for its last trailer (on 4 of 200 generated docks they ended the
  // search; polished, dock_155's path was 346 inches against 304 from the
  // start's search).
  static FrontEndOptions ForEnd(const FrontEndOptions& level, bool from_goal) {
    FrontEndOptions fo = level;
    if (from_goal) {
      fo.dubins_shots = false;
      fo.reverse_dubins_shots = false;
    }
    return fo;
  }

  // The problem a search runs on: centred, from the goal or the start, in
  // wheelbases.
  // (AutoPlanOptions::search_in_goal_frame: turned by minus the car's goal
  // heading, from either end)
  PlanProblem SearchProblem(bool from_goal) const {
    const PlanProblem rooted = from_goal ? local_.Reversed() : local_;
    const double turn = auto_.search_in_goal_frame ? -local_.goal[StateIndex::Heading(0)] : 0.0;
    return (turn != 0.0 ? rooted.Rotated(turn) : rooted).Scaled(1.0 / local_.vehicle.params().wheelbase);
  }

  // The context of the searches from one end (their shared maps), made on
  // first use.
  const FrontEndContext& Context(bool from_goal) {
    std::optional<FrontEndContext>& c = contexts_[from_goal ? 1 : 0];
    if (!c) c.emplace(SearchProblem(from_goal));
    return *c;
  }

  // Whether level l differs from an earlier one by its budget alone.
  static bool RepeatsAnEarlierLevel(const std::vector<FrontEndOptions>& levels, size_t l) {
    for (size_t k = 0; k < l; ++k) {
      if (SameButBudget(levels[k], levels[l])) return true;
    }
    return false;
  }

  static bool SameButBudget(FrontEndOptions a, FrontEndOptions b) {
    a.max_expansions = b.max_expansions = 0;
    a.time_limit = b.time_limit = 0;
    return a == b;
  }

  // The race of the first `count` levels (AutoPlanOptions::raced_levels):
  // their searches from both ends (the tighter end first, then the levels
  // in order; a level that differs from an earlier one by its budget alone
  // is left to the sequence) take turns, each expanding up to race_slice
  // nodes in all in the first round, twice as many in the next, up to its
  // own budget. A search that ends (a rough path, or none) is used or
  // recorded at once, as it would be in the sequence; the race stops at the
  // first plan that converged. The searches that ran out of their budget
  // are kept: a later level that repeats one with a larger budget goes on
  // from it instead of starting again. After each round (1, 2, ...) while
  // searches still run, `between_rounds` (when set) takes a turn of its
  // own, given the round's number: true ends the race with a converged plan.
  bool Race(const std::vector<FrontEndOptions>& levels, int count, bool goal_first,
            const std::function<bool(int)>& between_rounds = nullptr) {
    std::vector<size_t> entries;
    for (bool from_goal : {goal_first, !goal_first}) {
      for (int l = 0; l < count; ++l) {
        if (RepeatsAnEarlierLevel(levels, l)) continue;
        raced_.push_back({from_goal, l, nullptr, false});
        entries.push_back(raced_.size() - 1);
      }
    }
    std::vector<bool> done(entries.size(), false);
    long long cap = auto_.race_slice;
    int race_nodes = 0;
    double race_ms = 0;
    int round = 1;
    for (bool running = true; running; cap *= 2, ++round) {
      running = false;
      for (size_t e = 0; e < entries.size(); ++e) {
        if (done[e]) continue;
        if (Remaining() <= 0) return false;
        RacedSearch& r = raced_[entries[e]];
        if (!r.search) {  // its first turn
          FrontEndOptions fo = ForEnd(levels[r.level], r.from_goal);
          fo.turn_at_standstill = fo.turn_at_standstill || r.turning;
          if (r.turning) fo.standstill_shortest_fraction = r.short_moves ? auto_.short_moves_fraction : 0.25;
          fo.time_limit = std::max(1e-3, std::min(levels[r.level].time_limit, Remaining()));
          r.search = std::make_unique<FrontEndSearch>(Context(r.from_goal), fo);
          front_end_.runs += 1;
        }
        FrontEndSearch& search = *r.search;
        const long long target = std::min<long long>(cap, search.max_expansions());
        const int nodes_before = search.result().nodes_expanded;
        const double ms_before = search.result().wall_time_ms;
        search.Continue(static_cast<int>(target - nodes_before), std::max(0.0, Remaining()));
        // Every slice counts in the front end's figures, also of the
        // searches still running when another's plan converged.
        front_end_.nodes_expanded += search.result().nodes_expanded - nodes_before;
        front_end_.wall_time_ms += search.result().wall_time_ms - ms_before;
        race_nodes += search.result().nodes_expanded - nodes_before;
        race_ms += search.result().wall_time_ms - ms_before;
        if (!search.ended()) {
          running = true;
          continue;
        }
        done[e] = true;
        r.found = search.result().status == FrontEndStatus::kFound;
        FrontEndOptions level = levels[r.level];
        level.turn_at_standstill = level.turn_at_standstill || r.turning;
        if (r.turning) level.standstill_shortest_fraction = r.short_moves ? auto_.short_moves_fraction : 0.25;
        bool widened = false;
        const FrontEndResult& fe = search.result();
        std::ostringstream note;
        if (r.turning) note << " (turning the wheels at standstill)";
        if (r.short_moves) note << " (moves down to " << auto_.short_moves_fraction << " of a primitive)";
        const int others = race_nodes - fe.nodes_expanded;
        if (others > 0) {
          note << " (raced: the other searches had expanded " << others << " nodes in "
               << race_ms - fe.wall_time_ms << " ms)";
        }
        const bool from_goal = r.from_goal;
        const int level_index = r.level;
        const FrontEndOptions& used = search.options();
        const bool exhausted = fe.status == FrontEndStatus::kNoPath && !used.turn_at_standstill &&
                               fe.nodes_expanded <= auto_.standstill_retry_share * used.max_expansions;
        if (UseSearch(fe, from_goal, level, used, level_index, note.str(), fe.nodes_expanded, fe.wall_time_ms,
                      &widened, false)) {
          return true;
        }
        if (Retries(widened, from_goal, level, level_index, /*standstill=*/false)) return true;
        // A search that exhausted its reachable space is replaced in the
        // race by the same search turning the wheels at standstill.
        const auto it = std::find(exhausted_.begin(), exhausted_.end(), std::make_pair(from_goal, level_index));
        if (it != exhausted_.end()) exhausted_.erase(it);  // (raced here, not in the sequence)
        if (auto_.standstill_retry && exhausted) {
          // Twice: with moves of a quarter primitive at least, and with
          // the shorter ones where the longer collide (short_moves_fraction):
          // they work a car out of a slot barely longer than it, but
          // elsewhere their nodes can take cells the path of the full moves
          // needed (generated corridor_186: the search that found its path
          // in 3281 expansions exhausted its space after 3768 with them).
          for (bool short_moves : {false, true}) {
            if (short_moves && !(auto_.short_moves_fraction < 0.25)) continue;
            raced_.push_back({from_goal, level_index, nullptr, false, true, short_moves});
            entries.push_back(raced_.size() - 1);
            done.push_back(false);
          }
          running = true;
        }
      }
      if (running && between_rounds && Remaining() > 0 && between_rounds(round)) return true;
    }
    return false;
  }

  // Search, fit, polish (and reverse, polish again). `widened`, when not
  // null, says whether the search found a path into a widened goal region.
  bool FrontEndOnce(bool from_goal, const FrontEndOptions& level, int level_index, double budget,
                    bool* widened, const std::string& retry_note = "") {
    FrontEndOptions fo = ForEnd(level, from_goal);
    fo.time_limit = std::max(1e-3, std::min({level.time_limit, budget, Remaining()}));
    const std::string kind = from_goal ? "front_end_reversed" : "front_end";
    // The same search with a budget no smaller than a run that found its
    // path (the long levels repeat the short ones with ten times the
    // expansions) finds the same path, and its polish fails the same way:
    // skipped, which leaves its time to the levels after it.
    for (const FoundSearch& f : found_) {
      if (f.from_goal == from_goal && SameButBudget(f.options, fo) && f.nodes_expanded < fo.max_expansions) {
        PlanAttempt skipped;
        skipped.kind = kind;
        skipped.status = PlanStatus::kMaxIterations;
        skipped.search = "skipped";
        skipped.detail = "level " + std::to_string(level_index) + ", skipped: the search of level " +
                         std::to_string(f.level) + " is the same with a smaller budget and found its path";
        attempts_.push_back(skipped);
        // As the search itself would say: FrontEnd then runs the plain goal
        // region's search with this level's budget (skipped in turn only if
        // that one, too, already found its path).
        if (widened) *widened = f.into_widened;
        return false;
      }
    }
    // The same search, raced with a smaller budget that ran out, goes on
    // from where it stopped: the same nodes as a fresh run, without
    // expanding the first ones twice.
    for (RacedSearch& r : raced_) {
      if (!r.search) continue;
      FrontEndSearch& search = *r.search;
      const FrontEndResult& so_far = search.result();
      if (r.from_goal != from_goal || r.found || !search.ended() || so_far.status != FrontEndStatus::kExpansionLimit ||
          search.max_expansions() >= fo.max_expansions || !SameButBudget(search.options(), fo)) {
        continue;
      }
      const int nodes_before = so_far.nodes_expanded;
      const double ms_before = so_far.wall_time_ms;
      search.RaiseBudget(fo.max_expansions);
      search.Continue(fo.max_expansions, fo.time_limit);
      r.found = search.result().status == FrontEndStatus::kFound;
      const std::string note = " (going on from the search of level " + std::to_string(r.level) + " at " +
                               std::to_string(nodes_before) + " nodes)";
      return UseSearch(search.result(), from_goal, level, fo, level_index, note,
                       search.result().nodes_expanded - nodes_before, search.result().wall_time_ms - ms_before,
                       widened);
    }
    FrontEndSearch search(Context(from_goal), fo);
    search.Continue(fo.max_expansions, fo.time_limit);
    const FrontEndResult& fe = search.result();
    return UseSearch(fe, from_goal, level, fo, level_index, retry_note, fe.nodes_expanded, fe.wall_time_ms,
                     widened);
  }

  // Records a search that ended and, when it found a rough path, fits and
  // polishes it. `nodes` and `ms` are what this attempt cost (a search that
  // went on from a raced one counts only its new expansions); `note` is
  // added to the attempt's detail after the search's figures. `count`
  // false: the search's figures are in the front end's already.
  bool UseSearch(const FrontEndResult& fe, bool from_goal, const FrontEndOptions& level, const FrontEndOptions& fo,
                 int level_index, const std::string& note, int nodes, double ms, bool* widened,
                 bool count = true) {
    const PlanProblem& p = local_;
    const double L0 = p.vehicle.params().wheelbase;
    const std::string kind = from_goal ? "front_end_reversed" : "front_end";
    if (count) {  // (the race counts its searches itself)
      front_end_.runs += 1;
      front_end_.nodes_expanded += nodes;
      front_end_.wall_time_ms += ms;
    }
    front_end_.last_status = ToString(fe.status);
    std::ostringstream detail;
    detail << "level " << level_index << ", " << ToString(fe.status) << ", " << fe.nodes_expanded
           << " nodes in " << fe.wall_time_ms << " ms" << note;
    if (fe.status == FrontEndStatus::kNoPath && !fo.turn_at_standstill && !region_retry_ &&
        fe.nodes_expanded <= auto_.standstill_retry_share * fo.max_expansions) {
      exhausted_.emplace_back(from_goal, level_index);
    }
    // (with the finer cells near obstacles: one cell size everywhere
    // exhausts a corridor a few cells wide, which the finest level does not
    // enter any better; measured on the generated corridors)
    if (fe.status == FrontEndStatus::kNoPath && fo.turn_at_standstill && fo.fine_near_obstacles &&
        fe.nodes_expanded <= auto_.standstill_retry_share * fo.max_expansions) {
      exhausted_turning_ = true;
    }
    if (fe.status == FrontEndStatus::kNoPath && !fo.fine_near_obstacles &&
        fe.nodes_expanded <= auto_.standstill_retry_share * fo.max_expansions) {
      exhausted_uniform_[from_goal ? 1 : 0] = true;
    }
    EndRecord& end = ends_[from_goal ? 1 : 0];
    // (a search the clock stopped says nothing of the space it would reach;
    // one turning the wheels at standstill reaches many more states than
    // its budget may expand, near walls in the finer cells, and whether it
    // ran out of them first is a matter of its speed: such a search that
    // found no path does not count either way)
    if (!fo.turn_at_standstill && fe.status != FrontEndStatus::kTimeLimit) end.searches += 1;
    if (fe.status == FrontEndStatus::kNoPath && !fo.turn_at_standstill) {
      end.exhausted += 1;
      end.most_nodes = std::max(end.most_nodes, fe.nodes_expanded);
    }
    if (fe.status != FrontEndStatus::kFound) {
      PlanAttempt a;
      a.kind = kind;
      a.status = PlanStatus::kMaxIterations;
      a.search = ToString(fe.status);
      a.wall_time_ms = ms;
      a.detail = detail.str() + "; no rough path, nothing polished";
      attempts_.push_back(a);
      return false;
    }
    front_end_.found += 1;
    // (normalized: lengths in wheelbases; the search's problem, but not
    // turned into its frame: the rough path's primitives are driven again
    // from the start of the end searched from in the problem's own frame)
    const PlanProblem normalized = (from_goal ? p.Reversed() : p).Scaled(1.0 / p.vehicle.params().wheelbase);
    const bool into_widened = fe.goal_region_position > level.goal_position_tolerance * (1 + 1e-9) ||
                              fe.goal_region_angle > level.goal_heading_tolerance * (1 + 1e-9);
    found_.push_back({fo, from_goal, level_index, fe.nodes_expanded, into_widened});
    last_gap_ = {true, from_goal, level_index, fe.goal_gap_position, fe.goal_gap_angle, fe.goal_region_position,
                 fe.goal_region_angle};
    if (widened) *widened = into_widened;
    int turns = 0;
    for (const FrontEndSegment& g : fe.segments) turns += g.length == 0;
    detail << ", " << fe.segments.size() - turns << " primitives, " << Cusps(fe.segments) << " cusps";
    if (turns > 0) detail << ", " << turns << " turns at standstill";
    if (fe.shots_succeeded > 0) {
      const char* along = fe.reverse_dubins_shot ? " in reverse along a Dubins path of the last trailer"
                          : fe.dubins_shot         ? " along a Dubins path"
                                                   : "";
      detail << ", ends with a goal shot" << along << " (" << fe.shots_failed << " failed before)";
    }
    if (!level.goal_region_by_clearance) detail << ", plain goal region";
    // A towed trailer is unstable in reverse: inputs that follow the rough
    // path closely still let the hitch angles run away when integrated
    // backwards, and Newton's sensitivities blow up with them. When the
    // rough path is mostly reverse, it is replayed the other way round from
    // the other end (forward motion contracts hitch-angle errors, so the
    // replay stays close to it), and polished from there.
    std::vector<FrontEndSegment> segments = fe.segments;
    bool polish_from_goal = from_goal;
    double forward = 0, reverse = 0;
    for (const FrontEndSegment& s : segments) (s.direction > 0 ? forward : reverse) += s.length;
    const bool replayed = p.vehicle.num_trailers() > 0 && reverse > forward;
    if (replayed) {
      std::reverse(segments.begin(), segments.end());
      for (FrontEndSegment& s : segments) {
        s.direction = -s.direction;
        std::swap(s.steer_start, s.steer_end);
      }
      polish_from_goal = !from_goal;
      detail << ", replayed from the other end";
    }
    const PlanProblem polish = polish_from_goal ? p.Reversed() : p;
    segments.front().steer_start = polish.start[StateIndex::kSteer];
    Eigen::VectorXd lambda = FitCoefficients(segments, options_.num_terms, options_.basis);
    double fit_ms = 0;
    if (auto_.track_fit.max_iterations > 0) {
      // The rough path's own states, seen backwards when replayed (node k of
      // the replay is node N - k of the rough path: the parametrization of
      // s is symmetric under the reversal): it is clear of every wall, the
      // replay driven from the other end need not be (it ends where the
      // rough path started only up to the goal region's gap).
      const PlanProblem normalized_polish = polish.Scaled(1.0 / L0);
      Eigen::MatrixXd reference = SegmentStates(normalized.vehicle, normalized.start, fe.segments, options_.num_steps);
      if (replayed) reference = reference.rowwise().reverse().eval();
      const TrackFitResult fit =
          TrackStates(normalized_polish.vehicle, normalized_polish.start, reference, lambda, options_.basis,
                      auto_.track_fit);
      lambda = fit.coefficients;
      fit_ms = fit.wall_time_ms;
      detail << ", fit tracked in " << fit.iterations << " iterations (axles off the rough path by "
             << fit.initial_deviation << " -> " << fit.deviation << ")";
    }
    const std::vector<PlanStage> main(1);
    PlanResult r = Polish(polish, main, lambda, &detail);
    r.wall_time_ms += fit_ms;
    if (!polish_from_goal || r.status != PlanStatus::kConverged) {
      r.wall_time_ms += ms;
      return Record(std::move(r), kind, detail.str(), !polish_from_goal, "found");
    }
    // Reverse the polished path and polish it in the true direction.
    const double first_ms = r.wall_time_ms + ms;
    const int first_iterations = r.iterations;
    PlanResult back = Polish(p, main, ReverseCoefficients(r.coefficients, options_.basis), &detail);
    back.wall_time_ms += first_ms;
    back.iterations += first_iterations;
    detail << ", polished reversed in " << first_iterations << " iterations";
    if (back.status == PlanStatus::kConverged || !auto_.origin_at_goal) {
      return Record(std::move(back), kind, detail.str(), true, "found");
    }
    // Integrated from the start, the path drifts away from the converged
    // one: backing trailers, an error of 1e-7 at the start grows to a
    // jackknife (docs/planner.md), and no Newton step from there returns.
    // The path itself is a solution: it is kept integrated from the goal,
    // where it runs forward.
    detail << "; from the start " << ToString(back.status) << " after " << back.iterations - first_iterations
           << " iterations, so integrated from the goal";
    PlanResult from_goal_end = ReversedPlan(r);
    from_goal_end.wall_time_ms = back.wall_time_ms;
    from_goal_end.iterations = first_iterations;
    return Record(std::move(from_goal_end), kind, detail.str(), true, "found");
  }

  struct NamedStart {
    const char* shape;
    double speed, steer;
    bool free_first;
    double sharpness;      // penalty_sharpness; 0 = the scenario's
    double max_goal_step;  // 0 = the scenario's
  };

  bool Named(const NamedStart& n, bool last) {
    named_tried_ = true;
    const Eigen::VectorXd lambda = InitialGuess(n.shape, options_.num_terms, n.speed, n.steer, options_.basis);
    std::vector<PlanStage> stages(1);
    if (n.free_first && !local_.obstacles.empty()) {
      PlanStage free;
      free.name = "without_obstacles";
      free.obstacle_mask.assign(local_.obstacles.size(), false);
      stages.insert(stages.begin(), free);
    }
    PlannerOptions o = options_;
    if (n.sharpness > 0) o.penalty_sharpness = n.sharpness;
    if (n.max_goal_step > 0) o.max_goal_step = n.max_goal_step;
    PlanResult r = Run(local_, stages, lambda, !last, auto_.max_iterations, &o);
    std::ostringstream detail;
    detail << "speed amplitude " << n.speed << ", steer amplitude " << n.steer << ", penalty_sharpness "
           << o.penalty_sharpness << ", max_goal_step " << o.max_goal_step
           << (n.free_first ? ", obstacle-free first stage" : "");
    return Record(std::move(r), n.shape, detail.str());
  }

  // Start and goal the same state (within the goal tolerance, in
  // wheelbases and radians): the path that stays where it is (every
  // coefficient zero) is exact, and a search would drive a maneuver away
  // and back (it tests the successors of a node for the goal, never the
  // start itself). Tried when that holds; Plan's own exact check decides.
  bool AtGoal() {
    const PlanProblem normalized = local_.Scaled(1.0 / local_.vehicle.params().wheelbase);
    if ((normalized.start - normalized.goal).cwiseAbs().maxCoeff() > options_.goal_tolerance) return false;
    const std::vector<PlanStage> main(1);
    PlanResult r = Run(local_, main, Eigen::VectorXd::Zero(2 * options_.num_terms), false, 1);
    return Record(std::move(r), "at_goal", "start and goal are the same state: the path that stays where it is");
  }

  // A goal a short move from the start (the car's axle within the first
  // front-end level's plain goal region of it and at most half as far to
  // the side as ahead or behind, every heading within the region's heading
  // tolerance, the steering anywhere): one segment from the start
  // to the goal, forward when the goal is ahead of the car's axle and in
  // reverse when it is behind, its steering moving linearly from the
  // start's angle to the goal's, fitted and polished like a rough path. A
  // search tests the successors of a node for the goal region, each at
  // least a quarter primitive long, never the start: from a start 4 cm
  // from its goal it drove a tug and two carts round a 51 m loop (session
  // 24's hostile round). Tried before the searches; a polish that does not
  // converge costs a few milliseconds and the searches follow.
  bool Direct() {
    if (auto_.front_end_levels.empty()) return false;
    const FrontEndOptions& level = auto_.front_end_levels.front();
    const double L0 = local_.vehicle.params().wheelbase;
    const Eigen::Vector2d gap = local_.goal.head<2>() - local_.start.head<2>();
    if (!(gap.norm() <= level.goal_position_tolerance * L0)) return false;
    for (int b = 0; b < local_.vehicle.num_bodies(); ++b) {
      const double turn = local_.goal[StateIndex::Heading(b)] - local_.start[StateIndex::Heading(b)];
      if (!(std::abs(turn) <= level.goal_heading_tolerance)) return false;
    }
    const double th0 = local_.start[StateIndex::Heading(0)];
    const double along = gap.dot(Eigen::Vector2d(std::cos(th0), std::sin(th0)));
    // (a goal mostly to the side is a maneuver: the searches' work)
    const double side = std::abs(gap.dot(Eigen::Vector2d(-std::sin(th0), std::cos(th0))));
    if (side > 0.5 * std::abs(along)) return false;
    const FrontEndSegment segment{along < 0 ? -1 : 1, std::max(gap.norm() / L0, 1e-3),
                                  local_.start[StateIndex::kSteer], local_.goal[StateIndex::kSteer]};
    const Eigen::VectorXd lambda = FitCoefficients({segment}, options_.num_terms, options_.basis);
    std::ostringstream detail;
    detail << "one segment " << (segment.direction > 0 ? "forward" : "in reverse") << " to a goal "
           << gap.norm() / L0 << " wheelbases away";
    const std::vector<PlanStage> main(1);
    PlanResult r = Polish(local_, main, lambda, &detail);
    return Record(std::move(r), "direct", detail.str());
  }

  // A goal beside the start (the car's axle at most shift_start_max
  // wheelbases to the side, at least twice as far to the side as ahead or
  // behind, every heading within the first level's goal heading tolerance
  // of the start's): the lane change a driver makes, an S-curve forward
  // that moves the train sideways, with a straight reverse before it where
  // it does not fit ahead of the start and one after it back to the goal.
  // The S-curve's steering goes 0 -> d -> -d -> 0 linearly over a, 2a and a
  // wheelbases; its sideways shift is 2 tan(d) a^2 to first order, so
  // a = sqrt(side / (2 tan d)), d at half the steering limit (steeper, up
  // to 0.8 of it, where the S-curve is longer than 0.9 of the straight room
  // ahead and behind the start; a quarter wheelbase at least). Fitted and
  // polished like a rough path (with stall detection). The lattice cannot
  // resolve a shift of a fraction of its cell with two trailers in a
  // corridor two train widths wide (docs/planner.md, session 18), and the
  // named guesses stall there. True when the plan converged; false at once
  // when the goal is not beside the start.
  bool Shift() {
    if (auto_.front_end_levels.empty()) return false;
    const FrontEndOptions& level = auto_.front_end_levels.front();
    const double L0 = local_.vehicle.params().wheelbase;
    for (int b = 0; b < local_.vehicle.num_bodies(); ++b) {
      const double turn = local_.goal[StateIndex::Heading(b)] - local_.start[StateIndex::Heading(b)];
      if (!(std::abs(turn) <= level.goal_heading_tolerance)) return false;
    }
    const Eigen::Vector2d gap = (local_.goal.head<2>() - local_.start.head<2>()) / L0;
    const double th0 = local_.start[StateIndex::Heading(0)];
    const double along = gap.dot(Eigen::Vector2d(std::cos(th0), std::sin(th0)));
    const double left = gap.dot(Eigen::Vector2d(-std::sin(th0), std::cos(th0)));
    const double side = std::abs(left);
    if (!(side <= auto_.shift_start_max) || !(side > 2.0 * std::abs(along))) return false;
    // The room for a straight drive ahead and behind the start, in
    // wheelbases of the car's axle, the train translated along the car's
    // heading while every body keeps the clearance margin (steps of 0.05, up
    // to 12).
    const Eigen::Vector2d e(std::cos(th0), std::sin(th0));
    auto room = [&](double sign) {
      double free = 0;
      for (double t = 0.05; t <= 12.0 + 1e-9; t += 0.05) {
        Eigen::VectorXd x = local_.start;
        x.head<2>() += sign * t * L0 * e;
        if (!(EndClearance(local_, x) >= local_.clearance_margin)) break;
        free = t;
      }
      return free;
    };
    const double ahead = room(1.0), behind = room(-1.0);
    // (no steering limit: that of a car, 35 degrees)
    const double limit = std::isfinite(local_.steer_limit) ? local_.steer_limit : 35.0 * M_PI / 180.0;
    // The S-curve at half the steering limit, or steeper (up to 0.8 of it)
    // where that is longer than 0.9 of the straight room.
    const double room_total = ahead + behind;
    double tan_d = 0.5 * std::tan(limit);
    double a = std::sqrt(side / (2.0 * tan_d));
    if (4.0 * a > 0.9 * room_total && room_total > 0) {
      const double fit = 0.9 * room_total / 4.0;
      tan_d = std::min(0.8 * std::tan(limit), side / (2.0 * fit * fit));
      a = std::sqrt(side / (2.0 * tan_d));
    }
    if (a < 0.25) {
      a = 0.25;
      tan_d = side / (2.0 * a * a);
    }
    const double d = (left > 0 ? 1.0 : -1.0) * std::atan(tan_d);
    const double s0 = local_.start[StateIndex::kSteer], s1 = local_.goal[StateIndex::kSteer];
    // Straight back first where the S-curve does not fit ahead, then the
    // S-curve, then straight back to the goal: -r1 + 4a - r2 = along (the
    // S-curve's advance is 4a less its cosine loss, under 1 % here).
    const double r1 = std::clamp(4.0 * a - ahead + 0.05, 0.0, behind);
    const double r2 = 4.0 * a - along - r1;
    std::vector<FrontEndSegment> segments;
    double steer = s0;
    if (r1 > 1e-3) {
      segments.push_back({-1, r1, steer, 0.0});
      steer = 0.0;
    }
    const bool reverse_last = r2 > 1e-3;
    segments.push_back({1, a, steer, d});
    segments.push_back({1, 2.0 * a, d, -d});
    segments.push_back({1, a, -d, reverse_last ? 0.0 : s1});
    if (reverse_last) segments.push_back({-1, r2, 0.0, s1});
    const Eigen::VectorXd lambda = FitCoefficients(segments, options_.num_terms, options_.basis);
    std::ostringstream detail;
    detail << "a lane change to a goal " << side << " wheelbases to the side: " << (r1 > 1e-3 ? "back, " : "")
           << "an S-curve forward " << 4.0 * a << " wheelbases long steering up to " << std::abs(d) * 180 / M_PI
           << " degrees" << (reverse_last ? ", back" : "") << " (straight room " << ahead << " ahead, " << behind
           << " behind)";
    const std::vector<PlanStage> main(1);
    PlanResult r = Polish(local_, main, lambda, &detail);
    return Record(std::move(r), "shift", detail.str());
  }

  bool Given(const std::vector<PlanStage>& stages, const Eigen::VectorXd& lambda) {
    if (auto_.given_origin == PathOrigin::kGoal) {
      PlanResult r = Run(local_.Reversed(), stages, ReverseCoefficients(lambda, options_.basis), false, 0);
      return Record(ReversedPlan(r), "given", "the given coefficients and stages, integrated from the goal");
    }
    PlanResult r = Run(local_, stages, lambda, false, 0);
    return Record(std::move(r), "given", "the scenario's initial guess and stages");
  }

  PlanResult Finish() {
    const bool nothing_polished = !have_best_;
    if (!have_best_) {
      // Nothing was polished (no rough path, no time left): the best iterate
      // is one step from the plainest guess, so there is a path to report.
      PlannerOptions o = options_;
      o.max_iterations = 1;
      const std::vector<PlanStage> main(1);
      best_ = Plan(local_, main, InitialGuess("forward_backward_forward", o.num_terms, 6, 0, o.basis), o);
      // (not that iteration's cap: the time ran out before any start ran)
      if (best_.status != PlanStatus::kConverged && Remaining() <= 0) best_.status = PlanStatus::kTimeLimit;
      have_best_ = true;
    }
    PlanResult r = std::move(best_);
    // Back to the problem's frame.
    r.nodes.row(StateIndex::kX).array() += origin_.x();
    r.nodes.row(StateIndex::kY).array() += origin_.y();
    r.midpoints.row(StateIndex::kX).array() += origin_.x();
    r.midpoints.row(StateIndex::kY).array() += origin_.y();
    r.attempts = attempts_;
    r.front_end = front_end_;
    int total_iterations = 0;
    for (const PlanAttempt& a : attempts_) total_iterations += a.iterations;
    r.iterations = r.status == PlanStatus::kConverged ? r.iterations : total_iterations;
    r.wall_time_ms = 1e3 * Seconds(t0_, Clock::now());
    if (r.status != PlanStatus::kConverged) {
      std::ostringstream m;
      const bool timed_out = Remaining() <= 0;
      if (front_end_.runs > 0 && front_end_.found == 0) {
        m << "the front end found no path (" << front_end_.runs << " searches, last: "
          << front_end_.last_status << ")";
        // Every search from one end ran out of places to go: no primitive
        // from there is clear, turning the wheels at standstill or not.
        for (int e : {1, 0}) {
          const EndRecord& end = ends_[e];
          if (end.searches == 0 || end.exhausted < end.searches) continue;
          m << "; every search from the " << (e == 1 ? "goal" : "start") << " (" << end.searches
            << ") exhausted the space it can reach within " << end.most_nodes
            << (end.most_nodes == 1 ? " expansion" : " expansions") << ": the " << (e == 1 ? "goal" : "start")
            << " may be enclosed, or too tight for the vehicle at the clearance margin";
          break;
        }
      } else if (front_end_.runs > 0) {
        m << "the front end found " << front_end_.found << " rough path(s) but the polish did not converge";
      } else {
        m << "the polish did not converge";
      }
      if (named_tried_) m << "; the named guesses did not converge either";
      if (timed_out) m << "; the time limit (" << auto_.time_limit << " s) ran out";
      if (nothing_polished) {
        m << "; no start was polished, so the path written is one Newton step from the "
             "forward_backward_forward guess";
      } else {
        m << "; the best iterate (status " << ToString(r.status) << ") is kept";
      }
      r.message = m.str();
      // The outcome of the whole search when its time ran out (the best
      // iterate's own status is in the message and its stages).
      if (timed_out) r.status = PlanStatus::kTimeLimit;
    }
    return r;
  }

  const PlanProblem& local() const { return local_; }
  // A search turning the wheels at standstill, with the finer cells near
  // obstacles, exhausted its reachable space within
  // AutoPlanOptions::standstill_retry_share of its budget.
  bool exhausted_turning() const { return exhausted_turning_; }
  // A search with one cell size everywhere exhausted its reachable space
  // within that share of its budget, from the start and from the goal.
  bool exhausted_uniform() const { return exhausted_uniform_[0] && exhausted_uniform_[1]; }

 private:
  const PlannerOptions& options_;
  const AutoPlanOptions& auto_;
  Clock::time_point t0_;
  Eigen::Vector2d origin_;
  PlanProblem local_;
  PlannerOptions polish_;  // options_ with the first polish's Newton step
  std::vector<PlanAttempt> attempts_;
  FrontEndReport front_end_;
  // Every search that found a path, whose polish did not converge.
  struct FoundSearch {
    FrontEndOptions options;
    bool from_goal;
    int level;
    int nodes_expanded;
    bool into_widened;  // it ended in a goal region widened by the free space
  };
  std::vector<FoundSearch> found_;
  // The gap to the goal of the last rough path (TightRegion), normalized.
  struct Gap {
    bool valid = false;
    bool from_goal = false;
    int level = -1;
    double position = 0, angle = 0, region_position = 0, region_angle = 0;
  };
  Gap last_gap_;
  // The searches (from the goal, level) that exhausted their reachable
  // space without turning the wheels at standstill, not yet run again with
  // the turns (Standstill).
  std::vector<std::pair<bool, int>> exhausted_;
  // The raced searches (Race), kept for the levels that go on from them.
  struct RacedSearch {
    bool from_goal;
    int level;
    std::unique_ptr<FrontEndSearch> search;
    bool found;
    bool turning = false;  // the level's search turning the wheels at standstill
    // (turning: with colliding moves halved on down to
    // AutoPlanOptions::short_moves_fraction)
    bool short_moves = false;
  };
  std::vector<RacedSearch> raced_;
  std::optional<FrontEndContext> contexts_[2];  // from the start, from the goal
  PlanResult best_;
  double best_badness_ = std::numeric_limits<double>::infinity();
  bool have_best_ = false;
  bool named_tried_ = false;  // a named guess ran
  bool exhausted_turning_ = false;  // exhausted_turning()
  bool exhausted_uniform_[2] = {false, false};  // exhausted_uniform(), from each end
  // The searches from each end (from the start, from the goal) that ended
  // by themselves (not by the time limit), without turning the wheels at
  // standstill, and how many of them exhausted
  // their reachable space (FrontEndStatus::kNoPath), after at most
  // most_nodes expansions.
  struct EndRecord {
    int searches = 0, exhausted = 0, most_nodes = 0;
  };
  EndRecord ends_[2];
  bool region_retry_ = false;  // a search in another goal region runs (RegionRetry)
};

}  // namespace

PlanResult PlanAuto(const PlanProblem& problem, const std::vector<PlanStage>& stages,
                    const Eigen::VectorXd* given, const PlannerOptions& options,
                    const AutoPlanOptions& auto_options) {
  options.Validate();
  auto_options.Validate();
  const int n = problem.vehicle.state_dim();
  Require(problem.start.size() == n && problem.start.allFinite(),
          "start must be a finite state of size " + std::to_string(n));
  Require(problem.goal.size() == n && problem.goal.allFinite(),
          "goal must be a finite state of size " + std::to_string(n));
  Portfolio run(problem, options, auto_options);
  auto done = [&] { return run.Remaining() <= 0; };
  if (given && run.Given(stages, *given)) return run.Finish();
  if (given && !auto_options.fallback) return run.Finish();
  if (run.AtGoal()) return run.Finish();
  if (auto_options.direct_start && run.Direct()) return run.Finish();
  // The tighter end first: the search and the polish start where there is
  // least room, and end in the open where the goal gap is easy to close.
  const PlanProblem& local = run.local();
  const bool goal_first = EndClearance(local, local.goal) <= EndClearance(local, local.start);
  const double inf = std::numeric_limits<double>::infinity();
  // Cheap starts first (each gives up when it stalls), the expensive fine
  // search later, the last start without stall detection.
  using Named = Portfolio::NamedStart;
  const Named named[] = {
      {"forward_backward_forward", 6, 0, false, 0, 0},
      {"sinusoidal", 6, 0.5, true, 0, 0},
      {"forward_backward_forward", 6, 0, false, 4, inf},
      {"sinusoidal", 6, 0, false, 10, 0.5},
      {"sinusoidal", 6, 0.5, true, 10, inf},
      {"forward_backward_forward", 3, 0, true, 0, 0},
      {"sinusoidal", 10, 0.5, false, 4, 0.5},
      {"forward_backward_forward", 10, 0.3, true, 0, 0},
  };
  // The last start: the eighth again, without stall detection.
  const Named& last = named[std::size(named) - 1];
  const auto& levels = auto_options.front_end_levels;
  // The first levels race (Portfolio::Race), the named guesses take turns
  // with them (one after each round from AutoPlanOptions::named_in_race on)
  // and the rest come after them (after the first level when none race),
  // then the other levels in turn.
  const size_t raced = std::min(levels.size(), static_cast<size_t>(auto_options.raced_levels));
  const size_t named_before = std::max<size_t>(1, raced);
  bool named_pending = auto_options.named_guesses;
  size_t next_named = 0;
  // true: the next named guess converged. The lane change (Portfolio::Shift)
  // takes the first named guess's turn too, before it.
  bool shift_pending = auto_options.shift_start && auto_options.named_guesses;
  auto one_named = [&]() {
    if (shift_pending) {
      shift_pending = false;
      if (run.Shift()) return true;
      if (done()) return false;
    }
    return run.Named(named[next_named++], false);
  };
  auto between_rounds = [&](int round) {
    return auto_options.named_in_race > 0 && round >= auto_options.named_in_race && named_pending &&
           next_named < std::size(named) && one_named();
  };
  if (raced > 0 && run.Race(levels, static_cast<int>(raced), goal_first, between_rounds)) {
    return run.Finish();
  }
  // true: a named guess converged or the time ran out.
  auto named_guesses = [&]() {
    named_pending = false;
    while (next_named < std::size(named)) {
      if (done() || one_named()) return true;
    }
    return false;
  };
  // The levels in turn: a level within the raced ones that differs from an
  // earlier one by its budget alone did not race, and comes first after the
  // named guesses (going on from the raced search when its budget is
  // larger, skipped when that one found its path); then the levels after
  // the raced ones.
  std::vector<size_t> order;
  for (size_t level = 0; level < raced; ++level) {
    if (Portfolio::RepeatsAnEarlierLevel(levels, level)) order.push_back(level);
  }
  for (size_t level = raced; level < levels.size(); ++level) order.push_back(level);
  // A search that exhausted its space even turning the wheels at standstill
  // (a slot with a few centimetres of play beyond the margin, where no
  // coarse primitive fits): the finest level first
  // (AutoPlanOptions::finest_first_when_exhausted), not after the long
  // coarse searches, which cannot enter such a slot either.
  // (A level that turns the wheels at standstill from the start is for
  // the spaces that even the finest of the others exhausts: it comes
  // second, after that one.)
  // The finest of the levels in `order` that turn the wheels at standstill
  // from the start (or that do not), when finer than the first level.
  auto finest_of = [&](bool turning) -> std::optional<size_t> {
    std::optional<size_t> finest;
    for (size_t level : order) {
      if (levels[level].turn_at_standstill != turning) continue;
      if (!finest || levels[level].cell_size <= levels[*finest].cell_size) finest = level;
    }
    if (finest && !(levels[*finest].cell_size < levels[0].cell_size)) finest.reset();
    return finest;
  };
  auto to_front = [&](size_t level) {
    order.erase(std::find(order.begin(), order.end(), level));
    order.insert(order.begin(), level);
  };
  if (auto_options.finest_first_when_exhausted && run.exhausted_turning() && !order.empty()) {
    const std::optional<size_t> plain = finest_of(false), turning = finest_of(true);
    if (turning) to_front(*turning);
    if (plain) to_front(*plain);
  }
  // One cell size everywhere exhausted its space from both ends (a van in
  // a street little longer than itself): the finest level that turns the
  // wheels at standstill from the start first.
  if (auto_options.finest_first_when_exhausted && run.exhausted_uniform() && !order.empty()) {
    if (const std::optional<size_t> turning = finest_of(true)) to_front(*turning);
  }
  for (size_t level : order) {
    if (named_pending && (level >= named_before || level < raced) && named_guesses()) return run.Finish();
    for (bool from_goal : {goal_first, !goal_first}) {
      if (done()) return run.Finish();
      // Each search is bounded by its expansion budget (the coarse one is
      // small: when it fails quickly the named starts are cheaper than a
      // longer search); the clock only as a safety bound.
      const double budget = run.Remaining();
      if (run.FrontEnd(from_goal, levels[level], static_cast<int>(level), budget)) return run.Finish();
    }
  }
  if (named_pending && named_guesses()) return run.Finish();
  if (auto_options.named_guesses && !done()) run.Named(last, true);
  return run.Finish();
}

}  // namespace cartrailer
