// `cartrailer benchmark DIR`: plan every scenario of DIR and tabulate.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "cli/generate_command.h"
#include "cartrailer/model/error.h"
#include "cartrailer/report/benchmark.h"

namespace cartrailer::cli {

CLI::Validator Seconds(bool zero_means_scenario) {
  return CLI::Validator(
      [zero_means_scenario](std::string& input) -> std::string {
        const std::string want = zero_means_scenario ? "a number of seconds in [0, 86400] (0: the scenario's)"
                                                     : "a number of seconds in (0, 86400]";
        const bool plain = !input.empty() && input.find_first_not_of("0123456789.eE+-") == std::string::npos;
        double v = NAN;
        size_t used = 0;
        try {
          if (plain) v = std::stod(input, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (!plain || used != input.size() || !std::isfinite(v) || v < 0 || v > 86400 ||
            (v == 0 && !zero_means_scenario)) {
          return "--time-limit " + input + ": give " + want;
        }
        return std::string();
      },
      "SECONDS");
}

void AddBenchmarkCommand(CLI::App& app, std::function<int()>* run) {
  struct Args {
    std::string dir, output;
    bool json = false;
    double time_limit = 0;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "benchmark", "Plan every *.yaml scenario of DIR (sorted by name) and print success rate, wall time, "
                   "iterations, cusps and path length per family (the file name's prefix) and overall");
  cmd->add_option("dir", a->dir, "Directory of scenarios (e.g. made by generate)")->required();
  cmd->add_flag("--json", a->json, "Print the table as JSON");
  cmd->add_option("-o,--output", a->output, "Also write the table as JSON to this file");
  cmd->add_option("--time-limit", a->time_limit,
                  "Bound each plan's search in seconds (PlanScenarioOptions::time_limit; 0 = the scenario's)")
      ->check(Seconds(/*zero_means_scenario=*/true));
  cmd->callback([a, run] {
    *run = [a] {
      namespace fs = std::filesystem;
      const std::vector<std::string> files = report::ScenarioFiles(a->dir);
      if (!a->output.empty()) {  // fail before the long run, not after
        const fs::path parent = fs::absolute(a->output).parent_path();
        std::error_code ec;
        if (!fs::is_directory(parent, ec)) {
          throw Error(a->output + ": the directory " + parent.string() + " does not exist; create it first");
        }
      }
      io::PlanScenarioOptions options;
      options.time_limit = a->time_limit;
      std::vector<report::BenchmarkRun> runs;
      for (size_t i = 0; i < files.size(); ++i) {
        runs.push_back(report::RunScenarioFile(files[i], options));
        const report::BenchmarkRun& r = runs.back();
        std::cerr << "[" << i + 1 << "/" << files.size() << "] " << r.file << ": " << r.status;
        if (r.planned()) std::cerr << " in " << static_cast<long>(r.wall_ms) << " ms";
        std::cerr << "\n";
      }
      const report::BenchmarkTable table = report::Aggregate(runs);
      const nlohmann::json j = report::BenchmarkJson(table);
      if (!a->output.empty()) {
        const std::string tmp = a->output + ".tmp";
        std::ofstream out(tmp, std::ios::binary);
        out << j.dump(2) << "\n";
        out.close();
        std::error_code ec;
        if (!out) {
          fs::remove(tmp, ec);
          throw Error(a->output + ": cannot write the file");
        }
        fs::rename(tmp, a->output, ec);
        if (ec) throw Error(a->output + ": cannot move into place: " + ec.message());
      }
      if (a->json) {
        std::cout << j.dump(2) << "\n";
      } else {
        std::cout << report::FormatBenchmark(table);
      }
      return 0;
    };
  });
}

}  // namespace cartrailer::cli
