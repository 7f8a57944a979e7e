#include "cartrailer/report/html_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "cartrailer/io/plan_io.h"
#include "cartrailer/model/error.h"
#include "cartrailer/report/figures.h"
#include "cartrailer/report/svg_plot.h"

namespace cartrailer::report {

namespace {

using nlohmann::json;
constexpr double kDeg = 180.0 / M_PI;

// Evenly spread indices into [0, n): all of them when n <= max, else `max`
// of them including the first and the last.
std::vector<int> EvenIndices(int n, int max) {
  std::vector<int> out;
  if (n <= max) {
    for (int i = 0; i < n; ++i) out.push_back(i);
    return out;
  }
  for (int k = 0; k < max; ++k) {
    const int i = static_cast<int>(std::lround(static_cast<double>(k) * (n - 1) / (max - 1)));
    if (out.empty() || i != out.back()) out.push_back(i);
  }
  return out;
}

double RoundTo(double v, int decimals) {
  const double f = std::pow(10.0, decimals);
  const double r = std::round(v * f) / f;
  return r == 0.0 ? 0.0 : r;  // no "-0"
}

// Rounding of lengths: 1e-4 of a wheelbase, far below a pixel.
int LengthDecimals(const RunData& run) {
  const double res = 1e-4 * run.problem.vehicle.params().wheelbase;
  return std::clamp(static_cast<int>(std::ceil(-std::log10(res))), 0, 9);
}
constexpr int kAngleDecimals = 3;  // degrees
constexpr int kTimeDecimals = 4;   // seconds or s

json Points(const std::vector<Eigen::Vector2d>& vs, int d) {
  json a = json::array();
  for (const Eigen::Vector2d& v : vs) a.push_back({RoundTo(v.x(), d), RoundTo(v.y(), d)});
  return a;
}

json Values(const std::vector<double>& v, const std::vector<int>& idx, int d) {
  json a = json::array();
  for (int i : idx) a.push_back(RoundTo(v[i], d));
  return a;
}

std::vector<double> Column(const Eigen::MatrixXd& m, int j, double scale) {
  std::vector<double> v(m.rows());
  for (int i = 0; i < m.rows(); ++i) v[i] = m(i, j) * scale;
  return v;
}

std::vector<double> Jackknife(const Eigen::MatrixXd& m, int trailer) {
  std::vector<double> v(m.rows());
  for (int i = 0; i < m.rows(); ++i) v[i] = Vehicle::Jackknife(m.row(i).transpose(), trailer) * kDeg;
  return v;
}

// One time-plot group: desired (dashed), estimated (thin) and actual series
// of one quantity, given per state matrix by `of`.
template <typename Of>
json PlotGroup(const std::string& id, const std::string& title, const std::string& y_label,
               const std::vector<std::pair<std::string, std::string>>& quantities,  // (name, colour)
               const StateHistory& h, const std::vector<int>& idx, int decimals, Of of,
               const std::vector<double>& guides) {
  json g;
  g["id"] = id;
  g["title"] = title;
  g["y_label"] = y_label;
  g["guides"] = guides;
  g["series"] = json::array();
  for (size_t q = 0; q < quantities.size(); ++q) {
    const auto& [name, color] = quantities[q];
    g["series"].push_back({{"label", name + (h.has_actual() ? " desired" : " (plan)")}, {"color", color},
                           {"dash", true}, {"width", 1.6}, {"values", Values(of(h.desired, q), idx, decimals)}});
    if (h.has_actual()) {
      g["series"].push_back({{"label", name + " estimated"}, {"color", color}, {"dash", false}, {"width", 0.8},
                             {"alpha", 0.45}, {"values", Values(of(h.estimated, q), idx, decimals)}});
      g["series"].push_back({{"label", name + " actual"}, {"color", color}, {"dash", false}, {"width", 1.6},
                             {"values", Values(of(h.actual, q), idx, decimals)}});
    }
  }
  return g;
}

// The unit of a summary number, from its key (see docs/report.md).
std::string UnitOfKey(const std::string& key, const std::string& length, const std::string& angle) {
  auto ends = [&](const std::string& suffix) {
    return key.size() >= suffix.size() && key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  auto has = [&](const std::string& part) { return key.find(part) != std::string::npos; };
  if (ends("_ms")) return "ms";
  if (ends("_deg")) return "deg";
  if (ends("_s") || key == "duration") return "s";
  if (has("angle") || has("steer")) return angle;
  if (has("error") || has("clearance") || has("margin") || has("distance") || key == "path_length") return length;
  return "";
}

std::string FormatValue(const json& v) {
  if (v.is_null()) return "n/a";
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  if (v.is_number()) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.6g", v.get<double>());
    return buf;
  }
  if (v.is_string()) return v.get<std::string>();
  if (v.is_array()) return "[" + std::to_string(v.size()) + " values]";
  return v.dump();
}

// Rows (key, value, unit) of the scalar entries of a JSON object; nested
// objects are flattened as "a.b"; arrays of objects (stages) are left out.
void FlattenRows(const json& obj, const std::string& prefix, const std::string& length, const std::string& angle,
                 std::vector<std::array<std::string, 3>>* rows) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    const std::string key = prefix + it.key();
    if (it->is_object()) {
      FlattenRows(*it, key + ".", length, angle, rows);
    } else if (it->is_array() && !it->empty() && (*it)[0].is_object()) {
      continue;
    } else {
      // A nested number without a unit of its own takes its parent's
      // (wall_time_ms.plan is in ms).
      std::string unit = it->is_number() ? UnitOfKey(it.key(), length, angle) : "";
      if (it->is_number() && unit.empty() && !prefix.empty())
        unit = UnitOfKey(prefix.substr(0, prefix.size() - 1), length, angle);
      rows->push_back({key, FormatValue(*it), unit});
    }
  }
}

