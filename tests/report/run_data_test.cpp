// Reading a run directory's files (report/run_data.h, ParseRun on the
// files' text): the inputs that fuzzing (tests/fuzz/report_fuzz.cpp) found
// escaping as something other than cartrailer::Error, or crashing, are bad
// input naming the file.
#include "cartrailer/report/run_data.h"

#include <gtest/gtest.h>

#include <string>

#include "cartrailer/io/scenario.h"
#include "cartrailer/model/error.h"

namespace cartrailer::report::run_data_test {
namespace {

const io::Scenario& ParallelPark() {
  static const io::Scenario s = io::LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/parallel_park.yaml");
  return s;
}

// A plan-only run of parallel_park (no trailer) that ParseRun accepts.
RunFiles PlanOnlyRun() {
  RunFiles f;
  f.dir = "run";
  f.plan_json = R"({"status": "converged", "stages": [{"name": "stage1", "status": "converged",
                    "residual_norm": [1.0, 0.1], "violation": [0.0, 0.0]}]})";
  f.path_csv = "s,x,y,steer,heading0,u1,u2\n0,0,0,0,0,1,0\n0.5,1,0,0,0,1,0\n1,2,0,0,0,1,0\n";
  return f;
}

// The message of the Error that ParseRun throws, or "" (a test failure) when
// it accepts the files or throws anything else.
std::string RejectionOf(const RunFiles& files) {
  try {
    ParseRun(ParallelPark(), files);
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a cartrailer::Error: " << e.what();
  }
  return "";
}

TEST(ParseRun, TheBaseRunIsAccepted) {
  const RunData run = ParseRun(ParallelPark(), PlanOnlyRun());
  EXPECT_EQ(run.path.rows(), 3);
  EXPECT_EQ(run.plan["stages"].size(), 1u);
  EXPECT_FALSE(run.summary.has_value());
}

// nlohmann::json throws out_of_range, not parse_error, for a number that no
// double holds; it escaped LoadRun and `report` ended as an internal error.
TEST(ParseRun, AJsonNumberBeyondADoubleIsBadInputNamingTheFile) {
  RunFiles f = PlanOnlyRun();
  f.plan_json = R"({"status": "converged", "stages": [], "goal_error": 1e400})";
  const std::string what = RejectionOf(f);
  EXPECT_NE(what.find("run/plan.json: not valid JSON"), std::string::npos) << what;
  f = PlanOnlyRun();
  f.summary_json = R"({"duration_s": -1.1E21037845772})";
  EXPECT_NE(RejectionOf(f).find("run/summary.json: not valid JSON"), std::string::npos);
}

// The report walks summary.json recursively (its table flattens nested
// objects): a million nested objects overflowed the stack.
TEST(ParseRun, JsonNestedTooDeeplyIsBadInputNotAStackOverflow) {
  RunFiles f = PlanOnlyRun();
  const int depth = 1000000;
  std::string deep;
  for (int i = 0; i < depth; ++i) deep += "{\"a\":";
  deep += "1";
  deep += std::string(depth, '}');
  f.summary_json = deep;
  const std::string what = RejectionOf(f);
  EXPECT_NE(what.find("run/summary.json: nested deeper than"), std::string::npos) << what;

  // Nesting as deep as real files (and somewhat deeper) is accepted.
  f.summary_json = R"({"wall_time_ms": {"a": {"b": {"c": {"d": [[[[1]]]]}}}}})";
  const RunData run = ParseRun(ParallelPark(), f);
  EXPECT_EQ((*run.summary)["wall_time_ms"]["a"]["b"]["c"]["d"][0][0][0][0], 1);
}

}  // namespace
}  // namespace cartrailer::report::run_data_test
