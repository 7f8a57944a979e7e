#pragma once
// Planar convex geometry for the footprints, the room and the obstacles.
//
// The collision measure is the separating-axis gap between two convex
// polygons: the largest, over the edge normals of both, of the gap between
// their projections. It is negative exactly when the polygons overlap (then
// it is minus the penetration depth, which is exact for convex polygons), and
// when positive it is a lower bound on the true distance. So "gap >= margin"
// at a configuration proves a clearance of at least `margin` there.
#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "cartrailer/model/vehicle.h"

namespace cartrailer {

// A convex polygon with vertices in counter-clockwise order.
class ConvexPolygon {
 public:
  ConvexPolygon() = default;
  // Checks the vertices (at least 3, finite, strictly convex, no repeated
  // points) and orients them counter-clockwise. Throws Error naming `field`.
  ConvexPolygon(std::vector<Eigen::Vector2d> vertices, const std::string& field);
  // An axis-aligned box [x0, x1] x [y0, y1].
  static ConvexPolygon Box(double x0, double x1, double y0, double y1, const std::string& field);

  const std::vector<Eigen::Vector2d>& vertices() const { return vertices_; }
  int size() const { return static_cast<int>(vertices_.size()); }
  // Outward unit normal of edge i (from vertex i to vertex i+1); computed
  // once per polygon (the separating-axis tests ask for them at every node).
  const Eigen::Vector2d& EdgeNormal(int i) const { return normals_[i]; }
  // n_i . v for every v on edge i.
  double EdgeOffset(int i) const { return offsets_[i]; }
  bool Contains(const Eigen::Vector2d& p) const;
  ConvexPolygon Scaled(double factor) const;
  // Every vertex plus `offset`.
  ConvexPolygon Translated(const Eigen::Vector2d& offset) const;
  // Every vertex turned by `angle` (rad, counter-clockwise) about the origin.
  ConvexPolygon Rotated(double angle) const;

