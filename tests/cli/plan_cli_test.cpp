// `cartrailer plan` end to end: the output files and their columns, the exit
// statuses, and nothing written on bad input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace plan_cli_test {
namespace {

namespace fs = std::filesystem;

int RunCli(const std::string& args) {
  const int status = std::system((std::string(CT_CLI) + " " + args + " >/dev/null 2>&1").c_str());
  return WEXITSTATUS(status);
}

std::string FirstLine(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  return line;
}

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("cartrailer_cli_" + name + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

TEST(PlanCli, WritesPathCoefficientsAndPlanJsonWithTheContractColumns) {
  const fs::path out = TempDir("ok");
  ASSERT_EQ(RunCli("plan " + std::string(CT_SOURCE_DIR) + "/scenarios/dock_trailer.yaml -o " + out.string()), 0);
  EXPECT_EQ(FirstLine(out / "path.csv"), "s,x,y,steer,heading0,heading1,u1,u2");
  EXPECT_EQ(FirstLine(out / "coefficients.csv"), "term,speed,steer_rate");
  std::ifstream in(out / "plan.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["status"], "converged");
  for (const char* key : {"iterations", "wall_time_ms", "goal_error", "max_violation", "min_clearance", "stages"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["stages"].size(), 2u);
  EXPECT_EQ(j["stages"][0]["name"], "without_dock");
  EXPECT_EQ(j["stages"][0]["residual_norm"].size(), j["stages"][0]["iterations"].get<size_t>() + 1);
  EXPECT_EQ(j["max_violation"], 0.0);
  // The improvement's record (issue 9), with the time of each of its parts.
  const nlohmann::json& objective = j["objective"];
  for (const char* key : {"name", "status", "history", "trials", "accepted", "wall_time_ms", "trials_ms",
                          "second_order_corrections"}) {
    EXPECT_TRUE(objective.contains(key)) << "objective." << key;
  }
  for (const char* key : {"accepted", "cusps_before", "cusps_after", "merges_tried", "merges_accepted",
                          "wall_time_ms", "merges_ms"}) {
    EXPECT_TRUE(objective["cleanup"].contains(key)) << "objective.cleanup." << key;
  }
  EXPECT_LE(objective["trials_ms"].get<double>() + objective["cleanup"]["wall_time_ms"].get<double>() +
                objective["cleanup"]["merges_ms"].get<double>(),
            objective["wall_time_ms"].get<double>() * (1 + 1e-9));
  // The coefficients are a valid initial guess: re-planning from them converges at once.
  const fs::path again = TempDir("again");
  ASSERT_EQ(RunCli("plan " + std::string(CT_SOURCE_DIR) + "/scenarios/dock_trailer.yaml --initial " +
                (out / "coefficients.csv").string() + " -o " + again.string()),
            0);
  std::ifstream in2(again / "plan.json");
  EXPECT_EQ(nlohmann::json::parse(in2)["iterations"], 0);
  fs::remove_all(out);
  fs::remove_all(again);
}

// -o replaces the whole folder: a folder that holds a user's own files
// (here the scenario itself, notes and a subfolder) is refused with status
// 2, and every file stays.
TEST(PlanCli, AFolderWithTheUsersFilesIsNotReplaced) {
  const fs::path project = TempDir("project");
  fs::create_directories(project / "sub");
  fs::copy_file(std::string(CT_SOURCE_DIR) + "/scenarios/parallel_park.yaml", project / "park.yaml");
  std::ofstream(project / "notes.txt") << "mine";
  std::ofstream(project / "sub" / "other.yaml") << "name: other";
  const fs::path err = project.parent_path() / ("cartrailer_cli_project_err" + std::to_string(::getpid()));
  EXPECT_EQ(WEXITSTATUS(std::system((std::string(CT_CLI) + " plan " + (project / "park.yaml").string() + " -o " +
                                     project.string() + " >/dev/null 2>" + err.string())
                                        .c_str())),
            2);
  {
    std::ifstream in(err);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_NE(text.str().find("holds what no cartrailer run writes (notes.txt, park.yaml, sub/)"), std::string::npos)
        << text.str();
  }
  fs::remove(err);
  EXPECT_TRUE(fs::is_regular_file(project / "park.yaml"));
  EXPECT_TRUE(fs::is_regular_file(project / "notes.txt"));
  EXPECT_TRUE(fs::is_regular_file(project / "sub" / "other.yaml"));
  EXPECT_FALSE(fs::exists(project / "plan.json"));
  // A run's own folder is replaced by the next run.
  const fs::path run = project / "run";
  ASSERT_EQ(RunCli("plan " + (project / "park.yaml").string() + " -o " + run.string()), 0);
  ASSERT_EQ(RunCli("plan " + (project / "park.yaml").string() + " -o " + run.string()), 0);
  // --initial is a path of the shell's, from the working directory (here
  // the project's parent, not the scenario's folder).
  const std::string cd = "cd " + project.parent_path().string() + " && ";
  const std::string name = project.filename().string();
  EXPECT_EQ(std::system((cd + CT_CLI + " plan " + name + "/park.yaml --initial " + name + "/run/coefficients.csv -o " +
                         name + "/again >/dev/null 2>&1")
                            .c_str()),
            0);
  std::ifstream in(project / "again" / "plan.json");
  EXPECT_EQ(nlohmann::json::parse(in)["iterations"], 0);
  fs::remove_all(project);
}

// A time limit too short for any start: exit 1, status time_limit, the best
// iterate written (not an internal error, whatever the limit).
TEST(PlanCli, ATimeLimitTooShortForAnyStartEndsWithStatusTimeLimit) {
  const fs::path out = TempDir("tl");
  const fs::path scenario = fs::temp_directory_path() / "cartrailer_tl.yaml";
  {
    std::ifstream src(std::string(CT_SOURCE_DIR) + "/scenarios/double_trailer_park.yaml");
    std::stringstream text;
    text << src.rdbuf();
    std::string s = text.str();
    s = s.substr(0, s.find("planner:"));  // the automatic planner, no given start
    std::ofstream(scenario) << s;
  }
  EXPECT_EQ(RunCli("plan " + scenario.string() + " --time-limit 0.001 -o " + out.string()), 1);
  std::ifstream in(out / "plan.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["status"], "time_limit");
  // Nothing ran to an iterate: the message says what was written instead.
  const std::string message = j["message"];
  EXPECT_NE(message.find("the time limit (0.001 s) ran out"), std::string::npos) << message;
  EXPECT_NE(message.find("no start was polished"), std::string::npos) << message;
  EXPECT_EQ(message.find("named guesses"), std::string::npos) << message;
  EXPECT_TRUE(fs::is_regular_file(out / "path.csv"));
  // Limits that end inside the first searches: converged or not, never bad
  // input (2) or an internal error (3).
  for (const char* limit : {"0.005", "0.01", "0.02", "0.04"}) {
    const int status = RunCli("plan " + scenario.string() + " --time-limit " + limit + " -o " + out.string());
    EXPECT_TRUE(status == 0 || status == 1) << limit << ": " << status;
  }
  // Not a number of seconds: bad input, nothing written.
  fs::remove_all(out);
  const fs::path empty = TempDir("tl_empty");
  fs::create_directories(empty);
  for (const std::string limit : {"nan", "inf", "0x10", "-1", "0", "1e9", "ten"}) {
    EXPECT_EQ(RunCli("plan " + scenario.string() + " --time-limit " + limit + " -o " + out.string()), 2) << limit;
    EXPECT_FALSE(fs::exists(out)) << limit;
    // (0 is the scenario's own limit for the benchmark)
    if (limit != "0") {
      EXPECT_EQ(RunCli("benchmark " + empty.string() + " --time-limit " + limit), 2) << limit;
    }
  }
  fs::remove_all(empty);
  fs::remove_all(out);
  fs::remove(scenario);
}

TEST(PlanCli, BadInputExitsWithStatusTwoAndWritesNothing) {
  const fs::path out = TempDir("bad");
  const fs::path scenario = fs::temp_directory_path() / "cartrailer_bad.yaml";
  std::ofstream(scenario) << "name: x\nunits: {length: inch, angle: degree}\n";
  EXPECT_EQ(RunCli("plan " + scenario.string() + " -o " + out.string()), 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(RunCli("plan /nonexistent.yaml -o " + out.string()), 2);
  EXPECT_EQ(RunCli("plan"), 2);
  fs::remove(scenario);
}

TEST(PlanCli, NonConvergenceExitsWithStatusOneAndWritesTheBestIterate) {
  const fs::path out = TempDir("nc");
  std::ifstream src(std::string(CT_SOURCE_DIR) + "/scenarios/parallel_park.yaml");
  std::stringstream text;
  text << src.rdbuf();
  std::string s = text.str();
  s.replace(s.find("  steps: 400"), 12, "  steps: 400\n  max_iterations: 2\n  fallback: false");
  const fs::path scenario = fs::temp_directory_path() / "cartrailer_nc.yaml";
  std::ofstream(scenario) << s;
  EXPECT_EQ(RunCli("plan " + scenario.string() + " -o " + out.string()), 1);
  std::ifstream in(out / "plan.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["status"], "max_iterations");
  EXPECT_EQ(j["best_iterate"], true);
  EXPECT_TRUE(fs::exists(out / "path.csv"));
  fs::remove_all(out);
  fs::remove(scenario);
}

}  // namespace
}  // namespace plan_cli_test
