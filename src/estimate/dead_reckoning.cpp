#include "cartrailer/estimate/dead_reckoning.h"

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

}  // namespace

DeadReckoning::DeadReckoning(const Vehicle& vehicle, const EncoderSpec& spec,
                             const Eigen::VectorXd& x0, const EncoderCounts& counts0)
    : DeadReckoning(vehicle, spec, x0, counts0, DeadReckoningOptions{}) {}

DeadReckoning::DeadReckoning(const Vehicle& vehicle, const EncoderSpec& spec,
                             const Eigen::VectorXd& x0, const EncoderCounts& counts0,
                             const DeadReckoningOptions& options)
    : wheelbase_(vehicle.params().wheelbase),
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
  if (options_.front_wheel_distance) ValidateSteeringGeometry(options_.geometry);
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
  last_drive_count_ = counts.drive;
  last_front_left_ = counts.front_left;
  last_front_right_ = counts.front_right;
  ++num_updates_;
}

}  // namespace cartrailer
