#include "cartrailer/report/report.h"

#include <filesystem>
#include <system_error>
#include <vector>

#include "cartrailer/io/plan_io.h"
#include "cartrailer/model/error.h"
#include "cartrailer/report/figures.h"
#include "cartrailer/report/html_report.h"
#include "cartrailer/report/run_data.h"

namespace cartrailer::report {

namespace fs = std::filesystem;

namespace {

bool HoldsAssets(const fs::path& dir) {
  std::error_code ec;
  return fs::exists(dir / "uPlot.iife.min.js", ec) && fs::exists(dir / "uPlot.min.css", ec);
}

}  // namespace

std::string DefaultAssetsDir() {
  std::vector<std::string> tried;
#ifdef CT_REPORT_ASSETS_DIR
  if (HoldsAssets(CT_REPORT_ASSETS_DIR)) return CT_REPORT_ASSETS_DIR;
  tried.push_back(CT_REPORT_ASSETS_DIR);
#endif
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    fs::path dir = exe.parent_path();
    for (int up = 0; up < 6 && !dir.empty(); ++up) {
      for (const fs::path& candidate : {dir / "third_party" / "uplot", dir / "share" / "cartrailer" / "uplot"}) {
        if (HoldsAssets(candidate)) return candidate.string();
        tried.push_back(candidate.string());
      }
      if (dir == dir.parent_path()) break;
      dir = dir.parent_path();
    }
  }
  std::string where;
  for (const std::string& t : tried) where += "\n  " + t;
  throw Error("report: cannot find the vendored uPlot (uPlot.iife.min.js, uPlot.min.css); looked in:" + where +
              "\npass the directory explicitly (ReportOptions::assets_dir, e.g. <source>/third_party/uplot)");
}

void WriteReport(const std::string& run_dir, const ReportOptions& options) {
  // Read and check everything first, so a bad input writes nothing.
  const std::string assets_dir = options.assets_dir.empty() ? DefaultAssetsDir() : options.assets_dir;
  const ChartAssets assets = LoadChartAssets(assets_dir);
  const RunData run = LoadRun(run_dir);
  io::OutputSet out;
  if (options.write_figures) {
    for (auto& [name, svg] : RunFigures(run)) out.Add(name, std::move(svg));
  }
  out.Add("report.html", ReportHtml(run, options, assets));
  out.Commit(run_dir);
}

}  // namespace cartrailer::report
