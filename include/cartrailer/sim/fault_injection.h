#pragma once
// Faults on the vehicle (issue 11 item 7), injected between the vehicle
// software and whatever drives the vehicle: a RuntimePlant that wraps another
// one (the simulator, or any driver) and corrupts what passes through it from
// a given time on. It is also the second implementation of the plant that
// shows the modes do not depend on the simulator: they see only the
// VehicleInterface calls.
#include <cstdint>
#include <limits>
#include <string>

#include "cartrailer/sim/runtime.h"

namespace cartrailer {

enum class InjectedFault : int {
  kNone = 0,
  kEncoderDropout,  // the drive encoder loses every other pulse: its count advances at half the rate
  kEncoderStuck,    // the drive encoder's count freezes
  kSteerStuck,      // the steering servo stops moving (duty and ideal set point held)
  kDriveSaturated,  // the drive motor delivers at most saturated_duty (ideal: saturated_speed)
  kDriveDead,       // the drive motor delivers nothing (duty 0; ideal: the wheel stops)
  kSetpointLate,    // the upper level's set points stop arriving for late_by seconds
};
// "none", "encoder_dropout", "encoder_stuck", "steer_stuck", "drive_saturated",
// "drive_dead", "setpoint_late".
const char* ToString(InjectedFault fault);

struct FaultSpec {
  InjectedFault kind = InjectedFault::kNone;
  double time = 0.0;             // onset, s since the start of the run (>= 0)
  double saturated_duty = 0.05;  // kDriveSaturated: the largest |duty| the motor delivers
  // kDriveSaturated with ideal actuators (which ignore the duty): the largest
  // wheel speed, m/s (0.05 duty of the realistic motor: 0.05 * 8 rad/s * 5.5 in).
  double saturated_speed = 0.056;
  double late_by = 1.0;  // kSetpointLate: how long no set point arrives, s (> 0)
  bool active() const { return kind != InjectedFault::kNone; }
  // Faults of the plant (all but kSetpointLate, which is the upper level's).
  bool on_plant() const { return active() && kind != InjectedFault::kSetpointLate; }
  void Validate() const;
};

// Parses "KIND" or "KIND@TIME" (TIME in s, default 0), e.g. "steer_stuck@20".
// Throws Error naming the token, the kinds and the syntax.
FaultSpec ParseFaultSpec(const std::string& text);

class FaultInjectingPlant final : public RuntimePlant {
 public:
  // inner: outlives the wrapper. period: the lower level's, s (the wrapper
  // counts periods to know the time).
  FaultInjectingPlant(RuntimePlant& inner, const FaultSpec& fault, double period);

  EncoderCounts ReadEncoders() override;
  void WriteMotors(const MotorCommand& command) override;
  void AdvancePeriod(const Setpoints& next, double period) override;
  const SimulatedCatmobile* simulator() const override { return inner_.simulator(); }

  // True once the fault is in effect.
  bool active() const { return onset_tick_ >= 0; }

 private:
  bool Due() const;

  RuntimePlant& inner_;
  FaultSpec fault_;
  double period_;
  std::int64_t tick_ = 0;         // periods advanced so far
  std::int64_t onset_tick_ = -1;  // the tick the fault started, -1 before
  std::int64_t drive_count0_ = 0;  // the drive count at the onset
  bool have_setpoints_ = false;
  Setpoints held_;                 // the set points passed on at the onset (ideal actuators)
  double last_drive_position_ = 0.0;
};

// The upper level with its set points held back over [fault.time, fault.time
// + fault.late_by) when fault.kind is kSetpointLate; unchanged otherwise.
UpperLevel InjectUpperLevelFault(const UpperLevel& upper, const FaultSpec& fault);

}  // namespace cartrailer
