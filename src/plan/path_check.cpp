#include "cartrailer/plan/path_check.h"

#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include "cartrailer/model/error.h"

namespace cartrailer {
namespace {
std::string BodyName(int b) { return b == 0 ? "car" : "trailer " + std::to_string(b); }
}  // namespace

PathCheck CheckPath(const PlanProblem& problem, const Eigen::MatrixXd& configurations, double screen_above) {
  Require(screen_above >= 0, [&] {
    return "CheckPath: screen_above = " + std::to_string(screen_above) +
           " must be >= 0 (a clearance margin; the default measures every piece)";
  });
  PathCheck out;
  const Vehicle& v = problem.vehicle;
  std::vector<Pose> poses;
  // Circles around every obstacle piece and body: a piece whose circle is
  // farther from the body's than the smallest obstacle clearance found so far
  // (and than 0) cannot change any figure, and is not measured exactly; nor
  // one farther than screen_above (a decision against a margin).
  struct Circle {
    Eigen::Vector2d centre;
    double radius;
  };
  std::vector<std::vector<Circle>> piece_circles;
  for (const Obstacle& o : problem.obstacles) {
    piece_circles.emplace_back();
    for (const ConvexPolygon& piece : o.pieces) {
      Eigen::Vector2d c = Eigen::Vector2d::Zero();
      for (const auto& q : piece.vertices()) c += q;
      c /= piece.size();
      double r = 0;
      for (const auto& q : piece.vertices()) r = std::max(r, (q - c).norm());
      piece_circles.back().push_back({c, r});
    }
  }
  // (one state and one polygon per body for every configuration)
  Eigen::VectorXd x(configurations.rows());
  std::vector<ConvexPolygon> bodies(v.num_bodies());
  for (int k = 0; k < configurations.cols(); ++k) {
    x = configurations.col(k);
    Require(x.allFinite(), [&] {
      return "CheckPath: configuration " + std::to_string(k) + " of " + std::to_string(configurations.cols()) +
             " is not finite (a diverged path); give finite states";
    });
    out.steer_excess = std::max(out.steer_excess, std::abs(x[StateIndex::kSteer]) - problem.steer_limit);
    for (int i = 1; i <= v.num_trailers(); ++i) {
      out.jackknife_excess = std::max(
          out.jackknife_excess, std::abs(Vehicle::Jackknife(x, i)) - problem.JackknifeLimit(i));
    }
    v.BodyPoses(x, &poses, nullptr);
    for (int b = 0; b < v.num_bodies(); ++b) {
      const Footprint fp = v.BodyFootprint(b);
      FootprintPolygon(poses[b], fp, &bodies[b]);
      const ConvexPolygon& body = bodies[b];
      if (problem.room) {
        const double d = ClearanceInside(body, *problem.room);
        out.min_wall_clearance = std::min(out.min_wall_clearance, d);
        if (d < out.min_clearance) { out.min_clearance = d; out.worst_index = k; }
        if (d < 0) out.collided = true;
      }
      const Eigen::Vector2d body_centre =
          poses[b].position + 0.5 * (fp.front - fp.rear) *
                                  Eigen::Vector2d(std::cos(poses[b].heading), std::sin(poses[b].heading));
      const double body_radius = std::hypot(0.5 * (fp.front + fp.rear), 0.5 * fp.width);
      for (size_t oi = 0; oi < problem.obstacles.size(); ++oi) {
        const Obstacle& o = problem.obstacles[oi];
        for (size_t pi = 0; pi < o.pieces.size(); ++pi) {
          const ConvexPolygon& piece = o.pieces[pi];
          const Circle& pc = piece_circles[oi][pi];
          // Less a slack far above the rounding of either computation, at
          // any distance from the origin.
          const double scale = body_centre.cwiseAbs().maxCoeff() + pc.centre.cwiseAbs().maxCoeff() +
                               body_radius + pc.radius;
          const double bound = (body_centre - pc.centre).norm() - body_radius - pc.radius - 1e-10 * scale;
          if (bound >= std::min(screen_above, std::max(0.0, out.min_obstacle_clearance))) continue;
          const double d = SignedDistance(body, piece);
          ++out.measured;
          out.min_obstacle_clearance = std::min(out.min_obstacle_clearance, d);
          if (d < out.min_clearance) { out.min_clearance = d; out.worst_index = k; }
          if (d < 0) out.collided = true;
        }
      }
    }
  }
  return out;
}

namespace {

// `value` and `bound` with the digits it takes to tell them apart (6 at
// least): a violation by a rounding's width would otherwise read "clearance
// 0.027, needs 0.027".
std::pair<std::string, std::string> Apart(double value, double bound) {
  std::ostringstream a, b;
  for (int digits = 6; digits <= 17; ++digits) {
    a.str("");
    b.str("");
    a.precision(digits);
    b.precision(digits);
    a << value;
    b << bound;
    if (a.str() != b.str()) break;
  }
  return {a.str(), b.str()};
}

}  // namespace

std::string DescribeViolation(const PlanProblem& problem, const Eigen::VectorXd& x, double margin) {
  std::ostringstream m;
  const Vehicle& v = problem.vehicle;
  if (std::abs(x[StateIndex::kSteer]) > problem.steer_limit) {
    const auto [steer, limit] = Apart(x[StateIndex::kSteer] * 180 / M_PI, problem.steer_limit * 180 / M_PI);
    m << "steer " << steer << " deg exceeds the steering limit " << limit << " deg";
    return m.str();
  }
  for (int i = 1; i <= v.num_trailers(); ++i) {
    if (std::abs(Vehicle::Jackknife(x, i)) > problem.JackknifeLimit(i)) {
      const double angle = Vehicle::Jackknife(x, i) * 180 / M_PI, limit = problem.JackknifeLimit(i) * 180 / M_PI;
      const auto [shown, bound] = Apart(std::abs(angle), limit);
      m << "jackknife angle " << i << " = " << (angle < 0 ? "-" : "") << shown << " deg exceeds its limit " << bound
        << " deg";
      return m.str();
    }
  }
  std::vector<Pose> poses;
  v.BodyPoses(x, &poses, nullptr);
  for (int b = 0; b < v.num_bodies(); ++b) {
    const ConvexPolygon body = FootprintPolygon(poses[b], v.BodyFootprint(b));
    if (problem.room) {
      const double d = ClearanceInside(body, *problem.room);
      if (d < margin) {
        const auto [shown, needed] = Apart(d, margin);
        m << "the " << BodyName(b) << " is " << (d < 0 ? "outside the room" : "too close to the room's wall")
          << " (clearance " << shown << ", needs " << needed << ")";
        return m.str();
      }
    }
    for (const Obstacle& o : problem.obstacles) {
      for (const ConvexPolygon& piece : o.pieces) {
        const double d = SignedDistance(body, piece);
        if (d < margin) {
          const auto [shown, needed] = Apart(d, margin);
          m << "the " << BodyName(b) << (d < 0 ? " overlaps obstacle '" : " is too close to obstacle '")
            << o.name << "' (clearance " << shown << ", needs " << needed << ")";
          return m.str();
        }
      }
    }
  }
  return "";
}

}  // namespace cartrailer
