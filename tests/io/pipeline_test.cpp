// The pipeline API (io/pipeline.h): SimulateScenario is the composition of
// the library's steps that `cartrailer simulate` runs, returned as data.
#include "cartrailer/io/pipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "cartrailer/control/tracking.h"
#include "cartrailer/model/error.h"
#include "cartrailer/sim/calibration_mode.h"

namespace cartrailer::io::pipeline_test {
namespace {

const Scenario& Dock() {
  static const Scenario s = LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/dock_trailer.yaml");
  return s;
}

const ScenarioPlan& DockPlan() {
  static const ScenarioPlan p = PlanScenario(Dock());
  return p;
}

// The independent answer: the steps called one by one, as main.cpp did
// before SimulateScenario existed.
TEST(SimulateScenario, NominalRunEqualsTheStepsComposedByHand) {
  const Scenario& s = Dock();
  ASSERT_TRUE(DockPlan().converged());
  SimulateScenarioOptions o;
  o.plan = DockPlan().result;
  o.seed = 4;
  const SimulationResult r = SimulateScenario(s, o);
  ASSERT_EQ(r.status, SimulationStatus::kSimulated) << ToString(r.status);
  EXPECT_TRUE(r.plan_given);
  EXPECT_FALSE(r.calibrated);  // nominal: ideal actuators, no calibration drive

  const Trajectory t = GenerateTrajectory(s.problem.vehicle, DockPlan().result, s.trajectory);
  const FiniteHorizonLqrResult g =
      ComputeTrackingGains(s.problem.vehicle, t, s.tracking.Weights(s.problem.vehicle.state_dim()));
  AutonomousOptions a;
  a.seed = 4;
  const AutonomousLog log = RunAutonomous(s.problem.vehicle, t, g, ProfileByName("nominal"), a);
  EXPECT_EQ(r.trajectory.x_d, t.x_d);
  ASSERT_EQ(r.gains.K.size(), g.K.size());
  EXPECT_EQ(r.gains.K[0], g.K[0]);
  ASSERT_EQ(r.log.rows(), log.rows());
  EXPECT_EQ(r.log.x_true, log.x_true);
  const SimulationSummary sum = Summarize(s, log);
  EXPECT_EQ(r.summary.max_position_error, sum.max_position_error);
  EXPECT_EQ(r.collided(), sum.clearance.collided);
  EXPECT_EQ(r.summary_json["plan_iterations"], DockPlan().result.iterations);
  EXPECT_EQ(r.summary_json["set_points"], t.num_points());
  EXPECT_EQ(r.summary_json["profile"], "nominal");
}

TEST(SimulateScenario, RealisticProfileRunsTheCalibrationDriveFirst) {
  SimulateScenarioOptions o;
  o.plan = DockPlan().result;
  o.profile = "realistic";
  o.seed = 2;
  const SimulationResult r = SimulateScenario(Dock(), o);
  ASSERT_EQ(r.status, SimulationStatus::kSimulated);
  EXPECT_TRUE(r.calibrated);
  CalibrationOptions co;
  co.seed = 2;
  const CalibrationRun cal = RunCalibration(Dock().problem.vehicle, ProfileByName("realistic"),
                                            r.trajectory.x_d.col(0), co);
  EXPECT_EQ(r.calibration_estimate, cal.result.steer);
  EXPECT_EQ(r.calibration_error, cal.result.steer - cal.true_steer);
  EXPECT_DOUBLE_EQ(r.summary_json["calibration_error_deg"].get<double>(), r.calibration_error * 180 / M_PI);
}

TEST(SimulateScenario, AGivenCalibrationIsBelievedWithoutADrive) {
  SimulateScenarioOptions o;
  o.plan = DockPlan().result;
  o.profile = "realistic";
  o.calibration = CalibrationFile{0.02, 0.015, true};
  const SimulationResult r = SimulateScenario(Dock(), o);
  ASSERT_EQ(r.status, SimulationStatus::kSimulated);
  EXPECT_TRUE(r.calibrated);
  EXPECT_EQ(r.calibration_estimate, 0.02);
  EXPECT_DOUBLE_EQ(r.calibration_error, 0.005);
}

TEST(SimulateScenario, AnUnconvergedPlanIsAStatusAndNothingIsDriven) {
  SimulateScenarioOptions o;
  PlanResult p = DockPlan().result;
  p.status = PlanStatus::kMaxIterations;
  o.plan = p;
  const SimulationResult r = SimulateScenario(Dock(), o);
  EXPECT_EQ(r.status, SimulationStatus::kPlanNotConverged);
  EXPECT_EQ(r.plan.coefficients, p.coefficients);  // the best iterate is kept
  EXPECT_EQ(r.log.rows(), 0);
  EXPECT_EQ(r.trajectory.num_points(), 0);
}

TEST(SimulateScenario, AnUnknownProfileIsBadInputNamingIt) {
  SimulateScenarioOptions o;
  o.plan = DockPlan().result;
  o.profile = "bumpy";
  try {
    SimulateScenario(Dock(), o);
    FAIL() << "no Error for an unknown profile";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bumpy"), std::string::npos) << e.what();
  }
}

TEST(MakeTrajectory, ATrajectoryBeyondTheMemoryBoundIsBadInput) {
  EXPECT_THROW(MakeTrajectory(Dock(), DockPlan().result, std::size_t{1000}), Error);
  const TrajectoryAndGains tg = MakeTrajectory(Dock(), DockPlan().result);
  EXPECT_TRUE(tg.ok());
  EXPECT_EQ(static_cast<int>(tg.gains.K.size()), tg.trajectory.num_points() - 1);
}

TEST(ReadCalibrationFile, AMissingFieldIsNamedWithTheFile) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("ct_calibration_" + std::to_string(::getpid()) + ".json");
  std::ofstream(p) << "{\"estimate_deg\": 1.5}";
  try {
    ReadCalibrationFile(p.string());
    FAIL() << "no Error for a missing true_deg";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(p.string()), std::string::npos) << what;
    EXPECT_NE(what.find("true_deg"), std::string::npos) << what;
  }
  std::ofstream(p) << "{\"estimate_deg\": 1.5, \"true_deg\": 1.0, \"inside_table\": true}";
  const CalibrationFile f = ReadCalibrationFile(p.string());
  EXPECT_DOUBLE_EQ(f.estimate, 1.5 * M_PI / 180);
  EXPECT_DOUBLE_EQ(f.truth, M_PI / 180);
  EXPECT_TRUE(f.inside_table);
  std::filesystem::remove(p);
}

// json::value("inside_table", false) throws type_error for a string: `simulate
// --calibration` ended as an internal error instead of naming the field.
TEST(ParseCalibrationFile, AnInsideTableThatIsNotABooleanIsNamed) {
  try {
    ParseCalibrationFile(R"({"estimate_deg": 1.5, "true_deg": 1.0, "inside_table": "yes"})", "c.json");
    FAIL() << "no Error for inside_table: \"yes\"";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("c.json: inside_table"), std::string::npos) << what;
  }
  EXPECT_FALSE(ParseCalibrationFile(R"({"estimate_deg": 1.5, "true_deg": 1.0})", "c.json").inside_table);
}

}  // namespace
}  // namespace cartrailer::io::pipeline_test
