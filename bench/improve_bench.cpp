// Issue 9 benchmarks: the whole plan with its improvement, and the
// time-optimal retiming against the uniform one.
//   improve_bench --benchmark_filter=PlanAndImprove   Plan + ImprovePlan (io::PlanScenario)
//   improve_bench --benchmark_filter=Retime           GenerateTrajectory, time_optimal vs uniform
// Report medians with --benchmark_repetitions=N --benchmark_report_aggregates_only=true.
#include <benchmark/benchmark.h>

#include <string>

#include "cartrailer/io/pipeline.h"
#include "cartrailer/io/scenario.h"
#include "cartrailer/plan/improve.h"
#include "cartrailer/trajectory/trajectory.h"

namespace ct = cartrailer;

namespace {

const char* kScenarios[] = {"parallel_park", "dock_trailer", "double_trailer_park"};

ct::io::Scenario Load(int i) {
  return ct::io::LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/" + kScenarios[i] + ".yaml");
}

void PlanAndImprove(benchmark::State& state) {
  const ct::io::Scenario s = Load(static_cast<int>(state.range(0)));
  ct::io::ScenarioPlan p;
  for (auto _ : state) {
    p = ct::io::PlanScenario(s);
    benchmark::DoNotOptimize(p.result.coefficients.data());
  }
  state.SetLabel(std::string(kScenarios[state.range(0)]) + " " + ct::ToString(p.result.status));
  state.counters["improve_ms"] = p.json["objective"]["wall_time_ms"].get<double>();
  state.counters["accepted"] = p.json["objective"]["accepted"].get<int>();
}
BENCHMARK(PlanAndImprove)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void Retime(benchmark::State& state) {
  ct::io::Scenario s = Load(static_cast<int>(state.range(0)));
  s.trajectory.retiming = state.range(1) ? ct::Retiming::kUniform : ct::Retiming::kTimeOptimal;
  const ct::PlanResult plan = ct::Plan(s.problem, s.stages, ct::io::InitialCoefficients(s), s.planner);
  ct::Trajectory t;
  for (auto _ : state) {
    t = ct::GenerateTrajectory(s.problem.vehicle, plan, s.trajectory);
    benchmark::DoNotOptimize(t.x_d.data());
  }
  state.SetLabel(std::string(kScenarios[state.range(0)]) + " " + ct::ToString(s.trajectory.retiming));
  state.counters["duration_s"] = t.duration;
}
BENCHMARK(Retime)->ArgsProduct({{0, 1, 2}, {0, 1}})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
