// Hostile but fair use of every subcommand (issue 11): no exception escapes
// main (an escaped one aborts with 134); bad input, duplicate keys and runs
// too large for memory are exit 2 with a file:line (or flag) message; input
// files are capped; run folders are all or nothing, also under concurrent
// runs; a reused plan gives byte-identical results.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "cartrailer/io/limits.h"
#include "cartrailer/io/scenario.h"

namespace reliability_cli_test {
namespace {

namespace fs = std::filesystem;

struct Output {
  int status = -1;
  std::string err;
};

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("cartrailer_rel_" + name + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Output RunCli(const std::string& args, const fs::path& dir) {
  const fs::path err = dir / "stderr.txt";
  const int status = std::system((std::string(CT_CLI) + " " + args + " >/dev/null 2>" + err.string()).c_str());
  Output o;
  o.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  o.err = Slurp(err);
  return o;
}

std::string Scenario(const std::string& name) { return Slurp(std::string(CT_SOURCE_DIR) + "/scenarios/" + name); }

int LineCount(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

// The command lines of every subcommand that reads a scenario file S (and
// writes into D).
std::vector<std::string> EveryCommand(const fs::path& s, const fs::path& d) {
  return {"plan " + s.string() + " -o " + (d / "plan").string(),
          "simulate " + s.string() + " -o " + (d / "sim").string(),
          "calibrate --scenario " + s.string(),
          "teleop " + s.string() + " --sim-time --script '0.1:q' --log ''",
          "test --scenario " + s.string() + " --log ''"};
}

TEST(ReliabilityCli, ANonScalarKeyIsBadInputWithFileAndLineInEverySubcommand) {
  const fs::path dir = TempDir("nonscalar");
  std::string text = Scenario("parallel_park.yaml");
  if (text.back() != '\n') text += "\n";
  const int line = LineCount(text) + 1;
  const fs::path s = dir / "bad.yaml";
  std::ofstream(s) << text << "? [a, b]\n: 1\n";
  for (const std::string& cmd : EveryCommand(s, dir)) {
    const Output o = RunCli(cmd, dir);
    EXPECT_EQ(o.status, 2) << cmd << "\n" << o.err;
    EXPECT_NE(o.err.find(s.string() + ":" + std::to_string(line) + ":"), std::string::npos) << cmd << "\n" << o.err;
    EXPECT_NE(o.err.find("plain name"), std::string::npos) << cmd << "\n" << o.err;
  }
  // `report` reads the scenario.yaml of a run folder.
  const fs::path run = dir / "run";
  ASSERT_EQ(RunCli("plan " + std::string(CT_SOURCE_DIR) + "/scenarios/parallel_park.yaml -o " + run.string(), dir)
                .status,
            0);
  std::ofstream(run / "scenario.yaml", std::ios::app) << "? [a, b]\n: 1\n";
  const Output o = RunCli("report " + run.string(), dir);
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find("scenario.yaml:"), std::string::npos) << o.err;
  // A nested non-scalar key (a map as the key) is found as well.
  std::string nested = Scenario("parallel_park.yaml");
  nested.replace(nested.find("vehicle:\n"), 9, "vehicle:\n  ? {a: 1}\n  : 2\n");
  std::ofstream(s) << nested;
  const Output n = RunCli("plan " + s.string() + " -o " + (dir / "nested").string(), dir);
  EXPECT_EQ(n.status, 2) << n.err;
  EXPECT_NE(n.err.find("plain name"), std::string::npos) << n.err;
  EXPECT_FALSE(fs::exists(dir / "nested"));
  fs::remove_all(dir);
}

TEST(ReliabilityCli, ADuplicateKeyIsRefusedWithBothLineNumbersAtEveryLevel) {
  const fs::path dir = TempDir("dup");
  const std::string base = Scenario("parallel_park.yaml");
  struct Case {
    std::string anchor, replacement, field;
  };
  // The top level, a nested map (vehicle) and a map inside a list.
  const std::vector<Case> cases = {
      {"vehicle:\n", "name: again\nvehicle:\n", "name"},
      {"  width: 18.5", "  width: 1\n  width: 18.5", "vehicle.width"},
      {"planner:\n", "planner:\n  steps: 10\n", "planner.steps"},
  };
  for (const Case& c : cases) {
    std::string text = base;
    const size_t at = text.find(c.anchor);
    ASSERT_NE(at, std::string::npos) << c.anchor;
    text.replace(at, c.anchor.size(), c.replacement);
    const fs::path s = dir / "dup.yaml";
    std::ofstream(s) << text;
    const Output o = RunCli("plan " + s.string() + " -o " + (dir / "out").string(), dir);
    EXPECT_EQ(o.status, 2) << c.field << "\n" << o.err;
    EXPECT_NE(o.err.find(": " + c.field + ": duplicate key"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("first given at line "), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
  }
  // The exact lines: the first and second occurrence of width.
  std::string text = base;
  const size_t at = text.find("  width: 18.5");
  text.replace(at, 13, "  width: 1\n  width: 18.5");
  const int first = LineCount(text.substr(0, at)) + 1;
  const fs::path s = dir / "dup.yaml";
  std::ofstream(s) << text;
  const Output o = RunCli("plan " + s.string() + " -o " + (dir / "out").string(), dir);
  EXPECT_NE(o.err.find(s.string() + ":" + std::to_string(first + 1) + ": vehicle.width: duplicate key 'width' (first "
                       "given at line " + std::to_string(first) + ", again at line " + std::to_string(first + 1)),
            std::string::npos)
      << o.err;
  fs::remove_all(dir);
}

TEST(ReliabilityCli, ADuplicateKeyInsideAListItemIsRefused) {
  const fs::path dir = TempDir("duplist");
  std::string text = Scenario("dock_trailer.yaml");
  const size_t at = text.find("hitch_to_axle:");
  ASSERT_NE(at, std::string::npos);
  text.insert(at, "hitch_to_axle: 3\n      ");
  const fs::path s = dir / "dup.yaml";
  std::ofstream(s) << text;
  const Output o = RunCli("plan " + s.string() + " -o " + (dir / "out").string(), dir);
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find("vehicle.trailers[0].hitch_to_axle: duplicate key"), std::string::npos) << o.err;
  fs::remove_all(dir);
}


// `text` with the first occurrence of `from` replaced by `to`.
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

int LineOf(const std::string& text, const std::string& what) {
  return LineCount(text.substr(0, text.find(what))) + 1;
}

// --- misleading messages -------------------------------------------------------

TEST(ReliabilityCli, GeometryErrorsOfTheLoaderCarryFileAndLine) {
  const fs::path dir = TempDir("geom");
  const fs::path s = dir / "s.yaml";
  // Huge coordinates: the car's outline at the start cannot be built (or the
  // start is outside the room); either way the message names start's line.
  std::string text = Replace(Scenario("parallel_park.yaml"), "start: {x: -10,", "start: {x: 1e30,");
  std::ofstream(s) << text;
  Output o = RunCli("plan " + s.string() + " -o " + (dir / "out").string(), dir);
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find(s.string() + ":" + std::to_string(LineOf(text, "start:")) + ": start: "), std::string::npos)
      << o.err;
  // A box whose bounds collapse in SI (1e-320 in is 0 m): ConvexPolygon::Box's
  // error with the box's file:line.
  text = Replace(Scenario("parallel_park.yaml"), "room: {box: {x: [-150, 150]", "room: {box: {x: [0, 1e-320]");
  std::ofstream(s) << text;
  o = RunCli("plan " + s.string() + " -o " + (dir / "out").string(), dir);
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find(s.string() + ":" + std::to_string(LineOf(text, "room:")) + ": room.box: "),
            std::string::npos)
      << o.err;
  EXPECT_EQ(o.err.find("room.box: room.box"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(ReliabilityCli, ATrackingToleranceGivingAnInfiniteWeightIsRefusedAtLoad) {
  const fs::path dir = TempDir("tol");
  const fs::path s = dir / "s.yaml";
  const std::string text =
      Replace(Scenario("parallel_park.yaml"), "position_tolerance: 1.0", "position_tolerance: 1e-300");
  std::ofstream(s) << text;
  // plan refuses it too, not only simulate: the file is bad either way.
  for (const std::string cmd : {"plan", "simulate"}) {
    const Output o = RunCli(cmd + " " + s.string() + " -o " + (dir / "out").string(), dir);
    EXPECT_EQ(o.status, 2) << o.err;
    EXPECT_NE(o.err.find(s.string() + ":" + std::to_string(LineOf(text, "position_tolerance:")) +
                         ": tracking.position_tolerance: "),
              std::string::npos)
        << o.err;
    EXPECT_NE(o.err.find("smallest accepted value is "), std::string::npos) << o.err;
  }
  // The value it names is accepted (the file then plans).
  const Output o = RunCli("plan " + s.string() + " -o " + (dir / "out").string(), dir);
  const std::string key = "smallest accepted value is ";
  const std::string smallest = o.err.substr(o.err.find(key) + key.size());
  std::ofstream(s) << Replace(Scenario("parallel_park.yaml"), "position_tolerance: 1.0",
                              "position_tolerance: " + smallest.substr(0, smallest.find_first_of(" \n")));
  EXPECT_EQ(RunCli("plan " + s.string() + " -o " + (dir / "out").string(), dir).status, 0);
  fs::remove_all(dir);
}

TEST(ReliabilityCli, ADirectoryAsTheScenarioIsNamedAsSuch) {
  const fs::path dir = TempDir("dir");
  const Output o = RunCli("plan " + dir.string() + " -o " + (dir / "out").string(), dir);
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find(dir.string() + ": is a directory"), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find("a scenario is a map"), std::string::npos) << o.err;
  fs::remove_all(dir);
}

TEST(ReliabilityCli, AWriteFailureSaysWhy) {
  const fs::path dir = TempDir("write");
  std::ofstream(dir / "file") << "x";
  Output o = RunCli("teleop " + std::string(CT_SOURCE_DIR) + "/scenarios/parallel_park.yaml --sim-time --script "
                    "'0.1:q' --log " + (dir / "file" / "log.csv").string(), dir);
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find("Not a directory"), std::string::npos) << o.err;
  o = RunCli("plan " + std::string(CT_SOURCE_DIR) + "/scenarios/parallel_park.yaml -o " +
             (dir / "file" / "out").string(), dir);
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find("Not a directory"), std::string::npos) << o.err;
  fs::remove_all(dir);
}

TEST(ReliabilityCli, ReportQuotesTheBytesOfABinaryCsvInsteadOfEchoingThem) {
  const fs::path dir = TempDir("binary");
  const fs::path run = dir / "run";
  ASSERT_EQ(RunCli("plan " + std::string(CT_SOURCE_DIR) + "/scenarios/parallel_park.yaml -o " + run.string(), dir)
                .status,
            0);
  std::string header = Slurp(run / "path.csv");
  header = header.substr(0, header.find('\n'));
  std::string binary = header + "\n";
  std::string cell = "\x01\x1b[2J\xff\xfe";
  for (int i = 0; i < 200; ++i) cell += static_cast<char>(0x80 + i % 100);
  binary += cell;
  for (size_t c = 1; c < static_cast<size_t>(std::count(header.begin(), header.end(), ',')) + 1; ++c) binary += ",0";
  binary += "\n";
  std::ofstream(run / "path.csv", std::ios::binary) << binary;
  const Output o = RunCli("report " + run.string(), dir);
  EXPECT_EQ(o.status, 2) << o.err;
  for (const char c : o.err) {
    EXPECT_TRUE(c == '\n' || (c >= 0x20 && c < 0x7f)) << "raw byte " << static_cast<int>(c) << " in " << o.err;
  }
  EXPECT_NE(o.err.find("\\x01\\x1b[2J\\xff"), std::string::npos) << o.err;
  EXPECT_LT(o.err.size(), 400u) << o.err;  // cut, not 200 escaped bytes
  fs::remove_all(dir);
}


// Out of memory is not bad input: the allocation's std::bad_alloc becomes
// exit 3 "internal error: ..." (it used to abort with 134). The address space
// is capped below what --max-memory lets through.
TEST(ReliabilityCli, AnExceptionThatIsNotBadInputIsExitThreeInternalError) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "a sanitizer's shadow memory does not fit under ulimit -v";
#endif
  const fs::path dir = TempDir("internal");
  const std::string cmd = "sh -c \"ulimit -v 400000; " + std::string(CT_CLI) + " teleop " + CT_SOURCE_DIR +
                          "/scenarios/parallel_park.yaml --sim-time --script '0.1:q' --log '' --duration 100000 "
                          "--max-memory 1T >/dev/null 2>" + (dir / "err.txt").string() + "\"";
  const int status = std::system(cmd.c_str());
  const std::string err = Slurp(dir / "err.txt");
  EXPECT_EQ(WEXITSTATUS(status), 3) << err;
  EXPECT_NE(err.find("internal error: "), std::string::npos) << err;
  fs::remove_all(dir);
}

// --- limits checked before allocating -------------------------------------------

TEST(ReliabilityCli, APlanTooLargeForMemoryIsRefusedAtOnceNamingTheField) {
  const fs::path dir = TempDir("limits");
  const fs::path s = dir / "s.yaml";
  for (const auto& [from, to, field] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"  steps: 400", "  steps: 1000000000", "planner.steps"},
           {"  fourier_terms: 51", "  fourier_terms: 1000001", "planner.fourier_terms"}}) {
    const std::string text = Replace(Scenario("parallel_park.yaml"), from, to);
    std::ofstream(s) << text;
    for (const std::string cmd : {"plan", "simulate"}) {
      const auto t0 = std::chrono::steady_clock::now();
      const Output o = RunCli(cmd + " " + s.string() + " -o " + (dir / "out").string(), dir);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      EXPECT_EQ(o.status, 2) << o.err;
      EXPECT_LT(seconds, 5.0);  // refused before planning (generous: the machine is shared)
      EXPECT_NE(o.err.find(s.string() + ":" + std::to_string(LineOf(text, to.substr(2))) + ": " + field + ": "),
                std::string::npos)
          << o.err;
      EXPECT_NE(o.err.find("the largest accepted value is "), std::string::npos) << o.err;
      EXPECT_NE(o.err.find("--max-memory"), std::string::npos) << o.err;
    }
  }
  // --max-memory moves the bound both ways.
  const std::string park = std::string(CT_SOURCE_DIR) + "/scenarios/parallel_park.yaml";
  EXPECT_EQ(RunCli("plan " + park + " --max-memory 100K -o " + (dir / "out").string(), dir).status, 2);
  EXPECT_EQ(RunCli("plan " + park + " --max-memory 64M -o " + (dir / "out").string(), dir).status, 0);
  EXPECT_EQ(RunCli("plan " + park + " --max-memory lots -o " + (dir / "out").string(), dir).status, 2);
  fs::remove_all(dir);
}


