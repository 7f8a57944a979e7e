#pragma once
// report.html: one self-contained page (no network: the charting library,
// the styles and the data are inlined) with the animated maneuver drawn to
// scale, the time plots, the planner's convergence and the summary numbers.
// The page's hooks (?autoplay=1&speed=max, the #done and #errors markers)
// are described in ../../docs/report.md.
#include <nlohmann/json.hpp>
#include <string>

#include "cartrailer/report/report.h"
#include "cartrailer/report/run_data.h"

namespace cartrailer::report {

// The text of the charting library, inlined into the page.
struct ChartAssets {
  std::string script;  // uPlot.iife.min.js
  std::string style;   // uPlot.min.css
};

// Reads uPlot.iife.min.js and uPlot.min.css from `dir`. Throws Error naming
// the missing file and how to provide it.
ChartAssets LoadChartAssets(const std::string& dir);

// The data the page draws: bodies per frame (exact, from Vehicle), the room,
// obstacles and paths, the time plots, the convergence per stage. Lengths in
// the scenario's unit, angles in degrees, rounded to a resolution far below
// what a screen shows, to keep the page small.
nlohmann::json ReportData(const RunData& run, const ReportOptions& options);

// The whole page.
std::string ReportHtml(const RunData& run, const ReportOptions& options, const ChartAssets& assets);

// `json.dump()` made safe inside a <script> element ("</" becomes "<\/").
std::string ScriptSafeJson(const nlohmann::json& json);

}  // namespace cartrailer::report