std::string TableHtml(const std::string& id, const std::string& caption,
                      const std::vector<std::array<std::string, 3>>& rows) {
  std::ostringstream o;
  o << "<table id=\"" << id << "\"><caption>" << XmlEscape(caption)
    << "</caption><thead><tr><th>quantity</th><th>value</th><th>unit</th></tr></thead><tbody>\n";
  for (const auto& r : rows)
    o << "<tr><td>" << XmlEscape(r[0]) << "</td><td class=\"num\">" << XmlEscape(r[1]) << "</td><td>"
      << XmlEscape(r[2]) << "</td></tr>\n";
  o << "</tbody></table>\n";
  return o.str();
}

std::string StagesTableHtml(const json& plan) {
  std::ostringstream o;
  o << "<table id=\"stages-table\"><caption>planner stages</caption><thead><tr><th>stage</th><th>status</th>"
       "<th>iterations</th><th>wall time (ms)</th></tr></thead><tbody>\n";
  for (const json& st : plan["stages"]) {
    o << "<tr><td>" << XmlEscape(FormatValue(st.value("name", json()))) << "</td><td>"
      << XmlEscape(FormatValue(st.value("status", json()))) << "</td><td class=\"num\">"
      << XmlEscape(FormatValue(st.value("iterations", json()))) << "</td><td class=\"num\">"
      << XmlEscape(FormatValue(st.value("wall_time_ms", json()))) << "</td></tr>\n";
  }
  o << "</tbody></table>\n";
  return o.str();
}

