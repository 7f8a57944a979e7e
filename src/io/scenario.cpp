#include "cartrailer/io/scenario.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "cartrailer/io/plan_io.h"
#include "cartrailer/io/yaml_reader.h"
#include "cartrailer/model/error.h"
#include "cartrailer/plan/path_check.h"

namespace cartrailer::io {
namespace {

// Rethrows a library Error about field `f` ("<path>: what") with f's
// file:line prefix.
[[noreturn]] void FailWith(const Field& f, const Error& e) {
  std::string what = e.what();
  const std::string prefix = f.path() + ": ";
  if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
  f.Fail(what);
}

Units ReadUnits(const Field& f) {
  Units u;
  if (!f.defined()) f.Fail("missing; declare the units, e.g. units: {length: inch, angle: degree}");
  f.AllowOnly({"length", "angle"});
  const std::string len = f.Required("length").String();
  if (len == "inch" || len == "in") u.length = 0.0254;
  else if (len == "meter" || len == "m") u.length = 1.0;
  else if (len == "centimeter" || len == "cm") u.length = 0.01;
  else if (len == "millimeter" || len == "mm") u.length = 0.001;
  else if (len == "foot" || len == "ft") u.length = 0.3048;
  else f["length"].Fail("unknown length unit '" + len + "'; use inch, foot, meter, centimeter or millimeter");
  u.length_name = len;
  const std::string ang = f.Required("angle").String();
  if (ang == "degree" || ang == "deg") u.angle = M_PI / 180.0;
  else if (ang == "radian" || ang == "rad") u.angle = 1.0;
  else f["angle"].Fail("unknown angle unit '" + ang + "'; use degree or radian");
  u.angle_name = ang;
  return u;
}

double Positive(const Field& f, double scale) {
  const double v = f.Number();
  if (!(v > 0)) f.Fail("must be > 0, got " + std::to_string(v));
  return v * scale;
}

// A key of two words: true for `yes`, false for `no`, `absent` without the
// key; another word fails with "'word' is not <what>; use <explain>".
bool EitherWord(const Field& parent, const std::string& key, const std::string& yes, const std::string& no,
                const std::string& what, const std::string& explain, bool absent) {
  if (!parent.Has(key)) return absent;
  const std::string word = parent[key].String();
  if (word != yes && word != no) parent[key].Fail("'" + word + "' is not " + what + "; use " + explain);
  return word == yes;
}

double NonNegative(const Field& f, double scale) {
  const double v = f.Number();
  if (!(v >= 0)) f.Fail("must be >= 0, got " + std::to_string(v));
  return v * scale;
}

VehicleParams ReadVehicle(const Field& f, const Units& u) {
  f.AllowOnly({"wheelbase", "length", "width", "rear_overhang", "trailers"});
  VehicleParams p;
  p.wheelbase = Positive(f.Required("wheelbase"), u.length);
  const double length = Positive(f.Required("length"), u.length);
  p.width = Positive(f.Required("width"), u.length);
  p.rear_overhang = NonNegative(f.Required("rear_overhang"), u.length);
  p.front_overhang = length - p.wheelbase - p.rear_overhang;
  if (p.front_overhang < 0) {
    f["length"].Fail("the car is shorter than wheelbase + rear_overhang; make length >= " +
                     std::to_string((p.wheelbase + p.rear_overhang) / u.length));
  }
  const Field trailers = f["trailers"];
  if (trailers.defined()) {
    if (!trailers.IsSequence()) trailers.Fail("expected a list of trailers (or [] for none)");
    for (size_t i = 0; i < trailers.size(); ++i) {
      const Field t = trailers[i];
      t.AllowOnly({"hitch_offset", "hitch_to_axle", "length", "width"});
      TrailerParams tp;
      tp.hitch_offset = t.Required("hitch_offset").Number() * u.length;
      tp.hitch_to_axle = Positive(t.Required("hitch_to_axle"), u.length);
      const double tl = Positive(t.Required("length"), u.length);
      tp.width = Positive(t.Required("width"), u.length);
      tp.rear_overhang = tl - tp.hitch_to_axle;
      if (tp.rear_overhang < 0) t["length"].Fail("the trailer is shorter than hitch_to_axle");
      p.trailers.push_back(tp);
    }
  }
  return p;
}

Eigen::VectorXd ReadState(const Field& f, const Units& u, int bodies) {
  f.AllowOnly({"x", "y", "steer", "heading"});
  Eigen::VectorXd x(3 + bodies);
  x[StateIndex::kX] = f.Required("x").Number() * u.length;
  x[StateIndex::kY] = f.Required("y").Number() * u.length;
  x[StateIndex::kSteer] = f.Required("steer").Number() * u.angle;
  const Field h = f.Required("heading");
  const std::vector<double> headings = h.Numbers();
  if (static_cast<int>(headings.size()) != bodies) {
    h.Fail("expected " + std::to_string(bodies) + " headings (the car's, then each trailer's), got " +
           std::to_string(headings.size()));
  }
  for (int b = 0; b < bodies; ++b) x[StateIndex::Heading(b)] = headings[b] * u.angle;
  return x;
}

ConvexPolygon ReadConvex(const Field& f, const Units& u) {
  if (f.Has("box")) {
    const Field b = f["box"];
    b.AllowOnly({"x", "y"});
    const auto [x0, x1] = b.Required("x").Interval();
    const auto [y0, y1] = b.Required("y").Interval();
    try {
      return ConvexPolygon::Box(x0 * u.length, x1 * u.length, y0 * u.length, y1 * u.length, b.path());
    } catch (const Error& e) {
      FailWith(b, e);
    }
  }
  if (f.Has("polygon")) {
    const Field p = f["polygon"];
    if (!p.IsSequence()) p.Fail("expected a list of [x, y] vertices");
    std::vector<Eigen::Vector2d> v;
    for (size_t i = 0; i < p.size(); ++i) {
      const std::vector<double> xy = p[i].Numbers();
      if (xy.size() != 2) p[i].Fail("expected a vertex [x, y]");
      v.emplace_back(xy[0] * u.length, xy[1] * u.length);
    }
    // A closed ring (the last vertex repeats the first, as GeoJSON writes
    // polygons) is the same polygon.
    if (v.size() > 3 && v.back() == v.front()) v.pop_back();
    try {
      return ConvexPolygon(v, p.path());
    } catch (const Error& e) {
      FailWith(p, e);
    }
  }
  f.Fail("expected 'box: {x: [low, high], y: [low, high]}' or 'polygon: [[x, y], ...]'");
}

std::vector<PlanStage> ReadStages(const Field& f, const std::vector<Obstacle>& obstacles,
                                  double length_unit) {
  std::vector<PlanStage> stages;
  if (!f.defined()) {
    stages.push_back(PlanStage{});
    return stages;
  }
  if (!f.IsSequence() || f.size() == 0) f.Fail("expected a non-empty list of stages");
  for (size_t i = 0; i < f.size(); ++i) {
    const Field s = f[i];
    s.AllowOnly({"name", "obstacles", "max_iterations", "clearance_margin"});
    PlanStage st;
    st.name = s["name"].String("stage" + std::to_string(i + 1));
    st.max_iterations = s["max_iterations"].Integer(0);
    if (st.max_iterations < 0) s["max_iterations"].Fail("must be >= 0");
    if (s.Has("clearance_margin")) st.clearance_margin = NonNegative(s["clearance_margin"], length_unit);
    const Field o = s["obstacles"];
    if (o.defined() && !(o.IsScalar() && o.String() == "all")) {
      if (!o.IsSequence()) o.Fail("expected 'all' or a list of obstacle names");
      st.obstacle_mask.assign(obstacles.size(), false);
      for (size_t j = 0; j < o.size(); ++j) {
        const std::string name = o[j].String();
        bool found = false;
        for (size_t k = 0; k < obstacles.size(); ++k) {
          if (obstacles[k].name == name) { st.obstacle_mask[k] = true; found = true; }
        }
        if (!found) o[j].Fail("no obstacle is named '" + name + "'");
      }
    }
    stages.push_back(st);
  }
  return stages;
}

// The clearance margin when the scenario gives none: a hundredth of the
// wheelbase, relative to the vehicle like the planner's other tolerances
// (the CATmobile's 0.265 in, a full-size car's 2.9 cm). It was a quarter
// inch in any unit: 6 mm for a truck, a tenth of the wheelbase for a
// 6-cm model car.
double DefaultClearanceMargin(const Vehicle& vehicle) { return 0.01 * vehicle.params().wheelbase; }

// The planner section's improvement keys (issue 9, part 2).
void ReadImprove(const Field& f, ImproveOptions* m) {
  if (f.Has("objective")) {
    const std::string o = f["objective"].String();
    if (o == "none") m->objective = PlanObjective::kNone;
    else if (o == "length") m->objective = PlanObjective::kLength;
    else if (o == "time") m->objective = PlanObjective::kTime;
    else if (o == "cusps_and_length") m->objective = PlanObjective::kCuspsAndLength;
    else f["objective"].Fail("'" + o + "' is not an objective; use none, length, time or cusps_and_length");
  }
  m->iterations = f["improve_iterations"].Integer(m->iterations);
  if (m->iterations < 0) f["improve_iterations"].Fail("must be >= 0 (0 turns the improvement off)");
  if (f.Has("improve_time_limit")) m->time_limit = Positive(f["improve_time_limit"], 1.0);
  // Wheelbases of travel, like the vehicle-relative tolerances.
  m->min_run = f["improve_min_run"].Number(m->min_run);
  if (!(std::isfinite(m->min_run) && m->min_run >= 0)) {
    f["improve_min_run"].Fail("must be >= 0 wheelbases of travel (0 turns the clean-up of direction changes off); try 0.05");
  }
  m->merge_run = f["improve_merge_run"].Number(m->merge_run);
  if (!(std::isfinite(m->merge_run) && m->merge_run >= 0)) {
    f["improve_merge_run"].Fail("must be >= 0 wheelbases of travel (0 turns the merges of single short runs off); try 1");
  }
}

void ReadPlanner(const Field& f, const Units& u, Scenario* s) {
  f.AllowOnly({"fourier_terms", "steps", "max_iterations", "clearance_margin", "initial_guess",
               "stages", "goal_tolerance", "penalty_sharpness", "penalty_weight",
               "penalty_segments", "tighten_angle", "tighten_length", "max_goal_step",
               "root_penalty", "polish_threshold", "min_step", "time_limit", "objective",
               "improve_iterations", "improve_time_limit", "improve_min_run", "improve_merge_run", "fallback",
               "rough_path_fit", "basis", "search_frame"});
  ReadImprove(f, &s->improve);
  PlannerOptions& o = s->planner;
  o.num_terms = f["fourier_terms"].Integer(o.num_terms);
  // (3 at least: a single constant term cannot steer toward a goal, and the
  // named guesses need the first cos/sin pair)
  if (o.num_terms < 3 || o.num_terms % 2 == 0) {
    f["fourier_terms"].Fail(std::to_string(o.num_terms) +
                            " must be odd and >= 3 (the constant, then cos/sin pairs); try 31");
  }
  if (f.Has("basis")) {
    const std::string basis = f["basis"].String();
    if (basis == "fourier") {
      o.basis = InputBasis::kFourier;
    } else if (basis == "cosine") {
      o.basis = InputBasis::kCosine;
    } else {
      f["basis"].Fail("'" + basis + "' is not a basis; use cosine (the default: a half-range cosine series, "
                      "both ends free) or fourier (the paper's periodic series)");
    }
  }
  o.num_steps = f["steps"].Integer(o.num_steps);
  for (const char* key : {"steps", "fourier_terms"}) {
    s->field_lines[std::string("planner.") + key] = f[key].line() > 0 ? f[key].line() : f.line();
  }
  if (o.num_steps < 1) f["steps"].Fail("must be >= 1; try 240");
  o.max_iterations = f["max_iterations"].Integer(o.max_iterations);
  if (o.max_iterations < 1) f["max_iterations"].Fail("must be >= 1; try 300");
  o.goal_tolerance = f["goal_tolerance"].Number(o.goal_tolerance);
  o.penalty_sharpness = f["penalty_sharpness"].Number(o.penalty_sharpness);
  o.penalty_weight = f["penalty_weight"].Number(o.penalty_weight);
  o.penalty_segments = f["penalty_segments"].Integer(o.penalty_segments);
  if (f.Has("tighten_angle")) o.tighten_angle = f["tighten_angle"].Number() * u.angle;
  if (f.Has("tighten_length")) {
    o.tighten_length = f["tighten_length"].Number() * u.length / s->problem.vehicle.params().wheelbase;
  }
  if (f.Has("max_goal_step") && f["max_goal_step"].IsScalar() && f["max_goal_step"].String() == "off") {
    o.max_goal_step = std::numeric_limits<double>::infinity();  // the paper's full Newton step
  } else {
    o.max_goal_step = f["max_goal_step"].Number(o.max_goal_step);
  }
  o.root_penalty = f["root_penalty"].Bool(o.root_penalty);
  o.polish_threshold = f["polish_threshold"].Number(o.polish_threshold);
  o.min_step = f["min_step"].Number(o.min_step);
  try {
    o.Validate();
  } catch (const Error& e) {
    f.Fail(e.what());
  }
  s->problem.clearance_margin = f.Has("clearance_margin")
                                    ? NonNegative(f["clearance_margin"], u.length)
                                    : DefaultClearanceMargin(s->problem.vehicle);
  if (f.Has("time_limit")) {
    s->time_limit = f["time_limit"].Number();
    if (!(s->time_limit > 0) || !std::isfinite(s->time_limit) || s->time_limit > 86400) {
      f["time_limit"].Fail("must be in (0, 86400] seconds; try 10");
    }
  }
  s->fallback = f["fallback"].Bool(true);
  s->fit_states = EitherWord(f, "rough_path_fit", "states", "inputs", "a fit",
                             "states (the default: the path follows the rough path's states) or inputs (the "
                             "projection of its inputs alone)",
                             s->fit_states);
  s->search_in_goal_frame = EitherWord(f, "search_frame", "goal", "scene", "a search frame",
                                       "goal (the default: the front end searches in a frame turned to the car's "
                                       "goal heading) or scene (the scenario's own axes)",
                                       s->search_in_goal_frame);
  const Field g = f["initial_guess"];
  if (g.defined() && g.IsScalar()) {
    if (g.String() != "auto") g.Fail("expected 'auto' or {shape: ..., speed_amplitude: ..., ...}");
    s->initial_guess.shape = "auto";
  } else if (g.defined()) {
    g.AllowOnly({"shape", "speed_amplitude", "steer_amplitude", "coefficients"});
    s->initial_guess.shape = g["shape"].String(s->initial_guess.shape);
    if (s->initial_guess.shape != "forward_backward_forward" && s->initial_guess.shape != "sinusoidal" &&
        s->initial_guess.shape != "zero" && s->initial_guess.shape != "auto") {
      g["shape"].Fail("unknown shape '" + s->initial_guess.shape +
                      "'; use auto, forward_backward_forward, sinusoidal or zero");
    }
    s->initial_guess.speed_amplitude = g["speed_amplitude"].Number(s->initial_guess.speed_amplitude);
    s->initial_guess.steer_amplitude = g["steer_amplitude"].Number(0.0) * u.angle;
    s->initial_guess.coefficients_file = g["coefficients"].String("");
  }
  s->stages = ReadStages(f["stages"], s->problem.obstacles, u.length);
}

// Bryson's rule weights 1/tolerance^2 (TrackingSpec::Weights) must be finite
// numbers, else the LQR of `simulate` fails on "Q_diag[0] = inf" although
// `plan` accepted the file: refuse here, naming the smallest tolerance that
// gives a finite weight.
void CheckTrackingWeights(const Field& tr, const Units& u, const TrackingSpec& k) {
  // Q and R, and P_N = terminal_factor Q for the position and angle weights
  // (an absurd terminal_factor is blamed itself, below).
  const double tf = k.terminal_factor > 1e6 ? 1.0 : std::max(1.0, k.terminal_factor);
  const double smallest_r = 1.0 / std::sqrt(std::numeric_limits<double>::max());
  const double smallest_q = 1.0 / std::sqrt(std::numeric_limits<double>::max() / tf);
  struct Tol {
    const char* key;
    double value, unit, smallest_si;
  };
  for (const Tol& t : {Tol{"position_tolerance", k.position_tolerance, u.length, smallest_q},
                       Tol{"angle_tolerance", k.angle_tolerance, u.angle, smallest_q},
                       Tol{"speed_tolerance", k.speed_tolerance, u.length, smallest_r},
                       Tol{"steer_rate_tolerance", k.steer_rate_tolerance, u.angle, smallest_r}}) {
    if (!(t.value >= t.smallest_si)) {
      std::ostringstream m;
      m.precision(3);
      m << t.value / t.unit << " gives an infinite LQR weight (1/tolerance^2, times terminal_factor); "
        << "the smallest accepted value is " << std::scientific << t.smallest_si / t.unit * 1.01;
      tr[t.key].Fail(m.str());
    }
  }
  const double largest_q = std::max(1.0 / (k.position_tolerance * k.position_tolerance),
                                    1.0 / (k.angle_tolerance * k.angle_tolerance));
  if (!std::isfinite(k.terminal_factor * largest_q)) {
    std::ostringstream m;
    m.precision(3);
    m << k.terminal_factor << " gives an infinite terminal weight; the largest accepted value is "
      << std::scientific << std::numeric_limits<double>::max() / largest_q * 0.99;
    tr["terminal_factor"].Fail(m.str());
  }
}

// The spacing of doubles at |v|.
double Spacing(double v) {
  const double c = std::abs(v);
  return std::nextafter(c, std::numeric_limits<double>::infinity()) - c;
}

// `is_start`: x is the start (else the goal).
void CheckEndpoint(const Scenario& s, const Eigen::VectorXd& x, const Field& f, bool is_start) {
  // Far from the origin a double's spacing outgrows the goal tolerance: the
  // plan converges in its frame centred on the start, but the path written
  // in these coordinates cannot end within the tolerance of the goal.
  const double tolerance = s.planner.goal_tolerance * s.problem.vehicle.params().wheelbase;
  for (int i = 0; i < 2; ++i) {
    const double spacing = Spacing(x[i]);
    if (spacing > 0.5 * tolerance) {
      std::ostringstream m;
      m.precision(3);
      m << (i == 0 ? "x" : "y") << " = " << x[i] / s.units.length
        << " is too far from the origin: doubles there are " << spacing / s.units.length
        << " apart, coarser than the goal tolerance (planner.goal_tolerance " << s.planner.goal_tolerance
        << " wheelbases = " << tolerance / s.units.length
        << "); subtract a reference point (e.g. the start's position) from every coordinate";
      f.Fail(m.str());
    }
  }
  // The same for a heading (the tolerance is in rad; the steering is bounded
  // by its limit).
  for (int i = StateIndex::Heading(0); i < x.size(); ++i) {
    const double spacing = Spacing(x[i]);
    if (spacing > 0.5 * s.planner.goal_tolerance) {
      std::ostringstream m;
      m.precision(3);
      m << "heading[" << i - StateIndex::Heading(0) << "] = "
        << x[i] / s.units.angle << " " << s.units.angle_name << " is " << std::abs(x[i]) / (2 * M_PI)
        << " turns: doubles there are " << spacing / s.units.angle << " " << s.units.angle_name
        << " apart, coarser than the goal tolerance (planner.goal_tolerance " << s.planner.goal_tolerance
        << " rad); give the heading within a few turns of "
        << (is_start ? "zero" : "the start's");
      f.Fail(m.str());
    }
  }
  // Headings are continuous: a trailer's given a whole turn off the body
  // ahead of it (179 and -179, each normalized alone) is jackknifed, and
  // the advice is the heading in the same turn, not to move it.
  for (int i = 1; i <= s.problem.vehicle.num_trailers(); ++i) {
    const double jk = Vehicle::Jackknife(x, i);
    const double within = std::remainder(jk, 2 * M_PI);
    if (std::abs(jk) > s.problem.JackknifeLimit(i) && std::abs(within) <= s.problem.JackknifeLimit(i)) {
      std::ostringstream m;
      m << "jackknife angle " << i << " = " << jk / s.units.angle << " " << s.units.angle_name
        << " exceeds its limit " << s.problem.JackknifeLimit(i) / s.units.angle << " " << s.units.angle_name
        << "; headings are continuous and heading[" << i << "] is "
        << std::abs(std::lround((jk - within) / (2 * M_PI))) << " whole turn(s) from heading[" << i - 1
        << "]: give it in the same turn, " << (x[StateIndex::Heading(i)] + (jk - within)) / s.units.angle << " "
        << s.units.angle_name;
      f.Fail(m.str());
    }
  }
  const PlanProblem in_units = s.problem.Scaled(1.0 / s.units.length);
  Eigen::VectorXd xu = x;
  xu.head(2) /= s.units.length;
  std::string why;
  try {
    why = DescribeViolation(in_units, xu, in_units.clearance_margin);
  } catch (const Error& e) {
    // The footprint polygon of the car at this pose could not be built (at
    // huge coordinates its corners round together).
    f.Fail(std::string("the vehicle's outline at this pose is not a valid polygon (") + e.what() +
           "); are the coordinates right? Keep them within about 1e6 of the origin");
  }
  if (!why.empty()) {
    f.Fail(why + "; move it, or relax the limit (planner.clearance_margin, limits, room)");
  }
}

Scenario Parse(const YAML::Node& root, const std::string& file) {
  Field top(root, file, "");
  if (!root.IsMap()) top.Fail("a scenario is a map with keys name, units, vehicle, start, goal, ...");
  top.AllowOnly({"name", "description", "units", "vehicle", "start", "goal", "limits", "room",
                 "obstacles", "planner", "trajectory", "tracking"});
  Scenario s;
  s.file = file;
  s.name = top["name"].String("scenario");
  s.units = ReadUnits(top["units"]);
  const Units& u = s.units;
  s.problem.vehicle = Vehicle(ReadVehicle(top.Required("vehicle"), u));
  const int bodies = s.problem.vehicle.num_bodies();
  s.problem.start = ReadState(top.Required("start"), u, bodies);
  s.problem.goal = ReadState(top.Required("goal"), u, bodies);
  const Field lim = top.Required("limits");
  lim.AllowOnly({"steer", "jackknife"});
  const double steer = lim.Required("steer").Number();
  if (!(steer > 0) || steer * u.angle >= M_PI / 2) {
    lim["steer"].Fail("the steering limit must be in (0, 90) degrees, got " + std::to_string(steer));
  }
  s.problem.steer_limit = steer * u.angle;
  if (lim.Has("jackknife")) {
    const std::vector<double> jk = lim["jackknife"].Numbers();
    if (static_cast<int>(jk.size()) != s.problem.vehicle.num_trailers()) {
      lim["jackknife"].Fail("expected one limit per trailer (" +
                            std::to_string(s.problem.vehicle.num_trailers()) + "), got " +
                            std::to_string(jk.size()));
    }
    for (double j : jk) {
      if (!(j > 0) || j * u.angle >= M_PI) lim["jackknife"].Fail("each jackknife limit must be in (0, 180) degrees");
      s.problem.jackknife_limits.push_back(j * u.angle);
    }
  } else if (s.problem.vehicle.num_trailers() > 0) {
    lim.Fail("missing 'jackknife': give one limit per trailer");
  }
  const Field room = top["room"];
  if (room.defined()) {
    room.AllowOnly({"box", "polygon"});
    try {
      s.problem.room = ReadConvex(room, u);
    } catch (const Error& e) {
      // The room is one convex polygon (obstacles may be unions of pieces):
      // "split it into convex pieces" is not a fix here.
      std::string what = e.what();
      const std::string split = "split it into convex pieces";
      const size_t at = what.find(split);
      if (at == std::string::npos) throw;
      what.replace(at, split.size(),
                   "the room must be one convex polygon: give its convex hull (or a convex part) as the room "
                   "and the parts outside the free space as obstacles");
      throw Error(what);
    }
  }
  const Field obs = top["obstacles"];
  if (obs.defined()) {
    if (!obs.IsSequence()) obs.Fail("expected a list of obstacles");
    for (size_t i = 0; i < obs.size(); ++i) {
      const Field o = obs[i];
      o.AllowOnly({"name", "box", "polygon", "pieces"});
      Obstacle ob;
      ob.name = o["name"].String("obstacle" + std::to_string(i + 1));
      for (const Obstacle& other : s.problem.obstacles) {
        if (other.name == ob.name) o["name"].Fail("two obstacles are named '" + ob.name + "'; names must be unique");
      }
      if (o.Has("pieces")) {
        const Field p = o["pieces"];
        if (!p.IsSequence() || p.size() == 0) p.Fail("expected a list of convex pieces (box or polygon)");
        for (size_t j = 0; j < p.size(); ++j) {
          p[j].AllowOnly({"box", "polygon"});
          ob.pieces.push_back(ReadConvex(p[j], u));
        }
      } else {
        ob.pieces.push_back(ReadConvex(o, u));
      }
      s.problem.obstacles.push_back(ob);
    }
  }
  const Field planner = top["planner"];
  if (planner.defined()) {
    ReadPlanner(planner, u, &s);
  } else {
    s.problem.clearance_margin = DefaultClearanceMargin(s.problem.vehicle);
    s.stages.push_back(PlanStage{});
  }
  const Field traj = top["trajectory"];
  if (traj.line() > 0) s.field_lines["trajectory"] = traj.line();
  if (traj.defined()) {
    traj.AllowOnly({"max_speed", "min_speed", "ramp_fraction", "set_point_interval", "max_steer_rate",
                    "retiming", "max_acceleration", "max_jackknife_rate"});
    TrajectoryOptions& t = s.trajectory;
    if (traj.Has("retiming")) {
      const std::string r = traj["retiming"].String();
      if (r != "time_optimal" && r != "uniform") {
        traj["retiming"].Fail("'" + r + "' is not a retiming; use time_optimal (fastest under every limit) or "
                              "uniform (the paper's one stretch)");
      }
      t.retiming = r == "uniform" ? Retiming::kUniform : Retiming::kTimeOptimal;
    }
    if (traj.Has("max_acceleration")) t.max_acceleration = Positive(traj["max_acceleration"], u.length);
    if (traj.Has("max_jackknife_rate")) t.max_jackknife_rate = Positive(traj["max_jackknife_rate"], u.angle);
    if (traj.Has("max_speed")) t.max_speed = Positive(traj["max_speed"], u.length);
    if (traj.Has("min_speed")) t.min_speed = NonNegative(traj["min_speed"], u.length);
    t.ramp_fraction = traj["ramp_fraction"].Number(t.ramp_fraction);
    if (traj.Has("set_point_interval")) t.set_point_interval = Positive(traj["set_point_interval"], 1.0);
    if (traj.Has("max_steer_rate")) t.max_steer_rate = Positive(traj["max_steer_rate"], u.angle);
    try {
      t.Validate();
    } catch (const Error& e) {
      traj.Fail(e.what());
    }
  }
  const Field tr = top["tracking"];
  if (tr.defined()) {
    tr.AllowOnly({"position_tolerance", "angle_tolerance", "speed_tolerance", "steer_rate_tolerance",
                  "terminal_factor"});
    TrackingSpec& k = s.tracking;
    if (tr.Has("position_tolerance")) k.position_tolerance = Positive(tr["position_tolerance"], u.length);
    if (tr.Has("angle_tolerance")) k.angle_tolerance = Positive(tr["angle_tolerance"], u.angle);
    if (tr.Has("speed_tolerance")) k.speed_tolerance = Positive(tr["speed_tolerance"], u.length);
    if (tr.Has("steer_rate_tolerance")) k.steer_rate_tolerance = Positive(tr["steer_rate_tolerance"], u.angle);
    if (tr.Has("terminal_factor")) k.terminal_factor = NonNegative(tr["terminal_factor"], 1.0);
    CheckTrackingWeights(tr, u, k);
  }
  CheckEndpoint(s, s.problem.start, top["start"], true);
  CheckEndpoint(s, s.problem.goal, top["goal"], false);
  return s;
}

}  // namespace

Scenario ParseScenario(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    std::ostringstream m;
    m << file << ":" << e.mark.line + 1 << ": not valid YAML: " << e.msg;
    // YAML forbids tabs in indentation; yaml-cpp says only "illegal map
    // value" or the like.
    std::istringstream lines(text);
    std::string line;
    for (int k = 0; std::getline(lines, line); ++k) {
      const size_t first = line.find_first_not_of(" \t");
      if (first != std::string::npos && line.find('\t') < first) {
        m << " (line " << k + 1 << " is indented with a tab; YAML indents with spaces only)";
        break;
      }
    }
    throw Error(m.str());
  }
  CheckKeys(root, file);
  return Parse(root, file);
}

