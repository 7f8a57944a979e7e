// WriteReport on real planned runs (and synthesized tracking runs): the SVG
// figures, report.html, and the errors on bad run directories.
#include "cartrailer/report/report.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "cartrailer/io/scenario.h"
#include "cartrailer/model/error.h"
#include "cartrailer/report/html_report.h"
#include "run_fixture.h"

namespace cartrailer::report::report_test {
namespace {

using testing::AssetsDir;
using testing::Count;
using testing::PlanRunInto;
using testing::ReadFile;
using testing::SynthesizeTracking;
using testing::TempDir;
using testing::WriteCalibration;
using testing::WriteFile;
namespace fs = std::filesystem;

ReportOptions Options() {
  ReportOptions o;
  o.assets_dir = AssetsDir();
  return o;
}

// A minimal well-formedness check of XML: every element opened is closed in
// order, attributes are quoted, and there is exactly one root <svg>.
::testing::AssertionResult WellFormedSvg(const std::string& text) {
  std::vector<std::string> stack;
  int roots = 0;
  size_t p = 0;
  while ((p = text.find('<', p)) != std::string::npos) {
    if (text.compare(p, 5, "<?xml") == 0) {
      p = text.find("?>", p);
      if (p == std::string::npos) return ::testing::AssertionFailure() << "unterminated <?xml";
      continue;
    }
    const size_t end = text.find('>', p);
    if (end == std::string::npos) return ::testing::AssertionFailure() << "unterminated tag at " << p;
    std::string tag = text.substr(p + 1, end - p - 1);
    p = end + 1;
    if (tag.empty()) return ::testing::AssertionFailure() << "empty tag";
    if (tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (stack.empty() || stack.back() != name)
        return ::testing::AssertionFailure() << "</" << name << "> closes <" << (stack.empty() ? "" : stack.back())
                                             << ">";
      stack.pop_back();
      continue;
    }
    if (Count(tag, "\"") % 2 != 0) return ::testing::AssertionFailure() << "unbalanced quotes in <" << tag << ">";
    const bool self_closing = tag.back() == '/';
    const std::string name = tag.substr(0, tag.find_first_of(" /\n"));
    if (name == "svg") {
      ++roots;
      if (!stack.empty()) return ::testing::AssertionFailure() << "nested <svg>";
    } else if (stack.empty()) {
      return ::testing::AssertionFailure() << "<" << name << "> outside the root";
    }
    if (!self_closing) stack.push_back(name);
  }
  if (!stack.empty()) return ::testing::AssertionFailure() << "<" << stack.back() << "> never closed";
  if (roots != 1) return ::testing::AssertionFailure() << roots << " root elements";
  return ::testing::AssertionSuccess();
}

// Point lists of the <polygon class="cls"> elements.
std::vector<std::vector<Eigen::Vector2d>> Polygons(const std::string& svg, const std::string& cls) {
  std::vector<std::vector<Eigen::Vector2d>> out;
  const std::regex re("<polygon class=\"" + cls + "\"[^>]* points=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it) {
    std::vector<Eigen::Vector2d> pts;
    std::istringstream in((*it)[1].str());
    std::string pair;
    while (in >> pair) {
      const size_t comma = pair.find(',');
      pts.emplace_back(std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1)));
    }
    out.push_back(pts);
  }
  return out;
}

// The run data JSON embedded in report.html.
nlohmann::json EmbeddedData(const std::string& html) {
  const std::string open = "<script id=\"run-data\" type=\"application/json\">";
  const size_t a = html.find(open);
  EXPECT_NE(a, std::string::npos);
  const size_t b = html.find("</script>", a);
  return nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
}

class ReportTest : public ::testing::Test {
 protected:
  TempDir dir_{"run"};
};

TEST_F(ReportTest, PlanOnlyRunGetsItsFiguresAndReportAndNoTemporaries) {
  PlanRunInto("parallel_park", dir_.path());
  WriteReport(dir_.str(), Options());
  for (const char* f : {"fig_xy.svg", "fig_xy_time.svg", "fig_steer_heading.svg", "report.html"})
    EXPECT_TRUE(fs::exists(dir_.path() / f)) << f;
  EXPECT_FALSE(fs::exists(dir_.path() / "fig_jackknife.svg")) << "the car alone has no jackknife angle";
  EXPECT_FALSE(fs::exists(dir_.path() / "fig_calibration.svg")) << "no calibration.csv in this run";
  for (const auto& e : fs::directory_iterator(dir_.path()))
    EXPECT_NE(e.path().extension(), ".tmp") << "left behind: " << e.path();
}

