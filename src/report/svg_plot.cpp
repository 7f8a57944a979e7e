#include "cartrailer/report/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "cartrailer/model/error.h"

namespace cartrailer::report {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Digits after the point needed to write every multiple of `step` exactly.
int DecimalsFor(double step) {
  for (int d = 0; d <= 15; ++d) {
    const double scaled = step * std::pow(10.0, d);
    if (std::round(scaled) >= 1.0 && std::abs(scaled - std::round(scaled)) < 1e-6 * scaled) return d;
  }
  return 15;
}

std::string Px(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

const char* kStyle =
    "<style>\n"
    "  text { font-family: 'DejaVu Sans', Arial, Helvetica, sans-serif; fill: #222; }\n"
    "  .title { font-size: 15px; font-weight: bold; }\n"
    "  .label { font-size: 13px; }\n"
    "  .tick { font-size: 11px; fill: #333; }\n"
    "  .legend { font-size: 12px; }\n"
    "  .caption { font-size: 12px; font-style: italic; fill: #444; }\n"
    "  .grid { stroke: #e3e3e3; stroke-width: 1; }\n"
    "  .frame { fill: none; stroke: #333; stroke-width: 1; }\n"
    "  .guide { stroke: #888; stroke-width: 1; stroke-dasharray: 8 3 2 3; }\n"
    "</style>\n";

std::string SvgOpen(double width, double height) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << Px(width) << "\" height=\""
    << Px(height) << "\" viewBox=\"0 0 " << Px(width) << " " << Px(height) << "\">\n"
    << kStyle << "<rect x=\"0\" y=\"0\" width=\"" << Px(width) << "\" height=\"" << Px(height)
    << "\" fill=\"#fff\"/>\n";
  return o.str();
}

std::string DashAttr(bool dashed) {
  return dashed ? " stroke-dasharray=\"2.5 3\" stroke-linecap=\"round\"" : "";
}

// A linear map from data to pixels.
struct Axis {
  double lo, hi, p0, p1;  // data lo -> pixel p0, data hi -> pixel p1
  double operator()(double v) const { return p0 + (v - lo) / (hi - lo) * (p1 - p0); }
};

// One polyline for the series; points outside finite values are skipped
// (a series is one element, so tests can count them).
std::string Polyline(const LineSeries& s, const Axis& ax, const Axis& ay) {
  std::vector<double> px, py;
  px.reserve(s.x.size());
  py.reserve(s.y.size());
  for (size_t i = 0; i < s.x.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
    px.push_back(ax(s.x[i]));
    py.push_back(ay(s.y[i]));
  }
  std::ostringstream o;
  o << "<polyline class=\"series\" data-label=\"" << XmlEscape(s.label) << "\" fill=\"none\" stroke=\""
    << s.color << "\" stroke-width=\"" << s.width << "\" stroke-linejoin=\"round\""
    << DashAttr(s.dashed) << " points=\"";
  const std::vector<int> keep = SimplifyPolyline(px, py, 0.25);
  for (size_t k = 0; k < keep.size(); ++k) {
    if (k) o << ' ';
    o << Px(px[keep[k]]) << ',' << Px(py[keep[k]]);
  }
  o << "\"/>\n";
  return o.str();
}

struct LegendEntry {
  std::string label;
  std::string color;
  std::string kind;  // "line", "dashed", "guide", "circle", "cross", "box"
  std::string fill;
};

double LegendEntryWidth(const LegendEntry& e) { return 34.0 + 6.6 * e.label.size() + 14.0; }

// Rows of legend entries that fit in `width`.
std::vector<std::vector<LegendEntry>> LegendRows(const std::vector<LegendEntry>& entries,
                                                 double width) {
  std::vector<std::vector<LegendEntry>> rows(1);
  double used = 0.0;
  for (const LegendEntry& e : entries) {
    const double w = LegendEntryWidth(e);
    if (used + w > width && !rows.back().empty()) {
      rows.emplace_back();
      used = 0.0;
    }
    rows.back().push_back(e);
    used += w;
  }
  return rows;
}

std::string LegendSvg(const std::vector<std::vector<LegendEntry>>& rows, double x0, double y0) {
  std::ostringstream o;
  o << "<g class=\"legend\">\n";
  for (size_t r = 0; r < rows.size(); ++r) {
    double x = x0;
    const double y = y0 + 18.0 * r;
    for (const LegendEntry& e : rows[r]) {
      if (e.kind == "line" || e.kind == "dashed") {
        o << "<line x1=\"" << Px(x) << "\" y1=\"" << Px(y) << "\" x2=\"" << Px(x + 28) << "\" y2=\""
          << Px(y) << "\" stroke=\"" << e.color << "\" stroke-width=\"2\""
          << DashAttr(e.kind == "dashed") << "/>";
      } else if (e.kind == "guide") {
        o << "<line class=\"guide\" x1=\"" << Px(x) << "\" y1=\"" << Px(y) << "\" x2=\""
          << Px(x + 28) << "\" y2=\"" << Px(y) << "\"/>";
      } else if (e.kind == "circle") {
        o << "<circle cx=\"" << Px(x + 14) << "\" cy=\"" << Px(y) << "\" r=\"5\" fill=\"none\" stroke=\""
          << e.color << "\" stroke-width=\"1.8\"/>";
      } else if (e.kind == "cross") {
        o << "<path d=\"M" << Px(x + 9) << "," << Px(y - 5) << "L" << Px(x + 19) << "," << Px(y + 5)
          << "M" << Px(x + 9) << "," << Px(y + 5) << "L" << Px(x + 19) << "," << Px(y - 5)
          << "\" stroke=\"" << e.color << "\" stroke-width=\"1.8\"/>";
      } else {  // box
        o << "<rect x=\"" << Px(x + 4) << "\" y=\"" << Px(y - 6) << "\" width=\"20\" height=\"12\" fill=\""
          << e.fill << "\" fill-opacity=\"0.5\" stroke=\"" << e.color << "\"/>";
      }
      o << "<text class=\"legend\" x=\"" << Px(x + 34) << "\" y=\"" << Px(y + 4) << "\">"
        << XmlEscape(e.label) << "</text>\n";
      x += LegendEntryWidth(e);
    }
  }
  o << "</g>\n";
  return o.str();
}

void DataRange(const std::vector<double>& v, double* lo, double* hi) {
  for (double d : v) {
    if (!std::isfinite(d)) continue;
    *lo = std::min(*lo, d);
    *hi = std::max(*hi, d);
  }
}

std::string TickLabelsX(const AxisTicks& t, const Axis& ax, double y_base, double y_top) {
  std::ostringstream o;
  for (double v : t.values) {
    const double p = ax(v);
    o << "<line class=\"grid\" x1=\"" << Px(p) << "\" y1=\"" << Px(y_top) << "\" x2=\"" << Px(p)
      << "\" y2=\"" << Px(y_base) << "\"/>"
      << "<line x1=\"" << Px(p) << "\" y1=\"" << Px(y_base) << "\" x2=\"" << Px(p) << "\" y2=\""
      << Px(y_base + 5) << "\" stroke=\"#333\"/>"
      << "<text class=\"tick\" x=\"" << Px(p) << "\" y=\"" << Px(y_base + 18)
      << "\" text-anchor=\"middle\">" << FormatTick(v, t.decimals) << "</text>\n";
  }
  return o.str();
}

std::string TickLabelsY(const AxisTicks& t, const Axis& ay, double x_base, double x_right) {
  std::ostringstream o;
  for (double v : t.values) {
    const double p = ay(v);
    o << "<line class=\"grid\" x1=\"" << Px(x_base) << "\" y1=\"" << Px(p) << "\" x2=\""
      << Px(x_right) << "\" y2=\"" << Px(p) << "\"/>"
      << "<line x1=\"" << Px(x_base - 5) << "\" y1=\"" << Px(p) << "\" x2=\"" << Px(x_base)
      << "\" y2=\"" << Px(p) << "\" stroke=\"#333\"/>"
      << "<text class=\"tick\" x=\"" << Px(x_base - 8) << "\" y=\"" << Px(p + 4)
      << "\" text-anchor=\"end\">" << FormatTick(v, t.decimals) << "</text>\n";
  }
  return o.str();
}

std::string AxisLabels(const std::string& x_label, const std::string& y_label, double cx,
                       double x_label_y, double cy, double y_label_x) {
  std::ostringstream o;
  o << "<text class=\"label axis-label\" x=\"" << Px(cx) << "\" y=\"" << Px(x_label_y)
    << "\" text-anchor=\"middle\">" << XmlEscape(x_label) << "</text>\n"
    << "<text class=\"label axis-label\" transform=\"translate(" << Px(y_label_x) << "," << Px(cy)
    << ") rotate(-90)\" text-anchor=\"middle\">" << XmlEscape(y_label) << "</text>\n";
  return o.str();
}

}  // namespace

