#include "cartrailer/io/limits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cctype>
#include <limits>

#include "cartrailer/io/plan_io.h"
#include "cartrailer/model/error.h"
#include "cartrailer/sim/autonomous.h"
#include "cartrailer/sim/lower_level.h"

namespace cartrailer::io {
namespace {

constexpr double kDouble = sizeof(double);
// Characters per number in the CSV files ("%.17g" and a comma).
constexpr double kCsvChars = 24.0;

std::string Where(const Scenario& s, const std::string& field) {
  // Appended piece by piece: GCC 12 warns falsely (-Warray-bounds,
  // -Wstringop-overflow) on the inlined operator+ chain at -O1 under ASan.
  const auto it = s.field_lines.find(field);
  std::string out = s.file;
  if (it != s.field_lines.end()) out.append(":").append(std::to_string(it->second));
  out.append(": ").append(field).append(": ");
  return out;
}

std::string Limit(std::size_t max_bytes) {
  return "the limit is " + FormatBytes(static_cast<double>(max_bytes)) + "; --max-memory raises it";
}

}  // namespace

std::size_t ParseByteSize(const std::string& text, const std::string& flag) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  std::string unit = text.substr(used);
  for (char& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (unit.size() >= 2 && unit.substr(unit.size() - 2) == "IB") unit.resize(unit.size() - 2);
  else if (!unit.empty() && unit.back() == 'B') unit.pop_back();
  double scale = 0;
  if (unit.empty()) scale = 1;
  else if (unit == "K") scale = 1024.0;
  else if (unit == "M") scale = 1024.0 * 1024;
  else if (unit == "G") scale = 1024.0 * 1024 * 1024;
  else if (unit == "T") scale = 1024.0 * 1024 * 1024 * 1024;
  const double bytes = v * scale;
  if (used == 0 || scale == 0 || !(bytes >= 1) || !(bytes < 1.8e19)) {
    throw Error(flag + ": '" + text + "' is not a memory size; give bytes or a number with K, M or G, e.g. 4G");
  }
  return static_cast<std::size_t>(bytes);
}

std::string FormatBytes(double bytes) {
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (bytes >= 1024 && u < 6) {
    bytes /= 1024;
    ++u;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.1f %s", bytes, units[u]);
  return buf;
}

double PlanMemoryEstimate(const Scenario& s) {
  const double N = s.planner.num_steps, M = s.planner.num_terms;
  const double n = s.problem.vehicle.state_dim();
  // The basis values at every node, midpoint and quarter point, 3 (N+1) M,
  // and the adjoint pass's storage below dominate (measured before the
  // adjoint pass: 21 MB of peak RSS more for 16000 steps than for 40,
  // against 24 MB estimated; tests/cli/reliability_cli_test.cpp). The
  // sensitivities (n x 2M) are integrated along the path, not kept per
  // node; the states at nodes and midpoints are kept a few times, and the
  // Newton step's Jacobians have a few rows per body and goal component.
  const double basis = 3.0 * (N + 1) * M;
  const double states = 4.0 * (2 * N + 1) * n;
  const double sensitivities = 8.0 * n * 2 * M;
  const double bodies = s.problem.vehicle.num_bodies();
  const double jacobians = 3.0 * (n + 64.0 * bodies) * 2 * M;
  // The adjoint pass (the planner's default Jacobian, plan/path_integrator.h)
  // keeps, per step, each RK4 stage's u J_f1 and f1, 4 N (n^2 + n); the node
  // and midpoint basis once more as matrices, (2 N + 1) M; its accumulators,
  // 4 (N + 1) R for R rows with a seed (taken as n + 16 per body; 5-25 on
  // generated scenarios); and n + 2 numbers per seed, one per active row and
  // node (taken as n + 4 per body and node).
  const double rows = n + 16.0 * bodies;
  const double adjoint = 4.0 * N * (n * n + n) + (2 * N + 1) * M + 4.0 * (N + 1) * rows +
                         (N + 1) * (n + 4.0 * bodies) * (n + 2);
  return kDouble * (basis + states + sensitivities + jacobians + adjoint);
}

void CheckPlanMemory(const Scenario& s, std::size_t max_bytes) {
  const double need = PlanMemoryEstimate(s);
  if (need <= static_cast<double>(max_bytes)) return;
  // The estimate is linear in steps (and in fourier_terms): the largest
  // value that fits, by bisection on the same estimate.
  auto largest = [&](bool steps) {
    Scenario t = s;
    long lo = 1, hi = steps ? s.planner.num_steps : s.planner.num_terms;
    while (lo < hi) {
      const long mid = lo + (hi - lo + 1) / 2;
      (steps ? t.planner.num_steps : t.planner.num_terms) = static_cast<int>(mid);
      if (PlanMemoryEstimate(t) <= static_cast<double>(max_bytes)) lo = mid;
      else hi = mid - 1;
    }
    return lo;
  };
  const long max_steps = largest(true);
  const bool blame_steps = s.planner.num_steps > 400 || s.planner.num_terms <= 101;
  const std::string field = blame_steps ? "planner.steps" : "planner.fourier_terms";
  long accepted = blame_steps ? max_steps : largest(false);
  if (!blame_steps && accepted % 2 == 0) --accepted;  // fourier_terms is odd
  throw Error(Where(s, field) +
              std::to_string(blame_steps ? s.planner.num_steps : s.planner.num_terms) + " with " +
              (blame_steps ? "fourier_terms = " + std::to_string(s.planner.num_terms)
                           : "steps = " + std::to_string(s.planner.num_steps)) +
              " needs about " + FormatBytes(need) + " for the planner's sensitivities (" + Limit(max_bytes) +
              "); the largest accepted value is " + std::to_string(accepted) + " (240 steps and 31 terms by default, 400 and 51 in the paper)");
}

double SimulateMemoryEstimate(const Scenario& s, double num_points, double duration) {
  const double n = s.problem.vehicle.state_dim();
  const double trajectory = num_points * (1 + 1 + 1 + 2 * n + 2);
  const double gains = num_points * 2 * n * 2;  // K_k, and the linearization
  const AutonomousOptions defaults;
  const double rows = (duration + defaults.settle_time) / defaults.lower.period + 2;
  const double row = 1 + 3 * n + 6 + 4 + s.problem.vehicle.num_trailers();
  const double log = rows * row;
  const double csv_chars = kCsvChars * (num_points * (3 + n) + num_points * 4 * n + rows * row);
  // log.csv must stay readable by report (kMaxRunFileBytes): count a log
  // over that as over the bound.
  if (kCsvChars * rows * row > static_cast<double>(kMaxRunFileBytes)) return std::numeric_limits<double>::infinity();
  return kDouble * (trajectory + gains + log) + csv_chars;
}

void CheckSimulateMemory(const Scenario& s, const Trajectory& trajectory, std::size_t max_bytes) {
  const double need = SimulateMemoryEstimate(s, trajectory.num_points(), trajectory.duration);
  if (need <= static_cast<double>(max_bytes)) return;
  // Linear in the duration (set points = duration / set_point_interval); the
  // log.csv bound of report is one more.
  const double finite = std::isfinite(need) ? need
                                            : SimulateMemoryEstimate(s, trajectory.num_points() / 1e3,
                                                                     trajectory.duration / 1e3) * 1e3;
  const double per_second = finite / trajectory.duration;
  const double n = s.problem.vehicle.state_dim();
  const double log_per_second = kCsvChars * (1 + 3 * n + 6 + 4 + s.problem.vehicle.num_trailers()) /
                                AutonomousOptions{}.lower.period;
  const double longest = std::min(static_cast<double>(max_bytes) / per_second,
                                  static_cast<double>(kMaxRunFileBytes) / log_per_second);
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "the planned path takes %.6g s at max_speed (%d set points); driving it needs about %s for the "
                "trajectory, gains and log (%s); the longest accepted duration is about %.6g s: raise "
                "trajectory.max_speed or trajectory.set_point_interval, or plan a shorter path",
                trajectory.duration, trajectory.num_points(),
                std::isfinite(need) ? FormatBytes(need).c_str() : "more than report can read back",
                (Limit(max_bytes) + "; log.csv at most " + FormatBytes(static_cast<double>(kMaxRunFileBytes))).c_str(),
                longest);
  throw Error(Where(s, "trajectory") + buf);
}

void CheckRunMemory(const std::string& flag, double duration, double period, double row_doubles,
                    std::size_t max_bytes) {
  if (!(duration > 0)) return;  // zero, negative and NaN: the mode's own check names them
  const double per_second = (kDouble + kCsvChars) * row_doubles / period;
  const double need = per_second * duration + 4096;
  if (need <= static_cast<double>(max_bytes)) return;
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                " %.6g s needs about %s for the log of one row per %.3g s (%s); the largest accepted value is %.6g s",
                duration, FormatBytes(need).c_str(), period, Limit(max_bytes).c_str(),
                std::floor((static_cast<double>(max_bytes) - 4096) / per_second));
  throw Error(flag + ":" + buf);
}

}  // namespace cartrailer::io