TEST_F(ReportTest, EverySvgFigureIsWellFormed) {
  PlanRunInto("double_trailer_park", dir_.path());
  SynthesizeTracking(dir_.path());
  WriteCalibration(dir_.path());
  WriteReport(dir_.str(), Options());
  for (const char* f : {"fig_xy.svg", "fig_xy_time.svg", "fig_steer_heading.svg", "fig_jackknife.svg",
                        "fig_calibration.svg"}) {
    ASSERT_TRUE(fs::exists(dir_.path() / f)) << f;
    EXPECT_TRUE(WellFormedSvg(ReadFile(dir_.path() / f))) << f;
  }
}

TEST_F(ReportTest, XyFigureDrawsRoomObstaclesAndBodiesToScale) {
  PlanRunInto("dock_trailer", dir_.path());
  SynthesizeTracking(dir_.path());
  WriteReport(dir_.str(), Options());
  const std::string svg = ReadFile(dir_.path() / "fig_xy.svg");
  const io::Scenario s = io::LoadScenario((dir_.path() / "scenario.yaml").string());
  int pieces = 0;
  for (const Obstacle& o : s.problem.obstacles) pieces += static_cast<int>(o.pieces.size());
  ASSERT_GT(pieces, 0);
  EXPECT_EQ(static_cast<int>(Polygons(svg, "obstacle").size()), pieces);
  EXPECT_EQ(Polygons(svg, "room").size(), 1u);
  // Desired and actual path: one polyline each.
  EXPECT_EQ(Count(svg, "<polyline"), 2);
  EXPECT_NE(svg.find("data-label=\"desired path\""), std::string::npos);
  EXPECT_NE(svg.find("data-label=\"actual path\""), std::string::npos);
  EXPECT_NE(svg.find(">x (inch)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">y (inch)</text>"), std::string::npos);
  // Car and trailer at >= 3 poses (start, goal, extremes).
  const auto bodies = Polygons(svg, "body");
  ASSERT_GE(bodies.size(), 6u);
  EXPECT_EQ(bodies.size() % 2, 0u);
  // Equal aspect ratio: every drawn rectangle has the footprint's
  // length/width ratio in pixels, whatever its heading (car 48 x 18.5,
  // trailer tongue tip to rear 39 x 22.5, from scenarios/dock_trailer.yaml).
  for (size_t k = 0; k < bodies.size(); ++k) {
    ASSERT_EQ(bodies[k].size(), 4u);
    const double across = (bodies[k][1] - bodies[k][0]).norm();  // front edge
    const double along = (bodies[k][2] - bodies[k][1]).norm();   // left side
    const double expected = k % 2 == 0 ? 48.0 / 18.5 : 39.0 / 22.5;
    EXPECT_NEAR(along / across, expected, 0.03 * expected) << "body polygon " << k;
  }
}

TEST_F(ReportTest, TimeFiguresPlotDesiredAndActualAgainstTimeWithUnits) {
  PlanRunInto("double_trailer_park", dir_.path());
  SynthesizeTracking(dir_.path());
  WriteReport(dir_.str(), Options());
  const std::string xy_t = ReadFile(dir_.path() / "fig_xy_time.svg");
  EXPECT_EQ(Count(xy_t, "<polyline"), 4);  // x, y: desired and actual
  EXPECT_NE(xy_t.find(">t (s)</text>"), std::string::npos);
  EXPECT_NE(xy_t.find(">position (inch)</text>"), std::string::npos);
  EXPECT_NE(xy_t.find(">x desired</text>"), std::string::npos);
  EXPECT_NE(xy_t.find(">y actual</text>"), std::string::npos);
  const std::string sh = ReadFile(dir_.path() / "fig_steer_heading.svg");
  EXPECT_EQ(Count(sh, "<polyline"), 4);
  EXPECT_NE(sh.find(">steer (deg)</text>"), std::string::npos);
  EXPECT_NE(sh.find(">heading (deg)</text>"), std::string::npos);
  EXPECT_NE(sh.find(">limit</text>"), std::string::npos);
  const std::string jk = ReadFile(dir_.path() / "fig_jackknife.svg");
  EXPECT_EQ(Count(jk, "<polyline"), 4);  // two trailers: desired and actual
  EXPECT_NE(jk.find(">jackknife 1 (deg)</text>"), std::string::npos);
  EXPECT_NE(jk.find(">jackknife 2 (deg)</text>"), std::string::npos);
  EXPECT_NE(jk.find("solid = actual, dotted = desired"), std::string::npos);
}

TEST_F(ReportTest, PlanOnlyFiguresPlotThePlanAgainstThePathVariable) {
  PlanRunInto("dock_trailer", dir_.path());
  WriteReport(dir_.str(), Options());
  const std::string xy_t = ReadFile(dir_.path() / "fig_xy_time.svg");
  EXPECT_EQ(Count(xy_t, "<polyline"), 2);
  EXPECT_NE(xy_t.find(">s (path variable)</text>"), std::string::npos);
  EXPECT_EQ(xy_t.find(">t (s)</text>"), std::string::npos);
  EXPECT_EQ(Count(ReadFile(dir_.path() / "fig_xy.svg"), "<polyline"), 1);
  EXPECT_EQ(Count(ReadFile(dir_.path() / "fig_jackknife.svg"), "<polyline"), 1);
}

TEST_F(ReportTest, CalibrationFigurePlotsTheRatioAgainstTheSteeringAngle) {
  PlanRunInto("parallel_park", dir_.path());
  WriteCalibration(dir_.path());
  WriteReport(dir_.str(), Options());
  const std::string svg = ReadFile(dir_.path() / "fig_calibration.svg");
  EXPECT_EQ(Count(svg, "<polyline"), 1);
  EXPECT_NE(svg.find("(deg)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">S_l / S_r (ratio)</text>"), std::string::npos);
}

TEST_F(ReportTest, ReportHtmlIsSelfContainedWithNoExternalUrls) {
  PlanRunInto("dock_trailer", dir_.path());
  SynthesizeTracking(dir_.path());
  WriteReport(dir_.str(), Options());
  const std::string html = ReadFile(dir_.path() / "report.html");
  const std::regex external(R"((src|href)\s*=\s*["']?\s*(https?:)?//|url\(\s*["']?\s*(https?:)?//|@import)",
                            std::regex::icase);
  std::smatch m;
  EXPECT_FALSE(std::regex_search(html, m, external)) << "external reference: " << m.str(0);
  EXPECT_EQ(Count(html, "<script src"), 0);
  EXPECT_EQ(Count(html, "<link"), 0);
  // The charting library is inlined.
  EXPECT_NE(html.find("var uPlot="), std::string::npos);
  EXPECT_NE(html.find(".uplot"), std::string::npos);
  EXPECT_LT(html.size(), 2u << 20) << "report.html should stay small";
}

TEST_F(ReportTest, ReportHtmlEmbedsTheExactBodyPolygonsAndTheNumbers) {
  PlanRunInto("parallel_park", dir_.path());
  const int rows = SynthesizeTracking(dir_.path());
  WriteReport(dir_.str(), Options());
  const std::string html = ReadFile(dir_.path() / "report.html");
  const nlohmann::json d = EmbeddedData(html);
  ASSERT_EQ(d["frames"]["t"].size(), 2000u) << "the " << rows << " log rows are decimated to 2000 frames";
  EXPECT_DOUBLE_EQ(d["frames"]["t"][0].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(d["frames"]["t"][1999].get<double>(), 40.0);
  // Frame 0 is the true start: (-10, -15) heading 0 plus the synthesized
  // offset (x + 0, y + 0 at t = 0). Corners counter-clockwise from the front
  // right: the car reaches 26.5 + 12.5 ahead of its rear axle, 9 behind,
  // 18.5 / 2 to each side (scenarios/parallel_park.yaml).
  const auto& fr = d["frames"]["bodies"][0];
  ASSERT_EQ(fr.size(), 8u);
  const double expected[8] = {29.0, -24.25, 29.0, -5.75, -19.0, -5.75, -19.0, -24.25};
  for (int k = 0; k < 8; ++k) EXPECT_NEAR(fr[k].get<double>(), expected[k], 1e-3) << "corner coordinate " << k;
  EXPECT_EQ(d["obstacles"].size(), 2u);
  EXPECT_EQ(d["plots"]["t"].size(), 2000u);
  EXPECT_EQ(d["convergence"].size(), 1u);
  // The tables carry plan.json and summary.json.
  EXPECT_NE(html.find("<td>iterations</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>min_clearance</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>max_jackknife_error_deg</td>"), std::string::npos);
  EXPECT_NE(html.find("id=\"summary-table\""), std::string::npos);
}

TEST_F(ReportTest, ScriptSafeJsonCannotCloseTheScriptElement) {
  const std::string s = ScriptSafeJson(nlohmann::json{{"name", "</script><b>"}});
  EXPECT_EQ(s.find("</"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(s)["name"], "</script><b>");
}

// Each bad run directory throws Error naming the file, and writes nothing.
void ExpectRejected(const fs::path& dir, const std::string& must_mention) {
  try {
    WriteReport(dir.string(), Options());
    ADD_FAILURE() << "no Error for a run directory with a bad " << must_mention;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(must_mention), std::string::npos) << e.what();
  }
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name.rfind("fig_", 0) != 0 && name != "report.html" && e.path().extension() != ".tmp")
        << "written despite the error: " << name;
  }
}

TEST_F(ReportTest, MissingScenarioOrPlanIsRejectedAndNothingIsWritten) {
  PlanRunInto("parallel_park", dir_.path());
  fs::remove(dir_.path() / "scenario.yaml");
  ExpectRejected(dir_.path(), "scenario.yaml");
  PlanRunInto("parallel_park", dir_.path());
  fs::remove(dir_.path() / "plan.json");
  ExpectRejected(dir_.path(), "plan.json");
  EXPECT_THROW(WriteReport((dir_.path() / "nope").string(), Options()), Error);
}

TEST_F(ReportTest, MalformedFilesAreRejectedNamingTheFileAndField) {
  PlanRunInto("parallel_park", dir_.path());
  WriteFile(dir_.path() / "plan.json", "{\"status\": \"converged\", \"stages\": ");
  ExpectRejected(dir_.path(), "plan.json");
  PlanRunInto("parallel_park", dir_.path());
  WriteFile(dir_.path() / "plan.json", "{\"status\": \"converged\", \"stages\": [{\"name\": \"a\", \"residual_norm\": [\"x\"]}]}");
  ExpectRejected(dir_.path(), "residual_norm[0]");

  PlanRunInto("parallel_park", dir_.path());
  SynthesizeTracking(dir_.path(), 2.0);
  std::string log = ReadFile(dir_.path() / "log.csv");
  const size_t line3 = log.find('\n', log.find('\n') + 1) + 1;
  log.replace(line3, log.find(',', line3) - line3, "abc");
  WriteFile(dir_.path() / "log.csv", log);
  ExpectRejected(dir_.path(), "log.csv:3: t: 'abc'");

  // A path planned for another vehicle: a heading column too few.
  PlanRunInto("dock_trailer", dir_.path());
  fs::remove(dir_.path() / "log.csv");
  fs::remove(dir_.path() / "trajectory.csv");
  fs::remove(dir_.path() / "summary.json");
  std::string path = ReadFile(dir_.path() / "path.csv");
  WriteFile(dir_.path() / "path.csv", std::regex_replace(path, std::regex(",[^,\n]*(,[^,\n]*,[^,\n]*\n)"), "$1"));
  ExpectRejected(dir_.path(), "heading1");

  PlanRunInto("parallel_park", dir_.path());
  WriteFile(dir_.path() / "calibration.csv", "steer_deg,ratio\n1,2,3\n");
  ExpectRejected(dir_.path(), "calibration.csv:2");
}

TEST_F(ReportTest, MissingChartAssetsAreRejectedNamingTheFile) {
  PlanRunInto("parallel_park", dir_.path());
  ReportOptions o;
  o.assets_dir = (dir_.path() / "no_assets").string();
  try {
    WriteReport(dir_.str(), o);
    ADD_FAILURE() << "no Error without the charting library";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("uPlot.iife.min.js"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_.path() / "report.html"));
}

// plan.json is checked for its stages' names and arrays only; ReportData
// read a stage's status with json::value(key, std::string), which throws
// type_error for a number (found by tests/fuzz/report_fuzz.cpp): `report`
// ended as an internal error.
TEST(ReportHtml, AStageStatusThatIsNotAStringIsShownAsUnknown) {
  RunFiles f;
  f.dir = "run";
  f.plan_json = R"({"status": "converged", "stages": [{"name": "a", "status": 5}, {"name": "b", "status": "stalled"}]})";
  f.path_csv = "s,x,y,steer,heading0,u1,u2\n0,0,0,0,0,1,0\n1,2,0,0,0,1,0\n";
  const RunData run =
      ParseRun(io::LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/parallel_park.yaml"), f);
  const nlohmann::json data = ReportData(run, ReportOptions{});
  EXPECT_EQ(data["convergence"][0]["status"], "?");
  EXPECT_EQ(data["convergence"][1]["status"], "stalled");
  const std::string html = ReportHtml(run, ReportOptions{}, ChartAssets{"/* script */", "/* style */"});
  EXPECT_NE(html.find("</html>"), std::string::npos);
}

TEST(DefaultAssetsDir, FindsTheVendoredLibraryFromTheBuildTree) {
  const std::string dir = DefaultAssetsDir();
  EXPECT_TRUE(fs::exists(fs::path(dir) / "uPlot.iife.min.js")) << dir;
}

}  // namespace
}  // namespace cartrailer::report::report_test
