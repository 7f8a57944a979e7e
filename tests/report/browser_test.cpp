// report.html in a real browser: for each of the paper's experiments the
// page, opened from file:// in headless Chromium with no network, plays its
// animation to the end (?autoplay=1&speed=max draws every frame and then
// writes the #done marker), logs no error, and builds every plot. A
// screenshot of each is kept in the build tree (report_screenshots/).
//
// Needs the Debian package `chromium`; without it the test fails (it is part
// of the project's setup, scripts/setup).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "cartrailer/report/report.h"
#include "run_fixture.h"

namespace cartrailer::report::browser_test {
namespace {

using testing::AssetsDir;
using testing::Count;
using testing::PlanRunInto;
using testing::ReadFile;
using testing::SynthesizeTracking;
using testing::TempDir;
namespace fs = std::filesystem;

// The Chromium executable on PATH, or "".
std::string FindChromium() {
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    const std::string cmd = std::string("command -v ") + name + " > /dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return name;
  }
  return "";
}

// Runs headless Chromium on `url` with `extra` arguments, a fresh profile
// and no network services; stdout to `out`, stderr to `err`. Returns the
// exit status.
int RunChromium(const std::string& chromium, const std::string& url, const std::string& extra, const fs::path& profile,
                const fs::path& out, const fs::path& err) {
  const std::string cmd = "timeout 45 " + chromium +
                          " --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking"
                          " --disable-component-update --disable-sync --disable-extensions --mute-audio"
                          " --disable-dev-shm-usage --user-data-dir=\"" + profile.string() + "\" " + extra + " \"" +
                          url + "\" > \"" + out.string() + "\" 2> \"" + err.string() + "\"";
  return std::system(cmd.c_str());
}

std::string Attribute(const std::string& element, const std::string& name) {
  std::smatch m;
  if (std::regex_search(element, m, std::regex(name + "=\"([^\"]*)\""))) return m[1].str();
  return "";
}

struct Experiment {
  std::string scenario;
  bool tracked;  // with a synthesized tracking log, else plan-only
};

void PrintTo(const Experiment& e, std::ostream* os) { *os << e.scenario << (e.tracked ? " (tracked)" : " (plan only)"); }

class BrowserTest : public ::testing::TestWithParam<Experiment> {};

TEST_P(BrowserTest, ReportPlaysToTheEndWithoutErrorsAndShowsEveryPlot) {
  const std::string chromium = FindChromium();
  ASSERT_FALSE(chromium.empty()) << "headless Chromium is needed for this test and was not found on PATH; "
                                    "install it: apt-get install -y chromium (part of scripts/setup)";
  const Experiment& e = GetParam();
  TempDir run("browser_" + e.scenario);
  PlanRunInto(e.scenario, run.path());
  if (e.tracked) SynthesizeTracking(run.path());
  ReportOptions options;
  options.assets_dir = AssetsDir();
  WriteReport(run.str(), options);
  const fs::path html = run.path() / "report.html";
  const nlohmann::json plan = nlohmann::json::parse(ReadFile(run.path() / "plan.json"));
  const std::string csv = ReadFile(run.path() / "path.csv");
  const int trailers = Count(csv.substr(0, csv.find('\n')), "heading") - 1;
  const int expected_plots = 3 + trailers + static_cast<int>(plan["stages"].size());

  const std::string url = "file://" + html.string() + "?autoplay=1&speed=max";
  // One Chromium run dumps the played-out page and takes its screenshot,
  // kept in the build tree: both come after the virtual time budget.
  const fs::path shots = fs::path(CT_CLI).parent_path().parent_path() / "report_screenshots";
  fs::create_directories(shots);
  const fs::path png = shots / (e.scenario + (e.tracked ? "_tracked" : "_plan") + ".png");
  fs::remove(png);
  TempDir profile("chromium_profile");
  const fs::path dom = run.path() / "dom.html", err = run.path() / "chromium.err";
  const int rc = RunChromium(chromium, url,
                             "--virtual-time-budget=30000 --hide-scrollbars --window-size=1400,1000 --screenshot=\"" +
                                 png.string() + "\" --dump-dom",
                             profile.path(), dom, err);
  ASSERT_EQ(rc, 0) << "chromium failed:\n" << ReadFile(err);
  const std::string page = ReadFile(dom);

  std::smatch m;
  ASSERT_TRUE(std::regex_search(page, m, std::regex("<div id=\"done\"[^>]*>")))
      << "the animation did not reach its end (no #done marker); chromium said:\n" << ReadFile(err);
  const std::string done = m.str(0);
  const int frames = std::stoi(Attribute(done, "data-total"));
  EXPECT_GT(frames, 100);
  EXPECT_EQ(Attribute(done, "data-frames"), Attribute(done, "data-total")) << "every frame is drawn once";
  EXPECT_EQ(Attribute(done, "data-errors"), "0");
  ASSERT_TRUE(std::regex_search(page, m, std::regex("<pre id=\"errors\"[^>]*>([^<]*)</pre>")))
      << "no #errors element in the page";
  EXPECT_EQ(m[1].str(), "") << "the page logged errors";
  EXPECT_EQ(std::stoi(Attribute(done, "data-plots")), expected_plots);
  EXPECT_EQ(Count(page, "class=\"uplot"), expected_plots);
  EXPECT_NE(page.find("<canvas id=\"anim\""), std::string::npos);
  // Chromium's own log: no uncaught exception in the page.
  EXPECT_EQ(ReadFile(err).find("Uncaught"), std::string::npos) << ReadFile(err);

  const std::string image = ReadFile(png);
  ASSERT_GT(image.size(), 20000u) << png << " is missing or nearly empty";
  EXPECT_EQ(image.substr(1, 3), "PNG");
  std::cout << "[ report   ] " << e.scenario << ": " << fs::file_size(html) / 1024 << " KiB, " << frames
            << " frames, screenshot " << png.string() << "\n";
}

INSTANTIATE_TEST_SUITE_P(PaperExperiments, BrowserTest,
                         ::testing::Values(Experiment{"parallel_park", true}, Experiment{"dock_trailer", true},
                                           Experiment{"double_trailer_park", true},
                                           Experiment{"double_trailer_park", false}),
                         [](const ::testing::TestParamInfo<Experiment>& info) {
                           return info.param.scenario + (info.param.tracked ? "_tracked" : "_plan_only");
                         });

}  // namespace
}  // namespace cartrailer::report::browser_test
