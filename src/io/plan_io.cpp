#include "io/plan_io.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/scenario.h"
#include "model/error.h"

namespace cartrailer::io {

void OutputSet::Add(const std::string& name, std::string contents) {
  files_.emplace_back(name, std::move(contents));
}

void OutputSet::Commit(const std::string& dir) const {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the output directory: " + ec.message());
  std::vector<std::pair<fs::path, fs::path>> moves;
  for (const auto& [name, contents] : files_) {
    const fs::path tmp = fs::path(dir) / ("." + name + ".tmp");
    std::ofstream out(tmp, std::ios::binary);
    out << contents;
    out.close();
    if (!out) {
      for (const auto& m : moves) fs::remove(m.first, ec);
      fs::remove(tmp, ec);
      throw Error((fs::path(dir) / name).string() + ": cannot write the file");
    }
    moves.emplace_back(tmp, fs::path(dir) / name);
  }
  for (const auto& [tmp, final_path] : moves) {
    fs::rename(tmp, final_path, ec);
    if (ec) throw Error(final_path.string() + ": cannot move into place: " + ec.message());
  }
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the file; check the path");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

namespace {
std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}
}  // namespace

std::string PathCsv(const Scenario& s, const PlanResult& r) {
  std::ostringstream out;
  const int bodies = s.problem.vehicle.num_bodies();
  out << "s,x,y,steer";
  for (int b = 0; b < bodies; ++b) out << ",heading" << b;
  out << ",u1,u2\n";
  const int N = static_cast<int>(r.nodes.cols()) - 1;
  for (int k = 0; k <= N; ++k) {
    out << Num(static_cast<double>(k) / N);
    out << "," << Num(r.nodes(StateIndex::kX, k) / s.units.length);
    out << "," << Num(r.nodes(StateIndex::kY, k) / s.units.length);
    out << "," << Num(r.nodes(StateIndex::kSteer, k));
    for (int b = 0; b < bodies; ++b) out << "," << Num(r.nodes(StateIndex::Heading(b), k));
    out << "," << Num(r.inputs(InputIndex::kSpeed, k) / s.units.length);
    out << "," << Num(r.inputs(InputIndex::kSteerRate, k)) << "\n";
  }
  return out.str();
}

std::string CoefficientsCsv(const PlanResult& r) {
  std::ostringstream out;
  const int M = static_cast<int>(r.coefficients.size()) / 2;
  out << "term,speed,steer_rate\n";
  for (int i = 0; i < M; ++i) {
    out << i << "," << Num(r.coefficients[i]) << "," << Num(r.coefficients[M + i]) << "\n";
  }
  return out.str();
}

Eigen::VectorXd ReadCoefficientsCsv(const std::string& path, int num_terms) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open the coefficients file; check the path");
  std::string line;
  std::getline(in, line);
  if (line.rfind("term,speed,steer_rate", 0) != 0) {
    throw Error(path + ":1: expected the header 'term,speed,steer_rate' (a coefficients.csv of cartrailer plan)");
  }
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(2 * num_terms);
  int row = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    ++row;
    std::istringstream ls(line);
    std::string a, b, c;
    if (!std::getline(ls, a, ',') || !std::getline(ls, b, ',') || !std::getline(ls, c, ',')) {
      throw Error(path + ":" + std::to_string(row + 1) + ": expected term,speed,steer_rate");
    }
    int term;
    double vs, vr;
    try {
      term = std::stoi(a);
      vs = std::stod(b);
      vr = std::stod(c);
    } catch (const std::exception&) {
      throw Error(path + ":" + std::to_string(row + 1) + ": expected numbers, got '" + line + "'");
    }
    if (!std::isfinite(vs) || !std::isfinite(vr)) {
      throw Error(path + ":" + std::to_string(row + 1) + ": coefficients must be finite");
    }
    if (term < 0) throw Error(path + ":" + std::to_string(row + 1) + ": negative term index");
    // A file with fewer terms pads with zeros; extra terms are truncated.
    if (term < num_terms) {
      lambda[term] = vs;
      lambda[num_terms + term] = vr;
    }
  }
  if (row == 0) throw Error(path + ": no coefficients in the file");
  return lambda;
}

PathCheck CheckPlan(const Scenario& s, const PlanResult& r) {
  Eigen::MatrixXd all(r.nodes.rows(), r.nodes.cols() + r.midpoints.cols());
  all << r.nodes, r.midpoints;
  return CheckPath(s.problem, all);
}

int CountCusps(const PlanResult& r) {
  int cusps = 0;
  int sign = 0;
  const double scale = r.inputs.row(InputIndex::kSpeed).cwiseAbs().maxCoeff();
  for (int k = 0; k < r.inputs.cols(); ++k) {
    const double v = r.inputs(InputIndex::kSpeed, k);
    if (std::abs(v) <= 1e-9 * scale) continue;
    const int sg = v > 0 ? 1 : -1;
    if (sign != 0 && sg != sign) ++cusps;
    sign = sg;
  }
  return cusps;
}

