#include "estimate/dead_reckoning.h"

#include <cmath>
#include <sstream>
#include <string>

#include "model/error.h"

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
    : wheelbase_(vehicle.params().wheelbase),
      K_drv_(spec.K_drv()),
      K_str_(spec.K_str()),
      K_jack_(spec.K_jack()),
      num_trailers_(vehicle.num_trailers()),
      x_hat_(x0),
      steer0_(0.0),
      steer_count0_(counts0.steer),
      last_drive_count_(counts0.drive) {
  ValidateEncoderSpec(spec);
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
  const double ds = K_drv_ * static_cast<double>(counts.drive - last_drive_count_);
  const double heading_prev = x_hat_[StateIndex::Heading(0)];
  const double steer_prev = x_hat_[StateIndex::kSteer];
  x_hat_[StateIndex::kX] += std::cos(heading_prev) * ds;
  x_hat_[StateIndex::kY] += std::sin(heading_prev) * ds;
  x_hat_[StateIndex::Heading(0)] = heading_prev + std::tan(steer_prev) * ds / wheelbase_;
  // x3(k) = K_str phi(k), relative to the steering angle at k = 0.
  x_hat_[StateIndex::kSteer] =
      steer0_ + K_str_ * static_cast<double>(counts.steer - steer_count0_);
  // Trailers: measured jackknife angles (paper IV-C, last sentence), chained
  // from the car backwards: heading_i = heading_{i-1} - jackknife_i.
  for (int i = 1; i <= num_trailers_; ++i) {
    const double jackknife =
        jackknife0_[i - 1] +
        K_jack_ * static_cast<double>(counts.jackknife[i - 1] - jackknife_count0_[i - 1]);
    x_hat_[StateIndex::Heading(i)] = x_hat_[StateIndex::Heading(i - 1)] - jackknife;
  }
  last_drive_count_ = counts.drive;
  ++num_updates_;
}

}  // namespace cartrailer
