// `cartrailer simulate` end to end: its files and their columns, reuse of an
// earlier plan, and the summary's contract keys.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace simulate_cli_test {
namespace {

namespace fs = std::filesystem;

int RunCli(const std::string& args) {
  return WEXITSTATUS(std::system((std::string(CT_CLI) + " " + args + " >/dev/null 2>&1").c_str()));
}

std::string FirstLine(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  return line;
}

TEST(SimulateCli, WritesTrajectoryGainsLogAndSummaryWithTheContractColumns) {
  const fs::path out = fs::temp_directory_path() / ("cartrailer_sim_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string scenario = std::string(CT_SOURCE_DIR) + "/scenarios/dock_trailer.yaml";
  ASSERT_EQ(RunCli("simulate " + scenario + " -o " + out.string() + " --profile realistic --seed 3"), 0);
  EXPECT_EQ(FirstLine(out / "trajectory.csv"), "t,x,y,steer,heading0,heading1,u1,u2");
  EXPECT_EQ(FirstLine(out / "gains.csv").rfind("t,k_u1_x,k_u1_y,k_u1_steer,k_u1_heading0,k_u1_heading1,k_u2_x", 0), 0u);
  const std::string log = FirstLine(out / "log.csv");
  EXPECT_EQ(log.rfind("t,x_desired,x_estimated,x_true,y_desired,y_estimated,y_true,steer_desired,steer_estimated,"
                      "steer_true,heading0_desired,heading0_estimated,heading0_true,heading1_desired,"
                      "heading1_estimated,heading1_true,",
                      0),
            0u)
      << log;
  EXPECT_NE(log.find("enc_drive"), std::string::npos);
  std::ifstream in(out / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key : {"max_position_error", "final_position_error", "max_heading_error_deg",
                          "max_jackknife_error_deg", "min_clearance", "collided", "wall_time_ms"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_FALSE(j["collided"].get<bool>());
  EXPECT_FALSE(j["plan_reused"].get<bool>());
  // A second run in the same directory reuses the plan.
  ASSERT_EQ(RunCli("simulate " + scenario + " -o " + out.string() + " --profile realistic --seed 3"), 0);
  std::ifstream in2(out / "summary.json");
  EXPECT_TRUE(nlohmann::json::parse(in2)["plan_reused"].get<bool>());
  EXPECT_EQ(RunCli("simulate " + scenario + " -o " + out.string() + " --profile bumpy"), 2);
  fs::remove_all(out);
}

}  // namespace

namespace {

TEST(SimulateCli, TakesTheCalibrationOfAnEarlierCalibrateRun) {
  const fs::path out = fs::temp_directory_path() / ("cartrailer_simcal_" + std::to_string(::getpid()));
  fs::remove_all(out);
  ASSERT_EQ(RunCli("calibrate --true-steer 1.2 -o " + (out / "cal").string()), 0);
  ASSERT_EQ(RunCli("simulate " + std::string(CT_SOURCE_DIR) + "/scenarios/parallel_park.yaml -o " +
                   (out / "run").string() + " --profile realistic --calibration " +
                   (out / "cal" / "calibration.json").string()),
            0);
  std::ifstream in(out / "run" / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["calibrated"].get<bool>());
  EXPECT_NEAR(j["calibration_estimate_deg"].get<double>(), 1.2, 0.1);
  EXPECT_FALSE(j["collided"].get<bool>());
  EXPECT_TRUE(fs::exists(out / "run" / "calibration.csv"));
  EXPECT_EQ(RunCli("simulate " + std::string(CT_SOURCE_DIR) + "/scenarios/parallel_park.yaml -o " +
                   (out / "bad").string() + " --calibration /nonexistent.json"),
            2);
  fs::remove_all(out);
}

}  // namespace
}  // namespace simulate_cli_test