AxisTicks TicksWithStep(double min, double max, double step) {
  Require(std::isfinite(min) && std::isfinite(max) && min <= max,
          "axis ticks: the data range [" + std::to_string(min) + ", " + std::to_string(max) +
              "] must be finite with min <= max; drop non-finite samples first");
  Require(std::isfinite(step) && step > 0.0,
          "axis ticks: the step " + std::to_string(step) + " must be finite and > 0");
  AxisTicks t;
  t.step = step;
  t.lo = std::floor(min / step + 1e-9) * step;
  t.hi = std::ceil(max / step - 1e-9) * step;
  if (t.hi <= t.lo) t.hi = t.lo + step;
  const int n = static_cast<int>(std::lround((t.hi - t.lo) / step));
  for (int i = 0; i <= n; ++i) {
    double v = t.lo + i * step;
    if (std::abs(v) < 1e-9 * step) v = 0.0;
    t.values.push_back(v);
  }
  t.decimals = DecimalsFor(step);
  return t;
}

AxisTicks NiceTicks(double min, double max, int target) {
  Require(std::isfinite(min) && std::isfinite(max) && min <= max,
          "axis ticks: the data range [" + std::to_string(min) + ", " + std::to_string(max) +
              "] must be finite with min <= max; drop non-finite samples first");
  Require(target >= 2, "axis ticks: target " + std::to_string(target) + " must be >= 2");
  double span = max - min;
  if (span <= 1e-12 * std::max(1.0, std::max(std::abs(min), std::abs(max)))) {
    const double pad = min == 0.0 ? 1.0 : 0.1 * std::abs(min);
    min -= pad;
    max += pad;
    span = max - min;
  }
  const double mag = std::pow(10.0, std::floor(std::log10(span / target)));
  double step = 10.0 * mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (span / (m * mag) <= target) {
      step = m * mag;
      break;
    }
  }
  return TicksWithStep(min, max, step);
}

