// The pipeline API (io/pipeline.h): SimulateScenario is the composition of
// the library's steps that `cartrailer simulate` runs, returned as data.
#include "cartrailer/io/pipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "cartrailer/control/tracking.h"
#include "cartrailer/io/plan_io.h"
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

// The exact check holds at the planner's own nodes; with too few steps they
// are not a motion of the vehicle. The paper's dock with 400 steps: the
// integration's errors (each step against two half steps) are far below
// the margin and nothing is said. With 40 steps (from the 400-step plan's
// coefficients, the given start alone, so it converges in a few
// iterations): they are large, plan.json carries them and a warning names
// planner.steps and a count that would do.
TEST(PlanScenario, AnIntegrationTooCoarseForThePathIsWarnedAbout) {
  Scenario s = LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/dock_trailer.yaml");
  const ScenarioPlan fine = PlanScenario(s);
  ASSERT_TRUE(fine.converged());
  EXPECT_TRUE(fine.warnings.empty());
  EXPECT_LT(fine.json["integration_error"]["position"].get<double>(), 1e-3);  // inch
  EXPECT_LT(fine.json["integration_error"]["angle"].get<double>(), 1e-2);     // degree
  EXPECT_LT(fine.json["integration_error"]["local_position"].get<double>(), 1e-2);  // inch
  EXPECT_LT(fine.json["integration_error"]["local_angle"].get<double>(), 1e-2);     // degree
  EXPECT_TRUE(fine.json["warnings"].empty());
  const std::filesystem::path csv =
      std::filesystem::temp_directory_path() / ("cartrailer_coarse_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(csv) << CoefficientsCsv(fine.result);
  s.initial_guess.coefficients_file = csv.string();
  s.planner.num_steps = 40;
  s.fallback = false;  // the given start alone
  s.improve.iterations = 0;
  const ScenarioPlan coarse = PlanScenario(s);
  std::filesystem::remove(csv);
  ASSERT_TRUE(coarse.converged()) << coarse.result.message;
  ASSERT_EQ(coarse.warnings.size(), 1u);
  EXPECT_NE(coarse.warnings[0].find("planner.steps = 40 is too few for this path"), std::string::npos)
      << coarse.warnings[0];
  EXPECT_EQ(coarse.json["warnings"].size(), 1u);
  // The estimate is that of its path (above the bounds: a quarter of the
  // 1 in margin, 0.5 deg). The count suggested brings the summed error,
  // which falls as N^-4, below them.
  const double position = coarse.json["integration_error"]["local_position"].get<double>();
  const double angle = coarse.json["integration_error"]["local_angle"].get<double>();
  const double excess = std::max(position / 0.25, angle / 0.5);
  EXPECT_GT(excess, 1.0) << position << " in, " << angle << " deg";
  const std::string& w = coarse.warnings[0];
  const std::size_t at = w.find("raise planner.steps to about ");
  ASSERT_NE(at, std::string::npos) << w;
  const int suggested = std::stoi(w.substr(at + std::string("raise planner.steps to about ").size()));
  EXPECT_GE(suggested, 40 * std::pow(excess, 0.25));
  EXPECT_LE(suggested, 1.2 * 40 * std::pow(excess, 0.25) + 100);
  EXPECT_EQ(suggested % 100, 0);
  // With the count suggested the same start converges with no warning.
  s.planner.num_steps = suggested;
  std::ofstream(csv) << CoefficientsCsv(coarse.result);
  const ScenarioPlan refined = PlanScenario(s);
  std::filesystem::remove(csv);
  ASSERT_TRUE(refined.converged()) << refined.result.message;
  EXPECT_TRUE(refined.warnings.empty()) << refined.warnings[0];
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

// A car (metres) whose start is its goal, without room, obstacles or a
// planner section: planned at once (the path that stays, plan/auto_plan.h).
std::string CarAtItsGoal(const std::string& name) {
  return "name: " + name + R"(
units: {length: meter, angle: degree}
vehicle: {wheelbase: 2.9, length: 4.9, width: 1.9, rear_overhang: 1.0, trailers: []}
start: {x: 0, y: 0, steer: 0, heading: [0]}
goal: {x: 0, y: 0, steer: 0, heading: [0]}
limits: {steer: 35}
)";
}

// The one-line summary of a plan: without a room or obstacles it says there
// is nothing to clear (the check's clearance is then its "infinite" 1e300,
// which it printed); with a room, the clearance.
TEST(PlanScenario, TheSummarySaysNothingIsToClearWithoutARoomOrObstacles) {
  const std::string base = CarAtItsGoal("here");
  const Scenario open = ParseScenario(base, "here.yaml");
  const ScenarioPlan a = PlanScenario(open);
  ASSERT_TRUE(a.converged());
  const std::string sa = Summary(open, a.result, a.check);
  EXPECT_NE(sa.find("no room or obstacles to clear"), std::string::npos) << sa;
  EXPECT_EQ(sa.find("e+300"), std::string::npos) << sa;
  const Scenario roomed = ParseScenario(base + "room: {box: {x: [-10, 10], y: [-10, 10]}}\n", "here.yaml");
  const ScenarioPlan b = PlanScenario(roomed);
  ASSERT_TRUE(b.converged());
  const std::string sb = Summary(roomed, b.result, b.check);
  // (the car's nose is 4.9 - 1.0 ahead of its rear axle, at x = 0: 10 - 3.9 from the wall)
  EXPECT_NE(sb.find("min clearance 6.1 meter"), std::string::npos) << sb;
}

// A scenario's stages are planned from its own named guess; with the
// automatic planner (no initial_guess) they are not used, and the plan says
// so rather than dropping them silently.
TEST(PlanScenario, StagesWithoutANamedGuessAreWarnedAboutAsUnused) {
  const std::string base = CarAtItsGoal("staged") +
                           "room: {box: {x: [-10, 10], y: [-10, 10]}}\n"
                           "obstacles: [{name: pillar, box: {x: [5, 6], y: [5, 6]}}]\n";
  const std::string stages = "  stages: [{name: a, obstacles: []}, {name: b, obstacles: all}]\n";
  auto warned = [](const ScenarioPlan& p) {
    for (const std::string& w : p.warnings) {
      if (w.find("planner.stages") != std::string::npos) return true;
    }
    return false;
  };
  const ScenarioPlan automatic = PlanScenario(ParseScenario(base + "planner:\n" + stages, "staged.yaml"));
  EXPECT_TRUE(warned(automatic));
  const ScenarioPlan named = PlanScenario(
      ParseScenario(base + "planner:\n  initial_guess: {shape: zero}\n" + stages, "staged.yaml"));
  EXPECT_FALSE(warned(named));
  EXPECT_FALSE(warned(PlanScenario(ParseScenario(base, "staged.yaml"))));
}

// Headings are continuous: a goal a full turn or more from the start's
// heading is planned as that many turns, and the plan's warnings say so,
// with the heading that means the same pose. More than half a turn: the
// long way round, with the heading of the short way. Less: nothing.
TEST(PlanScenario, AGoalHeadingAFullTurnFromTheStartsIsWarnedAbout) {
  auto TurnWarning = [](const ScenarioPlan& p) -> std::string {
    for (const std::string& w : p.warnings) {
      if (w.find("goal.heading[0]") != std::string::npos) return w;
    }
    return "";
  };
  std::string turned = CarAtItsGoal("turned");
  turned.replace(turned.find("goal: {x: 0, y: 0, steer: 0, heading: [0]}"), 42,
                 "goal: {x: 12, y: 0, steer: 0, heading: [-370]}");
  const ScenarioPlan a = PlanScenario(ParseScenario(turned, "turned.yaml"));
  const std::string w = TurnWarning(a);
  EXPECT_NE(w.find("1.028 turns clockwise"), std::string::npos) << w;
  EXPECT_NE(w.find("goal.heading[0] = -10 degree"), std::string::npos) << w;
  // Whole turns, with the round-off of degrees: -354 to -714 is one.
  std::string whole = CarAtItsGoal("whole");
  whole.replace(whole.find("start: {x: 0, y: 0, steer: 0, heading: [0]}"), 43,
                "start: {x: 0, y: 0, steer: 0, heading: [-354]}");
  whole.replace(whole.find("goal: {x: 0, y: 0, steer: 0, heading: [0]}"), 42,
                "goal: {x: 12, y: 0, steer: 0, heading: [-714]}");
  const std::string ww = TurnWarning(PlanScenario(ParseScenario(whole, "whole.yaml")));
  EXPECT_NE(ww.find("1 turns clockwise"), std::string::npos) << ww;
  EXPECT_NE(ww.find("goal.heading[0] = -354 degree"), std::string::npos) << ww;
  EXPECT_EQ(ww.find("trailers"), std::string::npos) << ww;
  std::string long_way = turned;
  long_way.replace(long_way.find("[-370]"), 6, "[-350]");
  const std::string wl = TurnWarning(PlanScenario(ParseScenario(long_way, "long_way.yaml")));
  EXPECT_NE(wl.find("350 degrees clockwise"), std::string::npos) << wl;
  EXPECT_NE(wl.find("the long way round"), std::string::npos) << wl;
  EXPECT_NE(wl.find("give goal.heading[0] = 10 degree"), std::string::npos) << wl;
  std::string half = turned;
  half.replace(half.find("[-370]"), 6, "[-170]");
  EXPECT_EQ(TurnWarning(PlanScenario(ParseScenario(half, "half.yaml"))), "");
}

}  // namespace
}  // namespace cartrailer::io::pipeline_test
