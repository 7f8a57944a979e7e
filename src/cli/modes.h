#pragma once
// The operating modes besides autonomous (paper III-B) as subcommands:
// `calibrate`, `teleop` and `test`. See ../../docs/runtime.md.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace cartrailer::cli {

// Registers the three subcommands; when one of them is chosen, parsing sets
// *run to the function that does the work (it returns the exit status and
// throws cartrailer::Error on bad input).
void AddModeCommands(CLI::App& app, std::function<int()>* run);

// A calibration.json written by `calibrate -o DIR`.
struct CalibrationFile {
  double estimate = 0.0;  // the estimated initial virtual steering angle, rad
  double truth = 0.0;     // the simulator's true one, rad
  bool inside_table = false;
};
// Reads one; throws Error naming the file and the missing or bad field.
CalibrationFile ReadCalibrationFile(const std::string& path);

}  // namespace cartrailer::cli
