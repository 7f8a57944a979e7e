#pragma once
// Output files of `cartrailer plan` (path.csv, coefficients.csv, plan.json)
// and the atomic writing that leaves nothing half-written.
#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cartrailer/plan/path_check.h"
#include "cartrailer/plan/planner.h"

namespace cartrailer::io {

struct Scenario;

// Collects files in memory and writes them so that no reader ever sees a
// half-written set.
// Throws Error naming what `dir` holds, when it is a folder (a link to one is
// not looked into) holding anything not named like a file a run writes
// (scenario.yaml, path.csv, coefficients.csv, plan.json, summary.json,
// trajectory.csv, gains.csv, log.csv, report.html, calibration.csv,
// calibration.json, fig_*.svg, a killed run's ".<one of those>.tmp.<pid>")
// or in `also`: OutputSet::Publish replaces such a folder whole, and a
// user's files are not to go with it. (An entry is judged by its name: a
// folder of the user's named plan.json would go.) Nothing when `dir` does
// not exist. The commands call it before their work, Publish again.
void RequireRunFolder(const std::string& dir, const std::vector<std::string>& also = {});

class OutputSet {
 public:
  void Add(const std::string& name, std::string contents);

  // Adds the files to `dir` (created if needed), each written to a
  // temporary name, fsynced and renamed into place; files already in `dir`
  // stay. For files that belong beside a run (report's figures, calibrate's
  // output). Throws Error naming the file and why (strerror); a failure
  // removes this call's temporary files.
  void Commit(const std::string& dir) const;

  // Makes `dir` a folder holding exactly these files, all or nothing (a run
  // folder of plan and simulate): writes them into a fresh temporary folder
  // beside `dir` (same parent, ".<name>.tmp.XXXXXX"), fsyncs every file and
  // the folder, then swaps it with `dir` in one atomic renameat2
  // (RENAME_EXCHANGE; where the file system lacks it, `dir` is renamed aside
  // first, so a reader sees the old folder, no folder, or the new one, never
  // a mix), fsyncs the parent and deletes the old folder. On failure `dir` is
  // untouched and the temporary folder removed. An existing `dir` must be an
  // earlier run's folder (RequireRunFolder with these files' names), checked
  // before anything is written. Hold an OutputLock on `dir`.
  void Publish(const std::string& dir) const;

 private:
  std::vector<std::pair<std::string, std::string>> files_;
};

// An exclusive flock on the lock file ".<name>.lock" beside `dir` (in its
// parent, created if needed; the lock file stays), so that runs on one -o
// folder take turns: reading an earlier run (simulate reuses its plan) and
// publishing happen under it. Waits up to `timeout_s` seconds, saying once on
// stderr that it waits, then throws Error naming the lock file. Released on
// destruction (and by the kernel if the process dies).
class OutputLock {
 public:
  explicit OutputLock(const std::string& dir, double timeout_s = 600.0);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

// A number as it is written to every file that is read back (path.csv,
// coefficients.csv, trajectory.csv, gains.csv, log.csv, calibration.csv):
// 17 significant digits ("%.17g"), which read back to the same double, so a
// run that reuses a plan computes exactly what a fresh one does.
std::string ExactNumber(double v);

// The largest input file any command reads (scenario, --initial, a run
// folder's CSV and JSON files, key scripts): far above any real one, and it
// keeps `/dev/zero` or a mistaken multi-GB file from being read forever.
constexpr std::size_t kMaxInputBytes = std::size_t{16} << 20;  // 16 MiB
// The largest file of a run folder that report reads (log.csv of a long
// simulate is tens of MiB at 17 digits); simulate refuses a run whose log
// would be larger, so every folder it writes can be reported.
constexpr std::size_t kMaxRunFileBytes = std::size_t{512} << 20;  // 512 MiB

// The whole of a text file. Throws Error naming it and saying why (strerror)
// when it cannot be opened or read, is a directory, or is longer than
// `max_bytes` (read in chunks: a device or pipe is cut off at the cap, not
// read to the end).
std::string ReadText(const std::string& path, std::size_t max_bytes = kMaxInputBytes);

// `text` fit for an error message: bytes that are not printable ASCII as
// \xNN, and cut to `max_chars` with "..." (a binary file's cell must not
// echo raw bytes to a terminal).
std::string Printable(const std::string& text, std::size_t max_chars = 40);

// path.csv: s,x,y,steer,heading0[,heading1...],u1,u2; lengths in the
// scenario's unit, angles in radians, u1 = dx/ds, u2 = dsteer/ds.
std::string PathCsv(const Scenario& scenario, const PlanResult& result);
// coefficients.csv: term,speed,steer_rate (normalized by the wheelbase).
std::string CoefficientsCsv(const PlanResult& result);
// Reads coefficients.csv (`--initial`, `initial_guess: {coefficients: ...}`):
// the 2 num_terms coefficients, speed terms then steer-rate terms; a file
// with fewer terms pads with zeros, extra terms are dropped. Throws Error
// "<file>:<line>: ..." on a bad header, row or number.
Eigen::VectorXd ReadCoefficientsCsv(const std::string& path, int num_terms);
// The same from the file's text (`path` only names it in messages).
Eigen::VectorXd ParseCoefficientsCsv(const std::string& text, const std::string& path, int num_terms);

// The exact check of a plan at its nodes and half-way points.
PathCheck CheckPlan(const Scenario& scenario, const PlanResult& result);
// Arc length of the car's rear-axle midpoint along the path, in the
// problem's length unit (SI): the polyline through the nodes and the
// half-way points (2N chords; the path is smooth, so the chords' shortfall
// is O(1/N^2), far below the scenario's precision at N = 400).
double PathLength(const PlanResult& result);

nlohmann::json PlanJson(const Scenario& scenario, const PlanResult& result, const PathCheck& check);
std::string Summary(const Scenario& scenario, const PlanResult& result, const PathCheck& check);

}  // namespace cartrailer::io
