#include "cartrailer/model/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "cartrailer/model/error.h"

namespace cartrailer {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

Eigen::Vector2d Perp(const Eigen::Vector2d& a) { return {-a.y(), a.x()}; }

double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// Body-frame corners, counter-clockwise from front-right.
std::array<Eigen::Vector2d, 4> LocalCorners(const Footprint& fp) {
  const double h = 0.5 * fp.width;
  return {Eigen::Vector2d(fp.front, -h), Eigen::Vector2d(fp.front, h),
          Eigen::Vector2d(-fp.rear, h), Eigen::Vector2d(-fp.rear, -h)};
}

// Largest separating-axis gap between polygons a and b over a's edge normals.
double AxisGapFrom(const ConvexPolygon& a, const ConvexPolygon& b) {
  double best = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < a.size(); ++i) {
    const Eigen::Vector2d n = a.EdgeNormal(i);
    const double d = a.EdgeOffset(i);
    double lo = std::numeric_limits<double>::infinity();
    for (const auto& v : b.vertices()) lo = std::min(lo, n.dot(v));
    best = std::max(best, lo - d);
  }
  return best;
}

}  // namespace

ConvexPolygon::ConvexPolygon(std::vector<Eigen::Vector2d> vertices, const std::string& field) {
  const int n = static_cast<int>(vertices.size());
  if (n < 3) {
    std::ostringstream m;
    m << field << ": a polygon needs at least 3 vertices, got " << n;
    throw Error(m.str());
  }
  for (int i = 0; i < n; ++i) {
    if (!vertices[i].allFinite()) {
      std::ostringstream m;
      m << field << ": vertex " << i << " is not finite; give numbers";
      throw Error(m.str());
    }
  }
  // Orientation and tolerances from coordinates relative to the first
  // vertex: they depend on the polygon's size, not on how far it is from the
  // origin (a box at 4.5e9 m is as convex as one at 0).
  const Eigen::Vector2d origin = vertices[0];
  double area2 = 0;
  for (int i = 0; i < n; ++i) area2 += Cross(vertices[i] - origin, vertices[(i + 1) % n] - origin);
  const bool reversed = area2 < 0;
  if (reversed) std::reverse(vertices.begin(), vertices.end());
  // Messages number the vertices as given.
  auto given = [&](int i) { return reversed ? n - 1 - i : i; };
  double scale = 0;
  for (const auto& v : vertices) scale = std::max(scale, (v - origin).cwiseAbs().maxCoeff());
  const double eps = 1e-12 * std::max(1.0, scale * scale);
  // Repeated points first: at one, the convexity test below would see a
  // zero turn and blame the convexity.
  for (int i = 0; i < n; ++i) {
    if ((vertices[(i + 1) % n] - vertices[i]).norm() <= 1e-12 * std::max(1.0, scale)) {
      std::ostringstream m;
      const int a = given(i), b = given((i + 1) % n);
      m << field << ": vertices " << std::min(a, b) << " and " << std::max(a, b)
        << " coincide; remove the repeated point";
      throw Error(m.str());
    }
  }
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = vertices[i];
    const Eigen::Vector2d& b = vertices[(i + 1) % n];
    const Eigen::Vector2d& c = vertices[(i + 2) % n];
    const double turn = Cross(b - a, c - b);
    if (std::abs(turn) <= eps) {
      std::ostringstream m;
      m << field << ": vertex " << given((i + 1) % n)
        << " lies on the straight line through its neighbours; remove it (a vertex must turn the outline)";
      throw Error(m.str());
    }
    if (turn < 0) {
      std::ostringstream m;
      m << field << ": the polygon is not strictly convex at vertex " << given((i + 1) % n)
        << " (or is self-intersecting); split it into convex pieces";
      throw Error(m.str());
    }
  }
  // A strictly convex turn at every vertex with total turning 2 pi: check the
  // winding number to reject star-shaped self-intersections.
  double turning = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d e0 = vertices[(i + 1) % n] - vertices[i];
    const Eigen::Vector2d e1 = vertices[(i + 2) % n] - vertices[(i + 1) % n];
    turning += std::atan2(Cross(e0, e1), e0.dot(e1));
  }
  if (std::abs(turning - 2 * M_PI) > 1e-6) {
    throw Error(field + ": the polygon winds more than once (self-intersecting); give its "
                        "vertices in order around the boundary");
  }
  vertices_ = std::move(vertices);
  CacheEdges();
}

