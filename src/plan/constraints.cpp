#include "cartrailer/plan/constraints.h"

#include <cmath>
#include <limits>

namespace cartrailer {

PlanProblem PlanProblem::Scaled(double factor) const {
  PlanProblem out = *this;
  out.vehicle = vehicle.Scaled(factor);
  out.start.head(2) *= factor;
  out.goal.head(2) *= factor;
  if (room) out.room = room->Scaled(factor);
  for (Obstacle& o : out.obstacles) {
    for (ConvexPolygon& p : o.pieces) p = p.Scaled(factor);
  }
  out.clearance_margin *= factor;
  return out;
}

PlanProblem PlanProblem::Rotated(double angle) const {
  PlanProblem out = *this;
  const Eigen::Rotation2Dd turn(angle);
  for (Eigen::VectorXd* x : {&out.start, &out.goal}) {
    x->head<2>() = turn * Eigen::Vector2d(x->head<2>());
    for (int b = 0; b < vehicle.num_bodies(); ++b) (*x)[StateIndex::Heading(b)] += angle;
  }
  if (room) out.room = room->Rotated(angle);
  for (Obstacle& o : out.obstacles) {
    for (ConvexPolygon& p : o.pieces) p = p.Rotated(angle);
  }
  return out;
}

namespace {
std::string BodyName(int body) { return body == 0 ? "car" : "trailer" + std::to_string(body); }
}  // namespace

ConstraintSet::ConstraintSet(const PlanProblem& problem, double tighten_angle,
                             double tighten_length)
    : problem_(problem), tighten_angle_(tighten_angle), tighten_length_(tighten_length) {
  if (std::isfinite(problem.steer_limit)) rows_.push_back({"steer", ConstraintKind::kSteer, 0, -1});
  const int nt = problem.vehicle.num_trailers();
  for (int i = 1; i <= nt; ++i) {
    if (std::isfinite(problem.JackknifeLimit(i))) {
      rows_.push_back({"jackknife" + std::to_string(i), ConstraintKind::kJackknife, i, -1});
    }
  }
  if (problem.room) {
    for (int b = 0; b <= nt; ++b) rows_.push_back({"room:" + BodyName(b), ConstraintKind::kRoom, b, -1});
  }
  for (int o = 0; o < static_cast<int>(problem.obstacles.size()); ++o) {
    for (int b = 0; b <= nt; ++b) {
      rows_.push_back(
          {problem.obstacles[o].name + ":" + BodyName(b), ConstraintKind::kObstacle, b, o});
    }
  }
  for (int b = 0; b <= nt; ++b) {
    const Footprint fp = problem.vehicle.BodyFootprint(b);
    radius_.push_back(std::hypot(0.5 * (fp.front + fp.rear), 0.5 * fp.width));
    centre_offset_.push_back(0.5 * (fp.front - fp.rear));
  }
  centre_.resize(nt + 1);
  axis_.resize(nt + 1);
}

void ConstraintSet::Evaluate(const Eigen::VectorXd& x, Eigen::VectorXd* c,
                             Eigen::MatrixXd* J_c_x, const Eigen::VectorXd* sweep,
                             const std::vector<Pose>* poses,
                             const std::vector<Eigen::MatrixXd>* J_pose) const {
  const int n = problem_.vehicle.state_dim();
  c->resize(size());
  if (J_c_x) J_c_x->setZero(size(), n);
  const bool need_poses = problem_.room || !problem_.obstacles.empty();
  const bool given = poses != nullptr && (J_c_x == nullptr || J_pose != nullptr);
  if (need_poses && !given) problem_.vehicle.BodyPoses(x, &poses_, J_c_x ? &J_pose_ : nullptr);
  const std::vector<Pose>& P = given ? *poses : poses_;
  const std::vector<Eigen::MatrixXd>& JP = given && J_pose ? *J_pose : J_pose_;
  const double margin = problem_.clearance_margin + tighten_length_;
  const bool screen = screening_ && !problem_.obstacles.empty();
  // Each body's heading axis once: every room and obstacle row of the body
  // places its footprint with it (the same numbers as from the heading).
  if (need_poses) {
    for (size_t b = 0; b < axis_.size(); ++b) axis_[b] = Eigen::Vector2d(std::cos(P[b].heading), std::sin(P[b].heading));
  }
  if (screen) {
    for (size_t b = 0; b < centre_.size(); ++b) centre_[b] = P[b].position + centre_offset_[b] * axis_[b];
  }
  Eigen::RowVector3d g;
  for (int r = 0; r < size(); ++r) {
    const ConstraintRow& row = rows_[r];
    switch (row.kind) {
      case ConstraintKind::kSteer: {
        const double s = x[StateIndex::kSteer];
        (*c)[r] = std::abs(s) - (problem_.steer_limit - tighten_angle_);
        if (J_c_x) (*J_c_x)(r, StateIndex::kSteer) = s >= 0 ? 1.0 : -1.0;
        break;
      }
      case ConstraintKind::kJackknife: {
        const double j = Vehicle::Jackknife(x, row.body);
        (*c)[r] = std::abs(j) - (problem_.JackknifeLimit(row.body) - tighten_angle_);
        if (J_c_x) {
          const double sg = j >= 0 ? 1.0 : -1.0;
          (*J_c_x)(r, StateIndex::Heading(row.body - 1)) = sg;
          (*J_c_x)(r, StateIndex::Heading(row.body)) = -sg;
        }
        break;
      }
      case ConstraintKind::kRoom: {
        const double out = FootprintOutside(P[row.body], axis_[row.body], problem_.vehicle.BodyFootprint(row.body),
                                            *problem_.room, J_c_x ? &g : nullptr);
        (*c)[r] = out + margin + (sweep ? (*sweep)[row.body] : 0.0);
        if (J_c_x) J_c_x->row(r).noalias() = g * JP[row.body];  // no temporary: allocates nothing
        break;
      }
      case ConstraintKind::kObstacle: {
        const Footprint fp = problem_.vehicle.BodyFootprint(row.body);
        double worst = -std::numeric_limits<double>::infinity();
        Eigen::RowVector3d worst_g = Eigen::RowVector3d::Zero();
        const double extra = sweep ? (*sweep)[row.body] : 0.0;
        for (const ConvexPolygon& piece : problem_.obstacles[row.obstacle].pieces) {
          if (screen) {
            // Every corner is within radius of the centre, so each edge
            // line's gap is at least n.centre - offset - radius, and the
            // separating-axis gap is the largest gap over these lines (and
            // the footprint's).
            double bound = -std::numeric_limits<double>::infinity();
            for (int e = 0; e < piece.size(); ++e) {
              bound = std::max(bound, piece.EdgeNormal(e).dot(centre_[row.body]) - piece.EdgeOffset(e));
            }
            bound -= radius_[row.body];
            if (margin - bound + extra <= 0) {
              if (margin - bound > worst) {
                worst = margin - bound;
                worst_g.setZero();
              }
              continue;
            }
          }
          const double v = margin - FootprintGap(P[row.body], axis_[row.body], fp, piece, J_c_x ? &g : nullptr);
          if (v > worst) {
            worst = v;
            if (J_c_x) worst_g = -g;
          }
        }
        (*c)[r] = worst + extra;
        if (J_c_x) J_c_x->row(r).noalias() = worst_g * JP[row.body];
        break;
      }
    }
  }
}

}  // namespace cartrailer
