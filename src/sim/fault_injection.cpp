#include "cartrailer/sim/fault_injection.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cartrailer/model/error.h"

namespace cartrailer {

namespace {

constexpr InjectedFault kAllFaults[] = {InjectedFault::kEncoderDropout, InjectedFault::kEncoderStuck,
                                        InjectedFault::kSteerStuck,     InjectedFault::kDriveSaturated,
                                        InjectedFault::kDriveDead,      InjectedFault::kSetpointLate};

std::string FaultNames() {
  std::string names;
  for (InjectedFault f : kAllFaults) names += std::string(names.empty() ? "" : ", ") + ToString(f);
  return names;
}

}  // namespace

const char* ToString(InjectedFault fault) {
  switch (fault) {
    case InjectedFault::kNone: return "none";
    case InjectedFault::kEncoderDropout: return "encoder_dropout";
    case InjectedFault::kEncoderStuck: return "encoder_stuck";
    case InjectedFault::kSteerStuck: return "steer_stuck";
    case InjectedFault::kDriveSaturated: return "drive_saturated";
    case InjectedFault::kDriveDead: return "drive_dead";
    case InjectedFault::kSetpointLate: return "setpoint_late";
  }
  return "?";
}

void FaultSpec::Validate() const {
  auto fail = [](const std::string& what) { throw Error("--fault: " + what); };
  if (!(std::isfinite(time) && time >= 0)) fail("the onset time must be finite and >= 0 s");
  if (!(std::isfinite(saturated_duty) && saturated_duty >= 0 && saturated_duty <= 1)) {
    fail("saturated_duty must be in [0, 1]");
  }
  if (!(std::isfinite(saturated_speed) && saturated_speed >= 0)) fail("saturated_speed must be >= 0 m/s");
  if (!(std::isfinite(late_by) && late_by > 0)) fail("late_by must be > 0 s");
}

FaultSpec ParseFaultSpec(const std::string& text) {
  const std::size_t at = text.find('@');
  const std::string name = text.substr(0, at);
  FaultSpec spec;
  for (InjectedFault f : kAllFaults) {
    if (name == ToString(f)) spec.kind = f;
  }
  if (!spec.active()) {
    throw Error("--fault: unknown fault '" + name + "'; write KIND or KIND@TIME (TIME in s since the start of " +
                "the run), KIND one of " + FaultNames() + " (e.g. --fault steer_stuck@20)");
  }
  if (at != std::string::npos) {
    const std::string when = text.substr(at + 1);
    std::size_t used = 0;
    double t = -1;
    try {
      t = std::stod(when, &used);
    } catch (const std::logic_error&) {
      used = 0;
    }
    if (when.empty() || used != when.size() || !(std::isfinite(t) && t >= 0)) {
      throw Error("--fault: bad onset time '" + when + "' in '" + text +
                  "'; give a time in seconds >= 0 after the @ (e.g. --fault steer_stuck@20)");
    }
    spec.time = t;
  }
  spec.Validate();
  return spec;
}

FaultInjectingPlant::FaultInjectingPlant(RuntimePlant& inner, const FaultSpec& fault, double period)
    : inner_(inner), fault_(fault), period_(period) {
  fault_.Validate();
  Require(std::isfinite(period) && period > 0, "fault injection: the period must be > 0 s");
}

bool FaultInjectingPlant::Due() const {
  return fault_.on_plant() && static_cast<double>(tick_) * period_ >= fault_.time - 1e-9;
}

EncoderCounts FaultInjectingPlant::ReadEncoders() {
  EncoderCounts counts = inner_.ReadEncoders();
  if (Due() && onset_tick_ < 0) {
    onset_tick_ = tick_;
    drive_count0_ = counts.drive;
  }
  if (!active()) return counts;
  if (fault_.kind == InjectedFault::kEncoderStuck) counts.drive = drive_count0_;
  if (fault_.kind == InjectedFault::kEncoderDropout) counts.drive = drive_count0_ + (counts.drive - drive_count0_) / 2;
  return counts;
}

void FaultInjectingPlant::WriteMotors(const MotorCommand& command) {
  MotorCommand out = command;
  if (active()) {
    switch (fault_.kind) {
      case InjectedFault::kSteerStuck: out.steer = 0.0; break;
      case InjectedFault::kDriveDead: out.drive = 0.0; break;
      case InjectedFault::kDriveSaturated:
        out.drive = std::clamp(out.drive, -fault_.saturated_duty, fault_.saturated_duty);
        break;
      default: break;
    }
  }
  inner_.WriteMotors(out);
}

void FaultInjectingPlant::AdvancePeriod(const Setpoints& next, double period) {
  // Ideal actuators follow the set points rather than the duty: the same
  // faults act on the set points passed on.
  Setpoints out = next;
  if (active()) {
    if (!have_setpoints_) {
      held_ = next;
      have_setpoints_ = true;
    }
    switch (fault_.kind) {
      case InjectedFault::kSteerStuck: out.steer = held_.steer; break;
      case InjectedFault::kDriveDead: out.drive_position = held_.drive_position; break;
      case InjectedFault::kDriveSaturated: {
        // At most the saturated speed, and never faster than commanded (at
        // rest the motor stops).
        const double step = std::min(fault_.saturated_speed, std::abs(next.drive_rate)) * period;
        out.drive_position = std::clamp(next.drive_position, last_drive_position_ - step, last_drive_position_ + step);
        break;
      }
      default: break;
    }
  }
  last_drive_position_ = out.drive_position;
  inner_.AdvancePeriod(out, period);
  ++tick_;
}

UpperLevel InjectUpperLevelFault(const UpperLevel& upper, const FaultSpec& fault) {
  if (fault.kind != InjectedFault::kSetpointLate || !upper.update) return upper;
  UpperLevel late = upper;
  const auto inner = upper.update;
  const double from = fault.time, to = fault.time + fault.late_by;
  late.update = [inner, from, to](double t, const LowerSnapshot& latest, SharedState& shared) {
    if (t >= from - 1e-9 && t < to - 1e-9) return;  // the main routine is late: nothing is sent
    inner(t, latest, shared);
  };
  return late;
}

}  // namespace cartrailer
