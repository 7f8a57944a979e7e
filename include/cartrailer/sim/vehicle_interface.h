#pragma once
// The boundary between the CATmobile's control software and its hardware:
// what the lower level reads (encoder counts) and writes (PWM duty cycles).
// The simulated CATmobile implements it; a driver for a real vehicle's
// counter/timer and PWM boards would implement the same two calls.
#include "cartrailer/estimate/encoders.h"

namespace cartrailer {

// PWM duty cycles, each in [-1, 1] (sign = direction): the drive motor's
// H-bridge and the steering servo's.
struct MotorCommand {
  double drive = 0.0;
  double steer = 0.0;
};

class VehicleInterface {
 public:
  virtual ~VehicleInterface() = default;
  // The current counts of every encoder (road wheels, steering shaft,
  // jackknife angles).
  virtual EncoderCounts ReadEncoders() = 0;
  // Applies duty cycles until the next call. Values are clamped to [-1, 1].
  virtual void WriteMotors(const MotorCommand& command) = 0;
};

}  // namespace cartrailer