// Peak resident memory of `cartrailer args...` in bytes (its own process).
double PeakRss(const std::vector<std::string>& args) {
  std::vector<std::string> all = {CT_CLI};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execv(CT_CLI, argv.data());
    ::_exit(127);
  }
  int status = 0;
  struct rusage usage {};
  ::wait4(pid, &status, 0, &usage);
  return static_cast<double>(usage.ru_maxrss) * 1024.0;
}

// The plan estimate is an estimate of the real thing: the growth of the
// peak RSS from 40 to 16000 steps is within a factor 4 of the growth of the
// estimate (under ASan too, whose shadow and quarantine inflate it).
TEST(ReliabilityCli, ThePlanMemoryEstimateFollowsTheMeasuredPeakMemory) {
#if defined(__SANITIZE_ADDRESS__)
  // ASan's shadow memory and quarantine decouple the peak RSS from the
  // program's own allocations; the Release build (CARTRAILER_TEST_RELEASE=1)
  // runs this check.
  GTEST_SKIP() << "peak RSS is not the program's memory under AddressSanitizer";
#endif
  // A forked child's peak RSS starts at this process's RSS at the fork
  // (the kernel carries the old address space's high-water mark over the
  // exec): `cartrailer --help` measures that floor. Inside a test process
  // that has grown past the small run's own memory the growth cannot be
  // measured this way; run alone, it can.
  const double floor = PeakRss({"--help"});
  const fs::path dir = TempDir("rss");
  double estimate[2], rss[2];
  const int steps[2] = {40, 16000};
  for (int i = 0; i < 2; ++i) {
    const std::string text = Replace(Scenario("parallel_park.yaml"), "  steps: 400",
                                     "  steps: " + std::to_string(steps[i]) + "\n  max_iterations: 1\n  fallback: false");
    const fs::path s = dir / ("s" + std::to_string(i) + ".yaml");
    std::ofstream(s) << text;
    estimate[i] = cartrailer::io::PlanMemoryEstimate(cartrailer::io::ParseScenario(text, s.string()));
    rss[i] = PeakRss({"plan", s.string(), "-o", (dir / "out").string()});
  }
  if (rss[0] <= 1.05 * floor) {
    fs::remove_all(dir);
    GTEST_SKIP() << "this test process's " << floor / 1e6 << " MB at the fork mask the small run's memory ("
                 << rss[0] / 1e6 << " MB measured); run the test alone";
  }
  const double grown = rss[1] - rss[0], predicted = estimate[1] - estimate[0];
  EXPECT_GT(grown, predicted / 4) << "measured " << grown << " bytes, estimated " << predicted;
  EXPECT_LT(grown, predicted * 4) << "measured " << grown << " bytes, estimated " << predicted;
  fs::remove_all(dir);
}

