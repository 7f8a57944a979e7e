// Planner benchmarks (issue: planner).
//   plan_bench                      all benchmarks
//   plan_bench --benchmark_filter=Solve   the paper's experiments, in-process
//   plan_bench --benchmark_filter=Cli     the whole `cartrailer plan` process
//   plan_bench --benchmark_filter=Iteration   cost of one Newton iteration vs M, N, trailers
//   plan_bench --benchmark_filter=FrontEnd    one front-end search (expansions per second)
// Report medians with --benchmark_repetitions=N --benchmark_report_aggregates_only=true.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "cartrailer/io/scenario.h"
#include "cartrailer/plan/auto_plan.h"
#include "cartrailer/plan/front_end.h"
#include "cartrailer/plan/planner.h"

namespace ct = cartrailer;

namespace {

const char* kScenarios[] = {"parallel_park", "parallel_park_35deg", "dock_trailer", "double_trailer_park"};

std::string ScenarioPath(int i) { return std::string(CT_SOURCE_DIR) + "/scenarios/" + kScenarios[i] + ".yaml"; }

void Solve(benchmark::State& state) {
  const ct::io::Scenario s = ct::io::LoadScenario(ScenarioPath(static_cast<int>(state.range(0))));
  const Eigen::VectorXd guess = ct::io::InitialCoefficients(s);
  ct::PlanResult r;
  for (auto _ : state) {
    r = ct::Plan(s.problem, s.stages, guess, s.planner);
    benchmark::DoNotOptimize(r.coefficients.data());
  }
  size_t history = 0;
  for (const auto& st : r.stages) history += st.history.size();
  state.SetLabel(std::string(kScenarios[state.range(0)]) + " " + ct::ToString(r.status));
  state.counters["iterations"] = r.iterations;
  state.counters["history_len"] = static_cast<double>(history);
}
BENCHMARK(Solve)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

void Cli(benchmark::State& state) {
  const std::string cmd = std::string(CT_CLI) + " plan " + ScenarioPath(static_cast<int>(state.range(0))) +
                          " -o /tmp/cartrailer_bench_plan >/dev/null";
  for (auto _ : state) {
    if (std::system(cmd.c_str()) != 0) state.SkipWithError("plan failed");
  }
  state.SetLabel(kScenarios[state.range(0)]);
}
BENCHMARK(Cli)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();

// One Newton iteration's Jacobian (a full residual + sensitivity pass) on the
// double-trailer room problem reduced to `trailers` trailers.
void Iteration(benchmark::State& state) {
  const int M = static_cast<int>(state.range(0));
  const int N = static_cast<int>(state.range(1));
  const int trailers = static_cast<int>(state.range(2));
  ct::io::Scenario s = ct::io::LoadScenario(ScenarioPath(3));
  ct::VehicleParams vp = s.problem.vehicle.params();
  vp.trailers.resize(trailers);
  ct::PlanProblem p = s.problem;
  p.vehicle = ct::Vehicle(vp);
  p.start = p.start.head(4 + trailers);
  p.goal = p.goal.head(4 + trailers);
  p.jackknife_limits.resize(trailers);
  const ct::PlanProblem normalized = p.Scaled(1.0 / vp.wheelbase);
  ct::PlannerOptions o = s.planner;
  o.num_terms = M;
  o.num_steps = N;
  const Eigen::VectorXd lambda = ct::InitialGuess("sinusoidal", M, 6.0, 0.3, o.basis);
  Eigen::VectorXd psi;
  Eigen::MatrixXd G;
  for (auto _ : state) {
    ct::PlanResidual(normalized, o, lambda, false, &psi, &G);
    benchmark::DoNotOptimize(G.data());
  }
  state.counters["rows"] = static_cast<double>(psi.size());
}
BENCHMARK(Iteration)
    ->ArgNames({"M", "N", "trailers"})
    ->ArgsProduct({{11, 51, 101}, {100, 400, 2000}, {0, 1, 2}})
    ->Unit(benchmark::kMicrosecond);

// One front-end search as the automatic planner runs it (centred,
// reversed: from the goal, in wheelbases), its maps built once: 0 the
// paper's dock with one cell size everywhere, 1 a generated dock
// (tests/data/generated/dock_108.yaml) with the coarse level (with goal
// shots they find their paths at 2881 and 5786 expansions; without, at
// 6158 and not within the 15000).
void FrontEnd(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const std::string file = which == 0 ? ScenarioPath(2)
                                      : std::string(CT_SOURCE_DIR) + "/tests/data/generated/dock_108.yaml";
  const ct::io::Scenario s = ct::io::LoadScenario(file);
  const ct::PlanProblem p = ct::Translated(s.problem, -s.problem.start.head<2>())
                                .Reversed()
                                .Scaled(1.0 / s.problem.vehicle.params().wheelbase);
  const ct::FrontEndOptions o = ct::AutoPlanOptions::DefaultFrontEndLevels()[which == 0 ? 1 : 0];
  const ct::FrontEndContext context(p);
  ct::FrontEndResult r;
  for (auto _ : state) {
    ct::FrontEndSearch search(context, o);
    search.Continue(o.max_expansions, 600);
    r = search.result();
    benchmark::DoNotOptimize(r.nodes_expanded);
  }
  state.SetLabel(std::string(which == 0 ? "paper dock, one cell size" : "dock_108, coarse") + " " +
                 ct::ToString(r.status));
  state.counters["expanded"] = r.nodes_expanded;
  state.counters["expansions_per_s"] =
      benchmark::Counter(static_cast<double>(r.nodes_expanded) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}
BENCHMARK(FrontEnd)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
