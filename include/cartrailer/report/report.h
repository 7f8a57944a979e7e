#pragma once
// `cartrailer report DIR`: the figures (SVG) and one self-contained
// interactive report.html for a run directory (../../docs/report.md).
#include <string>

namespace cartrailer::report {

struct ReportOptions {
  // Directory holding the vendored charting library (uPlot.iife.min.js and
  // uPlot.min.css, third_party/uplot/ in the source tree). Empty = look it up
  // with DefaultAssetsDir().
  std::string assets_dir;
  // Most animation frames embedded in report.html (>= 2); longer runs are
  // decimated evenly, keeping the first and last frame.
  int max_frames = 2000;
  // Most samples per time plot in report.html (>= 2), decimated the same way.
  int max_plot_points = 2000;
  // Playback length (s) at 1x of a plan-only run, whose abscissa is the path
  // variable s in [0, 1] and so has no time of its own. > 0.
  double plan_playback_seconds = 20.0;
  // Write the SVG figures (fig_*.svg) next to report.html.
  bool write_figures = true;
};

// The directory of the charting library: the compile definition
// CT_REPORT_ASSETS_DIR when it names a directory holding uPlot.iife.min.js,
// else the first of third_party/uplot/ and share/cartrailer/uplot/ found in
// the running executable's directory or one of its parents. Throws Error
// listing where it looked when none holds the files.
std::string DefaultAssetsDir();

// Writes DIR/fig_xy.svg, fig_xy_time.svg, fig_steer_heading.svg,
// fig_jackknife.svg (vehicles with trailers), fig_calibration.svg (runs with
// calibration.csv) and report.html into `run_dir`, all at once (temporary
// names, then renamed), after reading and checking everything. Throws Error,
// writing nothing, when run_dir lacks scenario.yaml, plan.json or path.csv,
// when a file is malformed, or when the options or assets are bad.
void WriteReport(const std::string& run_dir, const ReportOptions& options = {});

}  // namespace cartrailer::report
