// Fuzz harness: the files of a run directory as `cartrailer report DIR`
// reads them, and everything the report makes of them: report::ParseRun
// (what LoadRun does after reading the files), the SVG figures and
// report.html, in memory (report::WriteReport without the files).
//
// Input: the first byte picks the run's scenario.yaml among the paper's
// experiments (scenarios/: no trailer, one, two); the rest is split at NUL
// bytes into plan.json, path.csv, trajectory.csv, log.csv, summary.json and
// calibration.csv, in that order; a missing or empty optional file is
// absent. Bad input must end in cartrailer::Error; any other exception, a
// crash or a sanitizer report is a finding (docs/fuzzing.md).
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fuzz_check.h"
#include "cartrailer/io/scenario.h"
#include "cartrailer/model/error.h"
#include "cartrailer/report/figures.h"
#include "cartrailer/report/html_report.h"
#include "cartrailer/report/run_data.h"

namespace ct = cartrailer;

namespace {

const std::vector<ct::io::Scenario>& Scenarios() {
  static const std::vector<ct::io::Scenario> scenarios = [] {
    std::vector<ct::io::Scenario> s;
    for (const char* name : {"parallel_park", "dock_trailer", "double_trailer_park"}) {
      s.push_back(ct::io::LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/" + name + ".yaml"));
    }
    return s;
  }();
  return scenarios;
}

// The NUL-separated pieces of `text`.
std::vector<std::string> Split(const std::string& text) {
  std::vector<std::string> pieces;
  std::size_t start = 0;
  while (true) {
    const std::size_t nul = text.find('\0', start);
    pieces.push_back(text.substr(start, nul == std::string::npos ? std::string::npos : nul - start));
    if (nul == std::string::npos) return pieces;
    start = nul + 1;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::vector<ct::io::Scenario>& scenarios = Scenarios();
  const ct::io::Scenario& scenario = scenarios[data[0] % scenarios.size()];
  const std::vector<std::string> pieces = Split(std::string(reinterpret_cast<const char*>(data + 1), size - 1));
  const auto piece = [&](std::size_t i) -> std::optional<std::string> {
    if (i < pieces.size() && !pieces[i].empty()) return pieces[i];
    return std::nullopt;
  };
  ct::report::RunFiles files;
  files.dir = "run";
  files.plan_json = piece(0).value_or("");
  files.path_csv = piece(1).value_or("");
  files.trajectory_csv = piece(2);
  files.log_csv = piece(3);
  files.summary_json = piece(4);
  files.calibration_csv = piece(5);
  try {
    const ct::report::RunData run = ct::report::ParseRun(scenario, files);
    const auto figures = ct::report::RunFigures(run);
    ct::fuzz::Check(!figures.empty(), "RunFigures made no figure");
    ct::report::ReportOptions options;
    // The real uPlot is ~50 KB of text copied into every page: a stand-in
    // keeps the harness fast and the page is built the same way.
    const ct::report::ChartAssets assets{"/* uPlot */", "/* uPlot css */"};
    const std::string html = ct::report::ReportHtml(run, options, assets);
    ct::fuzz::Check(html.find("</html>") != std::string::npos, "ReportHtml made no whole page");
  } catch (const ct::Error&) {
    // Bad input, refused as documented.
  }
  return 0;
}