 private:
  friend void FootprintPolygon(const Pose& pose, const Footprint& fp, ConvexPolygon* out);
  void CacheEdges();
  std::vector<Eigen::Vector2d> vertices_;
  std::vector<Eigen::Vector2d> normals_;
  std::vector<double> offsets_;
};

// The four corners of a footprint placed at `pose`, counter-clockwise from
// the front-right corner.
std::array<Eigen::Vector2d, 4> FootprintCorners(const Pose& pose, const Footprint& fp);
ConvexPolygon FootprintPolygon(const Pose& pose, const Footprint& fp);
// The same polygon (the same numbers, for a finite pose and a footprint
// with front + rear > 0 and width > 0, as every Vehicle's) written into
// *out, without the checks of a polygon given by a user: such a footprint's
// corners are strictly convex and counter-clockwise by construction. Checks
// nothing (the caller gives finite poses: CheckPath checks its states).
// Allocates nothing once *out holds four vertices: the exact checks place
// every body at every configuration this way.
void FootprintPolygon(const Pose& pose, const Footprint& fp, ConvexPolygon* out);

// Separating-axis gap between a footprint at `pose` and `polygon` (see the
// file comment). When `J_gap_pose` is not null it receives the gradient with
// respect to (px, py, heading) of the active axis (a.e. exact).
double FootprintGap(const Pose& pose, const Footprint& fp, const ConvexPolygon& polygon,
                    Eigen::RowVector3d* J_gap_pose);

// How far the footprint sticks out of the convex `room`: the largest over
// corners and room edges of n.c - d. <= 0 means inside; minus it is the exact
// distance from the footprint to the room's boundary.
double FootprintOutside(const Pose& pose, const Footprint& fp, const ConvexPolygon& room,
                        Eigen::RowVector3d* J_out_pose);

// FootprintGap and FootprintOutside with the heading's axis (cos, sin) given,
// for callers that have it already (the front end's checks): the same
// numbers as the functions above when axis is (cos heading, sin heading).
double FootprintGap(const Pose& pose, const Eigen::Vector2d& axis, const Footprint& fp, const ConvexPolygon& polygon,
                    Eigen::RowVector3d* J_gap_pose);
double FootprintOutside(const Pose& pose, const Eigen::Vector2d& axis, const Footprint& fp, const ConvexPolygon& room,
                        Eigen::RowVector3d* J_out_pose);

// Exact signed distance between two convex polygons: the distance when they
// are apart, minus the penetration depth when they overlap.
double SignedDistance(const ConvexPolygon& a, const ConvexPolygon& b);

// SignedDistance(a, b) >= c, decided by a separating axis alone where one
// shows a gap beyond c (by more than rounding), so that most far pairs skip
// the vertex-to-edge distances.
bool SignedDistanceAtLeast(const ConvexPolygon& a, const ConvexPolygon& b, double c);

// Exact signed clearance of a polygon inside a convex room: the distance to
// the boundary, negative when it sticks out.
double ClearanceInside(const ConvexPolygon& body, const ConvexPolygon& room);

// sin(d) and cos(d) for the small turn of a sub-step, without a call of the
// math library where |d| <= kSmallAngle: their Taylor series to the d^15
// and d^14 terms (the first omitted term is below 2e-23 of the result
// there), so they agree with std::sin and std::cos to rounding. Larger |d|
// takes std::sin and std::cos. The integration of the front end's search
// turns each heading's cosine and sine by its sub-steps this way
// (HeadingCosSin::Turn) instead of evaluating them anew at every stage.
inline constexpr double kSmallAngle = 0.25;
inline void SinCosOfSmallAngle(double d, double* sin_d, double* cos_d) {
  if (!(std::abs(d) <= kSmallAngle)) {
    *sin_d = std::sin(d);
    *cos_d = std::cos(d);
    return;
  }
  // Horner's scheme in d^2: sin d = d (1 - d^2/(2 3) (1 - d^2/(4 5) (...))),
  // cos d = 1 - d^2/(1 2) (1 - d^2/(3 4) (...)).
  static constexpr double kSin[7] = {1.0 / 6, 1.0 / 20, 1.0 / 42, 1.0 / 72, 1.0 / 110, 1.0 / 156, 1.0 / 210};
  static constexpr double kCos[7] = {1.0 / 2, 1.0 / 12, 1.0 / 30, 1.0 / 56, 1.0 / 90, 1.0 / 132, 1.0 / 182};
  const double q = d * d;
  double s = 1.0, c = 1.0;
  for (int k = 6; k >= 0; --k) {
    s = 1.0 - q * kSin[k] * s;
    c = 1.0 - q * kCos[k] * c;
  }
  *sin_d = d * s;
  *cos_d = c;
}

// Each body's heading cosine and sine at one state, as Vehicle::DriveColumn
// takes them (up to 32 bodies; the vehicle supports 29 trailers).
struct HeadingCosSin {
  std::array<double, 32> cos, sin;

  // From std::cos and std::sin of x's headings.
  void Set(const Eigen::VectorXd& x, int num_bodies) {
    for (int b = 0; b < num_bodies; ++b) {
      const double th = x[StateIndex::Heading(b)];
      cos[b] = std::cos(th);
      sin[b] = std::sin(th);
    }
  }
  // `from` (of state x_from) turned by each heading's change to state x
  // (SinCosOfSmallAngle): equal to Set(x) to a few units in the last place
  // for the changes of one integration step.
  void Turn(const HeadingCosSin& from, const Eigen::VectorXd& x_from, const Eigen::VectorXd& x, int num_bodies) {
    for (int b = 0; b < num_bodies; ++b) {
      double sd, cd;
      SinCosOfSmallAngle(x[StateIndex::Heading(b)] - x_from[StateIndex::Heading(b)], &sd, &cd);
      const double c = from.cos[b], s = from.sin[b];
      cos[b] = c * cd - s * sd;
      sin[b] = s * cd + c * sd;
    }
  }
};

}  // namespace cartrailer