const char* kPageStyle = R"CSS(
body { font-family: 'DejaVu Sans', Arial, Helvetica, sans-serif; margin: 0 auto; max-width: 1320px; padding: 12px 20px; color: #222; }
h1 { font-size: 22px; margin: 6px 0; } h2 { font-size: 17px; margin: 18px 0 8px; border-bottom: 1px solid #ddd; }
.sub { color: #555; margin: 0 0 8px; }
.controls { display: flex; gap: 10px; align-items: center; flex-wrap: wrap; margin-bottom: 6px; }
.controls button { font-size: 14px; padding: 3px 12px; }
#scrub { flex: 1; min-width: 240px; }
#clock { font-family: monospace; min-width: 190px; }
#anim { border: 1px solid #ccc; display: block; }
.legend-row { font-size: 12px; color: #444; margin: 4px 0; }
.sw { display: inline-block; width: 22px; height: 0; vertical-align: middle; margin: 0 4px 0 12px; border-top: 2px solid; }
.sw.dash { border-top-style: dashed; } .sw.box { height: 10px; border: 1px solid; }
.grid { display: flex; flex-wrap: wrap; gap: 14px; }
.tables { display: flex; flex-wrap: wrap; gap: 24px; align-items: flex-start; }
table { border-collapse: collapse; font-size: 13px; } caption { font-weight: bold; text-align: left; padding: 4px 0; }
td, th { border: 1px solid #ddd; padding: 3px 8px; text-align: left; } td.num { text-align: right; font-family: monospace; }
#errors { color: #b00; background: #fee; padding: 6px; white-space: pre-wrap; }
.cursor { position: absolute; top: 0; bottom: 0; width: 0; border-left: 1px solid rgba(200,0,0,0.6); pointer-events: none; }
.u-title { font-size: 15px !important; }
footer { color: #777; font-size: 12px; margin: 20px 0 8px; }
)CSS";

// Installed before anything else so that every error of the page, the
// charting library included, lands in #errors (checked by the browser test).
const char* kErrorCapture = R"JS(
window.__ctErrors = [];
function __ctRecord(m) {
  window.__ctErrors.push(String(m));
  var e = document.getElementById('errors');
  if (e) { e.textContent = window.__ctErrors.join('\n'); e.hidden = false; }
}
window.addEventListener('error', function (e) { __ctRecord('error: ' + e.message + ' at ' + e.filename + ':' + e.lineno); });
window.addEventListener('unhandledrejection', function (e) { __ctRecord('unhandled rejection: ' + e.reason); });
(function () { var ce = console.error; console.error = function () { __ctRecord(Array.prototype.join.call(arguments, ' ')); ce.apply(console, arguments); }; })();
document.addEventListener('DOMContentLoaded', function () { if (window.__ctErrors.length) __ctRecord('(errors before load)'); });
)JS";

const char* kMainScript = R"JS(
(function () {
'use strict';
const RUN = JSON.parse(document.getElementById('run-data').textContent);
const params = new URLSearchParams(location.search);
const F = RUN.frames, nFrames = F.t.length, nBodies = RUN.bodies.length;

// ---------------------------------------------------------------- animation
const canvas = document.getElementById('anim'), ctx = canvas.getContext('2d');
let xmin = Infinity, xmax = -Infinity, ymin = Infinity, ymax = -Infinity;
function grow(x, y) { xmin = Math.min(xmin, x); xmax = Math.max(xmax, x); ymin = Math.min(ymin, y); ymax = Math.max(ymax, y); }
if (RUN.room) RUN.room.forEach(p => grow(p[0], p[1]));
RUN.obstacles.forEach(o => o.pieces.forEach(pc => pc.forEach(p => grow(p[0], p[1]))));
for (let i = 0; i < RUN.path[0].length; i++) grow(RUN.path[0][i], RUN.path[1][i]);
F.bodies.forEach(fr => { for (let k = 0; k < fr.length; k += 2) grow(fr[k], fr[k + 1]); });
{ const pad = 0.03 * Math.max(xmax - xmin, ymax - ymin, 1e-9); xmin -= pad; xmax += pad; ymin -= pad; ymax += pad; }
let scale = 1, cssW = 800, cssH = 400;
function niceStep(span, target) {
  const raw = span / target, mag = Math.pow(10, Math.floor(Math.log10(raw)));
  for (const m of [1, 2, 2.5, 5, 10]) if (m * mag >= raw) return m * mag;
  return 10 * mag;
}
function layout() {
  const avail = Math.max(400, Math.min(document.getElementById('anim-box').clientWidth || 1200, 1280));
  const sx = avail / (xmax - xmin), sy = 640 / (ymax - ymin);
  scale = Math.min(sx, sy);
  cssW = Math.round(scale * (xmax - xmin)); cssH = Math.round(scale * (ymax - ymin));
  const dpr = window.devicePixelRatio || 1;
  canvas.style.width = cssW + 'px'; canvas.style.height = cssH + 'px';
  canvas.width = Math.round(cssW * dpr); canvas.height = Math.round(cssH * dpr);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
}
const X = x => (x - xmin) * scale, Y = y => (ymax - y) * scale;
function poly(pts, close) {
  ctx.beginPath();
  pts.forEach((p, i) => i ? ctx.lineTo(X(p[0]), Y(p[1])) : ctx.moveTo(X(p[0]), Y(p[1])));
  if (close) ctx.closePath();
}
function drawScene(i) {
  ctx.clearRect(0, 0, cssW, cssH);
  ctx.fillStyle = '#fff'; ctx.fillRect(0, 0, cssW, cssH);
  // grid at nice numbers
  const step = niceStep(Math.max(xmax - xmin, ymax - ymin), 10);
  ctx.strokeStyle = '#eee'; ctx.lineWidth = 1; ctx.setLineDash([]);
  for (let gx = Math.ceil(xmin / step) * step; gx <= xmax; gx += step) { ctx.beginPath(); ctx.moveTo(X(gx), 0); ctx.lineTo(X(gx), cssH); ctx.stroke(); }
  for (let gy = Math.ceil(ymin / step) * step; gy <= ymax; gy += step) { ctx.beginPath(); ctx.moveTo(0, Y(gy)); ctx.lineTo(cssW, Y(gy)); ctx.stroke(); }
  if (RUN.room) { ctx.strokeStyle = '#000'; ctx.lineWidth = 2; poly(RUN.room, true); ctx.stroke(); }
  ctx.fillStyle = 'rgba(140,140,140,0.75)'; ctx.strokeStyle = '#444'; ctx.lineWidth = 1;
  RUN.obstacles.forEach(o => o.pieces.forEach(pc => { poly(pc, true); ctx.fill(); ctx.stroke(); }));
  // desired path, dotted
  ctx.strokeStyle = '#1f77b4'; ctx.lineWidth = 1.6; ctx.setLineDash([2, 4]); ctx.beginPath();
  for (let k = 0; k < RUN.path[0].length; k++) { const px = X(RUN.path[0][k]), py = Y(RUN.path[1][k]); k ? ctx.lineTo(px, py) : ctx.moveTo(px, py); }
  ctx.stroke(); ctx.setLineDash([]);
  // trace up to this frame, solid
  ctx.strokeStyle = '#111'; ctx.lineWidth = 1.6; ctx.beginPath();
  for (let k = 0; k <= i; k++) { const px = X(F.trace[0][k]), py = Y(F.trace[1][k]); k ? ctx.lineTo(px, py) : ctx.moveTo(px, py); }
  ctx.stroke();
  // start (o) and goal (x)
  ctx.strokeStyle = '#111'; ctx.lineWidth = 2;
  ctx.beginPath(); ctx.arc(X(RUN.start[0]), Y(RUN.start[1]), 6, 0, 2 * Math.PI); ctx.stroke();
  const gx = X(RUN.goal[0]), gy = Y(RUN.goal[1]);
  ctx.beginPath(); ctx.moveTo(gx - 6, gy - 6); ctx.lineTo(gx + 6, gy + 6); ctx.moveTo(gx - 6, gy + 6); ctx.lineTo(gx + 6, gy - 6); ctx.stroke();
  // bodies, exact footprints from the library
  const fr = F.bodies[i];
  for (let b = nBodies - 1; b >= 0; b--) {
    const o = 8 * b, pts = [[fr[o], fr[o + 1]], [fr[o + 2], fr[o + 3]], [fr[o + 4], fr[o + 5]], [fr[o + 6], fr[o + 7]]];
    ctx.fillStyle = RUN.bodies[b].fill; ctx.strokeStyle = RUN.bodies[b].stroke; ctx.lineWidth = 1.5;
    poly(pts, true); ctx.globalAlpha = 0.55; ctx.fill(); ctx.globalAlpha = 1; ctx.stroke();
    // front edge thicker: corners 0 and 1 are the front-right and front-left
    ctx.lineWidth = 3; ctx.beginPath(); ctx.moveTo(X(pts[0][0]), Y(pts[0][1])); ctx.lineTo(X(pts[1][0]), Y(pts[1][1])); ctx.stroke();
  }
  // scale bar
  const bar = niceStep(xmax - xmin, 6), bx = 12, by = cssH - 14;
  ctx.strokeStyle = '#000'; ctx.lineWidth = 2; ctx.beginPath(); ctx.moveTo(bx, by); ctx.lineTo(bx + bar * scale, by);
  ctx.moveTo(bx, by - 4); ctx.lineTo(bx, by + 4); ctx.moveTo(bx + bar * scale, by - 4); ctx.lineTo(bx + bar * scale, by + 4); ctx.stroke();
  ctx.fillStyle = '#000'; ctx.font = '12px sans-serif'; ctx.fillText(bar + ' ' + RUN.length_unit, bx + bar * scale + 6, by + 4);
}

// ---------------------------------------------------------------- playback
const scrub = document.getElementById('scrub'), clock = document.getElementById('clock');
const speedSel = document.getElementById('speed'), playBtn = document.getElementById('play');
scrub.max = String(nFrames - 1);
const t0 = F.t[0], t1 = F.t[nFrames - 1];
const dataPerSecond = (t1 - t0) / RUN.playback_seconds;  // at 1x
let frame = 0, clockValue = t0, playing = false, lastStamp = null, drawn = new Set();
const cursors = [];
function fmtClock(v) { return RUN.timed ? v.toFixed(2) + ' s / ' + t1.toFixed(2) + ' s' : 's = ' + v.toFixed(3) + ' / ' + t1.toFixed(3); }
function show(i) {
  frame = Math.max(0, Math.min(nFrames - 1, i));
  drawScene(frame); drawn.add(frame);
  scrub.value = String(frame);
  clock.textContent = fmtClock(F.t[frame]);
  cursors.forEach(c => { const px = c.u.valToPos(F.t[frame], 'x'); c.el.style.left = px + 'px'; });
}
function frameAt(v) {  // last frame with t <= v
  let lo = 0, hi = nFrames - 1;
  while (lo < hi) { const mid = (lo + hi + 1) >> 1; if (F.t[mid] <= v) lo = mid; else hi = mid - 1; }
  return lo;
}
function finished() {
  playing = false; playBtn.textContent = 'Play';
  let done = document.getElementById('done');
  if (!done) { done = document.createElement('div'); done.id = 'done'; done.hidden = true; document.body.appendChild(done); }
  done.dataset.frames = String(drawn.size);
  done.dataset.total = String(nFrames);
  done.dataset.plots = String(document.querySelectorAll('.uplot').length);
  done.dataset.errors = String(window.__ctErrors.length);
}
function tick(stamp) {
  if (!playing) return;
  if (speedSel.value === 'max') {  // every frame, as fast as possible
    for (let k = 0; k < 10 && frame < nFrames - 1; k++) show(frame + 1);
    if (frame >= nFrames - 1) { finished(); return; }
    setTimeout(() => tick(0), 0);
    return;
  }
  if (lastStamp !== null) clockValue += (stamp - lastStamp) / 1000 * Number(speedSel.value) * dataPerSecond;
  lastStamp = stamp;
  if (clockValue >= t1) { show(nFrames - 1); finished(); return; }
  show(frameAt(clockValue));
  requestAnimationFrame(tick);
}
function play() {
  if (playing) return;
  if (frame >= nFrames - 1) { show(0); }
  clockValue = F.t[frame]; playing = true; lastStamp = null; playBtn.textContent = 'Playing';
  if (speedSel.value === 'max') setTimeout(() => tick(0), 0); else requestAnimationFrame(tick);
}
function pause() { playing = false; playBtn.textContent = 'Play'; }
playBtn.addEventListener('click', play);
document.getElementById('pause').addEventListener('click', pause);
scrub.addEventListener('input', () => { pause(); show(Number(scrub.value)); });
speedSel.addEventListener('change', () => { if (playing) { pause(); play(); } });
document.addEventListener('keydown', e => { if (e.key === ' ' && e.target === document.body) { e.preventDefault(); playing ? pause() : play(); } });

// ---------------------------------------------------------------- plots
function guidesPlugin(vals) {
  return { hooks: { draw: [u => {
    if (!vals.length) return;
    const c = u.ctx; c.save(); c.strokeStyle = '#888'; c.lineWidth = 1; c.setLineDash([8, 3, 2, 3]);
    vals.forEach(v => { const y = u.valToPos(v, 'y', true); c.beginPath(); c.moveTo(u.bbox.left, y); c.lineTo(u.bbox.left + u.bbox.width, y); c.stroke(); });
    c.restore();
  }] } };
}
function withAlpha(hex, a) {
  const n = parseInt(hex.slice(1), 16);
  return 'rgba(' + (n >> 16 & 255) + ',' + (n >> 8 & 255) + ',' + (n & 255) + ',' + a + ')';
}
function plotWidth() { return Math.max(420, Math.min(620, (document.getElementById('plots').clientWidth - 20) / 2)); }
const P = RUN.plots;
P.groups.forEach(g => {
  const el = document.createElement('div'); el.className = 'plot'; el.id = 'plot-' + g.id;
  document.getElementById('plots').appendChild(el);
  const gmin = g.guides.length ? Math.min.apply(null, g.guides) : Infinity;
  const gmax = g.guides.length ? Math.max.apply(null, g.guides) : -Infinity;
  const opts = {
    title: g.title, width: plotWidth(), height: 300,
    scales: { x: { time: false }, y: { range: (u, lo, hi) => {
      lo = Math.min(lo, gmin); hi = Math.max(hi, gmax);
      if (!(hi > lo)) { lo -= 1; hi += 1; }
      const pad = 0.05 * (hi - lo); return [lo - pad, hi + pad];
    } } },
    series: [{ label: RUN.time_label }].concat(g.series.map(s => ({
      label: s.label, stroke: s.alpha ? withAlpha(s.color, s.alpha) : s.color, width: s.width,
      dash: s.dash ? [3, 4] : undefined, points: { show: false } }))),
    axes: [{ label: RUN.time_label }, { label: g.y_label, size: 60 }],
    cursor: { sync: { key: 'ct-time' } },
    plugins: [guidesPlugin(g.guides)],
  };
  const u = new uPlot(opts, [P.t].concat(g.series.map(s => s.values)), el);
  const cur = document.createElement('div'); cur.className = 'cursor'; u.over.appendChild(cur);
  cursors.push({ u: u, el: cur });
});

// ---------------------------------------------------------------- convergence
function fmtLog(v) {  // uPlot's default prints 1e-4 as "0"
  if (v === null || v === undefined) return '';
  if (v === 0) return '0';
  return (Math.abs(v) >= 0.01 && Math.abs(v) < 1e4) ? String(+v.toPrecision(3)) : v.toExponential(0);
}
RUN.convergence.forEach((st, k) => {
  const el = document.createElement('div'); el.className = 'plot'; el.id = 'conv-' + k;
  document.getElementById('conv').appendChild(el);
  const n = Math.max(st.residual_norm.length, st.violation.length);
  const it = Array.from({ length: n }, (_, i) => i);
  const res = it.map(i => { const v = st.residual_norm[i]; return (v === null || v === undefined || !(v > 0)) ? null : v; });
  const vio = it.map(i => { const v = st.violation[i]; return (v === null || v === undefined) ? null : v; });
  const pos = res.filter(v => v !== null), vmax = Math.max(0, ...vio.filter(v => v !== null));
  const anyPositive = pos.length > 0;
  // Whole decades around the residuals; one decade either side of a single value.
  let rlo = anyPositive ? Math.pow(10, Math.floor(Math.log10(Math.min(...pos)))) : 0;
  let rhi = anyPositive ? Math.pow(10, Math.ceil(Math.log10(Math.max(...pos)))) : 1;
  if (anyPositive && rhi <= rlo) { rlo /= 10; rhi *= 10; }
  const opts = {
    title: 'Stage ' + (k + 1) + ': ' + st.name + ' (' + st.status + ', ' + (st.iterations === null ? n : st.iterations) + ' iterations)',
    width: plotWidth(), height: 280,
    scales: { x: { time: false, range: () => [0, Math.max(n - 1, 1)] },
              r: anyPositive ? { distr: 3, log: 10, range: () => [rlo, rhi] } : { range: () => [0, 1] },
              v: { range: () => [0, vmax > 0 ? 1.1 * vmax : 1] } },
    series: [{ label: 'iteration' },
             { label: 'residual norm', scale: 'r', stroke: '#1f77b4', width: 1.6, points: { show: n < 80 } },
             { label: 'constraint violation', scale: 'v', stroke: '#d62728', width: 1.4, dash: [4, 3], points: { show: n < 80 } }],
    axes: [{ label: 'iteration' },
           { scale: 'r', label: 'residual norm' + (anyPositive ? ' (log)' : ''), size: 70, values: (u, vals) => vals.map(fmtLog) },
           { scale: 'v', side: 1, label: 'violation', grid: { show: false }, size: 60 }],
  };
  new uPlot(opts, [it, res, vio], el);
});

// ---------------------------------------------------------------- start
layout(); show(0);
window.addEventListener('resize', () => { layout(); show(frame); });
const sp = params.get('speed');
if (sp && Array.from(speedSel.options).some(o => o.value === sp)) speedSel.value = sp;
if (params.get('autoplay') === '1') play();
})();
)JS";

}  // namespace

ChartAssets LoadChartAssets(const std::string& dir) {
  namespace fs = std::filesystem;
  ChartAssets a;
  for (const char* name : {"uPlot.iife.min.js", "uPlot.min.css"}) {
    const fs::path p = fs::path(dir) / name;
    if (!fs::exists(p))
      throw Error(p.string() + ": missing; the report inlines the vendored uPlot from third_party/uplot/; "
                  "pass its directory as the assets directory");
  }
  a.script = io::ReadText((fs::path(dir) / "uPlot.iife.min.js").string());
  a.style = io::ReadText((fs::path(dir) / "uPlot.min.css").string());
  Require(a.script.find("uPlot") != std::string::npos,
          (fs::path(dir) / "uPlot.iife.min.js").string() + ": does not look like uPlot; re-vendor it");
  Require(a.script.find("</script") == std::string::npos,
          (fs::path(dir) / "uPlot.iife.min.js").string() + ": contains '</script', which cannot be inlined");
  return a;
}

std::string ScriptSafeJson(const json& j) {
  const std::string s = j.dump();
  std::string out;
  out.reserve(s.size() + 16);
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '<' && i + 1 < s.size() && s[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += s[i];
    }
  }
  return out;
}

json ReportData(const RunData& run, const ReportOptions& options) {
  const Vehicle& vehicle = run.problem.vehicle;
  const int dl = LengthDecimals(run);
  const StateHistory h = Histories(run);
  json d;
  d["name"] = run.scenario.name;
  d["length_unit"] = run.scenario.units.length_name;
  d["timed"] = h.timed;
  d["has_actual"] = h.has_actual();
  d["time_label"] = h.timed ? "t (s)" : "s (path variable)";
  d["bodies"] = json::array();
  for (int b = 0; b < vehicle.num_bodies(); ++b) {
    d["bodies"].push_back({{"name", b == 0 ? std::string("car") : "trailer " + std::to_string(b)},
                           {"stroke", b == 0 ? "#1f4e9c" : "#8a4b08"},
                           {"fill", b == 0 ? "#9fc5e8" : "#f9cb9c"}});
  }
  d["room"] = run.problem.room ? Points(run.problem.room->vertices(), dl) : json();
  d["obstacles"] = json::array();
  for (const Obstacle& o : run.problem.obstacles) {
    json pieces = json::array();
    for (const ConvexPolygon& p : o.pieces) pieces.push_back(Points(p.vertices(), dl));
    d["obstacles"].push_back({{"name", o.name}, {"pieces", pieces}});
  }
  const Eigen::MatrixXd plan = PlanStates(run);
  std::vector<int> all(plan.rows());
  for (int i = 0; i < plan.rows(); ++i) all[i] = i;
  d["path"] = {Values(Column(plan, StateIndex::kX, 1.0), all, dl), Values(Column(plan, StateIndex::kY, 1.0), all, dl)};
  d["start"] = {RoundTo(run.problem.start[StateIndex::kX], dl), RoundTo(run.problem.start[StateIndex::kY], dl)};
  d["goal"] = {RoundTo(run.problem.goal[StateIndex::kX], dl), RoundTo(run.problem.goal[StateIndex::kY], dl)};

  // Frames: the actual state when tracked, else the desired one.
  Require(options.max_frames >= 2, "report options: max_frames = " + std::to_string(options.max_frames) + " must be >= 2");
  Require(options.max_plot_points >= 2,
          "report options: max_plot_points = " + std::to_string(options.max_plot_points) + " must be >= 2");
  Require(options.plan_playback_seconds > 0.0, "report options: plan_playback_seconds must be > 0");
  const Eigen::MatrixXd& drawn = h.has_actual() ? h.actual : h.desired;
  const std::vector<int> fidx = EvenIndices(static_cast<int>(drawn.rows()), options.max_frames);
  json ft = json::array(), fb = json::array(), trace_x = json::array(), trace_y = json::array();
  for (int i : fidx) {
    ft.push_back(RoundTo(h.time[i], kTimeDecimals));
    json flat = json::array();
    for (const auto& corners : BodyPolygons(vehicle, drawn.row(i).transpose()))
      for (const Eigen::Vector2d& c : corners) flat.push_back(RoundTo(c.x(), dl)), flat.push_back(RoundTo(c.y(), dl));
    fb.push_back(flat);
    trace_x.push_back(RoundTo(drawn(i, StateIndex::kX), dl));
    trace_y.push_back(RoundTo(drawn(i, StateIndex::kY), dl));
  }
  d["frames"] = {{"t", ft}, {"bodies", fb}, {"trace", {trace_x, trace_y}}};
  const double span = h.time.back() - h.time.front();
  d["playback_seconds"] = h.timed ? std::max(span, 1e-3) : options.plan_playback_seconds;

  // Time plots.
  const std::vector<int> pidx = EvenIndices(static_cast<int>(h.time.size()), options.max_plot_points);
  json plots;
  plots["t"] = Values(h.time, pidx, kTimeDecimals);
  plots["groups"] = json::array();
  const std::string unit = run.scenario.units.length_name;
  auto state_of = [](std::vector<int> cols, double scale) {
    return [cols, scale](const Eigen::MatrixXd& m, size_t q) { return Column(m, cols[q], scale); };
  };
  plots["groups"].push_back(PlotGroup("position", "Position", "position (" + unit + ")",
                                      {{"x", "#1f77b4"}, {"y", "#d62728"}}, h, pidx, dl,
                                      state_of({StateIndex::kX, StateIndex::kY}, 1.0), {}));
  std::vector<double> steer_guides;
  if (std::isfinite(run.problem.steer_limit))
    steer_guides = {-run.problem.steer_limit * kDeg, run.problem.steer_limit * kDeg};
  plots["groups"].push_back(PlotGroup("steer", "Steering angle", "steer (deg)", {{"steer", "#2ca02c"}}, h, pidx,
                                      kAngleDecimals, state_of({StateIndex::kSteer}, kDeg), steer_guides));
  plots["groups"].push_back(PlotGroup("heading", "Car orientation", "heading (deg)", {{"heading", "#9467bd"}}, h,
                                      pidx, kAngleDecimals, state_of({StateIndex::Heading(0)}, kDeg), {}));
  const char* jk_colors[] = {"#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
  for (int i = 1; i <= vehicle.num_trailers(); ++i) {
    std::vector<double> guides;
    if (std::isfinite(run.problem.JackknifeLimit(i)))
      guides = {-run.problem.JackknifeLimit(i) * kDeg, run.problem.JackknifeLimit(i) * kDeg};
    plots["groups"].push_back(PlotGroup(
        "jackknife" + std::to_string(i), "Jackknife angle " + std::to_string(i), "jackknife " + std::to_string(i) + " (deg)",
        {{"jackknife " + std::to_string(i), jk_colors[(i - 1) % 4]}}, h, pidx, kAngleDecimals,
        [i](const Eigen::MatrixXd& m, size_t) { return Jackknife(m, i); }, guides));
  }
  d["plots"] = plots;

  d["convergence"] = json::array();
  for (const json& st : run.plan["stages"]) {
    // plan.json is checked for the stages' names and arrays only (run_data.h):
    // a status that is not a string is shown as "?" (value() would throw).
    const bool has_status = st.contains("status") && st["status"].is_string();
    d["convergence"].push_back({{"name", st["name"]},
                                {"status", has_status ? st["status"] : json("?")},
                                {"iterations", st.value("iterations", json())},
                                {"residual_norm", st.value("residual_norm", json::array())},
                                {"violation", st.value("violation", json::array())}});
  }
  return d;
}

// "; path length 265 in, 10 cusps, duration 77.3 s": what the maneuver costs
// (plan.json's path_length and cusps, summary.json's duration_s), each
// left out when its file lacks it (runs from older versions).
std::string ManeuverFigures(const RunData& run, const std::string& length) {
  std::string out;
  if (run.plan.contains("path_length") && run.plan["path_length"].is_number())
    out += "; path length " + FormatValue(run.plan["path_length"]) + " " + XmlEscape(length);
  if (run.plan.contains("cusps") && run.plan["cusps"].is_number()) out += ", " + FormatValue(run.plan["cusps"]) + " cusps";
  if (run.summary && run.summary->contains("duration_s") && (*run.summary)["duration_s"].is_number())
    out += "; duration " + FormatValue((*run.summary)["duration_s"]) + " s";
  return out;
}

std::string ReportHtml(const RunData& run, const ReportOptions& options, const ChartAssets& assets) {
  const json data = ReportData(run, options);
  const std::string length = run.scenario.units.length_name;
  std::string plan_angle = run.scenario.units.angle_name;
  if (run.plan.contains("units") && run.plan["units"].is_object() && run.plan["units"].contains("angle") &&
      run.plan["units"]["angle"].is_string())
    plan_angle = run.plan["units"]["angle"].get<std::string>();
  std::vector<std::array<std::string, 3>> plan_rows, summary_rows;
  FlattenRows(run.plan, "", length, plan_angle, &plan_rows);
  if (run.summary) FlattenRows(*run.summary, "", length, "deg", &summary_rows);

  const std::string name = XmlEscape(run.scenario.name);
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
    << "<title>cartrailer report: " << name << "</title>\n"
    << "<script>" << kErrorCapture << "</script>\n"
    << "<style>\n" << assets.style << "\n</style>\n"
    << "<style>" << kPageStyle << "</style>\n"
    << "<script>\n" << assets.script << "\n</script>\n"
    << "</head>\n<body>\n<pre id=\"errors\" hidden></pre>\n"
    << "<header><h1>" << name << "</h1><p class=\"sub\">plan: " << XmlEscape(FormatValue(run.plan["status"]))
    << ", " << XmlEscape(FormatValue(run.plan.value("iterations", json()))) << " iterations"
    << ManeuverFigures(run, length)
    << (data["has_actual"].get<bool>() ? "; tracked run (log.csv)" : "; plan only (no tracking log)")
    << "; lengths in " << XmlEscape(length) << ", angles in degrees</p></header>\n"
    << "<section id=\"anim-section\"><h2>Maneuver (to scale)</h2>\n"
    << "<div class=\"controls\"><button id=\"play\">Play</button><button id=\"pause\">Pause</button>"
    << "<input type=\"range\" id=\"scrub\" min=\"0\" max=\"1\" value=\"0\" step=\"1\" aria-label=\"frame\">"
    << "<span id=\"clock\"></span><label>speed <select id=\"speed\">"
    << "<option value=\"0.25\">0.25&#215;</option><option value=\"0.5\">0.5&#215;</option>"
    << "<option value=\"1\" selected>1&#215;</option><option value=\"2\">2&#215;</option>"
    << "<option value=\"4\">4&#215;</option><option value=\"8\">8&#215;</option>"
    << "<option value=\"max\">max (every frame)</option></select></label></div>\n"
    << "<div id=\"anim-box\"><canvas id=\"anim\" width=\"800\" height=\"400\"></canvas></div>\n"
    << "<div class=\"legend-row\"><span class=\"sw dash\" style=\"border-color:#1f77b4\"></span>desired path"
    << "<span class=\"sw\" style=\"border-color:#111\"></span>"
    << (data["has_actual"].get<bool>() ? "actual path (true state)" : "trace along the plan")
    << "<span class=\"sw box\" style=\"border-color:#1f4e9c;background:#9fc5e8\"></span>car"
    << (run.problem.vehicle.num_trailers() > 0
            ? "<span class=\"sw box\" style=\"border-color:#8a4b08;background:#f9cb9c\"></span>trailers"
            : "")
    << "<span class=\"sw box\" style=\"border-color:#444;background:#8c8c8c\"></span>obstacles"
    << " &#8212; o start, x goal; thick edge = front of each body</div>\n</section>\n"
    << "<section><h2>Time histories</h2><p class=\"sub\">"
    << (data["has_actual"].get<bool>() ? "dotted = desired, thin = estimated, solid = actual (true)"
                                       : "dotted = planned, against the path variable s")
    << "; dash-dotted grey = limits</p><div id=\"plots\" class=\"grid\"></div></section>\n"
    << "<section><h2>Planner convergence</h2><p class=\"sub\">residual norm (log axis, left) and constraint "
       "violation (right) per iteration</p><div id=\"conv\" class=\"grid\"></div></section>\n"
    << "<section><h2>Summary</h2><div class=\"tables\">\n"
    << TableHtml("plan-table", "plan.json", plan_rows) << StagesTableHtml(run.plan)
    << (run.summary ? TableHtml("summary-table", "summary.json", summary_rows) : std::string())
    << "</div></section>\n"
    << "<footer>generated by cartrailer report from " << XmlEscape(run.dir)
    << "; charts by uPlot (MIT license), inlined</footer>\n"
    << "<script id=\"run-data\" type=\"application/json\">" << ScriptSafeJson(data) << "</script>\n"
    << "<script>" << kMainScript << "</script>\n"
    << "</body>\n</html>\n";
  return o.str();
}

}  // namespace cartrailer::report
