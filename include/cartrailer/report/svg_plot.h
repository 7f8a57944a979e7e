#pragma once
// Hand-written SVG charts for the run figures (../../docs/report.md): axis
// ticks at nice numbers, line charts of one or more panels side by side, and
// a map drawn to scale (equal aspect ratio) for the x-y figures.
//
// Every data series becomes exactly one <polyline>; everything else (room,
// obstacles, bodies, legend swatches) is a <polygon>, <line>, <circle> or
// <text>, so tests can count series by counting polylines.
#include <Eigen/Dense>
#include <array>
#include <string>
#include <vector>

namespace cartrailer::report {

// Ticks of one axis.
struct AxisTicks {
  // Axis range: multiples of `step` with lo <= data min and hi >= data max.
  double lo = 0.0;
  double hi = 1.0;
  // 1, 2, 2.5 or 5 times a power of ten.
  double step = 0.2;
  // lo, lo + step, ..., hi (exact zero where the axis crosses it).
  std::vector<double> values;
  // Digits after the decimal point that label every tick exactly (0..15).
  int decimals = 1;
};

// Ticks covering [min, max] with at most `target` + 2 intervals and at least
// ceil(target / 2.5). A degenerate range (min == max) is widened around the
// value. Throws Error when min or max is not finite, min > max or target < 2.
AxisTicks NiceTicks(double min, double max, int target = 6);

// Same, with a given step (a nice number > 0), used to give both axes of a
// map the same spacing.
AxisTicks TicksWithStep(double min, double max, double step);

// `value` with `decimals` digits after the point, never "-0".
std::string FormatTick(double value, int decimals);

// Text safe inside an XML/HTML element or attribute.
std::string XmlEscape(const std::string& text);

// Indices of the points of the polyline (px, py) to keep so that no dropped
// point is farther than `tolerance` from the simplified line
// (Ramer-Douglas-Peucker, iterative). Always keeps the first and last point.
std::vector<int> SimplifyPolyline(const std::vector<double>& px, const std::vector<double>& py,
                                  double tolerance);

// One data series of a chart.
struct LineSeries {
  std::string label;       // legend text
  std::vector<double> x;   // abscissae, same length as y
  std::vector<double> y;   // ordinates (non-finite values break the line)
  std::string color = "#1f77b4";
  bool dashed = false;     // the paper's convention: dotted = desired
  double width = 1.6;      // stroke width in px
};

// One panel: axes, ticks, grid, legend and its series.
struct ChartPanel {
  std::string title;
  std::string x_label;  // with the unit, e.g. "t (s)"
  std::string y_label;  // with the unit, e.g. "steer (deg)"
  std::vector<LineSeries> series;
  // Horizontal reference lines (e.g. +-limits), drawn thin and grey.
  std::vector<double> guides;
  std::string guide_label;  // legend text of the guides; empty = no entry
};

// An SVG document with the panels side by side, each `panel_width` x
// `panel_height` px, and `caption` under them (may be empty). Throws Error
// when a panel has no series or a series' x and y differ in length.
std::string ChartSvg(const std::vector<ChartPanel>& panels, const std::string& caption,
                     int panel_width = 560, int panel_height = 400);

// A filled or outlined polygon of a map.
struct MapPolygon {
  std::vector<Eigen::Vector2d> vertices;  // world coordinates
  std::string css_class;                  // "room", "obstacle", "body", ...
  std::string stroke = "#000";
  std::string fill = "none";
  double fill_opacity = 1.0;
  double width = 1.2;
  std::string title;  // tooltip, may be empty
};

// A point marker of a map.
struct MapMarker {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  std::string shape = "circle";  // "circle" (the paper's "o") or "cross" ("x")
  std::string color = "#000";
  double size = 5.0;  // px
  std::string label;  // legend text (markers with the same label share one entry)
};

// An x-y map: equal aspect ratio (one scale for both axes), axes spanning
// the drawing plus a 4 % margin, ticks at nice multiples inside each axis.
struct MapFigure {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<MapPolygon> polygons;  // drawn first, in order
  std::vector<LineSeries> paths;     // one polyline each, over the polygons
  std::vector<MapMarker> markers;    // on top
  // Extra legend entries for polygon kinds: (label, stroke, fill).
  std::vector<std::array<std::string, 3>> polygon_legend;
  std::string caption;
};

// The map as an SVG document whose plot area fits in max_width x max_height
// px. Throws Error when there is nothing to draw.
std::string MapSvg(const MapFigure& figure, int max_width = 900, int max_height = 620);

}  // namespace cartrailer::report
