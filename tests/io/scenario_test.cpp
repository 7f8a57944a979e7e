// The scenario loader: the paper's files load with their numbers, and every
// kind of bad input is rejected with a message naming the field and the fix.
#include "cartrailer/io/scenario.h"

#include <gtest/gtest.h>

#include "cartrailer/model/error.h"

namespace cartrailer::io::scenario_test {
namespace {

const char* kValid = R"(
name: t
units: {length: inch, angle: degree}
vehicle: {wheelbase: 26.5, length: 48, width: 18.5, rear_overhang: 9,
          trailers: [{hitch_offset: 9, hitch_to_axle: 33, length: 39, width: 22.5}]}
start: {x: -69, y: -12.875, steer: 0, heading: [0, 0]}
goal:  {x: 0, y: -12.875, steer: 0, heading: [90, 90]}
limits: {steer: 12, jackknife: [70]}
room: {box: {x: [-122, 90], y: [-64, 110]}}
obstacles:
  - {name: left, box: {x: [-39.25, -15.25], y: [-64, -40]}}
planner: {fourier_terms: 51, steps: 400, clearance_margin: 1.0}
)";

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// planner.basis: the cosine series unless the scenario names the paper's
// Fourier series (as the paper's four do).
TEST(Scenario, TheBasisIsTheCosineSeriesUnlessTheScenarioNamesFourier) {
  EXPECT_EQ(ParseScenario(kValid, "t.yaml").planner.basis, InputBasis::kCosine);
  const std::string fourier = Replace(kValid, "fourier_terms: 51,", "fourier_terms: 51, basis: fourier,");
  EXPECT_EQ(ParseScenario(fourier, "t.yaml").planner.basis, InputBasis::kFourier);
  const std::string cosine = Replace(kValid, "fourier_terms: 51,", "fourier_terms: 51, basis: cosine,");
  EXPECT_EQ(ParseScenario(cosine, "t.yaml").planner.basis, InputBasis::kCosine);
  for (const char* name : {"dock_trailer", "double_trailer_park", "parallel_park", "parallel_park_35deg"}) {
    EXPECT_EQ(LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/" + name + ".yaml").planner.basis,
              InputBasis::kFourier)
        << name;
  }
}

// planner.search_frame: the goal's frame unless the scenario names the
// scene's.
TEST(Scenario, TheSearchFrameIsTheGoalsUnlessTheScenarioNamesTheScenes) {
  EXPECT_TRUE(ParseScenario(kValid, "t.yaml").search_in_goal_frame);
  const std::string scene = Replace(kValid, "fourier_terms: 51,", "fourier_terms: 51, search_frame: scene,");
  EXPECT_FALSE(ParseScenario(scene, "t.yaml").search_in_goal_frame);
  const std::string goal = Replace(kValid, "fourier_terms: 51,", "fourier_terms: 51, search_frame: goal,");
  EXPECT_TRUE(ParseScenario(goal, "t.yaml").search_in_goal_frame);
}

// Without a clearance_margin (no planner section, or one without the key),
// the margin is a hundredth of the wheelbase, in any unit: the same
// vehicle in inches and in metres keeps the same margin.
TEST(Scenario, TheDefaultClearanceMarginIsAHundredthOfTheWheelbase) {
  const double wheelbase = 26.5 * 0.0254;
  const Scenario none = ParseScenario(Replace(kValid, "planner: {fourier_terms: 51, steps: 400, clearance_margin: 1.0}\n", ""), "t.yaml");
  EXPECT_DOUBLE_EQ(none.problem.clearance_margin, 0.01 * wheelbase);
  const Scenario without = ParseScenario(Replace(kValid, ", clearance_margin: 1.0}", "}"), "t.yaml");
  EXPECT_DOUBLE_EQ(without.problem.clearance_margin, 0.01 * wheelbase);
  std::string metric = Replace(kValid, "length: inch", "length: meter");
  metric = Replace(metric, ", clearance_margin: 1.0}", "}");
  const Scenario in_metres = ParseScenario(metric, "t.yaml");
  EXPECT_DOUBLE_EQ(in_metres.problem.clearance_margin, 0.01 * 26.5);
  EXPECT_DOUBLE_EQ(ParseScenario(kValid, "t.yaml").problem.clearance_margin, 1.0 * 0.0254);
}

// The loader's message for `text`, or "" when it loads.
std::string Message(const std::string& text) {
  try {
    ParseScenario(text, "bad.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// Coordinates so far from the origin that doubles there are coarser than
// the goal tolerance are refused, naming the field; 1e9 m (a geodetic
// frame's) are not (the scenario then fails for its room, not for this).
TEST(Scenario, CoordinatesTooFarFromTheOriginForTheGoalToleranceAreRefused) {
  const std::string far = Message(Replace(kValid, "start: {x: -69,", "start: {x: 4e13,"));
  EXPECT_NE(far.find("too far from the origin"), std::string::npos) << far;
  EXPECT_NE(far.find("start"), std::string::npos) << far;
  EXPECT_NE(far.find("subtract a reference point"), std::string::npos) << far;
  const std::string goal = Message(Replace(kValid, "goal:  {x: 0, y: -12.875,", "goal:  {x: 0, y: -4e13,"));
  EXPECT_NE(goal.find("too far from the origin"), std::string::npos) << goal;
  const std::string geodetic = Message(Replace(kValid, "start: {x: -69,", "start: {x: 3.937e10,"));
  EXPECT_EQ(geodetic.find("too far from the origin"), std::string::npos) << geodetic;
  // A heading: 1e13 degrees (1.75e11 rad, 2.8e10 turns), doubles 3.05e-5
  // rad apart; the start's own asks for one within a few turns of zero.
  const std::string turns = Message(Replace(kValid, "heading: [90, 90]}", "heading: [90, 1e13]}"));
  EXPECT_NE(turns.find("goal"), std::string::npos) << turns;
  EXPECT_NE(turns.find("heading[1]"), std::string::npos) << turns;
  EXPECT_NE(turns.find("coarser than the goal tolerance"), std::string::npos) << turns;
  const std::string many = Message(Replace(kValid, "heading: [90, 90]}", "heading: [3690, 3690]}"));
  EXPECT_EQ(many.find("coarser than the goal tolerance"), std::string::npos) << many;
  EXPECT_NE(turns.find("within a few turns of the start's"), std::string::npos) << turns;
  const std::string own = Message(Replace(kValid, "heading: [0, 0]}", "heading: [1e13, 1e13]}"));
  EXPECT_NE(own.find("start"), std::string::npos) << own;
  EXPECT_NE(own.find("within a few turns of zero"), std::string::npos) << own;
}

// A trailer given a whole turn off the car (360 for 0) is told so, not to
// move it or relax the limit.
TEST(Scenario, ATrailerAWholeTurnOffTheCarIsToldToGiveItInTheSameTurn) {
  const std::string m = Message(Replace(kValid, "start: {x: -69, y: -12.875, steer: 0, heading: [0, 0]}",
                                        "start: {x: -69, y: -12.875, steer: 0, heading: [0, 360]}"));
  EXPECT_NE(m.find("give it in the same turn, 0 deg"), std::string::npos) << m;
  EXPECT_EQ(m.find("relax the limit"), std::string::npos) << m;
  const std::string bent = Message(Replace(kValid, "start: {x: -69, y: -12.875, steer: 0, heading: [0, 0]}",
                                           "start: {x: -69, y: -12.875, steer: 0, heading: [0, 80]}"));
  EXPECT_NE(bent.find("relax the limit"), std::string::npos) << bent;
  EXPECT_EQ(bent.find("whole turn"), std::string::npos) << bent;
}

TEST(Scenario, LoadsTheDockingExperimentInSiUnits) {
  const Scenario s = ParseScenario(kValid, "t.yaml");
  EXPECT_NEAR(s.problem.vehicle.params().wheelbase, 26.5 * 0.0254, 1e-12);
  EXPECT_NEAR(s.problem.vehicle.params().front_overhang, 12.5 * 0.0254, 1e-12);
  EXPECT_NEAR(s.problem.vehicle.params().trailers[0].rear_overhang, 6 * 0.0254, 1e-12);
  EXPECT_NEAR(s.problem.goal[StateIndex::Heading(1)], M_PI / 2, 1e-12);
  EXPECT_NEAR(s.problem.steer_limit, 12 * M_PI / 180, 1e-12);
  EXPECT_NEAR(s.problem.clearance_margin, 0.0254, 1e-12);
  EXPECT_EQ(s.planner.num_terms, 51);
}

TEST(Scenario, AClosedRingIsThePolygonWithoutItsRepeatedFirstVertex) {
  // GeoJSON writes a polygon's first vertex again at the end.
  const std::string open = Replace(kValid, "box: {x: [-39.25, -15.25], y: [-64, -40]}",
                                   "polygon: [[-39, -64], [-15, -64], [-15, -40], [-39, -40]]");
  const std::string closed = Replace(kValid, "box: {x: [-39.25, -15.25], y: [-64, -40]}",
                                     "polygon: [[-39, -64], [-15, -64], [-15, -40], [-39, -40], [-39, -64]]");
  const Scenario a = ParseScenario(open, "t.yaml"), b = ParseScenario(closed, "t.yaml");
  ASSERT_EQ(b.problem.obstacles.size(), 1u);
  ASSERT_EQ(b.problem.obstacles[0].pieces.size(), 1u);
  EXPECT_EQ(b.problem.obstacles[0].pieces[0].vertices(), a.problem.obstacles[0].pieces[0].vertices());
  EXPECT_EQ(b.problem.obstacles[0].pieces[0].vertices().size(), 4u);
}

TEST(Scenario, TheRoughPathFitIsByStatesUnlessTheScenarioAsksForInputs) {
  EXPECT_TRUE(ParseScenario(kValid, "t.yaml").fit_states);
  for (const char* fit : {"states", "inputs"}) {
    const std::string text =
        Replace(kValid, "clearance_margin: 1.0}", std::string("clearance_margin: 1.0, rough_path_fit: ") + fit + "}");
    EXPECT_EQ(ParseScenario(text, "t.yaml").fit_states, std::string(fit) == "states") << fit;
  }
}

TEST(Scenario, TheProjectFilesCarryThePaperNumbers) {
  const Scenario p = LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/parallel_park.yaml");
  const double in = 0.0254;
  EXPECT_NEAR(p.problem.start[StateIndex::kY], -15 * in, 1e-12);
  EXPECT_NEAR(p.problem.goal[StateIndex::kY], -48 * in, 1e-12);
  EXPECT_NEAR(p.problem.obstacles[0].pieces[0].vertices()[0].x(), -50.5 * in, 1e-12);
  const Scenario d = LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/double_trailer_park.yaml");
  EXPECT_NEAR(d.problem.goal[StateIndex::kY], -5.3 * in, 1e-12);
  EXPECT_NEAR(d.problem.JackknifeLimit(2), 60 * M_PI / 180, 1e-12);
  EXPECT_NEAR(d.problem.vehicle.params().trailers[1].hitch_offset, 6 * in, 1e-12);
  const Scenario k = LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/dock_trailer.yaml");
  EXPECT_EQ(k.stages.size(), 2u);
  EXPECT_EQ(k.stages[0].obstacle_mask, std::vector<bool>({false, false}));
  const Scenario w = LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/parallel_park_35deg.yaml");
  EXPECT_NEAR(w.problem.steer_limit, 35 * M_PI / 180, 1e-12);
}

TEST(Scenario, TrajectorySectionSelectsTheRetimingAndItsLimitsInSiUnits) {
  const Scenario d = ParseScenario(kValid, "t.yaml");
  EXPECT_EQ(d.trajectory.retiming, Retiming::kTimeOptimal);
  const Scenario s = ParseScenario(
      std::string(kValid) + "trajectory: {retiming: uniform, max_acceleration: 3, max_jackknife_rate: 20}\n", "t.yaml");
  EXPECT_EQ(s.trajectory.retiming, Retiming::kUniform);
  EXPECT_NEAR(s.trajectory.max_acceleration, 3 * 0.0254, 1e-12);
  EXPECT_NEAR(s.trajectory.max_jackknife_rate, 20 * M_PI / 180, 1e-12);
  const std::string m = Message(std::string(kValid) + "trajectory: {retiming: fastest}\n");
  EXPECT_NE(m.find("trajectory.retiming"), std::string::npos) << m;
  EXPECT_NE(m.find("time_optimal"), std::string::npos) << m;
  EXPECT_NE(Message(std::string(kValid) + "trajectory: {max_acceleration: -1}\n").find("trajectory.max_acceleration"),
            std::string::npos);
}

struct BadCase {
  const char* what;
  const char* from;
  const char* to;
  const char* expect;  // a piece of the message
};

class BadScenario : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScenario, IsRejectedWithAMessageNamingTheField) {
  const BadCase& c = GetParam();
  const std::string m = Message(Replace(kValid, c.from, c.to));
  EXPECT_NE(m.find(c.expect), std::string::npos) << c.what << ": got '" << m << "'";
  EXPECT_NE(m.find("bad.yaml"), std::string::npos) << m;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadScenario,
    ::testing::Values(
        BadCase{"unknown key", "name: t", "name: t\ncolour: red", "unknown key 'colour'"},
        BadCase{"missing key", "goal:  {x: 0, y: -12.875, steer: 0, heading: [90, 90]}", "", "missing required key 'goal'"},
        BadCase{"wrong type", "wheelbase: 26.5", "wheelbase: long", "vehicle.wheelbase: expected a number"},
        BadCase{"NaN", "steer: 12", "steer: .nan", "limits.steer"},
        BadCase{"negative size", "width: 18.5", "width: -1", "vehicle.width: must be > 0"},
        BadCase{"even M", "fourier_terms: 51", "fourier_terms: 50", "planner.fourier_terms"},
        BadCase{"M below 1", "fourier_terms: 51", "fourier_terms: -1", "planner.fourier_terms: -1 must be odd and >= 3"},
        BadCase{"M of 1", "fourier_terms: 51", "fourier_terms: 1", "planner.fourier_terms: 1 must be odd and >= 3"},
        BadCase{"unknown basis", "fourier_terms: 51", "fourier_terms: 51, basis: chebyshev",
                "planner.basis: 'chebyshev' is not a basis; use cosine"},
        BadCase{"unknown search frame", "fourier_terms: 51", "fourier_terms: 51, search_frame: start",
                "planner.search_frame: 'start' is not a search frame; use goal"},
        BadCase{"headings count", "heading: [0, 0]}", "heading: [0]}", "start.heading: expected 2 headings"},
        BadCase{"jackknife count", "jackknife: [70]", "jackknife: [70, 60]", "one limit per trailer"},
        BadCase{"start in obstacle", "start: {x: -69, y: -12.875", "start: {x: -27, y: -52", "start: the car overlaps obstacle 'left'"},
        BadCase{"goal outside room", "goal:  {x: 0, y: -12.875", "goal:  {x: 0, y: 150", "goal: the car is outside the room"},
        BadCase{"trailer a turn off", "start: {x: -69, y: -12.875, steer: 0, heading: [0, 0]}",
                "start: {x: -69, y: -12.875, steer: 0, heading: [0, 360]}",
                "heading[1] is 1 whole turn(s) from heading[0]: give it in the same turn, 0 deg"},
        BadCase{"start breaks the steering limit", "start: {x: -69, y: -12.875, steer: 0", "start: {x: -69, y: -12.875, steer: 13", "exceeds the steering limit"},
        BadCase{"start jackknifed", "start: {x: -69, y: -12.875, steer: 0, heading: [0, 0]}", "start: {x: -69, y: -12.875, steer: 0, heading: [0, 80]}", "jackknife angle 1"},
        BadCase{"empty box", "box: {x: [-39.25, -15.25]", "box: {x: [-15.25, -39.25]", "low < high"},
        BadCase{"non-convex polygon", "box: {x: [-39.25, -15.25], y: [-64, -40]}",
                "polygon: [[-39, -64], [-15, -64], [-27, -50], [-15, -40], [-39, -40]]", "not strictly convex"},
        BadCase{"repeated vertex", "box: {x: [-39.25, -15.25], y: [-64, -40]}",
                "polygon: [[-39, -64], [-15, -64], [-15, -64], [-15, -40], [-39, -40]]",
                "vertices 1 and 2 coincide; remove the repeated point"},
        BadCase{"vertex on an edge", "box: {x: [-39.25, -15.25], y: [-64, -40]}",
                "polygon: [[-39, -64], [-27, -64], [-15, -64], [-15, -40], [-39, -40]]",
                "vertex 1 lies on the straight line through its neighbours; remove it"},
        BadCase{"too few vertices", "box: {x: [-39.25, -15.25], y: [-64, -40]}", "polygon: [[0, 0], [1, 1]]", "at least 3 vertices"},
        BadCase{"unknown unit", "length: inch", "length: furlong", "unknown length unit 'furlong'"},
        BadCase{"unknown stage obstacle", "clearance_margin: 1.0}", "clearance_margin: 1.0, stages: [{obstacles: [roof]}]}", "no obstacle is named 'roof'"},
        BadCase{"bad YAML", "name: t", "name: [t", "not valid YAML"},
        BadCase{"unknown guess shape", "clearance_margin: 1.0}", "clearance_margin: 1.0, initial_guess: {shape: spiral}}", "unknown shape 'spiral'"},
        BadCase{"unknown objective", "clearance_margin: 1.0}", "clearance_margin: 1.0, objective: shortest}",
                "planner.objective: 'shortest' is not an objective"},
        BadCase{"negative improve budget", "clearance_margin: 1.0}", "clearance_margin: 1.0, improve_time_limit: -1}",
                "planner.improve_time_limit: must be > 0"},
        BadCase{"negative clean-up run", "clearance_margin: 1.0}", "clearance_margin: 1.0, improve_min_run: -0.1}",
                "planner.improve_min_run: must be >= 0 wheelbases"},
        BadCase{"negative merge run", "clearance_margin: 1.0}", "clearance_margin: 1.0, improve_merge_run: -1}",
                "planner.improve_merge_run: must be >= 0 wheelbases"},
        BadCase{"unknown rough path fit", "clearance_margin: 1.0}", "clearance_margin: 1.0, rough_path_fit: spline}",
                "planner.rough_path_fit: 'spline' is not a fit; use states"},
        BadCase{"unknown search frame", "clearance_margin: 1.0}", "clearance_margin: 1.0, search_frame: car}",
                "planner.search_frame: 'car' is not a search frame; use goal"},
        BadCase{"impossible steering limit", "steer: 12", "steer: 95", "steering limit must be in (0, 90)"},
        // The room is one convex polygon: the obstacles' fix (pieces) is not offered for it.
        BadCase{"non-convex room", "room: {box: {x: [-122, 90], y: [-64, 110]}}",
                "room: {polygon: [[-122, -64], [90, -64], [90, 110], [0, 20], [-122, 110]]}",
                "room.polygon: the polygon is not strictly convex at vertex 3 (or is self-intersecting); the room "
                "must be one convex polygon: give its convex hull (or a convex part) as the room and the parts "
                "outside the free space as obstacles"},
        BadCase{"tab indentation", "name: t", "name: t\nlimits2:\n\tsteer: 3",
                "is indented with a tab; YAML indents with spaces only"}));

}  // namespace
}  // namespace cartrailer::io::scenario_test
