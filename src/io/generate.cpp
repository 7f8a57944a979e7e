#include "cartrailer/io/generate.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <sstream>

#include "cartrailer/io/scenario.h"
#include "cartrailer/model/error.h"
#include "cartrailer/model/geometry.h"
#include "cartrailer/plan/path_check.h"

namespace cartrailer::io {
namespace {

constexpr double kDeg = M_PI / 180.0;
using Vec2 = Eigen::Vector2d;
using Poly = std::vector<Vec2>;  // convex, counter-clockwise

// Portable draws: std::uniform_real_distribution differs between standard
// libraries, so the same seed would give different files.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double Uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  }
  int Int(int lo, int hi) {  // inclusive
    return lo + static_cast<int>(engine_() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool Chance(double p) { return Uniform(0.0, 1.0) < p; }
  double Sign() { return Chance(0.5) ? 1.0 : -1.0; }

 private:
  std::mt19937_64 engine_;
};

std::uint64_t SplitMix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t HashName(const std::string& s) {  // FNV-1a: fixed across platforms
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}

// Rounds to `decimals` places so that the value written is the value used.
double Quantize(double v, int decimals) {
  const double f = std::pow(10.0, decimals);
  return std::round(v * f) / f;
}

// A planar frame: local (x, y) -> origin + R(angle) (x, y).
struct Frame {
  Vec2 origin = Vec2::Zero();
  double angle = 0.0;
  Vec2 Dir(double x, double y) const {
    return {std::cos(angle) * x - std::sin(angle) * y, std::sin(angle) * x + std::cos(angle) * y};
  }
  Vec2 World(double x, double y) const { return origin + Dir(x, y); }
  Vec2 Local(const Vec2& p) const {
    const Vec2 d = p - origin;
    return {std::cos(angle) * d.x() + std::sin(angle) * d.y(), -std::sin(angle) * d.x() + std::cos(angle) * d.y()};
  }
  Poly Box(double x0, double x1, double y0, double y1) const {
    return {World(x0, y0), World(x1, y0), World(x1, y1), World(x0, y1)};
  }
};

// One piece of a witness segment: the steering knob kappa in [-1, 1] held
// for `length` (car rear-axle arc length), or until the reference body has
// turned by `turn` rad when turn > 0 (then `length` caps it).
// With `settle`, a piece goes on past `length` (up to 4 x length) until the
// vehicle has straightened: every jackknife and the steering below 2 deg, as
// a parked vehicle is.
// With `standstill`, the piece only swings the steering to knob kappa's
// command, at most kStandstillSteerStep a sample, the car not moving (the
// model's steering rate is free of its speed: a driver steering at rest).
// With `until`, it ends early, as soon as until(state) holds.
struct Piece {
  double kappa = 0.0;
  double length = 0.0;
  double turn = 0.0;
  bool settle = false;
  bool standstill = false;
  std::function<bool(const Eigen::VectorXd&)> until = nullptr;
};
constexpr double kStandstillSteerStep = 1.0 * M_PI / 180.0;
struct Segment {
  double direction = 1.0;  // +1 forward, -1 reverse
  std::vector<Piece> pieces;
};

struct Draw {
  std::string family;
  std::string unit = "inch";
  double unit_length = 0.0254;
  int decimals = 4;  // of every written length
  VehicleParams params;  // scenario units
  double steer_limit = 0.0;  // rad, as written (quantized in degrees)
  std::vector<double> jackknife_limits;
  double margin = 0.0;  // scenario units
  double steer_tightening = 1.0 * kDeg;
  double jackknife_tightening = 2.0 * kDeg;
  Eigen::VectorXd start;
};

struct Named {
  std::string name;
  std::vector<Poly> pieces;
};

struct Scene {
  Poly room;
  std::vector<Named> obstacles;
  std::string note;  // one line on what was built
};

double Length(const VehicleParams& p) { return p.wheelbase + p.rear_overhang + p.front_overhang; }
double TotalLength(const VehicleParams& p) {
  double l = Length(p);
  for (const TrailerParams& t : p.trailers) l += t.hitch_to_axle + t.rear_overhang - t.hitch_offset;
  return l;
}

// The families of a full-size car alone, in metres.
bool FullSizeCar(const std::string& family) { return family == "parking_lot" || family == "street"; }

// Vehicle dimensions within +-30 % of the CATmobile's (../../scenarios), in
// inches; the car alone and full-size, in metres, for parking_lot and street.
void DrawVehicle(Rng& rng, int trailers, Draw* d) {
  auto near = [&](double nominal) { return Quantize(nominal * rng.Uniform(0.7, 1.3), 4); };
  VehicleParams& p = d->params;
  if (FullSizeCar(d->family)) {
    p.wheelbase = Quantize(rng.Uniform(2.5, 3.0), 4);
    p.rear_overhang = Quantize(rng.Uniform(0.8, 1.1), 4);
    p.front_overhang = Quantize(rng.Uniform(0.8, 1.0), 4);
    p.width = Quantize(rng.Uniform(1.75, 1.95), 4);
  } else {
    p.wheelbase = near(26.5);
    p.rear_overhang = near(9.0);
    p.front_overhang = near(12.5);
    p.width = near(18.5);
  }
  p.trailers.clear();
  for (int i = 0; i < trailers; ++i) {
    TrailerParams t;
    t.hitch_offset = near(9.0);
    t.hitch_to_axle = near(33.0);
    t.rear_overhang = near(6.0);
    t.width = near(22.5);
    p.trailers.push_back(t);
  }
  const double steer_deg = FullSizeCar(d->family) ? rng.Uniform(28, 35) : rng.Uniform(10, 35);
  d->steer_limit = Quantize(steer_deg, 2) * kDeg;
  d->jackknife_limits.clear();
  for (int i = 0; i < trailers; ++i) d->jackknife_limits.push_back(Quantize(rng.Uniform(15, 80), 2) * kDeg);
  d->margin = FullSizeCar(d->family) ? Quantize(rng.Uniform(0.05, 0.1), 3) : Quantize(rng.Uniform(0.75, 1.25), 2);
}

// ---------------------------------------------------------------------------
// The witness: RK4 on the model's xdot = f(x) u with u = (+-1, steer rate),
// i.e. per unit arc length of the car's rear axle.

struct Witness {
  std::vector<Eigen::VectorXd> states;
  std::vector<double> arc;
};

// The steering command for knob `kappa`. Forward (or the car alone) it is
// kappa times the limit. Reversing with trailers is unstable, so the knob
// sets the last jackknife angle's reference and a cascade of proportional
// loops stabilizes it (docs/benchmark.md): trailer i's jackknife acts as the
// "steering" of trailer i+1, with gain 2 L_{i-1} / (L_i + M_{i-1}).
double SteerCommand(const Vehicle& v, const Draw& d, const Eigen::VectorXd& x, double direction, double kappa) {
  const double steer_max = d.steer_limit - d.steer_tightening;
  const int n = v.num_trailers();
  if (direction > 0 || n == 0) return kappa * steer_max;
  const VehicleParams& p = v.params();
  double ref = kappa * std::min(0.6 * (d.jackknife_limits[n - 1] - d.jackknife_tightening), 35.0 * kDeg);
  for (int i = n; i >= 1; --i) {
    const TrailerParams& t = p.trailers[i - 1];
    const double lead = i == 1 ? p.wheelbase : p.trailers[i - 2].hitch_to_axle;
    const double gain = 2.0 * lead / (t.hitch_to_axle + t.hitch_offset);
    ref = gain * (Vehicle::Jackknife(x, i) - ref);
    const double cap = i == 1 ? steer_max : 0.8 * (d.jackknife_limits[i - 2] - d.jackknife_tightening);
    ref = std::clamp(ref, -cap, cap);
  }
  return ref;
}

// The reference heading for `turn`: the body that leads the motion.
double LeadHeading(const Vehicle& v, const Eigen::VectorXd& x, double direction) {
  return x[StateIndex::Heading(direction < 0 ? v.num_trailers() : 0)];
}

bool WithinLimits(const Vehicle& v, const Draw& d, const Eigen::VectorXd& x) {
  if (std::abs(x[StateIndex::kSteer]) > d.steer_limit - d.steer_tightening) return false;
  for (int i = 1; i <= v.num_trailers(); ++i) {
    if (std::abs(Vehicle::Jackknife(x, i)) > d.jackknife_limits[i - 1] - d.jackknife_tightening) return false;
  }
  return true;
}

// Drives `seg` on from the witness's last state; false when it broke a
// limit or a piece did not end as asked. `h`: the arc length of one RK4
// step, which is also the sample spacing.
bool Extend(const Vehicle& v, const Draw& d, const Segment& seg, double h, Witness* out) {
  // Steering follows its command as a first-order lag in distance, at most
  // 1.5 rad per wheelbase: continuous steering with a bounded rate.
  const double tau = 0.15 * v.params().wheelbase;
  const double max_rate = 1.5 / v.params().wheelbase;
  Witness& w = *out;
  Eigen::VectorXd x = w.states.back();
  double s = w.arc.back();
  for (const Piece& piece : seg.pieces) {
    if (piece.standstill) {
      const double cmd = SteerCommand(v, d, x, seg.direction, piece.kappa);
      while (std::abs(cmd - x[StateIndex::kSteer]) > 1e-12) {
        x[StateIndex::kSteer] += std::clamp(cmd - x[StateIndex::kSteer], -kStandstillSteerStep, kStandstillSteerStep);
        if (!WithinLimits(v, d, x)) return false;
        w.states.push_back(x);
        w.arc.push_back(s);
      }
      continue;
    }
    const double heading0 = LeadHeading(v, x, seg.direction);
    double travelled = 0.0;
    bool turned = piece.turn <= 0;
    auto settled = [&] {
      if (std::abs(x[StateIndex::kSteer]) > 2 * kDeg) return false;
      for (int i = 1; i <= v.num_trailers(); ++i) {
        if (std::abs(Vehicle::Jackknife(x, i)) > 2 * kDeg) return false;
      }
      return true;
    };
    const double cap = piece.settle ? 4 * piece.length : piece.length;
    while (travelled < cap && (travelled < piece.length || (piece.settle && !settled()))) {
      if (piece.turn > 0 && std::abs(LeadHeading(v, x, seg.direction) - heading0) >= piece.turn) {
        turned = true;
        break;
      }
      if (piece.until && piece.until(x)) {
        turned = true;
        break;
      }
      const double cmd = SteerCommand(v, d, x, seg.direction, piece.kappa);
      const double rate = std::clamp((cmd - x[StateIndex::kSteer]) / tau, -max_rate, max_rate);
      const Eigen::Vector2d u(seg.direction, rate);
      const Eigen::VectorXd k1 = v.Derivative(x, u);
      const Eigen::VectorXd k2 = v.Derivative(x + 0.5 * h * k1, u);
      const Eigen::VectorXd k3 = v.Derivative(x + 0.5 * h * k2, u);
      const Eigen::VectorXd k4 = v.Derivative(x + h * k3, u);
      x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
      travelled += h;
      s += h;
      if (!WithinLimits(v, d, x)) return false;
      w.states.push_back(x);
      w.arc.push_back(s);
    }
    if (!turned || (piece.settle && !settled())) return false;
  }
  return true;
}

Witness Begin(const Draw& d) {
  Witness w;
  w.states.push_back(d.start);
  w.arc.push_back(0.0);
  return w;
}

std::optional<Witness> Drive(const Vehicle& v, const Draw& d, const std::vector<Segment>& segments, double h) {
  Witness w = Begin(d);
  for (const Segment& seg : segments) {
    if (!Extend(v, d, seg, h, &w)) return std::nullopt;
  }
  return w;
}

// ---------------------------------------------------------------------------
// The swept footprint and placing obstacles against it.

struct Aabb {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  void Add(const Vec2& p) {
    x0 = std::min(x0, p.x()); x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y()); y1 = std::max(y1, p.y());
  }
  // A lower bound on the distance between the contents of two boxes.
  double Gap(const Aabb& o) const { return std::max({x0 - o.x1, o.x0 - x1, y0 - o.y1, o.y0 - y1}); }
};

struct Swept {
  // Each sample's footprints (sample by sample, body by body): corners,
  // box, and the polygon made on first use (most never come near an
  // obstacle; making them all was a third of the generator's time).
  std::vector<std::array<Vec2, 4>> corners;
  std::vector<Aabb> boxes;
  // The box of each run of kChunk consecutive footprints (consecutive
  // samples are close, so a piece far from a run's box is far from them).
  static constexpr size_t kChunk = 32;
  std::vector<Aabb> chunks;
  std::vector<Pose> car_poses, last_poses;  // per sample
  mutable std::vector<std::optional<ConvexPolygon>> polygons;
  const ConvexPolygon& Polygon(size_t k) const {
    if (!polygons[k]) polygons[k].emplace(std::vector<Vec2>(corners[k].begin(), corners[k].end()), "footprint");
    return *polygons[k];
  }
};

Swept Sweep(const Vehicle& v, const Witness& w) {
  Swept out;
  std::vector<Pose> poses;
  for (const Eigen::VectorXd& x : w.states) {
    v.BodyPoses(x, &poses, nullptr);
    out.car_poses.push_back(poses.front());
    out.last_poses.push_back(poses.back());
    for (int b = 0; b < v.num_bodies(); ++b) {
      const std::array<Vec2, 4> c = FootprintCorners(poses[b], v.BodyFootprint(b));
      Aabb box;
      for (const Vec2& p : c) box.Add(p);
      if (out.corners.size() % Swept::kChunk == 0) out.chunks.emplace_back();
      out.chunks.back().Add({box.x0, box.y0});
      out.chunks.back().Add({box.x1, box.y1});
      out.corners.push_back(c);
      out.boxes.push_back(box);
    }
  }
  out.polygons.resize(out.corners.size());
  return out;
}

// True when every piece keeps at least `c` from every swept footprint.
bool Clear(const Swept& sw, const std::vector<Poly>& pieces, const Vec2& shift, double c) {
  for (const Poly& piece : pieces) {
    Poly moved = piece;
    Aabb box;
    for (Vec2& p : moved) {
      p += shift;
      box.Add(p);
    }
    std::optional<ConvexPolygon> poly;  // made when a footprint's box comes near
    for (size_t chunk = 0; chunk < sw.chunks.size(); ++chunk) {
      if (box.Gap(sw.chunks[chunk]) >= c) continue;
      const size_t end = std::min(sw.corners.size(), (chunk + 1) * Swept::kChunk);
      for (size_t k = chunk * Swept::kChunk; k < end; ++k) {
        if (box.Gap(sw.boxes[k]) >= c) continue;
        if (!poly) poly.emplace(moved, "generated obstacle");
        if (!SignedDistanceAtLeast(*poly, sw.Polygon(k), c)) return false;
      }
    }
  }
  return true;
}

// Slides a group of obstacles along the unit `direction` to the place where
// the nearest swept footprint is `c` away (to 1e-4 of the margin): out of
// the witness's way when they start on it, toward it when they start clear.
// False when no such place is found within `reach`.
bool Slide(const Swept& sw, std::vector<Named*> group, const Vec2& direction, double c, double reach,
           double tolerance) {
  std::vector<Poly> all;
  for (const Named* n : group) all.insert(all.end(), n->pieces.begin(), n->pieces.end());
  auto clear = [&](double t) { return Clear(sw, all, t * direction, c); };
  double lo = 0, hi = 0;
  if (!clear(0.0)) {
    double step = c;
    for (hi = step; !clear(hi); hi += step, step *= 1.5) {
      if (hi > reach) return false;
      lo = hi;
    }
  } else {
    double step = c;
    for (lo = -step; clear(lo); lo -= step, step *= 1.5) {
      if (-lo > reach) return false;
      hi = lo;
    }
  }
  while (hi - lo > tolerance) {
    const double mid = 0.5 * (lo + hi);
    (clear(mid) ? hi : lo) = mid;
  }
  for (Named* n : group) {
    for (Poly& piece : n->pieces) {
      for (Vec2& p : piece) p += hi * direction;
    }
  }
  return true;
}

// The box of frame `f` around every swept vertex, `clearance[k]` away on the
// sides -x, +x, -y, +y (exact: the distance from a convex body to a convex
// room's boundary is the smallest vertex distance to an edge line).
// The box also reaches the centroid of every piece of `include`, so that
// the scene's named obstacles stand in the room (not beyond its wall).
Poly RoomAround(const Swept& sw, const Frame& f, const std::array<double, 4>& clearance,
                const std::vector<Named>& include = {}) {
  Aabb box;
  for (const auto& corners : sw.corners) {
    for (const Vec2& p : corners) box.Add(f.Local(p));
  }
  for (const Named& o : include) {
    for (const Poly& piece : o.pieces) {
      Vec2 c = Vec2::Zero();
      for (const Vec2& p : piece) c += p / static_cast<double>(piece.size());
      box.Add(f.Local(c));
    }
  }
  return f.Box(box.x0 - clearance[0], box.x1 + clearance[1], box.y0 - clearance[2], box.y1 + clearance[3]);
}

Aabb LocalBox(const Swept& sw, const Frame& f) {
  Aabb box;
  for (const auto& corners : sw.corners) {
    for (const Vec2& p : corners) box.Add(f.Local(p));
  }
  return box;
}

// A tight clearance (1.25 to 2.5 margins) or a looser one.
double Tight(Rng& rng, const Draw& d) { return d.margin * rng.Uniform(1.25, 2.5); }
double Loose(Rng& rng, const Draw& d) { return d.margin * rng.Uniform(1.5, 6.0); }

Frame PoseFrame(const Pose& p) { return Frame{p.position, p.heading}; }

// ---------------------------------------------------------------------------
// Families: the witness's segments, then the scene around it.

int TrailerCount(Rng& rng, const std::string& family) {
  if (family == "parallel_park") {
    const double r = rng.Uniform(0, 1);
    return r < 0.5 ? 0 : (r < 0.8 ? 1 : 2);
  }
  if (family == "dock") return rng.Int(1, 2);
  if (family == "corridor") return rng.Int(1, 3);
  if (family == "cluttered") return rng.Int(0, 2);
  if (family == "open") return rng.Int(0, 3);
  return 0;  // parking_lot, street: the car alone
}

// Drive forward past the slot, back in along an S that shifts the vehicle
// sideways by more than its width (so it passes beside the parked cars),
// and perhaps pull forward.
std::vector<Segment> ParallelSegments(Rng& rng, const Draw& d) {
  const VehicleParams& p = d.params;
  const double car = Length(p), total = TotalLength(p);
  std::vector<Segment> segs;
  segs.push_back({1.0, {{rng.Uniform(-0.1, 0.1), rng.Uniform(0.5, 1.5) * total}}});
  const double side = rng.Sign(), a = rng.Uniform(0.6, 1.0);
  // Two arcs of angle phi and curvature k shift by 2 (1 - cos phi) / k.
  const double k = std::tan(a * (d.steer_limit - d.steer_tightening)) / p.wheelbase;
  const double shift = p.width * rng.Uniform(1.15, 1.6) + 2.5 * d.margin;
  const double phi = std::min(std::acos(std::clamp(1 - 0.5 * shift * k, -1.0, 1.0)), 60 * kDeg);
  segs.push_back({-1.0, {{side * a, 4 * total, phi}, {-side * a, 4 * total, phi}, {0.0, rng.Uniform(0.1, 0.4) * car, 0.0, true}}});
  if (rng.Chance(0.5)) segs.push_back({1.0, {{0.0, rng.Uniform(0.1, 0.3) * car, 0.0, true}}});
  return segs;
}

// The slot of a parallel park in the frame of the car's final pose: the
// curb on the side away from the street, a car ahead and a car behind.
void ParallelScene(Rng& rng, const Draw& d, const Swept& sw, double parked_length, double parked_width,
                   Scene* scene) {
  const Pose& g = sw.car_poses.back();
  Frame f = PoseFrame(g);
  const double street = f.Local(sw.car_poses.front().position).y() >= 0 ? 1.0 : -1.0;
  const Aabb ext = LocalBox(sw, f);
  const double thick = 6 * d.margin;
  const double reach = 10 * TotalLength(d.params);
  const double tol = 1e-4 * d.margin;
  Named curb{"curb", {f.Box(ext.x0 - 5 * d.margin, ext.x1 + 5 * d.margin, street > 0 ? -thick : 0.0,
                            street > 0 ? 0.0 : thick)}};
  Named front{"front_car", {f.Box(0, parked_length, -parked_width / 2, parked_width / 2)}};
  Named rear{"rear_car", {f.Box(-parked_length, 0, -parked_width / 2, parked_width / 2)}};
  const bool ok = Slide(sw, {&curb}, f.Dir(0, -street), Tight(rng, d), reach, tol) &&
                  Slide(sw, {&front}, f.Dir(1, 0), Tight(rng, d), reach, tol) &&
                  Slide(sw, {&rear}, f.Dir(-1, 0), Tight(rng, d), reach, tol);
  if (!ok) return;
  scene->obstacles = {curb, front, rear};
  std::array<double, 4> c{Loose(rng, d), Loose(rng, d), Loose(rng, d), Loose(rng, d)};
  c[street > 0 ? 3 : 2] = Tight(rng, d) * 1.5;  // the far side of the street
  scene->room = RoomAround(sw, f, c, scene->obstacles);
  scene->note = "parallel slot";
}

std::vector<Segment> DockSegments(Rng& rng, const VehicleParams& p) {
  const double car = Length(p), total = TotalLength(p);
  std::vector<Segment> segs;
  if (rng.Chance(0.4)) segs.push_back({-1.0, {{rng.Uniform(-0.5, 0.5), rng.Uniform(0.3, 1.0) * car}}});
  segs.push_back({1.0, {{rng.Uniform(-0.8, 0.8), rng.Uniform(0.5, 1.5) * total}}});
  // (one draw a statement where the order of evaluation is the compiler's:
  // the same seed gives the same files with any compiler)
  const double side = rng.Sign();
  const double knob = rng.Uniform(0.5, 1.0);
  segs.push_back({-1.0,
                  {{side * knob, 4 * total, rng.Uniform(45, 100) * kDeg},
                   {0.0, rng.Uniform(0.5, 1.0) * (total - car), 0.0, true}}});
  return segs;
}

// A dock around the last trailer's final pose: a back wall behind it and
// two side walls of random depth.
void DockScene(Rng& rng, const Draw& d, const Swept& sw, Scene* scene) {
  const Frame f = PoseFrame(sw.last_poses.back());
  const TrailerParams& t = d.params.trailers.back();
  const double thick = rng.Uniform(8, 24) * d.margin;
  const double reach = 10 * TotalLength(d.params);
  const double tol = 1e-4 * d.margin;
  Named back{"back_wall", {f.Box(-t.rear_overhang - thick, -t.rear_overhang + d.margin,
                                 -t.width, t.width)}};
  if (!Slide(sw, {&back}, f.Dir(-1, 0), Tight(rng, d), reach, tol)) return;
  const double x_back = f.Local(back.pieces[0][1]).x();  // its front face
  const double depth = rng.Uniform(0.6, 1.1) * (t.hitch_to_axle + t.rear_overhang);
  Named left{"left_wall", {f.Box(x_back - thick, x_back + depth, 0, thick)}};
  Named right{"right_wall", {f.Box(x_back - thick, x_back + depth, -thick, 0)}};
  if (!Slide(sw, {&left}, f.Dir(0, 1), Tight(rng, d), reach, tol) ||
      !Slide(sw, {&right}, f.Dir(0, -1), Tight(rng, d), reach, tol)) {
    return;
  }
  scene->obstacles = {back, left, right};
  scene->room = RoomAround(sw, f, {Loose(rng, d), Loose(rng, d), Loose(rng, d), Loose(rng, d)}, scene->obstacles);
  scene->note = "dock";
}

std::vector<Segment> CorridorSegments(Rng& rng, const VehicleParams& p, bool l_shaped) {
  const double car = Length(p), total = TotalLength(p);
  std::vector<Segment> segs;
  // Pull forward first (at least one direction change), then reverse.
  segs.push_back({1.0, {{rng.Uniform(-0.3, 0.3), rng.Uniform(0.3, 1.0) * car}}});
  if (l_shaped) {
    const double straight = rng.Uniform(0.5, 1.5) * total;
    const double side = rng.Sign();
    const double knob = rng.Uniform(0.6, 1.0);
    segs.push_back({-1.0,
                    {{0.0, straight},
                     {side * knob, 6 * total, rng.Uniform(75, 100) * kDeg},
                     {0.0, rng.Uniform(0.5, 1.5) * total, 0.0, true}}});
  } else {
    segs.push_back({-1.0, {{rng.Uniform(-0.3, 0.3), rng.Uniform(1, 2) * total},
                           {0.0, rng.Uniform(1, 2) * total, 0.0, true}}});
  }
  return segs;
}

void CorridorScene(Rng& rng, const Draw& d, const Swept& sw, bool l_shaped, Scene* scene) {
  const double reach = 10 * TotalLength(d.params);
  const double tol = 1e-4 * d.margin;
  if (!l_shaped) {
    // Walls parallel to the line from start to goal.
    const Vec2 a = sw.car_poses.front().position, b = sw.car_poses.back().position;
    const Frame f{a, std::atan2(b.y() - a.y(), b.x() - a.x())};
    const Aabb ext = LocalBox(sw, f);
    const double thick = 6 * d.margin;
    Named left{"left_wall", {f.Box(ext.x0 - 2 * d.margin, ext.x1 + 2 * d.margin, 0, thick)}};
    Named right{"right_wall", {f.Box(ext.x0 - 2 * d.margin, ext.x1 + 2 * d.margin, -thick, 0)}};
    if (!Slide(sw, {&left}, f.Dir(0, 1), Tight(rng, d), reach, tol) ||
        !Slide(sw, {&right}, f.Dir(0, -1), Tight(rng, d), reach, tol)) {
      return;
    }
    scene->obstacles = {left, right};
    scene->room = RoomAround(sw, f, {Loose(rng, d), Loose(rng, d), Loose(rng, d), Loose(rng, d)}, scene->obstacles);
    scene->note = "straight corridor";
    return;
  }
  // L: a room tight on every side, and a block filling its inner corner.
  const Frame f = PoseFrame(sw.car_poses.front());
  const std::array<double, 4> c{Tight(rng, d), Tight(rng, d), Tight(rng, d), Tight(rng, d)};
  const Poly room = RoomAround(sw, f, c);
  const Vec2 lo = f.Local(room[0]), hi = f.Local(room[2]);
  const double wx = hi.x() - lo.x(), wy = hi.y() - lo.y();
  std::optional<Named> best;
  double best_area = 0;
  const double clearance = Tight(rng, d);
  for (int corner = 0; corner < 4; ++corner) {
    const double sx = corner & 1 ? 1.0 : -1.0, sy = corner & 2 ? 1.0 : -1.0;
    const double cx = sx > 0 ? hi.x() : lo.x(), cy = sy > 0 ? hi.y() : lo.y();
    const double ax = 0.8 * wx, ay = 0.8 * wy;
    Named block{"inner_block", {f.Box(std::min(cx, cx - sx * ax), std::max(cx, cx - sx * ax),
                                      std::min(cy, cy - sy * ay), std::max(cy, cy - sy * ay))}};
    const Vec2 dir = f.Dir(sx, sy).normalized();
    if (!Clear(sw, block.pieces, Vec2::Zero(), clearance) &&
        Slide(sw, {&block}, dir, clearance, 2 * (wx + wy), tol)) {
      // The part of the block inside the room is what narrows it to an L.
      const Vec2 q = f.Local(block.pieces[0][sx > 0 ? (sy > 0 ? 0 : 3) : (sy > 0 ? 1 : 2)]);
      const double area = std::max(0.0, sx * (cx - q.x())) * std::max(0.0, sy * (cy - q.y()));
      if (area > best_area) { best_area = area; best = block; }
    }
  }
  if (!best || best_area < 0.12 * wx * wy) return;
  scene->obstacles = {*best};
  scene->room = room;
  scene->note = "L-shaped corridor";
}

std::vector<Segment> LotSegments(Rng& rng, const Draw& d, int kind, bool reverse_in, double side) {
  const double car = Length(d.params);
  std::vector<Segment> segs;
  if (kind == 2) return ParallelSegments(rng, d);
  const double turn = kind == 0 ? 90 * rng.Uniform(0.95, 1.05) : rng.Uniform(40, 60);
  if (kind == 0 && reverse_in) {
    segs.push_back({1.0, {{rng.Uniform(-0.05, 0.05), rng.Uniform(1, 2) * car},
                          {-side * rng.Uniform(0.3, 0.8), rng.Uniform(0.3, 0.8) * car}}});
    segs.push_back({-1.0, {{side * rng.Uniform(0.8, 1.0), 3 * car, turn * kDeg},
                           {0.0, rng.Uniform(0.3, 0.8) * car, 0.0, true}}});
  } else {
    // Backing out of a first spot, then forward into the slot.
    segs.push_back({-1.0, {{rng.Uniform(-0.3, 0.3), rng.Uniform(0.3, 1.0) * car}}});
    segs.push_back({1.0, {{rng.Uniform(-0.05, 0.05), rng.Uniform(0.5, 2) * car},
                          {side * rng.Uniform(0.8, 1.0), 3 * car, turn * kDeg},
                          {0.0, rng.Uniform(0.4, 0.9) * car, 0.0, true}}});
  }
  return segs;
}

// A row of parked cars with the goal's slot among them, the end of the slot,
// and the row across the aisle.
void LotScene(Rng& rng, const Draw& d, const Swept& sw, int kind, bool reverse_in, Scene* scene) {
  const double reach = 20 * Length(d.params);
  const double tol = 1e-4 * d.margin;
  const double pl = rng.Uniform(4.2, 5.0), pw = rng.Uniform(1.7, 1.9);
  if (kind == 2) {
    ParallelScene(rng, d, sw, pl, pw, scene);
    if (scene->room.empty()) return;
    scene->note = "parallel slot in a parking lot";
    return;
  }
  const Pose& g = sw.car_poses.back();
  const Frame gf = PoseFrame(g);
  const Footprint fp = Vehicle(d.params).BodyFootprint(0);
  const Vec2 center = gf.World(0.5 * (fp.front - fp.rear), 0);
  const double row_angle = sw.car_poses.front().heading;  // along the aisle
  const Vec2 row = Vec2(std::cos(row_angle), std::sin(row_angle));
  const double across = std::abs(std::sin(g.heading - row_angle));
  const double gap = rng.Uniform(0.5, 1.5);  // slot clearance
  const double pitch = (d.params.width + gap) / std::max(across, 0.3);
  std::vector<Named> obstacles;
  for (int k : {-3, -2, -1, 1, 2, 3}) {
    const Vec2 c = center + k * pitch * row;
    Named car{"parked_" + std::string(k < 0 ? "m" : "p") + std::to_string(std::abs(k)),
              {Frame{c, g.heading}.Box(-pl / 2, pl / 2, -pw / 2, pw / 2)}};
    if (!Clear(sw, car.pieces, Vec2::Zero(), d.margin * 1.25)) {
      if (!Slide(sw, {&car}, (k > 0 ? 1.0 : -1.0) * row, Tight(rng, d), reach, tol)) return;
    }
    obstacles.push_back(car);
  }
  // The end of the slot: a curb beyond the parked car's leading end.
  const double into = reverse_in ? -1.0 : 1.0;
  Named end{"slot_end", {gf.Box(into > 0 ? 0 : -0.3, into > 0 ? 0.3 : 0, -pitch, pitch)}};
  if (!Slide(sw, {&end}, gf.Dir(into, 0), Tight(rng, d), reach, tol)) return;
  obstacles.push_back(end);
  // The row across the aisle, slid as one toward the aisle.
  const Vec2 normal(-row.y(), row.x());
  const double toward = normal.dot(sw.car_poses.front().position - center) >= 0 ? 1.0 : -1.0;
  std::vector<Named> opposite;
  for (int k = -3; k <= 3; ++k) {
    const Vec2 c = center + k * pitch * row;
    opposite.push_back({"across_" + std::to_string(k + 4), {Frame{c, g.heading}.Box(-pl / 2, pl / 2, -pw / 2, pw / 2)}});
  }
  std::vector<Named*> group;
  for (Named& n : opposite) group.push_back(&n);
  if (!Slide(sw, group, toward * normal, Tight(rng, d), reach, tol)) return;
  obstacles.insert(obstacles.end(), opposite.begin(), opposite.end());
  scene->obstacles = obstacles;
  scene->room = RoomAround(sw, Frame{center, row_angle}, {Loose(rng, d), Loose(rng, d), Loose(rng, d), Loose(rng, d)},
                           scene->obstacles);
  scene->note = kind == 0 ? (reverse_in ? "perpendicular slot, reversing in" : "perpendicular slot, forward in")
                          : "angled slot";
}

std::vector<Segment> ClutteredSegments(Rng& rng, const VehicleParams& p) {
  const double total = TotalLength(p);
  std::vector<Segment> segs;
  const int count = rng.Int(2, 4);
  double dir = rng.Sign();
  for (int i = 0; i < count; ++i, dir = -dir) {
    Segment s{dir, {}};
    const int pieces = rng.Int(1, 2);
    for (int k = 0; k < pieces; ++k) s.pieces.push_back({rng.Uniform(-1, 1), rng.Uniform(0.5, 1.0) * total});
    segs.push_back(s);
  }
  return segs;
}

// A convex polygon on an ellipse (points on an ellipse are in strictly
// convex position), or a non-convex L or T made of boxes.
Named RandomObstacle(Rng& rng, double size, const Vec2& c, int index) {
  const double rot = rng.Uniform(-M_PI, M_PI);
  const Frame f{c, rot};
  Named n;
  n.name = "clutter_" + std::to_string(index);
  if (rng.Chance(0.6)) {
    const int m = rng.Int(3, 7);
    const double a = size * rng.Uniform(0.3, 0.7), b = size * rng.Uniform(0.2, 0.5);
    std::vector<double> angles;
    const double spacing = 2 * M_PI / m;
    for (int i = 0; i < m; ++i) angles.push_back(i * spacing + rng.Uniform(0, 0.5 * spacing));
    Poly p;
    for (double t : angles) p.push_back(f.World(a * std::cos(t), b * std::sin(t)));
    n.pieces.push_back(p);
  } else {
    const double arm = size * rng.Uniform(0.5, 0.9), w = size * rng.Uniform(0.15, 0.3);
    n.pieces.push_back(f.Box(-arm / 2, arm / 2, -w / 2, w / 2));
    if (rng.Chance(0.5)) {  // L
      n.pieces.push_back(f.Box(arm / 2 - w, arm / 2, w / 2, w / 2 + arm * rng.Uniform(0.4, 0.8)));
    } else {  // T
      n.pieces.push_back(f.Box(-w / 2, w / 2, w / 2, w / 2 + arm * rng.Uniform(0.4, 0.8)));
    }
  }
  return n;
}

bool Outside(const Poly& room, const std::vector<Poly>& pieces) {
  const ConvexPolygon r(room, "room");
  for (const Poly& piece : pieces) {
    if (SignedDistance(ConvexPolygon(piece, "obstacle"), r) <= 0) return false;
  }
  return true;
}

// `count` random obstacles (RandomObstacle, of size_lo to size_hi car lengths) slid
// against the witness from beside a random sample of the car or the last
// body: the first to a tight clearance, the others to 1.25 to `loose`
// margins. One outside the room is no obstacle at all: left out. Named
// `prefix`<i> when a prefix is given. False when `first_required` and the
// first could not be placed (then nothing more is drawn).
bool ScatterObstacles(Rng& rng, const Draw& d, const Swept& sw, int count, double size_lo, double size_hi,
                      double loose, const std::string& prefix, bool first_required, Scene* scene) {
  const double reach = 10 * TotalLength(d.params);
  const double tol = 1e-4 * d.margin;
  const int samples = static_cast<int>(sw.car_poses.size());
  for (int i = 0; i < count; ++i) {
    const int k = rng.Int(0, samples - 1);
    const Pose& p = rng.Chance(0.5) ? sw.car_poses[k] : sw.last_poses[k];
    const double side = rng.Sign();
    const double ang = p.heading + side * M_PI / 2 + rng.Uniform(-1, 1);
    const Vec2 dir(std::cos(ang), std::sin(ang));
    Named o = RandomObstacle(rng, rng.Uniform(size_lo, size_hi) * Length(d.params), p.position, i + 1);
    if (!prefix.empty()) o.name = prefix + std::to_string(i + 1);
    const double c = i == 0 ? Tight(rng, d) : d.margin * rng.Uniform(1.25, loose);
    if (Slide(sw, {&o}, dir, c, reach, tol) && !Outside(scene->room, o.pieces)) {
      scene->obstacles.push_back(o);
    } else if (i == 0 && first_required) {
      return false;
    }
  }
  return true;
}

// Random convex and non-convex obstacles slid against a random witness, in a
// room with space for them.
void ClutteredScene(Rng& rng, const Draw& d, const Swept& sw, Scene* scene) {
  const double car = Length(d.params);
  const Frame f = PoseFrame(sw.car_poses.front());
  scene->room = RoomAround(sw, f, {rng.Uniform(0.3, 1.0) * car, rng.Uniform(0.3, 1.0) * car,
                                   rng.Uniform(0.3, 1.0) * car, rng.Uniform(0.3, 1.0) * car});
  ScatterObstacles(rng, d, sw, rng.Int(6, 12), 0.5, 1.5, 4.0, "", false, scene);
  if (scene->obstacles.empty()) scene->room.clear();
  scene->note = "cluttered";
}

// Long drives in an open yard: an L turn, a U turn or a lane change,
// forward, each ending straight (every jackknife settled), with a chance of
// a reverse leg after it (steered by the stabilizing cascade with
// trailers). Paths of 3 to 15 vehicle lengths (9 to 52 wheelbases, median
// 22, on 40 instances of seed 2026; a turn at a small steering limit is a
// wide arc), where the rooms of the other families hold 1 to 3.
std::vector<Segment> OpenSegments(Rng& rng, const VehicleParams& p, std::string* kind) {
  const double total = TotalLength(p);
  std::vector<Segment> segs;
  Segment forward{1.0, {}};
  forward.pieces.push_back({0.0, rng.Uniform(0.5, 2.0) * total});
  const double sign = rng.Sign();
  const double r = rng.Uniform(0, 1);
  if (r < 0.4) {
    *kind = "L turn";
    forward.pieces.push_back({sign * rng.Uniform(0.3, 1.0), 20 * total, rng.Uniform(60, 120) * kDeg});
  } else if (r < 0.7) {
    *kind = "U turn";
    forward.pieces.push_back({sign * rng.Uniform(0.5, 1.0), 30 * total, rng.Uniform(150, 200) * kDeg});
  } else {
    *kind = "lane change";
    const double kappa = rng.Uniform(0.2, 0.7), turn = rng.Uniform(15, 40) * kDeg;
    forward.pieces.push_back({sign * kappa, 10 * total, turn});
    forward.pieces.push_back({0.0, rng.Uniform(0.0, 1.0) * total});
    forward.pieces.push_back({-sign * kappa, 10 * total, turn});
  }
  forward.pieces.push_back({0.0, rng.Uniform(1.0, 2.5) * total, 0.0, true});
  segs.push_back(forward);
  if (rng.Chance(0.3)) {
    segs.push_back({-1.0, {{rng.Uniform(-0.5, 0.5), rng.Uniform(0.5, 1.5) * total}, {0.0, 0.5 * total, 0.0, true}}});
  }
  return segs;
}

// A yard with room to spare (half a vehicle length to three lengths beyond
// the witness on each side) and one to four obstacles slid against it, the
// first one tight.
void OpenScene(Rng& rng, const Draw& d, const Swept& sw, const std::string& kind, Scene* scene) {
  const double total = TotalLength(d.params);
  const Frame f = PoseFrame(sw.car_poses.front());
  scene->room = RoomAround(sw, f, {rng.Uniform(0.5, 3.0) * total, rng.Uniform(0.5, 3.0) * total,
                                   rng.Uniform(0.5, 3.0) * total, rng.Uniform(0.5, 3.0) * total});
  if (!ScatterObstacles(rng, d, sw, rng.Int(1, 4), 0.5, 2.0, 6.0, "yard_", true, scene)) {
    scene->room.clear();  // no tight obstacle: draw again
    return;
  }
  scene->note = "open yard, " + kind;
}

// Turning round in a street, as a driver does it: wheels turned at rest,
// then forward at nearly full lock until the car's front comes to the far
// side of a band across the street, the wheels turned the other way, back
// until its rear comes to the near side, and so on (a three-, five- or
// nine-point turn, as many moves as the band's width needs) until the car
// has turned by 165-180 deg; then the wheels straightened and a short
// straight. The band is 1.1-1.7 car lengths wide, the car starting in its
// lane 0.2-0.6 m off the near side. Empty when the car is stuck (a move of
// under a twentieth of a wheelbase) or not round in nine moves.
struct Street {
  double side = 1.0;  // +1: turning left (the far side on the car's left)
  double lo = 0.0, hi = 0.0;  // the band, across the start's heading, times side
  double kappa = 1.0;
  double first = 0.0, straight = 0.0;
  double turn = M_PI;
};

Street DrawStreet(Rng& rng, const Draw& d) {
  const double car = Length(d.params);
  Street st;
  st.side = rng.Sign();
  st.lo = -(0.5 * d.params.width + rng.Uniform(0.2, 0.6));
  st.hi = st.lo + rng.Uniform(1.1, 1.7) * car;
  st.kappa = rng.Uniform(0.9, 1.0);
  st.first = rng.Uniform(0.0, 0.5) * car;
  st.straight = rng.Uniform(0.2, 0.8) * car;
  st.turn = rng.Uniform(165, 180) * kDeg;
  return st;
}

std::optional<Witness> DriveStreet(const Vehicle& v, const Draw& d, const Street& st, double h, int* moves) {
  const Frame f{d.start.head<2>(), d.start[StateIndex::Heading(0)]};
  const double h0 = d.start[StateIndex::Heading(0)];
  std::vector<Pose> poses;
  // The footprint's extent across the street, times side.
  auto across = [&](const Eigen::VectorXd& x, double* lo, double* hi) {
    v.BodyPoses(x, &poses, nullptr);
    *lo = std::numeric_limits<double>::infinity();
    *hi = -*lo;
    for (const Vec2& c : FootprintCorners(poses[0], v.BodyFootprint(0))) {
      const double y = st.side * f.Local(c).y();
      *lo = std::min(*lo, y);
      *hi = std::max(*hi, y);
    }
  };
  auto turned_round = [&](const Eigen::VectorXd& x) { return st.side * (x[StateIndex::Heading(0)] - h0) >= st.turn; };
  auto at_side = [&](const Eigen::VectorXd& x, double direction) {
    double lo = 0, hi = 0;
    across(x, &lo, &hi);
    return direction > 0 ? hi >= st.hi : lo <= st.lo;
  };
  const double car = Length(d.params);
  Witness w = Begin(d);
  if (st.first > 0 && !Extend(v, d, {1.0, {{0.0, st.first}}}, h, &w)) return std::nullopt;
  double direction = -1.0;
  *moves = 0;
  while (!turned_round(w.states.back())) {
    if (++*moves > 9) return std::nullopt;
    direction = -direction;
    const Eigen::Vector2d from = w.states.back().head<2>();
    auto until = [&, direction](const Eigen::VectorXd& x) { return turned_round(x) || at_side(x, direction); };
    Piece swing{direction * st.side * st.kappa, 0.0, 0.0, false, true, nullptr};
    Piece arc{direction * st.side * st.kappa, 3 * car, 0.0, false, false, until};
    if (!Extend(v, d, {direction, {swing, arc}}, h, &w)) return std::nullopt;
    if ((w.states.back().head<2>() - from).norm() < 0.05 * d.params.wheelbase) return std::nullopt;
  }
  Piece straighten{0.0, 0.0, 0.0, false, true, nullptr};
  Piece straight{0.0, st.straight, 0.0, false, false, [&, direction](const Eigen::VectorXd& x) {
                   return at_side(x, direction);
                 }};
  if (!Extend(v, d, {direction, {straighten, straight}}, h, &w)) return std::nullopt;
  return w;
}

// A street along the start's heading: a kerb each side slid to a tight
// clearance (the width is what the witness's turn needs), open 0.3-1.5 car
// lengths beyond the witness at each end, or closed by a tight end wall
// ahead (a dead end).
void StreetScene(Rng& rng, const Draw& d, const Swept& sw, int moves, bool dead_end, Scene* scene) {
  const double car = Length(d.params);
  const double reach = 10 * car;
  const double tol = 1e-4 * d.margin;
  const Frame f = PoseFrame(sw.car_poses.front());
  const Aabb ext = LocalBox(sw, f);
  const double thick = 6 * d.margin;
  const double behind = rng.Uniform(0.3, 1.5) * car, ahead = rng.Uniform(0.3, 1.5) * car;
  Named left{"left_kerb", {f.Box(ext.x0 - behind - car, ext.x1 + ahead + car, 0, thick)}};
  Named right{"right_kerb", {f.Box(ext.x0 - behind - car, ext.x1 + ahead + car, -thick, 0)}};
  if (!Slide(sw, {&left}, f.Dir(0, 1), Tight(rng, d), reach, tol) ||
      !Slide(sw, {&right}, f.Dir(0, -1), Tight(rng, d), reach, tol)) {
    return;
  }
  scene->obstacles = {left, right};
  if (dead_end) {
    Named end{"end_wall", {f.Box(0, thick, ext.y0 - car, ext.y1 + car)}};
    if (!Slide(sw, {&end}, f.Dir(1, 0), Tight(rng, d), reach, tol)) return;
    scene->obstacles.push_back(end);
  }
  scene->room = RoomAround(sw, f, {behind, dead_end ? Loose(rng, d) : ahead, Loose(rng, d), Loose(rng, d)},
                           scene->obstacles);
  scene->note = std::to_string(moves) + "-point turn" +
                (dead_end ? ", dead end" : "");
}

// ---------------------------------------------------------------------------
// Writing.

std::string Num(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

// The shortest decimal that reads back as the same double.
std::string Exact(double v) {
  char buf[64];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string PolygonYaml(const Poly& p, int decimals) {
  std::string s = "[";
  for (size_t i = 0; i < p.size(); ++i) {
    s += (i ? ", [" : "[") + Num(p[i].x(), decimals) + ", " + Num(p[i].y(), decimals) + "]";
  }
  return s + "]";
}

std::string StateYaml(const Eigen::VectorXd& x, int bodies) {
  std::string s = "{x: " + Exact(x[StateIndex::kX]) + ", y: " + Exact(x[StateIndex::kY]) +
                  ", steer: " + Exact(x[StateIndex::kSteer] / kDeg) + ", heading: [";
  for (int b = 0; b < bodies; ++b) s += (b ? ", " : "") + Exact(x[StateIndex::Heading(b)] / kDeg);
  return s + "]}";
}

std::string Yaml(const std::string& name, const Draw& d, const Scene& scene, const Witness& w, int index,
                 std::uint64_t seed, const std::string& asked) {
  const VehicleParams& p = d.params;
  const int n = static_cast<int>(p.trailers.size());
  const int q = d.decimals;
  std::ostringstream y;
  y << "# Generated by `cartrailer generate " << asked << "` (instance " << index << ", seed " << seed
    << "): " << d.family << " (" << scene.note << "), " << n << " trailer(s).\n"
    << "# Feasible by construction: a witness path within the limits keeps the clearance\n"
    << "# margin from every wall and obstacle (docs/benchmark.md); it is not in this file.\n"
    << "name: " << name << "\n"
    << "units: {length: " << d.unit << ", angle: degree}\n\n"
    << "vehicle:\n"
    << "  wheelbase: " << Num(p.wheelbase, q) << "\n"
    << "  length: " << Num(Length(p), q) << "\n"
    << "  width: " << Num(p.width, q) << "\n"
    << "  rear_overhang: " << Num(p.rear_overhang, q) << "\n";
  if (n == 0) {
    y << "  trailers: []\n";
  } else {
    y << "  trailers:\n";
    for (const TrailerParams& t : p.trailers) {
      y << "    - {hitch_offset: " << Num(t.hitch_offset, q) << ", hitch_to_axle: " << Num(t.hitch_to_axle, q)
        << ", length: " << Num(t.hitch_to_axle + t.rear_overhang, q) << ", width: " << Num(t.width, q) << "}\n";
    }
  }
  y << "\nstart: " << StateYaml(w.states.front(), n + 1) << "\n"
    << "goal:  " << StateYaml(w.states.back(), n + 1) << "\n\n"
    << "limits:\n"
    << "  steer: " << Num(d.steer_limit / kDeg, 2) << "\n";
  if (n > 0) {
    y << "  jackknife: [";
    for (int i = 0; i < n; ++i) y << (i ? ", " : "") << Num(d.jackknife_limits[i] / kDeg, 2);
    y << "]\n";
  }
  y << "\nroom: {polygon: " << PolygonYaml(scene.room, q) << "}\n\n";
  if (scene.obstacles.empty()) {
    y << "obstacles: []\n";
  } else {
    y << "obstacles:\n";
    for (const Named& o : scene.obstacles) {
      y << "  - name: " << o.name << "\n";
      if (o.pieces.size() == 1) {
        y << "    polygon: " << PolygonYaml(o.pieces[0], q) << "\n";
      } else {
        y << "    pieces:\n";
        for (const Poly& piece : o.pieces) y << "      - polygon: " << PolygonYaml(piece, q) << "\n";
      }
    }
  }
  y << "\nplanner:\n  clearance_margin: " << Num(d.margin, 3) << "\n";
  return y.str();
}

// Rounds polygons as they will be written, so the check sees the file's.
void QuantizeScene(Scene* s, int decimals) {
  for (Vec2& p : s->room) p = Vec2(Quantize(p.x(), decimals), Quantize(p.y(), decimals));
  for (Named& o : s->obstacles) {
    for (Poly& piece : o.pieces) {
      for (Vec2& p : piece) p = Vec2(Quantize(p.x(), decimals), Quantize(p.y(), decimals));
    }
  }
}

Eigen::VectorXd Column(const Eigen::MatrixXd& m, int k) { return m.col(k); }
Eigen::VectorXd Column(const std::vector<Eigen::VectorXd>& m, int k) { return m[k]; }

// Largest displacement of a footprint corner between consecutive samples.
template <typename States>
double MaxSampleMotion(const Vehicle& v, const States& states, int count) {
  double worst = 0;
  std::vector<Pose> p0, p1;
  for (int k = 0; k + 1 < count; ++k) {
    v.BodyPoses(Column(states, k), &p0, nullptr);
    v.BodyPoses(Column(states, k + 1), &p1, nullptr);
    for (int b = 0; b < v.num_bodies(); ++b) {
      const auto c0 = FootprintCorners(p0[b], v.BodyFootprint(b));
      const auto c1 = FootprintCorners(p1[b], v.BodyFootprint(b));
      for (int i = 0; i < 4; ++i) worst = std::max(worst, (c1[i] - c0[i]).norm());
    }
  }
  return worst;
}

double MaxSampleMotion(const Vehicle& v, const std::vector<Eigen::VectorXd>& states) {
  return MaxSampleMotion(v, states, static_cast<int>(states.size()));
}
double MaxSampleMotion(const Vehicle& v, const Eigen::MatrixXd& states) {
  return MaxSampleMotion(v, states, static_cast<int>(states.cols()));
}

struct Attempt {
  Draw draw;
  Witness witness;
  Scene scene;
};

// One draw of a concrete family; empty when the witness broke a limit or the
// scene could not be placed.
// `variant` in [0, 1) picks the family's variant (straight or L corridor,
// the kind of parking slot); it is drawn once per instance so that the
// variants that fail more draws are not under-represented.
std::optional<Attempt> TryFamily(Rng& rng, const std::string& family, double variant) {
  Attempt a;
  Draw& d = a.draw;
  d.family = family;
  if (FullSizeCar(family)) {
    d.unit = "meter";
    d.unit_length = 1.0;
    d.decimals = 5;
  }
  DrawVehicle(rng, TrailerCount(rng, family), &d);
  const Vehicle v(d.params);
  const double span = 4 * TotalLength(d.params);
  d.start = Eigen::VectorXd::Zero(v.state_dim());
  d.start[StateIndex::kX] = Quantize(rng.Uniform(-span, span), d.decimals);
  d.start[StateIndex::kY] = Quantize(rng.Uniform(-span, span), d.decimals);
  const double heading = Quantize(rng.Uniform(-180, 180), 2) * kDeg;
  for (int b = 0; b < v.num_bodies(); ++b) d.start[StateIndex::Heading(b)] = heading;

  std::vector<Segment> segs;
  int lot_kind = 0;
  bool reverse_in = false, l_shaped = false;
  std::string open_kind;
  Street street;
  int street_moves = 0;
  if (family == "parallel_park") segs = ParallelSegments(rng, d);
  else if (family == "dock") segs = DockSegments(rng, d.params);
  else if (family == "corridor") segs = CorridorSegments(rng, d.params, l_shaped = variant < 0.5);
  else if (family == "parking_lot") {
    lot_kind = variant < 0.4 ? 0 : (variant < 0.7 ? 1 : 2);
    reverse_in = lot_kind == 0 && rng.Chance(0.5);
    segs = LotSegments(rng, d, lot_kind, reverse_in, rng.Sign());
  } else if (family == "open") segs = OpenSegments(rng, d.params, &open_kind);
  else if (family == "street") street = DrawStreet(rng, d);
  else segs = ClutteredSegments(rng, d.params);

  // Samples 1/25 of the margin apart, or closer until no footprint corner
  // moves more than a tenth of the margin between samples.
  auto drive = [&](double h) {
    return family == "street" ? DriveStreet(v, d, street, h, &street_moves) : Drive(v, d, segs, h);
  };
  double h = 0.04 * d.margin;
  std::optional<Witness> w = drive(h);
  if (!w) return std::nullopt;
  const double motion = MaxSampleMotion(v, w->states);
  if (motion > 0.1 * d.margin) {
    w = drive(h * 0.09 * d.margin / motion);
    if (!w) return std::nullopt;
  }
  a.witness = std::move(*w);
  const Swept sw = Sweep(v, a.witness);
  if (family == "parallel_park") ParallelScene(rng, d, sw, Length(d.params) * rng.Uniform(0.9, 1.2), d.params.width, &a.scene);
  else if (family == "dock") DockScene(rng, d, sw, &a.scene);
  else if (family == "corridor") CorridorScene(rng, d, sw, l_shaped, &a.scene);
  else if (family == "parking_lot") LotScene(rng, d, sw, lot_kind, reverse_in, &a.scene);
  else if (family == "open") OpenScene(rng, d, sw, open_kind, &a.scene);
  else if (family == "street") StreetScene(rng, d, sw, street_moves, rng.Chance(0.35), &a.scene);
  else ClutteredScene(rng, d, sw, &a.scene);
  if (a.scene.room.empty()) return std::nullopt;
  // An obstacle wholly outside the room is no obstacle at all.
  std::vector<Named> inside;
  for (Named& o : a.scene.obstacles) {
    if (!Outside(a.scene.room, o.pieces)) inside.push_back(std::move(o));
  }
  a.scene.obstacles = std::move(inside);
  QuantizeScene(&a.scene, d.decimals);
  return a;
}

}  // namespace

const std::vector<std::string>& GeneratorFamilies() {
  // (mixed draws from the first five: "open" and "street", added after it,
  // leave every mixed instance of a seed as it was)
  static const std::vector<std::string> families = {"parallel_park", "dock", "corridor", "parking_lot",
                                                    "cluttered", "mixed", "open", "street"};
  return families;
}

GeneratedScenario GenerateScenario(const std::string& family, int index, std::uint64_t seed) {
  const auto& families = GeneratorFamilies();
  if (std::find(families.begin(), families.end(), family) == families.end()) {
    throw Error("generate: unknown family '" + family +
                "'; use parallel_park, dock, corridor, parking_lot, cluttered, mixed, open or street");
  }
  if (index < 0) throw Error("generate: index = " + std::to_string(index) + " must be >= 0");
  Rng rng(SplitMix(SplitMix(seed) ^ HashName(family) ^ SplitMix(static_cast<std::uint64_t>(index) + 1)));
  const std::string name = family + "_" + std::to_string(index);
  const std::string drawn = family == "mixed" ? families[rng.Int(0, 4)] : family;
  const double variant = rng.Uniform(0, 1);
  for (int attempt = 1; attempt <= 500; ++attempt) {
    std::optional<Attempt> a = TryFamily(rng, drawn, variant);
    if (!a) continue;
    GeneratedScenario g;
    g.name = name;
    g.family = family;
    g.drawn_family = drawn;
    g.length_unit = a->draw.unit;
    g.unit_length = a->draw.unit_length;
    g.yaml = Yaml(name, a->draw, a->scene, a->witness, index, seed, family);
    g.attempts = attempt;
    g.clearance_margin = a->draw.margin * g.unit_length;
    g.steer_tightening = a->draw.steer_tightening;
    g.jackknife_tightening = a->draw.jackknife_tightening;
    const int n = static_cast<int>(a->witness.states.size());
    g.witness.resize(a->witness.states.front().size(), n);
    for (int k = 0; k < n; ++k) {
      g.witness.col(k) = a->witness.states[k];
      g.witness.col(k).head(2) *= g.unit_length;
    }
    // The exact checks, on the scenario as the planner will load it.
    Scenario s;
    try {
      s = ParseScenario(g.yaml, name + ".yaml");
    } catch (const Error&) {
      continue;  // a start or goal too close to a wall (rounding): draw again
    }
    const PathCheck c = CheckPath(s.problem, g.witness);
    const double m = s.problem.clearance_margin;
    g.max_sample_motion = MaxSampleMotion(s.problem.vehicle, g.witness);
    if (c.collided || c.min_clearance < m + g.max_sample_motion || c.min_clearance > 3 * m ||
        c.steer_excess > 0 || c.jackknife_excess > 0 || g.max_sample_motion > 0.1 * m) {
      continue;
    }
    return g;
  }
  throw Error("generate: no feasible " + family + " instance in 500 draws for index " + std::to_string(index) +
              " (seed " + std::to_string(seed) + "); try another seed");
}

std::string WitnessCsv(const GeneratedScenario& g) {
  std::ostringstream out;
  const int dim = static_cast<int>(g.witness.rows());
  out << "s,x,y,steer";
  for (int b = 0; b < dim - 3; ++b) out << ",heading" << b;
  out << "\n";
  double s = 0;
  char buf[64];
  for (int k = 0; k < g.witness.cols(); ++k) {
    if (k > 0) s += (g.witness.col(k).head(2) - g.witness.col(k - 1).head(2)).norm() / g.unit_length;
    std::snprintf(buf, sizeof buf, "%.10g", s);
    out << buf;
    for (int i = 0; i < dim; ++i) {
      const double v = i < 2 ? g.witness(i, k) / g.unit_length : g.witness(i, k);
      std::snprintf(buf, sizeof buf, ",%.10g", v);
      out << buf;
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace cartrailer::io
