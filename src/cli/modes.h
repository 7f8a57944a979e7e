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

// calibration.json is read by io::ReadCalibrationFile (io/calibration_file.h).

}  // namespace cartrailer::cli
