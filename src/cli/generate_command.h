#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace cartrailer::cli {

// Registers `generate FAMILY --count N --seed S -o DIR [--witness]`; when it
// is the chosen subcommand, parsing sets *run to the function that does the
// work (errors as cartrailer::Error).
void AddGenerateCommand(CLI::App& app, std::function<int()>* run);

// Registers `benchmark DIR [--json] [-o FILE] [--time-limit S]`
// (benchmark_command.cpp), the same way.
void AddBenchmarkCommand(CLI::App& app, std::function<int()>* run);

// A --time-limit in seconds: a plain decimal number (no hex, no nan or inf)
// in (0, 86400], or also 0 when `zero_means_scenario` (the scenario's own).
CLI::Validator Seconds(bool zero_means_scenario);

}  // namespace cartrailer::cli
