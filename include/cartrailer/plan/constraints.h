#pragma once
// The inequality constraints of paper eq. (6), one scalar measure per row and
// configuration, positive exactly when the configuration violates the row:
//   steer:            |steer| - limit                              (rad)
//   jackknife<i>:     |heading(i-1) - heading(i)| - limit_i         (rad)
//   room:<body>:      how far the body sticks out of the room + margin
//   <obstacle>:<body>: margin - separating-axis gap (model/geometry.h)
// Rows whose limit is infinite, or with no room, are left out.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "cartrailer/plan/problem.h"

namespace cartrailer {

enum class ConstraintKind { kSteer, kJackknife, kRoom, kObstacle };

struct ConstraintRow {
  std::string name;
  ConstraintKind kind;
  int body = 0;      // the body for room and obstacle rows; the trailer for jackknife
  int obstacle = -1;  // index into PlanProblem::obstacles
};

class ConstraintSet {
 public:
  // `tighten_angle` (rad) and `tighten_length` shrink the feasible region:
  // the planner aims inside it so that the true region is met exactly.
  ConstraintSet(const PlanProblem& problem, double tighten_angle, double tighten_length);

  int size() const { return static_cast<int>(rows_.size()); }
  const std::vector<ConstraintRow>& rows() const { return rows_; }

  // c(x) (size()) and, when J_c_x is not null, its Jacobian (size() x state_dim).
  // Allocates nothing when c and J_c_x already have these sizes (and, from
  // the second call on, for its own pose buffers): the planner calls it at
  // every node of every iteration (tests/alloc/).
  // `sweep`, when not null, adds sweep[body] to the margin of that body's
  // room and obstacle rows (the planner's allowance for motion between nodes).
  // `poses`/`J_pose`, when not null, are the body poses of x (and their
  // Jacobians when J_c_x is wanted) already computed by the caller.
  void Evaluate(const Eigen::VectorXd& x, Eigen::VectorXd* c, Eigen::MatrixXd* J_c_x,
                const Eigen::VectorXd* sweep = nullptr, const std::vector<Pose>* poses = nullptr,
                const std::vector<Eigen::MatrixXd>* J_pose = nullptr) const;

  // Screening (off by default): an obstacle piece that a cheap bound proves
  // far enough from a body -- the body's circumscribed circle beyond one of
  // the piece's edge lines by the margin plus the sweep, which implies the
  // separating-axis gap is too -- is not measured exactly; it contributes
  // that bound, which keeps the row <= 0, with a zero gradient. A row > 0
  // is therefore always exact (value and Jacobian), and a row <= 0 stays
  // <= 0: the planner's penalties, which vanish for rows <= 0, are the
  // same to the last bit, for a fraction of the separating-axis tests.
  void set_screening(bool on) { screening_ = on; }

 private:
  const PlanProblem& problem_;
  double tighten_angle_;
  double tighten_length_;
  std::vector<ConstraintRow> rows_;
  mutable std::vector<Pose> poses_;
  mutable std::vector<Eigen::MatrixXd> J_pose_;
  bool screening_ = false;
  // Per body: circumscribed radius of its footprint, and the distance of the
  // footprint's centre ahead of the body's axle point; the centres of the
  // current call.
  std::vector<double> radius_, centre_offset_;
  mutable std::vector<Eigen::Vector2d> centre_;
  mutable std::vector<Eigen::Vector2d> axis_;  // each body's (cos, sin) of its heading
};

}  // namespace cartrailer