double PathLength(const PlanResult& r) {
  const auto xy = [](const Eigen::MatrixXd& m, Eigen::Index k) {
    return Eigen::Vector2d(m(StateIndex::kX, k), m(StateIndex::kY, k));
  };
  double length = 0.0;
  for (Eigen::Index k = 0; k + 1 < r.nodes.cols(); ++k) {
    if (k < r.midpoints.cols()) {
      length += (xy(r.midpoints, k) - xy(r.nodes, k)).norm() + (xy(r.nodes, k + 1) - xy(r.midpoints, k)).norm();
    } else {
      length += (xy(r.nodes, k + 1) - xy(r.nodes, k)).norm();
    }
  }
  return length;
}

nlohmann::json PlanJson(const Scenario& s, const PlanResult& r, const PathCheck& c) {
  using nlohmann::json;
  const double L = s.units.length;
  const double A = s.units.angle;
  json j;
  j["scenario"] = s.name;
  j["status"] = ToString(r.status);
  j["converged"] = r.status == PlanStatus::kConverged;
  j["best_iterate"] = r.status != PlanStatus::kConverged;
  j["iterations"] = r.iterations;
  j["wall_time_ms"] = r.wall_time_ms;
  j["units"] = {{"length", s.units.length_name}, {"angle", s.units.angle_name}};
  j["goal_error"] = r.goal_error_position / L;
  j["goal_error_angle"] = r.goal_error_angle / A;
  const double margin = s.problem.clearance_margin;
  const double vio = std::max({0.0, c.steer_excess / A, c.jackknife_excess / A,
                               (margin - c.min_clearance) / L});
  j["max_violation"] = vio;
  j["min_clearance"] = c.min_clearance / L;
  j["min_wall_clearance"] = c.min_wall_clearance < 1e299 ? json(c.min_wall_clearance / L) : json(nullptr);
  j["min_obstacle_clearance"] =
      c.min_obstacle_clearance < 1e299 ? json(c.min_obstacle_clearance / L) : json(nullptr);
  j["clearance_margin"] = margin / L;
  j["collided"] = c.collided;
  j["max_steer"] = r.nodes.row(StateIndex::kSteer).cwiseAbs().maxCoeff() / A;
  j["cusps"] = CountCusps(r);
  j["path_length"] = PathLength(r) / L;
  j["fourier_terms"] = r.coefficients.size() / 2;
  j["steps"] = r.nodes.cols() - 1;
  json stages = json::array();
  for (const StageResult& st : r.stages) {
    json js;
    js["name"] = st.name;
    js["status"] = ToString(st.status);
    js["iterations"] = st.iterations;
    js["wall_time_ms"] = st.wall_time_ms;
    json res = json::array(), vio_h = json::array(), goal = json::array(), step = json::array();
    for (const IterationRecord& it : st.history) {
      res.push_back(it.residual_norm);
      vio_h.push_back(it.violation);
      goal.push_back(it.goal_error);
      step.push_back(it.step);
    }
    js["residual_norm"] = res;
    js["violation"] = vio_h;
    js["goal_error"] = goal;
    js["step"] = step;
    stages.push_back(js);
  }
  j["stages"] = stages;
  json attempts = json::array();
  for (const PlanAttempt& a : r.attempts) {
    attempts.push_back({{"kind", a.kind}, {"status", ToString(a.status)}, {"iterations", a.iterations},
                        {"wall_time_ms", a.wall_time_ms}, {"detail", a.detail}});
  }
  j["attempts"] = attempts;
  j["front_end"] = {{"searches", r.front_end.runs},
                    {"found", r.front_end.found},
                    {"nodes_expanded", r.front_end.nodes_expanded},
                    {"wall_time_ms", r.front_end.wall_time_ms},
                    {"status", r.front_end.last_status}};
  if (!r.message.empty()) j["message"] = r.message;
  return j;
}

std::string Summary(const Scenario& s, const PlanResult& r, const PathCheck& c) {
  std::ostringstream m;
  m << s.name << ": " << ToString(r.status) << (r.status == PlanStatus::kConverged ? "" : " (best iterate written)")
    << " in " << r.iterations << " iterations, " << Num(r.wall_time_ms) << " ms; goal error "
    << Num(r.goal_error_position / s.units.length) << " " << s.units.length_name << ", min clearance "
    << Num(c.min_clearance / s.units.length) << " " << s.units.length_name << ", " << CountCusps(r)
    << " cusps";
  if (r.status != PlanStatus::kConverged && !r.stages.empty() && !r.stages.back().history.empty()) {
    double best = 1e300;
    for (const IterationRecord& it : r.stages.back().history) best = std::min(best, it.residual_norm);
    m << "; NOT CONVERGED: best residual norm " << Num(best) << ", max violation "
      << Num(PlanJson(s, r, c)["max_violation"].get<double>()) << " (see plan.json)";
    if (!r.message.empty()) m << ": " << r.message;
  }
  return m.str();
}

}  // namespace cartrailer::io
