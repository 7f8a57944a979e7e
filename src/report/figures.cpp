#include "cartrailer/report/figures.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "cartrailer/model/error.h"
#include "cartrailer/model/geometry.h"
#include "cartrailer/report/svg_plot.h"

namespace cartrailer::report {

namespace {

constexpr double kDeg = 180.0 / M_PI;

// One colour per plotted quantity; desired and actual share it.
const char* kColorX = "#1f77b4";
const char* kColorY = "#d62728";
const char* kColorSteer = "#2ca02c";
const char* kColorHeading = "#9467bd";
const char* kColorJackknife[] = {"#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
const char* kColorCarStroke = "#1f4e9c";
const char* kColorCarFill = "#6fa8dc";
const char* kColorTrailerStroke = "#8a4b08";
const char* kColorTrailerFill = "#f6b26b";

std::string LengthUnit(const RunData& run) { return run.scenario.units.length_name; }

std::string TimeLabel(const StateHistory& h) { return h.timed ? "t (s)" : "s (path variable)"; }

std::string Caption(const StateHistory& h) {
  return h.has_actual() ? "solid = actual, dotted = desired"
                        : "dotted = planned path (no tracking log in this run)";
}

std::vector<double> Col(const Eigen::MatrixXd& m, int j, double scale = 1.0) {
  std::vector<double> v(m.rows());
  for (int i = 0; i < m.rows(); ++i) v[i] = m(i, j) * scale;
  return v;
}

std::vector<double> JackknifeCol(const Eigen::MatrixXd& m, int trailer) {
  std::vector<double> v(m.rows());
  for (int i = 0; i < m.rows(); ++i) v[i] = Vehicle::Jackknife(m.row(i).transpose(), trailer) * kDeg;
  return v;
}

// The desired (dotted) and, when tracked, the actual (solid) series of one
// quantity.
void AddPair(const StateHistory& h, const std::string& name, const std::string& color,
             const std::vector<double>& desired, const std::vector<double>& actual,
             std::vector<LineSeries>* out) {
  out->push_back({name + (h.has_actual() ? " desired" : " (plan)"), h.time, desired, color, true});
  if (h.has_actual()) out->push_back({name + " actual", h.time, actual, color, false});
}

Eigen::VectorXd Row(const Eigen::MatrixXd& m, int i) { return m.row(i).transpose(); }

}  // namespace

std::vector<std::array<Eigen::Vector2d, 4>> BodyPolygons(const Vehicle& vehicle, const Eigen::VectorXd& x) {
  Require(x.size() == vehicle.state_dim(), "body polygons: state has " + std::to_string(x.size()) +
                                               " components, the vehicle needs " +
                                               std::to_string(vehicle.state_dim()));
  std::vector<Pose> poses;
  vehicle.BodyPoses(x, &poses, nullptr);
  std::vector<std::array<Eigen::Vector2d, 4>> out;
  for (int b = 0; b < vehicle.num_bodies(); ++b) out.push_back(FootprintCorners(poses[b], vehicle.BodyFootprint(b)));
  return out;
}

std::vector<int> DirectionChanges(const Eigen::MatrixXd& states, double min_travel) {
  std::vector<int> out;
  int direction = 0;       // +1 forward, -1 backward, 0 not yet known
  double travelled = 0.0;  // in the current direction since it was set
  double pending = 0.0;    // signed travel against the current direction
  int pending_start = -1;
  for (int i = 1; i < states.rows(); ++i) {
    const double h = states(i - 1, StateIndex::Heading(0));
    const double d = (states(i, StateIndex::kX) - states(i - 1, StateIndex::kX)) * std::cos(h) +
                     (states(i, StateIndex::kY) - states(i - 1, StateIndex::kY)) * std::sin(h);
    if (d == 0.0) continue;
    const int sign = d > 0 ? 1 : -1;
    if (direction == 0) {
      direction = sign;
      travelled = std::abs(d);
      continue;
    }
    if (sign == direction) {
      travelled += std::abs(d) + pending;  // jitter against the direction is ignored
      pending = 0.0;
      pending_start = -1;
      continue;
    }
    if (pending_start < 0) pending_start = i - 1;
    pending += std::abs(d);
    if (pending >= min_travel) {
      if (travelled >= min_travel) out.push_back(pending_start);
      direction = sign;
      travelled = pending;
      pending = 0.0;
      pending_start = -1;
    }
  }
  return out;
}

std::vector<int> KeyPoses(const Eigen::MatrixXd& states, double min_separation, int max_poses) {
  const int n = static_cast<int>(states.rows());
  Require(n > 0, "key poses: no states");
  std::vector<int> chosen{0};
  if (n > 1) chosen.push_back(n - 1);
  auto far_enough = [&](int i) {
    for (int c : chosen) {
      const double d = std::hypot(states(i, StateIndex::kX) - states(c, StateIndex::kX),
                                  states(i, StateIndex::kY) - states(c, StateIndex::kY));
      if (d < min_separation) return false;
    }
    return true;
  };
  std::vector<int> candidates;
  Eigen::Index i;
  states.col(StateIndex::kX).minCoeff(&i), candidates.push_back(static_cast<int>(i));
  states.col(StateIndex::kX).maxCoeff(&i), candidates.push_back(static_cast<int>(i));
  states.col(StateIndex::kY).minCoeff(&i), candidates.push_back(static_cast<int>(i));
  states.col(StateIndex::kY).maxCoeff(&i), candidates.push_back(static_cast<int>(i));
  for (int c : DirectionChanges(states, 0.05 * min_separation)) candidates.push_back(c);
  for (int c : candidates) {
    if (static_cast<int>(chosen.size()) >= max_poses) break;
    if (far_enough(c)) chosen.push_back(c);
  }
  std::sort(chosen.begin(), chosen.end());
  chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
  return chosen;
}

std::string XyFigure(const RunData& run, const StateHistory& h) {
  const Vehicle& vehicle = run.problem.vehicle;
  const std::string unit = LengthUnit(run);
  MapFigure f;
  f.title = run.scenario.name + ": path of the car's rear-axle midpoint";
  f.x_label = "x (" + unit + ")";
  f.y_label = "y (" + unit + ")";
  if (run.problem.room) {
    f.polygons.push_back({run.problem.room->vertices(), "room", "#000", "none", 1.0, 2.0, "room"});
  }
  for (const Obstacle& o : run.problem.obstacles) {
    for (const ConvexPolygon& piece : o.pieces)
      f.polygons.push_back({piece.vertices(), "obstacle", "#444", "#9e9e9e", 0.7, 1.2, o.name});
  }
  // The vehicle at its key poses, drawn from the actual state when tracked.
  const Eigen::MatrixXd& drawn = h.has_actual() ? h.actual : PlanStates(run);
  for (int k : KeyPoses(drawn, 0.5 * vehicle.params().wheelbase)) {
    const auto polys = BodyPolygons(vehicle, Row(drawn, k));
    for (size_t b = 0; b < polys.size(); ++b) {
      const bool car = b == 0;
      f.polygons.push_back({std::vector<Eigen::Vector2d>(polys[b].begin(), polys[b].end()), "body",
                            car ? kColorCarStroke : kColorTrailerStroke, car ? kColorCarFill : kColorTrailerFill,
                            0.25, 1.2, car ? "car" : "trailer " + std::to_string(b)});
    }
  }
  f.polygon_legend.push_back({"car", kColorCarStroke, kColorCarFill});
  if (vehicle.num_trailers() > 0) f.polygon_legend.push_back({"trailer", kColorTrailerStroke, kColorTrailerFill});
  if (!run.problem.obstacles.empty()) f.polygon_legend.push_back({"obstacle", "#444", "#9e9e9e"});

  const Eigen::MatrixXd plan = PlanStates(run);
  f.paths.push_back({h.has_actual() ? "desired path" : "planned path", Col(plan, StateIndex::kX),
                     Col(plan, StateIndex::kY), kColorX, true, 1.8});
  if (h.has_actual())
    f.paths.push_back({"actual path", Col(h.actual, StateIndex::kX), Col(h.actual, StateIndex::kY), "#111", false, 1.6});
  for (int c : DirectionChanges(plan, 1e-3 * vehicle.params().wheelbase))
    f.markers.push_back({plan.row(c).head<2>().transpose(), "circle", "#ff7f0e", 3.0, "cusp"});
  f.markers.push_back({run.problem.start.head<2>(), "circle", "#111", 6.0, "start (o)"});
  f.markers.push_back({run.problem.goal.head<2>(), "cross", "#111", 6.0, "goal (x)"});
  f.caption = Caption(h) + "; vehicle drawn to scale at the start, the goal and the extreme points";
  return MapSvg(f);
}

std::string PositionFigure(const RunData& run, const StateHistory& h) {
  ChartPanel p;
  p.title = h.timed ? "Position against time" : "Position along the path";
  p.x_label = TimeLabel(h);
  p.y_label = "position (" + LengthUnit(run) + ")";
  AddPair(h, "x", kColorX, Col(h.desired, StateIndex::kX), h.has_actual() ? Col(h.actual, StateIndex::kX) : std::vector<double>{}, &p.series);
  AddPair(h, "y", kColorY, Col(h.desired, StateIndex::kY), h.has_actual() ? Col(h.actual, StateIndex::kY) : std::vector<double>{}, &p.series);
  return ChartSvg({p}, Caption(h), 760, 420);
}

std::string SteerHeadingFigure(const RunData& run, const StateHistory& h) {
  ChartPanel steer;
  steer.title = "Steering angle";
  steer.x_label = TimeLabel(h);
  steer.y_label = "steer (deg)";
  AddPair(h, "steer", kColorSteer, Col(h.desired, StateIndex::kSteer, kDeg),
          h.has_actual() ? Col(h.actual, StateIndex::kSteer, kDeg) : std::vector<double>{}, &steer.series);
  if (std::isfinite(run.problem.steer_limit)) {
    steer.guides = {-run.problem.steer_limit * kDeg, run.problem.steer_limit * kDeg};
    steer.guide_label = "limit";
  }
  ChartPanel heading;
  heading.title = "Car orientation";
  heading.x_label = TimeLabel(h);
  heading.y_label = "heading (deg)";
  AddPair(h, "heading", kColorHeading, Col(h.desired, StateIndex::Heading(0), kDeg),
          h.has_actual() ? Col(h.actual, StateIndex::Heading(0), kDeg) : std::vector<double>{}, &heading.series);
  return ChartSvg({steer, heading}, Caption(h));
}

std::string JackknifeFigure(const RunData& run, const StateHistory& h) {
  const int n = run.problem.vehicle.num_trailers();
  Require(n > 0, "jackknife figure: the vehicle has no trailers");
  std::vector<ChartPanel> panels;
  for (int i = 1; i <= n; ++i) {
    ChartPanel p;
    p.title = "Jackknife angle " + std::to_string(i) + " (" + (i == 1 ? std::string("car") : "trailer " + std::to_string(i - 1)) +
              " - trailer " + std::to_string(i) + ")";
    p.x_label = TimeLabel(h);
    p.y_label = "jackknife " + std::to_string(i) + " (deg)";
    AddPair(h, "jackknife " + std::to_string(i), kColorJackknife[(i - 1) % 4], JackknifeCol(h.desired, i),
            h.has_actual() ? JackknifeCol(h.actual, i) : std::vector<double>{}, &p.series);
    const double limit = run.problem.JackknifeLimit(i);
    if (std::isfinite(limit)) {
      p.guides = {-limit * kDeg, limit * kDeg};
      p.guide_label = "limit";
    }
    panels.push_back(p);
  }
  return ChartSvg(panels, Caption(h));
}

std::string CalibrationFigure(const CsvTable& c) {
  ChartPanel p;
  p.title = "Steering calibration function";
  p.x_label = "virtual steering angle x3 (deg)";
  p.y_label = "S_l / S_r (ratio)";
  p.series.push_back({"S_l/S_r", c.Column("steer_deg"), c.Column("ratio"), "#1f77b4", false, 1.8});
  return ChartSvg({p}, "ratio of the distances travelled by the left and right front wheels", 640, 440);
}

std::vector<std::pair<std::string, std::string>> RunFigures(const RunData& run) {
  const StateHistory h = Histories(run);
  std::vector<std::pair<std::string, std::string>> out;
  out.emplace_back("fig_xy.svg", XyFigure(run, h));
  out.emplace_back("fig_xy_time.svg", PositionFigure(run, h));
  out.emplace_back("fig_steer_heading.svg", SteerHeadingFigure(run, h));
  if (run.problem.vehicle.num_trailers() > 0) out.emplace_back("fig_jackknife.svg", JackknifeFigure(run, h));
  if (run.calibration) out.emplace_back("fig_calibration.svg", CalibrationFigure(*run.calibration));
  return out;
}

}  // namespace cartrailer::report
