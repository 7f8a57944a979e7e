// io's file primitives of issue 11: all-or-nothing run folders
// (OutputSet::Publish), capped input reading (ReadText), messages that
// never echo raw bytes (Printable), memory sizes (ParseByteSize) and the exact
// numbers of every file read back (ExactNumber).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <thread>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cartrailer/io/limits.h"
#include "cartrailer/io/plan_io.h"
#include "cartrailer/model/error.h"

namespace cartrailer::io::output_test {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("cartrailer_io_" + name + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::vector<std::string> Names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(OutputSet, PublishReplacesTheWholeFolderAndLeavesNoTemporaries) {
  const fs::path parent = TempDir("publish");
  const fs::path dir = parent / "run";
  OutputSet first;
  first.Add("a.txt", "1");
  first.Add("plan.json", "2");
  {
    const OutputLock lock(dir.string());
    first.Publish(dir.string());
  }
  EXPECT_EQ(Names(dir), (std::vector<std::string>{"a.txt", "plan.json"}));
  std::ofstream(dir / "fig_xy.svg") << "from an earlier run's report";
  OutputSet second;
  second.Add("a.txt", "3");
  {
    const OutputLock lock(dir.string() + "/");  // a trailing slash names the same folder
    second.Publish(dir.string() + "/");
  }
  EXPECT_EQ(Names(dir), (std::vector<std::string>{"a.txt"}));
  EXPECT_EQ(ReadText((dir / "a.txt").string()), "3");
  // Only the folder and its lock file remain in the parent.
  EXPECT_EQ(Names(parent), (std::vector<std::string>{".run.lock", "run"}));
  fs::remove_all(parent);
}

// -o replaces a whole folder: one that holds a user's files (a scenario,
// notes, a subfolder) is refused before anything is written, and the
// message names them.
TEST(OutputSet, PublishRefusesAFolderWithFilesNoRunWrites) {
  const fs::path parent = TempDir("publish_foreign");
  const fs::path dir = parent / "project";
  fs::create_directories(dir / "sub");
  std::ofstream(dir / "my_lot.yaml") << "name: mine";
  std::ofstream(dir / "plan.json") << "{}";
  std::ofstream(dir / "sub" / "other.yaml") << "name: other";
  OutputSet set;
  set.Add("plan.json", "new");
  try {
    set.Publish(dir.string());
    ADD_FAILURE() << "expected an Error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("my_lot.yaml, sub/"), std::string::npos) << m;
    EXPECT_NE(m.find("would be lost"), std::string::npos) << m;
    EXPECT_EQ(m.find("plan.json"), std::string::npos) << m;
  }
  EXPECT_EQ(Names(dir), (std::vector<std::string>{"my_lot.yaml", "plan.json", "sub"}));
  EXPECT_EQ(ReadText((dir / "plan.json").string()), "{}");
  EXPECT_EQ(Names(parent), (std::vector<std::string>{"project"}));  // no temporary folder left
  // An earlier run's folder (the names a run writes) and an empty folder are
  // replaced.
  fs::remove_all(dir / "sub");
  fs::remove(dir / "my_lot.yaml");
  std::ofstream(dir / ".report.html.tmp.4242") << "a killed report's temporary";
  std::ofstream(dir / ".notes.txt.tmp.4242") << "not a run's";
  EXPECT_THROW(RequireRunFolder(dir.string()), Error);
  fs::remove(dir / ".notes.txt.tmp.4242");
  EXPECT_NO_THROW(RequireRunFolder(dir.string()));
  EXPECT_NO_THROW(RequireRunFolder((parent / "not_there").string()));
  set.Publish(dir.string());
  EXPECT_EQ(ReadText((dir / "plan.json").string()), "new");
  const fs::path empty = parent / "empty";
  fs::create_directories(empty);
  set.Publish(empty.string());
  EXPECT_EQ(Names(empty), (std::vector<std::string>{"plan.json"}));
  fs::remove_all(parent);
}

TEST(OutputSet, AFailedPublishLeavesTheOldFolderUntouched) {
  const fs::path parent = TempDir("publish_fail");
  const fs::path dir = parent / "run";
  OutputSet good;
  good.Add("a.txt", "old");
  good.Publish(dir.string());
  OutputSet bad;
  bad.Add("a.txt", "new");
  bad.Add("sub/b.txt", "cannot be created: no such folder");
  try {
    bad.Publish(dir.string());
    ADD_FAILURE() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ReadText((dir / "a.txt").string()), "old");
  EXPECT_EQ(Names(parent), (std::vector<std::string>{"run"}));
  // A file where the folder should be is refused, not replaced.
  std::ofstream(parent / "file") << "x";
  EXPECT_THROW(good.Publish((parent / "file").string()), Error);
  EXPECT_EQ(ReadText((parent / "file").string()), "x");
  fs::remove_all(parent);
}


TEST(OutputLock, ASecondRunWaitsForTheFirstAndGivesUpAfterItsTimeout) {
  const fs::path parent = TempDir("lock");
  const std::string dir = (parent / "run").string();
  auto first = std::make_unique<OutputLock>(dir);
  // flock excludes a second open of the lock file even in this process.
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const OutputLock second(dir, 0.2);
    ADD_FAILURE() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("another cartrailer run"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(".run.lock"), std::string::npos) << e.what();
  }
  EXPECT_GE(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.2);
  // Released while the second waits: it gets the lock.
  std::thread release([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    first.reset();
  });
  EXPECT_NO_THROW(OutputLock(dir, 30.0));
  release.join();
  fs::remove_all(parent);
}

TEST(ReadText, RefusesDirectoriesAndFilesOverTheCap) {
  const fs::path dir = TempDir("read");
  std::ofstream(dir / "f") << std::string(100, 'x');
  EXPECT_EQ(ReadText((dir / "f").string(), 100).size(), 100u);
  try {
    ReadText((dir / "f").string(), 99);
    ADD_FAILURE() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("longer than"), std::string::npos) << e.what();
  }
  try {
    ReadText(dir.string());
    ADD_FAILURE() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
  try {
    ReadText((dir / "missing").string());
    ADD_FAILURE() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadText("/dev/zero"), Error);
  fs::remove_all(dir);
}

TEST(Printable, EscapesEveryNonPrintableByteAndCuts) {
  EXPECT_EQ(Printable("ab,1.5"), "ab,1.5");
  EXPECT_EQ(Printable(std::string("a\x01\xff\n\\", 5)), "a\\x01\\xff\\x0a\\x5c");
  EXPECT_EQ(Printable(std::string(50, 'y'), 10), std::string(10, 'y') + "...");
}

TEST(ParseByteSize, ReadsBytesAndBinaryPrefixesAndRefusesTheRest) {
  EXPECT_EQ(ParseByteSize("2G", "--max-memory"), std::size_t{2} << 30);
  EXPECT_EQ(ParseByteSize("512M", "--max-memory"), std::size_t{512} << 20);
  EXPECT_EQ(ParseByteSize("64kib", "--max-memory"), std::size_t{64} << 10);
  EXPECT_EQ(ParseByteSize("1000", "--max-memory"), 1000u);
  EXPECT_EQ(ParseByteSize("1.5G", "--max-memory"), std::size_t{3} << 29);
  for (const char* bad : {"lots", "", "0", "-1G", "2X", "G"}) {
    EXPECT_THROW(ParseByteSize(bad, "--max-memory"), Error) << bad;
  }
}

TEST(ExactNumber, ReadsBackToTheSameDouble) {
  for (const double v : {0.1, 1.0 / 3.0, -2.718281828459045e-300, 6.02214076e23, 0.05 * 3}) {
    EXPECT_EQ(std::stod(ExactNumber(v)), v) << ExactNumber(v);
  }
}

// Every coefficients.csv that plan writes reads back exactly (plan
// --initial, simulate's plan reuse). std::stod refused subnormals such as
// 8.3e-310 with out_of_range (found by tests/fuzz/coefficients_fuzz.cpp).
TEST(ParseCoefficientsCsv, ReadsBackWhatCoefficientsCsvWroteSubnormalsIncluded) {
  PlanResult r;
  r.coefficients.resize(6);
  r.coefficients << 2.1, 8.3440269694020249e-310, -4.9406564584124654e-324, -0.0, 1e-300, 1.0 / 3.0;
  const Eigen::VectorXd back = ParseCoefficientsCsv(CoefficientsCsv(r), "c.csv", 3);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(back[i], r.coefficients[i]) << i;
}

TEST(ParseCoefficientsCsv, RefusesBadCellsNamingTheLine) {
  const auto message = [](const std::string& text) {
    try {
      ParseCoefficientsCsv(text, "c.csv", 3);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  // The line number counts blank lines too.
  EXPECT_EQ(message("term,speed,steer_rate\n\n0,1,x\n").rfind("c.csv:3: expected numbers", 0), 0u)
      << message("term,speed,steer_rate\n\n0,1,x\n");
  EXPECT_NE(message("term,speed,steer_rate\n0,1.5abc,2\n").find("c.csv:2: expected numbers"), std::string::npos);
  EXPECT_NE(message("term,speed,steer_rate\n1.5,1,2\n").find("c.csv:2: the term index"), std::string::npos);
  EXPECT_NE(message("term,speed,steer_rate\n-1,1,2\n").find("c.csv:2: the term index"), std::string::npos);
  EXPECT_NE(message("term,speed,steer_rate\n0,1e400,2\n").find("c.csv:2: coefficients must be finite"),
            std::string::npos);
  // CRLF line ends and spaces around cells are read.
  const Eigen::VectorXd v = ParseCoefficientsCsv("term,speed,steer_rate\r\n 1 , 2.5 ,-1\r\n\r\n", "c.csv", 3);
  EXPECT_EQ(v[1], 2.5);
  EXPECT_EQ(v[4], -1.0);
}

}  // namespace
}  // namespace cartrailer::io::output_test
