#include "cartrailer/sim/catmobile.h"

#include <cmath>
#include <sstream>

#include "cartrailer/model/error.h"

namespace cartrailer {

void SimProfile::Validate() const {
  auto positive = [](double v, const char* f) {
    if (!(v > 0) || !std::isfinite(v)) {
      std::ostringstream m;
      m << "simulator profile: " << f << " = " << v << " must be a finite number > 0";
      throw Error(m.str());
    }
  };
  auto nonneg = [](double v, const char* f) {
    if (!(v >= 0) || !std::isfinite(v)) {
      std::ostringstream m;
      m << "simulator profile: " << f << " = " << v << " must be a finite number >= 0";
      throw Error(m.str());
    }
  };
  positive(wheel_radius, "wheel_radius");
  Require(std::isfinite(steer_offset), "simulator profile: steer_offset must be finite");
  Require(steer_encoder_phase >= 0 && steer_encoder_phase < 1,
          "simulator profile: steer_encoder_phase must be in [0, 1) (a fraction of a count)");
  positive(drive_time_constant, "drive_time_constant");
  positive(drive_max_rate, "drive_max_rate");
  nonneg(drive_backlash, "drive_backlash");
  positive(steer_time_constant, "steer_time_constant");
  positive(steer_max_rate, "steer_max_rate");
  positive(steer_hard_stop, "steer_hard_stop");
  nonneg(slip_stddev, "slip_stddev");
  positive(slip_period, "slip_period");
  positive(truth_step, "truth_step");
  Require(truth_step <= 0.001, "simulator profile: truth_step must be <= 1 ms");
}

SimProfile NominalProfile() { return SimProfile{}; }

SimProfile RealisticProfile() {
  SimProfile p;
  p.name = "realistic";
  p.wheel_radius = 5.45 * 0.0254;           // 0.9 % smaller than the 5.5 in of K_drv (tyre wear, load)
  p.steer_offset = 0.5 * M_PI / 180.0;      // the steering sits 0.5 deg off where the controller believes it
  p.steer_encoder_phase = 0.0;              // (the offset puts the zero 0.56 of a count past an edge)
  p.ideal_actuators = false;
  p.drive_time_constant = 0.08;             // 48 W motor through the chain, car inertia
  p.drive_max_rate = 8.0;                   // rad/s at the wheel: 44 in/s at full duty
  p.drive_backlash = 1.5 * M_PI / 180.0;    // chain play at the wheel: 0.14 in of travel
  p.steer_time_constant = 0.03;             // servo rate loop
  p.steer_max_rate = 4.0;                   // rad/s at full duty (230 deg/s)
  p.slip_stddev = 0.02;                     // 2 % longitudinal slip noise
  p.slip_period = 0.05;
  return p;
}

SimProfile ProfileByName(const std::string& name) {
  if (name == "nominal") return NominalProfile();
  if (name == "realistic") return RealisticProfile();
  throw Error("--profile: unknown profile '" + name + "'; use nominal or realistic");
}

SimulatedCatmobile::SimulatedCatmobile(const Vehicle& vehicle, const SimProfile& profile,
                                       const EncoderSpec& encoders, const Eigen::VectorXd& x0,
                                       unsigned seed)
    : vehicle_(vehicle), profile_(profile), encoders_(encoders), rng_(seed) {
  profile_.Validate();
  Require(x0.size() == vehicle.state_dim() && x0.allFinite(),
          "simulator: the initial configuration must be a finite state of size " +
              std::to_string(vehicle.state_dim()));
  steering_.wheelbase = vehicle.params().wheelbase;
  truth_.x = x0;
  steer_at_zero_ = x0[StateIndex::kSteer] + profile_.steer_offset;
  Require(std::abs(steer_at_zero_) < profile_.steer_hard_stop,
          "simulator: the initial steering angle is beyond the hard stops");
  truth_.x[StateIndex::kSteer] = steer_at_zero_;
  jackknife0_.resize(vehicle.num_trailers());
  for (int i = 1; i <= vehicle.num_trailers(); ++i) jackknife0_[i - 1] = Vehicle::Jackknife(x0, i);
}

EncoderCounts SimulatedCatmobile::ReadEncoders() {
  auto quantize = [](double angle, int counts_per_rev, double phase = 0.0) {
    return static_cast<std::int64_t>(std::floor(angle / (2 * M_PI) * counts_per_rev + phase));
  };
  EncoderCounts c;
  c.drive = quantize(truth_.wheel_angle, encoders_.road_counts_per_rev);
  c.steer = quantize(truth_.shaft_angle, encoders_.steer_counts_per_rev, profile_.steer_encoder_phase);
  c.front_left = quantize(truth_.front_left / profile_.wheel_radius, encoders_.road_counts_per_rev);
  c.front_right = quantize(truth_.front_right / profile_.wheel_radius, encoders_.road_counts_per_rev);
  c.jackknife.resize(vehicle_.num_trailers());
  for (int i = 1; i <= vehicle_.num_trailers(); ++i) {
    c.jackknife[i - 1] = quantize(Vehicle::Jackknife(truth_.x, i) - jackknife0_[i - 1],
                                  encoders_.jackknife_counts_per_rev);
  }
  return c;
}

void SimulatedCatmobile::WriteMotors(const MotorCommand& command) {
  command_.drive = std::clamp(command.drive, -1.0, 1.0);
  command_.steer = std::clamp(command.steer, -1.0, 1.0);
}

void SimulatedCatmobile::SetIdealTargets(double wheel_angle, double shaft_angle) {
  ideal_wheel_target_ = wheel_angle;
  ideal_shaft_target_ = shaft_angle;
}

void SimulatedCatmobile::Advance(double dt) {
  const int steps = std::max(1, static_cast<int>(std::ceil(dt / profile_.truth_step - 1e-9)));
  const double h = dt / steps;
  if (profile_.ideal_actuators) {
    // Reach the targets linearly over dt.
    const double dw = (ideal_wheel_target_ - truth_.wheel_angle) / steps;
    const double ds = (ideal_shaft_target_ - truth_.shaft_angle) / steps;
    for (int i = 0; i < steps; ++i) {
      truth_.motor_angle = truth_.wheel_angle + dw;
      truth_.shaft_angle += ds;
      truth_.shaft_rate = ds / h;
      truth_.wheel_rate = dw / h;
      Step(h);
    }
    return;
  }
  for (int i = 0; i < steps; ++i) Step(h);
}

// One truth step: actuators, then the rolling motion.
void SimulatedCatmobile::Step(double h) {
  const SimProfile& p = profile_;
  if (!p.ideal_actuators) {
    // Drive motor (wheel scale), exact first-order response over h.
    const double a = std::exp(-h / p.drive_time_constant);
    const double target = command_.drive * p.drive_max_rate;
    const double rate = target + (truth_.wheel_rate - target) * a;
    truth_.motor_angle += 0.5 * (rate + truth_.wheel_rate) * h;
    truth_.wheel_rate = rate;
    // Servo.
    const double b = std::exp(-h / p.steer_time_constant);
    const double starget = command_.steer * p.steer_max_rate;
    const double srate = starget + (truth_.shaft_rate - starget) * b;
    truth_.shaft_angle += 0.5 * (srate + truth_.shaft_rate) * h;
    truth_.shaft_rate = srate;
  }
  // Hard stops.
  const double lo = -p.steer_hard_stop - steer_at_zero_, hi = p.steer_hard_stop - steer_at_zero_;
  if (truth_.shaft_angle > hi || truth_.shaft_angle < lo) {
    truth_.shaft_angle = std::clamp(truth_.shaft_angle, lo, hi);
    truth_.shaft_rate = 0.0;
  }
  // Chain backlash: the wheel follows the motor only once the play is taken up.
  const double half = 0.5 * p.drive_backlash;
  double wheel = truth_.wheel_angle;
  if (truth_.motor_angle - wheel > half) wheel = truth_.motor_angle - half;
  if (truth_.motor_angle - wheel < -half) wheel = truth_.motor_angle + half;
  const double dtheta = wheel - truth_.wheel_angle;
  truth_.wheel_angle = wheel;
  // Slip.
  if (p.slip_stddev > 0) {
    slip_clock_ -= h;
    if (slip_clock_ <= 0) {
      slip_ = p.slip_stddev * normal_(rng_);
      slip_clock_ += p.slip_period;
    }
  }
  const double steer_before = truth_.x[StateIndex::kSteer];
  const double steer_after = steer_at_zero_ + truth_.shaft_angle;
  Roll(p.wheel_radius * dtheta * (1.0 + slip_), 0.5 * (steer_before + steer_after));
  truth_.x[StateIndex::kSteer] = steer_after;
  truth_.time += h;
}

// The rear-axle midpoint rolls ds with the virtual wheel at `steer`: the
// model's kinematics per unit distance (midpoint rule), and the two front
// wheels' rolled distances of the Ackermann geometry (eqs. 22-24).
void SimulatedCatmobile::Roll(double ds, double steer) {
  if (ds == 0.0) return;
  Eigen::VectorXd x = truth_.x;
  x[StateIndex::kSteer] = steer;
  Eigen::VectorXd f1;
  vehicle_.DriveColumn(x, &f1, nullptr);
  Eigen::VectorXd mid = x + 0.5 * ds * f1;
  mid[StateIndex::kSteer] = steer;
  vehicle_.DriveColumn(mid, &f1, nullptr);
  const double keep = truth_.x[StateIndex::kSteer];
  truth_.x += ds * f1;
  truth_.x[StateIndex::kSteer] = keep;
  const FrontWheelArcs arcs = FrontWheelArcLengths(steering_, steer, ds);
  truth_.front_left += arcs.left;
  truth_.front_right += arcs.right;
}

}  // namespace cartrailer
