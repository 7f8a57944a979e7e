#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace cartrailer::cli {

// Registers `report DIR`; when it is the chosen subcommand, parsing sets
// *run to the function that does the work (errors as cartrailer::Error).
void AddReportCommand(CLI::App& app, std::function<int()>* run);

}  // namespace cartrailer::cli