std::string FormatTick(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", std::clamp(decimals, 0, 15), value);
  std::string s = buf;
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);
  return s;
}

std::string XmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::vector<int> SimplifyPolyline(const std::vector<double>& px, const std::vector<double>& py,
                                  double tolerance) {
  const int n = static_cast<int>(px.size());
  if (n <= 2) {
    std::vector<int> all(n);
    for (int i = 0; i < n; ++i) all[i] = i;
    return all;
  }
  std::vector<char> keep(n, 0);
  keep[0] = keep[n - 1] = 1;
  std::vector<std::pair<int, int>> stack{{0, n - 1}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    if (b - a < 2) continue;
    const double dx = px[b] - px[a], dy = py[b] - py[a];
    const double len2 = dx * dx + dy * dy;
    double worst = -1.0;
    int worst_i = -1;
    for (int i = a + 1; i < b; ++i) {
      double d;
      if (len2 == 0.0) {
        d = std::hypot(px[i] - px[a], py[i] - py[a]);
      } else {
        const double t = std::clamp(((px[i] - px[a]) * dx + (py[i] - py[a]) * dy) / len2, 0.0, 1.0);
        d = std::hypot(px[i] - (px[a] + t * dx), py[i] - (py[a] + t * dy));
      }
      if (d > worst) {
        worst = d;
        worst_i = i;
      }
    }
    if (worst > tolerance) {
      keep[worst_i] = 1;
      stack.emplace_back(a, worst_i);
      stack.emplace_back(worst_i, b);
    }
  }
  std::vector<int> out;
  for (int i = 0; i < n; ++i)
    if (keep[i]) out.push_back(i);
  return out;
}

