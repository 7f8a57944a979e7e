// The benchmark command's aggregation: quantiles, families from file names,
// per-family and overall figures, failures, and the JSON keys, each against
// numbers computed by hand.
#include "cartrailer/report/benchmark.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "cartrailer/io/plan_io.h"
#include "cartrailer/model/error.h"

namespace cartrailer::report::benchmark_test {
namespace {

TEST(Benchmark, QuantilesInterpolateBetweenTheClosestRanks) {
  EXPECT_DOUBLE_EQ(Quantile({5, 1, 3, 2, 4}, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(Quantile({5, 1, 3, 2, 4}, 0.95), 4.8);  // rank 3.8 of 0..4
  EXPECT_DOUBLE_EQ(Quantile({5, 1, 3, 2, 4}, 1.0), 5.0);
  EXPECT_DOUBLE_EQ(Quantile({5, 1, 3, 2, 4}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(Quantile({7}, 0.95), 7.0);
  EXPECT_TRUE(std::isnan(Quantile({}, 0.5)));
  EXPECT_THROW(Quantile({1, 2}, 1.5), Error);
}

TEST(Benchmark, TheFamilyIsTheFileNameWithoutItsIndex) {
  EXPECT_EQ(FamilyOfFile("dock_12.yaml"), "dock");
  EXPECT_EQ(FamilyOfFile("/tmp/x/parallel_park_3.yaml"), "parallel_park");
  EXPECT_EQ(FamilyOfFile("parallel_park.yaml"), "parallel_park");
  EXPECT_EQ(FamilyOfFile("parallel_park_35deg.yaml"), "parallel_park_35deg");
  EXPECT_EQ(FamilyOfFile("mixed_0.yaml"), "mixed");
  EXPECT_EQ(FamilyOfFile("odd_.yaml"), "odd_");
}

BenchmarkRun MakeRun(const std::string& file, const std::string& status, double ms, int it, int cusps, double len) {
  BenchmarkRun r;
  r.file = file;
  r.family = FamilyOfFile(file);
  r.status = status;
  r.wall_ms = ms;
  r.iterations = it;
  r.cusps = cusps;
  r.path_length = len;
  return r;
}

std::vector<BenchmarkRun> FixedRuns() {
  return {MakeRun("corridor_0.yaml", "bad_input", 0, 0, 0, 0), MakeRun("corridor_1.yaml", "converged", 200, 5, 2, 30),
          MakeRun("dock_0.yaml", "converged", 100, 10, 1, 50), MakeRun("dock_1.yaml", "converged", 300, 20, 3, 70),
          MakeRun("dock_2.yaml", "max_iterations", 900, 300, 6, 400)};
}

TEST(Benchmark, AggregatesPerFamilyAndOverallAsComputedByHand) {
  const BenchmarkTable t = Aggregate(FixedRuns());
  ASSERT_EQ(t.families.size(), 2u);
  const BenchmarkStats& dock = t.families.at("dock");
  EXPECT_EQ(dock.count, 3);
  EXPECT_EQ(dock.converged, 2);
  EXPECT_DOUBLE_EQ(dock.success_rate, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(dock.wall_median, 300);
  EXPECT_DOUBLE_EQ(dock.wall_p95, 840);  // 300 + 0.9 (900 - 300)
  EXPECT_DOUBLE_EQ(dock.wall_max, 900);
  EXPECT_DOUBLE_EQ(dock.iterations_median, 15);  // converged only
  EXPECT_DOUBLE_EQ(dock.cusps_median, 2);
  EXPECT_DOUBLE_EQ(dock.path_length_median, 60);
  const BenchmarkStats& corridor = t.families.at("corridor");
  EXPECT_EQ(corridor.count, 2);
  EXPECT_EQ(corridor.converged, 1);
  EXPECT_DOUBLE_EQ(corridor.success_rate, 0.5);
  EXPECT_DOUBLE_EQ(corridor.wall_median, 200);  // the bad input was never planned
  EXPECT_DOUBLE_EQ(corridor.wall_max, 200);
  EXPECT_EQ(t.overall.count, 5);
  EXPECT_EQ(t.overall.converged, 3);
  EXPECT_DOUBLE_EQ(t.overall.success_rate, 0.6);
  EXPECT_DOUBLE_EQ(t.overall.wall_median, 250);
  EXPECT_DOUBLE_EQ(t.overall.wall_p95, 810);  // rank 2.85 of {100, 200, 300, 900}
  EXPECT_DOUBLE_EQ(t.overall.iterations_median, 10);
  EXPECT_DOUBLE_EQ(t.overall.cusps_median, 2);
  EXPECT_DOUBLE_EQ(t.overall.path_length_median, 50);
  ASSERT_EQ(t.failures.size(), 2u);
  EXPECT_EQ(t.failures[0].file, "corridor_0.yaml");
  EXPECT_EQ(t.failures[1].file, "dock_2.yaml");
}

TEST(Benchmark, JsonHasTheStableKeysAndNullForMissingFigures) {
  std::vector<BenchmarkRun> runs = FixedRuns();
  runs.push_back(MakeRun("cluttered_0.yaml", "step_too_small", 50, 7, 0, 0));
  const nlohmann::json j = BenchmarkJson(Aggregate(runs));
  for (const char* family : {"dock", "corridor", "cluttered"}) {
    const nlohmann::json& f = j["families"][family];
    for (const char* key : {"count", "converged", "success_rate", "wall_ms", "iterations_median", "cusps_median",
                            "path_length_median"}) {
      EXPECT_TRUE(f.contains(key)) << family << " " << key;
    }
    for (const char* key : {"median", "p95", "max"}) EXPECT_TRUE(f["wall_ms"].contains(key)) << key;
  }
  EXPECT_TRUE(j["families"]["cluttered"]["iterations_median"].is_null());  // nothing converged
  EXPECT_DOUBLE_EQ(j["overall"]["wall_ms"]["p95"].get<double>(), Aggregate(runs).overall.wall_p95);
  ASSERT_EQ(j["failures"].size(), 3u);
  EXPECT_EQ(j["failures"][0]["status"], "bad_input");
  for (const auto& f : j["failures"]) {
    EXPECT_TRUE(f.contains("file") && f.contains("status") && f.contains("wall_ms"));
  }
  const std::string text = FormatBenchmark(Aggregate(runs));
  EXPECT_NE(text.find("dock_2.yaml"), std::string::npos);
  EXPECT_NE(text.find("overall"), std::string::npos);
}

TEST(Benchmark, PathLengthIsTheRearAxleArcLengthInScenarioUnits) {
  PlanResult r;
  r.nodes = Eigen::MatrixXd::Zero(4, 4);
  r.nodes.col(1).head(2) << 0.3, 0.4;  // 0.5 m
  r.nodes.col(2).head(2) << 0.3, 0.4;  // standing still
  r.nodes.col(3).head(2) << 0.0, 0.0;  // 0.5 m back
  EXPECT_NEAR(PathLength(r, 0.0254), 1.0 / 0.0254, 1e-9);
  EXPECT_NEAR(PathLength(r, 1.0), 1.0, 1e-15);
  // Through the half-way points too, as plan.json's path_length: a node
  // pair 0.6 m apart with its half-way point 0.4 m to the side.
  r.nodes = Eigen::MatrixXd::Zero(4, 2);
  r.nodes(StateIndex::kX, 1) = 0.6;
  r.midpoints = Eigen::MatrixXd::Zero(4, 1);
  r.midpoints.col(0).head(2) << 0.3, 0.4;
  EXPECT_NEAR(PathLength(r, 1.0), 1.0, 1e-15);
  EXPECT_EQ(PathLength(r, 1.0), io::PathLength(r));
}

TEST(Benchmark, AScenarioThatDoesNotLoadIsABadInputRunWithItsMessage) {
  const auto path = std::filesystem::temp_directory_path() / ("cartrailer_bench_bad_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << "name: x\nunits: {length: inch, angle: degree}\n";
  const BenchmarkRun r = RunScenarioFile(path.string());
  EXPECT_EQ(r.status, "bad_input");
  EXPECT_NE(r.message.find("vehicle"), std::string::npos) << r.message;
  EXPECT_FALSE(r.planned());
  std::filesystem::remove(path);
  EXPECT_THROW(ScenarioFiles("/nonexistent/dir"), Error);
}

}  // namespace
}  // namespace cartrailer::report::benchmark_test
