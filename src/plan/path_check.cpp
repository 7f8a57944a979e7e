#include "cartrailer/plan/path_check.h"

#include <cmath>
#include <sstream>

namespace cartrailer {
namespace {
std::string BodyName(int b) { return b == 0 ? "car" : "trailer " + std::to_string(b); }
}  // namespace

PathCheck CheckPath(const PlanProblem& problem, const Eigen::MatrixXd& configurations) {
  PathCheck out;
  const Vehicle& v = problem.vehicle;
  std::vector<Pose> poses;
  for (int k = 0; k < configurations.cols(); ++k) {
    const Eigen::VectorXd x = configurations.col(k);
    out.steer_excess = std::max(out.steer_excess, std::abs(x[StateIndex::kSteer]) - problem.steer_limit);
    for (int i = 1; i <= v.num_trailers(); ++i) {
      out.jackknife_excess = std::max(
          out.jackknife_excess, std::abs(Vehicle::Jackknife(x, i)) - problem.JackknifeLimit(i));
    }
    v.BodyPoses(x, &poses, nullptr);
    for (int b = 0; b < v.num_bodies(); ++b) {
      const ConvexPolygon body = FootprintPolygon(poses[b], v.BodyFootprint(b));
      if (problem.room) {
        const double d = ClearanceInside(body, *problem.room);
        out.min_wall_clearance = std::min(out.min_wall_clearance, d);
        if (d < out.min_clearance) { out.min_clearance = d; out.worst_index = k; }
        if (d < 0) out.collided = true;
      }
      for (const Obstacle& o : problem.obstacles) {
        for (const ConvexPolygon& piece : o.pieces) {
          const double d = SignedDistance(body, piece);
          out.min_obstacle_clearance = std::min(out.min_obstacle_clearance, d);
          if (d < out.min_clearance) { out.min_clearance = d; out.worst_index = k; }
          if (d < 0) out.collided = true;
        }
      }
    }
  }
  return out;
}

std::string DescribeViolation(const PlanProblem& problem, const Eigen::VectorXd& x, double margin) {
  std::ostringstream m;
  const Vehicle& v = problem.vehicle;
  if (std::abs(x[StateIndex::kSteer]) > problem.steer_limit) {
    m << "steer " << x[StateIndex::kSteer] * 180 / M_PI << " deg exceeds the steering limit "
      << problem.steer_limit * 180 / M_PI << " deg";
    return m.str();
  }
  for (int i = 1; i <= v.num_trailers(); ++i) {
    if (std::abs(Vehicle::Jackknife(x, i)) > problem.JackknifeLimit(i)) {
      m << "jackknife angle " << i << " = " << Vehicle::Jackknife(x, i) * 180 / M_PI
        << " deg exceeds its limit " << problem.JackknifeLimit(i) * 180 / M_PI << " deg";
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
        m << "the " << BodyName(b) << " is " << (d < 0 ? "outside the room" : "too close to the room's wall")
          << " (clearance " << d << ", needs " << margin << ")";
        return m.str();
      }
    }
    for (const Obstacle& o : problem.obstacles) {
      for (const ConvexPolygon& piece : o.pieces) {
        const double d = SignedDistance(body, piece);
        if (d < margin) {
          m << "the " << BodyName(b) << (d < 0 ? " overlaps obstacle '" : " is too close to obstacle '")
            << o.name << "' (clearance " << d << ", needs " << margin << ")";
          return m.str();
        }
      }
    }
  }
  return "";
}

}  // namespace cartrailer
