// Benchmarks on the generated families (docs/benchmark.md).
//   generated_bench --benchmark_filter=Generate    cost of generating one instance, per family
//   generated_bench --benchmark_filter=PlanFamily  plans CT_BENCH_COUNT (default 5) instances of each
//                                                  family (seed CT_BENCH_SEED, default 1) with
//                                                  io::PlanScenario, as `cartrailer benchmark` does
// The instances are written to a temporary directory and loaded from there,
// exactly as the CLI would see them. Report medians with
// --benchmark_repetitions=N --benchmark_report_aggregates_only=true.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "cartrailer/io/generate.h"
#include "cartrailer/report/benchmark.h"

namespace ct = cartrailer;

namespace {

int EnvInt(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : fallback;
}

const std::string& Family(int i) { return ct::io::GeneratorFamilies()[static_cast<size_t>(i)]; }

void Generate(benchmark::State& state) {
  int index = 0;
  for (auto _ : state) {
    const ct::io::GeneratedScenario g = ct::io::GenerateScenario(Family(static_cast<int>(state.range(0))), index++, 1);
    benchmark::DoNotOptimize(g.yaml.data());
  }
  state.SetLabel(Family(static_cast<int>(state.range(0))));
}
// Every family (open and street included).
BENCHMARK(Generate)->DenseRange(0, static_cast<int>(ct::io::GeneratorFamilies().size()) - 1)->Unit(benchmark::kMillisecond);

// One iteration plans the whole family; the counters are the benchmark
// command's figures for it.
void PlanFamily(benchmark::State& state) {
  namespace fs = std::filesystem;
  const std::string& family = Family(static_cast<int>(state.range(0)));
  const int count = EnvInt("CT_BENCH_COUNT", 5);
  const auto seed = static_cast<std::uint64_t>(EnvInt("CT_BENCH_SEED", 1));
  const fs::path dir = fs::temp_directory_path() / ("cartrailer_generated_bench_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (int i = 0; i < count; ++i) {
    const ct::io::GeneratedScenario g = ct::io::GenerateScenario(family, i, seed);
    std::ofstream(dir / (g.name + ".yaml")) << g.yaml;
  }
  std::vector<ct::report::BenchmarkRun> runs;
  for (auto _ : state) {
    runs.clear();
    for (const std::string& file : ct::report::ScenarioFiles(dir.string())) {
      runs.push_back(ct::report::RunScenarioFile(file));
    }
  }
  fs::remove_all(dir);
  const ct::report::BenchmarkStats s = ct::report::Summarize(runs);
  state.SetLabel(family);
  state.counters["instances"] = s.count;
  state.counters["success_rate"] = s.success_rate;
  state.counters["wall_ms_median"] = s.wall_median;
  state.counters["wall_ms_p95"] = s.wall_p95;
  state.counters["iterations_median"] = s.iterations_median;
}
BENCHMARK(PlanFamily)
    ->DenseRange(0, static_cast<int>(ct::io::GeneratorFamilies().size()) - 1)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
