// The generated benchmark families: every instance is feasible by
// construction. One test per family checks every property of that claim
// against the scenario as the planner loads it, with the project's exact
// checks (one function per property).
#include "cartrailer/io/generate.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <sstream>
#include <set>

#include "cartrailer/io/scenario.h"
#include "cartrailer/model/error.h"
#include "cartrailer/model/geometry.h"
#include "cartrailer/plan/path_check.h"

namespace cartrailer::io::generate_test {
namespace {

constexpr double kDeg = M_PI / 180.0;
const std::vector<std::string> kConcrete = {"parallel_park", "dock", "corridor", "parking_lot", "cluttered"};

struct Instance {
  GeneratedScenario g;
  Scenario s;
  PathCheck witness_check;  // CheckPath of the witness in the loaded scenario
};

// Ten instances of `family`, generated once per test process (ctest runs
// each test in its own: one test per family checks every property, so each
// instance is generated once in the whole run).
const std::vector<Instance>& Instances(const std::string& family) {
  static std::map<std::string, std::vector<Instance>> cache;
  auto [it, fresh] = cache.try_emplace(family);
  std::vector<Instance>& out = it->second;
  if (!fresh) return out;
  for (int i = 0; i < 10; ++i) {
    Instance in;
    in.g = GenerateScenario(family, i, 2024);
    in.s = ParseScenario(in.g.yaml, in.g.name + ".yaml");
    // (once: two of the checks below read it, and the witness's samples
    // are dense, a few thousand exact distances to every obstacle)
    in.witness_check = CheckPath(in.s.problem, in.g.witness);
    out.push_back(std::move(in));
  }
  return out;
}

// Independent of the generator's own figure: the largest corner displacement
// between consecutive witness columns.
double CornerMotion(const Vehicle& v, const Eigen::MatrixXd& w) {
  double worst = 0;
  std::vector<Pose> a, b;
  for (int k = 0; k + 1 < w.cols(); ++k) {
    v.BodyPoses(w.col(k), &a, nullptr);
    v.BodyPoses(w.col(k + 1), &b, nullptr);
    for (int i = 0; i < v.num_bodies(); ++i) {
      const auto ca = FootprintCorners(a[i], v.BodyFootprint(i));
      const auto cb = FootprintCorners(b[i], v.BodyFootprint(i));
      for (int c = 0; c < 4; ++c) worst = std::max(worst, (ca[c] - cb[c]).norm());
    }
  }
  return worst;
}

void EveryWitnessKeepsTheMarginInTheLoadedScenario(const Instance& in) {
  const PlanProblem& p = in.s.problem;
  const double m = p.clearance_margin;
  ASSERT_GT(m, 0) << in.g.name;
  // Samples dense enough that the check at them holds between them.
  const double motion = CornerMotion(p.vehicle, in.g.witness);
  EXPECT_LE(motion, 0.1 * m) << in.g.name;
  const PathCheck& c = in.witness_check;
  EXPECT_FALSE(c.collided) << in.g.name;
  EXPECT_GE(c.min_clearance, m + motion) << in.g.name;
  EXPECT_LE(c.steer_excess, -in.g.steer_tightening + 1e-12) << in.g.name;
  if (p.vehicle.num_trailers() > 0) {
    EXPECT_LE(c.jackknife_excess, -in.g.jackknife_tightening + 1e-12) << in.g.name;
  }
}

void TheNearestWallOrObstacleIsWithinOneToThreeMargins(const Instance& in) {
  const PathCheck& c = in.witness_check;
  EXPECT_LE(c.min_clearance, 3 * in.s.problem.clearance_margin) << in.g.name;
  EXPECT_FALSE(in.s.problem.obstacles.empty()) << in.g.name;
  EXPECT_TRUE(in.s.problem.room.has_value()) << in.g.name;
}

void WitnessStartsAtTheStartAndEndsAtTheGoal(const Instance& in) {
  const Eigen::MatrixXd& w = in.g.witness;
  EXPECT_LT((w.col(0) - in.s.problem.start).cwiseAbs().maxCoeff(), 1e-12) << in.g.name;
  EXPECT_LT((w.col(w.cols() - 1) - in.s.problem.goal).cwiseAbs().maxCoeff(), 1e-12) << in.g.name;
  // The loader's own check of the endpoints.
  EXPECT_EQ(DescribeViolation(in.s.problem, in.s.problem.start, in.s.problem.clearance_margin), "");
  EXPECT_EQ(DescribeViolation(in.s.problem, in.s.problem.goal, in.s.problem.clearance_margin), "");
}

// The direction of travel of the car between witness samples.
std::vector<int> Directions(const Eigen::MatrixXd& w) {
  std::vector<int> dirs;
  for (int k = 0; k + 1 < w.cols(); ++k) {
    const Eigen::Vector2d d = w.col(k + 1).head(2) - w.col(k).head(2);
    const double h = w(StateIndex::Heading(0), k);
    dirs.push_back(d.dot(Eigen::Vector2d(std::cos(h), std::sin(h))) >= 0 ? 1 : -1);
  }
  return dirs;
}

void WitnessesAreRealisticManeuvers(const Instance& in) {
  const std::vector<int> dirs = Directions(in.g.witness);
  int changes = 0;
  for (size_t k = 1; k < dirs.size(); ++k) changes += dirs[k] != dirs[k - 1];
  // (open: long drives, forward with a reverse leg at times; street: a
  // three- to nine-point turn)
  const bool open = in.g.drawn_family == "open", street = in.g.drawn_family == "street";
  if (!open) {
    EXPECT_GE(changes, street ? 2 : 1) << in.g.name;
  }
  EXPECT_LE(changes, open ? 1 : (street ? 8 : 4)) << in.g.name;
  // A few car lengths, not a wander.
  double length = 0;
  for (int k = 0; k + 1 < in.g.witness.cols(); ++k) {
    length += (in.g.witness.col(k + 1).head(2) - in.g.witness.col(k).head(2)).norm();
  }
  const VehicleParams& vp = in.s.problem.vehicle.params();
  const double car = vp.wheelbase + vp.front_overhang + vp.rear_overhang;
  double vehicle = car;
  for (const TrailerParams& t : vp.trailers) vehicle += t.hitch_to_axle + t.rear_overhang;
  EXPECT_GT(length, (open ? 2.0 : 1.0) * car) << in.g.name;
  EXPECT_LT(length, (open ? 25.0 : 12.0) * vehicle) << in.g.name;
  // Steering is continuous: no jump between samples beyond the rate bound,
  // and where the car stands still (a street's turn: the wheels turned at
  // rest), at most one degree a sample; only there may it turn at rest.
  for (int k = 0; k + 1 < in.g.witness.cols(); ++k) {
    const double ds = (in.g.witness.col(k + 1).head(2) - in.g.witness.col(k).head(2)).norm();
    const double jump = std::abs(in.g.witness(StateIndex::kSteer, k + 1) - in.g.witness(StateIndex::kSteer, k));
    if (street && ds == 0) {
      ASSERT_LE(jump, 1.0 * kDeg + 1e-12) << in.g.name << " sample " << k;
    } else {
      ASSERT_LE(jump, 1.5 / vp.wheelbase * ds * 1.01 + 1e-12) << in.g.name << " sample " << k;
    }
  }
}

void VehiclesAndLimitsAreWithinTheStatedRanges(const Instance& i) {
  const double in = 0.0254;
  auto within = [](double v, double nominal) { return v >= 0.7 * nominal - 1e-9 && v <= 1.3 * nominal + 1e-9; };
  const VehicleParams& p = i.s.problem.vehicle.params();
  const double steer = i.s.problem.steer_limit / kDeg;
  EXPECT_GE(steer, 10 - 1e-9) << i.g.name;
  EXPECT_LE(steer, 35 + 1e-9) << i.g.name;
  for (double jk : i.s.problem.jackknife_limits) {
    EXPECT_GE(jk / kDeg, 15 - 1e-9) << i.g.name;
    EXPECT_LE(jk / kDeg, 80 + 1e-9) << i.g.name;
  }
  const int n = static_cast<int>(p.trailers.size());
  const std::string& f = i.g.drawn_family;
  if (f == "parking_lot" || f == "street") {
    EXPECT_EQ(i.s.units.length_name, "meter");
    EXPECT_GE(steer, 28 - 1e-9) << i.g.name;
    EXPECT_EQ(n, 0);
    EXPECT_GE(p.wheelbase, 2.5);
    EXPECT_LE(p.wheelbase, 3.0);
    EXPECT_GE(p.wheelbase + p.rear_overhang + p.front_overhang, 4.0);  // full size
    EXPECT_GE(i.s.problem.clearance_margin, 0.05 - 1e-12);
    EXPECT_LE(i.s.problem.clearance_margin, 0.1 + 1e-12);
    return;
  }
  EXPECT_EQ(i.s.units.length_name, "inch") << i.g.name;
  EXPECT_TRUE(within(p.wheelbase / in, 26.5)) << i.g.name;
  EXPECT_TRUE(within((p.wheelbase + p.rear_overhang + p.front_overhang) / in, 48)) << i.g.name;
  EXPECT_TRUE(within(p.width / in, 18.5)) << i.g.name;
  EXPECT_TRUE(within(p.rear_overhang / in, 9)) << i.g.name;
  for (const TrailerParams& t : p.trailers) {
    EXPECT_TRUE(within(t.hitch_offset / in, 9)) << i.g.name;
    EXPECT_TRUE(within(t.hitch_to_axle / in, 33)) << i.g.name;
    EXPECT_TRUE(within((t.hitch_to_axle + t.rear_overhang) / in, 39)) << i.g.name;
    EXPECT_TRUE(within(t.width / in, 22.5)) << i.g.name;
  }
  EXPECT_GE(i.s.problem.clearance_margin / in, 0.75 - 1e-12) << i.g.name;
  EXPECT_LE(i.s.problem.clearance_margin / in, 1.25 + 1e-12) << i.g.name;
  const int lo = f == "dock" || f == "corridor" ? 1 : 0;
  const int hi = f == "corridor" || f == "open" ? 3 : 2;
  EXPECT_GE(n, lo) << i.g.name;
  EXPECT_LE(n, hi) << i.g.name;
}

void ScenariosCarryNoPlannerSettingBeyondTheMarginAndNoWitness(const Instance& in) {
  const YAML::Node root = YAML::Load(in.g.yaml);
  ASSERT_TRUE(root["planner"].IsMap());
  EXPECT_EQ(root["planner"].size(), 1u) << in.g.name;
  EXPECT_TRUE(root["planner"]["clearance_margin"].IsDefined()) << in.g.name;
  EXPECT_FALSE(root["trajectory"].IsDefined());
  EXPECT_EQ(root["name"].as<std::string>(), in.g.name);
  EXPECT_EQ(in.g.name.rfind(in.g.family + "_", 0), 0u) << in.g.name;
}

bool HasObstacle(const Scenario& s, const std::string& name) {
  for (const Obstacle& o : s.problem.obstacles) {
    if (o.name == name) return true;
  }
  return false;
}

// A family's scene: its named obstacles, its variants, its kinds.
void SceneOfItsFamily(const Instance& in) {
  const std::string& f = in.g.drawn_family;
  if (f == "parallel_park") {
    EXPECT_TRUE(HasObstacle(in.s, "front_car") && HasObstacle(in.s, "rear_car") && HasObstacle(in.s, "curb"))
        << in.g.name << "\n" << in.g.yaml;
  }
  if (f == "open") {
    EXPECT_TRUE(HasObstacle(in.s, "yard_1")) << in.g.name << "\n" << in.g.yaml;  // the tight one
  }
  if (f == "street") {
    EXPECT_TRUE(HasObstacle(in.s, "left_kerb") && HasObstacle(in.s, "right_kerb")) << in.g.name << "\n" << in.g.yaml;
    // Turned round: 165-180 deg from the start's heading, in a street
    // narrower than the car's turning circle (1.1-1.7 car lengths of the
    // witness's band, and the kerbs a few margins beyond it).
    const double turned = std::abs(in.s.problem.goal[StateIndex::Heading(0)] - in.s.problem.start[StateIndex::Heading(0)]);
    EXPECT_GE(turned, 165 * kDeg - 1e-9) << in.g.name;
    EXPECT_LE(turned, 180 * kDeg + 0.5 * kDeg) << in.g.name;  // (the last move's step past it)
    const VehicleParams& vp = in.s.problem.vehicle.params();
    const double radius = vp.wheelbase / std::tan(in.s.problem.steer_limit);
    const double heading = in.s.problem.start[StateIndex::Heading(0)];
    const Eigen::Vector2d across(-std::sin(heading), std::cos(heading));
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;  // the kerbs' inner edges
    for (const Obstacle& o : in.s.problem.obstacles) {
      if (o.name != "left_kerb" && o.name != "right_kerb") continue;
      Eigen::Vector2d c = Eigen::Vector2d::Zero();
      for (const Eigen::Vector2d& p : o.pieces[0].vertices()) c += p / o.pieces[0].vertices().size();
      c -= in.s.problem.start.head(2);
      for (const Eigen::Vector2d& p : o.pieces[0].vertices()) {
        const double y = across.dot(p - in.s.problem.start.head(2));
        if (across.dot(c) > 0) hi = std::min(hi, y);
        else lo = std::max(lo, y);
      }
    }
    EXPECT_LT(hi - lo, 2 * radius + vp.width) << in.g.name << ": wide enough for a U turn";
  }
  if (f == "dock") {
    EXPECT_TRUE(HasObstacle(in.s, "back_wall") && HasObstacle(in.s, "left_wall") && HasObstacle(in.s, "right_wall"))
        << in.g.name << "\n" << in.g.yaml;
    // Reversing in: the last move is backwards.
    const Eigen::MatrixXd& w = in.g.witness;
    const Eigen::Vector2d d = w.col(w.cols() - 1).head(2) - w.col(w.cols() - 2).head(2);
    const double h = w(StateIndex::Heading(0), w.cols() - 2);
    EXPECT_LT(d.dot(Eigen::Vector2d(std::cos(h), std::sin(h))), 0) << in.g.name;
  }
}

class GenerateFamily : public testing::TestWithParam<std::string> {};

// Every instance of the family: feasible by construction in the loaded
// scenario, tight, a realistic maneuver from the start to the goal, within
// the stated ranges, with no planner setting but the margin, and the scene
// of its family; over the ten, the family's variants and obstacle kinds.
TEST_P(GenerateFamily, InstancesAreFeasibleTightRealisticAndWithinTheRanges) {
  const std::string family = GetParam();
  bool non_convex = false, turned = false;
  std::set<std::string> variants;
  for (const Instance& in : Instances(family)) {
    SCOPED_TRACE(in.g.name);
    EveryWitnessKeepsTheMarginInTheLoadedScenario(in);
    TheNearestWallOrObstacleIsWithinOneToThreeMargins(in);
    WitnessStartsAtTheStartAndEndsAtTheGoal(in);
    WitnessesAreRealisticManeuvers(in);
    VehiclesAndLimitsAreWithinTheStatedRanges(in);
    ScenariosCarryNoPlannerSettingBeyondTheMarginAndNoWitness(in);
    SceneOfItsFamily(in);
    for (const Obstacle& o : in.s.problem.obstacles) non_convex |= o.pieces.size() > 1;
    const double h = in.s.problem.start[StateIndex::Heading(0)];
    turned |= std::abs(std::remainder(h, 2 * M_PI)) > 5 * kDeg;
    const std::string first = in.g.yaml.substr(0, in.g.yaml.find('\n'));
    if (family == "corridor") variants.insert(first.find("L-shaped") != std::string::npos ? "L" : "straight");
    if (family == "parking_lot") {
      for (const char* kind : {"perpendicular", "angled", "parallel"}) {
        if (first.find(kind) != std::string::npos) variants.insert(kind);
      }
    }
    if (family == "mixed") variants.insert(in.g.drawn_family);
    if (family == "open") {
      for (const char* kind : {"L turn", "U turn", "lane change"}) {
        if (first.find(kind) != std::string::npos) variants.insert(kind);
      }
    }
    if (family == "street") {
      variants.insert(first.find("dead end") != std::string::npos ? "dead end" : "open ends");
      if (first.find("3-point turn") == std::string::npos) variants.insert("more than three points");
    }
  }
  EXPECT_TRUE(turned) << "scenes should be rotated";
  // Deterministic: the same arguments give the same bytes (scenario and
  // witness); another index or another seed gives another scenario.
  const std::vector<Instance>& ins = Instances(family);
  const GeneratedScenario again = GenerateScenario(family, 0, 2024);
  EXPECT_EQ(again.yaml, ins[0].g.yaml);
  EXPECT_EQ(WitnessCsv(again), WitnessCsv(ins[0].g));
  EXPECT_NE(ins[0].g.yaml, ins[1].g.yaml);
  EXPECT_NE(GenerateScenario(family, 0, 2025).yaml, ins[0].g.yaml);
  if (family == "cluttered") {
    EXPECT_TRUE(non_convex) << "cluttered should hold unions of convex pieces";
  }
  if (family == "corridor") {
    EXPECT_EQ(variants.size(), 2u);
  }
  if (family == "parking_lot") {
    EXPECT_GE(variants.size(), 2u);
  }
  if (family == "mixed") {
    EXPECT_GE(variants.size(), 3u);
  }
  if (family == "open") {
    EXPECT_GE(variants.size(), 2u);
  }
  if (family == "street") {
    EXPECT_EQ(variants.size(), 3u);
  }
}

INSTANTIATE_TEST_SUITE_P(Families, GenerateFamily, testing::ValuesIn(GeneratorFamilies()),
                         [](const testing::TestParamInfo<std::string>& i) { return i.param; });

TEST(Generate, UnknownFamilyOrNegativeIndexThrowsNamingIt) {
  try {
    GenerateScenario("garage", 0, 1);
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("garage"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("parallel_park"), std::string::npos);
  }
  EXPECT_THROW(GenerateScenario("dock", -1, 1), Error);
}

// The instances committed under tests/data/generated/ (by earlier versions
// of the generator, one per family here) are generated again byte for byte:
// a benchmark's `generate FAMILY --count N --seed S` stays the same set of
// scenarios when the generator's code changes (session 18 made its swept
// footprints lazily and boxed them in runs; the bytes held).
TEST(Generate, CommittedInstancesAreGeneratedAgainByteForByte) {
  for (const char* name : {"cluttered_47", "corridor_128", "dock_66", "mixed_0", "open_19", "parallel_park_0",
                           "parking_lot_0", "street_2"}) {
    SCOPED_TRACE(name);
    std::ifstream in(std::string(CT_SOURCE_DIR) + "/tests/data/generated/" + name + ".yaml", std::ios::binary);
    ASSERT_TRUE(in.good());
    std::stringstream text;
    text << in.rdbuf();
    // "# Generated by `cartrailer generate corridor` (instance 128, seed 2026): ..."
    std::smatch m;
    const std::string body = text.str();
    ASSERT_TRUE(std::regex_search(body, m, std::regex("generate ([a-z_]+)` \\(instance ([0-9]+), seed ([0-9]+)\\)")))
        << body.substr(0, 120);
    const GeneratedScenario g = GenerateScenario(m[1].str(), std::stoi(m[2].str()), std::stoull(m[3].str()));
    EXPECT_EQ(g.yaml, body);
  }
}

TEST(Generate, WitnessCsvHasOneRowPerSampleInScenarioUnits) {
  const GeneratedScenario g = GenerateScenario("dock", 0, 5);
  const std::string csv = WitnessCsv(g);
  std::string header = "s,x,y,steer";
  for (int b = 0; b + 3 < g.witness.rows(); ++b) header += ",heading" + std::to_string(b);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), header);
  EXPECT_GE(g.witness.rows(), 5);  // a dock has at least one trailer
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), g.witness.cols() + 1);
}

}  // namespace
}  // namespace cartrailer::io::generate_test
