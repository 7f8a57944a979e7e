// `cartrailer generate` end to end: the files and their names, byte-identical
// reruns, and bad arguments exiting with status 2 with nothing written.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cartrailer/io/scenario.h"

namespace generate_cli_test {
namespace {

namespace fs = std::filesystem;

int RunCli(const std::string& args) {
  const int status = std::system((std::string(CT_CLI) + " " + args + " >/dev/null 2>&1").c_str());
  return WEXITSTATUS(status);
}

int RunCliTo(const std::string& args, const fs::path& out) {
  const int status = std::system((std::string(CT_CLI) + " " + args + " >" + out.string() + " 2>/dev/null").c_str());
  return WEXITSTATUS(status);
}

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("cartrailer_gen_" + name + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> Names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(GenerateCli, WritesCountLoadableScenariosNamedByFamilyAndIndex) {
  const fs::path out = TempDir("ok");
  ASSERT_EQ(RunCli("generate dock --count 3 --seed 5 -o " + out.string()), 0);
  EXPECT_EQ(Names(out), (std::vector<std::string>{"dock_0.yaml", "dock_1.yaml", "dock_2.yaml"}));
  for (const std::string& n : Names(out)) {
    EXPECT_NO_THROW(cartrailer::io::LoadScenario((out / n).string())) << n;
  }
  const fs::path again = TempDir("again");
  ASSERT_EQ(RunCli("generate dock --count 3 --seed 5 -o " + again.string()), 0);
  for (const std::string& n : Names(out)) EXPECT_EQ(Read(out / n), Read(again / n)) << n;
  const fs::path other = TempDir("other");
  ASSERT_EQ(RunCli("generate dock --count 1 --seed 6 -o " + other.string()), 0);
  EXPECT_NE(Read(out / "dock_0.yaml"), Read(other / "dock_0.yaml"));
  fs::remove_all(out);
  fs::remove_all(again);
  fs::remove_all(other);
}

TEST(GenerateCli, WitnessFlagWritesTheWitnessBesideEachScenario) {
  const fs::path out = TempDir("witness");
  ASSERT_EQ(RunCli("generate cluttered --count 1 --seed 2 --witness -o " + out.string()), 0);
  EXPECT_EQ(Names(out), (std::vector<std::string>{"cluttered_0.witness.csv", "cluttered_0.yaml"}));
  const std::string csv = Read(out / "cluttered_0.witness.csv");
  EXPECT_EQ(csv.rfind("s,x,y,steer,heading0", 0), 0u);
  fs::remove_all(out);
}

TEST(GenerateCli, BadArgumentsExitWithStatusTwoAndWriteNothing) {
  const fs::path out = TempDir("bad");
  EXPECT_EQ(RunCli("generate garage --count 2 -o " + out.string()), 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(RunCli("generate dock --count 0 -o " + out.string()), 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(RunCli("generate dock --count -3 -o " + out.string()), 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(RunCli("generate dock -o " + out.string()), 2);  // --count is required
  EXPECT_FALSE(fs::exists(out));
  // A directory that cannot be made: below a regular file.
  const fs::path file = fs::temp_directory_path() / ("cartrailer_gen_file" + std::to_string(::getpid()));
  std::ofstream(file) << "x";
  EXPECT_EQ(RunCli("generate dock --count 1 -o " + (file / "sub").string()), 2);
  EXPECT_FALSE(fs::exists(file / "sub"));
  fs::remove(file);
}

}  // namespace

namespace {

TEST(BenchmarkCli, PlansADirectoryAndReportsFailuresAsJson) {
  const fs::path dir = TempDir("bench");
  fs::create_directories(dir);
  fs::copy_file(fs::path(CT_SOURCE_DIR) / "scenarios/parallel_park.yaml", dir / "parallel_park_0.yaml");
  std::ofstream(dir / "broken_0.yaml") << "name: broken\nunits: {length: inch, angle: degree}\n";
  std::ofstream(dir / "notes.txt") << "not a scenario";
  const fs::path json = dir / "table.json";
  const fs::path out = dir / "stdout.json";
  ASSERT_EQ(RunCliTo("benchmark " + dir.string() + " --json -o " + json.string(), out), 0);
  const nlohmann::json printed = nlohmann::json::parse(Read(out));
  const nlohmann::json written = nlohmann::json::parse(Read(json));
  EXPECT_EQ(printed, written);
  EXPECT_EQ(written["overall"]["count"], 2);
  EXPECT_EQ(written["families"]["parallel_park"]["count"], 1);
  EXPECT_EQ(written["families"]["parallel_park"]["converged"], 1);
  EXPECT_TRUE(written["families"]["parallel_park"]["wall_ms"].contains("p95"));
  EXPECT_GT(written["families"]["parallel_park"]["path_length_median"].get<double>(), 0);
  ASSERT_EQ(written["failures"].size(), 1u);
  EXPECT_EQ(written["failures"][0]["file"], "broken_0.yaml");
  EXPECT_EQ(written["failures"][0]["status"], "bad_input");
  EXPECT_TRUE(written["failures"][0].contains("message"));
  fs::remove_all(dir);
}

TEST(BenchmarkCli, BadInputExitsWithStatusTwo) {
  EXPECT_EQ(RunCli("benchmark /nonexistent_dir_cartrailer"), 2);
  const fs::path empty = TempDir("bench_empty");
  fs::create_directories(empty);
  EXPECT_EQ(RunCli("benchmark " + empty.string()), 2);  // no scenario in it
  fs::copy_file(fs::path(CT_SOURCE_DIR) / "scenarios/parallel_park.yaml", empty / "parallel_park.yaml");
  EXPECT_EQ(RunCli("benchmark " + empty.string() + " -o /nonexistent_dir_cartrailer/t.json"), 2);
  EXPECT_EQ(RunCli("benchmark"), 2);
  fs::remove_all(empty);
}

}  // namespace
}  // namespace generate_cli_test
