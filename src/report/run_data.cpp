#include "cartrailer/report/run_data.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "cartrailer/io/plan_io.h"
#include "cartrailer/model/error.h"

namespace cartrailer::report {

namespace fs = std::filesystem;

namespace {

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    cells.push_back(Trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

std::string Where(const std::string& file, int line) { return file + ":" + std::to_string(line) + ": "; }

// Reads `name` from the run directory when it exists; nullopt otherwise.
std::optional<std::string> ReadOptional(const fs::path& dir, const std::string& name) {
  const fs::path p = dir / name;
  if (!fs::exists(p)) return std::nullopt;
  return io::ReadText(p.string(), io::kMaxRunFileBytes);
}

// Deeper than any file plan or simulate writes (3 levels), and shallow
// enough for the report's recursive walks of the tree (FlattenRows,
// json::dump): a summary.json of a million nested objects overflowed the
// stack (found by tests/fuzz/report_fuzz.cpp).
constexpr int kMaxJsonDepth = 64;

nlohmann::json ParseJsonObject(const std::string& text, const std::string& file) {
  nlohmann::json j;
  // The parser itself keeps its own stack; the callback sees each value's depth.
  const auto depth_check = [&](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
    if (depth > kMaxJsonDepth) {
      throw Error(file + ": nested deeper than " + std::to_string(kMaxJsonDepth) +
                  " levels; regenerate it with cartrailer plan/simulate");
    }
    return true;
  };
  try {
    j = nlohmann::json::parse(text, depth_check);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number beyond a double (1e400).
    throw Error(file + ": not valid JSON (" + std::string(e.what()) +
                "); regenerate it with cartrailer plan/simulate");
  }
  if (!j.is_object()) throw Error(file + ": expected a JSON object at the top level");
  return j;
}

// An array of numbers (null allowed: a value the planner could not compute).
void CheckNumberArray(const nlohmann::json& stage, const std::string& key, const std::string& where) {
  if (!stage.contains(key)) return;
  const nlohmann::json& a = stage[key];
  if (!a.is_array()) throw Error(where + "." + key + ": expected an array of numbers per iteration");
  for (size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_number() && !a[i].is_null())
      throw Error(where + "." + key + "[" + std::to_string(i) + "]: expected a number, got " + a[i].dump());
  }
}

void CheckPlanJson(const nlohmann::json& j, const std::string& file) {
  if (!j.contains("status") || !j["status"].is_string())
    throw Error(file + ": status: missing or not a string; regenerate it with cartrailer plan");
  if (!j.contains("stages") || !j["stages"].is_array())
    throw Error(file + ": stages: missing or not an array; regenerate it with cartrailer plan");
  for (size_t k = 0; k < j["stages"].size(); ++k) {
    const nlohmann::json& st = j["stages"][k];
    const std::string where = file + ": stages[" + std::to_string(k) + "]";
    if (!st.is_object()) throw Error(where + ": expected an object");
    if (!st.contains("name") || !st["name"].is_string()) throw Error(where + ".name: missing or not a string");
    for (const char* key : {"residual_norm", "violation", "goal_error", "step"})
      CheckNumberArray(st, key, where);
  }
}

// The state column names of the vehicle: x, y, steer, heading0, ...
void RequireColumns(const CsvTable& t, const std::vector<std::string>& names, const std::string& why) {
  for (const std::string& n : names) {
    if (t.Find(n) < 0)
      throw Error(t.file + ": header: missing column '" + n + "' (" + why + ")");
  }
}

void RequireIncreasing(const CsvTable& t, const std::string& name, bool strictly) {
  const std::vector<double>& v = t.Column(name);
  for (size_t i = 1; i < v.size(); ++i) {
    if (strictly ? !(v[i] > v[i - 1]) : !(v[i] >= v[i - 1]))
      throw Error(Where(t.file, static_cast<int>(i) + 2) + name + ": " + std::to_string(v[i]) +
                  " does not increase from the previous row's " + std::to_string(v[i - 1]) +
                  "; the rows must be in " + name + " order");
  }
}

Eigen::MatrixXd StateMatrix(const CsvTable& t, const std::vector<std::string>& names,
                            const std::string& suffix) {
  Eigen::MatrixXd m(t.rows(), static_cast<int>(names.size()));
  for (size_t j = 0; j < names.size(); ++j) {
    const std::vector<double>& c = t.Column(names[j] + suffix);
    for (int i = 0; i < t.rows(); ++i) m(i, static_cast<int>(j)) = c[i];
  }
  return m;
}

}  // namespace

int CsvTable::Find(const std::string& name) const {
  for (size_t j = 0; j < names.size(); ++j)
    if (names[j] == name) return static_cast<int>(j);
  return -1;
}

const std::vector<double>& CsvTable::Column(const std::string& name) const {
  const int j = Find(name);
  if (j < 0) throw Error(file + ": header: missing column '" + name + "'");
  return columns[j];
}

CsvTable ParseCsv(const std::string& text, const std::string& file) {
  CsvTable t;
  t.file = file;
  size_t pos = 0;
  int line_no = 0;
  bool header = true;
  while (pos <= text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string line = Trim(text.substr(pos, end - pos));
    pos = end + 1;
    ++line_no;
    if (line.empty()) {
      if (pos > text.size()) break;
      continue;
    }
    const std::vector<std::string> cells = SplitCells(line);
    if (header) {
      std::set<std::string> seen;
      for (const std::string& c : cells) {
        if (c.empty()) throw Error(Where(file, line_no) + "header: empty column name");
        if (!seen.insert(c).second) throw Error(Where(file, line_no) + "header: column '" + io::Printable(c) + "' appears twice");
      }
      t.names = cells;
      t.columns.assign(cells.size(), {});
      header = false;
      continue;
    }
    if (cells.size() != t.names.size())
      throw Error(Where(file, line_no) + "has " + std::to_string(cells.size()) + " cells but the header has " +
                  std::to_string(t.names.size()) + " columns");
    for (size_t j = 0; j < cells.size(); ++j) {
      const char* begin = cells[j].c_str();
      char* stop = nullptr;
      errno = 0;
      const double v = std::strtod(begin, &stop);
      if (cells[j].empty() || *stop != '\0' || !std::isfinite(v))
        throw Error(Where(file, line_no) + io::Printable(t.names[j]) + ": '" + io::Printable(cells[j]) +
                    "' is not a finite number; every cell must be one");
      t.columns[j].push_back(v);
    }
  }
  if (header) throw Error(file + ": empty; expected a header row and data rows");
  if (t.rows() == 0) throw Error(file + ": has a header but no data rows");
  return t;
}

RunData LoadRun(const std::string& dir) {
  const fs::path d(dir);
  if (!fs::is_directory(d)) throw Error(dir + ": not a directory; pass the -o DIR of cartrailer plan or simulate");
  for (const char* required : {"scenario.yaml", "plan.json", "path.csv"}) {
    if (!fs::exists(d / required))
      throw Error((d / required).string() + ": missing; a run directory needs scenario.yaml, plan.json and "
                  "path.csv (run cartrailer plan SCENARIO -o " + dir + ")");
  }
  io::Scenario scenario = io::LoadScenario((d / "scenario.yaml").string());
  RunFiles files;
  files.dir = dir;
  files.plan_json = io::ReadText((d / "plan.json").string());
  files.path_csv = io::ReadText((d / "path.csv").string(), io::kMaxRunFileBytes);
  files.trajectory_csv = ReadOptional(d, "trajectory.csv");
  files.log_csv = ReadOptional(d, "log.csv");
  files.summary_json = ReadOptional(d, "summary.json");
  files.calibration_csv = ReadOptional(d, "calibration.csv");
  return ParseRun(std::move(scenario), files);
}

RunData ParseRun(io::Scenario scenario, const RunFiles& files) {
  const fs::path d(files.dir);
  RunData run;
  run.dir = files.dir;
  run.scenario = std::move(scenario);
  run.problem = run.scenario.problem.Scaled(1.0 / run.scenario.units.length);
  const std::vector<std::string> names = run.problem.vehicle.StateNames();

  const std::string plan_file = (d / "plan.json").string();
  run.plan = ParseJsonObject(files.plan_json, plan_file);
  CheckPlanJson(run.plan, plan_file);

  const std::string path_file = (d / "path.csv").string();
  run.path = ParseCsv(files.path_csv, path_file);
  std::vector<std::string> path_cols{"s"};
  path_cols.insert(path_cols.end(), names.begin(), names.end());
  path_cols.insert(path_cols.end(), {"u1", "u2"});
  RequireColumns(run.path, path_cols,
                 "scenario.yaml's vehicle has " + std::to_string(run.problem.vehicle.num_bodies()) +
                     " bodies; was path.csv planned for this scenario?");
  for (size_t j = 0; j < run.path.names.size(); ++j) {
    if (std::find(path_cols.begin(), path_cols.end(), run.path.names[j]) == path_cols.end())
      throw Error(path_file + ": header: unexpected column '" + io::Printable(run.path.names[j]) + "'; scenario.yaml's vehicle has " +
                  std::to_string(run.problem.vehicle.num_bodies()) +
                  " bodies; was path.csv planned for this scenario?");
  }
  RequireIncreasing(run.path, "s", false);

  if (files.trajectory_csv) {
    CsvTable t = ParseCsv(*files.trajectory_csv, (d / "trajectory.csv").string());
    std::vector<std::string> cols{"t"};
    cols.insert(cols.end(), names.begin(), names.end());
    RequireColumns(t, cols, "the desired state of scenario.yaml's vehicle");
    RequireIncreasing(t, "t", true);
    run.trajectory = std::move(t);
  }
  if (files.log_csv) {
    CsvTable t = ParseCsv(*files.log_csv, (d / "log.csv").string());
    std::vector<std::string> cols{"t"};
    for (const std::string& n : names)
      for (const char* suffix : {"_desired", "_estimated", "_true"}) cols.push_back(n + suffix);
    RequireColumns(t, cols, "desired, estimated and true value of every state component");
    RequireIncreasing(t, "t", true);
    run.log = std::move(t);
  }
  if (files.summary_json) {
    run.summary = ParseJsonObject(*files.summary_json, (d / "summary.json").string());
  }
  if (files.calibration_csv) {
    CsvTable t = ParseCsv(*files.calibration_csv, (d / "calibration.csv").string());
    RequireColumns(t, {"steer_deg", "ratio"}, "the S_l/S_r function of the paper's Fig. 5");
    run.calibration = std::move(t);
  }
  return run;
}

Eigen::MatrixXd PlanStates(const RunData& run) {
  return StateMatrix(run.path, run.problem.vehicle.StateNames(), "");
}

const std::vector<double>& PlanS(const RunData& run) { return run.path.Column("s"); }

StateHistory Histories(const RunData& run) {
  const std::vector<std::string> names = run.problem.vehicle.StateNames();
  StateHistory h;
  if (run.log) {
    h.timed = true;
    h.time = run.log->Column("t");
    h.desired = StateMatrix(*run.log, names, "_desired");
    h.estimated = StateMatrix(*run.log, names, "_estimated");
    h.actual = StateMatrix(*run.log, names, "_true");
  } else if (run.trajectory) {
    h.timed = true;
    h.time = run.trajectory->Column("t");
    h.desired = StateMatrix(*run.trajectory, names, "");
  } else {
    h.timed = false;
    h.time = PlanS(run);
    h.desired = PlanStates(run);
  }
  return h;
}

}  // namespace cartrailer::report
