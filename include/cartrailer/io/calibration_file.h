#pragma once
// calibration.json, written by `cartrailer calibrate -o DIR` and read back by
// `cartrailer simulate --calibration FILE` (and by SimulateScenario's
// callers): the calibration drive's estimate of the initial virtual steering
// angle (paper IV-D) and the simulator's true one.
#include <string>

namespace cartrailer::io {

struct CalibrationFile {
  double estimate = 0.0;  // the estimated initial virtual steering angle, rad
  double truth = 0.0;     // the simulator's true one, rad
  bool inside_table = false;
};

// Reads one; throws Error naming the file and the missing or bad field.
CalibrationFile ReadCalibrationFile(const std::string& path);
// The same from the file's text (`path` only names it in messages).
CalibrationFile ParseCalibrationFile(const std::string& text, const std::string& path);

}  // namespace cartrailer::io
