#pragma once
// `cartrailer benchmark DIR`: plan every scenario of a directory (a
// generated family, ../../docs/benchmark.md) and aggregate per family.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cartrailer/io/pipeline.h"

namespace cartrailer::report {

// One scenario's outcome.
struct BenchmarkRun {
  std::string file;    // file name without the directory
  std::string family;  // FamilyOfFile(file)
  // ToString(PlanStatus) ("converged", "max_iterations", ...), or
  // "bad_input" when the scenario did not load (then `message` says why).
  std::string status;
  std::string message;
  double wall_ms = 0;      // the whole io::PlanScenario call; 0 for bad_input
  int iterations = 0;      // PlanResult::iterations
  int cusps = 0;           // CountCusps
  double path_length = 0;  // arc length of the car's rear axle, scenario length unit
  bool converged() const { return status == "converged"; }
  bool planned() const { return status != "bad_input"; }
};

// Figures of a set of runs. NaN where no run contributes.
struct BenchmarkStats {
  int count = 0;       // every run, bad_input included
  int converged = 0;
  double success_rate = 0;  // converged / count, in [0, 1]
  // Over the runs that were planned (not bad_input): wall time of PlanScenario.
  double wall_median = 0, wall_p95 = 0, wall_max = 0;  // ms
  // Over the converged runs: what the solutions look like.
  double iterations_median = 0, cusps_median = 0, path_length_median = 0;
};

struct BenchmarkTable {
  std::map<std::string, BenchmarkStats> families;  // by name
  BenchmarkStats overall;
  std::vector<BenchmarkRun> failures;  // the runs that did not converge, in file order
};

// The family of a scenario file: its stem without a trailing "_<digits>"
// ("dock_12.yaml" -> "dock", "parallel_park.yaml" -> "parallel_park").
std::string FamilyOfFile(const std::string& file);

// The p-quantile (p in [0, 1]) by linear interpolation between the closest
// ranks of the sorted values (p = 0.5 is the median). NaN for no values.
double Quantile(std::vector<double> values, double p);

// Arc length of the car's rear axle along a plan (io::PathLength: through
// the nodes and half-way points, plan.json's path_length), divided by
// `unit_length` (metres per scenario unit).
double PathLength(const PlanResult& result, double unit_length);

BenchmarkStats Summarize(const std::vector<BenchmarkRun>& runs);
BenchmarkTable Aggregate(const std::vector<BenchmarkRun>& runs);

// Loads and plans one scenario file; a file that does not load is a run with
// status bad_input and the loader's message (never an exception).
BenchmarkRun RunScenarioFile(const std::string& path, const io::PlanScenarioOptions& options = {});

// The *.yaml files of `dir`, sorted by name. Throws Error when `dir` is not a
// directory or holds none.
std::vector<std::string> ScenarioFiles(const std::string& dir);

// JSON with stable keys: families -> {name: {count, converged, success_rate,
// wall_ms: {median, p95, max}, iterations_median, cusps_median,
// path_length_median}}, overall likewise, failures: [{file, status, wall_ms
// [, message]}]. NaN figures are null.
nlohmann::json BenchmarkJson(const BenchmarkTable& table);
// The same as a text table.
std::string FormatBenchmark(const BenchmarkTable& table);

}  // namespace cartrailer::report