Scenario LoadScenario(const std::string& file) {
  // ReadText refuses a directory (else "a scenario is a map") and caps the
  // size (a scenario that is /dev/zero would be read forever).
  return ParseScenario(ReadText(file), file);
}

Eigen::VectorXd InitialCoefficients(const Scenario& s) {
  if (!s.initial_guess.coefficients_file.empty()) {
    std::string path = s.initial_guess.coefficients_file;
    if (!path.empty() && path[0] != '/') {
      const auto slash = s.file.find_last_of('/');
      if (slash != std::string::npos) path = s.file.substr(0, slash + 1) + path;
    }
    return ReadCoefficientsCsv(path, s.planner.num_terms);
  }
  const std::string shape = s.initial_guess.shape == "auto" ? "forward_backward_forward" : s.initial_guess.shape;
  return InitialGuess(shape, s.planner.num_terms, s.initial_guess.speed_amplitude,
                      s.initial_guess.steer_amplitude, s.planner.basis);
}

bool HasGivenGuess(const Scenario& s) {
  return !s.initial_guess.coefficients_file.empty() || s.initial_guess.shape != "auto";
}

LqrWeights TrackingSpec::Weights(int state_dim) const {
  LqrWeights w;
  w.Q_diag = Eigen::VectorXd::Constant(state_dim, 1.0 / (angle_tolerance * angle_tolerance));
  w.Q_diag[StateIndex::kX] = w.Q_diag[StateIndex::kY] = 1.0 / (position_tolerance * position_tolerance);
  w.R_diag.resize(2);
  w.R_diag[InputIndex::kSpeed] = 1.0 / (speed_tolerance * speed_tolerance);
  w.R_diag[InputIndex::kSteerRate] = 1.0 / (steer_rate_tolerance * steer_rate_tolerance);
  w.P_N_diag = terminal_factor * w.Q_diag;
  return w;
}

Eigen::VectorXd StateToScenario(const Units& u, const Eigen::VectorXd& x) {
  Eigen::VectorXd out = x;
  out.head(2) /= u.length;
  return out;
}

}  // namespace cartrailer::io
