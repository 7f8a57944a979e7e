// The SVG chart primitives: nice axis ticks, polyline simplification, charts.
#include "cartrailer/report/svg_plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <regex>

#include "cartrailer/model/error.h"

namespace cartrailer::report::svg_plot_test {
namespace {

int Count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (size_t p = text.find(needle); p != std::string::npos; p = text.find(needle, p + needle.size())) ++n;
  return n;
}

// The mantissa of a step: step / 10^floor(log10(step)), in [1, 10).
double Mantissa(double step) { return step / std::pow(10.0, std::floor(std::log10(step) + 1e-12)); }

TEST(NiceTicks, CoverTheDataWithEvenlySpacedNiceNumbers) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> exponent(-4.0, 5.0), unit(-1.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const double scale = std::pow(10.0, exponent(rng));
    double a = unit(rng) * scale, b = unit(rng) * scale;
    if (a > b) std::swap(a, b);
    const AxisTicks t = NiceTicks(a, b, 6);
    SCOPED_TRACE("range [" + std::to_string(a) + ", " + std::to_string(b) + "]");
    EXPECT_LE(t.lo, a);
    EXPECT_GE(t.hi, b);
    const double m = Mantissa(t.step);
    EXPECT_TRUE(std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 2.5) < 1e-9 ||
                std::abs(m - 5) < 1e-9)
        << "step " << t.step;
    const int intervals = static_cast<int>(t.values.size()) - 1;
    EXPECT_GE(intervals, 3);
    EXPECT_LE(intervals, 8);
    ASSERT_GE(t.values.size(), 2u);
    EXPECT_DOUBLE_EQ(t.values.front(), t.lo);
    EXPECT_NEAR(t.values.back(), t.hi, 1e-9 * t.step);
    for (size_t i = 1; i < t.values.size(); ++i) EXPECT_NEAR(t.values[i] - t.values[i - 1], t.step, 1e-9 * t.step);
    // lo and hi are the tightest multiples of the step.
    EXPECT_GT(t.lo + t.step, a);
    EXPECT_LT(t.hi - t.step, b);
    // The labels at `decimals` digits are exact: no two ticks print alike.
    for (size_t i = 1; i < t.values.size(); ++i)
      EXPECT_NE(FormatTick(t.values[i], t.decimals), FormatTick(t.values[i - 1], t.decimals));
  }
}

TEST(NiceTicks, GiveTheExpectedTicksForKnownRanges) {
  AxisTicks t = NiceTicks(0.0, 10.0, 6);
  EXPECT_DOUBLE_EQ(t.step, 2.0);
  EXPECT_DOUBLE_EQ(t.lo, 0.0);
  EXPECT_DOUBLE_EQ(t.hi, 10.0);
  EXPECT_EQ(t.decimals, 0);
  t = NiceTicks(-12.0, 12.0, 6);  // the steering limits in degrees
  EXPECT_DOUBLE_EQ(t.step, 5.0);
  EXPECT_DOUBLE_EQ(t.lo, -15.0);
  EXPECT_DOUBLE_EQ(t.hi, 15.0);
  t = NiceTicks(0.013, 0.0871, 6);
  EXPECT_DOUBLE_EQ(t.step, 0.02);
  EXPECT_EQ(t.decimals, 2);
  EXPECT_EQ(FormatTick(t.values[1], t.decimals), "0.02");
  t = NiceTicks(-130.0, 125.0, 8);  // the double-trailer room
  EXPECT_DOUBLE_EQ(t.step, 50.0);
  EXPECT_DOUBLE_EQ(t.lo, -150.0);
  EXPECT_DOUBLE_EQ(t.hi, 150.0);
}

TEST(NiceTicks, WidenADegenerateRangeAroundTheValue) {
  for (double v : {0.0, 5.0, -3.2e-4, 1e6}) {
    const AxisTicks t = NiceTicks(v, v, 6);
    EXPECT_LT(t.lo, v);
    EXPECT_GT(t.hi, v);
    EXPECT_GE(t.values.size(), 3u);
  }
}