std::string ChartSvg(const std::vector<ChartPanel>& panels, const std::string& caption,
                     int panel_width, int panel_height) {
  Require(!panels.empty(), "chart: no panels to draw");
  const double left = 72, right = 22, bottom = 52;
  const double caption_h = caption.empty() ? 0.0 : 26.0;
  // Legend rows per panel; every panel gets the same top margin.
  std::vector<std::vector<std::vector<LegendEntry>>> legends;
  size_t max_rows = 1;
  for (const ChartPanel& p : panels) {
    Require(!p.series.empty(), "chart '" + p.title + "': no series to draw");
    std::vector<LegendEntry> entries;
    for (const LineSeries& s : p.series) {
      Require(s.x.size() == s.y.size(), "chart '" + p.title + "': series '" + s.label + "' has " +
                                            std::to_string(s.x.size()) + " x but " +
                                            std::to_string(s.y.size()) + " y values");
      entries.push_back({s.label, s.color, s.dashed ? "dashed" : "line", ""});
    }
    if (!p.guides.empty() && !p.guide_label.empty()) entries.push_back({p.guide_label, "#888", "guide", ""});
    legends.push_back(LegendRows(entries, panel_width - left - right));
    max_rows = std::max(max_rows, legends.back().size());
  }
  const double top = 34 + 18.0 * max_rows + 8;
  const double width = panel_width * static_cast<double>(panels.size());
  const double height = panel_height + caption_h;
  std::ostringstream o;
  o << SvgOpen(width, height);
  for (size_t k = 0; k < panels.size(); ++k) {
    const ChartPanel& p = panels[k];
    const double ox = panel_width * static_cast<double>(k);
    double xlo = kInf, xhi = -kInf, ylo = kInf, yhi = -kInf;
    for (const LineSeries& s : p.series) {
      DataRange(s.x, &xlo, &xhi);
      DataRange(s.y, &ylo, &yhi);
    }
    DataRange(p.guides, &ylo, &yhi);
    if (!(xlo <= xhi)) xlo = 0.0, xhi = 1.0;
    if (!(ylo <= yhi)) ylo = 0.0, yhi = 1.0;
    // The abscissa (time or s) starts where the data starts: ticks inside.
    const AxisTicks tx = NiceTicks(xlo, xhi, 7);
    // A little headroom so that data or limits at a tick do not hide in the frame.
    const double ypad = 0.02 * (yhi - ylo);
    const AxisTicks ty = NiceTicks(ylo - ypad, yhi + ypad, 6);
    const double x0 = ox + left, x1 = ox + panel_width - right;
    const double y0 = panel_height - bottom, y1 = top;
    const Axis ax{tx.lo, tx.hi, x0, x1};
    const Axis ay{ty.lo, ty.hi, y0, y1};
    o << "<g class=\"panel\">\n";
    o << "<text class=\"title\" x=\"" << Px((x0 + x1) / 2) << "\" y=\"22\" text-anchor=\"middle\">"
      << XmlEscape(p.title) << "</text>\n";
    o << TickLabelsX(tx, ax, y0, y1) << TickLabelsY(ty, ay, x0, x1);
    if (ty.lo < 0.0 && ty.hi > 0.0)
      o << "<line x1=\"" << Px(x0) << "\" y1=\"" << Px(ay(0)) << "\" x2=\"" << Px(x1) << "\" y2=\""
        << Px(ay(0)) << "\" stroke=\"#bbb\"/>\n";
    for (double g : p.guides)
      o << "<line class=\"guide\" x1=\"" << Px(x0) << "\" y1=\"" << Px(ay(g)) << "\" x2=\"" << Px(x1)
        << "\" y2=\"" << Px(ay(g)) << "\"/>\n";
    for (const LineSeries& s : p.series) o << Polyline(s, ax, ay);
    o << "<rect class=\"frame\" x=\"" << Px(x0) << "\" y=\"" << Px(y1) << "\" width=\"" << Px(x1 - x0)
      << "\" height=\"" << Px(y0 - y1) << "\"/>\n";
    o << AxisLabels(p.x_label, p.y_label, (x0 + x1) / 2, y0 + 40, (y0 + y1) / 2, ox + 18);
    o << LegendSvg(legends[k], x0, 40);
    o << "</g>\n";
  }
  if (!caption.empty())
    o << "<text class=\"caption\" x=\"" << Px(width / 2) << "\" y=\"" << Px(panel_height + 14)
      << "\" text-anchor=\"middle\">" << XmlEscape(caption) << "</text>\n";
  o << "</svg>\n";
  return o.str();
}

