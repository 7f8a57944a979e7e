#pragma once
// Reading a run directory (the contract in ../../docs/report.md): the
// scenario, plan.json and path.csv always; trajectory.csv, log.csv,
// summary.json and calibration.csv when the run produced them. Everything is
// checked on the way in, and every failure throws Error naming the file, the
// line or column and what to do about it.
#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cartrailer/io/scenario.h"
#include "cartrailer/plan/problem.h"

namespace cartrailer::report {

// A numeric CSV file with a header row.
struct CsvTable {
  std::string file;                          // for messages
  std::vector<std::string> names;            // header, in order
  std::vector<std::vector<double>> columns;  // columns[j][row], every value finite

  int rows() const { return columns.empty() ? 0 : static_cast<int>(columns[0].size()); }
  // Index of the column `name`, or -1.
  int Find(const std::string& name) const;
  // The column `name`; throws Error naming the file and the missing column.
  const std::vector<double>& Column(const std::string& name) const;
};

// Parses CSV text: a header of unique non-empty names, then rows of finite
// numbers with as many cells as the header. `file` names it in messages.
// Throws Error "<file>:<line>: ..." on any violation, or when there are no
// data rows.
CsvTable ParseCsv(const std::string& text, const std::string& file);

// Everything a report reads from a run directory.
struct RunData {
  std::string dir;
  io::Scenario scenario;
  // The scenario's problem in the scenario's length unit (files are in it):
  // vehicle, room, obstacles, start and goal; angles in radians.
  PlanProblem problem;
  nlohmann::json plan;  // plan.json, an object with "status" and "stages"
  CsvTable path;        // path.csv: s, state columns, u1, u2
  std::optional<CsvTable> trajectory;   // trajectory.csv: t, state columns, u1, u2
  std::optional<CsvTable> log;          // log.csv: t, <name>_{desired,estimated,true}, ...
  std::optional<nlohmann::json> summary;  // summary.json, an object
  std::optional<CsvTable> calibration;  // calibration.csv: steer_deg, ratio
};

// Reads and checks a run directory. Throws Error when scenario.yaml or
// plan.json or path.csv is missing, when any file is malformed, or when the
// state columns do not match the scenario's vehicle.
RunData LoadRun(const std::string& dir);

// The texts of a run directory's files other than scenario.yaml; an absent
// optional file is nullopt.
struct RunFiles {
  std::string dir;  // names the files in messages: "<dir>/plan.json: ..."
  std::string plan_json;
  std::string path_csv;
  std::optional<std::string> trajectory_csv;
  std::optional<std::string> log_csv;
  std::optional<std::string> summary_json;
  std::optional<std::string> calibration_csv;
};

// What LoadRun does once it has read the files: checks every one against
// `scenario` (the run's scenario.yaml, loaded) and throws Error the same way.
// For callers that hold the files in memory (tests, tests/fuzz/).
RunData ParseRun(io::Scenario scenario, const RunFiles& files);

// State histories in the scenario's units (angles in radians). Each matrix
// has one row per sample and one column per state component
// (StateIndex); samples are in `time` order.
struct StateHistory {
  // True when `time` is seconds (a simulate run); false when it is the path
  // variable s in [0, 1] (a plan-only run).
  bool timed = false;
  std::vector<double> time;
  Eigen::MatrixXd desired;    // the plan or the desired trajectory
  Eigen::MatrixXd estimated;  // empty (0 rows) unless log.csv exists
  Eigen::MatrixXd actual;     // the true state; empty unless log.csv exists
  bool has_actual() const { return actual.rows() > 0; }
};

// The histories to plot: from log.csv when present, else trajectory.csv
// (desired only), else path.csv against s (desired only).
StateHistory Histories(const RunData& run);

// The plan's states at its nodes (path.csv), one row per node.
Eigen::MatrixXd PlanStates(const RunData& run);
// The path variable s of every plan node.
const std::vector<double>& PlanS(const RunData& run);

}  // namespace cartrailer::report
