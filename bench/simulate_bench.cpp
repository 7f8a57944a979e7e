// Closed-loop benchmarks (issue: tracking).
//   simulate_bench --benchmark_filter=Gains    LQR gains per 1000 set points, per experiment
//   simulate_bench --benchmark_filter=Cli      a whole `cartrailer simulate` run per experiment
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "cartrailer/control/tracking.h"
#include "cartrailer/io/scenario.h"
#include "cartrailer/trajectory/trajectory.h"

namespace ct = cartrailer;

namespace {

const char* kScenarios[] = {"parallel_park", "dock_trailer", "double_trailer_park"};

std::string ScenarioPath(int i) { return std::string(CT_SOURCE_DIR) + "/scenarios/" + kScenarios[i] + ".yaml"; }

void Gains(benchmark::State& state) {
  const ct::io::Scenario s = ct::io::LoadScenario(ScenarioPath(static_cast<int>(state.range(0))));
  const ct::PlanResult plan = ct::Plan(s.problem, s.stages, ct::io::InitialCoefficients(s), s.planner);
  const ct::Trajectory tr = ct::GenerateTrajectory(s.problem.vehicle, plan, s.trajectory);
  const ct::LqrWeights w = s.tracking.Weights(s.problem.vehicle.state_dim());
  for (auto _ : state) {
    const ct::FiniteHorizonLqrResult g = ct::ComputeTrackingGains(s.problem.vehicle, tr, w);
    benchmark::DoNotOptimize(g.K.data());
  }
  state.SetLabel(std::string(kScenarios[state.range(0)]) + ", " + std::to_string(tr.num_points()) + " set points");
  // items_per_second = set points per second; ms per 1000 set points = 1e6 / it.
  state.SetItemsProcessed(state.iterations() * tr.num_points());
}
BENCHMARK(Gains)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void Cli(benchmark::State& state) {
  const std::string cmd = std::string(CT_CLI) + " simulate " + ScenarioPath(static_cast<int>(state.range(0))) +
                          " --profile realistic -o /tmp/cartrailer_bench_sim_" + std::to_string(state.range(0)) +
                          " >/dev/null";
  for (auto _ : state) {
    std::system(("rm -rf /tmp/cartrailer_bench_sim_" + std::to_string(state.range(0))).c_str());
    if (std::system(cmd.c_str()) != 0) state.SkipWithError("simulate failed");
  }
  state.SetLabel(kScenarios[state.range(0)]);
}
BENCHMARK(Cli)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