TEST(NiceTicks, RejectNonFiniteOrReversedRanges) {
  EXPECT_THROW(NiceTicks(0.0, NAN, 6), Error);
  EXPECT_THROW(NiceTicks(-INFINITY, 1.0, 6), Error);
  EXPECT_THROW(NiceTicks(2.0, 1.0, 6), Error);
  EXPECT_THROW(TicksWithStep(0.0, 1.0, 0.0), Error);
}

TEST(FormatTick, NeverPrintsNegativeZero) {
  EXPECT_EQ(FormatTick(-0.0, 0), "0");
  EXPECT_EQ(FormatTick(-1e-12, 2), "0.00");
  EXPECT_EQ(FormatTick(-2.5, 1), "-2.5");
}

// Distance from p to the segment ab.
double SegmentDistance(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(px - ax - t * dx, py - ay - t * dy);
}

TEST(SimplifyPolyline, KeepsEveryDroppedPointWithinTheTolerance) {
  std::mt19937 rng(11);
  std::normal_distribution<double> step(0.0, 1.0);
  std::vector<double> x{0}, y{0};
  for (int i = 1; i < 3000; ++i) x.push_back(x.back() + std::abs(step(rng))), y.push_back(y.back() + step(rng));
  const double tol = 0.5;
  const std::vector<int> keep = SimplifyPolyline(x, y, tol);
  ASSERT_GE(keep.size(), 2u);
  EXPECT_EQ(keep.front(), 0);
  EXPECT_EQ(keep.back(), 2999);
  EXPECT_LT(keep.size(), x.size());
  for (size_t k = 1; k < keep.size(); ++k) {
    for (int i = keep[k - 1] + 1; i < keep[k]; ++i)
      EXPECT_LE(SegmentDistance(x[i], y[i], x[keep[k - 1]], y[keep[k - 1]], x[keep[k]], y[keep[k]]), tol + 1e-12);
  }
  // A straight line needs only its ends.
  std::vector<double> lx, ly;
  for (int i = 0; i < 100; ++i) lx.push_back(i), ly.push_back(2.0 * i);
  EXPECT_EQ(SimplifyPolyline(lx, ly, 0.01).size(), 2u);
}

TEST(ChartSvg, HasOnePolylinePerSeriesAxisLabelsAndALegend) {
  ChartPanel a;
  a.title = "Steering angle";
  a.x_label = "t (s)";
  a.y_label = "steer (deg)";
  std::vector<double> t, v;
  for (int i = 0; i <= 100; ++i) t.push_back(0.1 * i), v.push_back(10 * std::sin(0.1 * i));
  a.series.push_back({"steer desired", t, v, "#2ca02c", true});
  a.series.push_back({"steer actual", t, v, "#2ca02c", false});
  a.guides = {-12, 12};
  a.guide_label = "limit";
  ChartPanel b = a;
  b.y_label = "heading (deg)";
  b.series.pop_back();
  const std::string svg = ChartSvg({a, b}, "solid = actual, dotted = desired");
  EXPECT_EQ(Count(svg, "<polyline"), 3);
  EXPECT_EQ(Count(svg, "stroke-dasharray=\"2.5 3\""), 2 + 2);  // 2 dashed series + their 2 legend swatches
  EXPECT_NE(svg.find(">t (s)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">steer (deg)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">heading (deg)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">steer desired</text>"), std::string::npos);
  EXPECT_NE(svg.find(">limit</text>"), std::string::npos);
  // The ticks include the limits: -15 .. 15 in steps of 5.
  EXPECT_NE(svg.find(">-15</text>"), std::string::npos);
  EXPECT_NE(svg.find(">15</text>"), std::string::npos);
  EXPECT_EQ(svg.rfind("</svg>"), svg.size() - 7);
}

TEST(ChartSvg, RejectsSeriesOfMismatchedLength) {
  ChartPanel a;
  a.series.push_back({"bad", {0, 1, 2}, {0, 1}, "#000", false});
  EXPECT_THROW(ChartSvg({a}, ""), Error);
  EXPECT_THROW(ChartSvg({ChartPanel{}}, ""), Error);
}

TEST(XmlEscape, EscapesMarkup) { EXPECT_EQ(XmlEscape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;"); }

}  // namespace
}  // namespace cartrailer::report::svg_plot_test