ConvexPolygon ConvexPolygon::Box(double x0, double x1, double y0, double y1,
                                 const std::string& field) {
  if (!(std::isfinite(x0) && std::isfinite(x1) && std::isfinite(y0) && std::isfinite(y1))) {
    throw Error(field + ": box bounds must be finite numbers");
  }
  if (!(x1 > x0) || !(y1 > y0)) {
    std::ostringstream m;
    m << field << ": box x: [" << x0 << ", " << x1 << "], y: [" << y0 << ", " << y1
      << "] is empty; give each interval as [low, high] with low < high";
    throw Error(m.str());
  }
  return ConvexPolygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, field);
}

void ConvexPolygon::CacheEdges() {
  const int n = size();
  normals_.resize(n);
  offsets_.resize(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d e = vertices_[(i + 1) % n] - vertices_[i];
    normals_[i] = Eigen::Vector2d(e.y(), -e.x()).normalized();
    offsets_[i] = normals_[i].dot(vertices_[i]);
  }
}

bool ConvexPolygon::Contains(const Eigen::Vector2d& p) const {
  for (int i = 0; i < size(); ++i) {
    if (EdgeNormal(i).dot(p) > EdgeOffset(i)) return false;
  }
  return true;
}

ConvexPolygon ConvexPolygon::Translated(const Eigen::Vector2d& offset) const {
  ConvexPolygon out = *this;
  for (auto& v : out.vertices_) v += offset;
  out.CacheEdges();
  return out;
}

ConvexPolygon ConvexPolygon::Rotated(double angle) const {
  ConvexPolygon out = *this;
  const Eigen::Rotation2Dd turn(angle);
  for (auto& v : out.vertices_) v = turn * v;
  out.CacheEdges();
  return out;
}

ConvexPolygon ConvexPolygon::Scaled(double factor) const {
  ConvexPolygon out = *this;
  for (auto& v : out.vertices_) v *= factor;
  out.CacheEdges();
  return out;
}

std::array<Eigen::Vector2d, 4> FootprintCorners(const Pose& pose, const Footprint& fp) {
  std::array<Eigen::Vector2d, 4> c = LocalCorners(fp);
  const double ch = std::cos(pose.heading), sh = std::sin(pose.heading);
  for (auto& v : c) v = pose.position + Eigen::Vector2d(ch * v.x() - sh * v.y(), sh * v.x() + ch * v.y());
  return c;
}

ConvexPolygon FootprintPolygon(const Pose& pose, const Footprint& fp) {
  const auto c = FootprintCorners(pose, fp);
  return ConvexPolygon({c.begin(), c.end()}, "footprint");
}

void FootprintPolygon(const Pose& pose, const Footprint& fp, ConvexPolygon* out) {
  const auto c = FootprintCorners(pose, fp);
  out->vertices_.assign(c.begin(), c.end());
  out->CacheEdges();
}

double FootprintGap(const Pose& pose, const Footprint& fp, const ConvexPolygon& polygon,
                    Eigen::RowVector3d* J_gap_pose) {
  return FootprintGap(pose, Eigen::Vector2d(std::cos(pose.heading), std::sin(pose.heading)), fp, polygon,
                      J_gap_pose);
}

