#include "cartrailer/model/vehicle.h"

#include <array>
#include <cmath>
#include <sstream>

#include "cartrailer/model/error.h"

namespace cartrailer {
namespace {

void RequireFinite(double value, double lower, bool strict, const std::string& field) {
  std::ostringstream msg;
  if (!std::isfinite(value)) {
    msg << "vehicle: " << field << " is " << value << "; give a finite number";
    throw Error(msg.str());
  }
  if (strict ? !(value > lower) : !(value >= lower)) {
    msg << "vehicle: " << field << " = " << value << " must be " << (strict ? "> " : ">= ")
        << lower;
    throw Error(msg.str());
  }
}

}  // namespace

Vehicle::Vehicle(VehicleParams params) : params_(std::move(params)) {
  RequireFinite(params_.wheelbase, 0.0, true, "car.wheelbase");
  RequireFinite(params_.rear_overhang, 0.0, false, "car.rear_overhang");
  RequireFinite(params_.front_overhang, 0.0, false, "car.front_overhang");
  RequireFinite(params_.width, 0.0, true, "car.width");
  for (size_t i = 0; i < params_.trailers.size(); ++i) {
    const std::string t = "trailers[" + std::to_string(i) + "].";
    const TrailerParams& p = params_.trailers[i];
    if (!std::isfinite(p.hitch_offset)) {
      throw Error("vehicle: " + t + "hitch_offset is not finite; give a number");
    }
    RequireFinite(p.hitch_to_axle, 0.0, true, t + "hitch_to_axle");
    RequireFinite(p.rear_overhang, 0.0, false, t + "rear_overhang");
    RequireFinite(p.width, 0.0, true, t + "width");
  }
}

std::vector<std::string> Vehicle::StateNames() const {
  std::vector<std::string> names = {"x", "y", "steer"};
  for (int b = 0; b < num_bodies(); ++b) names.push_back("heading" + std::to_string(b));
  return names;
}

// The drive column, ../docs/model.md: per unit car speed, body 0 turns at
// w0 = tan(steer)/L0 and moves at v0 = 1; for trailer i, with
// b = heading(i-1) - heading(i),
//   w_i = (v_{i-1} sin b - M_{i-1} w_{i-1} cos b) / L_i,
//   v_i = v_{i-1} cos b + M_{i-1} w_{i-1} sin b.
// Gradients are carried along the recursion (forward mode). From the car's
// heading cosine and sine, each hitch angle's (sin_b[i-1], cos_b[i-1]) and
// the steering's tangent.
void Vehicle::DriveColumnOf(double cos_heading0, double sin_heading0, const double* sin_b, const double* cos_b,
                            double tan_steer, Eigen::VectorXd* f1, Eigen::MatrixXd* J_f1_x) const {
  const int n = state_dim();
  f1->setZero(n);
  const double t = tan_steer;
  (*f1)[StateIndex::kX] = cos_heading0;
  (*f1)[StateIndex::kY] = sin_heading0;
  double w = t / params_.wheelbase;
  double v = 1.0;
  (*f1)[StateIndex::Heading(0)] = w;
  const bool grad = J_f1_x != nullptr;
  // Fixed capacity: no heap allocation in the planner's inner loop.
  using Gradient = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 32, 1>;
  Require(!grad || n <= 32, "vehicle: at most 29 trailers are supported");
  Gradient dw, dv;
  if (grad) {
    J_f1_x->setZero(n, n);
    (*J_f1_x)(StateIndex::kX, StateIndex::Heading(0)) = -sin_heading0;
    (*J_f1_x)(StateIndex::kY, StateIndex::Heading(0)) = cos_heading0;
    dw = Gradient::Zero(n);
    dv = Gradient::Zero(n);
    dw[StateIndex::kSteer] = (1.0 + t * t) / params_.wheelbase;
    J_f1_x->row(StateIndex::Heading(0)) = dw.transpose();
  }
  for (int i = 1; i <= num_trailers(); ++i) {
    const TrailerParams& p = params_.trailers[i - 1];
    const double M = p.hitch_offset;
    const double L = p.hitch_to_axle;
    const double sb = sin_b[i - 1], cb = cos_b[i - 1];
    const double w_next = (v * sb - M * w * cb) / L;
    const double v_next = v * cb + M * w * sb;
    if (grad) {
      const double dw_db = (v * cb + M * w * sb) / L;
      const double dv_db = -v * sb + M * w * cb;
      const Gradient dw_next = (dv * sb - M * cb * dw) / L;
      dv = dv * cb + M * sb * dw;
      dw = dw_next;
      dw[StateIndex::Heading(i - 1)] += dw_db;
      dw[StateIndex::Heading(i)] -= dw_db;
      dv[StateIndex::Heading(i - 1)] += dv_db;
      dv[StateIndex::Heading(i)] -= dv_db;
      J_f1_x->row(StateIndex::Heading(i)) = dw.transpose();
    }
    w = w_next;
    v = v_next;
    (*f1)[StateIndex::Heading(i)] = w;
  }
}

void Vehicle::DriveColumn(const Eigen::VectorXd& x, Eigen::VectorXd* f1,
                          Eigen::MatrixXd* J_f1_x) const {
  const int nt = num_trailers();
  Require(nt <= 29, "vehicle: at most 29 trailers are supported");
  std::array<double, 29> sb, cb;
  for (int i = 1; i <= nt; ++i) {
    const double b = x[StateIndex::Heading(i - 1)] - x[StateIndex::Heading(i)];
    sb[i - 1] = std::sin(b);
    cb[i - 1] = std::cos(b);
  }
  const double th0 = x[StateIndex::Heading(0)];
  DriveColumnOf(std::cos(th0), std::sin(th0), sb.data(), cb.data(), std::tan(x[StateIndex::kSteer]), f1, J_f1_x);
}

void Vehicle::DriveColumn(const double* cos_heading, const double* sin_heading, double tan_steer,
                          Eigen::VectorXd* f1, Eigen::MatrixXd* J_f1_x) const {
  const int nt = num_trailers();
  Require(nt <= 29, "vehicle: at most 29 trailers are supported");
  std::array<double, 29> sb, cb;
  for (int i = 1; i <= nt; ++i) {
    // b = heading(i-1) - heading(i)
    sb[i - 1] = sin_heading[i - 1] * cos_heading[i] - cos_heading[i - 1] * sin_heading[i];
    cb[i - 1] = cos_heading[i - 1] * cos_heading[i] + sin_heading[i - 1] * sin_heading[i];
  }
  DriveColumnOf(cos_heading[0], sin_heading[0], sb.data(), cb.data(), tan_steer, f1, J_f1_x);
}

Eigen::MatrixXd Vehicle::InputMatrix(const Eigen::VectorXd& x) const {
  Eigen::VectorXd f1;
  DriveColumn(x, &f1, nullptr);
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(state_dim(), kNumInputs);
  f.col(InputIndex::kSpeed) = f1;
  f(StateIndex::kSteer, InputIndex::kSteerRate) = 1.0;
  return f;
}

Eigen::VectorXd Vehicle::Derivative(const Eigen::VectorXd& x, const Eigen::Vector2d& u) const {
  return InputMatrix(x) * u;
}

Eigen::VectorXd Vehicle::AxleSpeedRatios(const Eigen::VectorXd& x) const {
  Eigen::VectorXd v(num_bodies());
  double w = std::tan(x[StateIndex::kSteer]) / params_.wheelbase;
  v[0] = 1.0;
  for (int i = 1; i <= num_trailers(); ++i) {
    const TrailerParams& p = params_.trailers[i - 1];
    const double b = x[StateIndex::Heading(i - 1)] - x[StateIndex::Heading(i)];
    const double w_next = (v[i - 1] * std::sin(b) - p.hitch_offset * w * std::cos(b)) /
                          p.hitch_to_axle;
    v[i] = v[i - 1] * std::cos(b) + p.hitch_offset * w * std::sin(b);
    w = w_next;
  }
  return v;
}

void Vehicle::BodyPoses(const Eigen::VectorXd& x, std::vector<Pose>* poses,
                        std::vector<Eigen::MatrixXd>* J_pose_x) const {
  const int n = state_dim();
  poses->resize(num_bodies());
  (*poses)[0].position = Eigen::Vector2d(x[StateIndex::kX], x[StateIndex::kY]);
  (*poses)[0].heading = x[StateIndex::Heading(0)];
  if (J_pose_x) {
    J_pose_x->resize(num_bodies());
    for (Eigen::MatrixXd& J : *J_pose_x) J.setZero(3, n);
    (*J_pose_x)[0](0, StateIndex::kX) = 1.0;
    (*J_pose_x)[0](1, StateIndex::kY) = 1.0;
    (*J_pose_x)[0](2, StateIndex::Heading(0)) = 1.0;
  }
  for (int i = 1; i <= num_trailers(); ++i) {
    const TrailerParams& p = params_.trailers[i - 1];
    const Pose& front = (*poses)[i - 1];
    const double thf = front.heading;
    const double th = x[StateIndex::Heading(i)];
    // axle_i = axle_{i-1} - M e(th_{i-1}) - L e(th_i)
    Pose& pose = (*poses)[i];
    pose.position = front.position - p.hitch_offset * Eigen::Vector2d(std::cos(thf), std::sin(thf)) -
                    p.hitch_to_axle * Eigen::Vector2d(std::cos(th), std::sin(th));
    pose.heading = th;
    if (J_pose_x) {
      Eigen::MatrixXd& J = (*J_pose_x)[i];
      J.topRows(2) = (*J_pose_x)[i - 1].topRows(2);
      J(0, StateIndex::Heading(i - 1)) += p.hitch_offset * std::sin(thf);
      J(1, StateIndex::Heading(i - 1)) -= p.hitch_offset * std::cos(thf);
      J(0, StateIndex::Heading(i)) += p.hitch_to_axle * std::sin(th);
      J(1, StateIndex::Heading(i)) -= p.hitch_to_axle * std::cos(th);
      J(2, StateIndex::Heading(i)) = 1.0;
    }
  }
}

Eigen::Vector2d Vehicle::HitchPoint(const Eigen::VectorXd& x, int trailer) const {
  std::vector<Pose> poses;
  BodyPoses(x, &poses, nullptr);
  const Pose& front = poses[trailer - 1];
  return front.position - params_.trailers[trailer - 1].hitch_offset *
                              Eigen::Vector2d(std::cos(front.heading), std::sin(front.heading));
}

Footprint Vehicle::BodyFootprint(int body) const {
  if (body == 0) {
    return {params_.wheelbase + params_.front_overhang, params_.rear_overhang, params_.width};
  }
  const TrailerParams& p = params_.trailers[body - 1];
  return {p.hitch_to_axle, p.rear_overhang, p.width};
}

Vehicle Vehicle::Scaled(double factor) const {
  VehicleParams p = params_;
  p.wheelbase *= factor;
  p.rear_overhang *= factor;
  p.front_overhang *= factor;
  p.width *= factor;
  for (TrailerParams& t : p.trailers) {
    t.hitch_offset *= factor;
    t.hitch_to_axle *= factor;
    t.rear_overhang *= factor;
    t.width *= factor;
  }
  return Vehicle(p);
}

}  // namespace cartrailer
