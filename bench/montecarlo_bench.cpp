// Monte Carlo tracking (issue 11 item 8): each paper experiment on the
// realistic profile for 100 seeds (CT_MC_SEEDS overrides the count), as
// `cartrailer simulate --profile realistic --seed N` drives it. Reports, per
// experiment, the collisions, the runs a (false) fault stopped, and the worst
// and median final and largest position errors in inches, as counters and as
// one printed line each.
//   montecarlo_bench                       all three experiments, 100 seeds
//   CT_MC_SEEDS=20 montecarlo_bench --benchmark_filter=dock
// The second argument is the dead reckoning: 2 from the front wheels with the
// hitch encoders fused (the default), 1 from the front wheels alone, 0 the
// paper's drive-wheel dead reckoning, for comparison.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "cartrailer/io/montecarlo.h"

namespace ct = cartrailer;

namespace {

const char* kScenarios[] = {"parallel_park", "dock_trailer", "double_trailer_park"};

int Seeds() {
  const char* env = std::getenv("CT_MC_SEEDS");
  const int n = env ? std::atoi(env) : 100;
  return n >= 1 ? n : 100;
}

void MonteCarlo(benchmark::State& state) {
  const char* name = kScenarios[state.range(0)];
  const ct::io::Scenario s =
      ct::io::LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
  const ct::io::PreparedExperiment e = ct::io::PrepareExperiment(s);
  const int seeds = Seeds();
  ct::LowerLevelConfig lower;
  lower.front_wheel_distance = state.range(1) != 0;
  lower.jackknife_fusion = state.range(1) == 2;
  const char* dead_reckoning = lower.jackknife_fusion        ? "front wheels + hitch fusion"
                               : lower.front_wheel_distance ? "front wheels"
                                                            : "drive wheel";
  ct::io::MonteCarloSummary m;
  for (auto _ : state) m = ct::io::RunMonteCarlo(e, ct::RealisticProfile(), 1, seeds, lower);
  constexpr double kInch = 0.0254;
  state.counters["seeds"] = seeds;
  state.counters["collisions"] = m.collisions;
  state.counters["stopped"] = m.stopped;
  state.counters["final_worst_in"] = m.worst_final_error / kInch;
  state.counters["final_median_in"] = m.median_final_error / kInch;
  state.counters["largest_worst_in"] = m.worst_max_error / kInch;
  state.counters["largest_median_in"] = m.median_max_error / kInch;
  state.counters["monitor_drive_ratio"] = m.worst_drive_ratio;
  state.counters["monitor_steer_ratio"] = m.worst_steer_ratio;
  state.SetLabel(std::string(name) + ", " + dead_reckoning);
  std::printf("%s (dead reckoning: %s), realistic, seeds 1-%d: %d collisions, %d stopped; final error worst %.3f in, median %.3f in; "
              "largest error worst %.3f in, median %.3f in; fault monitor worst ratio drive %.2f, steering %.2f\n",
              name, dead_reckoning, seeds, m.collisions, m.stopped, m.worst_final_error / kInch, m.median_final_error / kInch,
              m.worst_max_error / kInch, m.median_max_error / kInch, m.worst_drive_ratio, m.worst_steer_ratio);
}
BENCHMARK(MonteCarlo)->ArgsProduct({{0, 1, 2}, {2, 1, 0}})->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