double FootprintGap(const Pose& pose, const Eigen::Vector2d& axis, const Footprint& fp, const ConvexPolygon& polygon,
                    Eigen::RowVector3d* J_gap_pose) {
  const std::array<Eigen::Vector2d, 4> local = LocalCorners(fp);
  const double ch = axis.x(), sh = axis.y();
  std::array<Eigen::Vector2d, 4> arm;  // corner - position, world frame
  for (int k = 0; k < 4; ++k) {
    arm[k] = Eigen::Vector2d(ch * local[k].x() - sh * local[k].y(), sh * local[k].x() + ch * local[k].y());
  }
  double best = -std::numeric_limits<double>::infinity();
  Eigen::RowVector3d best_grad = Eigen::RowVector3d::Zero();
  // Axes of the polygon: gap = min_k n.(p + arm_k) - d.
  for (int i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d n = polygon.EdgeNormal(i);
    const double d = polygon.EdgeOffset(i);
    int kmin = 0;
    double lo = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 4; ++k) {
      const double v = n.dot(pose.position + arm[k]);
      if (v < lo) { lo = v; kmin = k; }
    }
    if (lo - d > best) {
      best = lo - d;
      best_grad << n.x(), n.y(), n.dot(Perp(arm[kmin]));
    }
  }
  // Axes of the footprint: outward normal m (body frame), support h.
  const double h = 0.5 * fp.width;
  const std::array<std::pair<Eigen::Vector2d, double>, 4> axes = {
      std::pair{Eigen::Vector2d(1, 0), fp.front}, std::pair{Eigen::Vector2d(0, 1), h},
      std::pair{Eigen::Vector2d(-1, 0), fp.rear}, std::pair{Eigen::Vector2d(0, -1), h}};
  for (const auto& [m, support] : axes) {
    const Eigen::Vector2d nb(ch * m.x() - sh * m.y(), sh * m.x() + ch * m.y());
    int jmin = 0;
    double lo = std::numeric_limits<double>::infinity();
    for (int j = 0; j < polygon.size(); ++j) {
      const double v = nb.dot(polygon.vertices()[j] - pose.position);
      if (v < lo) { lo = v; jmin = j; }
    }
    if (lo - support > best) {
      best = lo - support;
      const Eigen::Vector2d r = polygon.vertices()[jmin] - pose.position;
      best_grad << -nb.x(), -nb.y(), Perp(nb).dot(r);
    }
  }
  if (J_gap_pose) *J_gap_pose = best_grad;
  return best;
}

double FootprintOutside(const Pose& pose, const Footprint& fp, const ConvexPolygon& room,
                        Eigen::RowVector3d* J_out_pose) {
  return FootprintOutside(pose, Eigen::Vector2d(std::cos(pose.heading), std::sin(pose.heading)), fp, room,
                          J_out_pose);
}

double FootprintOutside(const Pose& pose, const Eigen::Vector2d& axis, const Footprint& fp, const ConvexPolygon& room,
                        Eigen::RowVector3d* J_out_pose) {
  const std::array<Eigen::Vector2d, 4> local = LocalCorners(fp);
  const double c = axis.x(), s = axis.y();
  std::array<Eigen::Vector2d, 4> arm;
  for (int k = 0; k < 4; ++k) {
    arm[k] = Eigen::Vector2d(c * local[k].x() - s * local[k].y(), s * local[k].x() + c * local[k].y());
  }
  double best = -std::numeric_limits<double>::infinity();
  Eigen::RowVector3d grad = Eigen::RowVector3d::Zero();
  for (int i = 0; i < room.size(); ++i) {
    const Eigen::Vector2d n = room.EdgeNormal(i);
    const double d = room.EdgeOffset(i);
    for (int k = 0; k < 4; ++k) {
      const double v = n.dot(pose.position + arm[k]) - d;
      if (v > best) {
        best = v;
        grad << n.x(), n.y(), n.dot(Perp(arm[k]));
      }
    }
  }
  if (J_out_pose) *J_out_pose = grad;
  return best;
}

double SignedDistance(const ConvexPolygon& a, const ConvexPolygon& b) {
  const double gap = std::max(AxisGapFrom(a, b), AxisGapFrom(b, a));
  if (gap <= 0) return gap;  // overlap: minus the exact penetration depth
  double d = std::numeric_limits<double>::infinity();
  for (int pass = 0; pass < 2; ++pass) {
    const ConvexPolygon& p = pass == 0 ? a : b;
    const ConvexPolygon& q = pass == 0 ? b : a;
    for (const auto& v : p.vertices()) {
      for (int i = 0; i < q.size(); ++i) {
        d = std::min(d, PointSegmentDistance(v, q.vertices()[i], q.vertices()[(i + 1) % q.size()]));
      }
    }
  }
  return d;
}

bool SignedDistanceAtLeast(const ConvexPolygon& a, const ConvexPolygon& b, double c) {
  // The gap along a separating axis is a lower bound of the distance; the
  // slack covers the rounding of either figure.
  const double slack = 1e-9 * std::max(1.0, std::abs(c));
  if (AxisGapFrom(a, b) >= c + slack || AxisGapFrom(b, a) >= c + slack) return true;
  return SignedDistance(a, b) >= c;
}

double ClearanceInside(const ConvexPolygon& body, const ConvexPolygon& room) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < room.size(); ++i) {
    const Eigen::Vector2d n = room.EdgeNormal(i);
    const double d = room.EdgeOffset(i);
    for (const auto& v : body.vertices()) best = std::min(best, d - n.dot(v));
  }
  return best;
}

}  // namespace cartrailer
