#include "cartrailer/report/benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "cartrailer/io/plan_io.h"
#include "cartrailer/io/scenario.h"
#include "cartrailer/model/error.h"

namespace cartrailer::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json StatsJson(const BenchmarkStats& s) {
  return {{"count", s.count},
          {"converged", s.converged},
          {"success_rate", Number(s.success_rate)},
          {"wall_ms", {{"median", Number(s.wall_median)}, {"p95", Number(s.wall_p95)}, {"max", Number(s.wall_max)}}},
          {"iterations_median", Number(s.iterations_median)},
          {"cusps_median", Number(s.cusps_median)},
          {"path_length_median", Number(s.path_length_median)}};
}

std::string Cell(double v, const char* format) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string StatsRow(const std::string& name, const BenchmarkStats& s) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-16s %5d %5d %7s %10s %10s %10s %7s %6s %10s\n", name.c_str(), s.count,
                s.converged, (Cell(100 * s.success_rate, "%.1f") + "%").c_str(), Cell(s.wall_median, "%.1f").c_str(),
                Cell(s.wall_p95, "%.1f").c_str(), Cell(s.wall_max, "%.1f").c_str(),
                Cell(s.iterations_median, "%.1f").c_str(), Cell(s.cusps_median, "%.1f").c_str(),
                Cell(s.path_length_median, "%.2f").c_str());
  return buf;
}

}  // namespace

std::string FamilyOfFile(const std::string& file) {
  std::string stem = std::filesystem::path(file).stem().string();
  const auto underscore = stem.find_last_of('_');
  if (underscore != std::string::npos && underscore + 1 < stem.size() &&
      std::all_of(stem.begin() + underscore + 1, stem.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    stem.resize(underscore);
  }
  return stem;
}

double Quantile(std::vector<double> values, double p) {
  if (values.empty()) return kNaN;
  Require(p >= 0 && p <= 1, "Quantile: p = " + std::to_string(p) + " must be in [0, 1]");
  std::sort(values.begin(), values.end());
  const double pos = p * static_cast<double>(values.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

double PathLength(const PlanResult& r, double unit_length) { return io::PathLength(r) / unit_length; }

BenchmarkStats Summarize(const std::vector<BenchmarkRun>& runs) {
  BenchmarkStats s;
  std::vector<double> wall, iterations, cusps, length;
  for (const BenchmarkRun& r : runs) {
    ++s.count;
    if (r.planned()) wall.push_back(r.wall_ms);
    if (!r.converged()) continue;
    ++s.converged;
    iterations.push_back(r.iterations);
    cusps.push_back(r.cusps);
    length.push_back(r.path_length);
  }
  s.success_rate = s.count > 0 ? static_cast<double>(s.converged) / s.count : kNaN;
  s.wall_median = Quantile(wall, 0.5);
  s.wall_p95 = Quantile(wall, 0.95);
  s.wall_max = Quantile(wall, 1.0);
  s.iterations_median = Quantile(iterations, 0.5);
  s.cusps_median = Quantile(cusps, 0.5);
  s.path_length_median = Quantile(length, 0.5);
  return s;
}

BenchmarkTable Aggregate(const std::vector<BenchmarkRun>& runs) {
  BenchmarkTable t;
  std::map<std::string, std::vector<BenchmarkRun>> by_family;
  for (const BenchmarkRun& r : runs) {
    by_family[r.family].push_back(r);
    if (!r.converged()) t.failures.push_back(r);
  }
  for (const auto& [name, family_runs] : by_family) t.families[name] = Summarize(family_runs);
  t.overall = Summarize(runs);
  return t;
}

BenchmarkRun RunScenarioFile(const std::string& path, const io::PlanScenarioOptions& options) {
  BenchmarkRun run;
  run.file = std::filesystem::path(path).filename().string();
  run.family = FamilyOfFile(run.file);
  io::Scenario s;
  try {
    s = io::LoadScenario(path);
  } catch (const Error& e) {
    run.status = "bad_input";
    run.message = e.what();
    return run;
  }
  const auto t0 = std::chrono::steady_clock::now();
  io::ScenarioPlan plan;
  try {
    plan = io::PlanScenario(s, options);
  } catch (const Error& e) {  // the planner's own input checks
    run.status = "bad_input";
    run.message = e.what();
    return run;
  }
  run.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  run.status = ToString(plan.result.status);
  run.iterations = plan.result.iterations;
  run.cusps = CountCusps(plan.result);
  run.path_length = PathLength(plan.result, s.units.length);
  return run;
}

std::vector<std::string> ScenarioFiles(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(dir + ": not a directory; give a directory of *.yaml scenarios");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.path().extension() == ".yaml" && !e.is_directory()) files.push_back(e.path().string());
  }
  if (ec) throw Error(dir + ": cannot list the directory: " + ec.message());
  if (files.empty()) {
    throw Error(dir + ": holds no *.yaml scenario; make some with `cartrailer generate FAMILY --count N -o " + dir +
                "`");
  }
  std::sort(files.begin(), files.end());
  return files;
}

nlohmann::json BenchmarkJson(const BenchmarkTable& t) {
  nlohmann::json j;
  j["families"] = nlohmann::json::object();
  for (const auto& [name, s] : t.families) j["families"][name] = StatsJson(s);
  j["overall"] = StatsJson(t.overall);
  j["failures"] = nlohmann::json::array();
  for (const BenchmarkRun& r : t.failures) {
    nlohmann::json f = {{"file", r.file}, {"status", r.status}, {"wall_ms", r.wall_ms}};
    if (!r.message.empty()) f["message"] = r.message;
    j["failures"].push_back(f);
  }
  return j;
}

std::string FormatBenchmark(const BenchmarkTable& t) {
  char header[256];
  std::snprintf(header, sizeof header, "%-16s %5s %5s %7s %10s %10s %10s %7s %6s %10s\n", "family", "count", "conv",
                "success", "wall_ms_md", "wall_p95", "wall_max", "iters", "cusps", "length");
  std::string out = header;
  for (const auto& [name, s] : t.families) out += StatsRow(name, s);
  out += StatsRow("overall", t.overall);
  out += "(iters, cusps and length: medians over the converged plans; length in the scenario's unit)\n";
  if (t.failures.empty()) {
    out += "failures: none\n";
  } else {
    out += "failures:\n";
    for (const BenchmarkRun& r : t.failures) {
      char line[512];
      std::snprintf(line, sizeof line, "  %-28s %-16s %10.1f ms", r.file.c_str(), r.status.c_str(), r.wall_ms);
      out += line;
      if (!r.message.empty()) out += "  " + r.message;
      out += "\n";
    }
  }
  return out;
}

}  // namespace cartrailer::report