TEST(ReliabilityCli, AnEndlessInputFileIsRefusedQuickly) {
  const fs::path dir = TempDir("zero");
  for (const std::string& cmd :
       {std::string("plan /dev/zero -o ") + (dir / "out").string(),
        "plan " + std::string(CT_SOURCE_DIR) + "/scenarios/parallel_park.yaml --initial /dev/zero -o " +
            (dir / "out").string(),
        std::string("teleop /dev/zero --sim-time --script '0.1:q' --log ''")}) {
    const Output o = RunCli(cmd, dir);
    EXPECT_EQ(o.status, 2) << cmd << "\n" << o.err;
    EXPECT_NE(o.err.find("/dev/zero: longer than 16 MiB"), std::string::npos) << o.err;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(ReliabilityCli, ARunTooLongForMemoryIsRefusedNamingDuration) {
  const fs::path dir = TempDir("duration");
  for (const std::string& cmd : {std::string("teleop ") + CT_SOURCE_DIR +
                                     "/scenarios/parallel_park.yaml --sim-time --script '0.1:q' --log '' --duration 1e9",
                                 std::string("test --log '' --duration 1e9")}) {
    const Output o = RunCli(cmd, dir);
    EXPECT_EQ(o.status, 2) << cmd << "\n" << o.err;
    EXPECT_NE(o.err.find("--duration: 1e+09 s needs about"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("the largest accepted value is "), std::string::npos) << o.err;
  }
  fs::remove_all(dir);
}


// --- all-or-nothing run folders ---------------------------------------------------

// The names in `dir`, sorted.
std::vector<std::string> Names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Temporary or set-aside folders a run left in `parent`.
std::vector<std::string> Leftovers(const fs::path& parent) {
  std::vector<std::string> left;
  for (const std::string& n : Names(parent)) {
    if (n.find(".tmp") != std::string::npos || n.find(".old") != std::string::npos) left.push_back(n);
  }
  return left;
}

TEST(ReliabilityCli, AFailedWriteLeavesTheOldRunFolderWholeAndNoTemporaries) {
  const fs::path dir = TempDir("atomic");
  const fs::path run = dir / "run";
  const std::string park = std::string(CT_SOURCE_DIR) + "/scenarios/parallel_park.yaml";
  ASSERT_EQ(RunCli("simulate " + park + " -o " + run.string(), dir).status, 0);
  // An obstacle inside the old folder does not matter: the new folder replaces it whole.
  fs::remove(run / "summary.json");
  fs::create_directories(run / "summary.json" / "x");
  ASSERT_EQ(RunCli("simulate " + park + " -o " + run.string(), dir).status, 0);
  EXPECT_TRUE(fs::is_regular_file(run / "summary.json"));
  EXPECT_TRUE(Leftovers(dir).empty());
  const std::vector<std::string> before = Names(run);
  const std::string log_before = Slurp(run / "log.csv"), plan_before = Slurp(run / "plan.json");
  // A write that fails half-way (files over 64 KiB refused with EFBIG; the
  // scenario gets written, log.csv does not): exit 2 saying why, and the old
  // folder is untouched.
  const int status = std::system(("sh -c \"ulimit -f 128; trap '' XFSZ; " + std::string(CT_CLI) + " simulate " + park +
                                  " --seed 3 -o " + run.string() + " >/dev/null 2>" + (dir / "err.txt").string() + "\"")
                                     .c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2) << Slurp(dir / "err.txt");
  EXPECT_NE(Slurp(dir / "err.txt").find("File too large"), std::string::npos) << Slurp(dir / "err.txt");
  EXPECT_EQ(Names(run), before);
  EXPECT_TRUE(Slurp(run / "log.csv") == log_before);
  EXPECT_EQ(Slurp(run / "plan.json"), plan_before);
  EXPECT_TRUE(Leftovers(dir).empty()) << Leftovers(dir)[0];
  fs::remove_all(dir);
}

TEST(ReliabilityCli, APlanThatDoesNotConvergeLeavesNothingOfAnEarlierRunBesideIt) {
  const fs::path dir = TempDir("nc");
  const fs::path run = dir / "run";
  ASSERT_EQ(RunCli("simulate " + std::string(CT_SOURCE_DIR) + "/scenarios/parallel_park.yaml -o " + run.string(), dir)
                .status,
            0);
  ASSERT_TRUE(fs::exists(run / "log.csv"));
  const fs::path s = dir / "nc.yaml";
  std::ofstream(s) << Replace(Scenario("parallel_park.yaml"), "  steps: 400", "  steps: 400\n  max_iterations: 2\n  fallback: false");
  EXPECT_EQ(RunCli("plan " + s.string() + " -o " + run.string(), dir).status, 1);
  EXPECT_EQ(Names(run), (std::vector<std::string>{"coefficients.csv", "path.csv", "plan.json", "scenario.yaml"}));
  // simulate on a failing plan: exactly the plan files of this run.
  std::ofstream(run / "log.csv") << "t\n0\n";
  EXPECT_EQ(RunCli("simulate " + s.string() + " -o " + run.string(), dir).status, 1);
  EXPECT_EQ(Names(run), (std::vector<std::string>{"coefficients.csv", "path.csv", "plan.json", "scenario.yaml"}));
  fs::remove_all(dir);
}

TEST(ReliabilityCli, ConcurrentRunsOnOneFolderNeverLeaveAMix) {
  const fs::path dir = TempDir("concurrent");
  const fs::path run = dir / "run";
  // Two different scenarios (no trailer, one trailer), cut short to be quick:
  // every file of the folder tells which one wrote it.
  const fs::path a = dir / "a.yaml", b = dir / "b.yaml";
  std::ofstream(a) << Replace(Scenario("parallel_park.yaml"), "  steps: 400", "  steps: 100\n  max_iterations: 2\n  fallback: false");
  std::ofstream(b) << Replace(Scenario("dock_trailer.yaml"), "  steps: 400", "  steps: 60\n  max_iterations: 2\n  fallback: false");
  const std::string cli = CT_CLI;
  for (int pair = 0; pair < 20; ++pair) {
    const std::string cmd = "(" + cli + " plan " + a.string() + " -o " + run.string() + " >/dev/null 2>&1 & " + cli +
                            " plan " + b.string() + " -o " + run.string() + " >/dev/null 2>&1 & wait)";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const std::string scenario = Slurp(run / "scenario.yaml");
    const bool trailer = scenario.find("name: dock_trailer") != std::string::npos;
    ASSERT_TRUE(trailer || scenario.find("name: parallel_park") != std::string::npos);
    const nlohmann::json plan = nlohmann::json::parse(Slurp(run / "plan.json"));
    EXPECT_EQ(plan["scenario"], trailer ? "dock_trailer" : "parallel_park") << "pair " << pair;
    EXPECT_EQ(plan["steps"], trailer ? 60 : 100) << "pair " << pair;
    const std::string path = Slurp(run / "path.csv");
    EXPECT_EQ(path.substr(0, path.find('\n')).find("heading1") != std::string::npos, trailer) << "pair " << pair;
    EXPECT_EQ(LineCount(path), (trailer ? 61 : 101) + 1) << "pair " << pair;
    EXPECT_TRUE(Leftovers(dir).empty()) << "pair " << pair;
  }
  fs::remove_all(dir);
}

// --- exact round trip -----------------------------------------------------------

// A simulate that reuses an earlier run's plan computes exactly what a fresh
// one does: every number read back is written with 17 significant digits.
// Runs `simulate scenario args` into dir/fresh, then into dir/reuse holding
// only fresh's scenario, plan.json and coefficients.csv, and compares every
// output; returns fresh's summary.json.
nlohmann::json ExpectReusedPlanGivesTheSameRun(const std::string& scenario, const std::string& args,
                                               const fs::path& dir) {
  const fs::path fresh = dir / "fresh", reuse = dir / "reuse";
  EXPECT_EQ(RunCli("simulate " + scenario + " " + args + " -o " + fresh.string(), dir).status, 0);
  fs::create_directories(reuse);
  for (const char* f : {"scenario.yaml", "plan.json", "coefficients.csv"}) fs::copy_file(fresh / f, reuse / f);
  EXPECT_EQ(RunCli("simulate " + scenario + " " + args + " -o " + reuse.string(), dir).status, 0);
  nlohmann::json a = nlohmann::json::parse(Slurp(fresh / "summary.json"));
  nlohmann::json b = nlohmann::json::parse(Slurp(reuse / "summary.json"));
  const nlohmann::json fresh_summary = a;
  EXPECT_EQ(a["plan_reused"], false);
  EXPECT_EQ(b["plan_reused"], true);  // else this test checks nothing
  for (nlohmann::json* j : {&a, &b}) {
    for (const char* k : {"wall_time_ms", "plan_reused", "plan_iterations"}) j->erase(k);
  }
  EXPECT_EQ(a.dump(2), b.dump(2));
  for (const char* f : {"log.csv", "trajectory.csv", "gains.csv", "path.csv", "coefficients.csv"}) {
    EXPECT_TRUE(Slurp(fresh / f) == Slurp(reuse / f)) << f << " differs";
  }
  return fresh_summary;
}

TEST(ReliabilityCli, SimulateReusingAPlanGivesByteIdenticalResultsToAFreshRun) {
  const fs::path dir = TempDir("reuse");
  ExpectReusedPlanGivesTheSameRun(std::string(CT_SOURCE_DIR) + "/scenarios/parallel_park.yaml",
                                  "--profile realistic --seed 7", dir);
  // 17 significant digits read back to the same double.
  std::istringstream coefficients(Slurp(dir / "fresh" / "coefficients.csv"));
  std::string line;
  std::getline(coefficients, line);
  std::getline(coefficients, line);
  const std::string speed = line.substr(line.find(',') + 1, line.rfind(',') - line.find(',') - 1);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", std::stod(speed));
  EXPECT_EQ(speed, buf);
  fs::remove_all(dir);
}

TEST(ReliabilityCli, SimulateReusingAPlanIntegratedFromTheGoalGivesByteIdenticalResults) {
  // plan.json's integrated_from is read back with the coefficients
  // (tests/io/reversing_plan_test.cpp: this plan backs three trailers).
  // Its rough path fitted by the projection of its inputs alone, in the
  // paper's Fourier basis, searched in the scene's frame: the fit by its
  // states, the cosine basis or the goal's frame plans this corridor from
  // the start.
  const fs::path dir = TempDir("reuse_goal");
  std::string text = Slurp(fs::path(CT_SOURCE_DIR) / "tests/data/generated/corridor_128.yaml");
  const std::string margin = "  clearance_margin: 1.11\n";
  ASSERT_NE(text.find(margin), std::string::npos);
  text.replace(text.find(margin), margin.size(), margin + "  rough_path_fit: inputs\n  basis: fourier\n  search_frame: scene\n");
  const fs::path scenario = dir / "corridor_128_inputs_fit.yaml";
  std::ofstream(scenario) << text;
  const nlohmann::json a = ExpectReusedPlanGivesTheSameRun(scenario.string(), "--profile nominal", dir);
  EXPECT_EQ(nlohmann::json::parse(Slurp(dir / "fresh" / "plan.json"))["integrated_from"], "goal");
  // This vehicle's steering limit is 21.93 deg: the simulated car steers
  // past the CATmobile's +-15 deg hard stops (its own are 2 deg beyond the
  // limit), and backs the three trailers down the corridor without touching
  // it. The plan keeps the limit; the tracker's corrections reach past it
  // (1.3 deg on this run), never onto the stops.
  EXPECT_EQ(a["collided"], false);
  EXPECT_LE(nlohmann::json::parse(Slurp(dir / "fresh" / "plan.json"))["max_steer"].get<double>(), 21.93);
  EXPECT_GT(21.93 + a["max_steer_excess_deg"].get<double>(), 16.0);
  EXPECT_LT(a["max_steer_excess_deg"].get<double>(), 2.0 - 1e-6);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace reliability_cli_test
