// `cartrailer simulate --fault KIND[@T]`: a bad fault is refused before
// anything is written (exit 2, naming the choices); an injected fault is
// detected, stops the car and is recorded in summary.json (exit 1); a run
// without one records no fault (exit 0).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace fault_cli_test {
namespace {

namespace fs = std::filesystem;

int RunCli(const std::string& args, const fs::path& err) {
  return WEXITSTATUS(
      std::system((std::string(CT_CLI) + " " + args + " >/dev/null 2>" + err.string()).c_str()));
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(FaultCli, ABadFaultIsExitTwoNamingTheKindsAndWritesNothing) {
  const fs::path out = fs::temp_directory_path() / ("cartrailer_fault_bad_" + std::to_string(::getpid()));
  const fs::path err = out.string() + ".err";
  fs::remove_all(out);
  const std::string scenario = std::string(CT_SOURCE_DIR) + "/scenarios/parallel_park.yaml";
  EXPECT_EQ(RunCli("simulate " + scenario + " -o " + out.string() + " --fault steer_stuk@3", err), 2);
  EXPECT_FALSE(fs::exists(out));
  const std::string message = Slurp(err);
  EXPECT_NE(message.find("--fault: unknown fault 'steer_stuk'"), std::string::npos) << message;
  EXPECT_NE(message.find("steer_stuck"), std::string::npos) << message;
  EXPECT_EQ(RunCli("simulate " + scenario + " -o " + out.string() + " --fault drive_dead@x", err), 2);
  EXPECT_FALSE(fs::exists(out));
  fs::remove(err);
}

TEST(FaultCli, AnInjectedFaultStopsTheRunWithExitOneAndIsInTheSummary) {
  const fs::path out = fs::temp_directory_path() / ("cartrailer_fault_" + std::to_string(::getpid()));
  const fs::path err = out.string() + ".err";
  fs::remove_all(out);
  const std::string scenario = std::string(CT_SOURCE_DIR) + "/scenarios/parallel_park.yaml";
  ASSERT_EQ(RunCli("simulate " + scenario + " -o " + out.string() + " --fault drive_dead@10", err), 1);
  nlohmann::json j = nlohmann::json::parse(Slurp(out / "summary.json"));
  EXPECT_EQ(j["stop"], "fault");
  EXPECT_EQ(j["injected_fault"], "drive_dead@10");
  EXPECT_EQ(j["fault"]["kind"], "drive_deviation");
  EXPECT_GE(j["fault"]["time_s"].get<double>(), 10.0);
  EXPECT_FALSE(j["collided"].get<bool>());
  EXPECT_NE(Slurp(err).find("simulate: fault at t = "), std::string::npos);
  // Without a fault: none recorded, exit 0.
  ASSERT_EQ(RunCli("simulate " + scenario + " -o " + out.string(), err), 0);
  j = nlohmann::json::parse(Slurp(out / "summary.json"));
  EXPECT_EQ(j["stop"], "none");
  EXPECT_TRUE(j["fault"].is_null());
  EXPECT_TRUE(j["injected_fault"].is_null());
  fs::remove_all(out);
  fs::remove(err);
}

}  // namespace
}  // namespace fault_cli_test