std::string MapSvg(const MapFigure& f, int max_width, int max_height) {
  double xlo = kInf, xhi = -kInf, ylo = kInf, yhi = -kInf;
  auto grow = [&](const Eigen::Vector2d& v) {
    if (!v.allFinite()) return;
    xlo = std::min(xlo, v.x()), xhi = std::max(xhi, v.x());
    ylo = std::min(ylo, v.y()), yhi = std::max(yhi, v.y());
  };
  for (const MapPolygon& p : f.polygons)
    for (const Eigen::Vector2d& v : p.vertices) grow(v);
  for (const LineSeries& s : f.paths)
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) grow({s.x[i], s.y[i]});
  for (const MapMarker& m : f.markers) grow(m.position);
  Require(xlo <= xhi, "x-y figure '" + f.title + "': nothing to draw");
  // A small margin so outlines on the bounds are not cut by the frame.
  const double pad = 0.04 * std::max({xhi - xlo, yhi - ylo, 1e-9});
  xlo -= pad, xhi += pad, ylo -= pad, yhi += pad;
  // The axes span the drawing (a map has no reason to end at a tick); the
  // scale is the same on both; each axis gets ticks at nice multiples inside
  // it, about one per 70 px.
  const double scale = std::min(max_width / (xhi - xlo), max_height / (yhi - ylo));
  const double plot_w = scale * (xhi - xlo), plot_h = scale * (yhi - ylo);
  auto inside = [](double lo, double hi, double pixels) {
    const int target = std::clamp(static_cast<int>(pixels / 70.0), 4, 10);
    AxisTicks t = TicksWithStep(lo, hi, NiceTicks(lo, hi, target).step);
    t.values.erase(std::remove_if(t.values.begin(), t.values.end(),
                                  [&](double v) { return v < lo - 1e-9 * t.step || v > hi + 1e-9 * t.step; }),
                   t.values.end());
    t.lo = lo;
    t.hi = hi;
    return t;
  };
  const AxisTicks tx = inside(xlo, xhi, plot_w), ty = inside(ylo, yhi, plot_h);

  std::vector<LegendEntry> entries;
  for (const LineSeries& s : f.paths) entries.push_back({s.label, s.color, s.dashed ? "dashed" : "line", ""});
  for (const auto& pl : f.polygon_legend) entries.push_back({pl[0], pl[1], "box", pl[2]});
  for (const MapMarker& m : f.markers) {
    if (m.label.empty()) continue;
    const bool seen = std::any_of(entries.begin(), entries.end(),
                                  [&](const LegendEntry& e) { return e.label == m.label; });
    if (!seen) entries.push_back({m.label, m.color, m.shape == "cross" ? "cross" : "circle", ""});
  }
  const double left = 72, right = 24, bottom = 52;
  const double width = std::max(left + plot_w + right, 460.0);
  const auto rows = LegendRows(entries, width - left - right);
  const double top = 34 + 18.0 * rows.size() + 8;
  const double caption_h = f.caption.empty() ? 0.0 : 24.0;
  const double height = top + plot_h + bottom + caption_h;
  const double x0 = left, x1 = left + plot_w, y1 = top, y0 = top + plot_h;
  const Axis ax{tx.lo, tx.hi, x0, x1};
  const Axis ay{ty.lo, ty.hi, y0, y1};

  std::ostringstream o;
  o << SvgOpen(width, height);
  o << "<text class=\"title\" x=\"" << Px(width / 2) << "\" y=\"22\" text-anchor=\"middle\">"
    << XmlEscape(f.title) << "</text>\n";
  o << TickLabelsX(tx, ax, y0, y1) << TickLabelsY(ty, ay, x0, x1);
  for (const MapPolygon& p : f.polygons) {
    o << "<polygon class=\"" << p.css_class << "\" fill=\"" << p.fill << "\" fill-opacity=\""
      << p.fill_opacity << "\" stroke=\"" << p.stroke << "\" stroke-width=\"" << p.width
      << "\" stroke-linejoin=\"round\" points=\"";
    for (size_t i = 0; i < p.vertices.size(); ++i) {
      if (i) o << ' ';
      o << Px(ax(p.vertices[i].x())) << ',' << Px(ay(p.vertices[i].y()));
    }
    o << "\">";
    if (!p.title.empty()) o << "<title>" << XmlEscape(p.title) << "</title>";
    o << "</polygon>\n";
  }
  for (const LineSeries& s : f.paths) o << Polyline(s, ax, ay);
  for (const MapMarker& m : f.markers) {
    const double cx = ax(m.position.x()), cy = ay(m.position.y()), r = m.size;
    if (m.shape == "cross") {
      o << "<path class=\"marker\" d=\"M" << Px(cx - r) << "," << Px(cy - r) << "L" << Px(cx + r) << ","
        << Px(cy + r) << "M" << Px(cx - r) << "," << Px(cy + r) << "L" << Px(cx + r) << ","
        << Px(cy - r) << "\" stroke=\"" << m.color << "\" stroke-width=\"2\"/>\n";
    } else {
      o << "<circle class=\"marker\" cx=\"" << Px(cx) << "\" cy=\"" << Px(cy) << "\" r=\"" << Px(r)
        << "\" fill=\"none\" stroke=\"" << m.color << "\" stroke-width=\"2\"/>\n";
    }
  }
  o << "<rect class=\"frame\" x=\"" << Px(x0) << "\" y=\"" << Px(y1) << "\" width=\"" << Px(plot_w)
    << "\" height=\"" << Px(plot_h) << "\"/>\n";
  o << AxisLabels(f.x_label, f.y_label, (x0 + x1) / 2, y0 + 40, (y0 + y1) / 2, 18);
  o << LegendSvg(rows, x0, 40);
  if (!f.caption.empty())
    o << "<text class=\"caption\" x=\"" << Px(width / 2) << "\" y=\"" << Px(height - 10)
      << "\" text-anchor=\"middle\">" << XmlEscape(f.caption) << "</text>\n";
  o << "</svg>\n";
  return o.str();
}

}  // namespace cartrailer::report
