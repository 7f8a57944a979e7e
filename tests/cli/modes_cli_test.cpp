// `cartrailer calibrate`, `teleop` and `test` end to end: their outputs and
// files, and exit status 2 with a message naming the flag on bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>


namespace modes_cli_test {
namespace {

namespace fs = std::filesystem;

struct Output {
  int status = -1;
  std::string out, err;
};

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("cartrailer_modes_" + name + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Output RunCli(const std::string& args, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const int status = std::system((std::string(CT_CLI) + " " + args + " </dev/null >" + out.string() + " 2>" +
                                  err.string())
                                     .c_str());
  return {WEXITSTATUS(status), Slurp(out), Slurp(err)};
}

TEST(CalibrateCli, JsonCarriesEstimateTruthAndErrorAndTheEstimateIsWithinATenthOfADegree) {
  const fs::path dir = TempDir("json");
  const Output o = RunCli("calibrate --true-steer 4 --seed 3 --json", dir);
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(o.out);
  EXPECT_DOUBLE_EQ(j["true_deg"].get<double>(), 4.0);
  EXPECT_NEAR(j["estimate_deg"].get<double>(), 4.0, 0.1);
  EXPECT_NEAR(j["error_deg"].get<double>(), j["estimate_deg"].get<double>() - 4.0, 1e-12);
  fs::remove_all(dir);
}

TEST(CalibrateCli, OutputDirGetsCalibrationJsonAndTheRatioCurveOfFigureFive) {
  const fs::path dir = TempDir("files");
  const Output o = RunCli("calibrate --profile nominal --true-steer -2 -o " + (dir / "cal").string(), dir);
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(Slurp(dir / "cal/calibration.json"));
  EXPECT_DOUBLE_EQ(j["true_deg"].get<double>(), -2.0);
  EXPECT_NEAR(j["estimate_deg"].get<double>(), -2.0, 0.1);
  EXPECT_TRUE(j["inside_table"].get<bool>());
  std::ifstream csv(dir / "cal/calibration.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "steer_deg,ratio");
  int rows = 0;
  double at_zero = 0, first_deg = 0, last_deg = 0;
  while (std::getline(csv, line)) {
    double deg = 0, ratio = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf", &deg, &ratio), 2) << line;
    if (rows == 0) first_deg = deg;
    last_deg = deg;
    if (deg == 0) at_zero = ratio;
    ++rows;
  }
  EXPECT_EQ(rows, 181);
  EXPECT_EQ(first_deg, -90);
  EXPECT_EQ(last_deg, 90);
  EXPECT_NEAR(at_zero, 1.0, 1e-9);  // straight ahead both wheels roll the same
  fs::remove_all(dir);
}

TEST(CalibrateCli, ASteeringAngleBeyondTheHardStopsExitsTwoNamingTheFlag) {
  const fs::path dir = TempDir("bad");
  const Output o = RunCli("calibrate --true-steer 20 -o " + (dir / "cal").string(), dir);
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("--true-steer"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir / "cal"));
  fs::remove_all(dir);
}

TEST(TestCli, ASteeringStepReportsItsFiguresAndLogsEveryPeriod) {
  const fs::path dir = TempDir("test");
  const Output o =
      RunCli("test --channel steer --input step --amplitude 6 --duration 1 --json --log " + (dir / "t.csv").string(),
             dir);
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["unit"], "deg");
  EXPECT_GT(j["rise_time_s"].get<double>(), 0.0);
  EXPECT_LT(std::abs(j["steady_state_error"].get<double>()), 0.1);
  const std::string log = Slurp(dir / "t.csv");
  EXPECT_EQ(log.substr(0, log.find('\n')), "t,setpoint,measured,pwm,true");
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1 + 201);  // header + 1 s of 5 ms rows
  EXPECT_EQ(RunCli("test --channel steer --amplitude 40", dir).status, 2);
  fs::remove_all(dir);
}

TEST(TeleopCli, AScriptInSimulatedTimeDrivesTheScenarioCarAndWritesTheLog) {
  const fs::path dir = TempDir("teleop");
  const std::string scenario = std::string(CT_SOURCE_DIR) + "/scenarios/parallel_park.yaml";
  const Output o = RunCli("teleop " + scenario + " --sim-time --script \"0.11:w 0.11:w 2.11:space 3:q\" --log " +
                              (dir / "teleop.csv").string(),
                          dir);
  ASSERT_EQ(o.status, 0) << o.err;
  // parallel_park starts at (-10, -15) in: 4 in/s for 2 s forward is x = -2.
  EXPECT_NE(o.out.find("ended at x -2.00 y -15.00 inch"), std::string::npos) << o.out;
  const std::string log = Slurp(dir / "teleop.csv");
  EXPECT_EQ(log.substr(0, 12), "t,x_est,y_es");
  EXPECT_NE(log.find(",up+up\n"), std::string::npos);  // the keys are in the log
  EXPECT_EQ(RunCli("teleop " + scenario + " --sim-time", dir).status, 2);  // simulated time needs a script
  EXPECT_EQ(RunCli("teleop " + scenario + " --sim-time --script 1:x", dir).status, 2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace modes_cli_test
