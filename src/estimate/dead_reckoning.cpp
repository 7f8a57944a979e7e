#include "cartrailer/estimate/dead_reckoning.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "cartrailer/model/error.h"

namespace cartrailer {
namespace {

// Built only on failure, so that Update allocates nothing on the good path.
[[noreturn]] void ThrowJackknifeSize(const char* where, size_t got, int want) {
  std::ostringstream msg;
  msg << "dead reckoning: " << where << ".jackknife has " << got << " entries; give one count per "
      << "trailer (" << want << ")";
  throw Error(msg.str());
}

void RequireNonNegative(double value, const char* field, bool strictly) {
  if (std::isfinite(value) && (strictly ? value > 0.0 : value >= 0.0)) return;
  std::ostringstream msg;
  msg << "dead reckoning: " << field << " = " << value << " must be finite and " << (strictly ? "> 0" : ">= 0")
      << "; see DeadReckoningOptions for its meaning and default";
  throw Error(msg.str());
}

}  // namespace

void ValidateDeadReckoningOptions(const DeadReckoningOptions& o) {
  if (o.front_wheel_distance) ValidateSteeringGeometry(o.geometry);
  if (!o.jackknife_fusion) return;
  RequireNonNegative(o.scale_stddev, "scale_stddev", true);
  RequireNonNegative(o.initial_jackknife_stddev, "initial_jackknife_stddev", false);
  RequireNonNegative(o.initial_heading_stddev, "initial_heading_stddev", false);
  RequireNonNegative(o.initial_position_stddev, "initial_position_stddev", false);
  RequireNonNegative(o.travel_noise_fraction, "travel_noise_fraction", false);
  RequireNonNegative(o.steer_noise, "steer_noise", true);
  RequireNonNegative(o.edge_noise, "edge_noise", true);
}

DeadReckoning::DeadReckoning(const Vehicle& vehicle, const EncoderSpec& spec,
                             const Eigen::VectorXd& x0, const EncoderCounts& counts0)
    : DeadReckoning(vehicle, spec, x0, counts0, DeadReckoningOptions{}) {}

DeadReckoning::DeadReckoning(const Vehicle& vehicle, const EncoderSpec& spec,
                             const Eigen::VectorXd& x0, const EncoderCounts& counts0,
                             const DeadReckoningOptions& options)
    : vehicle_(vehicle),
      wheelbase_(vehicle.params().wheelbase),
      K_drv_(spec.K_drv()),
      K_str_(spec.K_str()),
      K_jack_(spec.K_jack()),
      num_trailers_(vehicle.num_trailers()),
      x_hat_(x0),
      steer0_(0.0),
      steer_count0_(counts0.steer),
      last_drive_count_(counts0.drive),
      options_(options),
      last_front_left_(counts0.front_left),
      last_front_right_(counts0.front_right) {
  ValidateEncoderSpec(spec);
  ValidateDeadReckoningOptions(options_);
  if (x0.size() != vehicle.state_dim()) {
    std::ostringstream msg;
    msg << "dead reckoning: x0 has size " << x0.size() << "; give a state of size "
        << vehicle.state_dim() << " (x, y, steer, heading0.." << num_trailers_ << ")";
    throw Error(msg.str());
  }
  for (int i = 0; i < x0.size(); ++i) {
    if (!std::isfinite(x0[i])) {
      std::ostringstream msg;
      msg << "dead reckoning: x0[" << vehicle.StateNames()[i] << "] = " << x0[i]
          << "; give a finite initial configuration";
      throw Error(msg.str());
    }
  }
  if (static_cast<int>(counts0.jackknife.size()) != num_trailers_) {
    ThrowJackknifeSize("counts0", counts0.jackknife.size(), num_trailers_);
  }
  steer0_ = x0[StateIndex::kSteer];
  jackknife0_.resize(num_trailers_);
  jackknife_count0_.resize(num_trailers_);
  for (int i = 1; i <= num_trailers_; ++i) {
    jackknife0_[i - 1] = Vehicle::Jackknife(x0, i);
    jackknife_count0_[i - 1] = counts0.jackknife[i - 1];
  }
  if (options_.jackknife_fusion) InitFilter(counts0);
}

// The prior: independent errors of the position, the car's heading, each
// initial jackknife angle e_i, each hitch encoder's edge phase and the
// travel scale, mapped to the filter's state. Heading i's error is the car's
// minus e_1..e_i (heading_i = heading_{i-1} - jackknife_i), and
// b_i = e_i + phase_i: the encoder's edges sit at the true initial angle
// plus whole counts (plus the phase the counter had at power-up).
void DeadReckoning::InitFilter(const EncoderCounts& counts0) {
  const int n = num_trailers_;
  const int dim = static_cast<int>(x_hat_.size());
  const int N = dim + 1 + n;
  const int primitives = 3 + 2 * n + 1;  // x, y, heading0, e_1..n, phase_1..n, k
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(N, primitives);
  Eigen::VectorXd var(primitives);
  G(StateIndex::kX, 0) = 1.0;
  G(StateIndex::kY, 1) = 1.0;
  var[0] = var[1] = options_.initial_position_stddev * options_.initial_position_stddev;
  for (int i = 0; i <= n; ++i) G(StateIndex::Heading(i), 2) = 1.0;
  var[2] = options_.initial_heading_stddev * options_.initial_heading_stddev;
  const double phase_stddev = K_jack_ / std::sqrt(12.0);  // uniform over one count
  for (int j = 1; j <= n; ++j) {
    for (int i = j; i <= n; ++i) G(StateIndex::Heading(i), 2 + j) = -1.0;
    G(BIndex(j), 2 + j) = 1.0;
    G(BIndex(j), 2 + n + j) = 1.0;
    var[2 + j] = options_.initial_jackknife_stddev * options_.initial_jackknife_stddev;
    var[2 + n + j] = phase_stddev * phase_stddev;
  }
  G(KIndex(), primitives - 1) = 1.0;
  var[primitives - 1] = options_.scale_stddev * options_.scale_stddev;
  P_ = G * var.asDiagonal() * G.transpose();
  F_ = Eigen::MatrixXd::Identity(N, N);
  FP_.resize(N, N);
  J_.resize(dim, dim);
  f1_.resize(dim);
  x_step_.resize(dim);
  x_next_.resize(dim);
  step_workspace_.f1_x.resize(dim);
  step_workspace_.x_mid.resize(dim);
  step_workspace_.J_f1_x.resize(dim, dim);
  step_workspace_.J_product.resize(dim, dim);
  PHt_.resize(N);
  g_.resize(dim);
  phase_.assign(n, 0.0);
  last_jackknife_count_.assign(counts0.jackknife.begin(), counts0.jackknife.end());
}

void DeadReckoningStep(const Vehicle& vehicle, const Eigen::VectorXd& x, double scale, double ds_measured,
                       Eigen::VectorXd* x_next, Eigen::MatrixXd* J_xnext_x, Eigen::VectorXd* J_xnext_scale,
                       Eigen::VectorXd* J_xnext_steer, DeadReckoningStepWorkspace* w) {
  const int dim = vehicle.state_dim();
  Require(x.size() == dim, "dead reckoning step: x must have size state_dim");
  const double h = scale * ds_measured;
  vehicle.DriveColumn(x, &w->f1_x, &w->J_f1_x);  // f1(x), J_f1_x(x)
  w->x_mid = x + (0.5 * h) * w->f1_x;             // its steer is x's: f1 has no steer row
  // J_xnext_scale holds f1(x_mid) and J_xnext_x holds J_f1_x(x_mid) until
  // they are combined.
  vehicle.DriveColumn(w->x_mid, J_xnext_scale, J_xnext_x);
  *x_next = x + h * *J_xnext_scale;
  (*x_next)[StateIndex::kSteer] = x[StateIndex::kSteer];
  // d x_mid / d steer = e_steer + (h / 2) J_f1_x(x) e_steer (in x_mid, no
  // longer needed), then d x_next / d steer = h J_f1_x(x_mid) d x_mid / d steer.
  w->x_mid = (0.5 * h) * w->J_f1_x.col(StateIndex::kSteer);
  w->x_mid[StateIndex::kSteer] += 1.0;
  *J_xnext_steer = h * J_xnext_x->lazyProduct(w->x_mid);
  // d x_next / d scale = ds_measured (f1(x_mid) + (h / 2) J_f1_x(x_mid) f1(x)).
  *J_xnext_scale = ds_measured * (*J_xnext_scale + (0.5 * h) * J_xnext_x->lazyProduct(w->f1_x));
  // I + h J_b (I + (h / 2) J_a) = I + h J_b + (h^2 / 2) J_b J_a.
  w->J_product = J_xnext_x->lazyProduct(w->J_f1_x);
  *J_xnext_x = h * *J_xnext_x + (0.5 * h * h) * w->J_product;
  J_xnext_x->diagonal().array() += 1.0;
  J_xnext_x->col(StateIndex::kSteer).setZero();
  (*J_xnext_x)(StateIndex::kSteer, StateIndex::kSteer) = 1.0;
}

// Prediction over one step (DeadReckoningStep): the covariance by its
// Jacobian, with k's column d x_next / dk, plus the noises of the travel
// (along f1) and of the steering (along d x_next / d steer).
void DeadReckoning::Predict(double ds_measured, double steer_step) {
  const int dim = static_cast<int>(x_hat_.size());
  const int N = static_cast<int>(P_.rows());
  x_step_ = x_hat_;
  x_step_[StateIndex::kSteer] = steer_step;
  DeadReckoningStep(vehicle_, x_step_, scale_, ds_measured, &x_next_, &J_, &f1_, &g_, &step_workspace_);
  x_hat_ = x_next_;
  // f1_ is d x_next / dk, about ds_measured f1: the travel noise is along it.
  F_.topLeftCorner(dim, dim) = J_;
  F_.col(KIndex()).head(dim) = f1_;
  FP_.noalias() = F_.lazyProduct(P_);
  P_.noalias() = FP_.lazyProduct(F_.transpose());
  const double travel_var = options_.travel_noise_fraction * options_.travel_noise_fraction;
  const double steer_var = options_.steer_noise * options_.steer_noise;
  for (int r = 0; r < dim; ++r) {
    for (int c = 0; c < dim; ++c) P_(r, c) += travel_var * f1_[r] * f1_[c] + steer_var * g_[r] * g_[c];
  }
  for (int r = 0; r < N; ++r) {
    for (int c = r + 1; c < N; ++c) P_(r, c) = P_(c, r) = 0.5 * (P_(r, c) + P_(c, r));
  }
}

// One edge of hitch encoder `trailer` (1-based): the jackknife angle h(x) =
// heading_{i-1} - heading_i - b_i has the value `measured` (rad), with the
// variance of a uniform position within `swing` plus edge_noise^2.
void DeadReckoning::FuseEdge(int trailer, double measured, double swing) {
  const int front = StateIndex::Heading(trailer - 1), back = StateIndex::Heading(trailer), b = BIndex(trailer);
  const int N = static_cast<int>(P_.rows());
  PHt_ = P_.col(front) - P_.col(back) - P_.col(b);
  const double S = PHt_[front] - PHt_[back] - PHt_[b] + swing * swing / 12.0 + options_.edge_noise * options_.edge_noise;
  const double innovation = measured - (x_hat_[front] - x_hat_[back] - phase_[trailer - 1]);
  const int dim = static_cast<int>(x_hat_.size());
  for (int r = 0; r < dim; ++r) x_hat_[r] += PHt_[r] / S * innovation;
  scale_ += PHt_[KIndex()] / S * innovation;
  for (int j = 1; j <= num_trailers_; ++j) phase_[j - 1] += PHt_[BIndex(j)] / S * innovation;
  for (int r = 0; r < N; ++r) {
    for (int c = 0; c < N; ++c) P_(r, c) -= PHt_[r] * PHt_[c] / S;
  }
  ++num_edges_;
}

void DeadReckoning::Update(const EncoderCounts& counts) {
  if (static_cast<int>(counts.jackknife.size()) != num_trailers_) {
    ThrowJackknifeSize("counts", counts.jackknife.size(), num_trailers_);
  }
  // Paper IV-C, forward difference of eq. (21): every right-hand side uses
  // the estimate at k-1, so read the old heading and steering first.
  const double heading_prev = x_hat_[StateIndex::Heading(0)];
  const double steer_prev = x_hat_[StateIndex::kSteer];
  // x3(k) = K_str phi(k), relative to the steering angle at k = 0.
  const double steer_new = steer0_ + K_str_ * static_cast<double>(counts.steer - steer_count0_);
  double ds = K_drv_ * static_cast<double>(counts.drive - last_drive_count_);
  double steer_step = steer_prev;  // the steering the step is integrated with
  if (options_.front_wheel_distance) {
    // The front wheels roll without slip: their arcs over the Ackermann
    // rates (eqs. 22-24) give the rear midpoint's travel. The steering moved
    // during the step; the truth rolls at about its mean.
    steer_step = 0.5 * (steer_prev + steer_new);
    const FrontWheelArcs rate = FrontWheelArcLengths(options_.geometry, steer_step, 1.0);
    const double arcs = K_drv_ * static_cast<double>((counts.front_left - last_front_left_) +
                                                     (counts.front_right - last_front_right_));
    ds = arcs / (rate.left + rate.right);
  }
  if (options_.jackknife_fusion) {
    Predict(ds, steer_step);
    x_hat_[StateIndex::kSteer] = steer_new;
    for (int i = 1; i <= num_trailers_; ++i) {
      const std::int64_t before = last_jackknife_count_[i - 1], now = counts.jackknife[i - 1];
      last_jackknife_count_[i - 1] = now;
      if (now == before) continue;
      // The last edge crossed: count `now` going up, `now + 1` going down.
      // The truth has moved past it by part of this step's swing (the
      // model's jackknife rate times ds, at most one count).
      const std::int64_t edge = now > before ? now : now + 1;
      const double direction = now > before ? 1.0 : -1.0;
      const double swing =
          std::min(std::abs((f1_[StateIndex::Heading(i - 1)] - f1_[StateIndex::Heading(i)]) * scale_), K_jack_);
      const double measured = jackknife0_[i - 1] +
                              K_jack_ * static_cast<double>(edge - jackknife_count0_[i - 1]) + 0.5 * direction * swing;
      FuseEdge(i, measured, swing);
    }
  } else {
    x_hat_[StateIndex::kX] += std::cos(heading_prev) * ds;
    x_hat_[StateIndex::kY] += std::sin(heading_prev) * ds;
    x_hat_[StateIndex::Heading(0)] = heading_prev + std::tan(steer_step) * ds / wheelbase_;
    x_hat_[StateIndex::kSteer] = steer_new;
    // Trailers: measured jackknife angles (paper IV-C, last sentence), chained
    // from the car backwards: heading_i = heading_{i-1} - jackknife_i.
    for (int i = 1; i <= num_trailers_; ++i) {
      const double jackknife =
          jackknife0_[i - 1] +
          K_jack_ * static_cast<double>(counts.jackknife[i - 1] - jackknife_count0_[i - 1]);
      x_hat_[StateIndex::Heading(i)] = x_hat_[StateIndex::Heading(i - 1)] - jackknife;
    }
  }
  last_drive_count_ = counts.drive;
  last_front_left_ = counts.front_left;
  last_front_right_ = counts.front_right;
  ++num_updates_;
}

}  // namespace cartrailer
